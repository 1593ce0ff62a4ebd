"""The body of ``jacob check``: settings per file, targets, the batch run and the report.

Imported by :mod:`jacobcli.cli.cmd_check` inside the command, never at ``jacob --help`` time.
"""

from __future__ import annotations

import glob
import os
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import NamedTuple, TextIO

from jacobcli import bounds
from jacobcli.checks.batch import DEFAULT_FILE_MEMORY, DEFAULT_FILE_TIMEOUT, Budget, check_files
from jacobcli.checks.discovery import NearestExclusions, discover, expand_glob, fixed_prefix
from jacobcli.checks.engine import CheckPlan, FileRequest, internal_error_rule, rules_not_run_rule
from jacobcli.checks.model import Rule
from jacobcli.checks.registry import all_rules
from jacobcli.checks.report import CheckReport
from jacobcli.checks.selection import RuleSelection, compiled_globs
from jacobcli.checks.settings import (
    RobotEntry,
    Settings,
    environment_settings,
    parse_severity,
    parse_size,
    split_list,
)
from jacobcli.checks.settings_lookup import ConfigLookup
from jacobcli.checks.untrusted import (
    ConfigBoundary,
    input_trees,
    refuse_robots_outside,
    trees_holding,
)
from jacobcli.cli import adopt_run, collector, extra_outputs
from jacobcli.errors import UsageError
from jacobcli.loading.limits import DEFAULT_LIMITS
from jacobcli.loading.loader import LoadOptions, parse_xacro_args
from jacobcli.loading.overrides import parse_overrides
from jacobcli.output.reporters import FORMATS, MACHINE_FORMATS, ReportStyle, reporter, summary_line
from jacobcli.output.text import one_line


class CheckArgs(NamedTuple):
    """``jacob check``'s command line as parsed (None: not given)."""

    inputs: tuple[str, ...] = ()
    frames: tuple[str, ...] = ()
    xacro: bool | None = None
    xacro_args: tuple[str, ...] = ()
    xacro_env: tuple[str, ...] = ()
    packages: tuple[str, ...] = ()
    package_paths: tuple[str, ...] = ()
    root_joint: str | None = None
    mimic: bool | None = None
    untrusted: bool = False
    overrides: tuple[str, ...] = ()
    select: tuple[str, ...] = ()
    ignore: tuple[str, ...] = ()
    extend_select: tuple[str, ...] = ()
    extend_ignore: tuple[str, ...] = ()
    severity: tuple[str, ...] = ()
    fail_on: str | None = None
    exit_zero: bool = False
    samples: int | None = None
    seed: int | None = None
    output_format: str | None = None
    output: Path | None = None
    extra_outputs: tuple[str, ...] = ()
    color: str = "auto"
    verbose: bool = False
    quiet: bool = False
    jobs: int | None = None
    file_timeout: float | None = None
    file_memory: str | None = None
    config_file: Path | None = None
    no_config: bool = False
    exclude: tuple[str, ...] = ()
    force_exclude: bool = False
    skip_non_robots: bool = False
    baseline: Path | None = None
    write_baseline: Path | None = None
    statistics: bool = False


def command_line_settings(args: CheckArgs) -> Settings:
    """The settings layer given on the command line."""
    overrides = {}
    for item in args.severity:
        key, found, level = item.partition("=")
        if not found:
            raise UsageError(f"--severity expects RULE=LEVEL, got '{item}'")
        try:
            overrides[key.strip()] = parse_severity(level)
        except ValueError as error:
            raise UsageError(f"--severity {item}: {error}") from None
    try:
        fail_on = parse_severity(args.fail_on) if args.fail_on else None
    except ValueError as error:
        raise UsageError(f"--fail-on: {error}") from None
    try:
        memory = parse_size(args.file_memory) if args.file_memory else None
    except ValueError as error:
        raise UsageError(f"--file-memory: {error}") from None
    for value, bound, option in (  # checked by the CLI already; the Python API comes here too
        (args.jobs, bounds.JOBS, "--jobs"),
        (args.file_timeout, bounds.SECONDS, "--file-timeout"),
        (args.samples, bounds.SAMPLES, "--samples"),
        (args.seed, bounds.SEED, "--seed"),
    ):
        if value is not None:
            bound.check(value, option)
    return Settings(
        select=split_list(args.select) or None,
        ignore=split_list(args.ignore) or None,
        extend_select=split_list(args.extend_select) or None,
        extend_ignore=split_list(args.extend_ignore) or None,
        severity=overrides or None,
        fail_on=fail_on,
        samples=args.samples,
        seed=args.seed,
        jobs=args.jobs,
        file_timeout=args.file_timeout,
        file_memory=memory,
        output_format=args.output_format,
        exclude=args.exclude or None,
    )


