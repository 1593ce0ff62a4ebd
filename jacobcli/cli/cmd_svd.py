"""``jacob svd``: where is the robot singular? Singular values, rank, conditioning, directions."""

from __future__ import annotations

from typing import Annotated

import typer

from jacobcli import bounds
from jacobcli.cli import runtime
from jacobcli.cli.options import (
    CommonArgs,
    LengthScale,
    NearSingular,
    RankTol,
    ShowAll,
    Task,
    bounded,
    shared_options,
)


@shared_options()
def svd_command(
    common: CommonArgs,
    task: Task = None,
    weights: Annotated[
        str | None,
        typer.Option(
            "--weights", metavar="W1,W2,...", help="One positive weight per task row: w1,w2,..."
        ),
    ] = None,
    length_scale: LengthScale = None,
    rank_tol: RankTol = 1e-6,
    rank_atol: Annotated[
        float,
        bounded(bounds.NON_NEGATIVE, "--rank-atol", help="Absolute floor of the rank threshold."),
    ] = 1e-10,
    generic_samples: Annotated[
        int,
        bounded(
            bounds.POSITIVE_SAMPLES,
            "--generic-samples",
            help="Random samples estimating the generic rank.",
        ),
    ] = 32,
    near_singular: NearSingular = 1e-2,
    min_sigma: Annotated[
        float | None,
        bounded(
            bounds.NON_NEGATIVE,
            "--min-sigma",
            help="Gate: exit 1 if sigma_min < S at any configuration.",
        ),
    ] = None,
    show_all: ShowAll = False,
) -> int:
    """Singular values of the task Jacobian, rank against the generic rank, directions."""
    from jacobcli.numerics.tasks import MIXED_UNITS_WARNING, make_task, parse_numbers

    task = task or "all"
    spec = make_task(task, parse_numbers(weights, "--weights") if weights else None, length_scale)
    robot, frame, reference, resolved, warnings = runtime.frame_inputs(common)
    # Imported after loading: a refused file costs no Pinocchio import.
    from jacobcli.commands.svd import svd_report
    from jacobcli.output.render_svd import render_svd, svd_json

    if spec.mixed_units:
        warnings.append(MIXED_UNITS_WARNING)
    runtime.warn(common, warnings, file=robot.description.display_name)
    report = svd_report(
        robot,
        frame,
        reference,
        resolved.configurations,
        spec,
        rank_tol=rank_tol,
        abs_tol=rank_atol,
        near_singular=near_singular,
        generic_samples=generic_samples,
        seed=common.seed,
    )
    failed = min_sigma is not None and any(
        not e.min_singular_value >= min_sigma for e in report.evaluations
    )
    if common.json:
        result = svd_json(report)
        result["gate"] = {"min_sigma": min_sigma, "failed": failed}
        json_settings = {
            "task": list(spec.labels),
            "weights": list(spec.weights),
            "length_scale": length_scale,
            "rank_tol": rank_tol,
            "rank_atol": rank_atol,
            "generic_samples": generic_samples,
            "seed": common.seed,
            "near_singular": near_singular,
            "min_sigma": min_sigma,
        }
        runtime.emit_frame_json(
            "svd", common, robot, frame, resolved, result, warnings, json_settings
        )
    else:
        console = runtime.stdout_console(common)
        render_svd(console, report, show_all=show_all)
        if failed:
            console.print(f"[bold red]FAIL[/bold red]: minimum singular value below {min_sigma}")
    return 1 if failed else 0
