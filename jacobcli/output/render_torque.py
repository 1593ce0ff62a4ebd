"""Rich and JSON rendering of ``jacob torque``."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from jacobcli.commands.torque import TorqueEvaluation, TorqueReport
from jacobcli.output.jsonable import JsonStream
from jacobcli.output.tables import number, vector
from jacobcli.output.text import safe

if TYPE_CHECKING:
    from rich.console import Console
    from rich.table import Table


def _evaluation_json(report: TorqueReport, e: TorqueEvaluation) -> dict[str, Any]:
    c = report.columns
    joints = []
    for i, label in enumerate(c.labels):
        joints.append(
            {
                "joint": label,
                "unit": c.effort_units[i],
                "from_wrench": e.from_wrench[i],
                "gravity": e.gravity[i] if e.gravity is not None else None,
                "total": e.total[i],
                "effort_limit": c.effort_limits[i],
                "ratio": e.ratios[i],
                "over_limit": label in e.over_limit,
            }
        )
    return {"label": e.label, "q": e.q, "joints": joints, "over_limit": list(e.over_limit)}


def torque_json(report: TorqueReport) -> dict[str, Any]:
    """The ``result`` block: wrench, convention, one evaluation per configuration, worst case."""
    return {
        "wrench": report.wrench,
        "expressed_in": report.reference.value,
        "convention": "wrench exerted by the robot on the environment; "
        "tau = J^T w" + (" + g(q)" if report.gravity else ""),
        "gravity": report.gravity,
        "missing_inertia": list(report.missing_inertia),
        "any_over_limit": report.any_over_limit,
        "evaluations": JsonStream(_evaluation_json(report, e) for e in report.evaluations),
        "worst": report.worst,
    }


def _table(report: TorqueReport, e: TorqueEvaluation) -> Table:
    from rich.table import Table

    c = report.columns
    table = Table(title=f"Joint torques at {safe(e.label)}", header_style="bold")
    headers = ["joint", "J^T w"] + (["g(q)", "total"] if e.gravity is not None else [])
    for name in [*headers, "unit", "limit", "ratio", ""]:
        table.add_column(name, justify="left" if name in ("joint", "unit", "") else "right")
    for i, label in enumerate(c.labels):
        values = [number(float(e.from_wrench[i]))]
        if e.gravity is not None:
            values += [number(float(e.gravity[i])), number(float(e.total[i]))]
        over = "[bold red]OVER[/bold red]" if label in e.over_limit else ""
        table.add_row(
            safe(label),
            *values,
            c.effort_units[i],
            number(float(c.effort_limits[i])),
            number(float(e.ratios[i]), 3),
            over,
        )
    return table


def render_torque(console: Console, report: TorqueReport) -> None:
    """Print the torques per configuration, then the per-joint worst case."""
    convention = "tau = J^T w" + (" + g(q)" if report.gravity else "")
    console.print(
        f"[bold]Frame[/bold] {safe(report.frame.name)}; wrench {vector(report.wrench)} exerted "
        f"on the environment, in {report.reference.value}; {convention}"
    )
    for e in report.evaluations:
        console.print(f"\n[bold]Configuration[/bold] {safe(e.label)}: q = {vector(e.q)}")
        console.print(_table(report, e))
    if report.worst is not None:
        from rich.table import Table

        table = Table(title="Worst case over the configurations", header_style="bold")
        for name in ("joint", "max |tau|", "unit", "limit", "ratio", "at"):
            table.add_column(name, justify="left" if name in ("joint", "unit", "at") else "right")
        for w in report.worst:
            table.add_row(
                safe(w.joint),
                number(w.max_abs_torque),
                w.unit,
                number(w.limit),
                number(w.ratio, 3),
                safe(w.label),
            )
        console.print(table)
