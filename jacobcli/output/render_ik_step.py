"""Rich and JSON rendering of ``jacob ik-step``."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from jacobcli.commands.ik_step import IkRun, IkStep
from jacobcli.commands.joint_columns import JointColumns
from jacobcli.kinematics.reference import ROW_LABELS, Reference
from jacobcli.kinematics.robot import FrameRef
from jacobcli.numerics.tasks import TaskSpec
from jacobcli.output.jsonable import JsonStream
from jacobcli.output.tables import key_value_table, number, vector
from jacobcli.output.text import safe

if TYPE_CHECKING:
    from rich.console import Console
    from rich.table import Table


def comma_list(values: Any) -> str:
    """A configuration as ``v1,v2,...`` with full precision, ready for ``--q``."""
    return ",".join(repr(float(v)) for v in values)


def _step_json(step: IkStep, task: TaskSpec, columns: JointColumns) -> dict[str, Any]:
    return {
        "qdot": [
            {"joint": label, "value": value, "unit": unit}
            for label, value, unit in zip(
                columns.labels, step.qdot, columns.velocity_units, strict=True
            )
        ],
        "q_next": step.q_next,
        "q_next_text": comma_list(step.q_next),
        "task_rows": list(task.labels),
        "desired_twist": step.desired,
        "achieved_twist": step.achieved,
        "tracking_error": step.tracking_error,
        "tracking_error_norm": step.tracking_error_norm,
        "pose_error": (
            dict(zip(ROW_LABELS, step.pose_error.tolist(), strict=True))
            if step.pose_error is not None
            else None
        ),
        "error_norm": step.error_norm,
        "damping": step.damping,
        "sigma_min": step.sigma_min,
        "singular_values": step.singular_values,
        "gains_damped": step.gains,
        "gains_pinv": step.pinv_gains,
        "nullspace": step.nullspace,
        "velocity_exceeded": list(step.velocity_exceeded),
        "velocity_scale": step.velocity_scale,
    }


def _run_json(run: IkRun, task: TaskSpec, columns: JointColumns) -> dict[str, Any]:
    return {
        "label": run.label,
        "q": run.q,
        "step": _step_json(run.step, task, columns),
        "target": (
            {"translation": run.target_translation, "rotation": run.target_rotation}
            if run.target_translation is not None
            else None
        ),
        "trace": list(run.trace),
        "iterations": run.iterations,
        "converged": run.converged,
        "q_final": run.q_final,
        "q_final_text": comma_list(run.q_final),
        "outside_limits": list(run.outside_limits),
    }


def ik_json(
    runs: Sequence[IkRun], task: TaskSpec, columns: JointColumns, reference: Reference
) -> dict[str, Any]:
    """The ``result`` block: the frame the twists are in, one run per configuration."""
    return {
        "expressed_in": reference.value,
        "runs": JsonStream(_run_json(run, task, columns) for run in runs),
    }


def _joint_table(step: IkStep, columns: JointColumns) -> Table:
    from rich.table import Table

    table = Table(title="Joint velocities", header_style="bold")
    for name in ("joint", "qdot", "unit", "limit", "over limit"):
        table.add_column(name, justify="left" if name in ("joint", "unit") else "right")
    for i, label in enumerate(columns.labels):
        over = "yes" if label in step.velocity_exceeded else ""
        table.add_row(
            safe(label),
            number(float(step.qdot[i])),
            columns.velocity_units[i],
            number(float(columns.velocity_limits[i])),
            over,
        )
    return table


def _twist_table(step: IkStep, task: TaskSpec) -> Table:
    from rich.table import Table

    table = Table(title="Task twist", header_style="bold")
    for name in ("row", "desired", "achieved J qdot", "error"):
        table.add_column(name, justify="left" if name == "row" else "right")
    for i, label in enumerate(task.labels):
        table.add_row(
            label,
            number(float(step.desired[i])),
            number(float(step.achieved[i])),
            number(float(step.tracking_error[i])),
        )
    return table


def _gains_table(step: IkStep) -> Table:
    from rich.table import Table

    table = Table(title="Per-direction gains", header_style="bold")
    for name in ("direction", "sigma", "DLS sigma/(sigma^2+lambda^2)", "pinv 1/sigma"):
        table.add_column(name, justify="right")
    for i, sigma in enumerate(step.singular_values):
        table.add_row(
            f"s{i + 1}",
            number(float(sigma)),
            number(float(step.gains[i])),
            number(float(step.pinv_gains[i])),
        )
    return table


def render_ik(
    console: Console,
    runs: Sequence[IkRun],
    task: TaskSpec,
    columns: JointColumns,
    reference: Reference,
    frame: FrameRef,
) -> None:
    """Print each configuration's step, its gains and (for loops) the convergence trace."""
    console.print(
        f"[bold]Frame[/bold] {safe(frame.name)}; twists, errors and the Jacobian in "
        f"{reference.value}; task {', '.join(task.labels)}"
    )
    for run in runs:
        step = run.step
        console.print(f"\n[bold]Configuration[/bold] {safe(run.label)}: q = {vector(run.q)}")
        pairs = [
            ("damping lambda", number(step.damping)),
            ("sigma_min", number(step.sigma_min)),
            ("tracking error norm", number(step.tracking_error_norm)),
            ("velocity scale", number(step.velocity_scale)),
        ]
        if step.error_norm is not None:
            pairs.insert(0, ("pose error norm", number(step.error_norm)))
        if step.nullspace is not None:
            pairs.append(("null-space leakage (damped)", number(step.nullspace.leakage)))
            pairs.append(("null-space leakage (exact)", number(step.nullspace.exact_leakage)))
        console.print(key_value_table(pairs))
        console.print(_joint_table(step, columns))
        console.print(_twist_table(step, task))
        console.print(_gains_table(step))
        if run.converged is not None:
            verdict = "converged" if run.converged else "[bold red]not converged[/bold red]"
            trace = ", ".join(number(v, 3) for v in run.trace)
            console.print(f"{verdict} after {run.iterations} iteration(s); error: {trace}")
        console.print(f"q_next: {comma_list(run.q_final)}")
