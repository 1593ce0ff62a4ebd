"""Rich and JSON rendering of ``jacob torque``."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from jacobcli.commands.torque import TorqueEvaluation, TorqueReport
from jacobcli.commands.torque_capacity import CapacityReport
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
                "from_payload": e.from_payload[i] if e.from_payload is not None else None,
                "total": e.total[i],
                "effort_limit": c.effort_limits[i],
                "ratio": e.ratios[i],
                "over_limit": label in e.over_limit,
            }
        )
    return {
        "label": e.label,
        "q": e.q,
        "joints": joints,
        "over_limit": list(e.over_limit),
        "payload_wrench": e.payload_wrench,
    }


def _convention(report: TorqueReport) -> str:
    return (
        "tau = J^T w"
        + (" + g(q)" if report.gravity else "")
        + (" + J^T w_payload" if report.payload is not None else "")
    )


def capacity_json(capacity: CapacityReport) -> dict[str, Any]:
    """The ``capacity`` block: kg at the worst configuration, per configuration and per joint."""
    return {
        "capacity_kg": capacity.capacity,
        "unbounded": not capacity.capacity < float("inf"),
        "limiting_joint": capacity.limiting_joint,
        "at": capacity.label,
        "payload_com": capacity.com,
        "gravity": capacity.gravity_norm,
        "per_configuration": capacity.per_configuration,
        "per_joint": capacity.per_joint,
        "requested_kg": capacity.requested,
        "remedies": capacity.remedies,
    }


def torque_json(report: TorqueReport, capacity: CapacityReport | None = None) -> dict[str, Any]:
    """The ``result`` block: wrench, convention, one evaluation per configuration, worst case.

    With a payload, its mass and centre (``payload``) and, per evaluation, the wrench holding
    it (``payload_wrench``, in ``expressed_in``); with ``--capacity``, a ``capacity`` block.
    """
    payload = report.payload
    return {
        "wrench": report.wrench,
        "expressed_in": report.reference.value,
        "convention": "wrench exerted by the robot on the environment; " + _convention(report),
        "gravity": report.gravity,
        "payload": {"mass": payload.mass, "com": payload.com} if payload is not None else None,
        "missing_inertia": list(report.missing_inertia),
        "any_over_limit": report.any_over_limit,
        "evaluations": JsonStream(_evaluation_json(report, e) for e in report.evaluations),
        "worst": report.worst,
        "capacity": capacity_json(capacity) if capacity is not None else None,
    }


def _table(report: TorqueReport, e: TorqueEvaluation) -> Table:
    from rich.table import Table

    c = report.columns
    table = Table(title=f"Joint torques at {safe(e.label)}", header_style="bold")
    headers = ["joint", "J^T w"] + (["g(q)"] if e.gravity is not None else [])
    headers += ["payload"] if e.from_payload is not None else []
    headers += ["total"] if len(headers) > 2 else []
    for name in [*headers, "unit", "limit", "ratio", ""]:
        table.add_column(name, justify="left" if name in ("joint", "unit", "") else "right")
    for i, label in enumerate(c.labels):
        values = [number(float(e.from_wrench[i]))]
        for part in (e.gravity, e.from_payload):
            if part is not None:
                values.append(number(float(part[i])))
        if len(headers) > 2:
            values.append(number(float(e.total[i])))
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


def render_torque(
    console: Console, report: TorqueReport, capacity: CapacityReport | None = None
) -> None:
    """Print the torques per configuration, then the per-joint worst case, then the capacity.

    With ``--capacity`` over many configurations the per-configuration tables are left out
    (the JSON has them): the worst case and the capacity say what matters.
    """
    console.print(
        f"[bold]Frame[/bold] {safe(report.frame.name)}; wrench {vector(report.wrench)} exerted "
        f"on the environment, in {report.reference.value}; {_convention(report)}"
    )
    if report.payload is not None:
        console.print(
            f"[bold]Payload[/bold] {number(report.payload.mass)} kg, centre of mass "
            f"{vector(report.payload.com)} m in the frame"
        )
    show_each = capacity is None or len(report.evaluations) == 1
    for e in report.evaluations if show_each else ():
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
    if capacity is not None:
        render_capacity(console, capacity)


def _capacity_text(value: float) -> str:
    return "unbounded" if not value < float("inf") else f"{number(value, 4)} kg"


def render_capacity(console: Console, capacity: CapacityReport) -> None:
    """The capacity, the per-joint bounds and the remedies for the requested payload."""
    from rich.table import Table

    table = Table(title="Payload capacity per joint (worst configuration)", header_style="bold")
    for name in ("joint", "capacity", "limit", "unit", "moment arm (m)", "at"):
        table.add_column(name, justify="left" if name in ("joint", "unit", "at") else "right")
    for j in sorted(capacity.per_joint, key=lambda j: j.capacity):
        if not j.capacity < float("inf"):
            continue
        table.add_row(
            safe(j.joint),
            _capacity_text(j.capacity),
            number(j.limit),
            j.unit,
            number(j.moment_arm, 4),
            safe(j.label),
        )
    console.print(table)
    configurations = len(capacity.per_configuration)
    if capacity.limiting_joint is None:
        console.print(
            f"[bold]Payload capacity[/bold]: unbounded over {configurations} configuration(s) "
            "(no joint with an effort limit carries the payload)"
        )
    else:
        console.print(
            f"[bold]Payload capacity[/bold]: {_capacity_text(capacity.capacity)} "
            f"over {configurations} configuration(s), limited by "
            f"{safe(capacity.limiting_joint)} at {safe(capacity.label or '')}"
        )
    if capacity.requested is None:
        return
    if not capacity.remedies:
        console.print(f"Every joint holds the requested {number(capacity.requested)} kg.")
        return
    console.print(f"To hold the requested {number(capacity.requested)} kg:")
    for r in capacity.remedies:
        line = (
            f"  {safe(r.joint)}: effort >= {number(r.required_effort, 5)} {r.unit} "
            f"(limit {number(r.limit)}, worst at {safe(r.label)})"
        )
        if r.fitting_moment_arm is not None and r.moment_arm is not None:
            arm = (
                f"moment arm <= {number(r.fitting_moment_arm, 4)} m"
                if r.fitting_moment_arm > 0
                else "no moment arm fits (the joint cannot hold the robot itself there)"
            )
            line += f", or {arm} (now {number(r.moment_arm, 4)} m)"
        console.print(line)
