"""The Robot facade: frame lookup, default frame, Jacobian shapes, labels, mimic columns."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from conftest import SAMPLES

from jacobcli.errors import FrameNotFoundError, UsageError
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import Robot, suggest_names
from jacobcli.loading.loader import LoadOptions, load_robot

pytestmark = pytest.mark.usefixtures("clean_env")  # no NO_COLOR, JACOB_*, ROS paths

LINK = '<link name="{}"/>'


def links(*names: str) -> str:
    return "".join(LINK.format(name) for name in names)


def revolute(name: str, parent: str, child: str, xyz: str = "0 0 0", axis: str = "0 0 1") -> str:
    return (
        f'<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{xyz}"/><axis xyz="{axis}"/>'
        '<limit lower="-2" upper="2" effort="1" velocity="1"/></joint>'
    )


def fixed(name: str, parent: str, child: str, xyz: str = "0 0 0") -> str:
    return (
        f'<joint name="{name}" type="fixed"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{xyz}"/></joint>'
    )


def robot_from(tmp_path: Path, body: str, name: str = "r", **options: object) -> Robot:
    path = tmp_path / f"{name}.urdf"
    path.write_text(f'<robot name="{name}">{body}</robot>')
    return load_robot(LoadOptions(str(path), **options))  # type: ignore[arg-type]


def fd_jacobian_lwa(robot: Robot, q: np.ndarray, frame, eps: float = 1e-6) -> np.ndarray:
    """Central differences of the frame placement along each tangent direction (LWA)."""
    import pinocchio as pin

    columns = []
    for i in range(robot.nv):
        dv = np.zeros(robot.nv)
        dv[i] = eps
        plus = robot.frame_placement(robot.integrate(q, dv), frame)
        minus = robot.frame_placement(robot.integrate(q, -dv), frame)
        linear = (plus.translation - minus.translation) / (2 * eps)
        angular = pin.log3(plus.rotation @ minus.rotation.T) / (2 * eps)
        columns.append(np.concatenate([linear, angular]))
    return np.array(columns).T.reshape(6, robot.nv)


# ----- frame lookup ------------------------------------------------------------------------


def test_frames_by_link_fixed_joint_and_joint_name() -> None:
    robot = load_robot(LoadOptions(str(SAMPLES / "planar_2r.urdf")))
    assert robot.frame("tip").kind == "link"
    assert robot.frame("tip_joint").kind == "fixed-joint"
    joint = robot.frame("joint2")
    assert (joint.kind, joint.parent_joint, joint.note) == ("joint", "joint2", None)
    assert robot.model.frames[joint.frame_id].name == "joint2"
    # The fixed joint frame and the child link frame coincide.
    q = np.array([0.4, -0.9])
    a = robot.frame_placement(q, robot.frame("tip_joint"))
    b = robot.frame_placement(q, robot.frame("tip"))
    np.testing.assert_allclose(a.homogeneous, b.homogeneous, atol=1e-12)


def test_link_and_joint_sharing_a_name_prefer_the_link(tmp_path) -> None:
    body = (
        links("base", "elbow", "hand")
        + revolute("elbow", "base", "elbow")
        + revolute("wrist", "elbow", "hand", xyz="1 0 0")
    )
    robot = robot_from(tmp_path, body)
    frame = robot.frame("elbow")
    assert frame.kind == "link"
    assert robot.model.frames[frame.frame_id].type.name == "BODY"
    assert frame.note is not None and "link" in frame.note and "joint" in frame.note


def test_shared_name_warns_on_the_cli(tmp_path, jacob) -> None:
    body = links("base", "elbow") + revolute("elbow", "base", "elbow")
    path = tmp_path / "same.urdf"
    path.write_text(f'<robot name="same">{body}</robot>')
    run = jacob(["inspect", path, "--frame", "elbow", "--json"])
    assert run.code == 0
    assert "jacob: warning:" in run.stderr and "using the link" in run.stderr
    doc = run.json()
    assert doc["frame"]["kind"] == "link"
    assert any("using the link" in w for w in doc["warnings"])


def test_unknown_frame_suggests_names_and_lists_leaves(jacob) -> None:
    robot = load_robot(LoadOptions(str(SAMPLES / "floating_base.urdf")))
    with pytest.raises(FrameNotFoundError) as caught:
        robot.frame("left_fot")
    assert "left_foot" in caught.value.suggestions
    assert caught.value.leaves == ["left_foot", "right_foot"]
    run = jacob(["inspect", SAMPLES / "floating_base.urdf", "--frame", "left_fot"])
    assert run.code == 2
    assert run.stdout == ""
    (line,) = run.stderr.splitlines()
    assert line.startswith("jacob: error: ")
    assert "did you mean: left_foot" in line
    assert "leaf links: left_foot, right_foot" in line


def test_suggest_names_uses_substrings_and_limits() -> None:
    names = [f"finger_{i}_tip" for i in range(10)] + ["palm"]
    assert suggest_names("palm", names) == ["palm"]
    assert len(suggest_names("finger", names)) == 5
    assert suggest_names("zzz", names) == []


def test_default_frame_is_the_unique_leaf_else_an_error_listing_leaves() -> None:
    single = load_robot(LoadOptions(str(SAMPLES / "planar_2r.urdf")))
    assert single.default_frame().name == "tip"
    double = load_robot(LoadOptions(str(SAMPLES / "floating_base.urdf")))
    with pytest.raises(UsageError, match=r"--frame is required.*left_foot, right_foot"):
        double.default_frame()


# ----- Jacobian shapes: nv = 0 and nv = 1 -----------------------------------------------------


def test_one_dof_jacobian_is_6_by_1(tmp_path) -> None:
    body = (
        links("base", "arm", "tip")
        + revolute("j", "base", "arm")
        + fixed("t", "arm", "tip", xyz="2 0 0")
    )
    robot = robot_from(tmp_path, body)
    frame = robot.frame("tip")
    angle = 0.7
    for reference in Reference:
        jac = robot.frame_jacobian(np.array([angle]), frame, reference)
        assert jac.shape == (6, 1)
    lwa = robot.frame_jacobian(np.array([angle]), frame, Reference.LOCAL_WORLD_ALIGNED)
    expected = [-2 * math.sin(angle), 2 * math.cos(angle), 0, 0, 0, 1]
    np.testing.assert_allclose(lwa[:, 0], expected, atol=1e-12)
    local = robot.frame_jacobian(np.array([angle]), frame, Reference.LOCAL)
    np.testing.assert_allclose(local[:, 0], [0, 2, 0, 0, 0, 1], atol=1e-12)


@pytest.mark.parametrize(
    "body",
    [LINK.format("only"), links("a", "b") + fixed("ab", "a", "b", "0 0 1")],
    ids=["single-link", "fixed-only"],
)
def test_zero_dof_models_give_6_by_0_jacobians(tmp_path, body, jacob) -> None:
    robot = robot_from(tmp_path, body, name="zero")
    assert (robot.nq, robot.nv) == (0, 0)
    frame = robot.default_frame()
    for reference in Reference:
        assert robot.frame_jacobian(np.zeros(0), frame, reference).shape == (6, 0)
    run = jacob(["inspect", tmp_path / "zero.urdf", "--frame", frame.name, "--json"])
    assert run.code == 0, run.stderr
    jac = run.json()["result"]["evaluations"][0]["jacobian"]
    assert jac["cols"] == [] and jac["data"] == [[], [], [], [], [], []]
    assert jacob(["inspect", tmp_path / "zero.urdf", "--frame", frame.name]).code == 0


# ----- labels and columns -----------------------------------------------------------------


def test_labels_follow_nv_and_nq_for_continuous_and_free_flyer() -> None:
    robot = load_robot(LoadOptions(str(SAMPLES / "continuous_wheel.urdf"), root_joint="free-flyer"))
    assert (robot.nq, robot.nv) == (14, 11)
    v_labels = robot.velocity_labels()
    q_labels = robot.configuration_labels()
    assert len(v_labels) == robot.nv and len(q_labels) == robot.nq
    assert v_labels[:6] == [f"root_joint:{s}" for s in ("vx", "vy", "vz", "wx", "wy", "wz")]
    assert q_labels[3:7] == [f"root_joint:{s}" for s in ("qx", "qy", "qz", "qw")]
    assert q_labels[7:9] == ["turntable_joint:cos", "turntable_joint:sin"]
    assert v_labels[6] == "turntable_joint"
    assert all(v_labels) and all(q_labels)


def test_unaligned_continuous_joint_is_continuous(tmp_path) -> None:
    body = (
        links("base", "a")
        + '<joint name="spin" type="continuous"><parent link="base"/><child link="a"/>'
        '<axis xyz="1 1 0"/></joint>'
    )
    robot = robot_from(tmp_path, body)
    (joint,) = robot.joints
    assert (joint.kind, joint.nq, joint.nv) == ("continuous", 2, 1)
    assert joint.configuration_labels == ("spin:cos", "spin:sin")


def test_columns_outside_the_supporting_chain_are_zero() -> None:
    import pinocchio as pin

    robot = load_robot(LoadOptions(str(SAMPLES / "floating_base.urdf")))
    frame = robot.frame("left_foot")
    support = robot.supporting_velocity_indices(frame)
    labels = robot.velocity_labels()
    assert [labels[i] for i in support] == [
        *(f"root_joint:{s}" for s in ("vx", "vy", "vz", "wx", "wy", "wz")),
        "left_hip_joint",
        "left_knee_joint",
    ]
    rng = np.random.default_rng(3)
    q = robot.integrate(pin.neutral(robot.model), rng.uniform(-1, 1, robot.nv))
    jac = robot.frame_jacobian(q, frame, Reference.WORLD)
    others = [i for i in range(robot.nv) if i not in set(support.tolist())]
    assert others and np.all(jac[:, others] == 0)
    assert np.linalg.norm(jac[:, support], axis=0).min() > 0


def test_arm7_jacobian_matches_finite_differences() -> None:
    robot = load_robot(LoadOptions(str(SAMPLES / "arm7.urdf")))
    frame = robot.frame("tcp")
    rng = np.random.default_rng(11)
    for _ in range(3):
        q = rng.uniform(-1.5, 1.5, robot.nq)
        jac = robot.frame_jacobian(q, frame, Reference.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(jac, fd_jacobian_lwa(robot, q, frame), atol=1e-6)


def test_floating_base_jacobian_matches_finite_differences() -> None:
    import pinocchio as pin

    robot = load_robot(LoadOptions(str(SAMPLES / "floating_base.urdf")))
    frame = robot.frame("right_foot")
    q = robot.integrate(pin.neutral(robot.model), np.linspace(-0.8, 0.9, robot.nv))
    jac = robot.frame_jacobian(q, frame, Reference.LOCAL_WORLD_ALIGNED)
    np.testing.assert_allclose(jac, fd_jacobian_lwa(robot, q, frame), atol=1e-6)


def test_mimic_joint_moves_with_its_target() -> None:
    robot = load_robot(LoadOptions(str(SAMPLES / "gripper_mimic.urdf")))
    assert robot.mimic_applied and (robot.nq, robot.nv) == (3, 3)
    mimic = robot.joint("right_finger_joint")
    assert (mimic.kind, mimic.mimic_of, mimic.nv) == ("mimic", "left_finger_joint", 0)
    target = robot.joint("left_finger_joint")
    finger = robot.frame(robot.description.urdf_joint("right_finger_joint").child)
    assert target.idx_v in robot.supporting_velocity_indices(finger)
    q = np.array([0.3, -0.2, 0.01])
    jac = robot.frame_jacobian(q, finger, Reference.LOCAL_WORLD_ALIGNED)
    np.testing.assert_allclose(jac, fd_jacobian_lwa(robot, q, finger), atol=1e-6)
    assert np.linalg.norm(jac[:3, target.idx_v]) > 0.5  # the finger really slides


def test_no_mimic_gives_independent_joints() -> None:
    robot = load_robot(LoadOptions(str(SAMPLES / "gripper_mimic.urdf"), mimic=False))
    assert not robot.mimic_applied and (robot.nq, robot.nv) == (4, 4)
    assert robot.joint("right_finger_joint").kind == "prismatic"
