"""Many frames at once: the shared finite differences equal the per-frame kernel's."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import SAMPLES, erd

from jacobcli.kinematics.configuration import random_configuration, sampling_plan
from jacobcli.kinematics.fd_frames import FramesFiniteDifference
from jacobcli.kinematics.fd_kernel import FrameFiniteDifference
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot


@pytest.mark.parametrize(
    "path",
    [
        "tiago_description/robots/tiago_dual.urdf",
        "panda_description/urdf/panda.urdf",
        SAMPLES / "arm7.urdf",
        SAMPLES / "gripper_mimic.urdf",  # mimic joints: perturbations shared per joint
        SAMPLES / "floating_base.urdf",  # a 6-column free-flyer
        SAMPLES / "continuous_wheel.urdf",  # nq != nv
        SAMPLES / "mobile_base_planar.urdf",
    ],
)
def test_every_frame_matches_the_single_frame_kernel(path) -> None:
    location = erd(path) if isinstance(path, str) else path
    robot = load_robot(LoadOptions(location=str(location)))
    frames = [robot.frame_at(i) for i in range(robot.model.nframes)]
    many = FramesFiniteDifference(robot, frames)
    singles = [FrameFiniteDifference(robot, frame) for frame in frames]
    rng = np.random.default_rng(5)
    plan = sampling_plan(robot)
    for reference in Reference:
        q = random_configuration(robot, rng, plan)
        for index, (block, single) in enumerate(
            zip(many.blocks(q, reference), singles, strict=True)
        ):
            np.testing.assert_array_equal(many.columns(index), single.columns)
            np.testing.assert_allclose(block, single.block(q, reference), rtol=0, atol=1e-9)
            analytic = robot.frame_jacobian(q, frames[index], reference)[:, single.columns]
            np.testing.assert_allclose(block, analytic, rtol=0, atol=1e-5)


def test_kernel_views_serve_every_frame_from_one_computation(monkeypatch) -> None:
    robot = load_robot(LoadOptions(location=str(SAMPLES / "arm7.urdf")))
    frames = [robot.frame_at(i) for i in range(1, robot.model.nframes)]
    many = FramesFiniteDifference(robot, frames)
    calls = []
    compute = many.blocks
    monkeypatch.setattr(many, "blocks", lambda *args: calls.append(args) or compute(*args))
    rng = np.random.default_rng(2)
    configurations = [random_configuration(robot, rng) for _ in range(3)]
    reference = Reference.LOCAL_WORLD_ALIGNED
    for index, frame in enumerate(frames):
        view = many.kernel(index)
        single = FrameFiniteDifference(robot, frame)
        np.testing.assert_array_equal(view.columns, single.columns)
        for q in configurations:
            np.testing.assert_allclose(
                view.block(q, reference, 1e-5), single.block(q, reference, 1e-5), atol=1e-9
            )
    assert len(calls) == len(configurations)  # once per configuration, not per frame
