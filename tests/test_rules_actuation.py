"""J401 judges what a motor must hold: passive joints are skipped, counterbalanced weight left out.

A horizontal two-link arm in closed form: at q = 0 the shoulder holds ``g (m1 l1/2 + m2 (l1 +
l2/2))`` and the elbow ``g m2 l2/2``; the rule must report exactly those torques, or skip the
joint and say why.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from rules_support import make_context

from jacobcli.checks.actuation import read_actuation
from jacobcli.checks.rules_common import run_rule

G = 9.81
M1, M2, L1, L2 = 1.0, 2.0, 1.0, 1.0
SHOULDER = G * (M1 * L1 / 2 + M2 * (L1 + L2 / 2))  # 34.3 N m at q = 0
ELBOW = G * M2 * L2 / 2  # 9.81 N m


def _arm(tmp_path: Path, extra: str = "", shoulder: str = "", effort: float = 20.0) -> Path:
    """The arm lies along x at q = 0; both joints turn about y, limits +-0.1 rad."""
    inertia = '<inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/>'
    text = f"""<?xml version="1.0"?>
<robot name="arm">
  <link name="base"><inertial><mass value="5"/>{inertia}</inertial></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <axis xyz="0 1 0"/><limit lower="-0.1" upper="0.1" effort="{effort}" velocity="1"/>
    {shoulder}</joint>
  <link name="upper"><inertial><origin xyz="{L1 / 2} 0 0"/><mass value="{M1}"/>{inertia}
    </inertial></link>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="{L1} 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="0.1" effort="5" velocity="1"/></joint>
  <link name="fore"><inertial><origin xyz="{L2 / 2} 0 0"/><mass value="{M2}"/>{inertia}
    </inertial></link>
  {extra}
</robot>
"""
    path = tmp_path / "arm.urdf"
    path.write_text(text, encoding="utf-8")
    return path


def _by_joint(path: Path) -> dict[str, dict]:
    findings = run_rule(make_context(path), "J401")
    return {f.location.name: {"data": f.data, "message": f.message} for f in findings}


def test_both_joints_fail_with_their_closed_form_torques(tmp_path: Path) -> None:
    found = _by_joint(_arm(tmp_path))
    assert set(found) == {"shoulder", "elbow"}
    assert abs(found["shoulder"]["data"]["torque"]) == pytest.approx(SHOULDER, rel=1e-9)
    assert abs(found["elbow"]["data"]["torque"]) == pytest.approx(ELBOW, rel=1e-9)
    assert "the motor alone cannot hold" in found["shoulder"]["message"]
    assert found["shoulder"]["data"]["skipped"] == {}


def test_a_joint_no_transmission_names_is_skipped_and_the_reason_given(tmp_path: Path) -> None:
    transmission = """<transmission name="t"><type>transmission_interface/SimpleTransmission</type>
      <joint name="elbow"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
      <actuator name="m"/></transmission>"""
    found = _by_joint(_arm(tmp_path, transmission))
    assert set(found) == {"elbow"}
    assert "no <transmission>" in found["elbow"]["data"]["skipped"]["shoulder"]


def test_ros2_control_needs_a_command_interface_to_actuate(tmp_path: Path) -> None:
    control = """<ros2_control name="arm" type="system">
      <joint name="elbow"><command_interface name="effort"/><state_interface name="position"/>
      </joint>
      <joint name="shoulder"><state_interface name="position"/></joint></ros2_control>"""
    path = _arm(tmp_path, control)
    assert read_actuation(make_context(path).description).actuated == {"elbow"}
    assert set(_by_joint(path)) == {"elbow"}


def test_a_spring_joint_is_skipped(tmp_path: Path) -> None:
    spring = '<dynamics damping="0.1" spring_stiffness="500" spring_reference="0"/>'
    found = _by_joint(_arm(tmp_path, shoulder=spring))
    assert set(found) == {"elbow"}
    assert found["elbow"]["data"]["skipped"]["shoulder"] == "a spring holds it (stiffness 500)"


def test_counterbalanced_weight_is_left_out_of_gravity(tmp_path: Path) -> None:
    """Gravity turned off for the forearm (a counterbalance): the shoulder holds the upper arm
    only, ``g m1 l1/2`` = 4.9 N m, and the elbow holds nothing."""
    gazebo = '<gazebo reference="fore"><turnGravityOff>true</turnGravityOff></gazebo>'
    assert _by_joint(_arm(tmp_path, gazebo)) == {}
    found = _by_joint(_arm(tmp_path, gazebo, effort=4.0))
    assert set(found) == {"shoulder"}
    assert abs(found["shoulder"]["data"]["torque"]) == pytest.approx(G * M1 * L1 / 2, rel=1e-9)
    assert found["shoulder"]["data"]["counterbalanced_links"] == ["fore"]
    assert "counterbalanced" in found["shoulder"]["message"]
