"""The settings of a ``jacob check`` run and the robots a configuration lists."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from types import MappingProxyType
from typing import Any, NamedTuple

from jacobcli.checks.model import Severity


class RobotEntry(NamedTuple):
    """A robot listed in the configuration; ``path`` may be a glob (absolute once loaded)."""

    path: str
    frames: tuple[str, ...] = ()
    xacro_args: Mapping[str, str] = MappingProxyType({})
    packages: tuple[str, ...] = ()
    """``NAME=DIR`` items, DIR made absolute against the configuration's directory."""
    root_joint: str | None = None
    mimic: bool | None = None

    def matches(self, file: Path) -> bool:
        """True when ``file`` is this entry's path or matches its glob."""
        import fnmatch

        target = str(file.resolve())
        if any(ch in self.path for ch in "*?["):
            return fnmatch.fnmatchcase(target, self.path)
        return target == str(Path(self.path).resolve())


class Settings(NamedTuple):
    """Every setting of a run; None means "not given" until :func:`resolve` fills defaults."""

    select: tuple[str, ...] | None = None
    ignore: tuple[str, ...] | None = None
    extend_select: tuple[str, ...] | None = None
    """Added to ``select`` (when a selection is given); every layer's lists add up."""
    extend_ignore: tuple[str, ...] | None = None
    """Added to ``ignore``; every layer's lists add up."""
    severity: Mapping[str, Severity] | None = None
    per_file_ignores: tuple[tuple[str, tuple[str, ...]], ...] | None = None
    fail_on: Severity | None = None
    samples: int | None = None
    seed: int | None = None
    atol: float | None = None
    rtol: float | None = None
    eps: float | None = None
    jobs: int | None = None
    file_timeout: float | None = None
    file_memory: int | None = None
    output_format: str | None = None
    rules: Mapping[str, Mapping[str, Any]] | None = None
    exclude: tuple[str, ...] | None = None
    """Globs of paths that directory walks and globs skip (see
    :func:`jacobcli.checks.discovery.discover`); a pattern with a ``/`` is absolute."""
    robots: tuple[RobotEntry, ...] = ()
    source: str | None = None
    """The configuration file these settings came from (None: none found)."""

    def rule_settings(self) -> dict[str, Any]:
        """What rules see as ``context.settings`` (only the keys that were set)."""
        values = {
            "samples": self.samples,
            "seed": self.seed,
            "atol": self.atol,
            "rtol": self.rtol,
            "eps": self.eps,
            "rules": dict(self.rules or {}),
        }
        return {key: value for key, value in values.items() if value is not None}

    def used(self) -> dict[str, Any]:
        """The settings as reported in the JSON output."""
        return {
            "config": self.source,
            "select": list(self.select or ()),
            "ignore": list(self.ignore or ()),
            "extend_select": list(self.extend_select or ()),
            "extend_ignore": list(self.extend_ignore or ()),
            "severity": {k: v.value for k, v in (self.severity or {}).items()},
            "per_file_ignores": {p: list(k) for p, k in self.per_file_ignores or ()},
            "fail_on": (self.fail_on or Severity.ERROR).value,
            "jobs": self.jobs,
            "file_timeout": self.file_timeout,
            "file_memory": self.file_memory,
            **self.rule_settings(),
        }
