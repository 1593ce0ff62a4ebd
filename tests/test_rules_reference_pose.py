"""J302/J303 judge the reference configuration (neutral clamped into the limits), one finding
per kinematic chain."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from rules_support import make_context

from jacobcli.checks.rules_common import run_rule
from jacobcli.kinematics.configuration import neutral, reference_configuration

INERTIAL = (
    '<inertial><mass value="1"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" '
    'izz="1e-3"/></inertial>'
)


def _joint(name: str, kind: str, parent: str, child: str, xyz: str, axis: str, limits: str) -> str:
    limit = f'<limit {limits} effort="100" velocity="1"/>' if kind != "fixed" else ""
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{xyz}"/><axis xyz="{axis}"/>{limit}</joint>'
    )


def planar_arm(prefix: str, root: str, elbow: str) -> list[str]:
    """A planar 3R arm (axes z) stretched along x at q = 0, with a tool frame and two fingers."""
    free = 'lower="-2" upper="2"'
    return [
        _joint(f"{prefix}shoulder", "revolute", root, f"{prefix}l1", "0 0 0", "0 0 1", free),
        _joint(
            f"{prefix}elbow", "revolute", f"{prefix}l1", f"{prefix}l2", "0.5 0 0", "0 0 1", elbow
        ),
        _joint(
            f"{prefix}wrist", "revolute", f"{prefix}l2", f"{prefix}l3", "0.4 0 0", "0 0 1", free
        ),
        _joint(f"{prefix}tcp", "fixed", f"{prefix}l3", f"{prefix}tool", "0.1 0 0", "1 0 0", ""),
        _joint(
            f"{prefix}left",
            "prismatic",
            f"{prefix}l3",
            f"{prefix}fl",
            "0.1 0 0",
            "0 1 0",
            'lower="0" upper="0.04"',
        ),
        _joint(
            f"{prefix}right",
            "prismatic",
            f"{prefix}l3",
            f"{prefix}fr",
            "0.1 0 0",
            "0 -1 0",
            'lower="0" upper="0.04"',
        ),
    ]


def robot(tmp_path: Path, joints: list[str]) -> Path:
    links = {"base"} | {part.split('child link="')[1].split('"')[0] for part in joints}
    body = "".join(f'<link name="{name}">{INERTIAL}</link>' for name in sorted(links))
    path = tmp_path / "arms.urdf"
    path.write_text(f'<robot name="r">{body}{"".join(joints)}</robot>', encoding="utf-8")
    return path


def test_one_finding_per_chain_for_tool_and_fingers(tmp_path: Path) -> None:
    """Tool and both fingers of a stretched arm lose vx: one finding, at the tool frame."""
    path = robot(tmp_path, planar_arm("", "base", 'lower="-2" upper="2"'))
    context = make_context(path)
    assert {f.name for f in context.frames} == {"tool", "fl", "fr"}
    (finding,) = run_rule(context, "J302")
    assert finding.data["frame"] == "tool" and set(finding.data["frames"]) == {"tool", "fl", "fr"}
    assert finding.data["joint"] == "wrist"  # shoulder + elbow + wrist stretched: lost at wrist
    assert "2 other frame(s) of its chain" in finding.message
    (lost,) = finding.data["lost_directions"]
    assert abs(lost[0]) == pytest.approx(1.0)  # vx


def test_two_arms_are_two_chains(tmp_path: Path) -> None:
    free = 'lower="-2" upper="2"'
    joints = planar_arm("a_", "base", free) + planar_arm("b_", "base", free)
    findings = run_rule(make_context(robot(tmp_path, joints)), "J302")
    assert sorted(f.data["frame"] for f in findings) == ["a_tool", "b_tool"]


def test_a_zero_outside_the_limits_is_clamped_before_judging(tmp_path: Path) -> None:
    """The elbow's 0 is outside [0.3, 2]: the reference pose bends it to 0.3, not singular."""
    path = robot(tmp_path, planar_arm("", "base", 'lower="0.3" upper="2"'))
    context = make_context(path)
    assert context.robot is not None
    q_ref = reference_configuration(context.robot)
    elbow = context.robot.joint("elbow")
    assert q_ref[elbow.idx_q] == pytest.approx(0.3)
    fingers = [context.robot.joint(name).idx_q for name in ("left", "right")]
    assert np.allclose(q_ref[fingers], 0.0)  # 0 is their lower limit: reachable, unchanged
    others = [i for i in range(context.robot.nq) if i != elbow.idx_q]
    assert np.array_equal(q_ref[others], neutral(context.robot)[others])
    assert run_rule(context, "J302") == []


def test_reference_equals_neutral_when_neutral_is_reachable(tmp_path: Path) -> None:
    context = make_context(robot(tmp_path, planar_arm("", "base", 'lower="-2" upper="2"')))
    assert context.robot is not None
    assert np.array_equal(reference_configuration(context.robot), neutral(context.robot))


def test_ill_conditioning_is_one_finding_per_chain(tmp_path: Path) -> None:
    """The elbow limited to [0.001, 2]: clamped to 0.001 rad, nearly stretched."""
    path = robot(tmp_path, planar_arm("", "base", 'lower="0.001" upper="2"'))
    context = make_context(path)
    assert run_rule(context, "J302") == []
    (finding,) = run_rule(context, "J303")
    assert finding.data["configuration"] == "reference"
    assert set(finding.data["frames"]) == {"tool", "fl", "fr"}
    assert finding.data["condition_number"] > finding.data["threshold"]