def is_untrusted(args: CheckArgs) -> bool:
    """``--untrusted`` or ``JACOB_UNTRUSTED=1``."""
    return args.untrusted or os.environ.get("JACOB_UNTRUSTED", "") not in ("", "0")


def config_lookup(args: CheckArgs, rules: Sequence[Rule]) -> ConfigLookup:
    """The per-file settings of this run: command line > environment > nearest configuration.

    With ``--untrusted`` the lookup stays inside the inputs' trees (:mod:`.untrusted`).
    """
    if args.config_file is not None and not args.config_file.is_file():
        raise UsageError(f"--config-file {args.config_file}: no such file")
    boundary = ConfigBoundary(input_trees(args.inputs)) if is_untrusted(args) else None
    return ConfigLookup(
        command_line_settings(args),
        environment_settings(os.environ),
        rules,
        config_file=args.config_file,
        no_config=args.no_config,
        boundary=boundary,
    )


class Targets(NamedTuple):
    """The files to check, those a sweep found (not named), and notes about the inputs."""

    files: list[str]
    swept: frozenset[str]
    notes: list[str]


def targets(args: CheckArgs, settings: Settings, configs: ConfigLookup) -> Targets:
    """The files to check (from the command line, else the configured robots)."""
    exclusions = NearestExclusions(configs.exclude_patterns)
    if args.inputs:
        found = discover(args.inputs, exclusions, force_exclude=args.force_exclude)
        return Targets(list(found.files), found.swept, list(found.notes))
    if not settings.robots:
        raise UsageError(
            "nothing to check: pass URDF/xacro files or directories, or list robots in "
            "[tool.jacob] (pyproject.toml) or jacob.toml"
        )
    files: list[str] = []
    swept: set[str] = set()
    notes: list[str] = []
    if is_untrusted(args):
        refuse_robots_outside(settings.robots, input_trees(()), settings.source)
    for entry in settings.robots:
        pattern = glob.has_magic(entry.path)
        matches = (
            [
                match
                for match in expand_glob(entry.path)
                if not exclusions.below(fixed_prefix(entry.path), match)
            ]
            if pattern
            else [entry.path]
        )
        if not matches:
            notes.append(f"{_shown(entry.path)}: the configured pattern matched no files")
        for match in matches:
            shown = _shown(match)
            if shown not in files:
                files.append(shown)
                if pattern:
                    swept.add(shown)
    return Targets(files, frozenset(swept), notes)


