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
