"""Damped least squares, adaptive damping and null-space secondary tasks (numpy only).

DLS: ``qdot = J^T (J J^T + lambda^2 I)^-1 xi = sum_i sigma_i / (sigma_i^2 + lambda^2) v_i u_i^T xi``
(computed through the SVD). With ``lambda = 0`` it is the rank-truncated pseudo-inverse.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from jacobcli.numerics.linalg import (
    DEFAULT_ABS_TOL,
    DEFAULT_RANK_TOL,
    analyze,
    null_space_projector,
)

DEFAULT_DAMPING = 1e-3
DEFAULT_EPSILON = 0.05
"""Adaptive damping starts when sigma_min drops below this (task units, e.g. m/s per rad/s)."""
DEFAULT_LAMBDA_MAX = 0.1
"""Extra damping reached at sigma_min = 0 with adaptive damping."""


class DlsSolution(NamedTuple):
    """A damped least-squares solve of ``J qdot = xi``.

    ``inverse`` is the n x m damped inverse; ``gains`` are sigma/(sigma^2 + lambda^2) per
    singular direction and ``pinv_gains`` the undamped 1/sigma (inf where sigma = 0).
    """

    qdot: np.ndarray
    inverse: np.ndarray
    damping: float
    singular_values: np.ndarray
    gains: np.ndarray
    pinv_gains: np.ndarray


class NullSpaceTerm(NamedTuple):
    """A secondary joint velocity ``z`` projected by ``N = I - J^# J``.

    ``projected`` is ``N_damped z`` (what is added to qdot); ``leakage`` is
    ``||J N_damped z||`` (task velocity it disturbs, in task units) and ``exact_leakage``
    ``||J N_exact z||`` with the exact projector (zero up to rounding).
    """

    secondary: np.ndarray
    projected: np.ndarray
    leakage: float
    exact_leakage: float


def adaptive_damping(
    sigma_min: float,
    base: float = DEFAULT_DAMPING,
    epsilon: float = DEFAULT_EPSILON,
    lambda_max: float = DEFAULT_LAMBDA_MAX,
) -> float:
    """Damping that grows only near a singularity.

    ``lambda^2 = base^2 + (1 - (sigma_min / epsilon)^2) * lambda_max^2`` when
    ``sigma_min < epsilon``, else ``base`` (continuous at epsilon, ``sqrt(base^2 +
    lambda_max^2)`` at sigma_min = 0).
    """
    if epsilon <= 0 or sigma_min >= epsilon:
        return float(base)
    ratio = max(sigma_min, 0.0) / epsilon
    return float(np.sqrt(base**2 + (1.0 - ratio**2) * lambda_max**2))


def direction_gains(singular_values: np.ndarray, damping: float) -> tuple[np.ndarray, np.ndarray]:
    """Per-direction gains: damped ``sigma/(sigma^2 + lambda^2)`` and undamped ``1/sigma``."""
    s = np.asarray(singular_values, dtype=float)
    denominator = s**2 + damping**2
    damped = np.divide(s, denominator, out=np.zeros_like(s), where=denominator > 0)
    with np.errstate(divide="ignore"):
        pinv = np.where(s > 0, 1.0 / np.where(s > 0, s, 1.0), np.inf)
    return damped, pinv


def damped_solve(
    jacobian: np.ndarray,
    twist: np.ndarray,
    damping: float = DEFAULT_DAMPING,
    rank_tol: float = DEFAULT_RANK_TOL,
    abs_tol: float = DEFAULT_ABS_TOL,
) -> DlsSolution:
    """Solve ``J qdot = xi`` by DLS; ``damping`` = lambda (0: truncated pseudo-inverse)."""
    svd = analyze(jacobian, rank_tol, abs_tol)
    gains, pinv_gains = direction_gains(svd.singular_values, damping)
    if damping == 0:
        gains = np.where(svd.singular_values > svd.threshold, pinv_gains, 0.0)
    inverse = (svd.right * gains) @ svd.left.T
    return DlsSolution(
        qdot=inverse @ np.asarray(twist, dtype=float),
        inverse=inverse,
        damping=float(damping),
        singular_values=svd.singular_values,
        gains=gains,
        pinv_gains=pinv_gains,
    )


def null_space_term(
    jacobian: np.ndarray,
    secondary: np.ndarray,
    inverse: np.ndarray,
    rank_tol: float = DEFAULT_RANK_TOL,
    abs_tol: float = DEFAULT_ABS_TOL,
) -> NullSpaceTerm:
    """Project the secondary velocity ``z`` with ``I - inverse @ J`` and measure its leakage."""
    jacobian = np.asarray(jacobian, dtype=float)
    z = np.asarray(secondary, dtype=float)
    damped_projector = np.eye(jacobian.shape[1]) - inverse @ jacobian
    projected = damped_projector @ z
    exact = null_space_projector(jacobian, rank_tol, abs_tol) @ z
    return NullSpaceTerm(
        secondary=z,
        projected=projected,
        leakage=float(np.linalg.norm(jacobian @ projected)),
        exact_leakage=float(np.linalg.norm(jacobian @ exact)),
    )


def velocity_limit_scale(qdot: np.ndarray, limits: np.ndarray) -> float:
    """Largest factor in (0, 1] keeping ``|qdot_i| <= limit_i`` (non-finite or <= 0 ignored)."""
    qdot = np.abs(np.asarray(qdot, dtype=float))
    limits = np.asarray(limits, dtype=float)
    usable = np.isfinite(limits) & (limits > 0) & (qdot > limits)
    if not np.any(usable):
        return 1.0
    return float(np.min(limits[usable] / qdot[usable]))
