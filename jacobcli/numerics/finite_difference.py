"""Central differences, error statistics against a reference, and step-size sweep bookkeeping.

Pure numpy: nothing here knows about robots. Matrices are 6 x n with rows
``[vx, vy, vz, wx, wy, wz]`` (rows 0-2 linear, 3-5 angular).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

DEFAULT_EPS = 1e-5
"""Default central-difference step (rad or m per tangent direction): the sweep minimum on
Panda, UR5 and the sample robots (error ~1e-11, against ~1e-10 at 1e-6)."""
DEFAULT_ATOL = 1e-6
DEFAULT_RTOL = 1e-5
"""Default tolerances of the finite-difference check: a configuration passes when
``max |J - J_fd| <= atol + rtol * max |J|``."""

SWEEP_STEPS: tuple[float, ...] = tuple(10.0**-k for k in range(1, 11))
"""Steps of ``--eps-sweep``: 1e-1 down to 1e-10."""

LINEAR_ROWS = slice(0, 3)
ANGULAR_ROWS = slice(3, 6)


def central_difference(plus: np.ndarray, minus: np.ndarray, eps: float) -> np.ndarray:
    """``(f(x + eps) - f(x - eps)) / (2 eps)``: truncation error O(eps^2)."""
    return (np.asarray(plus) - np.asarray(minus)) / (2.0 * eps)


def _margin(error: float, allowed: float) -> float:
    """``error / allowed`` (> 1 fails); NaN errors and any error over a zero threshold fail."""
    if math.isnan(error):
        return math.inf
    if allowed > 0:
        return error / allowed
    return math.inf if error > 0 else 0.0


def allowed_error(atol: float, rtol: float, scale: float) -> float:
    """The pass threshold ``atol + rtol * scale`` (scale: the largest magnitude compared)."""
    return float(atol + rtol * scale)


class ErrorStats(NamedTuple):
    """How far a candidate matrix is from a reference, element-wise (absolute values).

    ``column_max`` has one entry per column; ``worst_row``/``worst_column`` locate ``max_abs``;
    ``scale`` is the largest magnitude in the reference (for relative tolerances).
    """

    max_abs: float
    max_linear: float
    max_angular: float
    column_max: np.ndarray
    worst_row: int
    worst_column: int
    scale: float


def error_stats(candidate: np.ndarray, reference: np.ndarray) -> ErrorStats:
    """Compare two 6 x n matrices (rows linear then angular); NaN counts as infinite error."""
    candidate = np.asarray(candidate, dtype=float)
    reference = np.asarray(reference, dtype=float)
    if candidate.shape != reference.shape:
        raise ValueError(f"shape mismatch: {candidate.shape} vs {reference.shape}")
    if candidate.size == 0:
        return ErrorStats(0.0, 0.0, 0.0, np.zeros(candidate.shape[1]), 0, 0, 0.0)
    error = np.abs(candidate - reference)
    error[~np.isfinite(error)] = np.inf
    flat = int(np.argmax(error))
    row, column = divmod(flat, error.shape[1])
    return ErrorStats(
        max_abs=float(error[row, column]),
        max_linear=float(error[LINEAR_ROWS].max()),
        max_angular=float(error[ANGULAR_ROWS].max()),
        column_max=error.max(axis=0),
        worst_row=row,
        worst_column=column,
        scale=float(np.max(np.abs(reference))),
    )


class WorstCase(NamedTuple):
    """The worst of many comparisons, keeping only summary numbers (no per-sample arrays)."""

    max_abs: float
    max_linear: float
    max_angular: float
    column_max: np.ndarray
    worst_label: str | None
    worst_index: int | None
    worst_column: int | None
    worst_margin: float
    """Largest ``error / allowed`` seen (> 1 means a failure)."""
    failures: int
    configurations: int


class WorstCaseAccumulator:
    """Running maxima over configurations: per-column maxima and the worst sample's label."""

    def __init__(self, ncols: int) -> None:
        self._column_max = np.zeros(ncols)
        self._max_linear = 0.0
        self._max_angular = 0.0
        self._max_abs = 0.0
        self._worst_label: str | None = None
        self._worst_index: int | None = None
        self._worst_column: int | None = None
        self._worst_margin = 0.0
        self._failures = 0
        self._count = 0

    def add(self, label: str, stats: ErrorStats, allowed: float, columns: np.ndarray) -> float:
        """Record one comparison whose columns map to ``columns``; return ``error / allowed``."""
        index = self._count
        self._count += 1
        if stats.column_max.size:
            np.maximum.at(self._column_max, columns, stats.column_max)
        self._max_linear = max(self._max_linear, stats.max_linear)
        self._max_angular = max(self._max_angular, stats.max_angular)
        margin = _margin(stats.max_abs, allowed)
        if margin > 1.0:
            self._failures += 1
        if self._worst_label is None or margin > self._worst_margin:
            self._worst_margin = margin
            self._worst_label = label
            self._worst_index = index
            self._worst_column = int(columns[stats.worst_column]) if columns.size else None
        self._max_abs = max(self._max_abs, stats.max_abs)
        return margin

    def result(self) -> WorstCase:
        """Freeze the maxima seen so far."""
        return WorstCase(
            max_abs=self._max_abs,
            max_linear=self._max_linear,
            max_angular=self._max_angular,
            column_max=self._column_max.copy(),
            worst_label=self._worst_label,
            worst_index=self._worst_index,
            worst_column=self._worst_column,
            worst_margin=self._worst_margin,
            failures=self._failures,
            configurations=self._count,
        )


