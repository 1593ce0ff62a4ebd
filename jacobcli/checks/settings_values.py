"""Converters for configuration values: lists, severities, sizes and bounded numbers.

Each raises :class:`ValueError` with a message naming what was expected; the callers add
where the value came from (a file key, an environment variable, an option).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from jacobcli import bounds
from jacobcli.checks.model import Severity

GIB = 1024**3
REPORT_FORMATS = ("table", "concise", "json", "junit", "github", "sarif", "markdown", "gitlab")
"""The formats ``check`` writes (``--format``, ``JACOB_FORMAT``, ``output-format``)."""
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


def parse_report_format(value: Any) -> str:
    """One of :data:`REPORT_FORMATS`."""
    if not isinstance(value, str) or value.strip() not in REPORT_FORMATS:
        shown = repr(value) if isinstance(value, str) else type(value).__name__
        raise ValueError(f"expected one of {', '.join(REPORT_FORMATS)}, got {shown}")
    return value.strip()


MAX_SIZE = bounds.MAX_MEMORY_MIB * 1024**2
"""The largest size: 16 TiB (``1e20`` overflows ``setrlimit``)."""


def parse_size(text: str | int) -> int:
    """Bytes from ``4294967296``, ``4G``, ``4GiB``, ``512M``, ``512MB``: positive, <= 16 TiB."""
    expected = "a size like 4G or 512M, at most 16T"
    if isinstance(text, int) and not isinstance(text, bool):
        value: float = text
    elif isinstance(text, str):
        raw = text.strip().upper().removesuffix("IB").removesuffix("B")
        unit = raw[-1:] if raw[-1:] in _SIZE_UNITS and raw[-1:] else ""
        try:
            value = bounds.parse_float(raw[: len(raw) - len(unit)]) * _SIZE_UNITS[unit]
        except ValueError:
            raise ValueError(f"expected {expected}, got {text!r}") from None
    else:
        raise ValueError(f"expected {expected}, got {text!r}")
    if not 0 < value <= MAX_SIZE:  # NaN fails too
        raise ValueError(f"expected {expected} (positive), got {text!r}")
    return int(value)


def bounded(bound: bounds.Bound, *, text: bool) -> Callable[[Any], Any]:
    """A converter checking ``bound`` (``text``: the source writes numbers as text)."""

    def convert(value: Any) -> Any:
        return bound.convert(value, text=text)

    return convert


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
