"""``jacob svd``: singular values, rank against the generic rank, conditioning, directions.

The *generic rank* of a task is the highest numerical rank of its (weighted) Jacobian over
``GENERIC_SAMPLES`` seeded random configurations inside the limits (and the configurations
evaluated): a 6 x 2 planar arm has generic rank 2, so it is "rank 2 of 2", not "rank
deficient for a 6-D task". A configuration is singular when its rank is below that.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Iterator, Sequence
from typing import NamedTuple

import numpy as np

from jacobcli.kinematics.configuration import Configuration, random_configuration, sampling_plan
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.numerics.linalg import (
    DEFAULT_ABS_TOL,
    DEFAULT_RANK_TOL,
    SvdAnalysis,
    analyze,
    condition_number,
    dependent_joints,
    lost_directions,
    manipulability,
    null_space_basis,
    numerical_ranks,
    range_basis,
    readable_basis,
)
from jacobcli.numerics.tasks import TaskSpec, make_task, task_matrix

GENERIC_SAMPLES = 32
"""Random configurations used to estimate a task's generic (normal maximal) rank."""
DEFAULT_NEAR_SINGULAR = 1e-2
"""A configuration is near-singular when its minimum singular value is below this."""


class SvdEvaluation(NamedTuple):
    """The SVD of the task Jacobian at one configuration.

    ``left_vectors`` (task rows x k) say which end-effector directions are weak or lost;
    ``right_vectors`` (joint columns x k) which joints combine; k = min(rows, nv). Units follow
    the task (weighted rows); ``min_singular_value`` is the ``generic_rank``-th value.
    ``lost_directions`` (task rows x k) is a readable orthonormal basis of the part of the
    task's generic range this configuration does not reach (k = 0 when not singular; k can
    exceed ``rank_deficiency`` when the reached directions turn with the configuration).
    ``weakest_direction`` is the weakest task direction within the generic range (the first
    lost direction when singular) and ``weakest_joints`` its joint combination (nv values, zero
    for every joint that does not move the frame); both None when the generic rank is 0.
    """

    label: str
    q: np.ndarray
    singular_values: np.ndarray
    threshold: float
    rank: int
    generic_rank: int
    rank_deficiency: int
    singular: bool
    condition_number: float
    min_singular_value: float
    manipulability: float
    nullspace_dim: int
    left_vectors: np.ndarray
    right_vectors: np.ndarray
    lost_directions: np.ndarray
    weakest_direction: np.ndarray | None
    weakest_joints: np.ndarray | None


class SvdStatistics(NamedTuple):
    """Workspace statistics over every evaluated configuration."""

    configurations: int
    min_sigma_min: float
    median_sigma_min: float
    max_sigma_min: float
    min_manipulability: float
    median_manipulability: float
    max_manipulability: float
    near_singular_threshold: float
    near_singular_fraction: float
    worst_label: str
    worst_index: int


class SvdReport(NamedTuple):
    """Everything ``jacob svd`` reports for one frame and task."""

    frame: FrameRef
    reference: Reference
    task: TaskSpec
    columns: tuple[str, ...]
    rank_tol: float
    abs_tol: float
    generic_rank: int
    generic_samples: int
    seed: int
    evaluations: tuple[SvdEvaluation, ...]
    statistics: SvdStatistics | None


def task_jacobian(
    robot: Robot, frame: FrameRef, reference: Reference, q: np.ndarray, task: TaskSpec
) -> np.ndarray:
    """Selected, weighted rows of the frame Jacobian at ``q`` (task rows x nv)."""
    return task_matrix(robot.frame_jacobian(q, frame, reference), task)


class GenericRange(NamedTuple):
    """What a task reaches at its generic configurations.

    ``rank`` is the highest numerical rank over the samples, ``basis`` an orthonormal basis
    (task rows x dimension) of the span of the Jacobian columns over the samples of that rank
    (every direction the task ever reaches; its dimension exceeds ``rank`` when the reached
    directions turn with the configuration, as for a 5-joint arm), ``sample`` the first
    configuration of that rank (None when there was no sample) and ``jacobians`` the task
    Jacobians at the samples of that rank.
    """

    rank: int
    basis: np.ndarray
    sample: np.ndarray | None
    jacobians: tuple[np.ndarray, ...] = ()


