"""Making text from robot files safe for a terminal and for rich markup."""

from __future__ import annotations

import re

_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f\u200b-\u200f\u202a-\u202e\u2066-\u2069]")


def plain(text: object) -> str:
    """Strip control characters (ESC, NUL, bidi overrides...) from ``text``."""
    return _CONTROL.sub("\N{REPLACEMENT CHARACTER}", str(text))


def safe(text: object) -> str:
    """``plain`` text escaped for rich markup (``[link=...]`` and ``[/]`` become literal)."""
    from rich.markup import escape

    return escape(plain(text))
