"""``--format concise``: one line per finding, ``path:line:col: J201 [error] message (name)``."""

from __future__ import annotations

from typing import TYPE_CHECKING, TextIO

from jacobcli.output.reporters import ReportStyle, not_run_line, skipped_line, summary_line
from jacobcli.output.text import one_line

if TYPE_CHECKING:
    from jacobcli.checks.model import Finding
    from jacobcli.checks.report import CheckReport


def finding_line(finding: Finding) -> str:
    """``path:line:1: J201 [error] message (name)``; ``path:`` alone when the line is unknown."""
    where = one_line(finding.location.file)
    if finding.location.line:
        where += f":{finding.location.line}:1"
    return (
        f"{where}: {finding.rule_id} [{finding.severity.value}] "
        f"{one_line(finding.message)} ({finding.rule_name})"
    )


def write(report: CheckReport, stream: TextIO, style: ReportStyle) -> None:
    """Write every finding, the rules that did not run, then (unless quiet) the summary line.

    With ``--verbose`` each file a sweep skipped (not a robot) gets a line with the reason.
    """
    for finding in report.findings():
        stream.write(finding_line(finding) + "\n")
    for group in report.not_run():
        stream.write(one_line(not_run_line(group)) + "\n")
    if style.verbose:
        for result in report.skipped():
            stream.write(one_line(skipped_line(result)) + "\n")
    if not style.quiet:
        stream.write(summary_line(report) + "\n")