class GenericSamples(NamedTuple):
    """The samples :func:`generic_range` keeps, before the range is decomposed.

    ``rank`` is the highest numerical rank over the samples, ``sample`` the first configuration
    of that rank (None without samples), ``jacobians`` the task Jacobians (``rows`` x nv) at
    the samples of that rank. :meth:`range` decomposes them (one SVD of every column together):
    only needed for directions, never for the rank.
    """

    rank: int
    sample: np.ndarray | None
    jacobians: tuple[np.ndarray, ...]
    rows: int

    def range(
        self, rank_tol: float = DEFAULT_RANK_TOL, abs_tol: float = DEFAULT_ABS_TOL
    ) -> GenericRange:
        """The :class:`GenericRange` of these samples."""
        stacked = np.hstack(self.jacobians) if self.jacobians else np.zeros((self.rows, 0))
        basis = range_basis(stacked, rank_tol, abs_tol)
        return GenericRange(self.rank, basis, self.sample, self.jacobians)


def generic_range(
    robot: Robot,
    frame: FrameRef,
    reference: Reference = Reference.LOCAL_WORLD_ALIGNED,
    task: TaskSpec | None = None,
    *,
    samples: int = GENERIC_SAMPLES,
    seed: int = 0,
    rank_tol: float = DEFAULT_RANK_TOL,
    abs_tol: float = DEFAULT_ABS_TOL,
    sampled: Iterable[tuple[np.ndarray, np.ndarray]] | None = None,
) -> GenericRange:
    """Generic rank and range of the task Jacobian over ``samples`` seeded random configurations.

    Sampling stops early once a sample reaches the full rank ``min(task rows, nv)`` (its
    columns then span every task direction). ``sampled`` as in :func:`generic_samples`.
    """
    found = generic_samples(
        robot,
        frame,
        reference,
        task,
        samples=samples,
        seed=seed,
        rank_tol=rank_tol,
        abs_tol=abs_tol,
        sampled=sampled,
    )
    return found.range(rank_tol, abs_tol)


def generic_samples(
    robot: Robot,
    frame: FrameRef,
    reference: Reference = Reference.LOCAL_WORLD_ALIGNED,
    task: TaskSpec | None = None,
    *,
    samples: int = GENERIC_SAMPLES,
    seed: int = 0,
    rank_tol: float = DEFAULT_RANK_TOL,
    abs_tol: float = DEFAULT_ABS_TOL,
    sampled: Iterable[tuple[np.ndarray, np.ndarray]] | None = None,
) -> GenericSamples:
    """The generic rank over ``samples`` seeded random configurations and the samples of it.

    Sampling stops early once a sample reaches the full rank ``min(task rows, nv)``.
    ``sampled`` gives the seeded configurations and their frame Jacobians in ``reference``
    already computed (``jacob check`` shares them between rules), in the order they are drawn
    here; only as many are taken as are used.
    """
    task = task or make_task()
    full = min(task.size, robot.nv)
    pairs = iter(sampled) if sampled is not None else _drawn(robot, frame, reference, seed)
    best, best_q = 0, None
    blocks: list[np.ndarray] = []
    remaining = samples
    chunk = 1  # one sample usually reaches full rank; the rest are decomposed together
    while remaining > 0:
        taken = list(itertools.islice(pairs, min(chunk, remaining)))
        if not taken:
            break
        remaining -= len(taken)
        chunk = remaining
        jacobians = [task_matrix(jacobian, task) for _, jacobian in taken]
        ranks = numerical_ranks(np.array(jacobians), rank_tol, abs_tol)
        for (q, _), jacobian, rank in zip(taken, jacobians, ranks, strict=True):
            if best_q is None or rank > best:
                best, best_q, blocks = int(rank), q, []
            if rank == best:
                blocks.append(jacobian)
            if best == full:
                break
        if best == full:
            break
    return GenericSamples(best, best_q, tuple(blocks), task.size)


def _drawn(
    robot: Robot, frame: FrameRef, reference: Reference, seed: int
) -> Iterator[tuple[np.ndarray, np.ndarray]]:
    """Seeded random configurations and the frame Jacobian at each, drawn as they are asked for."""
    rng = np.random.default_rng(seed)
    plan = sampling_plan(robot)
    while True:
        q = random_configuration(robot, rng, plan)
        yield q, robot.frame_jacobian(q, frame, reference)


def generic_rank(
    robot: Robot,
    frame: FrameRef,
    reference: Reference = Reference.LOCAL_WORLD_ALIGNED,
    task: TaskSpec | None = None,
    *,
    samples: int = GENERIC_SAMPLES,
    seed: int = 0,
    rank_tol: float = DEFAULT_RANK_TOL,
    abs_tol: float = DEFAULT_ABS_TOL,
) -> int:
    """Highest numerical rank of the task Jacobian over ``samples`` seeded random configurations."""
    return generic_range(
        robot,
        frame,
        reference,
        task,
        samples=samples,
        seed=seed,
        rank_tol=rank_tol,
        abs_tol=abs_tol,
    ).rank


