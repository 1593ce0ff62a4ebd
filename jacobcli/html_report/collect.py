"""Run the commands a report shows, with the settings their own defaults use.

Every number in the page comes from here, and here only calls the commands' library functions
(:func:`~jacobcli.commands.inspect.inspect_robot`, :func:`~jacobcli.commands.svd.svd_report`,
:func:`~jacobcli.commands.fd_check.fd_check`, the check engine,
:func:`~jacobcli.commands.diff.diff_robots`): ``jacob inspect``, ``svd``, ``fd-check`` and
``diff`` with the same inputs print the same numbers.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, NamedTuple

import numpy as np

from jacobcli.commands.diff import DiffResult, diff_robots, matched_configuration
from jacobcli.commands.fd_check import FdCheckResult, fd_check
from jacobcli.commands.inspect import InspectResult, inspect_robot
from jacobcli.commands.svd import SvdReport, svd_report
from jacobcli.html_report.figure import (
    Ellipsoid,
    StickFigure,
    ellipsoid,
    linear_generic_rank,
    linear_svd,
    stick_figure,
)
from jacobcli.kinematics.configuration import Configuration
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.numerics.tasks import TaskSpec


class SvdSettings(NamedTuple):
    """``jacob svd``'s options as the report uses them (its defaults unless given)."""

    task: TaskSpec
    rank_tol: float
    rank_atol: float
    near_singular: float
    generic_samples: int


class FrameSection(NamedTuple):
    """One frame: its Jacobian at the reference configuration, SVD, fd-check, figures."""

    frame: FrameRef
    inspect: InspectResult
    svd: SvdReport
    fd: FdCheckResult
    worst: Configuration
    ellipsoids: tuple[Ellipsoid, Ellipsoid]
    """At the reference configuration and at the worst one."""


class CheckSection(NamedTuple):
    """``jacob check`` of the input: its findings and summary line, or why it did not run."""

    findings: tuple[Any, ...]
    summary: str
    exit_code: int | None
    skipped: str | None = None


class DiffSection(NamedTuple):
    """``jacob diff OLD NEW`` and both robots drawn at the reference configuration."""

    result: DiffResult
    old_figure: StickFigure
    new_figure: StickFigure


class ReportData(NamedTuple):
    """Everything one report shows."""

    robot: Robot
    reference: Reference
    configurations: tuple[Configuration, ...]
    model: InspectResult
    frames: tuple[FrameSection, ...]
    figures: tuple[StickFigure, ...]
    """The robot at the reference configuration, then at each frame's worst configuration."""
    check: CheckSection | None
    diff: DiffSection | None
    svd_settings: SvdSettings
    seed: int
    warnings: tuple[str, ...]


def frame_section(
    robot: Robot,
    frame: FrameRef,
    reference: Reference,
    configurations: Sequence[Configuration],
    svd: SvdSettings,
    seed: int,
) -> FrameSection:
    """inspect at the first configuration; svd and fd-check (with its step sweep) at all."""
    first = configurations[0]
    inspected = inspect_robot(
        robot, frame=frame, reference=reference, configurations=(first,), with_tree=True
    )
    report = svd_report(
        robot,
        frame,
        reference,
        configurations,
        svd.task,
        rank_tol=svd.rank_tol,
        abs_tol=svd.rank_atol,
        near_singular=svd.near_singular,
        generic_samples=svd.generic_samples,
        seed=seed,
    )
    checked = fd_check(robot, frame, reference, configurations, seed=seed, eps_sweep=True)
    worst = configurations[report.statistics.worst_index] if report.statistics else first
    generic = linear_generic_rank(robot, frame, seed)
    shapes = tuple(
        ellipsoid(robot, frame, linear_svd(robot, frame, c.q, generic)) for c in (first, worst)
    )
    return FrameSection(frame, inspected, report, checked, worst, shapes)  # type: ignore[arg-type]


def figures(
    robot: Robot, first: Configuration, sections: Sequence[FrameSection]
) -> list[StickFigure]:
    """The robot at the reference configuration (every frame's ellipsoid) and at each worst."""
    drawn = [stick_figure(robot, first.q, first.label, [s.ellipsoids[0] for s in sections])]
    for section in sections:
        drawn.append(
            stick_figure(
                robot,
                section.worst.q,
                f"{section.worst.label} (worst for {section.frame.name})",
                [section.ellipsoids[1]],
            )
        )
    return drawn


def diff_section(
    old: Robot,
    new: Robot,
    *,
    old_label: str,
    new_label: str,
    first: Configuration,
    reference: Reference,
    seed: int,
) -> DiffSection:
    """``jacob diff OLD NEW`` (its defaults, every frame) and both robots at ``first``.

    The old robot takes the new one's values of their shared joints (the diff's matching, run
    from new to old); its other joints sit at neutral.
    """
    result = diff_robots(
        old, new, old_label=old_label, new_label=new_label, seed=seed, reference=reference
    )
    to_old = {new_name: old_name for old_name, new_name in result.structure.joint_map().items()}
    q_old = matched_configuration(new, old, np.asarray(first.q), to_old)
    return DiffSection(
        result,
        stick_figure(old, q_old, f"old ({old_label})"),
        stick_figure(new, first.q, f"new ({new_label})"),
    )
