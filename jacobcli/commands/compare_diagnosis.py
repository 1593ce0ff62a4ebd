"""Which convention does a user's Jacobian actually follow? (``jacob compare`` diagnosis).

A hypothesis undoes up to two classic mistakes (transposed matrix, ``[w, v]`` rows, degrees,
permuted or nq-sized columns, another reference frame, another frame, a point offset from the
frame) and is scored against *all* samples at once: the max absolute error between the user's
matrices, so transformed, and jacob's. The hypotheses that pass the tolerance with the fewest
mistakes are the diagnosis.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Sequence
from typing import NamedTuple

import numpy as np

from jacobcli.commands.compare_bank import ReferenceBank
from jacobcli.commands.compare_words import describe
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


class Declared(NamedTuple):
    """What the user says their matrices are, and how their columns map to jacob's."""

    frame: int
    frame_name: str
    reference: Reference
    rows: str
    columns_for: Callable[[int], list[int] | None]
    """For a user matrix with n columns, the jacob velocity index of each (None: no mapping)."""


class RobotFacts(NamedTuple):
    """What the descriptions need: labels, URDF column order, angular columns, frame names."""

    labels: tuple[str, ...]
    urdf_order: tuple[int, ...]
    angular_columns: tuple[bool, ...]
    frame_names: tuple[str, ...]
    frame_kinds: tuple[str, ...]
    nq: int

    def links_first(self, names: Sequence[str]) -> tuple[str, ...]:
        """``names`` with link frames before joint frames (stable otherwise)."""
        kind = dict(zip(self.frame_names, self.frame_kinds, strict=True))
        return tuple(sorted(names, key=lambda n: kind.get(n) != "link"))


class Hypothesis(NamedTuple):
    """One combination of mistakes (defaults: none)."""

    transposed: bool = False
    swapped_rows: bool = False
    scale: tuple[str, float] | None = None
    columns: str = "declared"  # declared | permuted | nq
    reference: Reference | None = None
    frame: int | None = None
    offset: bool = False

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
            )
        )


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


class Scored(NamedTuple):
    """Internal: the prediction and the transformed user matrices of one hypothesis."""

    hypothesis: Hypothesis
    user: np.ndarray
    predicted: np.ndarray
    column_map: tuple[int, ...] | None
    offset: np.ndarray | None


def _swap(matrices: np.ndarray) -> np.ndarray:
    return np.concatenate([matrices[:, 3:6], matrices[:, 0:3]], axis=1)


def _scaled(matrices: np.ndarray, scale: tuple[str, float], facts: RobotFacts) -> np.ndarray:
    part, factor = scale
    out = matrices.copy()
    if part == "all":
        out *= factor
    elif part == "angular-rows":
        out[:, 3:6] *= factor
    else:
        out[:, :, np.array(facts.angular_columns, dtype=bool)] *= factor
    return out


def _permutation(user: np.ndarray, predicted: np.ndarray) -> list[int]:
    """Greedy column matching over all samples: user column k -> jacob column."""
    cost = np.max(np.abs(user[:, :, :, None] - predicted[:, :, None, :]), axis=(0, 1))
    order = np.dstack(np.unravel_index(np.argsort(cost, axis=None), cost.shape))[0]
    mapping = [-1] * cost.shape[0]
    used: set[int] = set()
    for k, j in order:
        if mapping[k] < 0 and j not in used:
            mapping[k] = int(j)
            used.add(int(j))
    return mapping


def _spread(user: np.ndarray, mapping: Sequence[int], nv: int) -> np.ndarray:
    full = np.zeros((user.shape[0], user.shape[1], nv))
    full[:, :, list(mapping)] = user
    return full


def _solve_offset(
    user: np.ndarray, base: np.ndarray, rotations: np.ndarray, reference: Reference
) -> np.ndarray:
    """Least squares for r (frame axes, m) in ``v_user = v_frame + w x r`` over all samples."""
    blocks, rhs = [], []
    for s in range(user.shape[0]):
        axes = rotations[s] if reference is Reference.LOCAL_WORLD_ALIGNED else np.eye(3)
        for j in range(base.shape[2]):
            w = base[s, 3:6, j]
            skew = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
            blocks.append(skew @ axes)
            rhs.append(user[s, 0:3, j] - base[s, 0:3, j])
    solution, *_ = np.linalg.lstsq(np.vstack(blocks), np.concatenate(rhs), rcond=None)
    return np.asarray(solution, dtype=float)


