"""``check --statistics``: findings counted per rule instead of listed (table, concise, json).

The counts are :meth:`~jacobcli.checks.report.CheckReport.statistics`; ``fixable`` is always
false (jacob edits no description). The summary line follows, as after the findings.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, TextIO

from jacobcli.output.reporters import ReportStyle, Writer, summary_line
from jacobcli.output.text import one_line, safe

if TYPE_CHECKING:
    from jacobcli.checks.report import CheckReport


def writer(name: str) -> Writer:
    """The statistics writer of format ``name`` (table, concise or json)."""
    writers: dict[str, Writer] = {"table": write_table, "concise": write_text, "json": write_json}
    if name not in writers:
        raise ValueError(f"--statistics writes {', '.join(writers)}, not {name}")
    return writers[name]


def statistics_json(report: CheckReport) -> list[dict[str, Any]]:
    """``[{id, name, count, fixable}]``, the most frequent rule first."""
    return [
        {"id": c.rule_id, "name": c.rule_name, "count": c.findings, "fixable": c.fixable}
        for c in report.statistics()
    ]


def write_text(report: CheckReport, stream: TextIO, style: ReportStyle) -> None:
    """One line per rule: ``count  id  name  fixable``, then the summary line."""
    counts = report.statistics()
    width = max((len(str(c.findings)) for c in counts), default=1)
    for c in counts:
        fixable = "fixable" if c.fixable else "not fixable"
        stream.write(f"{c.findings:>{width}}  {c.rule_id}  {one_line(c.rule_name)}  {fixable}\n")
    if not style.quiet:
        stream.write(summary_line(report) + "\n")


def write_table(report: CheckReport, stream: TextIO, style: ReportStyle) -> None:
    """A rich table with the columns count, rule, name and fixable, then the summary line."""
    from rich.table import Table

    from jacobcli.output.console import make_console

    console = make_console(style.color, file=stream)
    counts = report.statistics()
    if counts:
        table = Table(show_header=True, header_style="bold", box=None, pad_edge=False)
        for column, justify in (("count", "right"), ("rule", "left"), ("name", "left")):
            table.add_column(column, justify=justify)  # type: ignore[arg-type]
        table.add_column("fixable")
        for c in counts:
            table.add_row(
                str(c.findings), c.rule_id, safe(c.rule_name), "yes" if c.fixable else "no"
            )
        console.print(table)
    if not style.quiet:
        console.print(safe(summary_line(report)), highlight=False)


def write_json(report: CheckReport, stream: TextIO, style: ReportStyle) -> None:
    """The check envelope with ``result.statistics`` added (the rest as ``--format json``)."""
    from jacobcli.output.envelope import make_envelope
    from jacobcli.output.jsonable import write_json as dump
    from jacobcli.output.report_json import check_result

    result = {**check_result(report), "statistics": statistics_json(report)}
    dump(make_envelope("check", result=result, settings=report.settings), stream)
