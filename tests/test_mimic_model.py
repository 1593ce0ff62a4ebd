"""Mimic joints Pinocchio 4.1's URDF parser refuses, honoured by jacob's own model build.

Each case first shows that Pinocchio's parser refuses the file (the premise), then checks
that jacob's model follows every mimic it can, with placements and Jacobians equal to the
second implementation's and to finite differences, and that the mimics it cannot honour
stay independent with their reason (J132).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from conftest import SAMPLES, erd, run_jacob
from mimic_support import (
    assert_kinematics_match,
    assert_time_variation_matches,
    joint,
    urdf,
)

from jacobcli.errors import ConfigurationError
from jacobcli.kinematics.configuration import from_joint_values
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_description, load_robot
from jacobcli.loading.mimic_model import build_mimic_model

pytestmark = [pytest.mark.usefixtures("clean_env")]

HAND = Path(__file__).parent / "data" / "mimic" / "hand_mimic_chain.urdf"


def _write(tmp_path: Path, text: str, name: str = "robot.urdf") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def _pinocchio_refuses(text: str) -> None:
    with pytest.raises((ValueError, RuntimeError)):
        pin.buildModelFromXML(text, mimic=True)


def _decisions(robot) -> dict[str, str | None]:
    return {d.joint: d.reason for d in robot.mimics}


# A palm on a revolute base: 'a_finger_joint' (sorts first) mimics 'b_finger_joint'; the
# second branch ('c_knuckle' -> 'c_tip') has a tip mimicking the b finger from another branch.
SIBLINGS = urdf(
    joint("base_joint", "base", "palm", axis="0 0 1"),
    joint(
        "a_finger_joint",
        "palm",
        "a_finger",
        kind="prismatic",
        xyz="0 0.02 0.05",
        axis="0 1 0",
        mimic=("b_finger_joint", -1.0, 0.0),
    ),
    joint("b_finger_joint", "palm", "b_finger", kind="prismatic", xyz="0 -0.02 0.05", axis="0 1 0"),
    joint("c_knuckle_joint", "palm", "c_knuckle", xyz="0.03 0 0.04", axis="1 0 0"),
    joint(
        "c_tip_joint",
        "c_knuckle",
        "c_tip",
        xyz="0 0 0.04",
        axis="0.6 0 0.8",
        mimic=("b_finger_joint", 12.0, 0.1),
    ),
)


def test_a_mimic_that_sorts_before_its_target_is_honoured(tmp_path) -> None:
    _pinocchio_refuses(SIBLINGS)
    robot = load_robot(LoadOptions(str(_write(tmp_path, SIBLINGS))))
    assert (robot.nq, robot.nv) == (3, 3) and robot.mimic_applied
    assert _decisions(robot) == {"a_finger_joint": None, "c_tip_joint": None}
    assert robot.velocity_labels() == ["base_joint", "b_finger_joint", "c_knuckle_joint"]
    assert robot.joint("a_finger_joint").kind == "mimic"
    assert robot.joint("c_tip_joint").mimic_of == "b_finger_joint"
    assert_kinematics_match(robot, ["a_finger", "b_finger", "c_tip"], seeds=range(3))
    assert_time_variation_matches(robot, ["a_finger", "c_tip"], seeds=range(2))


def test_frames_keep_their_indices_and_names(tmp_path) -> None:
    """Only joint indices move: every frame keeps Pinocchio's index, name and parent joint."""
    full = pin.buildModelFromXML(SIBLINGS)
    description = load_description(LoadOptions(str(_write(tmp_path, SIBLINGS))))
    model = build_mimic_model(full, description.joints).model
    assert [f.name for f in model.frames] == [f.name for f in full.frames]
    for mine, theirs in zip(model.frames, full.frames, strict=True):
        assert model.names[mine.parentJoint] == full.names[theirs.parentJoint]
        assert mine.parentFrame == theirs.parentFrame and mine.type == theirs.type
        assert mine.placement.isApprox(theirs.placement, 0.0)
    assert sorted(model.names) == sorted(full.names)


