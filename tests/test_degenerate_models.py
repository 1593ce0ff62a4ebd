"""Degenerate but valid robots through every command: nothing may reach Pinocchio's crashes.

Pinocchio SIGSEGVs on ``getFrameJacobian`` of a zero-DoF model and on an out-of-range frame
index; these robots (a single link, fixed joints only, a link and a joint sharing a name, a
single DoF) must give a 6 x nv Jacobian (6 x 0 included) or a clear message from every command.
Each command runs in a subprocess first, so a native crash fails a test instead of killing the
test session; the in-process run then checks the JSON.
"""

from __future__ import annotations

import json
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from conftest import JacobRun, hang_guard

JACOB = Path(sys.executable).with_name("jacob")
INERTIAL = (
    '<inertial><mass value="2"/>'
    '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>'
)
ROBOTS = {
    "single-link": ('<robot name="single"><link name="only"/></robot>', "only", 0),
    "fixed-only": (
        '<robot name="fixed"><link name="base"/><link name="tool"/>'
        '<joint name="mount" type="fixed"><parent link="base"/><child link="tool"/>'
        '<origin xyz="0 0 0.5"/></joint></robot>',
        "tool",
        0,
    ),
    "link-and-joint-same-name": (
        f'<robot name="same"><link name="base"/><link name="arm">{INERTIAL}</link>'
        '<joint name="arm" type="revolute"><parent link="base"/><child link="arm"/>'
        '<origin xyz="0 0 0.5"/><axis xyz="0 0 1"/>'
        '<limit lower="-1" upper="1" effort="5" velocity="1"/></joint></robot>',
        "arm",
        1,
    ),
    "one-dof": (
        f'<robot name="one"><link name="base"/><link name="slider">{INERTIAL}</link>'
        '<joint name="lift" type="prismatic"><parent link="base"/><child link="slider"/>'
        '<origin xyz="0 0 0.5"/><axis xyz="0 0 1"/>'
        '<limit lower="0" upper="1" effort="100" velocity="1"/></joint></robot>',
        "slider",
        1,
    ),
}
COMMANDS: dict[str, tuple[str, ...]] = {
    "inspect": ("--tree", "--frames"),
    "fd-check": ("--extra-checks",),
    "svd": (),
    "ik-step": ("--twist", "0,0,0.1,0,0,0"),
    "torque": ("--wrench", "0,0,10,0,0,0"),
}


@pytest.fixture(params=sorted(ROBOTS))
def robot_file(request: pytest.FixtureRequest, tmp_path: Path) -> tuple[Path, str, int]:
    """(path, frame, nv) of one degenerate robot."""
    text, frame, nv = ROBOTS[request.param]
    path = tmp_path / f"{request.param}.urdf"
    path.write_text(text, encoding="utf-8")
    return path, frame, nv


def _native_safe(args: list[str]) -> None:
    """Run jacob in a subprocess: it must end normally, without a signal or a traceback."""
    result = subprocess.run(
        [str(JACOB), *args], capture_output=True, text=True, timeout=hang_guard(60), check=False
    )
    assert result.returncode >= 0, f"killed by signal {-result.returncode}: {args}"
    assert "Traceback" not in result.stderr, result.stderr
    assert result.returncode == 0, result.stderr


def _columns(matrix: dict) -> tuple[int, int]:
    data = np.array(matrix["data"], dtype=float).reshape(len(matrix["rows"]), len(matrix["cols"]))
    return data.shape


@pytest.mark.parametrize("command", sorted(COMMANDS))
def test_every_command_handles_degenerate_robots(
    command: str, robot_file: tuple[Path, str, int], jacob: Callable[..., JacobRun]
) -> None:
    """Exit 0 and a result sized by nv (0 or 1) from every command, for the frame by name."""
    path, frame, nv = robot_file
    args = [command, str(path), "--frame", frame, *COMMANDS[command], "--json"]
    _native_safe(args)
    run = jacob(args)
    assert run.code == 0, run.stderr
    document = json.loads(run.stdout)
    assert document["model"]["nv"] == nv
    result = document["result"]
    if command == "inspect":
        jacobian = result["evaluations"][0]["jacobian"]
        assert _columns(jacobian) == (6, nv)
        assert jacobian["cols"] == document["model"]["velocity_labels"]
    elif command == "fd-check":
        assert result["passed"] is True
    elif command == "svd":
        assert len(result["evaluations"][0]["singular_values"]) == min(6, nv)
        assert result["evaluations"][0]["rank"] == nv
    elif command == "ik-step":
        assert len(result["runs"][0]["step"]["qdot"]) == nv
    else:
        assert len(result["evaluations"][0]["joints"]) == nv


