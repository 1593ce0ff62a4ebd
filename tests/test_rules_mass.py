"""J133 / J134 report a massless load exactly where the joint-space inertia matrix is singular.

The oracle is Pinocchio's ``crba``: a joint is reported when (and only when) its row of the
mass matrix is zero at a random configuration; a massless marker on a fixed joint, or a
massless link between two joints whose child carries mass, is not reported.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from conftest import erd
from rules_support import RULE_SAMPLES, make_context

from jacobcli.checks.rules_common import run_rule

INERTIA = '<inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/>'
ZERO = '<inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>'


def _link(name: str, mass: str | None, inertia: str = INERTIA) -> str:
    if mass is None:
        return f'<link name="{name}"/>'
    return f'<link name="{name}"><inertial><mass value="{mass}"/>{inertia}</inertial></link>'


def _joint(name: str, kind: str, parent: str, child: str) -> str:
    limit = '<limit lower="-1" upper="1" effort="10" velocity="1"/>' if kind != "fixed" else ""
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="0 0 0.2"/><axis xyz="0 1 0"/>{limit}</joint>'
    )


def _robot(tmp_path: Path, *parts: str) -> Path:
    path = tmp_path / "r.urdf"
    path.write_text(f'<robot name="r">{"".join(parts)}</robot>', encoding="utf-8")
    return path


def _singular_joints(path: Path) -> set[str]:
    """Joints whose row of the joint-space inertia matrix is zero (Pinocchio's crba)."""
    context = make_context(path)
    robot = context.robot
    assert robot is not None
    q = pin.randomConfiguration(robot.model)
    mass_matrix = pin.crba(robot.model, robot.data, q)
    labels = robot.velocity_labels()
    return {labels[i] for i in range(robot.nv) if np.allclose(mass_matrix[i], 0.0, atol=1e-12)}


def _reported(path: Path) -> set[str]:
    context = make_context(path)
    j133 = {f.data["joint"] for f in run_rule(context, "J133")}
    j134 = {f.location.name for f in run_rule(context, "J134")}
    return j133 | j134


CASES = {
    "zero mass slider": (
        _link("base", "1"),
        _joint("a", "revolute", "base", "l1"),
        _link("l1", "1"),
        _joint("b", "prismatic", "l1", "l2"),
        _link("l2", "0", ZERO),
    ),
    "missing inertial hand": (
        _link("base", "1"),
        _joint("a", "revolute", "base", "l1"),
        _link("l1", "1"),
        _joint("b", "revolute", "l1", "l2"),
        _link("l2", None),
        _joint("c", "fixed", "l2", "tip"),
        _link("tip", None),
    ),
    "massless virtual link under a massive child": (
        _link("base", "1"),
        _joint("a", "revolute", "base", "virtual"),
        _link("virtual", "0", ZERO),
        _joint("b", "revolute", "virtual", "l2"),
        _link("l2", "1"),
    ),
    "massless marker on a fixed joint": (
        _link("base", "1"),
        _joint("a", "revolute", "base", "l1"),
        _link("l1", "1"),
        _joint("m", "fixed", "l1", "marker"),
        _link("marker", "0", ZERO),
    ),
    "zero mass but a rotational inertia": (
        _link("base", "1"),
        _joint("a", "revolute", "base", "l1"),
        _link("l1", "0"),
    ),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_reported_exactly_where_the_mass_matrix_is_singular(tmp_path: Path, name: str) -> None:
    path = _robot(tmp_path, *CASES[name])
    assert _reported(path) == _singular_joints(path)


def test_only_the_topmost_massless_joint_is_reported(tmp_path: Path) -> None:
    path = _robot(
        tmp_path,
        _link("base", "1"),
        _joint("a", "prismatic", "base", "l1"),
        _link("l1", "0", ZERO),
        _joint("b", "prismatic", "l1", "l2"),
        _link("l2", "0", ZERO),
    )
    assert _singular_joints(path) == {"a", "b"}
    (finding,) = run_rule(make_context(path), "J134")
    assert finding.location.name == "a" and finding.data["zero_mass_links"] == ["l1", "l2"]


def test_romeo_fingers_are_the_corpus_true_positives() -> None:
    """example-robot-data's romeo.urdf declares mass 0 on its whole finger chains."""
    findings = run_rule(make_context(erd("romeo_description/urdf/romeo.urdf")), "J134")
    assert {f.location.name for f in findings} >= {"LThumb1", "RThumb1"}
    for finding in findings:
        assert all("Finger" in n or "Thumb" in n for n in finding.data["zero_mass_links"])


def test_sample_pass_keeps_normal_massless_links() -> None:
    context = make_context(RULE_SAMPLES / "J134_massless-joint-load_pass.urdf")
    assert run_rule(context, "J134") == [] and run_rule(context, "J133") == []
