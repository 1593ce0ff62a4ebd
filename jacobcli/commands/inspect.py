"""``jacob inspect``: the model, its joints and tree, and a frame's placement and Jacobian."""

from __future__ import annotations

from collections.abc import Iterable
from typing import NamedTuple

import numpy as np

from jacobcli.commands.model_summary import ModelSummary, summarize_model
from jacobcli.kinematics.configuration import Configuration
from jacobcli.kinematics.joints import JointInfo
from jacobcli.kinematics.placement import Placement, describe_placement
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef, Robot


class TreeNode(NamedTuple):
    """A link and the joints (with their child subtrees) hanging from it."""

    link: str
    joint: str | None
    joint_type: str | None
    children: tuple[TreeNode, ...]


class FrameMotion(NamedTuple):
    """The frame moving with joint velocity ``qdot``, all in the report's reference frame.

    ``twist = J qdot``; ``bias_acceleration = dJ/dt qdot``, the part of the frame acceleration
    ``J qddot + dJ/dt qdot`` that the joint accelerations do not cause.
    """

    qdot: np.ndarray
    twist: np.ndarray
    jacobian_time_variation: np.ndarray
    bias_acceleration: np.ndarray


class FrameAtConfiguration(NamedTuple):
    """A frame's placement and Jacobian at one configuration (and its motion, when asked)."""

    label: str
    q: np.ndarray
    placement: Placement
    jacobian: np.ndarray
    motion: FrameMotion | None = None


class FrameReport(NamedTuple):
    """The frame, the joints that move it, and its kinematics at each configuration."""

    frame: FrameRef
    reference: Reference
    chain: tuple[str, ...]
    columns: tuple[str, ...]
    evaluations: Iterable[FrameAtConfiguration]
    """A tuple; a one-pass iterator computing each configuration when asked, when streamed."""


class InspectResult(NamedTuple):
    """Everything ``jacob inspect`` reports."""

    model: ModelSummary
    joints: tuple[JointInfo, ...]
    tree: TreeNode | None
    frames: tuple[FrameRef, ...] | None
    frame_report: FrameReport | None


def kinematic_tree(robot: Robot) -> TreeNode:
    """The URDF tree from the root link, built iteratively (deep chains are fine)."""
    description = robot.description
    by_parent: dict[str, list[tuple[str, str, str]]] = {}
    for urdf_joint in description.joints:
        by_parent.setdefault(urdf_joint.parent, []).append(
            (urdf_joint.name, urdf_joint.type, urdf_joint.child)
        )
    # Post-order without recursion: children are finished before their parent.
    order: list[tuple[str, str | None, str | None]] = []
    stack: list[tuple[str, str | None, str | None]] = [(description.root_link, None, None)]
    while stack:
        item = stack.pop()
        order.append(item)
        stack.extend((child, name, kind) for name, kind, child in by_parent.get(item[0], []))
    built: dict[str, TreeNode] = {}
    for link, joint, kind in reversed(order):
        children = tuple(built[child] for _, _, child in by_parent.get(link, []) if child in built)
        built[link] = TreeNode(link=link, joint=joint, joint_type=kind, children=children)
    return built[description.root_link]


def supporting_chain(robot: Robot, frame: FrameRef) -> tuple[str, ...]:
    """Names of the joints from the root to the frame's parent joint (universe excluded)."""
    joint_id = int(robot.model.frames[frame.frame_id].parentJoint)
    return tuple(
        str(robot.model.names[int(j)]) for j in robot.model.supports[joint_id] if int(j) > 0
    )


def frame_motion(
    robot: Robot, frame: FrameRef, reference: Reference, q: np.ndarray, qdot: np.ndarray
) -> FrameMotion:
    """Twist, ``dJ/dt`` and bias acceleration of ``frame`` at ``q`` moving with ``qdot``."""
    jacobian = robot.frame_jacobian(q, frame, reference)
    djac = robot.frame_jacobian_time_variation(q, qdot, frame, reference)
    return FrameMotion(
        qdot=qdot,
        twist=jacobian @ qdot,
        jacobian_time_variation=djac,
        bias_acceleration=djac @ qdot,
    )


def frame_report(
    robot: Robot,
    frame: FrameRef,
    reference: Reference,
    configurations: tuple[Configuration, ...],
    qdot: np.ndarray | None = None,
    *,
    stream: bool = False,
) -> FrameReport:
    """Placement and Jacobian (6 x nv, rows [v; w] in ``reference``) at each configuration,
    and the frame's motion with joint velocity ``qdot`` (length nv) when given.

    With ``stream`` the evaluations are computed one at a time as they are read (once): 200,000
    ``--q-file`` rows are written without being held.
    """
    evaluations = (
        FrameAtConfiguration(
            label=c.label,
            q=c.q,
            placement=describe_placement(robot.frame_placement(c.q, frame)),
            jacobian=robot.frame_jacobian(c.q, frame, reference),
            motion=None if qdot is None else frame_motion(robot, frame, reference, c.q, qdot),
        )
        for c in configurations
    )
    return FrameReport(
        frame=frame,
        reference=reference,
        chain=supporting_chain(robot, frame),
        columns=tuple(robot.velocity_labels()),
        evaluations=evaluations if stream else tuple(evaluations),
    )


def inspect_robot(
    robot: Robot,
    *,
    frame: FrameRef | None = None,
    reference: Reference = Reference.LOCAL_WORLD_ALIGNED,
    configurations: tuple[Configuration, ...] = (),
    with_tree: bool = False,
    with_frames: bool = False,
    qdot: np.ndarray | None = None,
    stream: bool = False,
) -> InspectResult:
    """Collect the model summary, joint table and (optionally) tree, frames and frame report
    (with the frame's motion at joint velocity ``qdot``, length nv, when given; its evaluations
    computed as they are read with ``stream``)."""
    return InspectResult(
        model=summarize_model(robot),
        joints=robot.joints,
        tree=kinematic_tree(robot) if with_tree else None,
        frames=tuple(robot.frame_at(i) for i in range(robot.model.nframes))
        if with_frames
        else None,
        frame_report=frame_report(robot, frame, reference, configurations, qdot, stream=stream)
        if frame
        else None,
    )
