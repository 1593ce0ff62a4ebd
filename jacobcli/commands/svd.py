"""``jacob svd``: singular values, rank against the generic rank, conditioning, directions.

The *generic rank* of a task is the highest numerical rank of its (weighted) Jacobian over
``GENERIC_SAMPLES`` seeded random configurations inside the limits (and the configurations
evaluated): a 6 x 2 planar arm has generic rank 2, so it is "rank 2 of 2", not "rank
deficient for a 6-D task". A configuration is singular when its rank is below that.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from jacobcli.kinematics.configuration import Configuration, random_configuration, sampling_plan
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.numerics.linalg import (
    DEFAULT_ABS_TOL,
    DEFAULT_RANK_TOL,
    analyze,
    condition_number,
    dependent_joints,
    manipulability,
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
    return _best_sample(
        robot, frame, reference, task or make_task(), samples, seed, rank_tol, abs_tol
    )[0]


def _best_sample(
    robot: Robot,
    frame: FrameRef,
    reference: Reference,
    task: TaskSpec,
    samples: int,
    seed: int,
    rank_tol: float,
    abs_tol: float,
) -> tuple[int, np.ndarray | None]:
    """The highest rank over the samples and the first configuration reaching it."""
    rng = np.random.default_rng(seed)
    plan = sampling_plan(robot)
    best, best_q = 0, None
    for _ in range(samples):
        q = random_configuration(robot, rng, plan)
        rank = analyze(task_jacobian(robot, frame, reference, q, task), rank_tol, abs_tol).rank
        if best_q is None or rank > best:
            best, best_q = rank, q
        if best == min(task.size, robot.nv):
            break
    return best, best_q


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
    best, q = _best_sample(robot, frame, reference, task, samples, seed, rank_tol, abs_tol)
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
    generic: int | None = None,
    label: str = "q",
) -> SvdEvaluation:
    """SVD analysis of the task Jacobian at ``q`` against the task's generic rank.

    ``generic`` is the generic rank (estimated with :func:`generic_rank` when None; never
    below the rank found at ``q``).
    """
    task = task or make_task()
    svd = analyze(task_jacobian(robot, frame, reference, q, task), rank_tol, abs_tol)
    if generic is None:
        generic = generic_rank(robot, frame, reference, task, rank_tol=rank_tol, abs_tol=abs_tol)
    generic = max(generic, svd.rank)
    s = svd.singular_values
    return SvdEvaluation(
        label=label,
        q=np.asarray(q, dtype=float),
        singular_values=s,
        threshold=svd.threshold,
        rank=svd.rank,
        generic_rank=generic,
        rank_deficiency=generic - svd.rank,
        singular=svd.rank < generic,
        condition_number=condition_number(s, generic),
        min_singular_value=float(s[generic - 1]) if generic > 0 else float("nan"),
        manipulability=manipulability(s, generic),
        nullspace_dim=robot.nv - svd.rank,
        left_vectors=svd.left,
        right_vectors=svd.right,
    )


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
    sampled = generic_rank(
        robot,
        frame,
        reference,
        task,
        samples=generic_samples,
        seed=seed,
        rank_tol=rank_tol,
        abs_tol=abs_tol,
    )
    first = [
        svd_at(
            robot,
            frame,
            reference,
            c.q,
            task,
            rank_tol=rank_tol,
            abs_tol=abs_tol,
            generic=sampled,
            label=c.label,
        )
        for c in configurations
    ]
    shared = max([sampled] + [e.rank for e in first])
    evaluations = tuple(
        e
        if e.generic_rank == shared
        else svd_at(
            robot,
            frame,
            reference,
            e.q,
            task,
            rank_tol=rank_tol,
            abs_tol=abs_tol,
            generic=shared,
            label=e.label,
        )
        for e in first
    )
    return SvdReport(
        frame=frame,
        reference=reference,
        task=task,
        columns=tuple(robot.velocity_labels()),
        rank_tol=rank_tol,
        abs_tol=abs_tol,
        generic_rank=shared,
        generic_samples=generic_samples,
        seed=seed,
        evaluations=evaluations,
        statistics=svd_statistics(evaluations, near_singular) if len(evaluations) > 1 else None,
    )
