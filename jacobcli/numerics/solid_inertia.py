"""Inertia of uniform solids and how far another tensor is from one (numpy only).

Tensors are 3 x 3 in kg m^2 about the solid's centre of mass. Primitive shapes follow URDF:
a box of ``size`` (x, y, z) centred on its origin, a cylinder or capsule of ``radius`` and
``length`` along its z axis (a capsule's length is its cylinder's, between the hemisphere
centres), a sphere of ``radius``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np


class Solid(NamedTuple):
    """A uniform solid placed in a link: volume (m^3), unit-mass inertia about its centre in
    its own axes, and its placement (``rotation``, ``centre``) in the link frame."""

    volume: float
    unit_inertia: np.ndarray
    rotation: np.ndarray
    centre: np.ndarray


def rpy_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """URDF's fixed-axis roll-pitch-yaw: ``Rz(yaw) @ Ry(pitch) @ Rx(roll)``."""
    cr, sr, cp, sp, cy, sy = (f(a) for a in (roll, pitch, yaw) for f in (math.cos, math.sin))
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def box(size: Sequence[float]) -> tuple[float, np.ndarray]:
    """Volume and unit-mass central inertia of a box of edges ``size`` (m)."""
    x, y, z = (float(v) for v in size)
    return x * y * z, np.diag([y * y + z * z, x * x + z * z, x * x + y * y]) / 12.0


def cylinder(radius: float, length: float) -> tuple[float, np.ndarray]:
    """Volume and unit-mass central inertia of a solid cylinder along z."""
    r2, h2 = radius * radius, length * length
    across = (3 * r2 + h2) / 12.0
    return math.pi * r2 * length, np.diag([across, across, r2 / 2.0])


def sphere(radius: float) -> tuple[float, np.ndarray]:
    """Volume and unit-mass central inertia of a solid sphere."""
    return 4.0 / 3.0 * math.pi * radius**3, np.eye(3) * (0.4 * radius * radius)


def capsule(radius: float, length: float) -> tuple[float, np.ndarray]:
    """Volume and unit-mass central inertia of a capsule along z (cylinder plus two caps)."""
    r, h = float(radius), float(length)
    v_cylinder, v_caps = math.pi * r * r * h, 4.0 / 3.0 * math.pi * r**3
    volume = v_cylinder + v_caps
    m_cylinder, m_caps = v_cylinder / volume, v_caps / volume
    axial = m_cylinder * r * r / 2.0 + m_caps * 0.4 * r * r
    across = m_cylinder * (3 * r * r + h * h) / 12.0 + m_caps * (
        0.4 * r * r + h * h / 4.0 + 3.0 * h * r / 8.0
    )
    return volume, np.diag([across, across, axial])


def combined_inertia(solids: Sequence[Solid], mass: float) -> tuple[np.ndarray, np.ndarray]:
    """Centre and central inertia (link axes) of ``mass`` spread uniformly over ``solids``.

    Each solid gets mass in proportion to its volume (overlaps count twice); inertias are
    rotated into the link frame (``R I R^T``) and moved to the common centre (parallel axes).
    """
    volume = sum(s.volume for s in solids)
    masses = [mass * s.volume / volume for s in solids]
    centre = sum(m * s.centre for m, s in zip(masses, solids, strict=True)) / mass
    tensor = np.zeros((3, 3))
    for m, s in zip(masses, solids, strict=True):
        d = s.centre - centre
        tensor += m * (s.rotation @ s.unit_inertia @ s.rotation.T)
        tensor += m * (float(d @ d) * np.eye(3) - np.outer(d, d))
    return np.asarray(centre, dtype=float), tensor


class RelativeFactors(NamedTuple):
    """The extreme ratios ``u^T I u / u^T I_ref u`` and the unit directions that reach them."""

    low: float
    high: float
    low_direction: np.ndarray
    high_direction: np.ndarray


def relative_factors(tensor: np.ndarray, reference: np.ndarray) -> RelativeFactors:
    """The smallest and largest ``u^T I u / u^T I_ref u`` over directions ``u``.

    The generalized eigenvalues of ``(tensor, reference)``: 1 and 1 when they are equal, and
    independent of the axes both are written in (the directions are in those axes);
    ``reference`` must be positive definite.
    """
    lower = np.linalg.cholesky(np.asarray(reference, dtype=float))
    inverse = np.linalg.inv(lower)
    scaled = inverse @ np.asarray(tensor, dtype=float) @ inverse.T
    values, vectors = np.linalg.eigh((scaled + scaled.T) / 2.0)
    directions = inverse.T @ vectors  # u = L^-T y
    directions /= np.linalg.norm(directions, axis=0)
    return RelativeFactors(float(values[0]), float(values[-1]), directions[:, 0], directions[:, -1])
