"""What the user declares and what the robot offers, for reading columns (``jacob compare``).

:class:`Declared` holds the user's declared convention (frame, reference, rows, column names or
the orders unnamed columns may follow); :class:`RobotFacts` what the words and layouts need
from the robot. :func:`reading_for` reads the user's columns as one layout hypothesis says.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from jacobcli.commands.compare_bank import ReferenceBank
from jacobcli.commands.compare_columns import (
    ColumnVariants,
    MimicColumn,
    Reading,
    Slot,
    read,
    read_extra,
    read_missing,
    read_permuted,
    reading_error,
    velocity_slots,
)
from jacobcli.kinematics.reference import ROW_LABELS, Reference

FIXED = -1
"""Chain entry of a joint without a velocity of its own (a fixed joint)."""
OTHER = -2
"""Chain entry of a mimic joint."""


class Declared(NamedTuple):
    """What the user says their matrices are, and how their columns may map to jacob's."""

    frame: int
    frame_name: str
    reference: Reference
    rows: str
    """vw or wv (when the matrices do not label their rows)."""
    row_labels: tuple[str, ...] | None
    """The matrices' own row labels (``vx`` ... ``wz``), when the file gives them."""
    named: tuple[Slot, ...] | None
    """One slot per named column, when the samples name their columns."""
    orders: tuple[tuple[int, ...], ...]
    """Unnamed columns: velocity indices in order (all nv, then the joints moving the frame)."""
    extended: tuple[tuple[str, tuple[Slot, ...]], ...]
    """(order name, slots): one column per joint, mimic joints included (pinocchio/urdf order;
    all joints, then those moving the frame)."""
    chain: tuple[tuple[str, int], ...]
    """URDF joints from the root to the frame: (name, velocity index, FIXED or OTHER)."""

    def rows_for(self, count: int) -> tuple[int, ...] | None:
        """jacob's row index of each of ``count`` user rows (None: no declared reading)."""
        if self.row_labels is not None:
            if count != len(self.row_labels):
                return None
            return tuple(ROW_LABELS.index(label) for label in self.row_labels)
        if count == 6:
            return (0, 1, 2, 3, 4, 5) if self.rows == "vw" else (3, 4, 5, 0, 1, 2)
        if count == 3:
            return (0, 1, 2) if self.rows == "vw" else (3, 4, 5)
        return None

    def declared_map(self, n: int) -> tuple[int, ...] | None:
        """The velocity index of each of n user columns as declared (None: no such reading)."""
        if self.named is not None:
            if len(self.named) != n or any(s.kind != "velocity" for s in self.named):
                return None
            return tuple(s.number for s in self.named)
        return next((tuple(o) for o in self.orders if len(o) == n), None)


class RobotFacts(NamedTuple):
    """What the descriptions need: labels, URDF column order, angular columns, frame names."""

    labels: tuple[str, ...]
    urdf_order: tuple[int, ...]
    angular_columns: tuple[bool, ...]
    frame_names: tuple[str, ...]
    frame_kinds: tuple[str, ...]
    nq: int
    mimics: tuple[MimicColumn, ...] = ()
    joint_of: tuple[str, ...] = ()
    """The joint of each velocity index."""

    def links_first(self, names: Sequence[str]) -> tuple[str, ...]:
        """``names`` with link frames before joint frames (stable otherwise)."""
        kind = dict(zip(self.frame_names, self.frame_kinds, strict=True))
        return tuple(sorted(names, key=lambda n: kind.get(n) != "link"))


def joint_blocks(order: Sequence[int], joint_of: Sequence[str]) -> list[tuple[int, int]]:
    """(start, width) of each run of consecutive columns of one joint in ``order``."""
    blocks: list[tuple[int, int]] = []
    for position, index in enumerate(order):
        if blocks and joint_of[order[position - 1]] == joint_of[index]:
            start, width = blocks[-1]
            blocks[-1] = (start, width + 1)
        else:
            blocks.append((position, 1))
    return blocks


