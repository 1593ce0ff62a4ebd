"""linalg: rank with its documented tolerance, conditioning, pseudo-inverse, null space."""

from __future__ import annotations

import numpy as np
import pytest

from jacobcli.numerics import linalg


def test_rank_uses_relative_tolerance_and_absolute_floor() -> None:
    matrix = np.diag([3.0, 1e-3, 1e-9])
    assert linalg.numerical_rank(matrix) == 2  # 1e-9 < 1e-6 * 3
    assert linalg.numerical_rank(matrix, rank_tol=1e-12, abs_tol=0.0) == 3
    assert linalg.numerical_rank(matrix, rank_tol=1e-2) == 1
    assert linalg.numerical_rank(np.zeros((6, 3))) == 0
    assert linalg.numerical_rank(np.full((2, 2), 1e-12)) == 0  # below the absolute floor
    assert linalg.analyze(np.zeros((6, 0))).rank == 0


def test_condition_and_manipulability_match_numpy_closed_forms() -> None:
    rng = np.random.default_rng(3)
    jac = rng.normal(size=(3, 5))
    s = linalg.analyze(jac).singular_values
    assert linalg.condition_number(s, 3) == pytest.approx(np.linalg.cond(jac))
    assert linalg.manipulability(s, 3) == pytest.approx(np.sqrt(np.linalg.det(jac @ jac.T)))
    assert linalg.condition_number(np.array([2.0, 0.0]), 2) == np.inf
    assert np.isnan(linalg.condition_number(s, 0))


def test_pseudo_inverse_satisfies_moore_penrose_conditions() -> None:
    rng = np.random.default_rng(4)
    jac = rng.normal(size=(6, 2)) @ rng.normal(size=(2, 7))  # rank 2
    pinv = linalg.pseudo_inverse(jac)
    np.testing.assert_allclose(pinv, np.linalg.pinv(jac, rcond=1e-6), atol=1e-10)
    np.testing.assert_allclose(jac @ pinv @ jac, jac, atol=1e-10)
    np.testing.assert_allclose(pinv @ jac @ pinv, pinv, atol=1e-10)
    np.testing.assert_allclose((jac @ pinv).T, jac @ pinv, atol=1e-10)


def test_null_space_projector_is_the_orthogonal_projector_onto_ker_j() -> None:
    rng = np.random.default_rng(5)
    jac = rng.normal(size=(4, 7))
    projector = linalg.null_space_projector(jac)
    np.testing.assert_allclose(projector @ projector, projector, atol=1e-12)
    np.testing.assert_allclose(projector, projector.T, atol=1e-12)
    np.testing.assert_allclose(jac @ projector, 0, atol=1e-12)
    assert np.trace(projector) == pytest.approx(3)
    np.testing.assert_allclose(projector, np.eye(7) - np.linalg.pinv(jac) @ jac, atol=1e-12)


def test_dependent_joints_groups_equal_columns_and_zero_columns() -> None:
    rng = np.random.default_rng(6)
    base = rng.normal(size=(6, 4))
    jac = np.column_stack([base[:, 0], base[:, 1], base[:, 1], base[:, 2], np.zeros(6), base[:, 3]])
    labels = ["a", "b", "c", "d", "e", "f"]
    assert linalg.dependent_joints(jac, labels) == [["b", "c"], ["e"]]
    assert linalg.dependent_joints(base, labels[:4]) == []
    three = np.column_stack([base[:, 0], base[:, 1], base[:, 0] + base[:, 1]])
    assert linalg.dependent_joints(three, ["x", "y", "z"]) == [["x", "y", "z"]]
