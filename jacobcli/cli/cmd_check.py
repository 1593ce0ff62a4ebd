"""``jacob check``: run every applicable rule on robot files and exit non-zero on findings."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

INPUT = "Input"
RULES = "Rules"
OUTPUT = "Output"
RUN = "Run"


def check_command(
    files: Annotated[
        list[str] | None,
        typer.Argument(
            help="URDF/xacro files, directories or globs (default: the robots in the config).",
            show_default=False,
        ),
    ] = None,
    urdf: Annotated[
        str | None, typer.Option("--urdf", help="A URDF or xacro file.", rich_help_panel=INPUT)
    ] = None,
    frame: Annotated[
        list[str],
        typer.Option("--frame", "-f", help="Frame to check (repeatable; default every leaf link)."),
    ] = [],  # noqa: B006 - Typer needs a list default
    xacro: Annotated[
        bool | None,
        typer.Option("--xacro/--no-xacro", help="Force xacro on or off.", rich_help_panel=INPUT),
    ] = None,
    xacro_arg: Annotated[
        list[str],
        typer.Option("--xacro-arg", help="xacro argument name:=value.", rich_help_panel=INPUT),
    ] = [],  # noqa: B006
    package: Annotated[
        list[str],
        typer.Option("--package", help="Package location NAME=DIR.", rich_help_panel=INPUT),
    ] = [],  # noqa: B006
    package_path: Annotated[
        list[str],
        typer.Option(
            "--package-path", help="Directory searched for packages.", rich_help_panel=INPUT
        ),
    ] = [],  # noqa: B006
    root_joint: Annotated[
        str | None,
        typer.Option("--root-joint", help="fixed, free-flyer or planar.", rich_help_panel=INPUT),
    ] = None,
    mimic: Annotated[
        bool | None,
        typer.Option("--mimic/--no-mimic", help="Honour mimic joints.", rich_help_panel=INPUT),
    ] = None,
    exclude: Annotated[
        list[str],
        typer.Option(
            "--exclude",
            help="Glob of paths skipped in directories and globs (repeatable).",
            rich_help_panel=INPUT,
        ),
    ] = [],  # noqa: B006
    untrusted: Annotated[
        bool,
        typer.Option(
            "--untrusted", help="Refuse xacro (also JACOB_UNTRUSTED=1).", rich_help_panel=INPUT
        ),
    ] = False,
    select: Annotated[
        list[str],
        typer.Option(
            "--select", help="Rules to run: ids, prefixes (J2) or names.", rich_help_panel=RULES
        ),
    ] = [],  # noqa: B006
    ignore: Annotated[
        list[str],
        typer.Option(
            "--ignore", help="Rules not to run: ids, prefixes or names.", rich_help_panel=RULES
        ),
    ] = [],  # noqa: B006
    severity: Annotated[
        list[str],
        typer.Option(
            "--severity", help="Override a rule's severity: J112=error.", rich_help_panel=RULES
        ),
    ] = [],  # noqa: B006
    fail_on: Annotated[
        str | None,
        typer.Option("--fail-on", help="error (default), warning or info.", rich_help_panel=RULES),
    ] = None,
    exit_zero: Annotated[
        bool, typer.Option("--exit-zero", help="Exit 0 even with findings.", rich_help_panel=RULES)
    ] = False,
    samples: Annotated[
        int | None,
        typer.Option(
            "--samples", "-n", help="Random configurations per check.", rich_help_panel=RULES
        ),
    ] = None,
    seed: Annotated[
        int | None, typer.Option("--seed", help="Seed of the samples.", rich_help_panel=RULES)
    ] = None,
    output_format: Annotated[
        str | None,
        typer.Option(
            "--format",
            "-F",
            help="table, concise, json, junit, github or sarif (default: table on a terminal).",
            rich_help_panel=OUTPUT,
        ),
    ] = None,
    output: Annotated[
        Path | None,
        typer.Option("--output", "-o", help="Write the report to FILE.", rich_help_panel=OUTPUT),
    ] = None,
    color: Annotated[
        str, typer.Option("--color", help="auto, always or never.", rich_help_panel=OUTPUT)
    ] = "auto",
    verbose: Annotated[
        bool, typer.Option("--verbose", "-v", help="List every rule run.", rich_help_panel=OUTPUT)
    ] = False,
    quiet: Annotated[
        bool, typer.Option("--quiet", "-q", help="Findings only.", rich_help_panel=OUTPUT)
    ] = False,
    jobs: Annotated[
        int | None,
        typer.Option("--jobs", "-j", help="Files checked in parallel.", rich_help_panel=RUN),
    ] = None,
    file_timeout: Annotated[
        float | None,
        typer.Option("--file-timeout", help="Seconds per file (default 120).", rich_help_panel=RUN),
    ] = None,
    file_memory: Annotated[
        str | None,
        typer.Option(
            "--file-memory", help="Memory per file, e.g. 4G (default).", rich_help_panel=RUN
        ),
    ] = None,
    config_file: Annotated[
        Path | None,
        typer.Option(
            "--config-file", help="Use this jacob.toml / pyproject.toml.", rich_help_panel=RUN
        ),
    ] = None,
    no_config: Annotated[
        bool, typer.Option("--no-config", help="Ignore configuration files.", rich_help_panel=RUN)
    ] = False,
) -> int:
    """Check robot descriptions and their Jacobians; exit 1 on findings at or above --fail-on."""
    import os

    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # jacob owns the process: no BLAS pools
    from jacobcli.cli import check_run

    return check_run.run(
        check_run.CheckArgs(
            inputs=tuple(files or ()) + ((urdf,) if urdf else ()),
            frames=tuple(frame),
            xacro=xacro,
            xacro_args=tuple(xacro_arg),
            packages=tuple(package),
            package_paths=tuple(package_path),
            root_joint=root_joint,
            mimic=mimic,
            untrusted=untrusted,
            select=tuple(select),
            ignore=tuple(ignore),
            severity=tuple(severity),
            fail_on=fail_on,
            exit_zero=exit_zero,
            samples=samples,
            seed=seed,
            output_format=output_format,
            output=output,
            color=color,
            verbose=verbose,
            quiet=quiet,
            jobs=jobs,
            file_timeout=file_timeout,
            file_memory=file_memory,
            config_file=config_file,
            no_config=no_config,
            exclude=tuple(exclude),
        )
    )


def register(app: typer.Typer) -> None:
    """Add ``check`` to the app."""
    app.command(
        "check",
        help="Check robot descriptions and their Jacobians (the CI gate): exit 1 on findings.",
    )(check_command)
