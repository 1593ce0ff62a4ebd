"""J141 transmission-unknown-joint and J142 joint-without-transmission, and the shared reading
of transmissions and ros2_control blocks (jacobcli.loading.transmissions)."""

from __future__ import annotations

from conftest import SAMPLES, erd
from lxml import etree
from rules_support import make_context

from jacobcli.checks.rules_common import run_rule
from jacobcli.loading.transmissions import driven_joints, read_joint_references


def _findings(path, rule_id):
    return run_rule(make_context(path), rule_id)


def test_references_of_every_format() -> None:
    root = etree.fromstring(
        """<robot name="r">
          <transmission name="t1"><joint name="a"/><actuator name="m1"/></transmission>
          <transmission type="pr2_mechanism_model/WristTransmission" name="wrist">
            <rightActuator name="m2"/><leftActuator name="m3"/>
            <flexJoint name="flex" mechanicalReduction="1"/><rollJoint name="roll"/>
          </transmission>
          <transmission name="grip"><gap_joint name="gap"/><passive_joint name="finger"/>
            <simulated_actuated_joint name="screw"/></transmission>
          <ros2_control name="hw" type="system">
            <joint name="b"><command_interface name="position"/></joint>
            <joint name="c"><state_interface name="position"/></joint>
            <sensor name="ft"><state_interface name="force.x"/></sensor>
          </ros2_control>
        </robot>"""
    )
    references = read_joint_references(root)
    assert [(r.joint, r.source, r.owner, r.role, r.commanded) for r in references] == [
        ("a", "transmission", "t1", "joint", True),
        ("flex", "transmission", "wrist", "flexJoint", True),
        ("roll", "transmission", "wrist", "rollJoint", True),
        ("gap", "transmission", "grip", "gap_joint", True),
        ("finger", "transmission", "grip", "passive_joint", True),
        ("screw", "transmission", "grip", "simulated_actuated_joint", True),
        ("b", "ros2_control", "hw", "joint", True),
        ("c", "ros2_control", "hw", "joint", False),
    ]
    assert driven_joints(references) == {"a", "flex", "roll", "gap", "finger", "screw", "b"}
    assert all(r.line is not None for r in references)


def test_talos_left_arm_names_a_joint_it_does_not_have() -> None:
    path = erd("talos_data/robots/talos_left_arm.urdf")
    (finding,) = _findings(path, "J141")
    assert finding.data["joint"] == "arm_left_1_joint" and finding.severity.value == "error"
    assert finding.data["owner"] == "arm_left_1_trans"
    line = path.read_text().splitlines()[finding.location.line - 1]
    assert 'name="arm_left_1_joint"' in line
    assert not _findings(path, "J142")  # every joint the arm has is driven


def test_real_robots_whose_transmissions_are_right() -> None:
    for path in (
        "pr2_description/urdf/pr2.urdf",  # wrist flex/roll and gripper gap/passive joints
        "tiago_description/robots/tiago.urdf",
        "ur_description/urdf/ur5_robot.urdf",
        "xarm_description/urdf/xarm7.urdf",  # transmissions and ros2_control
    ):
        assert not _findings(erd(path), "J141"), path
    pr2 = {f.data["joint"] for f in _findings(erd("pr2_description/urdf/pr2.urdf"), "J142")}
    assert not pr2 & {"r_wrist_flex_joint", "r_wrist_roll_joint", "r_gripper_l_finger_joint"}


def test_passive_joints_are_information() -> None:
    found = _findings(erd("tiago_description/robots/tiago_dual.urdf"), "J142")
    names = {f.data["joint"] for f in found}
    assert names == {"suspension_right_joint", "suspension_left_joint"} | {
        f"caster_{side}_{n}_joint"
        for side in ("front_right", "front_left", "back_right", "back_left")
        for n in (1, 2)
    }
    assert {f.severity.value for f in found} == {"info"}


def test_descriptions_without_transmissions_are_not_judged() -> None:
    for path in (SAMPLES / "arm7.urdf", erd("panda_description/urdf/panda.urdf")):
        assert not _findings(path, "J141") and not _findings(path, "J142")


def test_ros2_control_joints(tmp_path) -> None:
    text = (SAMPLES / "rules" / "J142_joint-without-transmission_pass.urdf").read_text()
    measured = text.replace('<command_interface name="position"/>', "")
    path = tmp_path / "measured.urdf"
    path.write_text(measured)
    (finding,) = _findings(path, "J142")
    assert finding.data["joint"] == "elbow" and "only measures it" in finding.message
    path.write_text(text.replace('<joint name="elbow"><command', '<joint name="elbo"><command'))
    (unknown,) = _findings(path, "J141")
    assert unknown.data["source"] == "ros2_control" and unknown.data["suggestions"] == ["elbow"]
    assert "<ros2_control> 'arm' names joint 'elbo'" in unknown.message
