"""``jacob check``: run every applicable rule on robot files and exit non-zero on findings."""

from __future__ import annotations

from functools import partial
from pathlib import Path
from typing import Annotated, Literal

import typer

from jacobcli import bounds
from jacobcli.cli import options
from jacobcli.cli.options import bounded
from jacobcli.output.reporters import FORMATS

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
    urdf: options.Urdf = None,
    frame: options.Frames = [],  # noqa: B006 - Typer needs a list default
    xacro: options.Xacro = None,
    xacro_arg: options.XacroArg = [],  # noqa: B006
    xacro_env: options.XacroEnv = [],  # noqa: B006
    package: options.Package = [],  # noqa: B006
    package_path: options.PackagePath = [],  # noqa: B006
    root_joint: options.RootJointOption = None,
    mimic: options.Mimic = None,
    untrusted: options.Untrusted = False,
    override: options.Override = [],  # noqa: B006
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
    extend_select: Annotated[
        list[str],
        rules_option(
            "--extend-select",
            metavar="RULES",
            help="Rules added to the configured selection (when one is configured).",
        ),
    ] = [],  # noqa: B006
    extend_ignore: Annotated[
        list[str],
        rules_option(
            "--extend-ignore", metavar="RULES", help="Rules added to the configured ignores."
        ),
    ] = [],  # noqa: B006
    baseline: Annotated[
        Path | None,
        rules_option(
            "--baseline",
            metavar="FILE",
            help="Accept the findings FILE lists (written by --write-baseline); new ones fail.",
            show_default=False,
        ),
    ] = None,
    write_baseline: Annotated[
        Path | None,
        rules_option(
            "--write-baseline",
            metavar="FILE",
            help="Write the current findings to FILE as a baseline (then they are accepted).",
            show_default=False,
        ),
    ] = None,
    severity: Annotated[
        list[str],
        rules_option(
            "--severity", metavar="RULE=LEVEL", help="Override a rule's severity: J112=error."
        ),
    ] = [],  # noqa: B006
    fail_on: Annotated[
        Literal["error", "warning", "info"] | None,
        rules_option(
            "--fail-on", help="Lowest severity that fails (default: error).", show_default=False
        ),
    ] = None,
    exit_zero: Annotated[
        bool, rules_option("--exit-zero", help="Exit 0 even with findings.")
    ] = False,
    samples: options.Samples = None,
    seed: options.Seed = None,
    output_format: options.format_option(FORMATS, None) = None,  # type: ignore[valid-type]
    json_flag: options.JsonFlag = False,
    output_formats: Annotated[
        list[str],
        output_option(
            "--output-format",
            metavar="FORMAT:PATH",
            help="Also write a FORMAT report to PATH (repeatable): sarif:jacob.sarif.",
        ),
    ] = [],  # noqa: B006
    output: options.Output = None,
    color: options.ColorOption = "auto",
    verbose: Annotated[bool, output_option("--verbose", "-v", help="List every rule run.")] = False,
    quiet: Annotated[bool, output_option("--quiet", "-q", help="Findings only.")] = False,
    statistics: Annotated[
        bool,
        output_option("--statistics", help="Counts per rule instead of the findings."),
    ] = False,
    jobs: Annotated[
        int | None,
        bounded(
            bounds.JOBS,
            "--jobs",
            help="Files checked in parallel (default 1).",
            rich_help_panel=RUN,
            show_default=False,
        ),
    ] = None,
    file_timeout: Annotated[
        float | None,
        bounded(
            bounds.SECONDS,
            "--file-timeout",
            help="Seconds per file (default 120).",
            rich_help_panel=RUN,
            show_default=False,
        ),
    ] = None,
    file_memory: Annotated[
        str | None,
        run_option(
            "--file-memory",
            metavar="SIZE",
            help="Memory per file, e.g. 4G (default; at most 16T).",
        ),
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
            extend_select=tuple(extend_select),
            extend_ignore=tuple(extend_ignore),
            baseline=baseline,
            write_baseline=write_baseline,
            statistics=statistics,
            severity=tuple(severity),
            fail_on=fail_on,
            exit_zero=exit_zero,
            samples=samples,
            seed=seed,
            output_format="json" if json_flag else output_format,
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
