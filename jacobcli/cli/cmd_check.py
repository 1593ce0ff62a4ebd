"""``jacob check``: run every applicable rule on robot files and exit non-zero on findings."""

from __future__ import annotations

from functools import partial
from pathlib import Path
from typing import Annotated

import typer

INPUT = "Input"
RULES = "Rules"
OUTPUT = "Output"
RUN = "Run"
input_option = partial(typer.Option, rich_help_panel=INPUT)
rules_option = partial(typer.Option, rich_help_panel=RULES)
output_option = partial(typer.Option, rich_help_panel=OUTPUT)
run_option = partial(typer.Option, rich_help_panel=RUN)


def check_command(
    files: Annotated[
        list[str] | None,
        typer.Argument(
            metavar="FILES",
            help="URDF/xacro files, directories, globs or - (stdin); default: configured robots.",
            show_default=False,
        ),
    ] = None,
    urdf: Annotated[
        str | None, input_option("--urdf", metavar="FILE", help="A URDF or xacro file.")
    ] = None,
    frame: Annotated[
        list[str],
        typer.Option(
            "--frame",
            "-f",
            metavar="FRAME",
            help="Frame to check (repeatable; default every leaf link).",
        ),
    ] = [],  # noqa: B006 - Typer needs a list default
    xacro: Annotated[
        bool | None,
        input_option("--xacro/--no-xacro", help="Force xacro on or off."),
    ] = None,
    xacro_arg: Annotated[
        list[str],
        input_option("--xacro-arg", metavar="NAME:=VALUE", help="xacro argument name:=value."),
    ] = [],  # noqa: B006
    xacro_env: Annotated[
        list[str],
        input_option(
            "--xacro-env", metavar="NAME", help="Pass environment variable NAME to xacro."
        ),
    ] = [],  # noqa: B006
    package: Annotated[
        list[str],
        input_option("--package", metavar="NAME=DIR", help="Package location NAME=DIR."),
    ] = [],  # noqa: B006
    package_path: Annotated[
        list[str],
        input_option("--package-path", metavar="DIR", help="Directory searched for packages."),
    ] = [],  # noqa: B006
    root_joint: Annotated[
        str | None,
        input_option("--root-joint", help="fixed, free-flyer or planar."),
    ] = None,
    mimic: Annotated[
        bool | None,
        input_option("--mimic/--no-mimic", help="Honour mimic joints."),
    ] = None,
    exclude: Annotated[
        list[str],
        input_option(
            "--exclude",
            metavar="GLOB",
            help="Glob of paths skipped in directories and globs (repeatable).",
        ),
    ] = [],  # noqa: B006
    force_exclude: Annotated[
        bool,
        input_option(
            "--force-exclude", help="Apply exclude to files named explicitly too (pre-commit)."
        ),
    ] = False,
    skip_non_robots: Annotated[
        bool,
        input_option(
            "--skip-non-robots",
            help="Skip named files that are not robots, as sweeps do, instead of J004.",
        ),
    ] = False,
    untrusted: Annotated[
        bool,
        input_option("--untrusted", help="Refuse xacro (also JACOB_UNTRUSTED=1)."),
    ] = False,
    override: Annotated[
        list[str],
        input_option(
            "--override",
            metavar="NAME.FIELD=VALUE",
            help="What-if edit, the file unchanged (repeatable; see jacob inspect --help).",
        ),
    ] = [],  # noqa: B006
    select: Annotated[
        list[str],
        rules_option(
            "--select", metavar="RULES", help="Rules to run: ids, prefixes (J2) or names."
        ),
    ] = [],  # noqa: B006
    ignore: Annotated[
        list[str],
        rules_option("--ignore", metavar="RULES", help="Rules not to run: ids, prefixes or names."),
    ] = [],  # noqa: B006
    severity: Annotated[
        list[str],
        rules_option(
            "--severity", metavar="RULE=LEVEL", help="Override a rule's severity: J112=error."
        ),
    ] = [],  # noqa: B006
    fail_on: Annotated[
        str | None,
        rules_option("--fail-on", help="error (default), warning or info."),
    ] = None,
    exit_zero: Annotated[
        bool, rules_option("--exit-zero", help="Exit 0 even with findings.")
    ] = False,
    samples: Annotated[
        int | None,
        rules_option("--samples", "-n", help="Random configurations per check."),
    ] = None,
    seed: Annotated[int | None, rules_option("--seed", help="Seed of the samples.")] = None,
    output_format: Annotated[
        str | None,
        output_option(
            "--format",
            "-F",
            help="table, concise, json, junit, github, sarif, markdown or gitlab "
            "(default: table on a terminal).",
        ),
    ] = None,
    output_formats: Annotated[
        list[str],
        output_option(
            "--output-format",
            metavar="FORMAT:PATH",
            help="Also write a FORMAT report to PATH (repeatable): sarif:jacob.sarif.",
        ),
    ] = [],  # noqa: B006
    output: Annotated[
        Path | None,
        output_option("--output", "-o", help="Write the report to FILE."),
    ] = None,
    color: Annotated[str, output_option("--color", help="auto, always or never.")] = "auto",
    verbose: Annotated[bool, output_option("--verbose", "-v", help="List every rule run.")] = False,
    quiet: Annotated[bool, output_option("--quiet", "-q", help="Findings only.")] = False,
    jobs: Annotated[
        int | None,
        run_option("--jobs", "-j", help="Files checked in parallel."),
    ] = None,
    file_timeout: Annotated[
        float | None,
        run_option("--file-timeout", help="Seconds per file (default 120)."),
    ] = None,
    file_memory: Annotated[
        str | None,
        run_option("--file-memory", help="Memory per file, e.g. 4G (default)."),
    ] = None,
    config_file: Annotated[
        Path | None,
        run_option("--config-file", help="Use this jacob.toml / pyproject.toml."),
    ] = None,
    no_config: Annotated[
        bool, run_option("--no-config", help="Ignore configuration files.")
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
            xacro_env=tuple(xacro_env),
            packages=tuple(package),
            package_paths=tuple(package_path),
            root_joint=root_joint,
            mimic=mimic,
            untrusted=untrusted,
            overrides=tuple(override),
            select=tuple(select),
            ignore=tuple(ignore),
            severity=tuple(severity),
            fail_on=fail_on,
            exit_zero=exit_zero,
            samples=samples,
            seed=seed,
            output_format=output_format,
            output=output,
            extra_outputs=tuple(output_formats),
            color=color,
            verbose=verbose,
            quiet=quiet,
            jobs=jobs,
            file_timeout=file_timeout,
            file_memory=file_memory,
            config_file=config_file,
            no_config=no_config,
            exclude=tuple(exclude),
            force_exclude=force_exclude,
            skip_non_robots=skip_non_robots,
        )
    )


def register(app: typer.Typer) -> None:
    """Add ``check`` to the app."""
    app.command(
        "check",
        help="Check robot descriptions and their Jacobians (the CI gate): exit 1 on findings.",
        short_help="Check robot descriptions and their Jacobians (the CI gate).",
    )(check_command)
