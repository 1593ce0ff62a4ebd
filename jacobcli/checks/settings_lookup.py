"""Per-file configuration: each file uses the ``jacob.toml`` / ``[tool.jacob]`` nearest to it.

:class:`ConfigLookup` finds and loads configuration files once each (validated against the
rules), and layers them under the command line and the environment. ``--config-file`` makes one
file apply to every input; ``--no-config`` applies none. Run-wide settings (format, jobs, time
and memory budgets, the robots checked without arguments) come from the configuration nearest to
the working directory.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from jacobcli.checks.model import Rule
from jacobcli.checks.settings import (
    Settings,
    find_config,
    load_config,
    resolve,
    validate_rule_keys,
)

if TYPE_CHECKING:
    from jacobcli.checks.untrusted import ConfigBoundary


class ConfigLookup:
    """The settings of each file: command line > environment > its nearest configuration."""

    def __init__(
        self,
        command_line: Settings,
        environment: Settings,
        rules: Sequence[Rule],
        *,
        config_file: Path | None = None,
        no_config: bool = False,
        boundary: ConfigBoundary | None = None,
    ) -> None:
        self.command_line = validate_rule_keys(command_line, rules, "the command line")
        self.environment = validate_rule_keys(environment, rules, "the environment")
        self.rules = tuple(rules)
        self.no_config = no_config
        self.boundary = boundary
        """With ``--untrusted``: where the lookup stops (:mod:`jacobcli.checks.untrusted`)."""
        self._found: dict[Path, Path | None] = {}
        self._loaded: dict[Path, Settings] = {}
        self.fixed = self._load(config_file.resolve()) if config_file is not None else None

    def config_for(self, directory: Path) -> Settings:
        """The (validated) configuration layer that applies in ``directory`` (empty: none)."""
        if self.no_config:
            return Settings()
        if self.fixed is not None:
            return self.fixed
        directory = directory.resolve()
        if directory not in self._found:
            stop = self.boundary.stops_at if self.boundary is not None else None
            self._found[directory] = find_config(directory, stop)
        found = self._found[directory]
        return self._load(found) if found is not None else Settings()

    def for_file(self, location: str) -> Settings:
        """The resolved settings of one input (``-``: those of the working directory)."""
        directory = Path.cwd() if location == "-" else Path(location).absolute().parent
        return resolve(self.command_line, self.environment, self.config_for(directory))

    def for_run(self) -> Settings:
        """The settings of the working directory: run-wide options and configured robots."""
        return resolve(self.command_line, self.environment, self.config_for(Path.cwd()))

    def exclude_patterns(self, directory: Path) -> tuple[str, ...]:
        """The ``exclude`` globs that apply in ``directory`` (``--exclude`` replaces the file's)."""
        if self.command_line.exclude:
            return tuple(self.command_line.exclude)
        return tuple(self.config_for(directory).exclude or ())

    def _load(self, path: Path) -> Settings:
        if path not in self._loaded:
            self._loaded[path] = validate_rule_keys(load_config(path), self.rules, str(path))
        return self._loaded[path]
