"""The identity checks of fd-check: they pass on Panda and fail on corrupted inputs."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from conftest import erd

from jacobcli.kinematics.consistency import (
    IdentityEvaluator,
    null_space_errors,
    reference_frame_error,
    time_variation_error,
    velocity_error,
)
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot


@pytest.fixture(scope="module")
def panda_state():
    robot = load_robot(LoadOptions(location=str(erd("panda_description/urdf/panda.urdf"))))
    frame = robot.frame("panda_hand")
    rng = np.random.default_rng(3)
    q = pin.randomConfiguration(robot.model)
    v = rng.uniform(-1, 1, robot.nv)
    jacobians = {ref: robot.frame_jacobian(q, frame, ref) for ref in Reference}
    placement = robot.frame_placement(q, frame)
    return robot, frame, q, v, jacobians, placement


def test_all_identities_hold_on_panda(panda_state) -> None:
    robot, frame, q, v, _, _ = panda_state
    columns = robot.supporting_velocity_indices(frame)
    for reference in Reference:
        errors = IdentityEvaluator(robot, frame, reference, columns).evaluate(q, v, 1e-5)
        assert errors.velocity < 1e-12 and errors.velocity_scale > 0.1
        assert errors.reference_frames < 1e-12
        assert errors.time_variation < 1e-8 and errors.time_variation_scale > 0.1
        assert errors.null_space.redundant and errors.null_space.rank == 6
        assert errors.null_space.jn_error < 1e-12 and errors.null_space.idempotence_error < 1e-12


def test_reference_frame_identity_fails_on_a_corrupted_jacobian(panda_state) -> None:
    _, _, _, _, jac, placement = panda_state
    local, world, lwa = (
        jac[Reference.LOCAL],
        jac[Reference.WORLD],
        jac[Reference.LOCAL_WORLD_ALIGNED],
    )
    rotation, translation = placement.rotation, placement.translation
    assert reference_frame_error(local, world, lwa, rotation, translation) < 1e-12
    # WORLD with the origin velocity instead of the shifted one: the classic mistake.
    assert reference_frame_error(local, lwa, lwa, rotation, translation) > 1e-2
    corrupted = lwa.copy()
    corrupted[4, 1] += 1e-4
    assert reference_frame_error(local, world, corrupted, rotation, translation) == pytest.approx(
        1e-4, rel=1e-6
    )


def test_velocity_identity_fails_on_a_wrong_twist(panda_state) -> None:
    robot, frame, q, v, jac, _ = panda_state
    pin.forwardKinematics(robot.model, robot.data, q, v)
    twist = pin.getFrameVelocity(robot.model, robot.data, frame.frame_id, pin.LOCAL).vector
    assert velocity_error(jac[Reference.LOCAL], v, twist) < 1e-12
    assert velocity_error(jac[Reference.LOCAL_WORLD_ALIGNED], v, twist) > 1e-2


def test_time_variation_identity_fails_on_a_wrong_derivative(panda_state) -> None:
    robot, frame, q, v, _, _ = panda_state
    model, data = robot.model, robot.data
    pin.computeJointJacobiansTimeVariation(model, data, q, v)
    dj = pin.getFrameJacobianTimeVariation(model, data, frame.frame_id, pin.WORLD)
    eps = 1e-5
    fd = (
        pin.computeFrameJacobian(
            model, data, pin.integrate(model, q, eps * v), frame.frame_id, pin.WORLD
        )
        - pin.computeFrameJacobian(
            model, data, pin.integrate(model, q, -eps * v), frame.frame_id, pin.WORLD
        )
    ) / (2 * eps)
    assert time_variation_error(dj, fd) < 1e-8
    assert time_variation_error(dj, -fd) > 0.1  # sign error
    assert time_variation_error(np.zeros_like(fd), fd) > 0.1  # forgotten term


def test_null_space_identity_fails_on_a_wrong_projector(panda_state) -> None:
    _, _, _, _, jac, _ = panda_state
    jacobian = jac[Reference.LOCAL][:, :7]
    good = null_space_errors(jacobian)
    assert good.redundant and good.rank == 6 and max(good.jn_error, good.idempotence_error) < 1e-12
    no_inverse = np.eye(7) - jacobian.T @ jacobian  # J⁺ replaced by Jᵀ
    bad = null_space_errors(jacobian, no_inverse)
    assert bad.jn_error > 1e-3
    scaled = 2.0 * (np.eye(7) - np.linalg.pinv(jacobian) @ jacobian)  # J N = 0 but N N != N
    bad = null_space_errors(jacobian, scaled)
    assert bad.jn_error < 1e-12 and bad.idempotence_error > 0.5
    assert not null_space_errors(jacobian[:, :6]).redundant
