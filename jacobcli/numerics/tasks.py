"""Task rows of a 6-row Jacobian: which directions matter, with which weights (numpy only).

A task picks rows of ``[vx, vy, vz, wx, wy, wz]`` (``all``, ``linear``, ``angular`` or a comma
list such as ``vx,vy,wz``) and scales each by a positive weight. ``--length-scale L`` (metres)
multiplies the angular rows by L so that linear (m/s) and angular (rad/s -> m/s at radius L)
rows share a unit. With linear and angular rows and no weights the task has *mixed units*:
singular values, condition numbers and manipulability then compare metres with radians.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from jacobcli import bounds
from jacobcli.errors import UsageError

ROWS: tuple[str, ...] = ("vx", "vy", "vz", "wx", "wy", "wz")
LINEAR_ROWS = (0, 1, 2)
ANGULAR_ROWS = (3, 4, 5)
_NAMED = {"all": (0, 1, 2, 3, 4, 5), "linear": LINEAR_ROWS, "angular": ANGULAR_ROWS}

MIXED_UNITS_WARNING = (
    "task mixes linear (m/s) and angular (rad/s) rows without weights: singular values, the "
    "condition number and manipulability compare metres with radians; pass --length-scale L "
    "or --weights"
)


class TaskSpec(NamedTuple):
    """Selected rows (indices into ``[vx..wz]``), their labels and weights.

    ``weights`` has one positive entry per selected row; ``weighted`` is True when the user
    gave weights or a length scale; ``mixed_units`` is True for unweighted linear + angular.
    """

    rows: tuple[int, ...]
    labels: tuple[str, ...]
    weights: tuple[float, ...]
    weighted: bool
    length_scale: float | None
    mixed_units: bool

    @property
    def size(self) -> int:
        """Number of selected rows."""
        return len(self.rows)


def parse_rows(text: str) -> tuple[int, ...]:
    """Parse ``all``, ``linear``, ``angular`` or a comma list of ``vx..wz`` into row indices."""
    key = text.strip().lower()
    if key in _NAMED:
        return _NAMED[key]
    rows: list[int] = []
    for part in (p.strip() for p in key.replace(" ", ",").split(",")):
        if not part:
            continue
        if part not in ROWS:
            raise UsageError(
                f"--task: unknown row '{part}' (all, linear, angular, or a list of "
                f"{', '.join(ROWS)})"
            )
        if ROWS.index(part) in rows:
            raise UsageError(f"--task: row '{part}' given twice")
        rows.append(ROWS.index(part))
    if not rows:
        raise UsageError("--task selects no rows")
    return tuple(sorted(rows))


def parse_numbers(text: str, option: str) -> list[float]:
    """Parse ``a,b,c`` (commas and/or spaces) into finite floats, naming ``option`` on error."""
    parts = [p for p in text.replace(",", " ").split() if p]
    try:
        values = [bounds.parse_float(p) for p in parts]
    except ValueError as error:
        raise UsageError(f"{option} expects numbers separated by commas: {error}") from error
    if not all(math.isfinite(v) for v in values):
        raise UsageError(f"{option}: values must be finite")
    return values


def make_task(
    task: str = "all",
    weights: Sequence[float] | None = None,
    length_scale: float | None = None,
) -> TaskSpec:
    """Build a :class:`TaskSpec`; weights are one per selected row, length scale in metres."""
    rows = parse_rows(task)
    if weights is not None and length_scale is not None:
        raise UsageError("give --weights or --length-scale, not both")
    if weights is not None:
        if len(weights) != len(rows):
            raise UsageError(
                f"--weights has {len(weights)} values for {len(rows)} task rows "
                f"({', '.join(ROWS[r] for r in rows)})"
            )
        if not all(math.isfinite(w) and w > 0 for w in weights):
            raise UsageError("--weights must be positive and finite")
        values = tuple(float(w) for w in weights)
    elif length_scale is not None:
        if not (math.isfinite(length_scale) and length_scale > 0):
            raise UsageError("--length-scale must be a positive length in metres")
        values = tuple(float(length_scale) if r in ANGULAR_ROWS else 1.0 for r in rows)
    else:
        values = (1.0,) * len(rows)
    has_linear = any(r in LINEAR_ROWS for r in rows)
    has_angular = any(r in ANGULAR_ROWS for r in rows)
    weighted = weights is not None or length_scale is not None
    return TaskSpec(
        rows=rows,
        labels=tuple(ROWS[r] for r in rows),
        weights=values,
        weighted=weighted,
        length_scale=float(length_scale) if length_scale is not None else None,
        mixed_units=has_linear and has_angular and not weighted,
    )


def task_matrix(matrix: np.ndarray, task: TaskSpec) -> np.ndarray:
    """Selected, weighted rows ``W S A`` of a 6-row matrix (a Jacobian or a 6 x k block)."""
    return np.asarray(matrix, dtype=float)[list(task.rows)] * np.asarray(task.weights)[:, None]


def task_vector(vector: np.ndarray, task: TaskSpec) -> np.ndarray:
    """Selected, weighted entries ``W S v`` of a 6-vector (a twist or a pose error)."""
    return np.asarray(vector, dtype=float)[list(task.rows)] * np.asarray(task.weights)


def unweight(vector: np.ndarray, task: TaskSpec) -> np.ndarray:
    """Undo the weights of a task-space vector (back to m/s and rad/s)."""
    return np.asarray(vector, dtype=float) / np.asarray(task.weights)
