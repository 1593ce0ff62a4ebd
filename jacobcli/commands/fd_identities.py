"""The identity checks of ``jacob fd-check``, (a)-(d), tracked over the configurations.

(a) ``J q̇`` against Pinocchio's frame velocity, (b) the Jacobian in the three reference
frames, (c) ``dJ/dt`` against central differences of ``J`` along ``q̇``, (d) the null-space
projector ``N = I - J⁺J`` of redundant configurations. Each keeps only its worst case; the
residuals come from :class:`jacobcli.kinematics.consistency.IdentityEvaluator`.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from jacobcli.kinematics.consistency import IdentityEvaluator
from jacobcli.kinematics.reference import Reference
from jacobcli.numerics.finite_difference import ScalarWorst, ScalarWorstTracker


class CheckSummary(NamedTuple):
    """One named check over every configuration: worst residual, threshold, verdict."""

    name: str
    description: str
    applicable: bool
    worst: ScalarWorst
    note: str | None = None

    @property
    def passed(self) -> bool:
        """True when not applicable or no configuration failed."""
        return not self.applicable or self.worst.passed


class IdentityTrackers:
    """Worst cases of checks (a)-(d) over the configurations."""

    def __init__(self, atol: float, rtol: float) -> None:
        self.velocity = ScalarWorstTracker(atol, rtol)
        self.frames = ScalarWorstTracker(atol, rtol)
        self.time_variation = ScalarWorstTracker(atol, rtol)
        self.null_space = ScalarWorstTracker(atol, rtol)
        self.redundant = 0
        self.rank_min: int | None = None
        self.count = 0

    def wants_more(self, limit: int | None) -> bool:
        """True while fewer than ``limit`` configurations were checked."""
        return limit is None or self.count < limit

    def add(
        self, evaluator: IdentityEvaluator, label: str, q: np.ndarray, v: np.ndarray, eps: float
    ) -> None:
        """Evaluate the identities at ``q`` with joint velocity ``v`` and record them."""
        errors = evaluator.evaluate(q, v, eps)
        self.count += 1
        self.velocity.add(label, errors.velocity, errors.velocity_scale)
        self.frames.add(label, errors.reference_frames, errors.reference_frames_scale)
        self.time_variation.add(label, errors.time_variation, errors.time_variation_scale)
        null = errors.null_space
        self.rank_min = null.rank if self.rank_min is None else min(self.rank_min, null.rank)
        if null.redundant:
            self.redundant += 1
            self.null_space.add(label, max(null.jn_error, null.idempotence_error), 1.0)

    def summaries(self, reference: Reference, ncols: int, total: int) -> list[CheckSummary]:
        """One summary per check; ``ncols`` supporting columns, ``total`` configurations."""
        ref = reference.value
        subset = (
            None if self.count == total else f"at the first {self.count} of {total} configurations"
        )
        rank_note = f"rank of J over the {ncols} supporting columns: min {self.rank_min}"
        return [
            CheckSummary(
                "jacobian-velocity",
                f"J q̇ against Pinocchio's frame velocity ({ref}) at random joint velocities",
                True,
                self.velocity.result(),
                note=subset,
            ),
            CheckSummary(
                "reference-frames",
                "J_world = Ad(oMf) J_local and J_lwa = blockdiag(R, R) J_local",
                True,
                self.frames.result(),
                note=subset,
            ),
            CheckSummary(
                "time-variation",
                f"dJ/dt ({ref}) against central differences of J along q̇",
                True,
                self.time_variation.result(),
                note=subset,
            ),
            CheckSummary(
                "null-space",
                "N = I - J⁺J satisfies J N = 0 and N N = N (redundant configurations)",
                self.redundant > 0,
                self.null_space.result(),
                note="; ".join(
                    part
                    for part in (
                        rank_note if self.redundant else f"not redundant anywhere; {rank_note}",
                        subset,
                    )
                    if part
                ),
            ),
        ]
