"""The ``jacob check`` report formats by name, and what they share.

Each ``report_<name>`` module has ``write(report, stream, style)``; it renders and computes
nothing beyond ordering and escaping. What every format shows besides findings (the rules
that did not run, the files skipped as not robots) comes from the report model
(:meth:`~jacobcli.checks.report.CheckReport.not_run`, ``summary().skipped``) through the
helpers here.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import TYPE_CHECKING, NamedTuple, TextIO

from jacobcli.checks.settings_values import REPORT_FORMATS

if TYPE_CHECKING:
    from jacobcli.checks.report import CheckReport, FileResult, NotRun

FORMATS = REPORT_FORMATS
MACHINE_FORMATS = frozenset({"json", "junit", "sarif", "markdown", "gitlab"})
"""Formats whose output is one document (no summary line is appended to them)."""


class ReportStyle(NamedTuple):
    """Presentation switches: colour for the table, and how much the human formats say."""

    color: str = "auto"
    verbose: bool = False
    quiet: bool = False
    statistics: bool = False
    """``--statistics``: counts per rule instead of the findings (table, concise, json)."""


Writer = Callable[["CheckReport", TextIO, ReportStyle], None]


def reporter(name: str, *, statistics: bool = False) -> Writer:
    """The ``write`` function of format ``name`` (one of :data:`FORMATS`); with
    ``statistics``, the one writing counts per rule in that format."""
    if name not in FORMATS:
        raise ValueError(f"unknown format '{name}' (expected one of {', '.join(FORMATS)})")
    if statistics:
        from jacobcli.output import report_statistics

        return report_statistics.writer(name)
    module = importlib.import_module(f"jacobcli.output.report_{name}")
    writer: Writer = module.write
    return writer


def _plural(count: int, word: str) -> str:
    return f"{count} {word}{'' if count == 1 else 's'}"


def skipped_text(report: CheckReport) -> str:
    """``12 skipped: 10 macro libraries, 2 SRDF`` (empty when no file was skipped)."""
    from jacobcli.checks.classify import FileKind

    skipped = report.summary().skipped
    if not skipped:
        return ""
    parts = [FileKind(kind).counted(count) for kind, count in sorted(skipped.items())]
    return f"{sum(skipped.values())} skipped: {', '.join(parts)}"


def not_run_line(group: NotRun) -> str:
    """``path: 11 rules not run (J132, J201, ...): reason`` for one file and reason."""
    ids = group.rule_ids
    shown = ", ".join(ids[:8]) + (f" and {len(ids) - 8} more" if len(ids) > 8 else "")
    return f"{group.path}: {_plural(len(ids), 'rule')} not run ({shown}): {group.reason}"


def summary_line(report: CheckReport) -> str:
    """One line: what was found in how many files, what did not run, whether the run fails.

    "All checks passed" only when every selected rule ran on every checked file, each of them
    a robot, and at least one file was checked.
    """
    summary = report.summary()
    counted = [_plural(summary.files, "file") + " checked"]
    if summary.robots != summary.files:
        others = summary.files - summary.robots
        counted.append(f"{others} not {'a robot' if others == 1 else 'robots'}")
    if summary.skipped:
        counted.append(skipped_text(report))
    if summary.suppressed:
        counted.append(f"{summary.suppressed} suppressed")
    if summary.baselined:
        counted.append(f"{summary.baselined} baselined")
    if summary.baseline_unmatched:
        unmatched = summary.baseline_unmatched
        entries = "baseline entry" if unmatched == 1 else "baseline entries"
        counted.append(f"{unmatched} {entries} matched nothing (fixed since)")
    files = "; ".join(counted)
    not_run = ""
    if summary.rules_not_run:
        not_run = (
            f" {_plural(summary.rules_not_run, 'selected rule')} did not run on "
            f"{_plural(summary.files_with_rules_not_run, 'file')}: not a full check."
        )
    if not summary.findings:
        if summary.files == 0:
            return f"No file checked ({files})."
        if report.complete() and not summary.baselined:
            return f"All checks passed ({files})."
        if report.complete():
            return f"No new findings ({files})."
        return f"No findings ({files}).{not_run}"
    parts = [_plural(summary.errors, "error"), _plural(summary.warnings, "warning")]
    if summary.infos:
        parts.append(_plural(summary.infos, "info"))
    verdict = "failing" if report.exit_code() else "passing"
    zero = ", --exit-zero" if report.exit_zero else ""
    return (
        f"Found {', '.join(parts)} in {summary.files_with_findings} of {files} "
        f"({verdict}: --fail-on {report.fail_on.value}{zero}).{not_run}"
    )


def skipped_line(result: FileResult) -> str:
    """``path: skipped (macro-library): reason`` for a file a sweep found that is not a robot."""
    return f"{result.path}: skipped ({result.kind.value}): {result.skip_reason or 'not a robot'}"
