"""``jacob schema``: the JSON Schema of a command's document or of the configuration."""

from __future__ import annotations

import sys
from typing import Annotated

import typer

from jacobcli.cli import options
from jacobcli.errors import UsageError
from jacobcli.output.schemas import SCHEMA_NAMES, schema_text

SCHEMA_FORMATS = ("json",)
"""A schema is JSON; ``--format json`` and ``--json`` are accepted like every command's."""


def schema_command(
    name: Annotated[
        str | None,
        typer.Argument(
            metavar="NAME",
            help=f"One of: {', '.join(SCHEMA_NAMES)} (output: every command; config: the file).",
            show_default=False,
        ),
    ] = None,
    output_format: options.format_option(SCHEMA_FORMATS, "json") = "json",  # type: ignore[valid-type]
    json_flag: options.JsonFlag = False,
) -> int:
    """Print the JSON Schema (draft 2020-12) of NAME's JSON document, or list the names.

    ``jacob schema check`` describes ``jacob check --format json``; ``jacob schema config``
    describes ``jacob.toml`` and ``[tool.jacob]``; ``jacob schema output`` is the shipped file
    that covers every command. Without NAME, the names are listed one per line. A schema is
    always JSON (``--format json`` and ``--json`` change nothing).
    """
    del output_format, json_flag
    if name is None:
        sys.stdout.write("".join(f"{known}\n" for known in SCHEMA_NAMES))
        return 0
    if name not in SCHEMA_NAMES:
        raise UsageError(f"no schema '{name}' (known: {', '.join(SCHEMA_NAMES)})")
    sys.stdout.write(schema_text(name))
    return 0
