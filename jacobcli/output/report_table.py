"""``--format table``: findings grouped by file in rich tables, then a summary."""

from __future__ import annotations

from typing import TYPE_CHECKING, TextIO

from rich.table import Table

from jacobcli.checks.model import Severity
from jacobcli.checks.report import RunStatus
from jacobcli.output.console import make_console
from jacobcli.output.reporters import ReportStyle, summary_line
from jacobcli.output.text import safe

if TYPE_CHECKING:
    from jacobcli.checks.report import CheckReport, FileResult, RuleRun

STYLES = {Severity.ERROR: "bold red", Severity.WARNING: "yellow", Severity.INFO: "cyan"}


def _findings_table(result: FileResult) -> Table:
    table = Table(show_header=True, header_style="bold", box=None, pad_edge=False)
    table.add_column("line", justify="right")
    table.add_column("rule")
    table.add_column("severity")
    table.add_column("message")
    for finding in result.findings:
        style = STYLES[finding.severity]
        table.add_row(
            str(finding.location.line or "-"),
            f"{finding.rule_id} {safe(finding.rule_name)}",
            f"[{style}]{finding.severity.value}[/]",
            safe(finding.message),
        )
    return table


def _run_state(run: RuleRun) -> str:
    """``ran``, ``ran (note)`` or ``skipped: reason``."""
    if run.status is RunStatus.RAN:
        return f"ran ({run.reason})" if run.reason else "ran"
    return f"skipped: {run.reason}"


def write(report: CheckReport, stream: TextIO, style: ReportStyle) -> None:
    """Write one block per file (files without findings as one line unless quiet)."""
    console = make_console(style.color, file=stream)
    for result in report.files:
        frames = f" [dim](frames: {safe(', '.join(result.frames))})[/]" if result.frames else ""
        if not result.findings:
            if not style.quiet:
                console.print(f"[green]ok[/] {safe(result.path)}{frames}")
        else:
            console.print(f"[bold]{safe(result.path)}[/]{frames}")
            console.print(_findings_table(result))
        if style.verbose:
            for run in result.runs:
                state = _run_state(run)
                console.print(f"  [dim]{run.rule_id} {safe(run.rule_name)}: {safe(state)}[/]")
    summary = report.summary()
    colour = "red" if report.exit_code() else "green"
    if summary.by_rule and not style.quiet:
        counts = ", ".join(f"{rule_id} x{count}" for rule_id, count in summary.by_rule.items())
        console.print(f"[dim]by rule: {counts}[/]")
    console.print(f"[{colour}]{safe(summary_line(report))}[/]")
