"""Per-column (velocity index) facts: label, units and URDF limits, in Pinocchio's nv order."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from jacobcli.kinematics.robot import Robot

_LINEAR_SUFFIXES = (":vx", ":vy", ":vz")


class JointColumns(NamedTuple):
    """One entry per Jacobian column: label, velocity and effort units, limits (inf if none)."""

    labels: tuple[str, ...]
    velocity_units: tuple[str, ...]
    effort_units: tuple[str, ...]
    velocity_limits: np.ndarray
    effort_limits: np.ndarray


def joint_columns(robot: Robot) -> JointColumns:
    """Describe every velocity coordinate of ``robot`` (translations: m/s and N)."""
    labels = robot.velocity_labels()
    velocity_units = ["rad/s"] * robot.nv
    effort_units = ["N m"] * robot.nv
    velocity_limits = np.full(robot.nv, np.inf)
    effort_limits = np.full(robot.nv, np.inf)
    for joint in robot.joints:
        for offset in range(joint.nv):
            index = joint.idx_v + offset
            linear = joint.kind == "prismatic" or labels[index].endswith(_LINEAR_SUFFIXES)
            velocity_units[index] = "m/s" if linear else "rad/s"
            effort_units[index] = "N" if linear else "N m"
            velocity_limits[index] = joint.velocity[offset]
            effort_limits[index] = joint.effort[offset]
    return JointColumns(
        labels=tuple(labels),
        velocity_units=tuple(velocity_units),
        effort_units=tuple(effort_units),
        velocity_limits=velocity_limits,
        effort_limits=effort_limits,
    )
