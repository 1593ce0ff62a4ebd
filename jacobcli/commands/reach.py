"""``jacob inspect --reach``: how far a frame gets from the base over seeded random samples.

The base is the root link: positions are ``oMbase^-1 oMf`` translations, in the base link's
axes (the world's, for a fixed root). Samples are drawn inside the joint limits as every
command draws them (unbounded joints in their sampling window, named in the report), from
``numpy.random.default_rng(seed)``: the same seed gives the same reach.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import pinocchio as pin

from jacobcli.kinematics.configuration import (
    UNBOUNDED_TRANSLATION_BOX,
    random_configuration,
    sampling_plan,
)
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.numerics.workspace import DistanceSummary, distance_summary

DEFAULT_REACH_SAMPLES = 2000


class ReachReport(NamedTuple):
    """The frame's distance from the base over ``summary.samples`` seeded samples.

    ``farthest_q`` is the sample at the maximum distance; ``windowed_joints`` are joints
    without finite limits, sampled in a window (a turn, or the unbounded translation box),
    so the reach along them is the window's, not the robot's.
    """

    frame: FrameRef
    base: str
    seed: int
    summary: DistanceSummary
    farthest_q: np.ndarray
    windowed_joints: tuple[str, ...]


def frame_position_in_base(
    robot: Robot, frame: FrameRef, base: FrameRef, q: np.ndarray
) -> np.ndarray:
    """The frame origin at ``q`` in the base frame (m)."""
    pin.forwardKinematics(robot.model, robot.data, q)
    o_base = pin.updateFramePlacement(robot.model, robot.data, base.frame_id)
    o_frame = pin.updateFramePlacement(robot.model, robot.data, frame.frame_id)
    return np.asarray(o_base.actInv(o_frame).translation, dtype=float)


def windowed_joints(robot: Robot) -> tuple[str, ...]:
    """Joints whose translations are sampled in a window rather than between their limits.

    Rotations never are (a window of one turn covers every angle); a prismatic joint without
    finite limits, or with a range wider than the unbounded box, and the translations of
    free-flyer, planar and translation joints are.
    """
    names = []
    for joint in robot.joints:
        if joint.kind == "prismatic":
            lower, upper = joint.lower[0], joint.upper[0]
            if not (np.isfinite(lower) and np.isfinite(upper)) or (
                upper - lower > 2 * UNBOUNDED_TRANSLATION_BOX
            ):
                names.append(joint.name)
        elif any(label.endswith((":vx", ":vy", ":vz")) for label in joint.velocity_labels):
            names.append(joint.name)
    return tuple(names)


def reach_report(robot: Robot, frame: FrameRef, samples: int, seed: int) -> ReachReport:
    """Distance statistics and bounding box of ``frame`` from the root link over ``samples``."""
    if samples < 1:
        raise ValueError("reach needs at least one sample")
    base = robot.frame(robot.description.root_link)
    rng = np.random.default_rng(seed)
    plan = sampling_plan(robot)
    configurations = [random_configuration(robot, rng, plan) for _ in range(samples)]
    points = np.array([frame_position_in_base(robot, frame, base, q) for q in configurations])
    summary = distance_summary(points)
    return ReachReport(
        frame=frame,
        base=base.name,
        seed=seed,
        summary=summary,
        farthest_q=configurations[summary.farthest],
        windowed_joints=windowed_joints(robot),
    )
