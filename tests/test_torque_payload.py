"""jacob torque --payload / --capacity: closed forms on a vertical 2R arm, RNEA with the payload
as a body, the capacity as the exact bound, and the remedies solved backwards."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest
from conftest import SAMPLES, erd, validate_output

from jacobcli.commands.torque import Payload, torque_at
from jacobcli.commands.torque_capacity import capacity_report
from jacobcli.kinematics.configuration import Configuration
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot
from jacobcli.numerics import statics

G = 9.81
L1, L2, M1, M2 = 1.0, 0.5, 2.0, 1.0
LIMITS = (60.0, 20.0)


def load(path):
    return load_robot(LoadOptions(location=str(path)))


@pytest.fixture(scope="module")
def vertical():
    return load(SAMPLES / "vertical_2r.urdf")


def closed_form(q, mass=0.0, com=(0.0, 0.0, 0.0)):
    """Holding torques (g(q) and the payload's) of the vertical 2R arm, by hand.

    Link frames rotate about -y: x -> (cos t, 0, sin t), z -> (-sin t, 0, cos t); the lever of
    a weight about a joint is its horizontal (world x) distance from it.
    """
    q1, q2 = q
    c1, c12, s12 = math.cos(q1), math.cos(q1 + q2), math.sin(q1 + q2)
    gravity = [
        G * (M1 * L1 / 2 * c1 + M2 * (L1 * c1 + L2 / 2 * c12)),
        G * M2 * L2 / 2 * c12,
    ]
    x_payload = L1 * c1 + L2 * c12 + com[0] * c12 - com[2] * s12
    payload = [G * mass * x_payload, G * mass * (x_payload - L1 * c1)]
    return np.array(gravity), np.array(payload)


QS = [(0.0, 0.0), (0.4, -1.1), (2.0, 0.7), (-0.8, 2.5)]


@pytest.mark.parametrize("reference", list(Reference))
@pytest.mark.parametrize("q", QS)
def test_payload_torque_matches_the_hand_formula(vertical, q, reference) -> None:
    com = (0.2, 0.3, -0.15)  # y is along the joint axes: it moves no lever
    payload = Payload(2.5, np.array(com))
    e = torque_at(
        vertical, vertical.frame("tip"), reference, np.array(q), np.zeros(6),
        gravity=True, payload=payload,
    )  # fmt: skip
    gravity, from_payload = closed_form(q, 2.5, com)
    np.testing.assert_allclose(e.gravity, gravity, atol=1e-9)
    np.testing.assert_allclose(e.from_payload, from_payload, atol=1e-9)
    np.testing.assert_allclose(e.total, gravity + from_payload, atol=1e-9)


def _rnea_with_payload_body(robot, frame, q, mass, com):
    """Pinocchio RNEA at rest on a copy of the model carrying the payload as a point-mass body."""
    model = robot.model.copy()
    f = model.frames[frame.frame_id]
    placement = f.placement * pin.SE3(np.eye(3), np.asarray(com, dtype=float))
    model.appendBodyToJoint(
        f.parentJoint, pin.Inertia(mass, np.zeros(3), np.zeros((3, 3))), placement
    )
    zeros = np.zeros(model.nv)
    return np.asarray(pin.rnea(model, model.createData(), q, zeros, zeros))


@pytest.mark.parametrize(
    ("path", "frame"),
    [
        (SAMPLES / "arm7.urdf", "tcp"),
        (SAMPLES / "vertical_2r.urdf", "tip"),
        ("ur_description/urdf/ur5_robot.urdf", "tool0"),
        ("panda_description/urdf/panda.urdf", "panda_hand"),
    ],
)
def test_gravity_plus_payload_equals_rnea_with_the_payload_as_a_body(path, frame) -> None:
    robot = load(path if not isinstance(path, str) else erd(path))
    ref = robot.frame(frame)
    rng = np.random.default_rng(3)
    for _ in range(4):
        q = pin.randomConfiguration(robot.model, -np.ones(robot.nq), np.ones(robot.nq))
        com = rng.normal(scale=0.1, size=3)
        for reference in Reference:
            e = torque_at(
                robot, ref, reference, q, np.zeros(6), gravity=True, payload=Payload(3.0, com)
            )
            np.testing.assert_allclose(
                e.total, _rnea_with_payload_body(robot, ref, q, 3.0, com), atol=1e-9
            )


def test_tiago_arm_3_zero_pose_gravity_agrees_with_rnea() -> None:
    robot = load(erd("tiago_description/robots/tiago.urdf"))
    q = np.asarray(pin.neutral(robot.model))
    e = torque_at(
        robot, robot.frame("arm_tool_link"), Reference.LOCAL, q, np.zeros(6), gravity=True
    )
    zeros = np.zeros(robot.nv)
    rnea = np.asarray(pin.rnea(robot.model, robot.model.createData(), q, zeros, zeros))
    index = robot.joint("arm_3_joint").idx_v
    assert e.total[index] == pytest.approx(rnea[index], abs=1e-9)
    assert abs(e.total[index]) < 0.1  # a centimetre-scale lever, not tens of N m
    np.testing.assert_allclose(e.total, rnea, atol=1e-9)


def _capacity_by_hand(q):
    gravity, per_kg = closed_form(q, 1.0)
    bounds = [(LIMITS[i] - gravity[i]) / per_kg[i] for i in range(2)]
    return min(bounds), int(np.argmin(bounds))


def test_capacity_equals_the_closed_form_per_configuration(vertical) -> None:
    qs = [(0.0, 0.0), (math.pi / 2, -math.pi / 2), (0.3, 0.4), (-0.5, 0.2)]
    configurations = [Configuration(f"c{i}", np.array(q)) for i, q in enumerate(qs)]
    report = capacity_report(vertical, vertical.frame("tip"), configurations)
    for c, q in zip(report.per_configuration, qs, strict=True):
        bound, joint = _capacity_by_hand(q)
        assert c.capacity == pytest.approx(bound, rel=1e-9)
        assert c.limiting_joint == ("joint1", "joint2")[joint]
    # arm horizontal: joint1 holds (60 - 2.25 g) / 1.5 g; arm up with the forearm level: joint2
    assert report.per_configuration[0].capacity == pytest.approx((60 - 2.25 * G) / (1.5 * G))
    assert report.per_configuration[1].limiting_joint == "joint2"
    assert report.capacity == pytest.approx((60 - 2.25 * G) / (1.5 * G))
    assert (report.limiting_joint, report.label) == ("joint1", "c0")
    joint2 = report.per_joint[1]
    assert joint2.capacity == pytest.approx((20 - 0.25 * G) / (0.5 * G)) and joint2.label in (
        "c0",
        "c1",
    )
    assert report.per_joint[0].moment_arm == pytest.approx(1.5)


@pytest.mark.parametrize(
    ("path", "frame"),
    [
        ("ur_description/urdf/ur5_robot.urdf", "tool0"),
        ("panda_description/urdf/panda.urdf", "panda_hand"),
        ("tiago_description/robots/tiago.urdf", "arm_tool_link"),
    ],
)
def test_capacity_is_the_exact_bound_on_real_arms(path, frame) -> None:
    robot = load(erd(path))
    ref = robot.frame(frame)
    rng = np.random.default_rng(1)
    from jacobcli.kinematics.configuration import random_configuration, sampling_plan

    plan = sampling_plan(robot)
    configurations = [
        Configuration(f"r{i}", random_configuration(robot, rng, plan)) for i in range(20)
    ]
    com = np.array([0.0, 0.0, 0.05])
    report = capacity_report(robot, ref, configurations, com)
    assert 0 < report.capacity < 1000 and report.limiting_joint is not None
    worst = next(c for c in configurations if c.label == report.label)
    at = torque_at(
        robot, ref, Reference.WORLD, worst.q, np.zeros(6), gravity=True,
        payload=Payload(report.capacity, com),
    )  # fmt: skip
    index = robot.velocity_labels().index(report.limiting_joint)
    assert at.ratios[index] == pytest.approx(1.0, rel=1e-9)
    assert np.nanmax(at.ratios) <= 1.0 + 1e-9 or any(
        c.over_own_weight for c in report.per_configuration
    )
    for c in configurations:  # every configuration holds the capacity (unless over already)
        e = torque_at(
            robot, ref, Reference.LOCAL, c.q, np.zeros(6), gravity=True,
            payload=Payload(report.capacity, com),
        )  # fmt: skip
        own = next(p for p in report.per_configuration if p.label == c.label).over_own_weight
        over = {robot.velocity_labels()[i] for i in np.flatnonzero(e.ratios > 1 + 1e-9)}
        assert over <= set(own)


def test_remedies_solved_backwards_load_the_joint_exactly_to_its_limit(vertical) -> None:
    configurations = [
        Configuration("flat", np.zeros(2)),
        Configuration("bent", np.array([0.3, 0.4])),
    ]
    report = capacity_report(vertical, vertical.frame("tip"), configurations, requested=4.0)
    remedies = {r.joint: r for r in report.remedies}
    assert set(remedies) == {"joint1", "joint2"}  # 4 kg > 2.58 (joint1) and 3.58 (joint2)
    gravity, from_payload = closed_form((0.0, 0.0), 4.0)
    assert remedies["joint1"].required_effort == pytest.approx(gravity[0] + from_payload[0])
    assert remedies["joint1"].label == "flat"
    assert remedies["joint1"].moment_arm == pytest.approx(1.5)
    # The payload moved to the fitting lever about joint2 (along the forearm) loads it to 20 N m
    arm = remedies["joint2"].fitting_moment_arm
    assert arm == pytest.approx((20 - 0.25 * G) / (4 * G))
    e = torque_at(
        vertical, vertical.frame("tip"), Reference.LOCAL, np.zeros(2), np.zeros(6),
        gravity=True, payload=Payload(4.0, np.array([arm - L2, 0.0, 0.0])),
    )  # fmt: skip
    assert e.total[1] == pytest.approx(20.0)
    assert (
        capacity_report(vertical, vertical.frame("tip"), configurations, requested=2.0).remedies
        == ()
    )


def test_payload_capacities_edge_cases() -> None:
    caps = statics.payload_capacities(
        np.array([10.0, -5.0, 3.0, 30.0, 1.0]),
        np.array([2.0, -1.0, 0.0, 1.0, 4.0]),
        np.array([20.0, 20.0, 5.0, 20.0, np.inf]),
    )
    assert caps[0] == pytest.approx(5.0)  # 10 + 2 m <= 20
    assert caps[1] == pytest.approx(15.0)  # |-5 - m| <= 20
    assert caps[2] == np.inf  # not loaded, holds itself
    assert caps[3] == 0.0  # over with no payload and loaded further
    assert caps[4] == np.inf  # no limit
    assert statics.payload_capacities([6.0], [0.0], [5.0])[0] == 0.0  # over, payload cannot help


def test_capacity_of_a_frame_no_limited_joint_carries_is_unbounded(vertical) -> None:
    flat = [Configuration("n", np.zeros(2))]
    report = capacity_report(vertical, vertical.frame("base_link"), flat)
    assert report.capacity == np.inf and report.limiting_joint is None and report.label is None
    assert all(j.capacity == np.inf for j in report.per_joint)


def test_cli_payload_and_capacity(jacob, output_schema) -> None:
    base = ["torque", SAMPLES / "vertical_2r.urdf", "-f", "tip"]
    run = jacob([*base, "--capacity", "--payload", "4", "--q", "0,0", "--json"])
    assert run.code == 0, run.stderr
    document = run.json()
    validate_output(document, output_schema)
    capacity = document["result"]["capacity"]
    assert capacity["capacity_kg"] == pytest.approx((60 - 2.25 * G) / (1.5 * G))
    assert capacity["limiting_joint"] == "joint1" and capacity["at"] == "q"
    assert [r["joint"] for r in capacity["remedies"]] == ["joint1", "joint2"]
    assert document["settings"]["payload"] == 4.0 and document["settings"]["gravity"] is True
    first = document["result"]["evaluations"][0]["joints"]
    assert first[1]["from_payload"] == pytest.approx(4 * G * 0.5)
    # --capacity samples 200 configurations when none is given; the seed makes it reproducible
    sampled = jacob([*base, "--capacity", "--json"]).json()
    assert len(sampled["result"]["capacity"]["per_configuration"]) == 201
    again = jacob([*base, "--capacity", "--json"]).json()
    assert sampled["result"]["capacity"] == again["result"]["capacity"]
    table = jacob([*base, "--capacity", "--payload", "4", "--q", "0,0"])
    assert "Payload capacity: 2.577 kg" in table.stdout and "moment arm <= 0.9666 m" in table.stdout
    assert jacob([*base, "--payload", "4", "--fail-over-limit", "--q", "0,0"]).code == 1
    for bad in (
        ["--payload", "-1"],
        ["--payload", "nan"],
        ["--payload", "1", "--payload-com", "1,2"],
        ["--payload-com", "0,0,1"],
        ["--payload", "1", "--payload-com", "a,b,c"],
    ):
        failed = jacob([*base, *bad])
        assert failed.code == 2 and "Traceback" not in failed.stderr, bad
