"""Statics: joint torques of a wrench and their ratio to the effort limits (numpy only).

``tau = J^T w`` with ``w = [fx, fy, fz, tx, ty, tz]`` expressed in the same frame as ``J``
(the power ``qdot . tau = (J qdot) . w`` is frame independent). Units: N m for revolute
columns, N for prismatic ones.
"""

from __future__ import annotations

import numpy as np


def joint_torques(jacobian: np.ndarray, wrench: np.ndarray) -> np.ndarray:
    """Generalized forces ``J^T w`` (length nv) of a 6-D wrench at the Jacobian's frame."""
    jacobian = np.asarray(jacobian, dtype=float)
    wrench = np.asarray(wrench, dtype=float).reshape(-1)
    if wrench.shape != (6,):
        raise ValueError(f"a wrench has 6 components (fx, fy, fz, tx, ty, tz), got {wrench.size}")
    return jacobian.T @ wrench


def effort_ratios(torques: np.ndarray, limits: np.ndarray) -> np.ndarray:
    """``|tau_i| / limit_i`` per column.

    An infinite limit (unactuated or unlimited) gives NaN (no ratio); a zero limit gives inf
    for a non-zero torque and 0 for a zero one.
    """
    tau = np.abs(np.asarray(torques, dtype=float))
    limits = np.asarray(limits, dtype=float)
    ratios = np.full(tau.shape, np.nan)
    positive = np.isfinite(limits) & (limits > 0)
    ratios[positive] = tau[positive] / limits[positive]
    zero = np.isfinite(limits) & (limits <= 0)
    ratios[zero] = np.where(tau[zero] > 0, np.inf, 0.0)
    return ratios


def over_limit(ratios: np.ndarray, threshold: float = 1.0) -> np.ndarray:
    """Indices whose effort ratio exceeds ``threshold`` (NaN ratios never do)."""
    ratios = np.asarray(ratios, dtype=float)
    return np.flatnonzero(np.nan_to_num(ratios, nan=-1.0) > threshold)


def holding_wrench(
    mass: float,
    gravity: np.ndarray,
    rotation: np.ndarray,
    origin: np.ndarray,
    com: np.ndarray,
    reference: str,
) -> np.ndarray:
    """The wrench the robot exerts to hold ``mass`` (kg) whose centre is ``com`` in the frame.

    ``gravity`` is the world gravity vector (m/s^2), ``rotation``/``origin`` the frame's world
    placement. The payload's weight ``m g`` acts at ``origin + rotation @ com``; the robot
    pushes back with ``f = -m g`` there, which at the frame origin is ``f`` plus the torque
    ``(rotation @ com) x f``. ``reference`` (``local``, ``world``, ``local-world-aligned``)
    says where the 6-D wrench ``[f; tau]`` is expressed, as the Jacobian it pairs with.
    """
    force = -float(mass) * np.asarray(gravity, dtype=float)
    rotation = np.asarray(rotation, dtype=float)
    offset = rotation @ np.asarray(com, dtype=float)
    if reference == "local-world-aligned":
        return np.concatenate([force, np.cross(offset, force)])
    if reference == "local":
        local = rotation.T @ force
        return np.concatenate([local, np.cross(np.asarray(com, dtype=float), local)])
    if reference == "world":
        point = np.asarray(origin, dtype=float) + offset
        return np.concatenate([force, np.cross(point, force)])
    raise ValueError(f"unknown reference '{reference}'")


def payload_capacities(
    gravity_torque: np.ndarray,
    per_kg_torque: np.ndarray,
    limits: np.ndarray,
    *,
    tolerance: float = 1e-12,
) -> np.ndarray:
    """Per joint, the largest payload (kg, >= 0) with ``|g_i + m a_i| <= limit_i``.

    ``gravity_torque`` is ``g(q)``, ``per_kg_torque`` the torque ``a(q)`` one kilogram of
    payload adds (linear in the mass). Joints without a finite limit, and joints the payload
    does not load (``|a_i| <= tolerance``) while they hold the robot, give ``inf``; a joint
    already over its limit with no payload, that more payload only loads further, gives 0.
    """
    g = np.asarray(gravity_torque, dtype=float)
    a = np.asarray(per_kg_torque, dtype=float)
    limits = np.asarray(limits, dtype=float)
    capacities = np.full(g.shape, np.inf)
    limited = np.isfinite(limits)
    loaded = limited & (np.abs(a) > tolerance)
    sign = np.sign(a[loaded])
    capacities[loaded] = np.maximum((limits[loaded] - sign * g[loaded]) / np.abs(a[loaded]), 0.0)
    unloaded_over = limited & ~loaded & (np.abs(g) > limits)
    capacities[unloaded_over] = 0.0
    return capacities


def fitting_moment_arm(
    gravity_torque: float, per_kg_torque: float, limit: float, mass: float, gravity_norm: float
) -> float:
    """The lever (m) at which ``mass`` kg loads a revolute joint exactly to its ``limit``.

    The payload's torque about the joint is ``m |g| r`` for a lever ``r`` (the distance from
    the joint axis, perpendicular to gravity); the robot's own ``g_i`` stays. Negative when
    the joint cannot hold even the robot in that direction.
    """
    sign = 1.0 if per_kg_torque >= 0 else -1.0
    return (float(limit) - sign * float(gravity_torque)) / (float(mass) * float(gravity_norm))
