"""``jacobcli.check``: the ``jacob check`` gate from Python, returning its report."""

from __future__ import annotations

import os
import warnings
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from jacobcli.errors import UsageError

if TYPE_CHECKING:
    from jacobcli.checks.report import CheckReport

    Report = CheckReport
else:

    def __getattr__(name: str) -> object:
        if name == "Report":  # the report type, imported only when asked for
            from jacobcli.checks.report import CheckReport

            return CheckReport
        raise AttributeError(name)


def _strings(value: str | Sequence[str] | None) -> tuple[str, ...]:
    if value is None:
        return ()
    return (value,) if isinstance(value, str) else tuple(value)


def check(
    paths: str | os.PathLike[str] | Sequence[str | os.PathLike[str]] = (),
    *,
    select: str | Sequence[str] | None = None,
    ignore: str | Sequence[str] | None = None,
    frames: str | Sequence[str] | None = None,
    severity: dict[str, str] | None = None,
    fail_on: str | None = None,
    samples: int | None = None,
    seed: int | None = None,
    xacro: bool | None = None,
    xacro_args: dict[str, str] | Sequence[str] | None = None,
    packages: dict[str, str] | Sequence[str] | None = None,
    package_paths: Sequence[str | os.PathLike[str]] = (),
    root_joint: str | None = None,
    mimic: bool | None = None,
    untrusted: bool = False,
    exclude: str | Sequence[str] | None = None,
    jobs: int | None = None,
    file_timeout: float | None = None,
    file_memory: str | None = None,
    config_file: str | os.PathLike[str] | None = None,
    no_config: bool = False,
) -> CheckReport:
    """Run every applicable rule on robot files, as ``jacob check`` does, and return the report.

    Each file is checked in a forked child with a time and memory budget, with the settings of
    ``[tool.jacob]`` / ``jacob.toml`` (found from the first path, unless ``no_config``) under
    these arguments. Nothing is printed: notes about skipped inputs are Python warnings.

    Args:
        paths: files, directories or globs (default: the robots of the configuration).
        select: rules to run: ids (``J201``), prefixes (``J2``) or names.
        ignore: rules not to run.
        frames: frames to check (default: every leaf link).
        severity: rule severities to override, ``{"J112": "error"}``.
        fail_on: ``"error"`` (default), ``"warning"`` or ``"info"``: what fails the run.
        samples: random configurations per check.
        seed: their seed.
        xacro: force xacro on or off.
        xacro_args: xacro arguments, ``{"name": "value"}`` or ``["name:=value"]``.
        packages: package locations, ``{"NAME": "DIR"}`` or ``["NAME=DIR"]``.
        package_paths: directories searched for packages.
        root_joint: ``"fixed"``, ``"free-flyer"`` or ``"planar"``.
        mimic: honour mimic joints.
        untrusted: refuse xacro.
        exclude: globs skipped in directories and globs.
        jobs: files checked in parallel.
        file_timeout: seconds per file (default 120).
        file_memory: memory per file, e.g. ``"4G"`` (default).
        config_file: this ``jacob.toml`` / ``pyproject.toml`` instead of the one found.
        no_config: ignore configuration files.

    Returns:
        The :class:`~jacobcli.checks.report.CheckReport`: ``report.findings()``,
        ``report.summary()``, ``report.exit_code()`` (1 when a finding is at or above
        ``fail_on``), per-file results and the rules that ran.

    Raises:
        UsageError: an invalid option, or nothing to check.
        SettingsError: an invalid configuration file.
    """
    from jacobcli.checks.registry import all_rules
    from jacobcli.cli import check_run

    if root_joint is not None and root_joint not in ("fixed", "free-flyer", "planar"):
        raise UsageError(f"root_joint must be fixed, free-flyer or planar, got '{root_joint}'")
    inputs = (
        (os.fspath(paths),)
        if isinstance(paths, (str, os.PathLike))
        else tuple(os.fspath(p) for p in paths)
    )
    args = check_run.CheckArgs(
        inputs=inputs,
        frames=_strings(frames),
        xacro=xacro,
        xacro_args=tuple(f"{k}:={v}" for k, v in xacro_args.items())
        if isinstance(xacro_args, dict)
        else _strings(xacro_args),
        packages=tuple(f"{k}={v}" for k, v in packages.items())
        if isinstance(packages, dict)
        else _strings(packages),
        package_paths=tuple(os.fspath(p) for p in package_paths),
        root_joint=root_joint,
        mimic=mimic,
        untrusted=untrusted,
        select=_strings(select),
        ignore=_strings(ignore),
        severity=tuple(f"{k}={v}" for k, v in (severity or {}).items()),
        fail_on=fail_on,
        samples=samples,
        seed=seed,
        jobs=jobs,
        file_timeout=file_timeout,
        file_memory=file_memory,
        config_file=Path(config_file) if config_file is not None else None,
        no_config=no_config,
        exclude=_strings(exclude),
    )
    rules = all_rules()
    configs = check_run.config_lookup(args, rules)
    settings = configs.for_run()
    found = check_run.targets(args, settings, configs)
    for note in found.notes:
        warnings.warn(f"jacob: {note}", stacklevel=2)
    return check_run.check_report(args, rules, configs, settings, found)
