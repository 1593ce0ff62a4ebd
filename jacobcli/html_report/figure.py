"""The robot as a stick figure: link origins, joint axes, and a frame's velocity ellipsoid.

Positions are world placements of the URDF links (a link's frame is its parent joint's frame),
so each joint is a segment from its parent link's origin to its child link's origin, with its
axis (revolute, continuous, prismatic) turned into world coordinates. No mesh is needed.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from jacobcli.commands.svd import GenericRange, SvdEvaluation, generic_range, svd_at
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.numerics.tasks import make_task
from jacobcli.output.tree_graph import AXIS_TYPES

LINEAR = make_task("linear")
"""The rows of the frame origin's velocity: the ellipsoid is the SVD of these rows."""


class FigureJoint(NamedTuple):
    """A joint drawn from its parent link's origin to its child's, with its world axis."""

    name: str
    joint_type: str
    parent: int
    child: int
    axis: tuple[float, float, float] | None


class Ellipsoid(NamedTuple):
    """The linear velocity manipulability ellipsoid of a frame at one configuration.

    ``axes`` are its semi-axes in world coordinates (m/s for unit joint velocity): column i is
    ``sigma_i u_i`` of the SVD of the linear rows of the LOCAL_WORLD_ALIGNED Jacobian.
    """

    frame: str
    center: tuple[float, float, float]
    singular_values: tuple[float, ...]
    axes: tuple[tuple[float, float, float], ...]


class StickFigure(NamedTuple):
    """Link origins (world, m) and joints at one configuration, and the frames' ellipsoids."""

    label: str
    q: np.ndarray
    links: tuple[str, ...]
    positions: np.ndarray
    joints: tuple[FigureJoint, ...]
    ellipsoids: tuple[Ellipsoid, ...]


def linear_svd(
    robot: Robot, frame: FrameRef, q: np.ndarray, generic: GenericRange
) -> SvdEvaluation:
    """``jacob svd --task linear --reference local-world-aligned`` at ``q``."""
    return svd_at(robot, frame, Reference.LOCAL_WORLD_ALIGNED, q, LINEAR, generic=generic)


def linear_generic_rank(robot: Robot, frame: FrameRef, seed: int) -> GenericRange:
    """The generic rank and range of the frame's linear rows (as ``jacob svd --task linear``)."""
    return generic_range(robot, frame, Reference.LOCAL_WORLD_ALIGNED, LINEAR, seed=seed)


def ellipsoid(robot: Robot, frame: FrameRef, evaluation: SvdEvaluation) -> Ellipsoid:
    """The ellipsoid of a linear-rows SVD evaluation, centred at the frame's origin."""
    center = robot.frame_placement(evaluation.q, frame).translation
    sigma = evaluation.singular_values
    left = evaluation.left_vectors
    axes = [tuple(float(v) for v in left[:, i] * sigma[i]) for i in range(min(3, sigma.size))]
    while len(axes) < 3:
        axes.append((0.0, 0.0, 0.0))
    return Ellipsoid(
        frame=frame.name,
        center=(float(center[0]), float(center[1]), float(center[2])),
        singular_values=tuple(float(s) for s in sigma),
        axes=tuple(axes),  # type: ignore[arg-type]
    )


def stick_figure(
    robot: Robot, q: np.ndarray, label: str, ellipsoids: Sequence[Ellipsoid] = ()
) -> StickFigure:
    """Place every URDF link of ``robot`` at ``q`` and draw each joint between two links."""
    description = robot.description
    links = tuple(link.name for link in description.links)
    index = {name: i for i, name in enumerate(links)}
    positions = np.zeros((len(links), 3))
    rotations = np.tile(np.eye(3), (len(links), 1, 1))
    for i, name in enumerate(links):
        placement = robot.frame_placement(q, robot.frame(name))
        positions[i] = placement.translation
        rotations[i] = placement.rotation
    joints = []
    for joint in description.joints:
        if joint.parent not in index or joint.child not in index:
            continue
        child = index[joint.child]
        axis = None
        if joint.type in AXIS_TYPES:
            world = rotations[child] @ np.asarray(joint.axis, dtype=float)
            norm = float(np.linalg.norm(world))
            if norm > 0:
                axis = (float(world[0] / norm), float(world[1] / norm), float(world[2] / norm))
        joints.append(FigureJoint(joint.name, joint.type, index[joint.parent], child, axis))
    return StickFigure(
        label, np.asarray(q, dtype=float), links, positions, tuple(joints), tuple(ellipsoids)
    )
