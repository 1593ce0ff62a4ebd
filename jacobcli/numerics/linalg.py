"""Singular-value analysis of a Jacobian: numerical rank, conditioning, null space (numpy only).

Rank convention used everywhere in jacob: a singular value counts when
``sigma > max(rank_tol * sigma_max, abs_tol)`` (``rank_tol`` relative, ``abs_tol`` an absolute
floor so that an all-zero matrix has rank 0 rather than noise-level rank).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from jacobcli.errors import NonFiniteKinematicsError

DEFAULT_RANK_TOL = 1e-6
"""Relative rank tolerance: singular values below ``rank_tol * sigma_max`` are zero."""

DEFAULT_ABS_TOL = 1e-10
"""Absolute floor of the rank threshold (in the units of the matrix entries)."""


class SvdAnalysis(NamedTuple):
    """Thin SVD ``A = U diag(s) V^T`` of an m x n matrix, with its numerical rank.

    ``left`` is m x k and ``right`` is n x k with k = min(m, n); ``singular_values`` are in
    decreasing order; ``threshold`` is the value a singular value must exceed to count.
    """

    singular_values: np.ndarray
    left: np.ndarray
    right: np.ndarray
    rank: int
    threshold: float


def rank_threshold(
    singular_values: np.ndarray,
    rank_tol: float = DEFAULT_RANK_TOL,
    abs_tol: float = DEFAULT_ABS_TOL,
) -> float:
    """The threshold ``max(rank_tol * sigma_max, abs_tol)`` for a set of singular values."""
    sigma_max = float(singular_values[0]) if singular_values.size else 0.0
    return max(rank_tol * sigma_max, abs_tol)


def _svd(matrix: np.ndarray, full_matrices: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``np.linalg.svd``, refusing a NaN or infinite matrix (LAPACK would not converge)."""
    if not np.isfinite(matrix).all():
        raise NonFiniteKinematicsError(
            "matrix handed to the singular value decomposition",
            detail="the robot's numbers (or the task weights) overflow double precision",
        )
    u, s, vt = np.linalg.svd(matrix, full_matrices=full_matrices)
    return u, s, vt


def analyze(
    matrix: np.ndarray, rank_tol: float = DEFAULT_RANK_TOL, abs_tol: float = DEFAULT_ABS_TOL
) -> SvdAnalysis:
    """Thin SVD and numerical rank of ``matrix`` (any shape, empty allowed)."""
    matrix = np.asarray(matrix, dtype=float)
    m, n = matrix.shape
    if m == 0 or n == 0:
        k = min(m, n)
        return SvdAnalysis(np.zeros(k), np.zeros((m, k)), np.zeros((n, k)), 0, abs_tol)
    u, s, vt = _svd(matrix, full_matrices=False)
    threshold = rank_threshold(s, rank_tol, abs_tol)
    return SvdAnalysis(s, u, vt.T, int(np.count_nonzero(s > threshold)), threshold)


def numerical_ranks(
    matrices: np.ndarray, rank_tol: float = DEFAULT_RANK_TOL, abs_tol: float = DEFAULT_ABS_TOL
) -> np.ndarray:
    """:func:`analyze`'s rank of each matrix of a stack (n x rows x columns), in one call.

    LAPACK decomposes each matrix of the stack as it would alone (the same singular values,
    bit for bit): only the per-call overhead is shared.
    """
    stack = np.asarray(matrices, dtype=float)
    if stack.shape[0] == 0 or stack.shape[1] == 0 or stack.shape[2] == 0:
        return np.zeros(stack.shape[0], dtype=int)
    singular_values = np.linalg.svd(stack, full_matrices=False)[1]
    thresholds = np.maximum(rank_tol * singular_values[:, 0], abs_tol)
    return np.count_nonzero(singular_values > thresholds[:, None], axis=1)


def numerical_rank(
    matrix: np.ndarray, rank_tol: float = DEFAULT_RANK_TOL, abs_tol: float = DEFAULT_ABS_TOL
) -> int:
    """Number of singular values above ``max(rank_tol * sigma_max, abs_tol)``."""
    return analyze(matrix, rank_tol, abs_tol).rank


