"""The JSON Schema of the configuration (``jacob.toml``, ``[tool.jacob]``), built from the
declarations the settings are validated with: the keys of
:mod:`~jacobcli.checks.settings_toml`, the :class:`~jacobcli.bounds.Bound` of every number,
the report formats, severities, root joints and every rule's options.

The shipped ``jacobcli/schema/jacob-config.schema.json`` is this module's output (a test
compares them); regenerate it with ``python -m jacobcli.checks.settings_schema``.
"""

from __future__ import annotations

import sys
from typing import Any

from jacobcli import bounds
from jacobcli.checks import settings_toml
from jacobcli.checks.settings_values import MAX_SIZE, REPORT_FORMATS
from jacobcli.severity import Severity

SCHEMA_ID = "https://jacob.invalid/schema/jacob-config-1.json"
_SEVERITIES = [s.value for s in Severity]
_REFERENCES = ["local", "world", "local-world-aligned", "lwa"]
_RULES_LIST = {
    "description": "Rule selectors (ids, prefixes such as J1, names, globs): a list, or one "
    "string of comma- or space-separated items.",
    "oneOf": [{"type": "string"}, {"type": "array", "items": {"type": "string"}}],
}


def bound_schema(bound: bounds.Bound) -> dict[str, Any]:
    """``bound`` as JSON Schema: an integer or number in its range, its "off" value allowed."""
    schema: dict[str, Any] = {"type": "integer" if bound.kind is int else "number"}
    if bound.low is not None:
        schema["exclusiveMinimum" if bound.low_open else "minimum"] = bound.low
    if bound.high is not None:
        schema["maximum"] = bound.high
    schema = {"description": f"{bound.describe()}.", **schema}
    if bound.off is not None:
        return {"description": schema.pop("description"), "anyOf": [{"const": bound.off}, schema]}
    return schema


def _robot_schema() -> dict[str, Any]:
    properties: dict[str, Any] = {
        "path": {"type": "string", "description": "A file or a glob, relative to this file."},
        "frames": {**_RULES_LIST, "description": "Frames checked (default: every leaf link)."},
        "xacro-args": {
            "type": "object",
            "description": "xacro arguments name = value.",
            "additionalProperties": {"type": ["string", "number", "boolean"]},
        },
        "packages": {
            "description": 'Package locations: { name = "dir" } or ["NAME=DIR"].',
            "oneOf": [
                {"type": "object", "additionalProperties": {"type": "string"}},
                {"type": "array", "items": {"type": "string", "pattern": "="}},
            ],
        },
        "root-joint": {"enum": list(settings_toml._ROOT_JOINTS)},
        "mimic": {"type": "boolean", "description": "Honour mimic joints."},
    }
    _same_keys(properties, settings_toml._ROBOT_KEYS, "robots[]")
    return {
        "type": "object",
        "required": ["path"],
        "properties": _with_aliases(properties),
        "additionalProperties": False,
    }


def _rule_table_schemas() -> dict[str, Any]:
    """``$defs``: ``rules`` (a table per rule id or name) and ``rule_<id>``, each rule's
    declared options with their types or bounds."""
    from jacobcli.checks.registry import all_rules

    patterns: dict[str, Any] = {}
    tables: dict[str, Any] = {}
    for rule in all_rules():
        options: dict[str, Any] = {}
        for name, default in rule.options.items():
            if name in bounds.RULE_OPTIONS:
                options[name] = bound_schema(bounds.RULE_OPTIONS[name])
            elif name == "reference":
                options[name] = {"enum": _REFERENCES}
            elif isinstance(default, str):
                options[name] = {"type": "string"}
            else:  # pragma: no cover - a new option type must be declared here
                raise TypeError(f"{rule.id}.{name}: no schema for {type(default).__name__}")
            options[name] = {**options[name], "default": default}
        tables[f"rule_{rule.id}"] = {
            "description": f"{rule.id} {rule.name}",
            "type": "object",
            "properties": _with_aliases(options, "_", "-"),
            "additionalProperties": False,
        }
        letter = f"[{rule.id[0].upper()}{rule.id[0].lower()}]"  # an id in any case
        for pattern in (f"^{letter}{rule.id[1:]}$", f"^{rule.name}$"):
            patterns[pattern] = {"$ref": f"#/$defs/rule_{rule.id}"}
    rules = {"type": "object", "patternProperties": patterns, "additionalProperties": False}
    return {"rules": rules, **tables}


