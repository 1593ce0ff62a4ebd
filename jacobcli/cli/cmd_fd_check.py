"""``jacob fd-check``: compare a frame Jacobian with manifold finite differences."""

from __future__ import annotations

from typing import Annotated

import typer

from jacobcli import bounds
from jacobcli.cli import runtime
from jacobcli.cli.options import Atol, CommonArgs, Rtol, bounded, shared_options

DEFAULT_SAMPLES = 24


@shared_options()
def fd_check_command(
    common: CommonArgs,
    eps: Annotated[
        float | None,
        bounded(
            bounds.STEP,
            "--eps",
            help="Central-difference step (default 1e-5).",
            show_default=False,
        ),
    ] = None,
    eps_sweep: Annotated[
        bool, typer.Option("--eps-sweep", help="Also print the error for steps 1e-1 .. 1e-10.")
    ] = False,
    atol: Atol = None,
    rtol: Rtol = None,
    cross_parser: Annotated[
        bool,
        typer.Option(
            "--cross-parser", help="Also compare with yourdfpy's forward kinematics (slower)."
        ),
    ] = False,
    extra_checks: Annotated[
        bool,
        typer.Option(
            "--extra-checks/--no-extra-checks",
            help="J q̇, reference-frame, dJ/dt and null-space checks (default on).",
        ),
    ] = True,
) -> int:
    """Check a frame Jacobian against finite differences; exit 1 when it is wrong.

    Without --q, --joint or --q-file, 24 seeded random configurations are checked (--samples).
    """
    from jacobcli.numerics.finite_difference import DEFAULT_ATOL, DEFAULT_EPS, DEFAULT_RTOL

    step = DEFAULT_EPS if eps is None else eps
    absolute = DEFAULT_ATOL if atol is None else atol
    relative = DEFAULT_RTOL if rtol is None else rtol
    robot, frame, reference, resolved, warnings = runtime.frame_inputs(
        common, default_samples=DEFAULT_SAMPLES
    )
    # Pinocchio's kinematics only for a file that loaded
    from jacobcli.api.analysis import fd_checker
    from jacobcli.api.robot import Robot
    from jacobcli.output.envelope import make_envelope
    from jacobcli.output.render_fd_check import fd_check_json_stream, render_fd_check

    checker = fd_checker(
        Robot(robot),
        frame,
        reference=reference,
        eps=step,
        atol=absolute,
        rtol=relative,
        seed=resolved.seed,
        cross_parser=cross_parser,
        extra_checks=extra_checks,
    )  # checks --eps, --atol and --rtol
    runtime.warn(common, warnings, file=robot.description.display_name)
    sweep_over = resolved.configurations if eps_sweep else ()
    if common.json:
        runtime.emit_json(
            make_envelope(
                "fd-check",
                result=fd_check_json_stream(
                    checker.records(resolved.configurations),
                    robot.velocity_labels(),
                    lambda: checker.result(sweep_over=sweep_over),
                ),
                robot=robot,
                frame=frame,
                reference=reference,
                configurations=resolved.configurations,
                settings={
                    "eps": step,
                    "atol": absolute,
                    "rtol": relative,
                    "seed": resolved.seed,
                    "samples": len(resolved.configurations),
                    "cross_parser": cross_parser,
                    "extra_checks": extra_checks,
                    "eps_sweep": eps_sweep,
                },
                warnings=warnings,
            )
        )
        passed = checker.result().passed
    else:  # the table needs only the worst cases: each configuration's summary is dropped
        for configuration in resolved.configurations:
            checker.check(configuration)
        result = checker.result(sweep_over=sweep_over)
        render_fd_check(runtime.stdout_console(common), result)
        passed = result.passed
    return 0 if passed else 1
