"""jacob ik-step: convergence (closed-form FK), DLS at a singularity, null space, limits."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import SAMPLES, validate_output

from jacobcli.commands.ik_step import IkSettings, PoseTarget, ik_run, ik_step, pose_error
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot
from jacobcli.numerics.tasks import make_task

LWA = Reference.LOCAL_WORLD_ALIGNED


@pytest.fixture(scope="module")
def planar():
    return load_robot(LoadOptions(location=str(SAMPLES / "planar_2r.urdf")))


@pytest.fixture(scope="module")
def arm7():
    return load_robot(LoadOptions(location=str(SAMPLES / "arm7.urdf")))


def planar_tip(q: np.ndarray) -> np.ndarray:
    """Closed-form 2R forward kinematics (l1 = 1.0, l2 = 0.5)."""
    return np.array(
        [math.cos(q[0]) + 0.5 * math.cos(q[0] + q[1]), math.sin(q[0]) + 0.5 * math.sin(q[0] + q[1])]
    )


def test_planar_reaches_a_reachable_point(planar) -> None:
    settings = IkSettings(task=make_task("vx,vy"), dt=0.5)
    target = np.array([0.8, 0.6, 0.0])
    run = ik_run(
        planar,
        planar.frame("tip"),
        LWA,
        np.array([0.3, 0.8]),
        settings,
        target=PoseTarget(translation=target),
        iterations=200,
        tol=1e-9,
    )
    assert run.converged and run.iterations < 200
    np.testing.assert_allclose(planar_tip(run.q_final), target[:2], atol=1e-8)
    assert all(b < a for a, b in zip(run.trace, run.trace[1:], strict=False))


def test_pose_error_of_a_pure_translation_is_the_position_difference(arm7) -> None:
    frame = arm7.frame("tcp")
    q = np.full(7, 0.2)
    placement = arm7.frame_placement(q, frame)
    target = placement.copy()
    target.translation = placement.translation + np.array([0.01, -0.02, 0.03])
    error = pose_error(arm7, frame, LWA, q, target)
    np.testing.assert_allclose(error, [0.01, -0.02, 0.03, 0, 0, 0], atol=1e-12)
    local = pose_error(arm7, frame, Reference.LOCAL, q, target)
    np.testing.assert_allclose(placement.rotation @ local[:3], error[:3], atol=1e-12)


def test_local_and_lwa_give_the_same_joint_velocity(arm7) -> None:
    frame = arm7.frame("tcp")
    q = np.full(7, 0.3)
    target = PoseTarget(translation=np.array([0.3, 0.2, 0.7]), rotation=np.eye(3))
    settings = IkSettings(task=make_task("all"), damping=0.01)
    a = ik_run(arm7, frame, LWA, q, settings, target=target).step
    b = ik_run(arm7, frame, Reference.LOCAL, q, settings, target=target).step
    np.testing.assert_allclose(a.qdot, b.qdot, atol=1e-10)


def test_dls_stays_bounded_at_a_singularity_while_pinv_explodes(planar) -> None:
    frame = planar.frame("tip")
    q = np.array([0.0, 0.0])  # stretched: vx is lost
    twist = np.array([1.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    step = ik_step(
        planar,
        frame,
        LWA,
        q,
        IkSettings(task=make_task("vx,vy"), damping=0.01),
        twist=twist,
        generic=2,
    )
    assert step.pinv_gains[-1] > 1e10
    assert step.gains[-1] < 1e-10
    assert np.max(np.abs(step.gains)) <= 1 / (2 * 0.01) + 1e-9  # sigma/(sigma^2+l^2) <= 1/(2l)
    assert np.linalg.norm(step.qdot) < 1e3
    assert step.tracking_error_norm == pytest.approx(1.0, abs=1e-6)  # vx cannot be produced
    adaptive = ik_step(
        planar,
        frame,
        LWA,
        q,
        IkSettings(task=make_task("vx,vy"), adaptive=True),
        twist=twist,
        generic=2,
    )
    assert adaptive.damping == pytest.approx(math.hypot(1e-3, 0.1))
    far = ik_step(
        planar,
        frame,
        LWA,
        np.array([0.0, 1.5]),
        IkSettings(task=make_task("vx,vy"), adaptive=True),
        twist=twist,
        generic=2,
    )
    assert far.damping == 1e-3


def test_null_space_term_keeps_the_twist_when_undamped_and_leaks_when_damped(arm7) -> None:
    frame = arm7.frame("tcp")
    q = np.array([0.4, 0.5, -0.3, 1.0, 0.2, -0.6, 0.1])
    twist = np.array([0.05, -0.02, 0.03, 0.1, 0.0, -0.1])
    plain = ik_step(arm7, frame, LWA, q, IkSettings(task=make_task(), damping=0.0), twist=twist)

    def with_nullspace(damping: float):
        settings = IkSettings(
            task=make_task(), damping=damping, nullspace="mid-range", nullspace_gain=2.0
        )
        return ik_step(arm7, frame, LWA, q, settings, twist=twist)

    secondary = with_nullspace(0.0)
    assert secondary.nullspace is not None
    assert np.linalg.norm(secondary.qdot - plain.qdot) > 1e-3  # the joints do move
    np.testing.assert_allclose(secondary.achieved, plain.achieved, atol=1e-10)
    np.testing.assert_allclose(secondary.achieved, twist, atol=1e-10)
    assert secondary.nullspace.leakage < 1e-10
    damped = with_nullspace(0.2)
    assert damped.nullspace is not None
    assert damped.nullspace.leakage > 1e-4
    assert damped.nullspace.exact_leakage < 1e-10


def test_velocity_limits_scale_the_step_uniformly(planar) -> None:
    frame = planar.frame("tip")
    q = np.array([0.3, 1.0])
    twist = np.array([0.0, 10.0, 0.0, 0.0, 0.0, 0.0])
    task = make_task("vx,vy")
    free = ik_step(planar, frame, LWA, q, IkSettings(task=task), twist=twist)
    assert free.velocity_exceeded and free.velocity_scale == 1.0
    scaled = ik_step(
        planar, frame, LWA, q, IkSettings(task=task, respect_velocity_limits=True), twist=twist
    )
    assert np.max(np.abs(scaled.qdot) / 3.0) == pytest.approx(1.0)
    np.testing.assert_allclose(scaled.qdot, free.qdot * scaled.velocity_scale)
    assert scaled.velocity_scale < 1.0


def test_cli_loop_json_and_feedback(jacob, output_schema) -> None:
    args = [
        "ik-step",
        SAMPLES / "planar_2r.urdf",
        "-f",
        "tip",
        "--task",
        "vx,vy",
        "--target-xyz",
        "0.8,0.6,0",
        "--dt",
        "0.5",
    ]
    run = jacob([*args, "--q", "0.3,0.8", "--iterations", "100", "--tol", "1e-8", "--json"])
    assert run.code == 0, run.stderr
    document = run.json()
    validate_output(document, output_schema)
    (result,) = document["result"]["runs"]
    assert document["result"]["expressed_in"] == "local-world-aligned"
    assert result["converged"] is True
    q_final = [float(v) for v in result["q_final_text"].split(",")]
    np.testing.assert_allclose(planar_tip(np.array(q_final)), [0.8, 0.6], atol=1e-7)
    assert [d["unit"] for d in result["step"]["qdot"]] == ["rad/s", "rad/s"]
    again = jacob([*args, "--q", result["q_final_text"], "--json"]).json()
    assert again["result"]["runs"][0]["trace"][0] < 1e-7
    table = jacob([*args, "--q", "0.3,0.8"])
    assert table.code == 0 and "q_next:" in table.stdout


def test_position_only_target_defaults_to_the_linear_task(jacob) -> None:
    """--target-xyz alone does not hold the current orientation (a 2R arm could not)."""
    args = ["ik-step", SAMPLES / "planar_2r.urdf", "-f", "tip", "--target-xyz", "1.0,0.8,0"]
    args += ["--q", "0,0.5", "--iterations", "100", "--dt", "0.5", "--tol", "1e-8", "--json"]
    document = jacob(args).json()
    assert document["settings"]["task"] == ["vx", "vy", "vz"]
    (result,) = document["result"]["runs"]
    assert result["converged"] is True
    q_final = np.array([float(v) for v in result["q_final_text"].split(",")])
    np.testing.assert_allclose(planar_tip(q_final), [1.0, 0.8], atol=1e-7)
    held = jacob([*args[:8], "--target-rpy", "0,0,0.5", *args[8:]]).json()
    assert held["settings"]["task"] == ["vx", "vy", "vz", "wx", "wy", "wz"]


def test_cli_usage_errors(jacob) -> None:
    base = ["ik-step", SAMPLES / "planar_2r.urdf", "-f", "tip"]
    assert jacob(base).code == 2  # no target
    assert jacob([*base, "--twist", "1 0 0 0 0 0", "--iterations", "3"]).code == 2
    assert jacob([*base, "--twist", "1 0 0"]).code == 2
    ok = jacob([*base, "--twist", "0 0.1 0 0 0 0", "--task", "vx,vy", "--json"])
    assert ok.code == 0 and ok.json()["result"]["runs"][0]["converged"] is None


def test_position_limits_are_reported_not_enforced() -> None:
    robot = load_robot(LoadOptions(location=str(SAMPLES / "continuous_wheel.urdf")))
    frame = robot.default_frame()
    q = np.asarray(robot.integrate(np.array([1.0, 0, 0, 0, 0, 1.0, 0]), np.zeros(5)))
    run = ik_run(
        robot,
        frame,
        LWA,
        q,
        IkSettings(task=make_task("linear"), dt=0.5),
        target=PoseTarget(translation=np.array([0.3, 0.2, 0.5])),
        iterations=300,
    )
    assert run.converged
    names = [text.split(" = ")[0] for text in run.outside_limits]
    assert names and set(names) <= {"shoulder_joint", "elbow_joint", "wrist_joint"}
    for joint in robot.joints:
        if joint.name in names:
            value = run.q_final[joint.idx_q]
            assert not joint.lower[0] <= value <= joint.upper[0]
