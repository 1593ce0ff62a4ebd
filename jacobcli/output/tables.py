"""Small rich building blocks shared by the table renderers (rich loads only to build a table)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from jacobcli.output.text import safe

if TYPE_CHECKING:
    from rich.table import Table


def number(value: float | None, digits: int = 6) -> str:
    """Format a number compactly (``-`` for None, ``inf``/``nan`` spelled out)."""
    if value is None:
        return "-"
    if not math.isfinite(value):
        return str(value)
    if value == 0:
        return "0"
    return f"{value:.{digits}g}"


def vector(values: Sequence[float] | np.ndarray, digits: int = 6) -> str:
    """A vector as ``[a, b, c]``."""
    return "[" + ", ".join(number(float(v), digits) for v in values) + "]"


def matrix_table(
    matrix: np.ndarray,
    rows: Sequence[str],
    cols: Sequence[str],
    *,
    title: str | None = None,
    digits: int = 5,
) -> Table:
    """A labelled matrix as a rich table (first column: row labels)."""
    from rich.table import Table

    table = Table(
        title=safe(title) if title else None,
        show_lines=False,
        header_style="bold",
        min_width=len(title) + 4 if title else None,  # narrow matrices would wrap the title
    )
    table.add_column("", style="bold")
    for col in cols:
        table.add_column(safe(col), justify="right")
    for label, row in zip(rows, np.atleast_2d(matrix), strict=False):
        table.add_row(safe(label), *(number(float(v), digits) for v in row))
    return table


def key_value_table(pairs: Sequence[tuple[str, str]], *, title: str | None = None) -> Table:
    """Two-column table of already-safe values, keys escaped."""
    from rich.table import Table

    table = Table(title=safe(title) if title else None, show_header=False, box=None, pad_edge=False)
    table.add_column(style="bold")
    table.add_column()
    for key, value in pairs:
        table.add_row(safe(key), value)
    return table