def condition_number(singular_values: np.ndarray, count: int) -> float:
    """``sigma_1 / sigma_count`` over the leading ``count`` values (inf if that one is 0).

    ``count`` is the task's generic rank: directions the task can never move in are not
    counted. Returns NaN when ``count`` is 0 (nothing to compare).
    """
    if count <= 0:
        return float("nan")
    smallest = float(singular_values[count - 1])
    return float(singular_values[0]) / smallest if smallest > 0 else float("inf")


def manipulability(singular_values: np.ndarray, count: int) -> float:
    """Yoshikawa's ``sqrt(det(J J^T))`` restricted to the leading ``count`` singular values.

    Equals the product of those values (1.0 for an empty product). For a full-row-rank J and
    ``count = rows`` this is exactly ``sqrt(det(J J^T))``.
    """
    return float(np.prod(singular_values[:count])) if count > 0 else 1.0


def pseudo_inverse(
    matrix: np.ndarray, rank_tol: float = DEFAULT_RANK_TOL, abs_tol: float = DEFAULT_ABS_TOL
) -> np.ndarray:
    """Moore-Penrose pseudo-inverse (n x m) with singular values below the rank threshold cut."""
    svd = analyze(matrix, rank_tol, abs_tol)
    k = svd.rank
    return (svd.right[:, :k] / svd.singular_values[:k]) @ svd.left[:, :k].T


def null_space_basis(
    matrix: np.ndarray, rank_tol: float = DEFAULT_RANK_TOL, abs_tol: float = DEFAULT_ABS_TOL
) -> np.ndarray:
    """Orthonormal basis (n x (n - rank)) of the right null space of ``matrix``."""
    matrix = np.asarray(matrix, dtype=float)
    n = matrix.shape[1]
    if matrix.shape[0] == 0 or n == 0:
        return np.eye(n)
    _, s, vt = _svd(matrix, full_matrices=True)
    rank = int(np.count_nonzero(s > rank_threshold(s, rank_tol, abs_tol)))
    return np.asarray(vt[rank:].T)


def null_space_projector(
    matrix: np.ndarray, rank_tol: float = DEFAULT_RANK_TOL, abs_tol: float = DEFAULT_ABS_TOL
) -> np.ndarray:
    """Exact null-space projector ``I - A^+ A`` (n x n), symmetric and idempotent."""
    basis = null_space_basis(matrix, rank_tol, abs_tol)
    return basis @ basis.T


def dependent_joints(
    jacobian: np.ndarray,
    labels: Sequence[str],
    rank_tol: float = DEFAULT_RANK_TOL,
    abs_tol: float = DEFAULT_ABS_TOL,
    *,
    involvement_tol: float = 1e-6,
) -> list[list[str]]:
    """Groups of columns (joint labels) that combine into zero motion.

    Built from the basis-independent null-space projector ``P = N N^T`` (see
    :func:`joint_groups`). A one-joint group is a column that is zero (the joint does not move
    the frame); a redundant arm's self-motion gives one group of all the joints involved.
    """
    projector = null_space_projector(jacobian, rank_tol, abs_tol)
    return joint_groups(projector, labels, involvement_tol)


def structural_dependencies(
    jacobians: Sequence[np.ndarray],
    labels: Sequence[str],
    rank_tol: float = DEFAULT_RANK_TOL,
    abs_tol: float = DEFAULT_ABS_TOL,
    *,
    involvement_tol: float = 1e-6,
) -> list[list[str]]:
    """Groups of columns that combine into zero motion with the same weights in every matrix.

    The null space of the stacked ``jacobians`` (the same columns at several configurations)
    holds the joint combinations that cancel out everywhere: coincident or parallel-duplicate
    axes. A redundant chain's self-motion changes with the configuration and is not in it.
    """
    if not jacobians:
        return []
    stacked = np.vstack(list(jacobians))
    return dependent_joints(stacked, labels, rank_tol, abs_tol, involvement_tol=involvement_tol)


