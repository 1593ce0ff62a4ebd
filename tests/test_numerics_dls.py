"""dls: the damped inverse against its defining formula, adaptive damping, null-space leakage."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from jacobcli.numerics import dls


def test_damped_solve_matches_the_normal_equations_formula() -> None:
    rng = np.random.default_rng(1)
    jac, xi, lam = rng.normal(size=(6, 7)), rng.normal(size=6), 0.05
    solution = dls.damped_solve(jac, xi, lam)
    expected = jac.T @ np.linalg.solve(jac @ jac.T + lam**2 * np.eye(6), xi)
    np.testing.assert_allclose(solution.qdot, expected, atol=1e-12)
    s = np.linalg.svd(jac, compute_uv=False)
    np.testing.assert_allclose(solution.gains, s / (s**2 + lam**2))
    np.testing.assert_allclose(solution.pinv_gains, 1 / s)


def test_zero_damping_is_the_truncated_pseudo_inverse() -> None:
    rng = np.random.default_rng(2)
    jac = rng.normal(size=(6, 2)) @ rng.normal(size=(2, 4))
    xi = rng.normal(size=6)
    solution = dls.damped_solve(jac, xi, 0.0)
    np.testing.assert_allclose(solution.qdot, np.linalg.pinv(jac, rcond=1e-6) @ xi, atol=1e-10)
    assert np.all(np.isfinite(solution.gains))
    assert np.isinf(dls.direction_gains(np.array([1.0, 0.0]), 0.0)[1][1])


def test_adaptive_damping_is_base_away_from_singularity_and_continuous() -> None:
    assert dls.adaptive_damping(0.2, 1e-3, 0.05, 0.1) == 1e-3
    assert dls.adaptive_damping(0.0, 1e-3, 0.05, 0.1) == pytest.approx(np.hypot(1e-3, 0.1))
    assert dls.adaptive_damping(0.05 - 1e-12, 1e-3, 0.05, 0.1) == pytest.approx(1e-3)
    values = [dls.adaptive_damping(s, 1e-3, 0.05, 0.1) for s in np.linspace(0, 0.05, 20)]
    assert all(a >= b for a, b in itertools.pairwise(values))


def test_null_space_term_leaks_only_with_damping() -> None:
    rng = np.random.default_rng(3)
    jac, z = rng.normal(size=(6, 7)), rng.normal(size=7)
    exact = dls.null_space_term(jac, z, dls.damped_solve(jac, np.zeros(6), 0.0).inverse)
    assert exact.leakage < 1e-12
    assert np.linalg.norm(exact.projected) > 1e-3
    damped = dls.null_space_term(jac, z, dls.damped_solve(jac, np.zeros(6), 0.5).inverse)
    assert damped.leakage > 1e-3
    assert damped.exact_leakage < 1e-12


def test_velocity_limit_scale() -> None:
    assert dls.velocity_limit_scale(np.array([1.0, -4.0]), np.array([2.0, 2.0])) == 0.5
    assert dls.velocity_limit_scale(np.array([1.0, 1.0]), np.array([2.0, np.inf])) == 1.0
    assert dls.velocity_limit_scale(np.array([9.0]), np.array([0.0])) == 1.0  # no limit