def _shown(path: str) -> str:
    """``path`` relative to the working directory when it is inside it."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return path


def selection_of(settings: Settings) -> RuleSelection:
    """The rule selection of one file's settings (per-file ignores relative to its config).

    Its per-file-ignore globs are prepared here, before the files are checked in forked
    children (which inherit them): once per configuration, not once per file.
    """
    compiled_globs(settings.per_file_ignores or ())
    select = settings.select or ()
    return RuleSelection(
        select=(*select, *(settings.extend_select or ())) if select else (),
        ignore=(*(settings.ignore or ()), *(settings.extend_ignore or ())),
        severity=settings.severity or {},
        per_file_ignores=settings.per_file_ignores or (),
        root=str(Path(settings.source).parent) if settings.source else None,
    )


def file_request(
    args: CheckArgs,
    settings: Settings,
    location: str,
    *,
    named: bool = True,
    stdin: bytes | None = None,
    run_robots: Sequence[RobotEntry] = (),
) -> FileRequest:
    """How to load and check one file: command line over its configured robot entry."""
    entry = _entry_for((*settings.robots, *run_robots), location) or RobotEntry(path=location)
    untrusted = is_untrusted(args)
    mimic = args.mimic if args.mimic is not None else entry.mimic
    options = LoadOptions(
        location=location,
        xacro=args.xacro,
        xacro_args={**entry.xacro_args, **parse_xacro_args(args.xacro_args)},
        packages=tuple(args.packages) + entry.packages,
        package_paths=args.package_paths,
        root_joint=args.root_joint or entry.root_joint or "fixed",
        mimic=True if mimic is None else mimic,
        untrusted=untrusted,
        xacro_env=args.xacro_env,
        workspace=swept_directories(args.inputs, location),
        overrides=parse_overrides(args.overrides),
        trees=trees_holding(input_trees(args.inputs), location) if untrusted else (),
    )
    return FileRequest(
        options,
        args.frames or entry.frames,
        settings.rule_settings(),
        named=named,
        stdin=stdin,
        selection=selection_of(settings),
        fail_on=settings.fail_on,
        config=settings.source,
    )


def swept_directories(inputs: Sequence[str], location: str) -> tuple[str, ...]:
    """The directories given to ``check`` that hold ``location`` (crawled for its packages)."""
    path = Path(location).absolute()
    return tuple(i for i in inputs if Path(i).is_dir() and Path(i).absolute() in path.parents)


def _entry_for(robots: Sequence[RobotEntry], location: str) -> RobotEntry | None:
    if location == "-":
        return None
    return next((entry for entry in robots if entry.matches(Path(location))), None)


def read_standard_input(max_bytes: int = DEFAULT_LIMITS.max_bytes) -> bytes:
    """Standard input's bytes, read once before the files are checked in forked children.

    At most ``max_bytes + 1`` are read, so the size limit is still reported by the loader.
    """
    if sys.stdin is None or sys.stdin.isatty():
        raise UsageError(
            "'-' reads the robot from standard input, which is a terminal: pipe or redirect "
            "a file into jacob (jacob check - < robot.urdf), or give its path"
        )
    stream = getattr(sys.stdin, "buffer", None)
    data = stream.read(max_bytes + 1) if stream is not None else sys.stdin.read().encode()
    return bytes(data)


def run(args: CheckArgs) -> int:
    """Run ``jacob check`` and return its exit code."""
    if args.color not in ("auto", "always", "never"):
        raise UsageError(f"--color must be auto, always or never, got '{args.color}'")
    if args.root_joint is not None and args.root_joint not in ("fixed", "free-flyer", "planar"):
        raise UsageError(
            f"--root-joint must be fixed, free-flyer or planar, got '{args.root_joint}'"
        )
    if args.output is not None and not args.output.parent.is_dir():
        raise UsageError(f"-o {args.output}: no directory {args.output.parent} to write it in")
    rules = all_rules()
    configs = config_lookup(args, rules)
    settings = configs.for_run()
    default_format = "table" if (args.output is None and sys.stdout.isatty()) else "concise"
    name = settings.output_format or default_format
    if name not in FORMATS:
        raise UsageError(f"--format must be one of {', '.join(FORMATS)}, got '{name}'")
    extras = extra_outputs.parse(args.extra_outputs)
    entries = adopt_run.check_options(args.baseline, args.write_baseline, args.statistics, name)
    found = targets(args, settings, configs)
    if not found.files and found.notes:
        raise UsageError("nothing to check: " + "; ".join(found.notes))
    _check_outputs(args.output, extras, found.files)
    adopt_run.check_baseline_target(args.write_baseline, found.files)
    if not args.quiet:
        for note in found.notes:
            sys.stderr.write(f"jacob: warning: {one_line(note)}\n")
    show_progress = len(found.files) > 1 and sys.stderr.isatty() and not args.quiet
    report = check_report(
        args, rules, configs, settings, found, done=_progress if show_progress else None
    )
    if show_progress:
        sys.stderr.write("\r\x1b[K")
    report = adopt_run.adopted(
        report, args.baseline, entries, args.write_baseline, found.files, args.quiet
    )
    if configs.boundary is not None and not args.quiet:
        for note in configs.boundary.notes():
            sys.stderr.write(f"jacob: warning: {one_line(note)}\n")
    style = ReportStyle(color=args.color, verbose=args.verbose, quiet=args.quiet)
    _write(report, name, style._replace(statistics=args.statistics), args.output, found.files)
    extra_outputs.write_all(report, extras, style, found.files)
    return int(report.exit_code())


def _check_outputs(
    output: Path | None, extras: Sequence[extra_outputs.ExtraOutput], files: Sequence[str]
) -> None:
    """Refuse, before checking, a report path that would overwrite an input or a device."""
    from jacobcli.output.files import check_target

    for path in ([output] if output is not None else []) + [e.path for e in extras]:
        check_target(path, files)


def check_report(
    args: CheckArgs,
    rules: Sequence[Rule],
    configs: ConfigLookup,
    settings: Settings,
    found: Targets,
    *,
    done: Callable[[int, int, str], None] | None = None,
) -> CheckReport:
    """Check the ``found`` files, each with its nearest configuration: the report, nothing
    written. ``settings`` are the run's (jobs, budgets, fail-on).

    ``jacob check`` and the Python API (:func:`jacobcli.api.checking.check`) both run this.
    """
    stdin = read_standard_input() if "-" in found.files else None
    per_file = {location: configs.for_file(location) for location in found.files}
    requests = [
        file_request(
            args,
            per_file[location],
            location,
            named=location not in found.swept and not args.skip_non_robots,
            stdin=stdin if location == "-" else None,
            run_robots=settings.robots,
        )
        for location in found.files
    ]
    plan = CheckPlan(rules=tuple(rules), selection=selection_of(settings))
    selections = [r.selection or plan.selection for r in requests]
    if requests and not any(selection.selected(rules) for selection in selections):
        raise UsageError(
            "no rule to run: the selection (--select, --ignore and the configuration) leaves "
            "none, so nothing would be checked"
        )
    budget = Budget(
        seconds=settings.file_timeout or DEFAULT_FILE_TIMEOUT,
        memory=settings.file_memory or DEFAULT_FILE_MEMORY,
    )
    collector.resume()  # start-up is over: the files are the work
    results = check_files(
        requests,
        plan,
        jobs=settings.jobs or 1,
        budget=budget,
        done=done,
    )
    return CheckReport(
        files=tuple(results),
        rules=taking_part(rules, selections),
        fail_on=settings.fail_on or parse_severity("error"),
        exit_zero=args.exit_zero,
        settings={**settings.used(), "file_timeout": budget.seconds, "file_memory": budget.memory},
    )


def taking_part(rules: Sequence[Rule], selections: Sequence[RuleSelection]) -> tuple[Rule, ...]:
    """The rules selected for any file, plus internal-error and rules-not-run, by id."""
    chosen: dict[str, Rule] = {}
    for selection in selections or [RuleSelection()]:
        chosen.update((rule.id, rule) for rule in selection.selected(rules))
    for always in (internal_error_rule(rules), rules_not_run_rule(rules)):
        chosen.setdefault(always.id, always)
    return tuple(chosen[key] for key in sorted(chosen))


def _write(
    report: CheckReport,
    name: str,
    style: ReportStyle,
    output: Path | None,
    inputs: Sequence[str] = (),
) -> None:
    write = reporter(name, statistics=style.statistics)
    if output is None:
        write(report, sys.stdout, style)
        sys.stdout.flush()
        if name in MACHINE_FORMATS and not style.quiet:
            sys.stderr.write(f"jacob: {summary_line(report)}\n")
        return
    note = extra_outputs.write_report_file(output, report, name, style, inputs)
    if note:
        sys.stderr.write(f"jacob: warning: {one_line(note)}\n")
    sys.stderr.write(
        f"jacob: {summary_line(report)} Report ({name}) written to {one_line(output)}.\n"
    )


def _progress(done: int, total: int, path: str) -> None:
    stream: TextIO = sys.stderr
    stream.write(f"\r\x1b[Kjacob: checked {done}/{total} files ({one_line(path)[-60:]})")
    stream.flush()