# joint_3 (revolute) drives a continuous lever (the ABB parallelogram), and a continuous wheel
# drives a revolute follower; the unaligned axes take the other joint model branch.
CONTINUOUS = urdf(
    joint("joint_3", "base", "arm", axis="0 1 0"),
    joint(
        "lever_joint",
        "base",
        "lever",
        kind="continuous",
        xyz="0.1 0 0.1",
        axis="0 1 0",
        mimic=("joint_3", -1.0, 0.0),
    ),
    joint(
        "skew_lever_joint",
        "arm",
        "skew_lever",
        kind="continuous",
        axis="0 0.6 0.8",
        mimic=("joint_3", 0.5, 0.2),
    ),
    joint("wheel_joint", "arm", "wheel", kind="continuous", xyz="0 0.1 0.2", axis="1 0 0"),
    joint(
        "follower_joint",
        "wheel",
        "follower",
        xyz="0 0 0.05",
        axis="1 0 0",
        mimic=("wheel_joint", 2.0, 0.1),
    ),
    joint(
        "skew_follower_joint",
        "wheel",
        "skew_follower",
        xyz="0 0.05 0",
        axis="0.8 0.6 0",
        mimic=("wheel_joint", -0.5, 0.0),
    ),
)


def test_continuous_and_revolute_mimic_each_other(tmp_path) -> None:
    _pinocchio_refuses(CONTINUOUS)
    robot = load_robot(LoadOptions(str(_write(tmp_path, CONTINUOUS))))
    assert set(_decisions(robot).values()) == {None}
    assert robot.velocity_labels() == ["joint_3", "wheel_joint"]
    assert robot.configuration_labels() == ["joint_3", "wheel_joint:cos", "wheel_joint:sin"]
    links = ["lever", "skew_lever", "follower", "skew_follower"]
    assert_kinematics_match(robot, links, seeds=range(3))
    assert_time_variation_matches(robot, links, seeds=range(2))


def test_a_mimic_of_a_mimic_is_composed_onto_the_independent_joint() -> None:
    """The Inspire-hand shape of Unitree G1/H1: distal = 2.4 intermediate + 0.05, and
    intermediate = 1.6 pitch, so distal = 3.84 pitch + 0.05."""
    _pinocchio_refuses(HAND.read_text())
    robot = load_robot(LoadOptions(str(HAND)))
    assert (robot.nq, robot.nv) == (3, 3)
    (distal,) = [d for d in robot.mimics if d.joint == "L_thumb_distal_joint"]
    assert distal.honoured and distal.target == "L_thumb_intermediate_joint"
    assert distal.root == "L_thumb_proximal_pitch_joint"
    assert distal.root_multiplier == pytest.approx(3.84, abs=1e-15)
    assert distal.root_offset == pytest.approx(0.05, abs=1e-15)
    assert_kinematics_match(robot, ["L_thumb_tip", "L_index_tip"], seeds=range(3))
    assert_time_variation_matches(robot, ["L_thumb_tip", "L_index_tip"], seeds=range(2))
    with pytest.raises(ConfigurationError, match="set 'L_thumb_proximal_pitch_joint' instead"):
        from_joint_values(robot, {"L_thumb_distal_joint": 0.1}, degrees=False)


def test_the_hand_chain_prints_the_composed_coupling(tmp_path) -> None:
    run = run_jacob(["inspect", HAND, "--json"])
    assert run.code == 0 and run.stderr == ""
    entries = {m["joint"]: m for m in run.json()["model"]["mimic_joints"]}
    distal = entries["L_thumb_distal_joint"]
    assert (distal["target"], distal["root"], distal["honoured"]) == (
        "L_thumb_intermediate_joint",
        "L_thumb_proximal_pitch_joint",
        True,
    )
    table = run_jacob(["inspect", HAND]).stdout
    assert (
        "= 2.4 * L_thumb_intermediate_joint + 0.05 = 3.84 * L_thumb_proximal_pitch_joint" in table
    )


