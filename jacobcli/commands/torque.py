"""``jacob torque``: joint torques of a wrench at a frame, against the URDF effort limits.

Sign convention: ``--wrench`` is the wrench the robot *exerts on the environment* at the
frame, ``[fx, fy, fz, tx, ty, tz]`` in the chosen reference frame. The motors must supply
``tau = J^T w``, and with gravity ``tau = g(q) + J^T w`` (equivalently ``g(q) - J^T w_ext``
for the wrench ``w_ext = -w`` the environment applies to the robot, as in Pinocchio's RNEA).
A payload of mass ``m`` held at the frame adds the wrench that holds its weight up,
``[-m g; c x (-m g)]`` at the frame origin for a centre of mass ``c`` away from it.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from jacobcli.commands.joint_columns import JointColumns, joint_columns
from jacobcli.errors import NonFiniteKinematicsError
from jacobcli.kinematics.configuration import Configuration
from jacobcli.kinematics.finite import is_finite, require_finite
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.numerics import statics


class TorqueEvaluation(NamedTuple):
    """Torques at one configuration, one entry per velocity coordinate (N m or N).

    ``from_wrench`` is ``J^T w``; ``gravity`` is ``g(q)`` (None without ``--gravity``);
    ``from_payload`` is ``J^T w_p`` for the wrench ``payload_wrench`` holding a payload (None
    without one, both in the report's reference); ``total`` their sum; ``ratios`` are
    ``|total| / effort limit`` (NaN without a limit).
    """

    label: str
    q: np.ndarray
    from_wrench: np.ndarray
    gravity: np.ndarray | None
    total: np.ndarray
    ratios: np.ndarray
    over_limit: tuple[str, ...]
    from_payload: np.ndarray | None = None
    payload_wrench: np.ndarray | None = None


class Payload(NamedTuple):
    """A payload held at the frame: ``mass`` (kg) and its centre ``com`` in the frame (m)."""

    mass: float
    com: np.ndarray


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
    payload: Payload | None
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
    torques = np.asarray(pin.computeGeneralizedGravity(robot.model, robot.data, q), dtype=float)
    require_finite(robot, torques, "gravity torque", q=q)
    return torques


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


def payload_wrench(
    robot: Robot, frame: FrameRef, reference: Reference, q: np.ndarray, payload: Payload
) -> np.ndarray:
    """The wrench (in ``reference``) the robot exerts at ``frame`` to hold ``payload`` at ``q``."""
    placement = robot.frame_placement(q, frame)
    return statics.holding_wrench(
        payload.mass,
        np.asarray(robot.model.gravity.linear, dtype=float),
        np.asarray(placement.rotation),
        np.asarray(placement.translation),
        payload.com,
        reference.value,
    )


def torque_at(
    robot: Robot,
    frame: FrameRef,
    reference: Reference,
    q: np.ndarray,
    wrench: np.ndarray,
    *,
    gravity: bool = False,
    payload: Payload | None = None,
    label: str = "q",
    columns: JointColumns | None = None,
) -> TorqueEvaluation:
    """Torques for ``wrench`` (plus ``g(q)`` and a payload's weight if asked) at ``q``."""
    columns = columns or joint_columns(robot)
    from_wrench = wrench_torques(robot, frame, reference, q, wrench)
    g = gravity_torques(robot, q) if gravity else None
    held = payload_wrench(robot, frame, reference, q, payload) if payload else None
    from_payload = wrench_torques(robot, frame, reference, q, held) if held is not None else None
    total = from_wrench.copy()
    for part in (g, from_payload):
        if part is not None:
            total = total + part
    if not is_finite(total):  # the model's own numbers passed the seam: the loads overflow
        raise _load_overflow(robot, frame, q, wrench, payload)
    ratios = statics.effort_ratios(total, columns.effort_limits)
    return TorqueEvaluation(
        label=label,
        q=np.asarray(q, dtype=float),
        from_wrench=from_wrench,
        gravity=g,
        total=total,
        ratios=ratios,
        over_limit=tuple(columns.labels[i] for i in statics.over_limit(ratios)),
        from_payload=from_payload,
        payload_wrench=held,
    )


def _load_overflow(
    robot: Robot, frame: FrameRef, q: np.ndarray, wrench: np.ndarray, payload: Payload | None
) -> NonFiniteKinematicsError:
    """The error for joint torques that overflow although the Jacobian and g(q) are finite."""
    loads = [f"wrench [{', '.join(f'{v:.6g}' for v in wrench)}]"] if wrench.any() else []
    if payload is not None:
        centre = ", ".join(f"{v:.6g}" for v in payload.com)
        loads.append(f"payload {payload.mass:.6g} kg at [{centre}] m")
    return NonFiniteKinematicsError(
        "joint torque",
        frame=frame.name,
        configuration=[float(v) for v in np.asarray(q, dtype=float).reshape(-1)],
        detail=f"the load ({' and '.join(loads)}) overflows double precision through the Jacobian",
        file=robot.description.display_name,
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
    payload: Payload | None = None,
) -> TorqueReport:
    """Torques at every configuration, and the per-joint worst case when there are several."""
    columns = joint_columns(robot)
    wrench = np.asarray(wrench, dtype=float)
    evaluations = tuple(
        torque_at(
            robot,
            frame,
            reference,
            c.q,
            wrench,
            gravity=gravity,
            payload=payload,
            label=c.label,
            columns=columns,
        )
        for c in configurations
    )
    return TorqueReport(
        frame=frame,
        reference=reference,
        wrench=wrench,
        gravity=gravity,
        payload=payload,
        columns=columns,
        missing_inertia=missing_inertia_links(robot) if gravity else (),
        evaluations=evaluations,
        worst=worst_cases(evaluations, columns) if len(evaluations) > 1 else None,
    )
