"""One rich console per invocation, honouring --color, NO_COLOR, FORCE_COLOR and the TTY."""

from __future__ import annotations

import os
import sys
from typing import TextIO

from rich.console import Console

COLOR_CHOICES = ("auto", "always", "never")


def make_console(
    color: str = "auto", *, stderr: bool = False, file: TextIO | None = None
) -> Console:
    """Build a console: ``--color`` wins over ``NO_COLOR``, which wins over ``FORCE_COLOR``."""
    stream = file or (sys.stderr if stderr else sys.stdout)
    if color == "always":
        force_terminal, no_color = True, False
    elif color == "never":
        force_terminal, no_color = False, True
    elif os.environ.get("NO_COLOR"):
        force_terminal, no_color = None, True
    elif os.environ.get("FORCE_COLOR"):
        force_terminal, no_color = True, False
    else:
        force_terminal, no_color = None, False
    width = None
    if not stream.isatty():
        # Off a terminal rich would wrap at 80 columns; reports are read in logs and files.
        width = int(os.environ.get("COLUMNS", "0") or 0) or 200
    return Console(
        file=stream,
        width=width,
        force_terminal=force_terminal,
        no_color=no_color,
        highlight=False,
        emoji=False,
        soft_wrap=False,
    )