def _unhonourable() -> str:
    return urdf(
        # upper_joint follows lower_joint, which is below it: never honourable.
        joint("upper_joint", "base", "upper", mimic=("lower_joint", 1.0, 0.0)),
        joint("lower_joint", "upper", "lower", axis="0 1 0"),
        # a prismatic slider cannot follow a continuous wheel's (cos, sin) pair.
        joint("wheel_joint", "base", "wheel", kind="continuous", axis="1 0 0"),
        joint(
            "slider_joint", "wheel", "slider", kind="prismatic", mimic=("wheel_joint", 0.01, 0.0)
        ),
        # a cycle (J119) with a follower outside it: the follower follows cycle_a, now free.
        joint("cycle_a_joint", "base", "cycle_a", mimic=("cycle_b_joint", 1.0, 0.0)),
        joint("cycle_b_joint", "cycle_a", "cycle_b", mimic=("cycle_a_joint", 1.0, 0.0)),
        joint("follower_joint", "cycle_b", "follower", mimic=("cycle_a_joint", 2.0, 0.0)),
        # a missing target (J116) next to an honoured mimic.
        joint("lost_joint", "base", "lost", mimic=("no_such_joint", 1.0, 0.0)),
        joint("driver_joint", "base", "driver", axis="1 0 0"),
        joint("driven_joint", "driver", "driven", mimic=("driver_joint", -1.0, 0.3)),
        # a fixed joint with a <mimic> moves nothing: no decision at all.
        joint("bracket_joint", "base", "bracket", kind="fixed", mimic=("driver_joint", 1.0, 0.0)),
    )


def test_only_what_cannot_be_honoured_stays_independent(tmp_path) -> None:
    robot = load_robot(LoadOptions(str(_write(tmp_path, _unhonourable()))))
    reasons = _decisions(robot)
    assert set(reasons) == {
        "upper_joint",
        "slider_joint",
        "cycle_a_joint",
        "cycle_b_joint",
        "follower_joint",
        "lost_joint",
        "driven_joint",
    }
    assert "which is below it in the kinematic tree" in reasons["upper_joint"]
    assert "cannot drive a prismatic joint from a continuous joint" in reasons["slider_joint"]
    cycle = "it is part of the mimic cycle cycle_a_joint -> cycle_b_joint -> cycle_a_joint"
    assert reasons["cycle_a_joint"] == reasons["cycle_b_joint"] == cycle
    assert reasons["lost_joint"] == "it mimics 'no_such_joint', which is not a joint of this file"
    assert reasons["follower_joint"] is None and reasons["driven_joint"] is None
    # 10 moving joints, 2 honoured mimics.
    assert robot.nv == 8
    links = ["upper", "lower", "slider", "follower", "lost", "driven"]
    assert_kinematics_match(robot, links, seeds=range(2))
    assert_time_variation_matches(robot, ["follower", "driven"], seeds=range(2))


def test_two_mimics_needing_opposite_branch_orders_keep_the_first(tmp_path) -> None:
    text = urdf(
        joint("p_joint", "base", "p"),
        joint("p_tip_joint", "p", "p_tip", mimic=("q_joint", 1.0, 0.0)),
        joint("q_joint", "base", "q", axis="1 0 0"),
        joint("q_tip_joint", "q", "q_tip", mimic=("p_joint", 1.0, 0.0)),
    )
    robot = load_robot(LoadOptions(str(_write(tmp_path, text))))
    reasons = _decisions(robot)
    assert reasons["p_tip_joint"] is None
    assert "another mimic needs the opposite order" in reasons["q_tip_joint"]
    assert_kinematics_match(robot, ["p_tip", "q_tip"], seeds=range(2))


