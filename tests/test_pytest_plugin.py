"""jacob's pytest plugin, run by pytest itself (``pytester``) on sample robots.

The plugin is installed through the ``pytest11`` entry point, so the inner pytest sessions (fresh
processes) load it exactly as a robot repository's would: passing and failing ``jacob_check``
tests, and ``assert_jacobian_close`` failing with ``jacob compare``'s diagnosis.
"""

from __future__ import annotations

from importlib.metadata import entry_points

import pytest
from conftest import SAMPLES

pytest_plugins = ["pytester"]

PLANAR = SAMPLES / "planar_2r.urdf"
FAILING = SAMPLES / "rules" / "J111_zero-axis_fail.urdf"


def test_the_plugin_is_declared_as_a_pytest11_entry_point() -> None:
    found = [e for e in entry_points(group="pytest11") if e.name == "jacob"]
    assert [e.value for e in found] == ["jacobcli.pytest_plugin"]


def test_jacob_check_passes_a_correct_robot_and_fails_a_broken_one(
    pytester: pytest.Pytester,
) -> None:
    pytester.makepyfile(
        f"""
        def test_arm(jacob_check):
            report = jacob_check({str(PLANAR)!r}, frame="tip")
            assert report.exit_code() == 0 and report.summary().files == 1

        def test_broken(jacob_check):
            jacob_check({str(FAILING)!r})

        def test_broken_but_ignored(jacob_check):
            jacob_check({str(FAILING)!r}, ignore=["J111", "J010"])
        """
    )
    result = pytester.runpytest_subprocess("-p", "no:cacheprovider")
    result.assert_outcomes(passed=2, failed=1)
    result.stdout.fnmatch_lines(
        [
            "*test_broken*",
            f"*{FAILING.name}:*: J111 [[]error[]] *(zero-axis)",
            "*Found * error* in 1 of 1 file checked (failing: --fail-on error)*",
        ]
    )
    assert "Traceback" not in result.stdout.str()  # the findings, not the plugin's insides


def test_assert_jacobian_close_prints_compares_diagnosis(pytester: pytest.Pytester) -> None:
    pytester.makepyfile(
        f"""
        import numpy as np
        from jacobcli import assert_jacobian_close

        def test_right(jacob_robot):
            robot = jacob_robot({str(PLANAR)!r})
            q = [0.3, 0.2]
            assert_jacobian_close(robot.jacobian("tip", q), robot, "tip", q)

        def test_rows_swapped(jacob_robot):
            robot = jacob_robot({str(PLANAR)!r})
            q = [0.3, 0.2]
            jacobian = robot.jacobian("tip", q)
            swapped = np.vstack([jacobian[3:], jacobian[:3]])
            assert_jacobian_close(swapped, {str(PLANAR)!r}, "tip", q)
        """
    )
    result = pytester.runpytest_subprocess("-p", "no:cacheprovider")
    result.assert_outcomes(passed=1, failed=1)
    result.stdout.fnmatch_lines(
        [
            "*AssertionError: Jacobian of 'tip' (local-world-aligned) differs from jacob's: "
            "max error 1.394",
            "*diagnosis (explains every sample):",
            "*rows are [[]w, v[]] (angular first), you declared [[]v, w[]]*",
        ]
    )
