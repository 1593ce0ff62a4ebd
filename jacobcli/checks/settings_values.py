"""Converters for configuration values: lists, severities, sizes, counts, seconds, tolerances.

Each raises :class:`ValueError` with a message naming what was expected; the callers add
where the value came from (a file key, an environment variable, an option).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from jacobcli.checks.model import Severity

GIB = 1024**3
_SIZE_UNITS = {"": 1, "K": 1024, "M": 1024**2, "G": GIB, "T": 1024**4}


def split_list(text: str | Sequence[str]) -> tuple[str, ...]:
    """``"J1,J201 J3"`` or ``["J1,J2", "J3"]`` -> ``("J1", "J201", "J3")``."""
    items = [text] if isinstance(text, str) else list(text)
    return tuple(part for item in items for part in item.replace(",", " ").split())


def parse_severity(text: str) -> Severity:
    """``error``, ``warning`` or ``info``."""
    try:
        return Severity(str(text).strip().lower())
    except ValueError:
        raise ValueError(f"expected error, warning or info, got '{text}'") from None


def parse_size(text: str | int) -> int:
    """Bytes from ``4294967296``, ``4G``, ``4GiB``, ``512M``, ``512MB``."""
    if isinstance(text, int) and not isinstance(text, bool):
        value = text
    else:
        raw = str(text).strip().upper().removesuffix("IB").removesuffix("B")
        unit = raw[-1:] if raw[-1:] in _SIZE_UNITS and raw[-1:] else ""
        number = raw[: len(raw) - len(unit)].strip()
        try:
            value = int(float(number) * _SIZE_UNITS[unit])
        except ValueError:
            raise ValueError(f"expected a size like 4G or 512M, got '{text}'") from None
    if value <= 0:
        raise ValueError(f"a size must be positive, got '{text}'")
    return value


def integer(text: Any) -> int:
    """An integer (not a boolean) from a number or its text."""
    if isinstance(text, bool):
        raise ValueError(f"expected an integer, got {text!r}")
    try:
        return int(text)
    except (TypeError, ValueError):
        raise ValueError(f"expected an integer, got {text!r}") from None


def non_negative_int(text: Any) -> int:
    """An integer >= 0."""
    value = integer(text)
    if value < 0:
        raise ValueError(f"must be 0 or more, got {value}")
    return value


def positive_int(text: Any) -> int:
    """An integer >= 1."""
    value = integer(text)
    if value < 1:
        raise ValueError(f"must be 1 or more, got {value}")
    return value


def seconds(text: Any) -> float:
    """A positive duration in seconds."""
    try:
        value = float(text)
    except (TypeError, ValueError):
        raise ValueError(f"expected seconds, got {text!r}") from None
    if not value > 0:
        raise ValueError(f"must be positive, got {text!r}")
    return value


def tolerance(value: Any) -> float:
    """A non-negative number (a TOML integer or float, not a string)."""
    if isinstance(value, bool) or not isinstance(value, int | float) or not value >= 0:
        raise ValueError(f"expected a non-negative number, got {value!r}")
    return float(value)


def string(value: Any) -> str:
    """A TOML string."""
    if not isinstance(value, str):
        raise ValueError(f"expected a string, got {value!r}")
    return value


def string_list(value: Any) -> tuple[str, ...]:
    """A list of strings, or one string of comma- or space-separated items."""
    if isinstance(value, str):
        return split_list(value)
    if not isinstance(value, list) or not all(isinstance(item, str) for item in value):
        raise ValueError(f"expected a list of strings, got {value!r}")
    return split_list(value)
