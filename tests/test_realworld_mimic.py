"""Mimic joints of real robot descriptions (../shared/realworld and example-robot-data).

Pinocchio 4.1's own parser refuses the Robotiq 2F-85, TALOS and ABB IRB2400 mimics (a mimic
whose name sorts before its target's; a continuous lever mimicking a revolute joint), and its
``dJ/dt`` is wrong on PR2's model with honoured gripper mimics. jacob honours them all: the
Jacobians equal the second implementation's and the finite differences of placements, and
``dJ/dt`` equals central differences of J along q̇.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from conftest import erd, realworld, run_jacob
from mimic_support import (
    assert_kinematics_match,
    assert_time_variation_matches,
    fd_time_variation,
    random_configuration,
)

from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot

pytestmark = [pytest.mark.usefixtures("clean_env")]

TALOS_ARGS = {
    "foot_collision": "default",
    "enable_crane": "false",
    "disable_gazebo_camera": "false",
    "head_type": "default",
    "test": "false",
    "flexibility": "false",
}
ROBOTIQ = "ros2_robotiq_gripper/robotiq_description/urdf/robotiq_2f_85_gripper.urdf.xacro"
TALOS = "talos_robot/talos_description/robots/talos_full_v2.urdf.xacro"
IRB2400 = "abb/abb_irb2400_support/urdf/irb2400_12_155.xacro"
PR2 = "pr2_common/pr2_description/robots/pr2.urdf.xacro"


def _load(relative: str, args: dict[str, str] | None = None, packages: tuple[str, ...] = ()):
    options = LoadOptions(
        str(realworld(relative)),
        xacro_args=args or {},
        package_paths=tuple(str(realworld(p)) for p in packages),
    )
    return load_robot(options)


def _pinocchio_refuses(robot) -> None:
    with pytest.raises((ValueError, RuntimeError)):
        pin.buildModelFromXML(robot.description.urdf_text, mimic=True)


def _followers(robot) -> dict[str, str | None]:
    """Each honoured mimic joint and the joint it follows (None: kept independent)."""
    return {d.joint: d.root if d.honoured else None for d in robot.mimics}


@pytest.fixture(scope="module")
def robotiq():
    return _load(ROBOTIQ)


@pytest.fixture(scope="module")
def talos():
    return _load(TALOS, TALOS_ARGS, ("talos_robot",))


@pytest.fixture(scope="module")
def irb2400():
    return _load(IRB2400, packages=("abb",))


@pytest.fixture(scope="module")
def pr2():
    return _load(PR2)


def test_robotiq_2f85_is_one_degree_of_freedom(robotiq) -> None:
    _pinocchio_refuses(robotiq)  # robotiq_85_left_inner_knuckle_joint sorts before its target
    assert (robotiq.nq, robotiq.nv) == (1, 1)
    assert robotiq.velocity_labels() == ["robotiq_85_left_knuckle_joint"]
    assert set(_followers(robotiq).values()) == {"robotiq_85_left_knuckle_joint"}
    assert len(robotiq.mimics) == 5
    links = [
        "robotiq_85_left_inner_knuckle_link",
        "robotiq_85_right_inner_knuckle_link",
        "robotiq_85_left_finger_tip_link",
        "robotiq_85_right_finger_tip_link",
    ]
    assert_kinematics_match(robotiq, links, seeds=range(3))
    assert_time_variation_matches(robotiq, links[2:], seeds=range(2))
    # The fingertips close symmetrically: mirror-image x velocities, the same z velocity.
    q = np.array([0.4])
    left, right = (
        robotiq.frame_jacobian(q, robotiq.frame(link), Reference.LOCAL_WORLD_ALIGNED)[:, 0]
        for link in links[2:]
    )
    assert left[0] == pytest.approx(-right[0], abs=1e-12) and abs(left[0]) > 0.01
    assert left[2] == pytest.approx(right[2], abs=1e-12)
    np.testing.assert_allclose(left[3:], 0.0, atol=1e-12)  # the tips translate, never turn


def test_talos_grippers_are_honoured(talos) -> None:
    _pinocchio_refuses(talos)
    followers = _followers(talos)
    assert len(followers) == 12
    assert {j: r for j, r in followers.items() if "left" in j} == {
        j: "gripper_left_joint" for j in followers if "left" in j
    }
    assert {j: r for j, r in followers.items() if "right" in j} == {
        j: "gripper_right_joint" for j in followers if "right" in j
    }
    full = pin.buildModelFromXML(talos.description.urdf_text)
    assert (full.nv, talos.nv) == (44, 32)
    assert not any(
        "gripper" in label and label not in ("gripper_left_joint", "gripper_right_joint")
        for label in talos.velocity_labels()
    )
    links = [
        "gripper_left_fingertip_1_link",
        "gripper_left_fingertip_3_link",
        "gripper_right_fingertip_2_link",
        "gripper_right_motor_single_link",
    ]
    assert_kinematics_match(talos, links, seeds=range(2))
    assert_time_variation_matches(talos, links[:2], seeds=range(1))


def test_abb_irb2400_levers_follow_joint_3(irb2400) -> None:
    _pinocchio_refuses(irb2400)  # continuous joint_lever_a mimics revolute joint_3
    assert (irb2400.nq, irb2400.nv) == (6, 6)
    assert _followers(irb2400) == {"joint_lever_a": "joint_3", "joint_lever_b": "joint_3"}
    assert [d.joint_type for d in irb2400.mimics] == ["continuous", "continuous"]
    assert irb2400.velocity_labels() == [f"joint_{i}" for i in range(1, 7)]
    links = ["link_lever_a", "link_lever_b", "tool0"]
    assert_kinematics_match(irb2400, links, seeds=range(3))
    assert_time_variation_matches(irb2400, links, seeds=range(2))
    run = run_jacob(
        ["check", realworld(IRB2400), "--package-path", realworld("abb"), "--select", "J132,J206"]
    )
    assert run.code == 0 and "J132" not in run.stdout and "J206" not in run.stdout


def test_pr2_gripper_mimics_are_honoured(pr2) -> None:
    followers = _followers(pr2)
    assert followers == {
        f"{side}_gripper_{joint}": f"{side}_gripper_l_finger_joint"
        for side in ("r", "l")
        for joint in ("r_finger_joint", "l_finger_tip_joint", "r_finger_tip_joint")
    }
    full = pin.buildModelFromXML(pr2.description.urdf_text)
    assert pr2.nv == full.nv - 6
    links = ["r_gripper_l_finger_tip_link", "r_gripper_r_finger_tip_link", "r_gripper_tool_frame"]
    assert_kinematics_match(pr2, links, seeds=range(2))


def test_pr2_gripper_tool_frame_time_variation(pr2) -> None:
    """Pinocchio's own dJ/dt of r_gripper_tool_frame is wrong on the mimic model; jacob's is
    the derivative of J, and fd-check passes."""
    frame = pr2.frame("r_gripper_tool_frame")
    q = random_configuration(pr2, 7)
    v = np.random.default_rng(8).uniform(-1.0, 1.0, pr2.nv)
    expected = fd_time_variation(pr2, q, v, frame, Reference.LOCAL_WORLD_ALIGNED)
    ours = pr2.frame_jacobian_time_variation(q, v, frame, Reference.LOCAL_WORLD_ALIGNED)
    np.testing.assert_allclose(ours, expected, atol=1e-6)
    data = pr2.model.createData()
    pin.computeJointJacobiansTimeVariation(pr2.model, data, q, v)
    theirs = pin.getFrameJacobianTimeVariation(
        pr2.model, data, frame.frame_id, pin.LOCAL_WORLD_ALIGNED
    )
    assert np.abs(theirs - expected).max() > 0.1
    assert_time_variation_matches(
        pr2, ["r_gripper_tool_frame", "r_gripper_r_finger_tip_link"], seeds=range(1)
    )
    run = run_jacob(["fd-check", realworld(PR2), "-f", "r_gripper_tool_frame", "--json"])
    assert run.code == 0, run.stdout
    checks = {c["name"]: c for c in run.json()["result"]["checks"]}
    assert all(c["passed"] for c in checks.values()) and "time-variation" in checks


def test_panda_finger_time_variation() -> None:
    robot = load_robot(LoadOptions(str(erd("panda_description/urdf/panda.urdf"))))
    assert _followers(robot) == {"panda_finger_joint2": "panda_finger_joint1"}
    assert_time_variation_matches(
        robot, ["panda_rightfinger", "panda_leftfinger", "panda_hand"], seeds=range(3)
    )