def fixed_between(order: Sequence[int], chain: Sequence[tuple[str, int]]) -> list[tuple[str, ...]]:
    """For each insertion position in ``order`` (0 .. len): the fixed joints of the chain that
    sit between the columns around it (none when those joints are not on the chain)."""
    last = {index: p for p, (_, index) in enumerate(chain) if index >= 0}
    first = {index: p for p, (_, index) in reversed(list(enumerate(chain))) if index >= 0}
    found: list[tuple[str, ...]] = []
    for at in range(len(order) + 1):
        low = -1 if at == 0 else last.get(order[at - 1])
        high = len(chain) if at == len(order) else first.get(order[at])
        if low is None or high is None:
            found.append(())
            continue
        found.append(tuple(name for name, index in chain[low + 1 : high] if index == FIXED))
    return found


def _named(
    kind: str, stack: np.ndarray, slots: Sequence[Slot], facts: RobotFacts
) -> Reading | None:
    """A reading of named columns: as declared, or with one named-column mistake."""
    nv, mimics = len(facts.labels), facts.mimics
    if len(slots) != stack.shape[2]:
        return None
    kinds = {s.kind for s in slots}
    if kind == "declared":
        return read(stack, slots, nv, mimics, fold=False)
    if kind == "mimic":
        return read(stack, slots, nv, mimics, fold=True) if "mimic" in kinds else None
    if kind == "extra":
        return read(stack, slots, nv, mimics, fold=False) if "extra" in kinds else None
    if kind == "missing":
        present = {s.number for s in slots if s.kind == "velocity"}
        left = tuple(j for j in range(nv) if j not in present)
        return read(stack, slots, nv, mimics, fold=False)._replace(missing=left) if left else None
    return None


def reading_for(
    kind: str,
    stack: np.ndarray,
    variants: ColumnVariants,
    rows: Sequence[int],
    declared: Declared,
    facts: RobotFacts,
    bank: ReferenceBank,
    tolerance: float,
) -> Reading | None:
    """The user's columns (``S x R x n``) read as layout ``kind`` says (None: it cannot apply):
    declared, permuted, nq, missing (a joint dropped), extra (a column jacob has no joint for) or
    mimic (one column per joint, mimic joints' own columns folded into their targets').
    ``tolerance`` (absolute) tells a column that matches in place."""
    n, labels, mimics = stack.shape[2], facts.labels, facts.mimics
    nv = len(labels)
    if kind == "nq":
        if n != facts.nq or facts.nq == nv:
            return None
        user = np.einsum("srq,sqv->srv", stack, bank.dq_dv())
        return Reading(user, stack[:, :, :0], (), ())
    if kind == "permuted":
        expected = declared.declared_map(n)
        if expected is None:
            return None
        reading = read_permuted(stack, variants, rows, labels, mimics, expected, tolerance)
        if reading is None or reading.column_map == expected:
            return None
        return reading
    if declared.named is not None:
        return _named(kind, stack, declared.named, facts)
    if kind == "declared":
        order = next((o for o in declared.orders if len(o) == n), None)
        if order is None:
            return None
        return read(stack, velocity_slots(order, labels), nv, mimics, fold=False)
    candidates: list[tuple[float, Reading]] = []
    for order in declared.orders:
        found = None
        if kind == "missing":
            blocks = joint_blocks(order, facts.joint_of)
            found = read_missing(stack, order, blocks, variants, rows, labels, mimics)
        elif kind == "extra":
            between = fixed_between(order, declared.chain)
            found = read_extra(stack, order, variants, rows, labels, mimics, between)
        if found is not None:
            candidates.append(found)
    if kind == "mimic":
        for layout, slots in declared.extended:
            if len(slots) == n:
                reading = read(stack, slots, nv, mimics, fold=True, layout=layout)
                candidates.append((reading_error(reading, variants, rows), reading))
    if not candidates:
        return None
    return min(candidates, key=lambda c: c[0])[1]