def test_same_name_prefers_the_link_and_says_so(
    jacob: Callable[..., JacobRun], tmp_path: Path
) -> None:
    """``--frame arm`` names both a link and a joint: the link wins, with a warning."""
    path = tmp_path / "same.urdf"
    path.write_text(ROBOTS["link-and-joint-same-name"][0], encoding="utf-8")
    run = jacob(["inspect", str(path), "--frame", "arm", "--json"])
    assert run.code == 0, run.stderr
    assert "names a link and also a joint; using the link" in run.stderr
    assert json.loads(run.stdout)["frame"]["kind"] == "link"


def test_unknown_frame_is_an_input_error(jacob: Callable[..., JacobRun], tmp_path: Path) -> None:
    """An unknown frame never reaches Pinocchio's index lookup (which returns nframes)."""
    path = tmp_path / "single.urdf"
    path.write_text(ROBOTS["single-link"][0], encoding="utf-8")
    for command in sorted(COMMANDS):
        _args = [command, str(path), "--frame", "nope", *COMMANDS[command]]
        result = subprocess.run(
            [str(JACOB), *_args],
            capture_output=True,
            text=True,
            timeout=hang_guard(60),
            check=False,
        )
        assert result.returncode == 2, (command, result.stderr)
        assert "no frame named 'nope'" in result.stderr


def test_robot_facade_guards(tmp_path: Path) -> None:
    """The facade itself: 6 x 0 Jacobian at nv = 0, and out-of-range indices refused."""
    from jacobcli.errors import FrameNotFoundError
    from jacobcli.kinematics.reference import Reference
    from jacobcli.loading.loader import LoadOptions, load_robot

    path = tmp_path / "fixed.urdf"
    path.write_text(ROBOTS["fixed-only"][0], encoding="utf-8")
    robot = load_robot(LoadOptions(location=str(path)))
    frame = robot.frame("tool")
    for reference in Reference:
        assert robot.frame_jacobian(np.zeros(0), frame, reference).shape == (6, 0)
    for index in (-1, robot.model.nframes, int(robot.model.getFrameId("nope"))):
        with pytest.raises(FrameNotFoundError):
            robot.frame_at(index)


NO_DOF = "is moved by no joint (no degrees of freedom)"


@pytest.mark.parametrize("command", ["svd", "ik-step", "inspect"])
@pytest.mark.parametrize(("robot", "warned"), [("fixed-only", True), ("one-dof", False)])
def test_a_frame_moved_by_no_joint_is_warned_about(
    command: str, robot: str, warned: bool, tmp_path: Path, jacob: Callable[..., JacobRun]
) -> None:
    """svd's manipulability 1.0 (the empty product) or a zero IK step must not pass silently."""
    text, frame, _ = ROBOTS[robot]
    path = tmp_path / f"{robot}.urdf"
    path.write_text(text, encoding="utf-8")
    args = [command, str(path), "--frame", frame, *COMMANDS[command]]
    table = jacob(args)
    assert table.code == 0, table.stderr
    assert (f"jacob: warning: {path}: frame '{frame}' {NO_DOF}" in table.stderr) is warned
    document = json.loads(jacob([*args, "--json"]).stdout)
    assert any(NO_DOF in w for w in document["warnings"]) is warned
    assert (NO_DOF in (document["frame"]["note"] or "")) is warned


def test_identity_evaluator_at_zero_degrees_of_freedom(tmp_path: Path) -> None:
    """Pinocchio's getFrameJacobian crashes at nv = 0: the evaluator must not call it."""
    path = tmp_path / "fixed.urdf"
    path.write_text(ROBOTS["fixed-only"][0], encoding="utf-8")
    probe = (
        "import numpy as np, sys, json\n"
        "from jacobcli.loading.loader import LoadOptions, load_robot\n"
        "from jacobcli.kinematics.consistency import IdentityEvaluator\n"
        "from jacobcli.kinematics.reference import Reference\n"
        "robot = load_robot(LoadOptions(location=sys.argv[1]))\n"
        "for reference in Reference:\n"
        "    e = IdentityEvaluator(robot, robot.frame('tool'), reference, np.zeros(0, int))\n"
        "    errors = e.evaluate(np.zeros(0), np.zeros(0), 1e-6)\n"
        "    assert e.jacobian_at(np.zeros(0)).shape == (6, 0)\n"
        "print(json.dumps([errors.velocity, errors.reference_frames, errors.time_variation,\n"
        "                  errors.null_space.rank, errors.null_space.columns]))\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", probe, str(path)],
        capture_output=True,
        text=True,
        timeout=hang_guard(60),
    )
    assert done.returncode == 0, f"exit {done.returncode}: {done.stderr}"
    assert json.loads(done.stdout) == [0.0, 0.0, 0.0, 0, 0]
