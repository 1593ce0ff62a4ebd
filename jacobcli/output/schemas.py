"""The JSON Schemas jacob ships (``jacobcli/schema/``), by name, for ``jacob schema``.

``jacob-output.schema.json`` describes every command's document: the versioned envelope and,
chosen by ``command``, each command's ``result`` (``$defs/<command>_result``). The schema of
one command is that file narrowed to its ``command``; ``config`` is
``jacob-config.schema.json``, generated from the settings' declarations
(:mod:`jacobcli.checks.settings_schema`). Only the standard library is imported here.
"""

from __future__ import annotations

import json
from importlib.resources import files
from typing import Any

OUTPUT_FILE = "jacob-output.schema.json"
CONFIG_FILE = "jacob-config.schema.json"
JSON_COMMANDS = (
    "inspect",
    "svd",
    "ik-step",
    "torque",
    "fd-check",
    "compare",
    "diff",
    "check",
    "rule",
)
"""The commands that write the JSON envelope (``--format json``), in ``--help`` order."""
SCHEMA_NAMES = (*JSON_COMMANDS, "output", "config")
"""What ``jacob schema NAME`` accepts: a command, ``output`` (every command's document, the
shipped file) or ``config`` (``jacob.toml`` / ``[tool.jacob]``)."""


def shipped_text(file: str) -> str:
    """The text of one shipped schema file."""
    return files("jacobcli").joinpath(f"schema/{file}").read_text(encoding="utf-8")


def result_def(command: str) -> str:
    """The ``$defs`` key of ``command``'s ``result`` schema (``fd-check``: ``fd_check_result``)."""
    return command.replace("-", "_") + "_result"


def command_schema(command: str) -> dict[str, Any]:
    """The schema of ``command``'s JSON document: the output schema, ``command`` fixed."""
    schema = json.loads(shipped_text(OUTPUT_FILE))
    version = schema["properties"]["schema_version"]["const"]
    narrowed = {
        "$schema": schema.pop("$schema"),
        "$id": f"https://jacob.invalid/schema/jacob-{command}-{version}.json",
        "title": f"jacob {command} JSON output, schema version {version}",
    }
    schema.pop("$id")
    schema.pop("title")
    schema["allOf"] = [{"properties": {"command": {"const": command}}}, *schema["allOf"]]
    return {**narrowed, **schema}


def schema_json(value: Any, indent: int = 0, width: int = 100) -> str:
    """``value`` as indented JSON, each value that fits in ``width`` columns on one line."""
    flat = json.dumps(value, ensure_ascii=False)
    if len(flat) + indent <= width or not isinstance(value, dict | list) or not value:
        return flat
    inner, pad = " " * (indent + 2), " " * indent
    if isinstance(value, list):
        parts = [inner + schema_json(v, indent + 2, width) for v in value]
        return "[\n" + ",\n".join(parts) + "\n" + pad + "]"
    parts = [
        f"{inner}{json.dumps(k, ensure_ascii=False)}: {schema_json(v, indent + 2, width)}"
        for k, v in value.items()
    ]
    return "{\n" + ",\n".join(parts) + "\n" + pad + "}"


def schema_text(name: str) -> str:
    """What ``jacob schema NAME`` prints (``name`` one of :data:`SCHEMA_NAMES`)."""
    if name == "config":
        return shipped_text(CONFIG_FILE)
    if name == "output":
        return shipped_text(OUTPUT_FILE)
    return schema_json(command_schema(name)) + "\n"
