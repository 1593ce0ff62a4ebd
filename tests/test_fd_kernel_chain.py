"""The finite-difference kernel on the model reduced to a frame's supporting chain."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from conftest import erd

from jacobcli.kinematics.configuration import random_configuration, sampling_plan
from jacobcli.kinematics.fd_kernel import FrameFiniteDifference, supporting_chain
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot


@pytest.mark.parametrize("reference", list(Reference))
def test_tiago_arm_uses_the_chain_and_matches_the_full_model(reference: Reference) -> None:
    robot = load_robot(LoadOptions(location=str(erd("tiago_description/robots/tiago_dual.urdf"))))
    frame = robot.frame("arm_left_tool_link")
    kernel = FrameFiniteDifference(robot, frame)
    assert kernel.model.nv == kernel.columns.size < robot.nv
    rng = np.random.default_rng(3)
    plan = sampling_plan(robot)
    for _ in range(5):
        q = random_configuration(robot, rng, plan)
        fast = kernel.block(q, reference)
        full = np.zeros_like(fast)
        base = robot.frame_placement(q, frame)
        for i, column in enumerate(kernel.columns):
            step = np.zeros(robot.nv)
            step[column] = 1e-5
            plus = base.actInv(robot.frame_placement(robot.integrate(q, step), frame))
            minus = base.actInv(robot.frame_placement(robot.integrate(q, -step), frame))
            v = (plus.translation - minus.translation) / 2e-5
            w = (pin.log3(plus.rotation) - pin.log3(minus.rotation)) / 2e-5
            full[:, i] = np.concatenate([v, w])
        if reference is not Reference.LOCAL:
            r0, p0 = base.rotation, base.translation
            full = np.vstack([r0 @ full[:3], r0 @ full[3:]])
            if reference is Reference.WORLD:
                full[:3] += np.cross(p0, full[3:], axisb=0, axisc=0)
        np.testing.assert_allclose(fast, full, rtol=0, atol=1e-12)
        analytic = robot.frame_jacobian(q, frame, reference)
        np.testing.assert_allclose(fast, analytic[:, kernel.columns], rtol=0, atol=1e-6)


def test_mimic_models_and_wide_supports_keep_the_full_model() -> None:
    panda = load_robot(LoadOptions(location=str(erd("panda_description/urdf/panda.urdf"))))
    hand = panda.frame("panda_hand")
    columns = panda.supporting_velocity_indices(hand)
    assert supporting_chain(panda.model, hand.frame_id, columns) is None
    assert FrameFiniteDifference(panda, hand).model is panda.model
