"""The ``jacob check`` report formats by name, and what they share.

Each ``report_<name>`` module has ``write(report, stream, style)``; it renders and computes
nothing beyond ordering and escaping.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from typing import TYPE_CHECKING, NamedTuple, TextIO

if TYPE_CHECKING:
    from jacobcli.checks.report import CheckReport

FORMATS = ("table", "concise", "json", "junit", "github", "sarif", "markdown", "gitlab")
MACHINE_FORMATS = frozenset({"json", "junit", "sarif", "markdown", "gitlab"})
"""Formats whose output is one document (no summary line is appended to them)."""


class ReportStyle(NamedTuple):
    """Presentation switches: colour for the table, and how much the human formats say."""

    color: str = "auto"
    verbose: bool = False
    quiet: bool = False


Writer = Callable[["CheckReport", TextIO, ReportStyle], None]


def reporter(name: str) -> Writer:
    """The ``write`` function of format ``name`` (one of :data:`FORMATS`)."""
    if name not in FORMATS:
        raise ValueError(f"unknown format '{name}' (expected one of {', '.join(FORMATS)})")
    module = importlib.import_module(f"jacobcli.output.report_{name}")
    writer: Writer = module.write
    return writer


def _plural(count: int, word: str) -> str:
    return f"{count} {word}{'' if count == 1 else 's'}"


def summary_line(report: CheckReport) -> str:
    """One line: what was found in how many files, and whether the run fails."""
    summary = report.summary()
    files = _plural(summary.files, "file")
    if not summary.findings:
        return f"All checks passed ({files} checked)."
    parts = [_plural(summary.errors, "error"), _plural(summary.warnings, "warning")]
    if summary.infos:
        parts.append(_plural(summary.infos, "info"))
    verdict = "failing" if report.exit_code() else "passing"
    zero = ", --exit-zero" if report.exit_zero else ""
    return (
        f"Found {', '.join(parts)} in {summary.files_with_findings} of {files} "
        f"({verdict}: --fail-on {report.fail_on.value}{zero})."
    )
