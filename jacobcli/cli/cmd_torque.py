"""``jacob torque``: what a wrench at a frame costs each joint, against the effort limits."""

from __future__ import annotations

from typing import Annotated, Any

import typer

from jacobcli import bounds
from jacobcli.cli import runtime
from jacobcli.cli.options import CommonArgs, bounded, shared_options

WRENCH_HELP = (
    "Wrench fx,fy,fz,tx,ty,tz (N, N m) the robot exerts on the environment at the frame, "
    "in --reference; tau = J^T w."
)
GRAVITY_HELP = "Add g(q), the torque holding the pose against gravity: tau = g(q) + J^T w."
PAYLOAD_HELP = (
    "Payload mass (kg) held at the frame: adds its weight to g(q) (implies --gravity); "
    "with --capacity, the payload the remedies are solved for."
)
PAYLOAD_COM_HELP = "The payload's centre of mass in the frame (m); default: the frame origin."
CAPACITY_HELP = (
    "The largest payload every joint can hold at the worst configuration (and at each one), "
    "with the limiting joint; default 200 seeded samples plus neutral when no configuration "
    "is given (implies --gravity)."
)
CAPACITY_SAMPLES = 200


@shared_options(frame=True, configuration=True)
def torque_command(
    common: CommonArgs,
    wrench: Annotated[
        str, typer.Option("--wrench", "-w", metavar="FX,FY,FZ,TX,TY,TZ", help=WRENCH_HELP)
    ] = "0,0,0,0,0,0",
    gravity: Annotated[bool, typer.Option("--gravity", help=GRAVITY_HELP)] = False,
    payload: Annotated[
        float | None, bounded(bounds.NON_NEGATIVE, "--payload", metavar="KG", help=PAYLOAD_HELP)
    ] = None,
    payload_com: Annotated[
        str | None, typer.Option("--payload-com", metavar="X,Y,Z", help=PAYLOAD_COM_HELP)
    ] = None,
    capacity: Annotated[bool, typer.Option("--capacity", help=CAPACITY_HELP)] = False,
    fail_over_limit: Annotated[
        bool,
        typer.Option("--fail-over-limit", help="Exit 1 when a joint exceeds its effort limit."),
    ] = False,
) -> int:
    """Joint torques tau = J^T w (+ g(q), + a payload) per joint, with effort-limit ratios."""
    from jacobcli.errors import UsageError
    from jacobcli.numerics.tasks import parse_numbers

    values = parse_numbers(wrench, "--wrench")
    if len(values) != 6:
        raise UsageError("--wrench expects 6 numbers: fx,fy,fz,tx,ty,tz")
    com = _payload_com(payload_com, payload, capacity)
    gravity = gravity or payload is not None or capacity
    robot, frame, reference, resolved, warnings = runtime.frame_inputs(
        common, default_samples=CAPACITY_SAMPLES if capacity else 0
    )
    # Imported after loading: a refused file costs no Pinocchio import.
    from jacobcli.api.analysis import torque
    from jacobcli.api.robot import Robot
    from jacobcli.output.render_torque import render_torque, torque_json

    report = torque(
        Robot(robot),
        frame,
        values,
        resolved.configurations,
        gravity=gravity,
        reference=reference,
        payload=payload,
        payload_com=com,
    )
    limits = None
    if capacity:
        from jacobcli.commands.torque_capacity import capacity_report

        limits = capacity_report(
            robot,
            frame,
            resolved.configurations,
            com,
            requested=payload,
            extra_torques=[e.from_wrench for e in report.evaluations] if any(values) else None,
        )
    if report.missing_inertia:
        warnings.append(
            "links without <inertial> contribute no gravity torque: "
            + ", ".join(report.missing_inertia)
        )
    warnings.extend(_over_limit_warnings(report.evaluations, summarise=capacity))
    runtime.warn(common, warnings, file=robot.description.display_name)
    failed = fail_over_limit and report.any_over_limit
    if common.json:
        json_settings = {
            "wrench": values,
            "gravity": gravity,
            "payload": payload,
            "payload_com": com,
            "capacity": capacity,
            "fail_over_limit": fail_over_limit,
            "seed": common.seed,
        }
        result = torque_json(report, limits)
        runtime.emit_frame_json(
            "torque", common, robot, frame, resolved, result, warnings, json_settings
        )
    else:
        console = runtime.stdout_console(common)
        render_torque(console, report, limits)
        if failed:
            console.print("[bold red]FAIL[/bold red]: a joint exceeds its effort limit")
    return 1 if failed else 0


def _payload_com(text: str | None, payload: float | None, capacity: bool) -> list[float]:
    """``--payload-com`` as three numbers (only meaningful with a payload or --capacity)."""
    from jacobcli.errors import UsageError
    from jacobcli.numerics.tasks import parse_numbers

    if text is None:
        return [0.0, 0.0, 0.0]
    if payload is None and not capacity:
        raise UsageError("--payload-com needs --payload or --capacity")
    com = parse_numbers(text, "--payload-com")
    if len(com) != 3:
        raise UsageError(f"--payload-com expects 3 numbers x,y,z in the frame, got {len(com)}")
    return com


def _over_limit_warnings(evaluations: Any, *, summarise: bool) -> list[str]:
    """One warning per configuration over an effort limit, or one line for them all."""
    over = [e for e in evaluations if e.over_limit]
    if not summarise:
        return [f"{e.label}: over the effort limit: {', '.join(e.over_limit)}" for e in over]
    if not over:
        return []
    joints = sorted({j for e in over for j in e.over_limit})
    return [
        f"over the effort limit at {len(over)} of {len(evaluations)} configurations "
        f"(first {over[0].label}): {', '.join(joints)}"
    ]
