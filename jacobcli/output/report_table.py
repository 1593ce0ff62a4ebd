"""``--format table``: findings grouped by file in rich tables, then a summary."""

from __future__ import annotations

from typing import TYPE_CHECKING, TextIO

from rich.table import Table

from jacobcli.checks.model import Severity
from jacobcli.checks.report import RunStatus
from jacobcli.output.console import make_console
from jacobcli.output.reporters import ReportStyle, not_run_line, skipped_line, summary_line
from jacobcli.output.text import safe

if TYPE_CHECKING:
    from jacobcli.checks.report import CheckReport, FileResult, RuleRun

STYLES = {Severity.ERROR: "bold red", Severity.WARNING: "yellow", Severity.INFO: "cyan"}
UNWRAPPED_WIDTH = 1_000_000
"""Columns of a table written off a terminal: wide enough that no record is ever wrapped."""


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
    """Write one block per checked file, the rules that did not run, skipped files, a summary.

    Off a terminal nothing wraps: each finding is one line however long its path or message
    (on a terminal rich fits the table to its width). A file without findings whose rules
    all ran is one ``ok`` line (none when quiet). Rules
    that did not run are listed under their file with the reason whatever the verbosity;
    ``--verbose`` adds every rule run and each file a sweep skipped.
    """
    console = make_console(style.color, file=stream)
    if not stream.isatty():  # a log or a file: one record per line, whatever COLUMNS says
        console.width = UNWRAPPED_WIDTH
    not_run = report.not_run()
    for result in report.checked():
        frames = f" [dim](frames: {safe(', '.join(result.frames))})[/]" if result.frames else ""
        own = [group for group in not_run if group.path == result.path]
        if result.findings:
            console.print(f"[bold]{safe(result.path)}[/]{frames}")
            console.print(_findings_table(result))
        elif own:
            console.print(f"[yellow]incomplete[/] {safe(result.path)}{frames}")
        elif not style.quiet:
            console.print(f"[green]ok[/] {safe(result.path)}{frames}")
        for group in own:
            console.print(
                f"  [yellow]{safe(not_run_line(group).removeprefix(group.path + ': '))}[/]"
            )
        if not style.quiet:
            for note in result.notes:
                console.print(f"  [dim]{safe(note)}[/]")
        if style.verbose:
            for run in result.runs:
                state = _run_state(run)
                console.print(f"  [dim]{run.rule_id} {safe(run.rule_name)}: {safe(state)}[/]")
    if style.verbose:
        for result in report.skipped():
            console.print(f"[dim]{safe(skipped_line(result))}[/]")
    summary = report.summary()
    colour = "red" if report.exit_code() else ("green" if report.complete() else "yellow")
    if summary.by_rule and not style.quiet:
        counts = ", ".join(f"{rule_id} x{count}" for rule_id, count in summary.by_rule.items())
        console.print(f"[dim]by rule: {counts}[/]")
    console.print(f"[{colour}]{safe(summary_line(report))}[/]")
