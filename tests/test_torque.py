"""jacob torque: tau = J^T w by hand on the 2R arm, RNEA with external forces, effort flags."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest
from conftest import SAMPLES, erd, validate_output

from jacobcli.commands.torque import missing_inertia_links, torque_at, torque_report
from jacobcli.kinematics.configuration import Configuration
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot

LWA = Reference.LOCAL_WORLD_ALIGNED


def load(path) -> object:
    return load_robot(LoadOptions(location=str(path)))


@pytest.fixture(scope="module")
def planar():
    return load(SAMPLES / "planar_2r.urdf")


@pytest.mark.parametrize("q", [(0.0, 0.0), (0.4, -1.1), (2.0, 0.7)])
def test_planar_tip_force_matches_the_hand_formula(planar, q) -> None:
    fx, fy = 3.0, -7.0
    q1, q2 = q
    s1, c1, s12, c12 = math.sin(q1), math.cos(q1), math.sin(q1 + q2), math.cos(q1 + q2)
    expected = [
        -fx * (1.0 * s1 + 0.5 * s12) + fy * (1.0 * c1 + 0.5 * c12),
        -fx * 0.5 * s12 + fy * 0.5 * c12,
    ]
    e = torque_at(planar, planar.frame("tip"), LWA, np.array(q), np.array([fx, fy, 0, 0, 0, 0]))
    np.testing.assert_allclose(e.from_wrench, expected, atol=1e-12)
    assert e.gravity is None


def _rnea_with_wrench(robot, frame, reference, q, wrench):
    """Pinocchio RNEA at rest with the environment pushing back (-w) on the frame's joint."""
    model, data = robot.model, robot.model.createData()
    placement = robot.frame_placement(q, frame)
    force = pin.Force(np.asarray(wrench[:3]), np.asarray(wrench[3:]))
    if reference is Reference.LOCAL:
        local = force
    elif reference is Reference.LOCAL_WORLD_ALIGNED:
        local = pin.SE3(placement.rotation, np.zeros(3)).actInv(force)
    else:
        local = placement.actInv(force)
    frame_model = model.frames[frame.frame_id]
    fext = [pin.Force.Zero() for _ in range(model.njoints)]
    fext[frame_model.parentJoint] = -frame_model.placement.act(local)
    zeros = np.zeros(model.nv)
    return np.asarray(pin.rnea(model, data, q, zeros, zeros, fext))


@pytest.mark.parametrize("reference", list(Reference))
def test_gravity_plus_wrench_matches_rnea_with_external_force(reference) -> None:
    robot = load(SAMPLES / "arm7.urdf")
    frame = robot.frame("tcp")
    q = np.array([0.3, -0.7, 0.5, 1.1, -0.4, 0.8, 0.2])
    wrench = np.array([4.0, -2.0, 9.0, 0.3, -0.5, 0.7])
    e = torque_at(robot, frame, reference, q, wrench, gravity=True)
    np.testing.assert_allclose(
        e.total, _rnea_with_wrench(robot, frame, reference, q, wrench), atol=1e-9
    )
    zeros = np.zeros(robot.nv)
    np.testing.assert_allclose(
        e.gravity, pin.rnea(robot.model, robot.model.createData(), q, zeros, zeros), atol=1e-9
    )
    assert np.linalg.norm(e.gravity) > 1.0


def test_ur5_gravity_matches_rnea_and_is_reported_per_joint() -> None:
    robot = load(erd("ur_description/urdf/ur5_robot.urdf"))
    frame = robot.frame("tool0")
    q = np.array([0.0, -0.5, 0.8, 0.0, 1.0, 0.0])
    wrench = np.array([0.0, 0.0, -20.0, 0.0, 0.0, 0.0])  # pushing down on a table
    e = torque_at(robot, frame, LWA, q, wrench, gravity=True)
    np.testing.assert_allclose(e.total, _rnea_with_wrench(robot, frame, LWA, q, wrench), atol=1e-9)


