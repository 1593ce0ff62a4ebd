"""``jacob torque --capacity``: the largest payload at a frame every joint can hold.

At each configuration the joint torque is ``g(q) + m a(q)``, linear in the payload mass ``m``:
``a(q) = J^T w_1`` is what one kilogram held at the frame (centre ``com``) costs each joint.
A joint holds ``m`` while ``|g_i + m a_i| <= effort_i``; the capacity at ``q`` is the smallest
such bound over the joints, and the capacity of the robot the smallest over the configurations.
For a requested payload above it, the remedies are solved backwards per joint: the effort
that would hold it everywhere, and the moment arm (revolute joints) that would fit.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from jacobcli.commands.joint_columns import JointColumns, joint_columns
from jacobcli.commands.torque import Payload, gravity_torques, payload_wrench, wrench_torques
from jacobcli.kinematics.configuration import Configuration
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.numerics import statics

_LWA = Reference.LOCAL_WORLD_ALIGNED  # the torques do not depend on it: any reference would do


class ConfigurationCapacity(NamedTuple):
    """The payload capacity (kg, inf if no limited joint carries it) at one configuration.

    ``limiting_joint`` is the joint that bounds it (None when unbounded); ``over_own_weight``
    names joints over their effort limit with no payload at all.
    """

    label: str
    capacity: float
    limiting_joint: str | None
    over_own_weight: tuple[str, ...]


class JointCapacity(NamedTuple):
    """One joint's payload bound (kg) at its worst configuration, and its lever there.

    ``moment_arm`` (m) is the payload's lever about a revolute joint, ``|a_i| / |g|`` (None for
    prismatic and multi-DoF coordinates).
    """

    joint: str
    unit: str
    limit: float
    capacity: float
    label: str
    moment_arm: float | None


class Remedy(NamedTuple):
    """What would let one joint hold the requested payload at every sampled configuration.

    ``required_effort`` is ``max |g_i + m a_i|`` (at ``label``); ``fitting_moment_arm`` the
    lever that would load the joint exactly to its limit there (None when not a revolute
    joint; negative when the joint cannot hold even the robot there).
    """

    joint: str
    unit: str
    limit: float
    required_effort: float
    label: str
    moment_arm: float | None
    fitting_moment_arm: float | None


class CapacityReport(NamedTuple):
    """``--capacity``: the robot's payload capacity, where and by which joint it is bounded."""

    com: np.ndarray
    gravity_norm: float
    capacity: float
    limiting_joint: str | None
    label: str | None
    per_configuration: tuple[ConfigurationCapacity, ...]
    per_joint: tuple[JointCapacity, ...]
    requested: float | None
    remedies: tuple[Remedy, ...]


def _revolute_columns(robot: Robot, columns: JointColumns) -> np.ndarray:
    """True for the columns of scalar revolute/continuous joints (a moment arm means something)."""
    revolute = np.zeros(len(columns.labels), dtype=bool)
    for joint in robot.joints:
        if joint.nv == 1 and joint.is_angular:
            revolute[joint.idx_v] = True
    return revolute


def _remedies(
    gravity: np.ndarray,
    per_kg: np.ndarray,
    columns: JointColumns,
    revolute: np.ndarray,
    labels: Sequence[str],
    mass: float,
    gravity_norm: float,
    per_joint: Sequence[JointCapacity],
) -> tuple[Remedy, ...]:
    remedies = []
    for i, joint in enumerate(per_joint):
        if not joint.capacity < mass:
            continue
        needed = np.abs(gravity[:, i] + mass * per_kg[:, i])
        k = int(np.argmax(needed))
        arm = fitting = None
        if revolute[i] and gravity_norm > 0:
            arm = float(abs(per_kg[k, i]) / gravity_norm)
            fitting = statics.fitting_moment_arm(
                gravity[k, i], per_kg[k, i], columns.effort_limits[i], mass, gravity_norm
            )
        remedies.append(
            Remedy(
                joint=joint.joint,
                unit=joint.unit,
                limit=joint.limit,
                required_effort=float(needed[k]),
                label=labels[k],
                moment_arm=arm,
                fitting_moment_arm=fitting,
            )
        )
    return tuple(remedies)


def capacity_report(
    robot: Robot,
    frame: FrameRef,
    configurations: Sequence[Configuration],
    com: np.ndarray | Sequence[float] = (0.0, 0.0, 0.0),
    requested: float | None = None,
    extra_torques: Sequence[np.ndarray] | None = None,
) -> CapacityReport:
    """Payload capacity at ``frame`` (centre ``com`` in the frame) over ``configurations``.

    ``extra_torques`` (one per configuration, e.g. ``J^T w`` of a ``--wrench``) load the
    joints besides gravity. With ``requested`` (kg) above the capacity, one :class:`Remedy`
    per joint that cannot hold it.
    """
    if not configurations:
        raise ValueError("payload capacity needs at least one configuration")
    columns = joint_columns(robot)
    unit = Payload(1.0, np.asarray(com, dtype=float))
    labels = [c.label for c in configurations]
    gravity = np.array([gravity_torques(robot, c.q) for c in configurations], dtype=float)
    if extra_torques is not None:
        gravity = gravity + np.array(extra_torques, dtype=float).reshape(gravity.shape)
    per_kg = np.array(
        [
            wrench_torques(robot, frame, _LWA, c.q, payload_wrench(robot, frame, _LWA, c.q, unit))
            for c in configurations
        ],
        dtype=float,
    ).reshape(len(configurations), robot.nv)
    gravity = gravity.reshape(len(configurations), robot.nv)
    bounds = np.array(
        [
            statics.payload_capacities(gravity[k], per_kg[k], columns.effort_limits)
            for k in range(len(configurations))
        ]
    ).reshape(len(configurations), robot.nv)
    gravity_norm = float(np.linalg.norm(robot.model.gravity.linear))
    revolute = _revolute_columns(robot, columns)
    per_configuration = []
    for k, label in enumerate(labels):
        i = int(np.argmin(bounds[k])) if robot.nv else 0
        bound = float(bounds[k, i]) if robot.nv else np.inf
        over = np.isfinite(columns.effort_limits) & (np.abs(gravity[k]) > columns.effort_limits)
        per_configuration.append(
            ConfigurationCapacity(
                label=label,
                capacity=bound,
                limiting_joint=columns.labels[i] if np.isfinite(bound) else None,
                over_own_weight=tuple(columns.labels[j] for j in np.flatnonzero(over)),
            )
        )
    per_joint = []
    for i, name in enumerate(columns.labels):
        k = int(np.argmin(bounds[:, i]))
        per_joint.append(
            JointCapacity(
                joint=name,
                unit=columns.effort_units[i],
                limit=float(columns.effort_limits[i]),
                capacity=float(bounds[k, i]),
                label=labels[k],
                moment_arm=float(abs(per_kg[k, i]) / gravity_norm)
                if revolute[i] and gravity_norm > 0
                else None,
            )
        )
    worst = min(per_configuration, key=lambda c: c.capacity)
    remedies = (
        _remedies(gravity, per_kg, columns, revolute, labels, requested, gravity_norm, per_joint)
        if requested is not None
        else ()
    )
    return CapacityReport(
        com=unit.com,
        gravity_norm=gravity_norm,
        capacity=worst.capacity,
        limiting_joint=worst.limiting_joint,
        label=worst.label if worst.limiting_joint else None,
        per_configuration=tuple(per_configuration),
        per_joint=tuple(per_joint),
        requested=requested,
        remedies=remedies,
    )
