"""``jacob torque``: joint torques of a wrench at a frame, against the URDF effort limits.

Sign convention: ``--wrench`` is the wrench the robot *exerts on the environment* at the
frame, ``[fx, fy, fz, tx, ty, tz]`` in the chosen reference frame. The motors must supply
``tau = J^T w``, and with gravity ``tau = g(q) + J^T w`` (equivalently ``g(q) - J^T w_ext``
for the wrench ``w_ext = -w`` the environment applies to the robot, as in Pinocchio's RNEA).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from jacobcli.commands.joint_columns import JointColumns, joint_columns
from jacobcli.kinematics.configuration import Configuration
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.numerics import statics


class TorqueEvaluation(NamedTuple):
    """Torques at one configuration, one entry per velocity coordinate (N m or N).

    ``from_wrench`` is ``J^T w``; ``gravity`` is ``g(q)`` (None without ``--gravity``);
    ``total`` their sum; ``ratios`` are ``|total| / effort limit`` (NaN without a limit).
    """

    label: str
    q: np.ndarray
    from_wrench: np.ndarray
    gravity: np.ndarray | None
    total: np.ndarray
    ratios: np.ndarray
    over_limit: tuple[str, ...]


class JointWorstCase(NamedTuple):
    """The largest ``|total torque|`` a joint sees over the evaluated configurations."""

    joint: str
    unit: str
    max_abs_torque: float
    limit: float
    ratio: float
    label: str


class TorqueReport(NamedTuple):
    """Everything ``jacob torque`` reports for one frame and wrench."""

    frame: FrameRef
    reference: Reference
    wrench: np.ndarray
    gravity: bool
    columns: JointColumns
    missing_inertia: tuple[str, ...]
    evaluations: tuple[TorqueEvaluation, ...]
    worst: tuple[JointWorstCase, ...] | None

    @property
    def any_over_limit(self) -> bool:
        """True when some joint exceeds its effort limit at some configuration."""
        return any(e.over_limit for e in self.evaluations)


def gravity_torques(robot: Robot, q: np.ndarray) -> np.ndarray:
    """``g(q)``: the generalized forces holding ``q`` against gravity (RNEA at rest)."""
    return np.asarray(pin.computeGeneralizedGravity(robot.model, robot.data, q), dtype=float)


def missing_inertia_links(robot: Robot) -> tuple[str, ...]:
    """Moving links with no ``<inertial>`` (their gravity is left out of ``g(q)``).

    Leaf links on a fixed joint (TCP and tool marker frames) are not counted.
    """
    moving = {
        str(f.name)
        for f in robot.model.frames
        if f.type == pin.FrameType.BODY and int(f.parentJoint) > 0
    }
    description = robot.description
    markers = {
        j.child
        for j in description.joints
        if j.type == "fixed" and j.child in description.leaf_links
    }
    return tuple(
        link.name
        for link in description.links
        if link.mass is None and link.name in moving and link.name not in markers
    )


def wrench_torques(
    robot: Robot, frame: FrameRef, reference: Reference, q: np.ndarray, wrench: np.ndarray
) -> np.ndarray:
    """``J^T w`` at ``q`` (length nv): the torques that exert ``wrench`` (in ``reference``)."""
    return statics.joint_torques(robot.frame_jacobian(q, frame, reference), wrench)


def torque_at(
    robot: Robot,
    frame: FrameRef,
    reference: Reference,
    q: np.ndarray,
    wrench: np.ndarray,
    *,
    gravity: bool = False,
    label: str = "q",
    columns: JointColumns | None = None,
) -> TorqueEvaluation:
    """Torques for ``wrench`` (plus ``g(q)`` if asked) and their effort-limit ratios at ``q``."""
    columns = columns or joint_columns(robot)
    from_wrench = wrench_torques(robot, frame, reference, q, wrench)
    g = gravity_torques(robot, q) if gravity else None
    total = from_wrench + g if g is not None else from_wrench
    ratios = statics.effort_ratios(total, columns.effort_limits)
    return TorqueEvaluation(
        label=label,
        q=np.asarray(q, dtype=float),
        from_wrench=from_wrench,
        gravity=g,
        total=total,
        ratios=ratios,
        over_limit=tuple(columns.labels[i] for i in statics.over_limit(ratios)),
    )


def worst_cases(
    evaluations: Sequence[TorqueEvaluation], columns: JointColumns
) -> tuple[JointWorstCase, ...]:
    """Per column, the configuration with the largest ``|total torque|``."""
    totals = np.abs(np.array([e.total for e in evaluations], dtype=float))
    worst = []
    for i, label in enumerate(columns.labels):
        k = int(np.argmax(totals[:, i]))
        limit = float(columns.effort_limits[i])
        worst.append(
            JointWorstCase(
                joint=label,
                unit=columns.effort_units[i],
                max_abs_torque=float(totals[k, i]),
                limit=limit,
                ratio=float(evaluations[k].ratios[i]),
                label=evaluations[k].label,
            )
        )
    return tuple(worst)


def torque_report(
    robot: Robot,
    frame: FrameRef,
    reference: Reference,
    configurations: Sequence[Configuration],
    wrench: np.ndarray | Sequence[float],
    *,
    gravity: bool = False,
) -> TorqueReport:
    """Torques at every configuration, and the per-joint worst case when there are several."""
    columns = joint_columns(robot)
    wrench = np.asarray(wrench, dtype=float)
    evaluations = tuple(
        torque_at(
            robot, frame, reference, c.q, wrench, gravity=gravity, label=c.label, columns=columns
        )
        for c in configurations
    )
    return TorqueReport(
        frame=frame,
        reference=reference,
        wrench=wrench,
        gravity=gravity,
        columns=columns,
        missing_inertia=missing_inertia_links(robot) if gravity else (),
        evaluations=evaluations,
        worst=worst_cases(evaluations, columns) if len(evaluations) > 1 else None,
    )
