"""Singular-value analysis of a Jacobian: numerical rank, conditioning, null space (numpy only).

Rank convention used everywhere in jacob: a singular value counts when
``sigma > max(rank_tol * sigma_max, abs_tol)`` (``rank_tol`` relative, ``abs_tol`` an absolute
floor so that an all-zero matrix has rank 0 rather than noise-level rank).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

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


def analyze(
    matrix: np.ndarray, rank_tol: float = DEFAULT_RANK_TOL, abs_tol: float = DEFAULT_ABS_TOL
) -> SvdAnalysis:
    """Thin SVD and numerical rank of ``matrix`` (any shape, empty allowed)."""
    matrix = np.asarray(matrix, dtype=float)
    m, n = matrix.shape
    if m == 0 or n == 0:
        k = min(m, n)
        return SvdAnalysis(np.zeros(k), np.zeros((m, k)), np.zeros((n, k)), 0, abs_tol)
    u, s, vt = np.linalg.svd(matrix, full_matrices=False)
    threshold = rank_threshold(s, rank_tol, abs_tol)
    return SvdAnalysis(s, u, vt.T, int(np.count_nonzero(s > threshold)), threshold)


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
    _, s, vt = np.linalg.svd(matrix, full_matrices=True)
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

    Built from the basis-independent null-space projector ``P = N N^T``: a column takes part
    when ``P_ii > involvement_tol`` and two columns are in the same group when
    ``|P_ij| > involvement_tol`` (connected components). A one-joint group is a column that is
    zero (the joint does not move the frame); a redundant arm's self-motion gives one group
    of all the joints involved. Groups are in column order, labels de-duplicated.
    """
    projector = null_space_projector(jacobian, rank_tol, abs_tol)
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
