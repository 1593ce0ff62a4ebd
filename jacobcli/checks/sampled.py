"""The seeded configurations and frame Jacobians the rules of a file share, each made once.

Every rule that samples draws from one sequence per robot and seed: ``random_configuration(robot,
rng)`` called again and again on ``np.random.default_rng(seed)``. The finite-difference rules
(J201-J206) check the neutral configuration and the first ``samples`` (8) of it, the rank rules
(J301-J303) take the generic rank over the first 32 (``jacob svd`` draws the same), J401 the
first ``samples`` of its own: each is a prefix of the one sequence, drawn once here. The
local-world-aligned Jacobian of a frame at a draw is computed once too (Pinocchio's
``computeFrameJacobian``, the call each rule made on its own), whichever rule asks first: one
kinematics pass per file, shared by J201-J206 and J301-J303.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import NamedTuple

import numpy as np

from jacobcli.kinematics.configuration import SamplingPlan, random_configuration, sampling_plan
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef, Robot

REFERENCE = Reference.LOCAL_WORLD_ALIGNED
"""The expression frame of the shared Jacobians (the rules' default)."""
MAX_KEPT_BYTES = 64 * 1024 * 1024
"""Jacobians beyond this many bytes (a huge model's) are computed again instead of kept."""


class _Sequence(NamedTuple):
    rng: np.random.Generator
    plan: SamplingPlan
    draws: list[np.ndarray]


class SampledKinematics:
    """The draws of one robot (per seed) and its frames' Jacobians at them."""

    def __init__(self, robot: Robot) -> None:
        self.robot = robot
        self._sequences: dict[int, _Sequence] = {}
        self._jacobians: dict[tuple[int, int, int], np.ndarray] = {}
        self._kept = 0

    def draws(self, count: int, seed: int) -> list[np.ndarray]:
        """The first ``count`` configurations of the seed's sequence (copies: yours to change)."""
        return [q.copy() for q in self._drawn(count, seed)[:count]]

    def jacobians(self, frame: FrameRef, count: int, seed: int) -> Iterator[np.ndarray]:
        """``frame``'s 6 x nv Jacobians (local-world-aligned) at the first ``count`` draws, in
        order, each computed when first asked for (stop iterating to compute no more)."""
        for index in range(count):
            yield self.jacobian(frame, index, seed)

    def jacobian(self, frame: FrameRef, index: int, seed: int) -> np.ndarray:
        """``frame``'s Jacobian at draw ``index`` of the seed's sequence (a copy)."""
        key = (frame.frame_id, seed, index)
        found = self._jacobians.get(key)
        if found is None:
            q = self._drawn(index + 1, seed)[index]
            found = self.robot.frame_jacobian(q, frame, REFERENCE)
            if self._kept + found.nbytes <= MAX_KEPT_BYTES:
                self._jacobians[key] = found
                self._kept += found.nbytes
        return found.copy()

    def _drawn(self, count: int, seed: int) -> list[np.ndarray]:
        sequence = self._sequences.get(seed)
        if sequence is None:
            rng = np.random.default_rng(seed)
            sequence = _Sequence(rng, sampling_plan(self.robot), [])
            self._sequences[seed] = sequence
        while len(sequence.draws) < count:
            sequence.draws.append(random_configuration(self.robot, sequence.rng, sequence.plan))
        return sequence.draws


_RECENT: list[SampledKinematics] = []
"""The shared samples of the last robots asked for (one file's robot and its rebuilds)."""


def sampled(robot: Robot) -> SampledKinematics:
    """The :class:`SampledKinematics` of ``robot`` (the last three robots are kept)."""
    for shared in _RECENT:
        if shared.robot is robot:
            return shared
    shared = SampledKinematics(robot)
    _RECENT.insert(0, shared)
    del _RECENT[3:]
    return shared
