"""Many frames at once: the per-joint finite differences equal the per-frame kernel's."""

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