def test_j132_names_each_independent_joint_and_its_reason(tmp_path) -> None:
    text = urdf(
        joint("upper_joint", "base", "upper", mimic=("lower_joint", 1.0, 0.0)),
        joint("lower_joint", "upper", "lower", axis="0 1 0"),
        joint("wheel_joint", "base", "wheel", kind="continuous", axis="1 0 0"),
        joint(
            "slider_joint", "wheel", "slider", kind="prismatic", mimic=("wheel_joint", 0.01, 0.0)
        ),
        joint("driven_joint", "lower", "driven", mimic=("wheel_joint", 2.0, 0.0)),
    )
    run = run_jacob(["check", _write(tmp_path, text), "--select", "J132", "--format", "json"])
    findings = run.json()["result"]["files"][0]["findings"]
    assert [(f["location"]["name"], f["severity"]) for f in findings] == [
        ("upper_joint", "warning"),
        ("slider_joint", "warning"),
    ]
    upper, slider = findings
    assert upper["message"] == (
        "joint 'upper_joint' mimics 'lower_joint' but is an independent degree of freedom "
        "(it follows 'lower_joint', which is below it in the kinematic tree: Pinocchio needs a "
        "mimic joint after the joint it follows; nv = 4)"
    )
    assert slider["data"]["reason"] == (
        "it follows continuous joint 'wheel_joint': Pinocchio cannot drive a prismatic joint "
        "from a continuous joint's angle"
    )
    clean = run_jacob(["check", HAND, "--select", "J132", "--format", "json"])
    assert clean.json()["result"]["files"][0]["findings"] == []
    asked = run_jacob(["check", HAND, "--select", "J132", "--no-mimic", "--format", "json"])
    infos = asked.json()["result"]["files"][0]["findings"]
    assert [(f["location"]["name"], f["severity"]) for f in infos] == [
        ("L_thumb_intermediate_joint", "info"),
        ("L_thumb_distal_joint", "info"),
        ("L_index_intermediate_joint", "info"),
    ]
    assert {f["data"]["reason"] for f in infos} == {"--no-mimic was given"}


@pytest.mark.parametrize(
    "path",
    [
        "erd:panda_description/urdf/panda.urdf",
        "erd:pr2_description/urdf/pr2.urdf",
        "erd:baxter_description/urdf/baxter.urdf",
        "sample:gripper_mimic.urdf",
    ],
)
def test_the_model_equals_pinocchios_wherever_its_parser_accepts_the_mimics(path) -> None:
    """Same joints, indices, placements, inertias, limits and frames: Model ``==``."""
    source = erd(path[4:]) if path.startswith("erd:") else SAMPLES / path[7:]
    description = load_description(LoadOptions(str(source)))
    full = pin.buildModelFromXML(description.urdf_text)
    reference = pin.buildModelFromXML(description.urdf_text, mimic=True)
    built = build_mimic_model(full, description.joints)
    assert all(d.honoured for d in built.decisions)
    assert built.model == reference
    assert full == pin.buildModelFromXML(description.urdf_text)  # the input is not modified


# ----- dJ/dt on mimic models --------------------------------------------------------------

L1, L2, L3, K, OFFSET = 1.0, 0.5, 0.25, -2.0, 0.3
PLANAR_MIMIC = urdf(
    joint("joint1", "base", "link1", xyz="0 0 0"),
    joint("joint2", "link1", "link2", xyz=f"{L1} 0 0", mimic=("joint1", K, OFFSET)),
    joint("joint3", "link2", "link3", xyz=f"{L2} 0 0"),
    joint("tip_joint", "link3", "tip", kind="fixed", xyz=f"{L3} 0 0"),
    name="planar_3r_mimic",
)
"""The planar 3R arm with joint2 = K joint1 + OFFSET: nv = 2 (joint1, joint3)."""


def _planar_closed_form(q1: float, q3: float, w1: float, w3: float) -> np.ndarray:
    """LWA dJ/dt of the tip: link angles phi = (a, (1+K) a + o, (1+K) a + o + b)."""
    phi = (q1, (1 + K) * q1 + OFFSET, (1 + K) * q1 + OFFSET + q3)
    rates = (w1, (1 + K) * w1, (1 + K) * w1 + w3)
    lengths, gains = (L1, L2, L3), (1.0, 1 + K, 1 + K)

    def d_unit_dt(angle: float, rate: float) -> np.ndarray:  # d/dt (-sin, cos)
        return -rate * np.array([math.cos(angle), math.sin(angle), 0.0])

    column_1 = sum(
        g * length * d_unit_dt(a, r)
        for g, length, a, r in zip(gains, lengths, phi, rates, strict=True)
    )
    column_3 = L3 * d_unit_dt(phi[2], rates[2])
    return np.vstack([np.column_stack([column_1, column_3]), np.zeros((3, 2))])