class SweepPoint(NamedTuple):
    """The worst finite-difference error over all sampled configurations at one step."""

    eps: float
    max_error: float


class EpsSweep(NamedTuple):
    """Error against step size: truncation dominates at large steps, rounding at small ones."""

    points: tuple[SweepPoint, ...]
    best_eps: float
    best_error: float
    u_shaped: bool


def summarize_sweep(steps: Sequence[float], errors: Sequence[float]) -> EpsSweep:
    """Name the best step and say whether the error curve dips and rises again (U shape).

    U-shaped means the minimum is at an interior step and both ends are at least ten times
    larger than it.
    """
    if len(steps) != len(errors) or not steps:
        raise ValueError("steps and errors must be non-empty and of equal length")
    values = np.nan_to_num(np.asarray(errors, dtype=float), nan=np.inf)
    best = int(np.argmin(values))
    interior = 0 < best < len(values) - 1
    u_shaped = bool(interior and values[0] >= 10 * values[best] and values[-1] >= 10 * values[best])
    return EpsSweep(
        points=tuple(SweepPoint(float(s), float(e)) for s, e in zip(steps, errors, strict=True)),
        best_eps=float(steps[best]),
        best_error=float(values[best]),
        u_shaped=u_shaped,
    )


class ScalarWorst(NamedTuple):
    """The worst of many scalar residuals: value, its threshold and where it happened."""

    max_error: float
    allowed: float
    worst_label: str | None
    worst_margin: float
    failures: int
    configurations: int

    @property
    def passed(self) -> bool:
        """True when no residual exceeded its threshold."""
        return self.failures == 0


class ScalarWorstTracker:
    """Running worst case of a scalar residual judged against ``atol + rtol * scale``."""

    def __init__(self, atol: float, rtol: float) -> None:
        self.atol = atol
        self.rtol = rtol
        self._max_error = 0.0
        self._allowed = atol
        self._label: str | None = None
        self._margin = 0.0
        self._failures = 0
        self._count = 0

    def add(self, label: str, error: float, scale: float = 0.0) -> None:
        """Record one residual (NaN counts as a failure)."""
        allowed = allowed_error(self.atol, self.rtol, scale)
        error = math.inf if math.isnan(error) else float(error)
        margin = _margin(error, allowed)
        self._count += 1
        if margin > 1.0:
            self._failures += 1
        if self._label is None or margin > self._margin:
            self._label, self._margin, self._allowed = label, float(margin), allowed
        self._max_error = max(self._max_error, error)

    def result(self) -> ScalarWorst:
        """Freeze the worst case seen so far."""
        return ScalarWorst(
            max_error=self._max_error,
            allowed=self._allowed,
            worst_label=self._label,
            worst_margin=self._margin,
            failures=self._failures,
            configurations=self._count,
        )
