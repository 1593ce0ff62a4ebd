"""``jacob check`` configuration: discovery, validation and precedence.

The configuration is ``[tool.jacob]`` in a ``pyproject.toml`` or the top level of a
``jacob.toml`` (which wins in the same directory), found by walking up from the first checked
file (or the working directory). Keys are kebab-case (``fail-on``); ``fail_on`` is accepted
too. Precedence: command line > environment (``JACOB_*``) > file > defaults.

The pieces live in :mod:`~jacobcli.checks.settings_model` (the dataclasses),
:mod:`~jacobcli.checks.settings_values` (value converters) and
:mod:`~jacobcli.checks.settings_toml` (the file); this module layers them and is the one to
import from.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any

from jacobcli.checks.settings_model import RobotEntry, Settings
from jacobcli.checks.settings_toml import find_config, load_config
from jacobcli.checks.settings_values import (
    integer,
    non_negative_int,
    parse_severity,
    parse_size,
    positive_int,
    seconds,
    split_list,
)
from jacobcli.errors import SettingsError

__all__ = [
    "RobotEntry",
    "Settings",
    "environment_settings",
    "find_config",
    "load_config",
    "parse_severity",
    "parse_size",
    "resolve",
    "split_list",
    "validate_rule_keys",
]


def environment_settings(environ: Mapping[str, str]) -> Settings:
    """Settings from ``JACOB_SELECT``, ``JACOB_IGNORE``, ``JACOB_FAIL_ON``, ``JACOB_SAMPLES``,
    ``JACOB_SEED``, ``JACOB_JOBS``, ``JACOB_FILE_TIMEOUT``, ``JACOB_FILE_MEMORY``,
    ``JACOB_FORMAT``."""

    def get(name: str) -> str | None:
        value = environ.get(f"JACOB_{name}", "").strip()
        return value or None

    where = "environment variable JACOB_"
    values: dict[str, Any] = {}
    for name, key in (("SELECT", "select"), ("IGNORE", "ignore")):
        text = get(name)
        if text is not None:
            values[key] = split_list(text)
    converters: dict[str, tuple[str, Callable[[str], Any]]] = {
        "FAIL_ON": ("fail_on", parse_severity),
        "SAMPLES": ("samples", non_negative_int),
        "SEED": ("seed", integer),
        "JOBS": ("jobs", positive_int),
        "FILE_TIMEOUT": ("file_timeout", seconds),
        "FILE_MEMORY": ("file_memory", parse_size),
        "FORMAT": ("output_format", str),
    }
    for name, (key, convert) in converters.items():
        text = get(name)
        if text is not None:
            try:
                values[key] = convert(text)
            except ValueError as error:
                raise SettingsError(f"{where}{name}: {error}") from None
    return Settings(**values)


def resolve(*layers: Settings) -> Settings:
    """Merge settings, earlier layers winning (command line, environment, file)."""
    merged: dict[str, Any] = {}
    for name in Settings._fields:
        for layer in layers:
            value = getattr(layer, name)
            if value is not None and value != ():
                merged[name] = value
                break
    return Settings(**merged)


def validate_rule_keys(layer: Settings, rules: Sequence[Any], origin: str) -> Settings:
    """``layer`` with its rule selectors normalised; unknown ones raise :class:`SettingsError`.

    ``origin`` says where the layer came from ("the command line", "the environment"); a file
    layer names its file instead.
    """
    from jacobcli.checks.selection import SelectorError, check_selector

    def fix(keys: Sequence[str] | None, key: str) -> tuple[str, ...] | None:
        if keys is None:
            return None
        try:
            return tuple(check_selector(k, rules) for k in keys)
        except SelectorError as error:
            raise _layer_error(layer, key, str(error), origin) from None

    severity = None
    if layer.severity is not None:
        severity = {(fix([k], "severity") or (k,))[0]: v for k, v in layer.severity.items()}
    per_file = None
    if layer.per_file_ignores is not None:
        per_file = tuple(
            (pattern, fix(keys, "per-file-ignores") or ())
            for pattern, keys in layer.per_file_ignores
        )
    for key in layer.rules or {}:
        fix([key], "rules")
    return layer._replace(
        select=fix(layer.select, "select"),
        ignore=fix(layer.ignore, "ignore"),
        severity=severity,
        per_file_ignores=per_file,
    )


def _layer_error(layer: Settings, key: str, message: str, origin: str) -> SettingsError:
    if layer.source is not None:
        prefix = "tool.jacob." if layer.source.endswith("pyproject.toml") else ""
        return SettingsError(f"{prefix}{key}: {message}", file=layer.source)
    if origin == "the command line":
        return SettingsError(f"--{key}: {message}")
    if origin == "the environment" and key in ("select", "ignore"):
        return SettingsError(f"JACOB_{key.upper()}: {message}")
    return SettingsError(f"{key} ({origin}): {message}")