class StructuralRank(NamedTuple):
    """Whether a task is rank deficient everywhere, and which joints are to blame.

    ``expected_rank`` is ``min(task rows, joints moving the frame)``; the task is
    ``deficient`` when its generic rank is below that. ``dependent_groups`` (only when
    deficient) are the joint groups whose columns combine to zero at a generic configuration
    (see :func:`jacobcli.numerics.linalg.dependent_joints`), among the joints moving the frame.
    Redundancy inside a lower-dimensional motion (a planar chain of 4+ joints) is reported
    too: the Jacobian cannot tell it from coincident axes.
    """

    generic_rank: int
    expected_rank: int
    supporting_joints: tuple[str, ...]
    deficient: bool
    dependent_groups: tuple[tuple[str, ...], ...]
    sample: np.ndarray | None


def structural_rank(
    robot: Robot,
    frame: FrameRef,
    reference: Reference = Reference.LOCAL_WORLD_ALIGNED,
    task: TaskSpec | None = None,
    *,
    samples: int = GENERIC_SAMPLES,
    seed: int = 0,
    rank_tol: float = DEFAULT_RANK_TOL,
    abs_tol: float = DEFAULT_ABS_TOL,
) -> StructuralRank:
    """Generic rank against the expected one, naming dependent joints when deficient."""
    task = task or make_task()
    found = generic_range(
        robot,
        frame,
        reference,
        task,
        samples=samples,
        seed=seed,
        rank_tol=rank_tol,
        abs_tol=abs_tol,
    )
    best, q = found.rank, found.sample
    columns = robot.supporting_velocity_indices(frame)
    labels = robot.velocity_labels()
    expected = min(task.size, len(columns))
    groups: list[list[str]] = []
    if best < expected and q is not None:
        jacobian = task_jacobian(robot, frame, reference, q, task)[:, columns]
        groups = dependent_joints(jacobian, [labels[i] for i in columns], rank_tol, abs_tol)
    return StructuralRank(
        generic_rank=best,
        expected_rank=expected,
        supporting_joints=tuple(dict.fromkeys(labels[i] for i in columns)),
        deficient=best < expected,
        dependent_groups=tuple(tuple(g) for g in groups),
        sample=q,
    )


def svd_at(
    robot: Robot,
    frame: FrameRef,
    reference: Reference,
    q: np.ndarray,
    task: TaskSpec | None = None,
    *,
    rank_tol: float = DEFAULT_RANK_TOL,
    abs_tol: float = DEFAULT_ABS_TOL,
    generic: GenericRange | None = None,
    label: str = "q",
) -> SvdEvaluation:
    """SVD analysis of the task Jacobian at ``q`` against the task's generic rank and range.

    ``generic`` is the task's :func:`generic_range` (estimated when None; a configuration of
    higher rank than the samples raises the generic rank and widens the range).
    """
    task = task or make_task()
    jacobian = task_jacobian(robot, frame, reference, q, task)
    svd = analyze(jacobian, rank_tol, abs_tol)
    if generic is None:
        generic = generic_range(robot, frame, reference, task, rank_tol=rank_tol, abs_tol=abs_tol)
    generic = widened(generic, jacobian, svd.rank, rank_tol, abs_tol)
    rank = generic.rank
    s = svd.singular_values
    singular = svd.rank < rank
    lost = (
        lost_directions(jacobian, generic.basis, rank_tol, abs_tol)
        if singular
        else np.zeros((jacobian.shape[0], 0))
    )
    weakest, joints = weakest_direction(
        jacobian, svd, rank, lost, robot.supporting_velocity_indices(frame), rank_tol, abs_tol
    )
    return SvdEvaluation(
        label=label,
        q=np.asarray(q, dtype=float),
        singular_values=s,
        threshold=svd.threshold,
        rank=svd.rank,
        generic_rank=rank,
        rank_deficiency=rank - svd.rank,
        singular=singular,
        condition_number=condition_number(s, rank),
        min_singular_value=float(s[rank - 1]) if rank > 0 else float("nan"),
        manipulability=manipulability(s, rank),
        nullspace_dim=robot.nv - svd.rank,
        left_vectors=svd.left,
        right_vectors=svd.right,
        lost_directions=lost,
        weakest_direction=weakest,
        weakest_joints=joints,
    )


def widened(
    generic: GenericRange, jacobian: np.ndarray, rank: int, rank_tol: float, abs_tol: float
) -> GenericRange:
    """``generic`` itself, or raised to ``rank`` and widened by ``jacobian``'s columns when a
    configuration reaches more than the samples did."""
    if rank <= generic.rank:
        return generic
    basis = range_basis(np.hstack([generic.basis, jacobian]), rank_tol, abs_tol)
    return GenericRange(rank, basis, generic.sample, generic.jacobians)


