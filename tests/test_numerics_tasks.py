"""tasks: row selection, weights, length scale and mixed-unit detection."""

from __future__ import annotations

import numpy as np
import pytest

from jacobcli.errors import UsageError
from jacobcli.numerics import tasks


def test_named_and_listed_rows() -> None:
    assert tasks.parse_rows("all") == (0, 1, 2, 3, 4, 5)
    assert tasks.parse_rows("linear") == (0, 1, 2)
    assert tasks.parse_rows("Angular") == (3, 4, 5)
    assert tasks.parse_rows("wz, vx,vy") == (0, 1, 5)
    for bad in ("vq", "vx,vx", ","):
        with pytest.raises(UsageError):
            tasks.parse_rows(bad)


def test_mixed_units_only_for_unweighted_linear_and_angular() -> None:
    assert tasks.make_task("all").mixed_units
    assert tasks.make_task("vx,wz").mixed_units
    assert not tasks.make_task("linear").mixed_units
    assert not tasks.make_task("angular").mixed_units
    assert not tasks.make_task("all", length_scale=0.3).mixed_units
    assert not tasks.make_task("vx,wz", weights=[1.0, 0.2]).mixed_units


def test_length_scale_multiplies_angular_rows() -> None:
    spec = tasks.make_task("vx,vy,wz", length_scale=0.5)
    assert spec.weights == (1.0, 1.0, 0.5)
    jac = np.arange(12, dtype=float).reshape(6, 2)
    np.testing.assert_allclose(tasks.task_matrix(jac, spec), [[0, 1], [2, 3], [5.0, 5.5]])
    twist = np.array([1.0, 2, 3, 4, 5, 6])
    np.testing.assert_allclose(tasks.task_vector(twist, spec), [1, 2, 3])
    np.testing.assert_allclose(tasks.unweight(tasks.task_vector(twist, spec), spec), [1, 2, 6])


def test_weight_validation() -> None:
    with pytest.raises(UsageError, match="3 task rows"):
        tasks.make_task("linear", weights=[1.0, 2.0])
    with pytest.raises(UsageError):
        tasks.make_task("linear", weights=[1.0, -2.0, 1.0])
    with pytest.raises(UsageError):
        tasks.make_task("all", weights=[1.0] * 6, length_scale=1.0)
    with pytest.raises(UsageError):
        tasks.make_task("all", length_scale=0.0)
    with pytest.raises(UsageError):
        tasks.parse_numbers("1,nan", "--weights")
    assert tasks.parse_numbers("1, 2 3", "--x") == [1.0, 2.0, 3.0]
