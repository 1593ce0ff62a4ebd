"""Assertions for robot repositories' tests: a Jacobian close to jacob's, a file that passes.

On failure they say what is wrong the way the CLI does: ``assert_jacobian_close`` gives
``jacob compare``'s diagnosis (the convention your matrix follows instead), ``check_passes``
the findings in the concise format (``path:line:1: J201 [error] message (name)``).
"""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Any

import numpy as np

from jacobcli.api.inputs import ConfigurationLike, ReferenceLike, reference_of
from jacobcli.kinematics.reference import Reference

if TYPE_CHECKING:
    from jacobcli.api.robot import FrameLike, Robot
    from jacobcli.checks.report import CheckReport
    from jacobcli.commands.compare import CompareResult


def _robot(robot: Robot | str | os.PathLike[str]) -> Robot:
    from jacobcli.api.loading import load
    from jacobcli.api.robot import Robot

    return robot if isinstance(robot, Robot) else load(robot)


def _number(value: float) -> str:
    return f"{value:.4g}"


def compare_text(result: CompareResult) -> list[str]:
    """``jacob compare``'s verdict and diagnosis as plain lines (no colour, no table)."""
    lines = []
    for sample in result.samples:
        if not sample.passed:
            worst = f" at {sample.worst[0]} / {sample.worst[1]}" if sample.worst else ""
            lines.append(f"{sample.label}: max error {_number(sample.max_error)}{worst}")
    if result.shape_problem:
        lines.append(f"shape: {result.shape_problem}")

    def explanation(e: Any) -> str:
        text = "; ".join(e.messages) or "your declared convention"
        shown = e.worst if e.worst and not e.passed else None  # else rounding noise
        worst = f"; worst entry {shown[0]} / {shown[1]}" if shown else ""
        return f"{text} (residual {_number(e.residual)}{worst})"

    if result.diagnosis:
        lines.append("diagnosis (explains every sample):")
        lines.extend(f"  - {explanation(e)}" for e in result.diagnosis)
    elif result.closest:
        lines.append("diagnosis: nothing explains every sample; closest:")
        lines.extend(f"  - {explanation(e)}" for e in result.closest)
    return lines


def assert_jacobian_close(
    jacobian: Any,
    robot: Robot | str | os.PathLike[str],
    frame: FrameLike,
    q: ConfigurationLike = None,
    reference: ReferenceLike = Reference.LOCAL_WORLD_ALIGNED,
    *,
    atol: float = 1e-6,
    rtol: float = 1e-6,
) -> None:
    """Assert that ``jacobian`` (6 x nv, rows [v; w]) is jacob's Jacobian of ``frame`` at ``q``.

    Entry by entry within ``atol + rtol * |jacob's entry|``. On failure the message gives the
    largest error and ``jacob compare``'s diagnosis of the mistake (another reference frame,
    swapped rows, a joint order, degrees, a point offset, sign flips...).

    Args:
        jacobian: your matrix.
        robot: the robot, or its file.
        frame: frame name.
        q: the configuration it was computed at (None: neutral).
        reference: the reference frame it claims to be in.
        atol: absolute tolerance.
        rtol: relative tolerance.

    Raises:
        AssertionError: the matrices differ (or have different shapes).
    """
    __tracebackhide__ = True  # pytest shows the caller's line
    loaded = _robot(robot)
    expected = loaded.jacobian(frame, q, reference)
    given = np.asarray(jacobian, dtype=float)
    if given.shape == expected.shape and np.all(
        np.abs(given - expected) <= atol + rtol * np.abs(expected)
    ):
        return
    from jacobcli.api.comparing import compare

    result = compare(
        loaded,
        given,
        [loaded.configuration(q)],
        frame=frame,
        reference=reference,
        atol=atol,
        rtol=rtol,
    )
    if result.passed:  # within compare's tolerance after all (it reads rows the same way)
        return
    name = frame if isinstance(frame, str) else frame.name
    header = (
        f"Jacobian of '{name}' ({reference_of(reference).value}) differs from jacob's: "
        f"max error {_number(result.max_error)}"
    )
    raise AssertionError("\n".join([header, *compare_text(result)]))


def check_message(report: CheckReport) -> str:
    """The failing findings of a check report, one concise line each, then the summary."""
    from jacobcli.output.report_concise import finding_line
    from jacobcli.output.reporters import summary_line

    failing = [f for f in report.findings() if report.failing(f)]
    return "\n".join([*(finding_line(f) for f in failing), summary_line(report)])


def check_passes(paths: Any, **options: Any) -> CheckReport:
    """Run :func:`jacobcli.check` and raise ``AssertionError`` listing the failing findings.

    Args:
        paths: as :func:`jacobcli.check`.
        **options: as :func:`jacobcli.check` (``frames``, ``select``, ``ignore``, ...).

    Returns:
        The report, when nothing fails.
    """
    __tracebackhide__ = True
    from jacobcli.api.checking import check

    report = check(paths, **options)
    if report.exit_code():
        raise AssertionError(check_message(report))
    return report
