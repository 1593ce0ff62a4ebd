"""Which convention does a user's Jacobian actually follow? (``jacob compare`` diagnosis).

A hypothesis undoes up to two classic mistakes (transposed matrix, ``[w, v]`` rows, degrees,
a column layout: permuted, nq-sized, a joint's column missing, an extra column, mimic joints'
own columns; another reference frame, another frame, a point offset from the frame; columns
with their sign flipped, mimic joints not folded into their target's column) and is scored
against *all* samples at once: the max absolute error between the user's matrices, so
transformed, and jacob's. The hypotheses that pass the tolerance with the fewest mistakes are
the diagnosis; otherwise the closest ones (by the worst column's relative error) are partial.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from jacobcli.commands.compare_bank import ReferenceBank
from jacobcli.commands.compare_columns import (
    ColumnVariants,
    Reading,
    choose_variants,
    column_variants,
    select,
)
from jacobcli.commands.compare_hypotheses import (
    LAYOUTS,
    OFFSET_MIN,
    SCALES,
    Explanation,
    Hypothesis,
    MimicFold,
    combine,
    drop_frames_explained_by_offset,
)
from jacobcli.commands.compare_layouts import Declared, RobotFacts, reading_for
from jacobcli.commands.compare_offset import shifted_variants, solve_offset
from jacobcli.commands.compare_words import describe
from jacobcli.kinematics.reference import ROW_LABELS, Reference


class Scored(NamedTuple):
    """A hypothesis applied: the user's matrices and jacob's, ``S x R x (nv + extras)``."""

    hypothesis: Hypothesis
    user: np.ndarray
    predicted: np.ndarray
    rows: tuple[int, ...]
    reading: Reading
    offset: np.ndarray | None
    flipped: tuple[int, ...]
    left_out: tuple[tuple[int, tuple[int, ...]], ...]

    @property
    def column_map(self) -> tuple[int, ...] | None:
        """User column k -> jacob velocity index."""
        return self.reading.column_map


def _swap_rows(rows: tuple[int, ...]) -> tuple[int, ...]:
    return tuple((r + 3) % 6 for r in rows)


class Diagnoser:
    """Scores hypotheses about the user's matrices against jacob's, all samples together."""

    def __init__(
        self,
        users: Sequence[np.ndarray],
        bank: ReferenceBank,
        declared: Declared,
        facts: RobotFacts,
        atol: float,
        rtol: float,
    ) -> None:
        self.raw = [np.asarray(u, dtype=float) for u in users]
        self.bank = bank
        self.declared = declared
        self.facts = facts
        self.atol = atol
        self.rtol = rtol
        self.nv = bank.robot.nv
        self.twins: dict[int, list[str]] = {}
        """Frame index -> names of the frames with the same Jacobians (itself first)."""
        self._rows_cache: dict[tuple[object, ...], tuple[np.ndarray, tuple[int, ...]] | None] = {}
        self._variants_cache: dict[tuple[object, ...], ColumnVariants | None] = {}

    # ----- applying a hypothesis ---------------------------------------------------------------
    def _user_rows(self, h: Hypothesis) -> tuple[np.ndarray, tuple[int, ...]] | None:
        """The user's matrices with rows in jacob's order, and the jacob row of each (cached)."""
        key = (
            h.transposed,
            h.swapped_rows,
            h.scale if h.scale and h.scale[0] != "angular-columns" else None,
        )
        if key not in self._rows_cache:
            self._rows_cache[key] = self._rows_of(h)
        return self._rows_cache[key]

    def _rows_of(self, h: Hypothesis) -> tuple[np.ndarray, tuple[int, ...]] | None:
        if h.transposed and self.declared.row_labels is not None:
            return None
        mats = [u.T if h.transposed else u for u in self.raw]
        if len({m.shape for m in mats}) != 1:
            return None
        rows = self.declared.rows_for(mats[0].shape[0])
        if rows is None:
            return None
        if h.swapped_rows:
            rows = _swap_rows(rows)
        order = np.argsort(rows)
        stack = np.stack(mats)[:, order]
        rows = tuple(rows[i] for i in order)
        if h.scale is not None and h.scale[0] != "angular-columns":
            part, factor = h.scale
            if part == "all":
                stack = stack / factor
            else:
                angular = [k for k, r in enumerate(rows) if r >= 3]
                if not angular or len(angular) == len(rows):
                    return None
                stack = stack.copy()
                stack[:, angular] /= factor
        return stack, rows

    def _variants(self, h: Hypothesis, frame: int, reference: Reference) -> ColumnVariants | None:
        """Jacob's columns of ``frame`` and their sign/mimic variants (cached)."""
        key = (frame, reference, h.sign, h.unfold)
        if key not in self._variants_cache:
            self._variants_cache[key] = self._variants_of(h, frame, reference)
        return self._variants_cache[key]

    def _variants_of(
        self, h: Hypothesis, frame: int, reference: Reference
    ) -> ColumnVariants | None:
        base = self.bank.jacobians(frame, reference)
        contributions = self.bank.mimic_contributions(frame, reference) if h.unfold else None
        variants = column_variants(
            base,
            contributions if contributions is not None else np.zeros((*base.shape[:2], 0)),
            self.facts.mimics,
            sign=h.sign,
            unfold=h.unfold,
        )
        if h.unfold and len(variants.flipped) == (2 if h.sign else 1):
            return None  # no mimic joint adds to any column of this frame
        return variants

    def _column_factor(self, h: Hypothesis) -> np.ndarray:
        factor = np.ones(self.nv)
        if h.scale is not None and h.scale[0] == "angular-columns":
            factor[np.array(self.facts.angular_columns, dtype=bool)] = h.scale[1]
        return factor

    def score(self, h: Hypothesis) -> Scored | None:
        """Transform the user's matrices and jacob's as ``h`` says; None if it cannot apply."""
        prepared = self._user_rows(h)
        if prepared is None:
            return None
        stack, rows = prepared
        reference = h.reference or self.declared.reference
        frame = self.declared.frame if h.frame is None else h.frame
        variants = self._variants(h, frame, reference)
        if variants is None:
            return None
        factor = self._column_factor(h)
        scaled = variants._replace(values=variants.values * factor)
        reading = reading_for(
            h.columns, stack, scaled, rows, self.declared, self.facts, self.bank, self.atol
        )
        if reading is None:
            return None
        user = reading.user / factor
        offset = None
        if h.offset:
            _, rotations = self.bank.placements(self.declared.frame)
            first = select(variants, choose_variants(user, variants, rows, angular_only=True))
            offset = solve_offset(user, first, rotations, reference, rows)
            if offset is None or float(np.linalg.norm(offset)) < OFFSET_MIN:
                return None
            variants = shifted_variants(variants, rotations, reference, offset)
        choice = choose_variants(user, variants, rows)
        flipped = tuple(int(j) for j in np.flatnonzero(np.array(variants.flipped)[choice]))
        left_out = tuple(
            (j, variants.left_out[int(v)][j])
            for j, v in enumerate(choice)
            if variants.left_out[int(v)][j]
        )
        if (h.sign and not flipped) or (h.unfold and not left_out):
            return None
        predicted = select(variants, choice)[:, list(rows)]
        if h.columns == "missing":
            moving = [j for j in reading.missing if self._moves(predicted[:, :, j])]
            if not moving:
                return None
            reading = reading._replace(missing=tuple(moving))
            predicted[:, :, list(moving)] = 0.0
        extra_zero = np.zeros(reading.extra.shape)
        return Scored(
            h,
            np.concatenate([user, reading.extra], axis=2),
            np.concatenate([predicted, extra_zero], axis=2),
            rows,
            reading,
            offset,
            flipped,
            left_out,
        )

    def _moves(self, column: np.ndarray) -> bool:
        return bool(np.max(np.abs(column), initial=0.0) > self.atol)

    def passes(self, scored: Scored) -> bool:
        """Every entry within ``atol + rtol * |jacob's value|`` (and no column jacob lacks,
        unless the hypothesis is that there is one)."""
        if scored.reading.extra.shape[2] and scored.hypothesis.columns != "extra":
            return False
        error = np.abs(scored.user - scored.predicted)
        return bool(np.all(error <= self.atol + self.rtol * np.abs(scored.predicted)))

    def mismatch(self, scored: Scored) -> float:
        """Mean over the columns nonzero on either side of min(1, error / largest entry)."""
        error = np.max(np.abs(scored.user - scored.predicted), axis=(0, 1), initial=0.0)
        size = np.maximum(
            np.max(np.abs(scored.user), axis=(0, 1), initial=0.0),
            np.max(np.abs(scored.predicted), axis=(0, 1), initial=0.0),
        )
        active = size > self.atol
        if not active.any():
            return 0.0
        return float(np.mean(np.minimum(1.0, error[active] / size[active])))

    def rank(self, scored: Scored) -> tuple[float, int]:
        """Sort key of a partial explanation: its mismatch, doubled per mistake (a mistake more
        must at least halve the mismatch to rank higher: an offset fitted to noise does not)."""
        mistakes = scored.hypothesis.mistakes()
        return self.mismatch(scored) * 2.0**mistakes, mistakes

    # ----- enumerating ------------------------------------------------------------------------
    def _axes(self) -> list[list[Hypothesis]]:
        declared = self.declared
        others = [r for r in Reference if r is not declared.reference]
        frames = self._distinct_frames()
        axes = [
            [Hypothesis(transposed=True)],
            [Hypothesis(swapped_rows=True)],
            [Hypothesis(scale=s) for s in SCALES if self._scale_applies(s)],
            [Hypothesis(columns=c) for c in LAYOUTS],
            [Hypothesis(reference=r) for r in others],
            [Hypothesis(frame=f) for f in frames],
            [Hypothesis(sign=True)],
        ]
        if self.facts.mimics:
            axes.append([Hypothesis(unfold=True)])
        if declared.reference is not Reference.WORLD:
            axes.append([Hypothesis(offset=True)])
        return axes

    def _scale_applies(self, scale: tuple[str, float]) -> bool:
        """Revolute-column scaling differs from scaling everything only if another column moves."""
        if scale[0] != "angular-columns":
            return True
        angular = np.array(self.facts.angular_columns, dtype=bool)
        base = self.bank.jacobians(self.declared.frame, self.declared.reference)
        return bool(angular.any()) and bool(np.any(base[:, :, ~angular] != 0))

    def _distinct_frames(self) -> list[int]:
        """One frame per distinct Jacobian (in every reference), the declared frame's twins out.

        Frames are compared within groups of the same moving columns (cheap), then exactly.
        """
        groups: dict[bytes, list[tuple[int, np.ndarray]]] = {}
        firsts: list[int] = []
        order = [self.declared.frame] + [
            i for i in range(self.bank.robot.model.nframes) if i != self.declared.frame
        ]
        for index in order:
            stacked = np.stack([self.bank.jacobians(index, r) for r in Reference])
            moving = np.any(np.abs(stacked) > 1e-12, axis=(0, 1, 2))
            signature = stacked.ravel()
            group = groups.setdefault(np.packbits(moving).tobytes(), [])
            name = self.facts.frame_names[index]
            for first, other in group:
                if np.allclose(signature, other, atol=1e-12, rtol=0):
                    if name not in self.twins[first]:
                        self.twins[first].append(name)
                    break
            else:
                group.append((index, signature))
                firsts.append(index)
                self.twins[index] = [name]
        return [i for i in firsts if i != self.declared.frame]

    def hypotheses(self) -> list[Hypothesis]:
        """Every combination of at most ``MAX_MISTAKES`` mistakes (none first)."""
        return combine(self._axes())

    def explain(self, scored: Scored) -> Explanation:
        """Describe a scored hypothesis in words, with its residual and worst entry."""
        difference = np.abs(scored.user - scored.predicted)
        error = float(np.max(difference, initial=0.0))
        scale = max(float(np.max(np.abs(scored.predicted), initial=0.0)), 1e-12)
        h = scored.hypothesis
        frame = self.declared.frame if h.frame is None else h.frame
        twins = self.facts.links_first(self.twins.get(frame, [self.facts.frame_names[frame]]))
        offset_frames = self._offset_frames(scored)
        messages, kinds = describe(scored, self.declared, self.facts, twins, offset_frames)
        labels = self.facts.labels + scored.reading.extra_names
        worst = None
        if difference.size:
            _, row, col = np.unravel_index(int(np.argmax(difference)), difference.shape)
            worst = (ROW_LABELS[scored.rows[int(row)]], labels[int(col)])
        return Explanation(
            messages=messages,
            kinds=kinds,
            mistakes=h.mistakes(),
            residual=error,
            relative_residual=error / scale,
            passed=self.passes(scored),
            reference=(h.reference or self.declared.reference).value,
            frame=self.facts.frame_names[frame],
            frame_twins=twins,
            offset=tuple(float(v) for v in scored.offset) if scored.offset is not None else None,  # type: ignore[arg-type]
            offset_frames=offset_frames,
            column_map=scored.column_map,
            worst=worst,
            column_mismatch=self.mismatch(scored),
            sign_flipped=tuple(self.facts.labels[j] for j in scored.flipped),
            missing_columns=tuple(self.facts.labels[j] for j in scored.reading.missing),
            extra_columns=scored.reading.extra_names if h.columns == "extra" else (),
            mimic_folds=self._mimic_folds(scored),
        )

    def _mimic_folds(self, scored: Scored) -> tuple[MimicFold, ...]:
        mimics = self.facts.mimics
        unfolded = [(None, k) for _, subset in scored.left_out for k in subset]
        return tuple(
            MimicFold(mimics[k].joint, mimics[k].target, mimics[k].multiplier, column)
            for column, k in unfolded + list(scored.reading.folded)
        )

    def _offset_frames(self, scored: Scored) -> tuple[str, ...]:
        if scored.offset is None:
            return ()
        tolerance = max(1e-4, 1e-3 * float(np.linalg.norm(scored.offset)))
        found = self.bank.frames_at_offset(self.declared.frame, scored.offset, tolerance)
        return self.facts.links_first(found)

    def search(self, closest: int = 3) -> tuple[list[Scored], list[Scored]]:
        """(hypotheses that pass with the fewest mistakes, else the closest ones), unexplained."""
        scored = [s for s in (self.score(h) for h in self.hypotheses()) if s is not None]
        passing = [s for s in scored if self.passes(s)]
        if passing:
            fewest = min(s.hypothesis.mistakes() for s in passing)
            return self._prefer_specific(
                [s for s in passing if s.hypothesis.mistakes() == fewest]
            ), []
        ranked = sorted(scored, key=self.rank)
        if ranked and ranked[0].hypothesis.mistakes() == 0:
            return [], ranked[:1]
        return [], ranked[:closest]

    def _moves_only_zero_columns(self, scored: Scored) -> bool:
        """A permutation whose nonzero user columns keep their declared relative order."""
        mapping = scored.reading.column_map or ()
        declared = self.declared.declared_map(len(mapping)) or ()
        position = {j: i for i, j in enumerate(declared)}
        placed = np.max(np.abs(scored.reading.user), axis=(0, 1)) > 0
        kept = [position.get(j, -1) for j in mapping if j >= 0 and placed[j]]
        return kept == sorted(kept)

    def _prefer_specific(self, found: list[Scored]) -> list[Scored]:
        """Among equally short explanations, a permutation that only moves zero columns says
        less than the others (an extra or missing column), and an extra column less than the
        robot's own mimic joints (their columns where the extra one is): drop them when others
        remain."""
        if any(s.hypothesis.columns == "mimic" for s in found):
            found = [s for s in found if s.hypothesis.columns != "extra"]
        others = [s for s in found if s.hypothesis.columns != "permuted"]
        if not others:
            return found
        return others + [
            s
            for s in found
            if s.hypothesis.columns == "permuted" and not self._moves_only_zero_columns(s)
        ]

    def diagnose(self, closest: int = 3) -> tuple[tuple[Explanation, ...], tuple[Explanation, ...]]:
        """(explanations that pass with the fewest mistakes, the closest ones otherwise)."""
        passing, near = self.search(closest)
        if passing:
            return drop_frames_explained_by_offset([self.explain(s) for s in passing]), ()
        return (), tuple(self.explain(s) for s in near)
