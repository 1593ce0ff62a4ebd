"""Workspace statistics of sampled frame positions (numpy only): distances and a bounding box."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

PERCENTILES = (1.0, 5.0, 25.0, 50.0, 75.0, 95.0, 99.0)
"""Percentiles of the distance that a reach summary reports."""


class DistanceSummary(NamedTuple):
    """Distances of sampled points from an origin (m) and their axis-aligned bounding box.

    ``percentiles`` pairs each percentile with its distance (linear interpolation between
    samples); ``farthest`` is the index of the sample at ``maximum``.
    """

    samples: int
    minimum: float
    maximum: float
    mean: float
    percentiles: tuple[tuple[float, float], ...]
    farthest: int
    box_min: np.ndarray
    box_max: np.ndarray


def distance_summary(
    points: np.ndarray, percentiles: tuple[float, ...] = PERCENTILES
) -> DistanceSummary:
    """Summarise ``points`` (n x 3, in the origin's frame): distance statistics and the box."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    if points.shape[0] == 0:
        raise ValueError("a distance summary needs at least one point")
    distances = np.linalg.norm(points, axis=1)
    values = np.percentile(distances, percentiles)
    return DistanceSummary(
        samples=int(points.shape[0]),
        minimum=float(distances.min()),
        maximum=float(distances.max()),
        mean=float(distances.mean()),
        percentiles=tuple((float(p), float(v)) for p, v in zip(percentiles, values, strict=True)),
        farthest=int(np.argmax(distances)),
        box_min=points.min(axis=0),
        box_max=points.max(axis=0),
    )