def _offset_prediction(
    base: np.ndarray, rotations: np.ndarray, reference: Reference, r: np.ndarray
) -> np.ndarray:
    out = base.copy()
    for s in range(base.shape[0]):
        arm = rotations[s] @ r if reference is Reference.LOCAL_WORLD_ALIGNED else r
        out[s, 0:3] += np.cross(base[s, 3:6].T, arm).T
    return out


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

    # ----- applying a hypothesis ---------------------------------------------------------------
    def _user_rows(self, h: Hypothesis) -> np.ndarray | None:
        mats = [u.T if h.transposed else u for u in self.raw]
        if len({m.shape for m in mats}) != 1 or mats[0].shape[0] not in (3, 6):
            return None
        stack = np.stack(mats)
        swap = (self.declared.rows == "wv") != h.swapped_rows
        if swap:
            if stack.shape[1] != 6:
                return None
            stack = _swap(stack)
        if h.scale is not None and h.scale[0] != "angular-columns":
            if h.scale[0] == "angular-rows" and stack.shape[1] != 6:
                return None
            stack = _scaled(stack, (h.scale[0], 1.0 / h.scale[1]), self.facts)
        return stack

    def _base(self, h: Hypothesis, rows: int) -> np.ndarray:
        frame = self.declared.frame if h.frame is None else h.frame
        reference = h.reference or self.declared.reference
        return self.bank.jacobians(frame, reference)[:, :rows]

    def score(self, h: Hypothesis) -> Scored | None:
        """Transform the user's matrices and jacob's as ``h`` says; None if it cannot apply."""
        user = self._user_rows(h)
        if user is None:
            return None
        rows, n = user.shape[1], user.shape[2]
        reference = h.reference or self.declared.reference
        full_base = self.bank.jacobians(self.declared.frame, reference)
        base = self._base(h, rows)
        mapping: list[int] | None = None
        if h.columns == "nq":
            if n != self.facts.nq or self.facts.nq == self.nv:
                return None
            user = np.einsum("srq,sqv->srv", user, self.bank.dq_dv())
        elif h.columns == "permuted":
            if n > self.nv:
                return None
            mapping = _permutation(user, base)
            declared = self.declared.columns_for(n)
            if mapping == declared:
                return None
            user = _spread(user, mapping, self.nv)
        else:
            mapping = self.declared.columns_for(n)
            if mapping is None:
                return None
            user = _spread(user, mapping, self.nv)
        if h.scale is not None and h.scale[0] == "angular-columns":
            user = _scaled(user, (h.scale[0], 1.0 / h.scale[1]), self.facts)
        offset = None
        if h.offset:
            _, rotations = self.bank.placements(self.declared.frame)
            offset = _solve_offset(user, full_base, rotations, reference)
            if float(np.linalg.norm(offset)) < OFFSET_MIN:
                return None
            base = _offset_prediction(full_base, rotations, reference, offset)[:, :rows]
        return Scored(h, user, base, tuple(mapping) if mapping is not None else None, offset)

    def passes(self, scored: Scored) -> bool:
        """Every entry within ``atol + rtol * |jacob's value|``."""
        error = np.abs(scored.user - scored.predicted)
        return bool(np.all(error <= self.atol + self.rtol * np.abs(scored.predicted)))

    # ----- enumerating ------------------------------------------------------------------------
    def _axes(self) -> list[list[Hypothesis]]:
        declared = self.declared
        others = [r for r in Reference if r is not declared.reference]
        frames = self._distinct_frames()
        axes = [
            [Hypothesis(transposed=True)],
            [Hypothesis(swapped_rows=True)],
            [Hypothesis(scale=s) for s in SCALES if self._scale_applies(s)],
            [Hypothesis(columns="permuted"), Hypothesis(columns="nq")],
            [Hypothesis(reference=r) for r in others],
            [Hypothesis(frame=f) for f in frames],
        ]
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
        """One frame per distinct Jacobian (in every reference), the declared frame's twins out."""
        signatures: list[tuple[int, np.ndarray]] = []
        order = [self.declared.frame] + [
            i for i in range(self.bank.robot.model.nframes) if i != self.declared.frame
        ]
        for index in order:
            signature = np.concatenate([self.bank.jacobians(index, r).ravel() for r in Reference])
            name = self.facts.frame_names[index]
            for first, other in signatures:
                if np.allclose(signature, other, atol=1e-12, rtol=0):
                    if name not in self.twins[first]:
                        self.twins[first].append(name)
                    break
            else:
                signatures.append((index, signature))
                self.twins[index] = [name]
        return [i for i, _ in signatures if i != self.declared.frame]

    def hypotheses(self) -> list[Hypothesis]:
        """Every combination of at most ``MAX_MISTAKES`` mistakes (none first)."""
        axes = self._axes()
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

    def explain(self, scored: Scored) -> Explanation:
        """Describe a scored hypothesis in words, with its residual."""
        error = float(np.max(np.abs(scored.user - scored.predicted)))
        scale = max(float(np.max(np.abs(scored.predicted))), 1e-12)
        h = scored.hypothesis
        frame = self.declared.frame if h.frame is None else h.frame
        twins = self.facts.links_first(self.twins.get(frame, [self.facts.frame_names[frame]]))
        offset_frames = self._offset_frames(scored)
        messages, kinds = describe(scored, self.declared, self.facts, twins, offset_frames)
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
        )

    def _offset_frames(self, scored: Scored) -> tuple[str, ...]:
        if scored.offset is None:
            return ()
        tolerance = max(1e-4, 1e-3 * float(np.linalg.norm(scored.offset)))
        found = self.bank.frames_at_offset(self.declared.frame, scored.offset, tolerance)
        return self.facts.links_first(found)

    def diagnose(self, closest: int = 3) -> tuple[tuple[Explanation, ...], tuple[Explanation, ...]]:
        """(explanations that pass with the fewest mistakes, the closest ones otherwise)."""
        scored = [s for s in (self.score(h) for h in self.hypotheses()) if s is not None]
        passing = [s for s in scored if self.passes(s)]
        if passing:
            fewest = min(s.hypothesis.mistakes() for s in passing)
            best = [self.explain(s) for s in passing if s.hypothesis.mistakes() == fewest]
            return _drop_frames_explained_by_offset(best), ()
        ranked = sorted(
            (self.explain(s) for s in scored), key=lambda e: (e.relative_residual, e.mistakes)
        )
        if ranked and ranked[0].mistakes == 0:
            return (), (ranked[0],)
        return (), tuple(ranked[:closest])


def _merge(a: Hypothesis, b: Hypothesis) -> Hypothesis:
    default = Hypothesis()
    changes = {
        name: getattr(b, name) for name in a._fields if getattr(b, name) != getattr(default, name)
    }
    return a._replace(**changes)


def _drop_frames_explained_by_offset(found: list[Explanation]) -> tuple[Explanation, ...]:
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
