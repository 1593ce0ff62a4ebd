"""J301's scope: coincident axes are reported; mimic linkages, parts and redundancy are not.

Robots are written here (no upstream file copied): a parallelogram arm shaped like the FANUC
M-900 and ABB IRB2400 (a lever coaxial with joint 2 that mimics joint 3), a servo horn beside
a gripper, a 4-joint planar chain on a waist. Each passes with mimics honoured and with mimics
as independent joints, and the same robot with one real copy-paste defect still fails.
"""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

import pytest
from rules_support import SAMPLES_ROOT, make_context

from jacobcli.checks.rank_facts import part_joints
from jacobcli.checks.rules_common import run_rule


class J(NamedTuple):
    name: str
    kind: str
    parent: str
    child: str
    xyz: str = "0 0 0"
    axis: str = "0 1 0"
    mimic: str = ""


SHAPE = '<visual><geometry><box size="0.05 0.05 0.05"/></geometry></visual>'
INERTIAL = (
    '<inertial><mass value="1"/><inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" '
    'izz="1e-3"/></inertial>'
)


def urdf(tmp_path: Path, joints: list[J], bare: tuple[str, ...] = (), shapes: bool = True) -> Path:
    """A robot from ``joints``; links in ``bare`` (or all, ``shapes=False``) have no geometry."""
    links = ["base"] + [joint.child for joint in joints]
    parts = []
    for link in links:
        shape = SHAPE if shapes and link not in bare else ""
        parts.append(f'<link name="{link}">{shape}{INERTIAL}</link>')
    for joint in joints:
        limit = (
            '<limit lower="-2" upper="2" effort="100" velocity="1"/>'
            if joint.kind in ("revolute", "prismatic", "continuous")
            else ""
        )
        mimic = f'<mimic joint="{joint.mimic}" multiplier="-1"/>' if joint.mimic else ""
        parts.append(
            f'<joint name="{joint.name}" type="{joint.kind}"><parent link="{joint.parent}"/>'
            f'<child link="{joint.child}"/><origin xyz="{joint.xyz}"/><axis xyz="{joint.axis}"/>'
            f"{limit}{mimic}</joint>"
        )
    path = tmp_path / "robot.urdf"
    path.write_text(f'<robot name="r">{"".join(parts)}</robot>', encoding="utf-8")
    return path


ARM = [
    J("joint_1", "revolute", "base", "link_1", "0 0 0.5", "0 0 1"),
    J("joint_2", "revolute", "link_1", "link_2", "0.3 0 0.2"),
    J("joint_3", "revolute", "link_2", "link_3", "0 0 1.0"),
    J("joint_4", "revolute", "link_3", "link_4", "0 0 0.2", "1 0 0"),
    J("joint_5", "revolute", "link_4", "link_5", "1.2 0 0"),
    J("joint_6", "revolute", "link_5", "link_6", "0.2 0 0", "1 0 0"),
    J("tool", "fixed", "link_6", "tool0", "0.1 0 0"),
]
FIVE_DOF = [j for j in ARM if j.name != "joint_4"]  # waist, shoulder, elbow, pitch, roll
FIVE_DOF = [
    J("joint_5", "revolute", "link_3", "link_5", "1.2 0 0.2") if j.name == "joint_5" else j
    for j in FIVE_DOF
]
LEVER = J("lever", "revolute", "link_1", "lever_link", "0.3 0.15 0.2", mimic="joint_3")


def j301(path: Path, mimic: bool = True) -> list[tuple[str, list[list[str]]]]:
    context = make_context(path, mimic=mimic)
    assert context.robot is not None and context.frames
    return [(f.data["frame"], f.data["dependent_joints"]) for f in run_rule(context, "J301")]


@pytest.mark.parametrize("mimic", [True, False], ids=["mimic honoured", "mimic independent"])
def test_parallelogram_lever_mimic_is_not_a_defect(tmp_path: Path, mimic: bool) -> None:
    """The lever turns about joint 2's axis, driven by joint 3: coaxial by construction."""
    path = urdf(tmp_path, [*ARM, LEVER])
    assert j301(path, mimic) == []
    context = make_context(path, mimic=mimic)
    assert context.robot is not None and context.robot.mimic_applied is mimic  # both paths
    assert "lever_link" in [frame.name for frame in context.frames]


