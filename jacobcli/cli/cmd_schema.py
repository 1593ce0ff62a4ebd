"""``jacob schema``: the JSON Schema of a command's document or of the configuration."""

from __future__ import annotations

import sys
from typing import Annotated

import typer

from jacobcli.errors import UsageError


def schema_command(
    name: Annotated[
        str | None,
        typer.Argument(
            help="A command (inspect, check, ...), output (every command) or config.",
            show_default=False,
        ),
    ] = None,
) -> int:
    """Print the JSON Schema (draft 2020-12) of NAME's JSON document, or list the names.

    ``jacob schema check`` describes ``jacob check --format json``; ``jacob schema config``
    describes ``jacob.toml`` and ``[tool.jacob]``; ``jacob schema output`` is the shipped file
    that covers every command. Without NAME, the names are listed one per line.
    """
    from jacobcli.output.schemas import SCHEMA_NAMES, schema_text

    if name is None:
        sys.stdout.write("".join(f"{known}\n" for known in SCHEMA_NAMES))
        return 0
    if name not in SCHEMA_NAMES:
        raise UsageError(f"no schema '{name}' (known: {', '.join(SCHEMA_NAMES)})")
    sys.stdout.write(schema_text(name))
    return 0