def _top_properties() -> dict[str, Any]:
    properties: dict[str, Any] = {
        "robots": {"type": "array", "items": {"$ref": "#/$defs/robot"}},
        "select": _RULES_LIST,
        "ignore": _RULES_LIST,
        "extend-select": _RULES_LIST,
        "extend-ignore": _RULES_LIST,
        "severity": {
            "type": "object",
            "description": 'Severity per rule: { J112 = "error" }.',
            "additionalProperties": {"enum": _SEVERITIES},
        },
        "per-file-ignores": {
            "type": "object",
            "description": 'Rules ignored per path glob: { "legacy/*.urdf" = ["J112"] }.',
            "additionalProperties": _RULES_LIST,
        },
        "fail-on": {"enum": _SEVERITIES},
        "samples": bound_schema(bounds.SAMPLES),
        "seed": bound_schema(bounds.SEED),
        "atol": bound_schema(bounds.NON_NEGATIVE),
        "rtol": bound_schema(bounds.NON_NEGATIVE),
        "eps": bound_schema(bounds.STEP),
        "jobs": bound_schema(bounds.JOBS),
        "file-timeout": bound_schema(bounds.SECONDS),
        "file-memory": {
            "description": "A size in bytes, or text like 4G, 512M, 4GiB (at most 16T).",
            "oneOf": [
                {"type": "integer", "minimum": 1, "maximum": MAX_SIZE},
                {"type": "string", "pattern": "^\\s*[0-9.eE+-]+\\s*([KkMmGgTt]?([Ii]?[Bb])?)\\s*$"},
            ],
        },
        "output-format": {"enum": list(REPORT_FORMATS)},
        "rules": {"$ref": "#/$defs/rules"},
        "exclude": {
            "type": "array",
            "description": "Globs of paths that directory walks skip.",
            "items": {"type": "string", "minLength": 1},
        },
    }
    _same_keys(properties, settings_toml._TOP_KEYS, "the top level")
    return _with_aliases(properties)


def _with_aliases(properties: dict[str, Any], old: str = "-", new: str = "_") -> dict[str, Any]:
    """Each key also under its other spelling (``fail-on`` and ``fail_on`` are both read)."""
    spelled = dict(properties)
    for key in properties:
        if old in key:
            spelled[key.replace(old, new)] = properties[key]
    return spelled


def _same_keys(properties: dict[str, Any], accepted: set[str], where: str) -> None:
    if set(properties) != accepted:
        raise RuntimeError(f"config schema out of date at {where}: {set(properties) ^ accepted}")


def config_schema() -> dict[str, Any]:
    """The configuration's JSON Schema (draft 2020-12)."""
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": SCHEMA_ID,
        "title": "jacob configuration (jacob.toml, or [tool.jacob] in pyproject.toml)",
        "description": "Keys are kebab-case; the snake_case spelling is read too.",
        "type": "object",
        "properties": _top_properties(),
        "additionalProperties": False,
        "$defs": {"robot": _robot_schema(), **_rule_table_schemas()},
    }


def config_schema_text() -> str:
    """:func:`config_schema` as the shipped file's text."""
    from jacobcli.output.schemas import schema_json

    return schema_json(config_schema()) + "\n"


if __name__ == "__main__":  # pragma: no cover - the regeneration command
    sys.stdout.write(config_schema_text())