@pytest.mark.parametrize(("q", "w"), [((0.4, -0.7), (0.9, 1.3)), ((1.9, 1.2), (-1.7, 0.4))])
def test_planar_mimic_time_variation_matches_its_closed_form(tmp_path, q, w) -> None:
    path = _write(tmp_path, PLANAR_MIMIC)
    robot = load_robot(LoadOptions(str(path)))
    assert robot.velocity_labels() == ["joint1", "joint3"]
    frame = robot.frame("tip")
    qv, wv = np.array(q), np.array(w)
    expected = _planar_closed_form(*q, *w)
    djac = robot.frame_jacobian_time_variation(qv, wv, frame, Reference.LOCAL_WORLD_ALIGNED)
    np.testing.assert_allclose(djac, expected, atol=1e-12)
    # The premise: Pinocchio's own time variation on the same mimic model is wrong here.
    data = robot.model.createData()
    pin.computeJointJacobiansTimeVariation(robot.model, data, qv, wv)
    theirs = pin.getFrameJacobianTimeVariation(
        robot.model, data, frame.frame_id, pin.LOCAL_WORLD_ALIGNED
    )
    assert np.abs(theirs - expected).max() > 0.1
    joints = ["--joint", f"joint1={q[0]!r}", "--joint", f"joint3={q[1]!r}"]
    run = run_jacob(
        ["inspect", path, "-f", "tip", *joints, "--qdot", f"{w[0]!r},{w[1]!r}", "--json"]
    )
    assert run.code == 0 and run.json()["warnings"] == []
    motion = run.json()["result"]["evaluations"][0]["motion"]
    np.testing.assert_allclose(motion["jacobian_time_variation"]["data"], expected, atol=1e-12)
    np.testing.assert_allclose(motion["bias_acceleration"], expected @ wv, atol=1e-12)


def test_fd_check_and_j206_pass_on_mimic_models(tmp_path) -> None:
    """Also yourdfpy's FK (--cross-parser) follows the same mimics: the hand's chain composed,
    the unhonourable file's independent joints free."""
    path = _write(tmp_path, PLANAR_MIMIC)
    partial = _write(tmp_path, _unhonourable(), "partial.urdf")
    cases = ((path, "tip"), (HAND, "L_thumb_tip"), (HAND, "L_index_tip"), (partial, "follower"))
    for robot_path, frame in cases:
        run = run_jacob(["fd-check", robot_path, "-f", frame, "--cross-parser", "--json"])
        assert run.code == 0, run.stdout
        result = run.json()["result"]
        checks = {c["name"]: c for c in result["checks"]}
        assert checks["time-variation"]["passed"] is True
        assert result["cross_parser"]["passed"] and result["cross_parser"]["mimic_followed"]
        if robot_path == partial:
            continue  # its J116/J119 errors stop check before the model rules
        check = run_jacob(["check", robot_path, "--select", "J206", "--format", "json"])
        assert check.code == 0
        assert check.json()["result"]["files"][0]["findings"] == []


def test_a_three_link_chain_composes_multipliers_and_offsets() -> None:
    """d = 0.5 c - 0.1, c = 3 b + 0.2, b = -2 a + 0.3: d = -3 a + 0.45 (and the plan keeps the
    file's order)."""
    from jacobcli.loading.description import UrdfJoint, UrdfMimic
    from jacobcli.loading.mimic_plan import plan_mimics

    def revolute(name: str, mimic: UrdfMimic | None = None) -> UrdfJoint:
        return UrdfJoint(name, "revolute", "p", "c", None, mimic=mimic)

    joints = [
        revolute("d", UrdfMimic("c", 0.5, -0.1)),
        revolute("a"),
        revolute("c", UrdfMimic("b", 3.0, 0.2)),
        revolute("b", UrdfMimic("a", -2.0, 0.3)),
    ]
    decisions = plan_mimics(joints)
    assert [d.joint for d in decisions] == ["d", "c", "b"]
    composed = {d.joint: (d.root, d.root_multiplier, d.root_offset) for d in decisions}
    assert composed["b"] == ("a", -2.0, 0.3)
    assert composed["c"] == ("a", -6.0, pytest.approx(1.1, abs=1e-15))
    assert composed["d"] == ("a", -3.0, pytest.approx(0.45, abs=1e-15))
    freed = plan_mimics(joints, {"c": "asked"})
    by_joint = {d.joint: d for d in freed}
    assert by_joint["c"].reason == "asked" and by_joint["d"].root == "c"
    assert (by_joint["d"].root_multiplier, by_joint["d"].root_offset) == (0.5, -0.1)