@pytest.mark.parametrize("mimic", [True, False], ids=["mimic honoured", "mimic independent"])
def test_a_real_coaxial_pair_still_fails_beside_a_mimic_lever(tmp_path: Path, mimic: bool) -> None:
    broken = [
        J("joint_3", "revolute", "link_2", "link_3", "0 0 0") if j.name == "joint_3" else j
        for j in ARM
    ]  # joint 3 now on joint 2's axis: a copy-paste origin
    found = j301(urdf(tmp_path, [*broken, LEVER]), mimic)
    assert found and all(groups == [["joint_2", "joint_3"]] for _, groups in found)
    assert "tool0" in {frame for frame, _ in found}


def test_the_last_joint_of_a_single_chain_duplicating_its_parent_fails(tmp_path: Path) -> None:
    arm = [*ARM[:5], J("joint_6", "revolute", "link_5", "link_6", "0 0 0"), ARM[6]]
    assert j301(urdf(tmp_path, arm)) == [("tool0", [["joint_5", "joint_6"]])]


def test_a_servo_horn_beside_a_gripper_is_a_part(tmp_path: Path) -> None:
    """The horn spins about the wrist roll axis of a 5-joint arm (like Interbotix px150's
    gripper_prop_link): 6 joints, rank 5 where 6 is expected."""
    gripper = [
        J("horn", "continuous", "link_6", "horn_link", "0.05 0 0", "1 0 0"),
        J("finger", "prismatic", "link_6", "finger_link", "0.1 0 0"),
    ]
    path = urdf(tmp_path, [*FIVE_DOF, *gripper])
    context = make_context(path)
    assert context.description is not None
    assert part_joints(context.description).get("horn_link") == "horn"
    assert "tool0" not in part_joints(context.description)
    assert j301(path) == []
    # Alone at the end of the chain it is the end effector: the duplicate is reported.
    alone = urdf(tmp_path, [*FIVE_DOF[:5], gripper[0]])
    assert j301(alone) == [("horn_link", [["joint_6", "horn"]])]
    # Beside a tool frame (a link without geometry on the same body) it is a part again.
    tool = urdf(tmp_path, [*FIVE_DOF, gripper[0]], bare=("tool0",))
    assert j301(tool) == []
    # Without any geometry in the file a bare link tells nothing: reported.
    assert j301(urdf(tmp_path, [*FIVE_DOF, gripper[0]], shapes=False)) != []


def test_redundant_planar_fingers_are_not_a_defect(tmp_path: Path) -> None:
    """A waist and four parallel pitch joints (a Hey5 finger on its abduction joint): rank 4 of
    an expected 5, but no two joints cancel out the same way everywhere."""
    chain = [
        J("waist", "revolute", "base", "l1", "0 0 0.1", "0 0 1"),
        J("p1", "revolute", "l1", "l2", "0 0 0.1"),
        J("p2", "revolute", "l2", "l3", "0 0 0.2"),
        J("p3", "revolute", "l3", "l4", "0 0 0.2"),
        J("p4", "revolute", "l4", "l5", "0 0 0.2"),
    ]
    assert j301(urdf(tmp_path, chain)) == []
    coaxial = [*chain[:4], J("p4", "revolute", "l4", "l5", "0 0 0")]  # p4 on p3's axis
    (found,) = j301(urdf(tmp_path, coaxial))
    assert found == ("l5", [["p3", "p4"]])


def test_coincident_axes_sample_still_fails() -> None:
    context = make_context(SAMPLES_ROOT / "broken" / "coincident_axes.urdf")
    (finding,) = run_rule(context, "J301")
    assert finding.data["dependent_joints"] == [["joint2", "joint3"]]
    assert (finding.data["generic_rank"], finding.data["expected_rank"]) == (5, 6)
