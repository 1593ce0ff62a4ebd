"""``jacob torque``: what a wrench at a frame costs each joint, against the effort limits."""

from __future__ import annotations

from typing import Annotated

import typer

from jacobcli.cli import runtime
from jacobcli.cli.options import CommonArgs, shared_options

WRENCH_HELP = (
    "Wrench fx,fy,fz,tx,ty,tz (N, N m) the robot exerts on the environment at the frame, "
    "in --reference; tau = J^T w."
)
GRAVITY_HELP = "Add g(q), the torque holding the pose against gravity: tau = g(q) + J^T w."


@shared_options(frame=True, configuration=True)
def torque_command(
    common: CommonArgs,
    wrench: Annotated[
        str, typer.Option("--wrench", "-w", metavar="FX,FY,FZ,TX,TY,TZ", help=WRENCH_HELP)
    ] = "0,0,0,0,0,0",
    gravity: Annotated[bool, typer.Option("--gravity", help=GRAVITY_HELP)] = False,
    fail_over_limit: Annotated[
        bool,
        typer.Option("--fail-over-limit", help="Exit 1 when a joint exceeds its effort limit."),
    ] = False,
) -> int:
    """Joint torques tau = J^T w (+ g(q)) per joint, with effort-limit ratios."""
    from jacobcli.errors import UsageError
    from jacobcli.numerics.tasks import parse_numbers

    values = parse_numbers(wrench, "--wrench")
    if len(values) != 6:
        raise UsageError("--wrench expects 6 numbers: fx,fy,fz,tx,ty,tz")
    robot, frame, reference, resolved, warnings = runtime.frame_inputs(common)
    # Imported after loading: a refused file costs no Pinocchio import.
    from jacobcli.api.analysis import torque
    from jacobcli.api.robot import Robot
    from jacobcli.output.render_torque import render_torque, torque_json

    report = torque(
        Robot(robot), frame, values, resolved.configurations, gravity=gravity, reference=reference
    )
    if report.missing_inertia:
        warnings.append(
            "links without <inertial> contribute no gravity torque: "
            + ", ".join(report.missing_inertia)
        )
    for e in report.evaluations:
        if e.over_limit:
            warnings.append(f"{e.label}: over the effort limit: {', '.join(e.over_limit)}")
    runtime.warn(common, warnings, file=robot.description.display_name)
    failed = fail_over_limit and report.any_over_limit
    if common.json:
        json_settings = {
            "wrench": values,
            "gravity": gravity,
            "fail_over_limit": fail_over_limit,
            "seed": common.seed,
        }
        result = torque_json(report)
        runtime.emit_frame_json(
            "torque", common, robot, frame, resolved, result, warnings, json_settings
        )
    else:
        console = runtime.stdout_console(common)
        render_torque(console, report)
        if failed:
            console.print("[bold red]FAIL[/bold red]: a joint exceeds its effort limit")
    return 1 if failed else 0


def register(app: typer.Typer) -> None:
    """Add ``torque`` to the app."""
    app.command("torque", help="Joint torques of a wrench (and gravity) against effort limits.")(
        torque_command
    )
