"""``jacob report``: one self-contained HTML page of a robot's kinematics, for people and CI."""

from __future__ import annotations

from typing import Annotated

import typer

from jacobcli.cli.options import (
    CommonArgs,
    LengthScale,
    NearSingular,
    Output,
    Task,
    shared_options,
)

REPORT = "Report"


@shared_options(output=False)
def report_command(
    common: CommonArgs,
    output: Output = None,
    against: Annotated[
        str | None,
        typer.Option(
            "--against",
            metavar="OLD",
            help="Also show jacob diff OLD FILE: a path or git:REV:path.",
            rich_help_panel=REPORT,
        ),
    ] = None,
    task: Task = None,
    length_scale: LengthScale = None,
    near_singular: NearSingular = 1e-2,
    check: Annotated[
        bool,
        typer.Option(
            "--check/--no-check", help="Include jacob check's findings.", rich_help_panel=REPORT
        ),
    ] = True,
) -> int:
    """Write one offline HTML page: model, tree, stick figure, Jacobian, SVD and FD plots.

    The reference configuration (--q, --joint, --q-file or --config) is evaluated with
    --samples seeded random configurations (default 200). The numbers are those of jacob
    inspect, svd and fd-check with the same options; the findings those of jacob check.
    """
    from jacobcli.cli.html_report_run import ReportArgs, run
    from jacobcli.commands.svd import GENERIC_SAMPLES
    from jacobcli.html_report.collect import SvdSettings
    from jacobcli.numerics.linalg import DEFAULT_ABS_TOL, DEFAULT_RANK_TOL
    from jacobcli.numerics.tasks import make_task

    svd = SvdSettings(
        task=make_task(task or "all", None, length_scale),
        rank_tol=DEFAULT_RANK_TOL,
        rank_atol=DEFAULT_ABS_TOL,
        near_singular=near_singular,
        generic_samples=GENERIC_SAMPLES,
    )
    page = "report.html" if output is None else str(output)
    return run(common, ReportArgs(output=page, against=against, svd=svd, check=check))
