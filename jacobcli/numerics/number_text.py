"""Numbers written as text (``--q``, ``--joint``, ``--twist``, CSV fields): decimal, finite.

Python's ``float()`` accepts more than a number: ``1_0`` is 10, ``inf``, ``nan``,
``infinity`` and surrounding whitespace too. A value a user typed or a file holds is a
decimal number as URDF writes it (digits, an optional point, an optional exponent), and finite
once read: ``1e400`` overflows and is refused.
"""

from __future__ import annotations

import math
import re

DECIMAL = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
"""A decimal number: ``1``, ``-0.5``, ``.5``, ``2.``, ``1e-3`` (no ``_``, ``inf``, hex)."""


def parse_decimal(text: str) -> float:
    """The finite float written as ``text`` (surrounding whitespace allowed).

    Raises:
        ValueError: not a decimal number, or one that overflows to infinity; the message
            quotes the text.
    """
    stripped = text.strip()
    if DECIMAL.fullmatch(stripped):
        value = float(stripped)
        if not math.isfinite(value):
            raise ValueError(f"'{stripped}' is not finite (too large: it overflows to infinity)")
        return value
    if stripped.lower().lstrip("+-") in ("nan", "inf", "infinity"):
        raise ValueError(f"'{stripped}' is not finite")
    raise ValueError(f"'{stripped}' is not a decimal number")