def weakest_direction(
    jacobian: np.ndarray,
    svd: SvdAnalysis,
    generic: int,
    lost: np.ndarray,
    moving: np.ndarray,
    rank_tol: float = DEFAULT_RANK_TOL,
    abs_tol: float = DEFAULT_ABS_TOL,
) -> tuple[np.ndarray | None, np.ndarray | None]:
    """The weakest task direction within the generic range and its joint combination.

    Singular (``lost`` not empty): the first lost direction, and the first vector of a
    readable basis of the null space of the joints that move the frame (``moving``, velocity
    indices): the joint motion that no longer moves the frame. Otherwise the left singular
    vector of the ``generic``-th singular value (a readable one if that value is repeated) and
    the joint velocity producing it, ``J^T u / sigma``, normalised. Both None when
    ``generic`` is 0.
    """
    nv = jacobian.shape[1]
    if generic == 0:
        return None, None
    joints = np.zeros(nv)
    if lost.shape[1] > 0:
        columns = jacobian[:, moving]
        null = null_space_basis(columns, rank_tol, abs_tol)
        if null.shape[1] > 0:
            joints[moving] = readable_basis(null @ null.T, 1)[:, 0]
        return lost[:, 0], joints
    s = svd.singular_values
    sigma = float(s[generic - 1])
    tied = np.flatnonzero(np.abs(s[:generic] - sigma) <= 1e-9 * float(s[0]))
    vectors = svd.left[:, tied]
    direction = readable_basis(vectors @ vectors.T, 1)[:, 0]
    combination = jacobian.T @ direction
    norm = float(np.linalg.norm(combination))
    return direction, combination / norm if norm > 0 else joints


def svd_statistics(
    evaluations: Sequence[SvdEvaluation], near_singular: float = DEFAULT_NEAR_SINGULAR
) -> SvdStatistics:
    """Min/median/max of sigma_min and manipulability, near-singular fraction, worst pose."""
    sigma = np.array([e.min_singular_value for e in evaluations], dtype=float)
    manip = np.array([e.manipulability for e in evaluations], dtype=float)
    ranked = np.nan_to_num(sigma, nan=np.inf)
    worst = int(np.argmin(ranked))
    return SvdStatistics(
        configurations=len(evaluations),
        min_sigma_min=float(np.nanmin(sigma)) if np.any(np.isfinite(sigma)) else float("nan"),
        median_sigma_min=float(np.nanmedian(sigma)) if np.any(np.isfinite(sigma)) else float("nan"),
        max_sigma_min=float(np.nanmax(sigma)) if np.any(np.isfinite(sigma)) else float("nan"),
        min_manipulability=float(np.min(manip)),
        median_manipulability=float(np.median(manip)),
        max_manipulability=float(np.max(manip)),
        near_singular_threshold=near_singular,
        near_singular_fraction=float(np.mean(ranked < near_singular)),
        worst_label=evaluations[worst].label,
        worst_index=worst,
    )


def svd_report(
    robot: Robot,
    frame: FrameRef,
    reference: Reference,
    configurations: Sequence[Configuration],
    task: TaskSpec | None = None,
    *,
    rank_tol: float = DEFAULT_RANK_TOL,
    abs_tol: float = DEFAULT_ABS_TOL,
    near_singular: float = DEFAULT_NEAR_SINGULAR,
    generic_samples: int = GENERIC_SAMPLES,
    seed: int = 0,
) -> SvdReport:
    """SVD analysis at every configuration (one shared generic rank) plus statistics if > 1."""
    task = task or make_task()
    shared = generic_range(
        robot,
        frame,
        reference,
        task,
        samples=generic_samples,
        seed=seed,
        rank_tol=rank_tol,
        abs_tol=abs_tol,
    )

    def evaluate(q: np.ndarray, label: str) -> SvdEvaluation:
        return svd_at(
            robot,
            frame,
            reference,
            q,
            task,
            rank_tol=rank_tol,
            abs_tol=abs_tol,
            generic=shared,
            label=label,
        )

    first = [evaluate(c.q, c.label) for c in configurations]
    higher = [e for e in first if e.rank > shared.rank]
    if higher:  # a configuration reached more than the samples: one wider range for all
        blocks = [task_jacobian(robot, frame, reference, e.q, task) for e in higher]
        rank = max(e.rank for e in higher)
        shared = widened(shared, np.hstack(blocks), rank, rank_tol, abs_tol)
        first = [evaluate(e.q, e.label) for e in first]
    evaluations = tuple(first)
    return SvdReport(
        frame=frame,
        reference=reference,
        task=task,
        columns=tuple(robot.velocity_labels()),
        rank_tol=rank_tol,
        abs_tol=abs_tol,
        generic_rank=shared.rank,
        generic_samples=generic_samples,
        seed=seed,
        evaluations=evaluations,
        statistics=svd_statistics(evaluations, near_singular) if len(evaluations) > 1 else None,
    )
