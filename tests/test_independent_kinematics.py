"""jacob's printed placement and Jacobian against a second implementation (lxml + numpy).

The reference (tests/independent_kinematics.py) shares no code with jacob, Pinocchio or
yourdfpy, so agreement checks the conventions end to end: rows [v; w], columns by velocity
coordinate (mimic joints folded into their targets, continuous joints one column), the three
reference frames, URDF's rpy and axis conventions.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import SAMPLES, erd, run_jacob
from independent_kinematics import IndependentKinematics, in_reference
from lxml import etree

pytestmark = [pytest.mark.usefixtures("clean_env")]

ROBOTS = [
    ("planar_2r", "tip"),
    ("arm7", "tcp"),
    ("gripper_mimic", "right_finger"),
    ("gripper_mimic", "tcp"),
    ("erd:ur_description/urdf/ur5_robot.urdf", "tool0"),
    ("erd:panda_description/urdf/panda.urdf", "panda_hand"),
    ("erd:panda_description/urdf/panda.urdf", "panda_leftfinger"),
    ("erd:kinova_description/robots/kinova.urdf", "j2s6s200_end_effector"),
    ("erd:tiago_description/robots/tiago_dual.urdf", "arm_left_tool_link"),
]


def _path(name: str) -> Path:
    return erd(name.removeprefix("erd:")) if name.startswith("erd:") else SAMPLES / f"{name}.urdf"


def _random_values(path: Path, joints: list[str], seed: int) -> dict[str, float]:
    """A value inside each joint's limits (continuous joints within a turn)."""
    rng = np.random.default_rng(seed)
    limits = {}
    for element in etree.parse(str(path)).getroot().findall("joint"):
        limit = element.find("limit")
        if element.get("type") == "continuous" or limit is None:
            limits[element.get("name")] = (-np.pi, np.pi)
        else:
            limits[element.get("name")] = (float(limit.get("lower")), float(limit.get("upper")))
    return {name: float(rng.uniform(*limits[name])) for name in joints}


@pytest.mark.parametrize("reference", ["local-world-aligned", "local", "world"])
@pytest.mark.parametrize(("robot", "frame"), ROBOTS, ids=[f"{r}-{f}" for r, f in ROBOTS])
def test_placement_and_jacobian_match_a_second_implementation(
    robot: str, frame: str | None, reference: str
) -> None:
    path = _path(robot)
    second = IndependentKinematics(path)
    for seed in range(3):
        values = _random_values(path, second.actuated(), seed)
        joint_args = [a for name, v in values.items() for a in ("--joint", f"{name}={v!r}")]
        frame_args = ["-f", frame] if frame else []
        run = run_jacob(["inspect", path, *frame_args, *joint_args, "-r", reference, "--json"])
        assert run.code == 0, run.stderr
        document = run.json()
        evaluation = document["result"]["evaluations"][0]
        jacobian = evaluation["jacobian"]
        assert jacobian["rows"] == ["vx", "vy", "vz", "wx", "wy", "wz"]
        rotation, position, lwa = second.placement_and_jacobian(
            document["frame"]["name"], values, jacobian["cols"]
        )
        expected = in_reference(lwa, rotation, position, reference)
        placement = evaluation["placement"]
        np.testing.assert_allclose(placement["translation"], position, atol=1e-9)
        np.testing.assert_allclose(placement["rotation"], rotation, atol=1e-9)
        np.testing.assert_allclose(jacobian["data"], expected, atol=1e-9)


def test_the_second_implementation_is_not_trivially_equal() -> None:
    """A wrong convention in the reference would be caught: rpy order and axis sign matter."""
    path = SAMPLES / "arm7.urdf"
    second = IndependentKinematics(path)
    values = _random_values(path, second.actuated(), 0)
    _, position, lwa = second.placement_and_jacobian("tcp", values, second.actuated())
    flipped = {k: -v for k, v in values.items()}
    _, other_position, other = second.placement_and_jacobian("tcp", flipped, second.actuated())
    assert np.abs(position - other_position).max() > 1e-3
    assert np.abs(lwa - other).max() > 1e-3


def _joint_args(values: dict[str, float]) -> list[str]:
    return [a for name, v in values.items() for a in ("--joint", f"{name}={v!r}")]


@pytest.mark.parametrize("reference", ["local-world-aligned", "local", "world"])
def test_torque_from_a_wrench_is_the_transposed_second_jacobian(reference: str) -> None:
    """tau = J^T w, w = [force, torque] in the same reference frame as J."""
    path = erd("panda_description/urdf/panda.urdf")
    second = IndependentKinematics(path)
    values = _random_values(path, second.actuated(), 7)
    wrench = np.array([3.0, -2.0, 5.0, 0.4, -0.1, 0.25])
    wrench_text = ",".join(str(float(v)) for v in wrench)
    options = ["-r", reference, "--wrench", wrench_text, "--json"]
    run = run_jacob(["torque", path, "-f", "panda_hand", *_joint_args(values), *options])
    assert run.code == 0, run.stderr
    joints = run.json()["result"]["evaluations"][0]["joints"]
    columns = [j["joint"] for j in joints]
    rotation, position, lwa = second.placement_and_jacobian("panda_hand", values, columns)
    expected = in_reference(lwa, rotation, position, reference).T @ wrench
    np.testing.assert_allclose([j["from_wrench"] for j in joints], expected, atol=1e-9)


def test_ik_step_is_damped_least_squares_on_the_second_jacobian() -> None:
    """qdot = J^T (J J^T + lambda^2 I)^-1 xi at a configuration of a redundant arm."""
    path = SAMPLES / "arm7.urdf"
    second = IndependentKinematics(path)
    values = _random_values(path, second.actuated(), 3)
    twist = np.array([0.05, -0.02, 0.03, 0.1, 0.0, -0.2])
    damping = 0.05
    twist_text = ",".join(str(float(v)) for v in twist)
    options = ["--damping", str(damping), "--twist", twist_text, "--json"]
    run = run_jacob(["ik-step", path, "-f", "tcp", *_joint_args(values), *options])
    assert run.code == 0, run.stderr
    qdot = run.json()["result"]["runs"][0]["step"]["qdot"]
    columns = [entry["joint"] for entry in qdot]
    _, _, jacobian = second.placement_and_jacobian("tcp", values, columns)
    expected = jacobian.T @ np.linalg.solve(jacobian @ jacobian.T + damping**2 * np.eye(6), twist)
    np.testing.assert_allclose([entry["value"] for entry in qdot], expected, atol=1e-9)
