"""How a user's Jacobian columns map onto jacob's (``jacob compare``).

A *reading* puts the user's ``S x R x n`` matrices into jacob's layout (``S x R x nv``, one column
per velocity coordinate) and keeps aside the columns that have no place there (extras). A
reading follows the declared column names or order, or one column-layout mistake: a joint
dropped (a column missing), an extra column (a fixed joint counted as movable), one column per
joint with the mimic joints' own columns, columns permuted.

*Column variants* are what one of jacob's columns looks like under a per-column mistake: its sign
flipped (a flipped joint axis or direction convention), or a mimic joint's contribution left out
of its target's column. Each column takes the variant closest to the user's.
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

MAX_SUBSET_MIMICS = 4
"""Up to this many mimic joints of one target, every subset of them may be left out."""


class MimicColumn(NamedTuple):
    """A mimic joint jacob's model folds into its target's column (``q = m * q_target + o``)."""

    joint: str
    target: str
    target_index: int
    multiplier: float
    offset: float


class Slot(NamedTuple):
    """What one user column holds: a velocity coordinate, a mimic joint's own column, or a
    column jacob has no place for (``number`` is the velocity index, the mimic's position in
    the robot's mimic list, or -1)."""

    kind: str  # velocity | mimic | extra
    number: int
    name: str


class Reading(NamedTuple):
    """The user's matrices in jacob's column layout, and what the layout says about them."""

    user: np.ndarray
    """``S x R x nv``: the user's columns on jacob's velocity indices (zero where none)."""
    extra: np.ndarray
    """``S x R x e``: the user's columns with no place in jacob's layout."""
    extra_columns: tuple[int, ...]
    """The user's column number of each extra column."""
    extra_names: tuple[str, ...]
    missing: tuple[int, ...] = ()
    """Velocity indices the layout says the user left out (jacob's column there is predicted
    zero under this mistake)."""
    column_map: tuple[int, ...] | None = None
    """User column k -> jacob velocity index (-1: extra; a mimic's: its target's)."""
    folded: tuple[tuple[int, int], ...] = ()
    """(user column, mimic number) of each mimic column folded into its target's column."""
    layout: str = "declared"
    """declared | pinocchio | urdf (the order of the columns, for the words)."""
    fixed_candidates: tuple[str, ...] = ()
    """Fixed joints where an unnamed extra column sits (a fixed joint counted as movable?)."""


class ColumnVariants(NamedTuple):
    """Alternatives for each of jacob's columns: ``values`` is ``V x S x 6 x nv`` (variant 0 the
    column itself), ``applies[v, j]`` whether variant v exists for column j (elsewhere its values
    are the column itself), ``flipped[v]`` whether it is sign-flipped and ``left_out[v][j]`` the
    mimic numbers it leaves out of column j."""

    values: np.ndarray
    applies: np.ndarray
    flipped: tuple[bool, ...]
    left_out: tuple[tuple[tuple[int, ...], ...], ...]


def read(
    user: np.ndarray,
    slots: Sequence[Slot],
    nv: int,
    mimics: Sequence[MimicColumn],
    *,
    fold: bool,
    layout: str = "declared",
) -> Reading:
    """Place each user column by its slot; mimic columns are folded into their target's
    (times the multiplier) when ``fold``, else kept aside as extras."""
    placement, extra_at, names, mapping, folded = _placement(tuple(slots), nv, tuple(mimics), fold)
    return Reading(
        user=user @ placement,
        extra=user[:, :, list(extra_at)],
        extra_columns=extra_at,
        extra_names=names,
        column_map=mapping,
        folded=folded,
        layout=layout,
    )


@functools.lru_cache(maxsize=256)
def _placement(
    slots: tuple[Slot, ...], nv: int, mimics: tuple[MimicColumn, ...], fold: bool
) -> tuple[
    np.ndarray, tuple[int, ...], tuple[str, ...], tuple[int, ...], tuple[tuple[int, int], ...]
]:
    """(n x nv placement matrix, extra columns, their names, column map, folded mimics)."""
    placement = np.zeros((len(slots), nv))
    extra_at: list[int] = []
    names: list[str] = []
    mapping: list[int] = []
    folded: list[tuple[int, int]] = []
    for k, slot in enumerate(slots):
        if slot.kind == "velocity":
            placement[k, slot.number] = 1.0
            mapping.append(slot.number)
        elif slot.kind == "mimic" and fold:
            mimic = mimics[slot.number]
            placement[k, mimic.target_index] = mimic.multiplier
            mapping.append(mimic.target_index)
            folded.append((k, slot.number))
        else:
            extra_at.append(k)
            names.append(slot.name)
            mapping.append(-1)
    placement.setflags(write=False)
    return placement, tuple(extra_at), tuple(names), tuple(mapping), tuple(folded)


def _variant_errors(
    user: np.ndarray, variants: ColumnVariants, rows: Sequence[int], columns: Sequence[int]
) -> np.ndarray:
    """``V x n``: user column k against each variant of jacob column ``columns[k]``."""
    values = variants.values[:, :, list(rows)][:, :, :, list(columns)]
    errors = np.max(np.abs(user[None] - values), axis=(1, 2), initial=0.0)
    return np.where(variants.applies[:, list(columns)], errors, np.inf)


def best_variant_errors(
    user: np.ndarray, variants: ColumnVariants, rows: Sequence[int], columns: Sequence[int]
) -> np.ndarray:
    """For user column k against jacob column ``columns[k]``: the error of the closest variant."""
    if not len(columns):
        return np.zeros(0)
    return np.min(_variant_errors(user, variants, rows, columns), axis=0)


def reading_error(reading: Reading, variants: ColumnVariants, rows: Sequence[int]) -> float:
    """How far a reading is from jacob's columns, each at its closest variant (extras vs zero)."""
    nv = reading.user.shape[2]
    error = float(np.max(best_variant_errors(reading.user, variants, rows, range(nv)), initial=0.0))
    return max(error, float(np.max(np.abs(reading.extra), initial=0.0)))


def velocity_slots(order: Sequence[int], labels: Sequence[str]) -> list[Slot]:
    """One velocity slot per index of ``order``."""
    return [Slot("velocity", i, labels[i]) for i in order]


def read_missing(
    user: np.ndarray,
    order: Sequence[int],
    blocks: Sequence[tuple[int, int]],
    variants: ColumnVariants,
    rows: Sequence[int],
    labels: Sequence[str],
    mimics: Sequence[MimicColumn],
) -> tuple[float, Reading] | None:
    """The user's columns are ``order`` with one joint's block (start, width) left out: the
    block whose removal matches best, with its error."""
    n = user.shape[2]
    best: tuple[float, int, int] | None = None
    for start, width in blocks:
        if len(order) - width != n:
            continue
        kept = list(order[:start]) + list(order[start + width :])
        error = float(np.max(best_variant_errors(user, variants, rows, kept), initial=0.0))
        if best is None or error < best[0]:
            best = (error, start, width)
    if best is None:
        return None
    error, start, width = best
    kept = list(order[:start]) + list(order[start + width :])
    reading = read(user, velocity_slots(kept, labels), len(labels), mimics, fold=False)
    return error, reading._replace(missing=tuple(order[start : start + width]))


def read_extra(
    user: np.ndarray,
    order: Sequence[int],
    variants: ColumnVariants,
    rows: Sequence[int],
    labels: Sequence[str],
    mimics: Sequence[MimicColumn],
    fixed_between: Sequence[tuple[str, ...]],
) -> tuple[float, Reading] | None:
    """The user's columns are ``order`` with one extra column inserted: the position where the
    rest matches best and the extra is smallest (ties: where a fixed joint sits, then first).
    ``fixed_between[k]`` names the fixed joints at insertion position k."""
    n = user.shape[2]
    if n != len(order) + 1:
        return None
    keyed = []
    for at in range(n):
        others = [k for k in range(n) if k != at]
        error = float(
            np.max(best_variant_errors(user[:, :, others], variants, rows, order), initial=0.0)
        )
        error = max(error, float(np.max(np.abs(user[:, :, at]))))
        keyed.append((error, not fixed_between[at], at))
    error, _, at = min(keyed)
    slots = velocity_slots(order, labels)
    slots.insert(at, Slot("extra", -1, f"column {at}"))
    reading = read(user, slots, len(labels), mimics, fold=False)
    return error, reading._replace(fixed_candidates=tuple(fixed_between[at]))


def read_permuted(
    user: np.ndarray,
    variants: ColumnVariants,
    rows: Sequence[int],
    labels: Sequence[str],
    mimics: Sequence[MimicColumn],
    columns: Sequence[int],
    tolerance: float,
) -> Reading | None:
    """The user's columns are ``columns`` in another order: the columns that match in place
    (within ``tolerance``) stay, the others are matched greedily over all samples, each to the
    closest free one; user columns left over (zero ones) take the free columns in order."""
    n = user.shape[2]
    if n != len(columns) or n == 0:
        return None
    in_place = best_variant_errors(user, variants, rows, columns)
    loose = [k for k in range(n) if in_place[k] > tolerance]
    if len(loose) < 2:
        return None
    targets = [columns[k] for k in loose]
    values = variants.values[:, :, list(rows)][:, :, :, targets]
    errors = np.max(np.abs(user[None, :, :, loose, None] - values[:, :, :, None, :]), axis=(1, 2))
    applies = variants.applies[:, targets]
    cost = np.min(np.where(applies[:, None, :], errors, np.inf), axis=0)
    order = np.dstack(np.unravel_index(np.argsort(cost, axis=None, kind="stable"), cost.shape))[0]
    chosen = list(columns)
    matched: set[int] = set()
    used: set[int] = set()
    for a, b in order:
        if int(a) not in matched and int(b) not in used and np.isfinite(cost[a, b]):
            chosen[loose[int(a)]] = targets[int(b)]
            matched.add(int(a))
            used.add(int(b))
    free = iter(t for b, t in enumerate(targets) if b not in used)
    for a, k in enumerate(loose):
        if a not in matched:
            chosen[k] = next(free)
    return read(user, velocity_slots(chosen, labels), len(labels), mimics, fold=False)


def column_variants(
    base: np.ndarray,
    contributions: np.ndarray,
    mimics: Sequence[MimicColumn],
    *,
    sign: bool,
    unfold: bool,
) -> ColumnVariants:
    """Variants of every column of ``base`` (``S x 6 x nv``): itself, sign-flipped (``sign``),
    without some of its mimic joints' ``contributions`` (``S x 6 x M``, ``unfold``), both."""
    nv = base.shape[2]
    values = [base]
    applies = [np.ones(nv, dtype=bool)]
    flipped = [False]
    left_out: list[tuple[tuple[int, ...], ...]] = [((),) * nv]
    if sign:
        values.append(-base)
        applies.append(np.ones(nv, dtype=bool))
        flipped.append(True)
        left_out.append(((),) * nv)
    if unfold:
        subsets = [_mimic_subsets(j, contributions, mimics) for j in range(nv)]
        for g in range(max((len(s) for s in subsets), default=0)):
            variant = base.copy()
            chosen = tuple(subsets[j][g] if g < len(subsets[j]) else () for j in range(nv))
            for j, subset in enumerate(chosen):
                if subset:
                    variant[:, :, j] -= contributions[:, :, list(subset)].sum(axis=2)
            for flip in (False, True) if sign else (False,):
                values.append(-variant if flip else variant)
                applies.append(np.array([bool(c) for c in chosen]))
                flipped.append(flip)
                left_out.append(chosen)
    return ColumnVariants(np.stack(values), np.stack(applies), tuple(flipped), tuple(left_out))


def _mimic_subsets(
    column: int, contributions: np.ndarray, mimics: Sequence[MimicColumn]
) -> list[tuple[int, ...]]:
    """Non-empty sets of the mimic joints that add something to ``column`` (all of them first)."""
    adding = [
        k
        for k, m in enumerate(mimics)
        if m.target_index == column and float(np.max(np.abs(contributions[:, :, k]))) > 0.0
    ]
    if len(adding) > MAX_SUBSET_MIMICS:
        return [tuple(adding)] + [(k,) for k in adding]
    return [
        subset
        for size in range(len(adding), 0, -1)
        for subset in itertools.combinations(adding, size)
    ]


def choose_variants(
    user: np.ndarray, variants: ColumnVariants, rows: Sequence[int], angular_only: bool = False
) -> np.ndarray:
    """Per column, the index of the variant closest to the user's (``S x R x nv``); the column
    itself wins ties. ``angular_only`` compares the angular rows only."""
    nv = user.shape[2]
    use = [k for k, r in enumerate(rows) if r >= 3] if angular_only else list(range(len(rows)))
    if not use or variants.values.shape[0] == 1:
        return np.zeros(nv, dtype=int)
    errors = _variant_errors(user[:, use], variants, [rows[k] for k in use], range(nv))
    choice = np.argmin(errors, axis=0)
    keep = errors[0] <= errors[choice, np.arange(nv)] * (1.0 + 1e-9) + 1e-15
    choice[keep] = 0
    return choice


def select(variants: ColumnVariants, choice: np.ndarray) -> np.ndarray:
    """``S x 6 x nv``: each column's chosen variant."""
    nv = variants.values.shape[3]
    return variants.values[choice, :, :, np.arange(nv)].transpose(1, 2, 0)
