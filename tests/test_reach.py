"""jacob inspect --reach: closed forms (planar 2R, a Cartesian gantry), independent forward
kinematics on the same seeded samples, base-relative positions, reproducibility, the CLI."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import SAMPLES, erd, validate_output
from independent_kinematics import IndependentKinematics

from jacobcli.commands.reach import reach_report
from jacobcli.kinematics.configuration import random_configuration, sampling_plan
from jacobcli.loading.loader import LoadOptions, load_robot
from jacobcli.numerics.workspace import distance_summary


def load(path, **options):
    return load_robot(LoadOptions(location=str(path), **options))


def test_planar_2r_reach_approaches_l1_plus_l2_and_follows_the_closed_form() -> None:
    robot = load(SAMPLES / "planar_2r.urdf")
    report = reach_report(robot, robot.frame("tip"), 5000, seed=7)
    s = report.summary
    assert 1.5 - 1e-3 < s.maximum <= 1.5 + 1e-12  # l1 + l2, approached from below
    assert 0.5 - 1e-12 <= s.minimum < 0.5 + 1e-3  # l1 - l2
    # d = sqrt(l1^2 + l2^2 + 2 l1 l2 cos q2) with q2 uniform in [-pi, pi]:
    # P(d <= x) = 1 - arccos(x^2 - 1.25) / pi, so the p-quantile is sqrt(1.25 + cos(pi (1 - p)))
    for p, distance in s.percentiles:
        expected = math.sqrt(1.25 + math.cos(math.pi * (1 - p / 100)))
        assert distance == pytest.approx(expected, abs=0.03), p
    q2 = report.farthest_q[1]
    assert abs(q2) < 0.05  # stretched out
    np.testing.assert_allclose(s.box_min[:2], [-1.5, -1.5], atol=0.02)
    np.testing.assert_allclose(s.box_max[:2], [1.5, 1.5], atol=0.02)
    assert s.box_min[2] == s.box_max[2] == 0.0


def test_prismatic_gantry_box_and_corner() -> None:
    robot = load(SAMPLES / "cartesian_gantry.urdf")
    s = reach_report(robot, robot.frame("tool"), 4000, seed=0).summary
    np.testing.assert_allclose(s.box_min, [0.0, -0.3, 0.05], atol=3e-3)
    np.testing.assert_allclose(s.box_max, [0.8, 0.3, 0.45], atol=3e-3)
    assert np.all(s.box_min >= [0.0, -0.3, 0.05]) and np.all(s.box_max <= [0.8, 0.3, 0.45])
    corner = math.sqrt(0.8**2 + 0.3**2 + 0.45**2)
    assert corner - 0.05 < s.maximum <= corner
    assert s.minimum >= 0.05  # the tool never gets closer than the lowest ram position


@pytest.mark.parametrize(
    ("path", "frame"),
    [
        ("panda_description/urdf/panda.urdf", "panda_hand"),
        ("ur_description/urdf/ur5_robot.urdf", "tool0"),
        ("tiago_description/robots/tiago.urdf", "arm_tool_link"),
        (SAMPLES / "arm7.urdf", "tcp"),
    ],
)
def test_reach_equals_independent_forward_kinematics_on_the_same_samples(path, frame) -> None:
    path = path if not isinstance(path, str) else erd(path)
    robot = load(path)
    report = reach_report(robot, robot.frame(frame), 300, seed=11)
    rng = np.random.default_rng(11)  # the same draws, placed by the second implementation
    plan = sampling_plan(robot)
    independent = IndependentKinematics(path)
    points = []
    for _ in range(300):
        q = random_configuration(robot, rng, plan)
        values = {j.name: float(q[j.idx_q]) for j in robot.joints if j.nq == 1}
        _, position, _ = independent.placement_and_jacobian(frame, values, independent.actuated())
        points.append(position)
    expected = distance_summary(np.array(points))
    s = report.summary
    assert s.maximum == pytest.approx(expected.maximum, abs=1e-9)
    assert s.farthest == expected.farthest
    for (p, d), (_, e) in zip(s.percentiles, expected.percentiles, strict=True):
        assert d == pytest.approx(e, abs=1e-9), p
    np.testing.assert_allclose(s.box_min, expected.box_min, atol=1e-9)
    np.testing.assert_allclose(s.box_max, expected.box_max, atol=1e-9)


def test_reach_is_measured_from_the_base_even_when_it_floats() -> None:
    robot = load(SAMPLES / "planar_2r.urdf", root_joint="free-flyer")
    s = reach_report(robot, robot.frame("tip"), 3000, seed=2).summary
    assert 1.49 < s.maximum <= 1.5 + 1e-9 and s.minimum >= 0.5 - 1e-9


def test_reach_is_reproducible_and_seeded() -> None:
    robot = load(SAMPLES / "arm7.urdf")
    frame = robot.frame("tcp")
    first, again = (reach_report(robot, frame, 200, seed=5).summary for _ in range(2))
    assert first.percentiles == again.percentiles and first.maximum == again.maximum
    np.testing.assert_array_equal(first.box_min, again.box_min)
    assert reach_report(robot, frame, 200, seed=6).summary.maximum != first.maximum


def test_cli_reach(jacob, output_schema) -> None:
    args = ["inspect", SAMPLES / "planar_2r.urdf", "-f", "tip", "--reach"]
    run = jacob([*args, "--reach-samples", "500", "--seed", "3", "--json"])
    assert run.code == 0, run.stderr
    document = run.json()
    validate_output(document, output_schema)
    reach = document["result"]["reach"]
    assert reach["samples"] == 500 and reach["seed"] == 3 and reach["base"] == "base_link"
    assert 1.49 < reach["max_distance"] <= 1.5
    assert [p["percentile"] for p in reach["percentiles"]] == [1, 5, 25, 50, 75, 95, 99]
    assert document["settings"] == {"reach_samples": 500, "seed": 3}
    assert jacob([*args, "--reach-samples", "500", "--seed", "3", "--json"]).json() == document
    table = jacob([*args, "--reach-samples", "500"])
    assert table.code == 0 and "Reach of tip from base_link over 500 seeded samples" in table.stdout
    assert jacob([*args, "--reach-samples", "0"]).code == 2
    several_leaves = jacob(["inspect", SAMPLES / "gripper_mimic.urdf", "--reach"])
    assert several_leaves.code == 2 and "--frame is required" in several_leaves.stderr
    planar = jacob(
        ["inspect", SAMPLES / "mobile_base_planar.urdf", "-f", "tool", "--reach", "--json"]
    )
    assert planar.code == 0 and "sampled in a window" in planar.stderr
    assert planar.json()["result"]["reach"]["windowed_joints"]
