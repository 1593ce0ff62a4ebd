"""jacob fd-check library: manifold finite differences against closed forms and Pinocchio."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest
from conftest import SAMPLES, erd

from jacobcli.commands.fd_check import FdChecker, compare_jacobian, fd_check, jacobian_fd_sweep
from jacobcli.kinematics.configuration import (
    Configuration,
    ConfigurationRequest,
    resolve_configurations,
)
from jacobcli.kinematics.fd_frames import FramesFiniteDifference
from jacobcli.kinematics.fd_kernel import WORLD_COMPARISON, FrameFiniteDifference, fd_jacobian
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot

L1, L2 = 1.0, 0.5


def load(path, **options):
    return load_robot(LoadOptions(location=str(path), **options))


def samples(robot, count=6, seed=11):
    request = ConfigurationRequest(samples=count, seed=seed)
    return resolve_configurations(robot, request).configurations


def planar_closed_form(q: np.ndarray, reference: Reference) -> np.ndarray:
    """Textbook 2R Jacobian of the tip (l1 = 1.0, l2 = 0.5) in each reference frame."""
    q1, q12 = q[0], q[0] + q[1]
    lwa = np.zeros((6, 2))
    lwa[0] = [-L1 * math.sin(q1) - L2 * math.sin(q12), -L2 * math.sin(q12)]
    lwa[1] = [L1 * math.cos(q1) + L2 * math.cos(q12), L2 * math.cos(q12)]
    lwa[5] = [1.0, 1.0]
    if reference is Reference.LOCAL_WORLD_ALIGNED:
        return lwa
    rotation = pin.utils.rotate("z", q12)
    if reference is Reference.LOCAL:
        return np.vstack([rotation.T @ lwa[:3], rotation.T @ lwa[3:]])
    tip = np.array(
        [L1 * math.cos(q1) + L2 * math.cos(q12), L1 * math.sin(q1) + L2 * math.sin(q12), 0]
    )
    world = lwa.copy()
    world[:3] += np.cross(tip, lwa[3:], axisb=0, axisc=0)  # v_O = v_p + p x w
    return world


@pytest.fixture(scope="module")
def planar():
    return load(SAMPLES / "planar_2r.urdf")


@pytest.fixture(scope="module")
def panda():
    return load(erd("panda_description/urdf/panda.urdf"))


@pytest.mark.parametrize("reference", list(Reference))
def test_planar_fd_equals_closed_form_and_pinocchio(planar, reference) -> None:
    frame = planar.frame("tip")
    for q in ([0.0, 0.0], [0.3, -1.1], [2.0, 0.7], [-2.5, 2.9]):
        q = np.array(q)
        fd = fd_jacobian(planar, frame, reference, q)
        assert np.allclose(fd, planar_closed_form(q, reference), atol=1e-9)
        assert np.allclose(fd, planar.frame_jacobian(q, frame, reference), atol=1e-9)


def test_world_result_says_how_linear_rows_are_compared(planar) -> None:
    result = fd_check(planar, planar.frame("tip"), Reference.WORLD, samples(planar, 2))
    assert result.passed
    assert result.world_comparison == WORLD_COMPARISON and "p × ω" in WORLD_COMPARISON
    lwa = fd_check(planar, planar.frame("tip"), Reference.LOCAL_WORLD_ALIGNED, samples(planar, 1))
    assert lwa.world_comparison is None


ROBOTS = [
    ("panda_description/urdf/panda.urdf", "panda_hand", {"mimic": True}),
    ("panda_description/urdf/panda.urdf", "panda_hand", {"mimic": False}),
    ("panda_description/urdf/panda.urdf", "panda_rightfinger", {"mimic": False}),
    ("ur_description/urdf/ur5_robot.urdf", "tool0", {}),
    ("ur_description/urdf/ur5_robot.urdf", "tool0", {"root_joint": "free-flyer"}),
    ("talos_data/robots/talos_reduced.urdf", "left_sole_link", {}),
    (SAMPLES / "continuous_wheel.urdf", "tool", {}),
    (SAMPLES / "floating_base.urdf", "left_foot", {}),
    (SAMPLES / "mobile_base_planar.urdf", "tool", {}),
    (SAMPLES / "gripper_mimic.urdf", "tcp", {}),
]


@pytest.mark.parametrize(("path", "frame", "options"), ROBOTS)
@pytest.mark.parametrize("reference", list(Reference))
def test_real_robots_pass_every_check(path, frame, options, reference) -> None:
    robot = load(erd(path) if isinstance(path, str) else path, **options)
    result = fd_check(robot, robot.frame(frame), reference, samples(robot, 4), seed=5)
    failed = [c.name for c in result.checks if not c.passed]
    assert result.passed, (result.worst, failed)
    assert result.worst.max_abs < 1e-8
    assert result.worst.configurations == 5 and len(result.configurations) == 5
    names = [c.name for c in result.checks]
    assert names == [
        "support-columns-zero",
        "jacobian-velocity",
        "reference-frames",
        "time-variation",
        "null-space",
    ]


def test_panda_support_columns_and_zero_check(panda) -> None:
    frame = panda.frame("panda_hand")
    result = fd_check(panda, frame, Reference.LOCAL, samples(panda, 2))
    assert result.support_columns == tuple(range(7))  # the finger does not move the hand
    zero = result.checks[0]
    assert zero.applicable and zero.passed and zero.worst.max_error == 0.0
    assert result.worst.column_max[7] == 0.0

    def leaking(q):
        jac = panda.frame_jacobian(q, frame, Reference.LOCAL)
        jac[2, 7] = 1e-3  # a finger column that should be exactly zero
        return jac

    bad = fd_check(panda, frame, Reference.LOCAL, samples(panda, 2), analytic=leaking)
    assert not bad.checks[0].passed and bad.checks[0].worst.max_error == pytest.approx(1e-3)
    assert bad.fd_passed and not bad.passed


def test_mimic_target_column_moves_the_mimicking_finger(panda) -> None:
    frame = panda.frame("panda_rightfinger")
    assert 7 in FrameFiniteDifference(panda, frame).columns  # via panda_finger_joint1
    q = samples(panda, 1)[1].q
    fd = fd_jacobian(panda, frame, Reference.LOCAL_WORLD_ALIGNED, q)
    assert np.linalg.norm(fd[:3, 7]) == pytest.approx(1.0, abs=1e-8)  # prismatic, multiplier 1
    assert np.allclose(fd, panda.frame_jacobian(q, frame, Reference.LOCAL_WORLD_ALIGNED), atol=1e-8)


def test_wrong_jacobian_fails_with_the_right_worst_column(panda) -> None:
    frame = panda.frame("panda_hand")
    configs = samples(panda, 5)

    def wrong(q):
        jac = panda.frame_jacobian(q, frame, Reference.LOCAL_WORLD_ALIGNED)
        jac[:, 3] *= 1.01  # joint 4's column 1 % too long
        return jac

    result = fd_check(panda, frame, Reference.LOCAL_WORLD_ALIGNED, configs, analytic=wrong)
    assert not result.passed and not result.fd_passed
    assert result.worst.worst_column == 3
    assert result.column_labels[result.worst.worst_column] == "panda_joint4"
    assert result.worst.failures == len(configs)
    assert int(np.argmax(result.worst.column_max)) == 3
    worst = next(c for c in result.configurations if c.label == result.worst.worst_label)
    assert np.array_equal(result.worst_q, configs[result.worst.worst_index].q)
    assert not worst.passed and worst.max_abs > worst.allowed


def test_compare_jacobian_on_a_corrupted_matrix() -> None:
    rng = np.random.default_rng(0)
    good = rng.normal(size=(6, 7))
    corrupted = good.copy()
    corrupted[4, 2] += 1e-3
    verdict = compare_jacobian(corrupted, good, atol=1e-6, rtol=1e-5)
    assert not verdict.passed
    assert (verdict.stats.worst_row, verdict.stats.worst_column) == (4, 2)
    assert verdict.stats.max_angular == pytest.approx(1e-3) and verdict.stats.max_linear == 0.0
    assert compare_jacobian(good + 1e-9, good, atol=1e-6, rtol=1e-5).passed


def test_eps_sweep_is_u_shaped(panda) -> None:
    sweep = jacobian_fd_sweep(panda, panda.frame("panda_hand"), Reference.LOCAL, samples(panda, 3))
    errors = [p.max_error for p in sweep.points]
    assert [p.eps for p in sweep.points] == [10.0**-k for k in range(1, 11)]
    assert sweep.u_shaped
    assert 1e-7 <= sweep.best_eps <= 1e-4
    assert errors[0] > 1e-4 and errors[-1] > 1e-8 and sweep.best_error < 1e-9
    # truncation: error ~ eps^2 on the large-step side
    assert errors[0] / errors[1] == pytest.approx(100.0, rel=0.1)


def test_explicit_configuration_and_memory_summary(planar) -> None:
    configs = [Configuration("bent", np.array([0.4, 1.2]))]
    result = fd_check(planar, planar.frame("tip"), Reference.LOCAL, configs, eps_sweep=True)
    assert result.worst.worst_label == "bent" and result.eps_sweep is not None
    assert result.worst.column_max.shape == (2,)
    null = result.checks[-1]
    assert not null.applicable and "not redundant anywhere" in (null.note or "")


def test_identity_checks_can_be_limited_and_say_so(planar) -> None:
    configs = samples(planar, 5)
    result = fd_check(planar, planar.frame("tip"), Reference.LOCAL, configs, identity_limit=2)
    velocity = next(c for c in result.checks if c.name == "jacobian-velocity")
    assert (
        velocity.worst.configurations == 2 and velocity.note == "at the first 2 of 6 configurations"
    )
    assert result.worst.configurations == 6
    off = fd_check(planar, planar.frame("tip"), Reference.LOCAL, configs, extra_checks=False)
    assert [c.name for c in off.checks] == ["support-columns-zero"]


def test_checker_one_configuration_at_a_time_keeps_only_worst_cases(panda) -> None:
    frame = panda.frame("panda_hand")
    configs = samples(panda, 7)

    def wrong(q):
        jac = panda.frame_jacobian(q, frame, Reference.LOCAL_WORLD_ALIGNED)
        jac[:, 2] *= 1.0 + 1e-3 * q[0]  # fails at some configurations only
        return jac

    kept = fd_check(panda, frame, Reference.LOCAL_WORLD_ALIGNED, configs, analytic=wrong)
    checker = FdChecker(panda, frame, Reference.LOCAL_WORLD_ALIGNED, analytic=wrong)
    streamed = list(checker.records(configs))
    result = checker.result()
    assert result.configurations == () and tuple(streamed) == kept.configurations
    np.testing.assert_array_equal(result.worst.column_max, kept.worst.column_max)
    assert result.worst.worst_label == kept.worst.worst_label
    assert np.array_equal(result.worst_q, kept.worst_q)
    assert result.checks == kept.checks and result.passed == kept.passed
    failing = [c.allowed for c in kept.configurations if not c.passed]
    assert failing and result.failing_allowed == kept.failing_allowed == min(failing)
    assert fd_check(panda, frame, Reference.LOCAL, configs).failing_allowed is None


def test_a_shared_kernel_gives_the_same_verdicts(panda) -> None:
    frames = [panda.frame(name) for name in ("panda_hand", "panda_link4", "panda_leftfinger")]
    shared = FramesFiniteDifference(panda, frames)
    configs = samples(panda, 4)
    for index, frame in enumerate(frames):
        own = fd_check(panda, frame, Reference.WORLD, configs)
        common = fd_check(panda, frame, Reference.WORLD, configs, kernel=shared.kernel(index))
        assert common.passed == own.passed and common.worst.failures == own.worst.failures == 0
        assert abs(common.worst.max_abs - own.worst.max_abs) < 1e-9
