"""Equal-width histograms of workspace statistics (``jacob svd``'s bars, ``report``'s plots)."""

from __future__ import annotations

from collections.abc import Iterable
from typing import NamedTuple

import numpy as np

DEFAULT_BINS = 12


class Histogram(NamedTuple):
    """Counts of the finite values in ``bins`` equal-width bins from ``edges[0]`` to ``edges[-1]``.

    Bin ``i`` holds ``edges[i] <= value < edges[i + 1]`` (the last bin includes its right edge);
    ``missing`` counts the values that were NaN or infinite (a frame no joint moves).
    """

    edges: tuple[float, ...]
    counts: tuple[int, ...]
    missing: int

    @property
    def total(self) -> int:
        """Number of finite values counted."""
        return sum(self.counts)


def histogram(values: Iterable[float], bins: int = DEFAULT_BINS) -> Histogram:
    """Histogram of ``values`` over their finite range (one bin when all are equal)."""
    array = np.asarray(list(values), dtype=float)
    finite = array[np.isfinite(array)]
    missing = int(array.size - finite.size)
    if finite.size == 0:
        return Histogram((), (), missing)
    low, high = float(finite.min()), float(finite.max())
    if high <= low:
        return Histogram((low, high), (int(finite.size),), missing)
    counts, edges = np.histogram(finite, bins=bins, range=(low, high))
    return Histogram(tuple(float(e) for e in edges), tuple(int(c) for c in counts), missing)
