"""The records of a ``jacob compare`` diagnosis: hypotheses (combinations of mistakes) and
their explanations in words and numbers."""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from typing import NamedTuple

from jacobcli.kinematics.reference import Reference

DEGREE = math.pi / 180.0
SCALES: tuple[tuple[str, float], ...] = tuple(
    (part, factor)
    for part in ("all", "angular-rows", "angular-columns")
    for factor in (DEGREE, 1.0 / DEGREE)
)
"""(where, factor): the user's matrix equals jacob's with that part multiplied by factor."""

MAX_MISTAKES = 2
OFFSET_MIN = 1e-6
"""An offset point closer than this (m) to the frame's origin is no offset."""
LAYOUTS = ("permuted", "nq", "missing", "extra", "mimic")


class Hypothesis(NamedTuple):
    """One combination of mistakes (defaults: none)."""

    transposed: bool = False
    swapped_rows: bool = False
    scale: tuple[str, float] | None = None
    columns: str = "declared"  # declared | permuted | nq | missing | extra | mimic
    reference: Reference | None = None
    frame: int | None = None
    offset: bool = False
    sign: bool = False
    unfold: bool = False

    def mistakes(self) -> int:
        """How many conventions differ from the declared ones."""
        return sum(
            (
                self.transposed,
                self.swapped_rows,
                self.scale is not None,
                self.columns != "declared",
                self.reference is not None,
                self.frame is not None,
                self.offset,
                self.sign,
                self.unfold,
            )
        )


class MimicFold(NamedTuple):
    """A mimic joint the user did not fold into its target's column (``column`` None) or gave
    its own column (the user's column number)."""

    mimic: str
    target: str
    multiplier: float
    column: int | None


class Explanation(NamedTuple):
    """A hypothesis scored on every sample: residual (max abs error) and what it says."""

    messages: tuple[str, ...]
    kinds: tuple[str, ...]
    mistakes: int
    residual: float
    relative_residual: float
    passed: bool
    reference: str
    frame: str
    frame_twins: tuple[str, ...] = ()
    offset: tuple[float, float, float] | None = None
    offset_frames: tuple[str, ...] = ()
    column_map: tuple[int, ...] | None = None
    worst: tuple[str, str] | None = None
    """(row, column) of the largest remaining difference after the correction."""
    column_mismatch: float = 0.0
    """Mean over the columns that are nonzero on either side of min(1, column error / largest
    entry of the column): 0 when every column is explained, 1 when none is. The closest
    hypotheses are ranked by it (scale-fair: shrinking a matrix explains nothing)."""
    sign_flipped: tuple[str, ...] = ()
    missing_columns: tuple[str, ...] = ()
    extra_columns: tuple[str, ...] = ()
    mimic_folds: tuple[MimicFold, ...] = ()


def combine(axes: Sequence[Sequence[Hypothesis]]) -> list[Hypothesis]:
    """Every combination of at most ``MAX_MISTAKES`` mistakes, one per axis (none first); a
    frame and a point offset never go together (an offset lands on a frame itself)."""
    found = [Hypothesis()]
    for count in range(1, MAX_MISTAKES + 1):
        for chosen in itertools.combinations(axes, count):
            if any(a[0].frame is not None for a in chosen) and any(a[0].offset for a in chosen):
                continue
            for parts in itertools.product(*chosen):
                merged = Hypothesis()
                for part in parts:
                    merged = _merge(merged, part)
                found.append(merged)
    return found


def _merge(a: Hypothesis, b: Hypothesis) -> Hypothesis:
    default = Hypothesis()
    changes = {
        name: getattr(b, name) for name in a._fields if getattr(b, name) != getattr(default, name)
    }
    return a._replace(**changes)


def drop_frames_explained_by_offset(found: Sequence[Explanation]) -> tuple[Explanation, ...]:
    """A point offset that lands on a frame says more than 'matches that frame': keep one."""
    located = {
        (name, tuple(k for k in e.kinds if k != "offset"))
        for e in found
        for name in e.offset_frames
    }
    return tuple(
        e
        for e in found
        if not (
            "frame" in e.kinds
            and any(
                (name, tuple(k for k in e.kinds if k != "frame")) in located
                for name in e.frame_twins
            )
        )
    )
