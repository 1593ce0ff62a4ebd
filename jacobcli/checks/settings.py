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

from jacobcli import bounds
from jacobcli.checks.selection import SelectorError, check_selector
from jacobcli.checks.settings_model import RobotEntry, Settings
from jacobcli.checks.settings_toml import find_config, load_config
from jacobcli.checks.settings_values import (
    bounded,
    parse_report_format,
    parse_severity,
    parse_size,
    split_list,
)
from jacobcli.errors import SettingsError
from jacobcli.kinematics.reference import Reference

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
    """Settings from ``JACOB_SELECT``, ``JACOB_IGNORE``, ``JACOB_EXTEND_SELECT``,
    ``JACOB_EXTEND_IGNORE``, ``JACOB_FAIL_ON``, ``JACOB_SAMPLES``,
    ``JACOB_SEED``, ``JACOB_JOBS``, ``JACOB_FILE_TIMEOUT``, ``JACOB_FILE_MEMORY``,
    ``JACOB_FORMAT``."""

    def get(name: str) -> str | None:
        value = environ.get(f"JACOB_{name}", "").strip()
        return value or None

    where = "JACOB_"
    values: dict[str, Any] = {}
    lists = (
        ("SELECT", "select"),
        ("IGNORE", "ignore"),
        ("EXTEND_SELECT", "extend_select"),
        ("EXTEND_IGNORE", "extend_ignore"),
    )
    for name, key in lists:
        text = get(name)
        if text is not None:
            values[key] = split_list(text)
    converters: dict[str, tuple[str, Callable[[str], Any]]] = {
        "FAIL_ON": ("fail_on", parse_severity),
        "SAMPLES": ("samples", bounded(bounds.SAMPLES, text=True)),
        "SEED": ("seed", bounded(bounds.SEED, text=True)),
        "JOBS": ("jobs", bounded(bounds.JOBS, text=True)),
        "FILE_TIMEOUT": ("file_timeout", bounded(bounds.SECONDS, text=True)),
        "FILE_MEMORY": ("file_memory", parse_size),
        "FORMAT": ("output_format", parse_report_format),
    }
    for name, (key, convert) in converters.items():
        text = get(name)
        if text is not None:
            try:
                values[key] = convert(text)
            except ValueError as error:
                raise SettingsError(f"{where}{name}: {error}") from None
    return Settings(**values)


ADDITIVE = ("extend_select", "extend_ignore")
"""Settings whose values from every layer add up instead of the first one winning."""


def resolve(*layers: Settings) -> Settings:
    """Merge settings, earlier layers winning (command line, environment, file); the
    :data:`ADDITIVE` lists of every layer are joined."""
    merged: dict[str, Any] = {}
    for name in ADDITIVE:
        joined = tuple(key for layer in layers for key in getattr(layer, name) or ())
        if joined:
            merged[name] = joined
    for name in Settings._fields:
        if name in ADDITIVE:
            continue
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
    rule_tables = None
    if layer.rules is not None:
        rule_tables = {}
        for key, options in layer.rules.items():
            try:
                rule = _one_rule(key, rules)
                name = rule.id if key.upper() == rule.id else key  # j201 is J201
                rule_tables[name] = _rule_options(rule, options)
            except ValueError as error:
                raise _layer_error(layer, f"rules.{key}", str(error), origin) from None
    return layer._replace(
        select=fix(layer.select, "select"),
        ignore=fix(layer.ignore, "ignore"),
        extend_select=fix(layer.extend_select, "extend-select"),
        extend_ignore=fix(layer.extend_ignore, "extend-ignore"),
        severity=severity,
        per_file_ignores=per_file,
        rules=rule_tables,
    )


def _one_rule(key: str, rules: Sequence[Any]) -> Any:
    """The rule a ``[rules.<key>]`` table configures: its id (any case) or its name."""
    found = [rule for rule in rules if key.upper() == rule.id or key == rule.name]
    if not found:
        raise ValueError(
            f"unknown rule '{key}' (a rule table is named by a rule id like J201 or a name)"
        )
    return found[0]


def _rule_options(rule: Any, options: Mapping[str, Any]) -> dict[str, Any]:
    """``options`` checked against what ``rule`` declares: known names, bounded values."""
    checked = {}
    for name, value in options.items():
        key = str(name).replace("-", "_")
        if key not in rule.options:
            known = ", ".join(sorted(rule.options)) or "none"
            raise ValueError(f"unknown option '{name}' of {rule.id} (its options: {known})")
        default = rule.options[key]
        try:
            if key in bounds.RULE_OPTIONS:
                checked[key] = bounds.RULE_OPTIONS[key].convert(value, text=False)
            elif isinstance(default, str):
                checked[key] = _rule_text(key, value)
            elif type(value) is not type(default):
                raise ValueError(f"expected a {type(default).__name__}, got {value!r}")
            else:
                checked[key] = value
        except ValueError as error:
            raise ValueError(f"{name}: {error}") from None
    return checked


def _rule_text(key: str, value: Any) -> str:
    if not isinstance(value, str):
        raise ValueError(f"expected a string, got {value!r}")
    if key == "reference":
        Reference.parse(value)  # a ValueError names the choices
    return value


def _layer_error(layer: Settings, key: str, message: str, origin: str) -> SettingsError:
    if layer.source is not None:
        prefix = "tool.jacob." if layer.source.endswith("pyproject.toml") else ""
        return SettingsError(f"{prefix}{key}: {message}", file=layer.source)
    if origin == "the command line":
        return SettingsError(f"--{key}: {message}")
    if origin == "the environment" and key in (
        "select",
        "ignore",
        "extend-select",
        "extend-ignore",
    ):
        return SettingsError(f"JACOB_{key.replace('-', '_').upper()}: {message}")
    return SettingsError(f"{key} ({origin}): {message}")