def test_effort_ratio_flags_the_joint_with_the_small_limit(planar) -> None:
    # q2 = pi/2: tau1 = tau2 = -0.5 fx; limits 50 and 20
    e = torque_at(
        planar,
        planar.frame("tip"),
        LWA,
        np.array([0.0, math.pi / 2]),
        np.array([-45.0, 0, 0, 0, 0, 0]),
    )
    np.testing.assert_allclose(e.total, [22.5, 22.5], atol=1e-9)
    np.testing.assert_allclose(e.ratios, [22.5 / 50, 22.5 / 20])
    assert e.over_limit == ("joint2",)


def test_worst_case_over_configurations(planar) -> None:
    frame = planar.frame("tip")
    configurations = [
        Configuration(f"c{i}", np.array([0.0, a])) for i, a in enumerate((0.0, 1.0, 2.0))
    ]
    report = torque_report(planar, frame, LWA, configurations, [0, 10.0, 0, 0, 0, 0])
    assert report.worst is not None
    joint1 = report.worst[0]
    tau1 = [10.0 * (1.0 + 0.5 * math.cos(a)) for a in (0.0, 1.0, 2.0)]
    assert joint1.max_abs_torque == pytest.approx(max(tau1)) and joint1.label == "c0"
    assert joint1.ratio == pytest.approx(max(tau1) / 50) and joint1.unit == "N m"


def test_missing_inertia_is_detected(tmp_path) -> None:
    text = (SAMPLES / "planar_2r.urdf").read_text()
    start = text.index("<inertial>", text.index('<link name="link2">'))
    end = text.index("</inertial>", start) + len("</inertial>")
    path = tmp_path / "no_inertia.urdf"
    path.write_text(text[:start] + text[end:])
    robot = load(path)
    assert missing_inertia_links(robot) == ("link2",)
    assert missing_inertia_links(load(SAMPLES / "planar_2r.urdf")) == ()
    assert missing_inertia_links(load(SAMPLES / "arm7.urdf")) == ()  # tcp: a marker frame


def test_prismatic_columns_are_in_newtons() -> None:
    robot = load(SAMPLES / "gripper_mimic.urdf")
    report = torque_report(
        robot,
        robot.frame("tcp"),
        LWA,
        [Configuration("n", np.asarray(pin.neutral(robot.model)))],
        [1.0, 0, 0, 0, 0, 0],
    )
    units = dict(zip(report.columns.labels, report.columns.effort_units, strict=True))
    assert units["left_finger_joint"] == "N" and units["yaw_joint"] == "N m"


def test_cli_json_gate_and_warnings(jacob, output_schema, tmp_path) -> None:
    args = [
        "torque",
        SAMPLES / "planar_2r.urdf",
        "-f",
        "tip",
        "--joint",
        "joint2=1.5707963",
        "--wrench",
        "-45,0,0,0,0,0",
    ]
    run = jacob([*args, "--json", "--samples", "2"])
    assert run.code == 0, run.stderr
    document = run.json()
    validate_output(document, output_schema)
    first = document["result"]["evaluations"][0]
    assert [j["over_limit"] for j in first["joints"]] == [False, True]
    assert first["joints"][1]["ratio"] == pytest.approx(22.5 / 20, rel=1e-6)
    assert len(document["result"]["evaluations"]) == 3 and document["result"]["worst"]
    assert "effort limit" in run.stderr
    assert jacob([*args, "--fail-over-limit"]).code == 1
    assert jacob([*args, "--wrench", "1,2"]).code == 2
    text = (SAMPLES / "planar_2r.urdf").read_text()
    start = text.index("<inertial>", text.index('<link name="link1">'))
    end = text.index("</inertial>", start) + len("</inertial>")
    path = tmp_path / "bare.urdf"
    path.write_text(text[:start] + text[end:])
    bare = jacob(["torque", path, "-f", "tip", "--gravity"])
    assert bare.code == 0 and "link1" in bare.stderr and "inertial" in bare.stderr
