"""statics: tau = J^T w and effort ratios."""

from __future__ import annotations

import numpy as np
import pytest

from jacobcli.numerics import statics


def test_joint_torques_is_the_transpose_product() -> None:
    rng = np.random.default_rng(0)
    jac, wrench = rng.normal(size=(6, 3)), rng.normal(size=6)
    expected = [sum(jac[r, c] * wrench[r] for r in range(6)) for c in range(3)]
    np.testing.assert_allclose(statics.joint_torques(jac, wrench), expected)
    with pytest.raises(ValueError):
        statics.joint_torques(jac, np.ones(3))


def test_effort_ratios_and_flags() -> None:
    tau = np.array([10.0, -30.0, 5.0, 0.0, 2.0])
    limits = np.array([20.0, 20.0, np.inf, 0.0, 0.0])
    ratios = statics.effort_ratios(tau, limits)
    assert ratios[0] == 0.5 and ratios[1] == 1.5
    assert np.isnan(ratios[2]) and ratios[3] == 0.0 and np.isinf(ratios[4])
    assert statics.over_limit(ratios).tolist() == [1, 4]