def joint_groups(
    projector: np.ndarray, labels: Sequence[str], involvement_tol: float = 1e-6
) -> list[list[str]]:
    """Connected groups of the columns a null-space projector ``P`` involves.

    A column takes part when ``P_ii > involvement_tol`` and two columns are in the same group
    when ``|P_ij| > involvement_tol``. Groups are in column order, labels de-duplicated.
    """
    involved = [i for i in range(projector.shape[0]) if projector[i, i] > involvement_tol]
    groups: list[list[str]] = []
    seen: set[int] = set()
    for start in involved:
        if start in seen:
            continue
        component, stack = [], [start]
        seen.add(start)
        while stack:
            i = stack.pop()
            component.append(i)
            for j in involved:
                if j not in seen and abs(projector[i, j]) > involvement_tol:
                    seen.add(j)
                    stack.append(j)
        names = list(dict.fromkeys(labels[i] for i in sorted(component)))
        groups.append(names)
    return groups


TIE_TOLERANCE = 1e-9
"""Candidate axes whose projections differ by less than this are tied (the lower index wins)."""


def range_basis(
    matrix: np.ndarray, rank_tol: float = DEFAULT_RANK_TOL, abs_tol: float = DEFAULT_ABS_TOL
) -> np.ndarray:
    """Orthonormal basis (m x rank) of the column space of ``matrix`` (an m x n matrix)."""
    svd = analyze(matrix, rank_tol, abs_tol)
    return np.asarray(svd.left[:, : svd.rank])


def readable_basis(projector: np.ndarray, dimension: int) -> np.ndarray:
    """An orthonormal basis (m x ``dimension``) of the subspace ``projector`` projects onto.

    The basis depends on the subspace only, never on how it was computed: at each step the
    coordinate axis ``e_i`` with the largest remaining projection is taken (ties, within
    :data:`TIE_TOLERANCE`, go to the lower index), and its projection, minus the parts along
    the vectors already chosen, normalised with a positive ``i`` component, is the next
    vector. A subspace that contains a coordinate axis (a task row such as ``vx``) therefore
    gets that axis itself as a basis vector.
    """
    m = projector.shape[0]
    chosen: list[np.ndarray] = []
    remaining = np.array(projector, dtype=float)
    for _ in range(min(dimension, m)):
        norms = np.linalg.norm(remaining, axis=0)
        best = int(np.flatnonzero(norms >= norms.max() - TIE_TOLERANCE)[0])
        if norms[best] <= TIE_TOLERANCE:
            break
        vector = remaining[:, best] / norms[best]
        vector = vector if vector[best] >= 0 else -vector
        chosen.append(vector)
        remaining = remaining - np.outer(vector, vector @ remaining)
    return np.array(chosen).T.reshape(m, len(chosen))


def lost_directions(
    matrix: np.ndarray,
    generic_range: np.ndarray,
    rank_tol: float = DEFAULT_RANK_TOL,
    abs_tol: float = DEFAULT_ABS_TOL,
) -> np.ndarray:
    """The part of ``generic_range`` that the columns of ``matrix`` do not reach.

    ``generic_range`` is an orthonormal basis (m x g) of every direction the task reaches over
    its generic configurations. The left singular vectors of ``matrix`` for its zero singular
    values, projected into that range, span the lost subspace; it is returned as a
    :func:`readable_basis` (m x k, k = 0 when nothing is lost). Directions the task never
    reaches (a planar arm's vz) are never reported, whatever basis LAPACK picks for them.
    """
    matrix = np.asarray(matrix, dtype=float)
    m = matrix.shape[0]
    if m == 0 or generic_range.shape[1] == 0:
        return np.zeros((m, 0))
    if matrix.shape[1] == 0:
        left_null = np.eye(m)
    else:
        u, s, _ = _svd(matrix, full_matrices=True)
        rank = int(np.count_nonzero(s > rank_threshold(s, rank_tol, abs_tol)))
        left_null = u[:, rank:]
    projected = generic_range @ (generic_range.T @ left_null)
    if projected.shape[1] == 0:
        return np.zeros((m, 0))
    pu, ps, _ = _svd(projected, full_matrices=False)
    lost = pu[:, ps > 0.5]  # projections of a lost direction have norm ~1, the others ~0
    return readable_basis(lost @ lost.T, lost.shape[1])
