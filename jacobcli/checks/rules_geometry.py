"""Geometry rules: J140 inertia-implausible-for-geometry.

A link whose collision geometry is made of primitives (box, cylinder, sphere, capsule) has a
volume jacob can compute; spreading the link's mass uniformly over it gives the solid's
inertia, which the declared ``<inertia>`` should be within an order of magnitude of.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from typing import Any, NamedTuple

import numpy as np

from jacobcli.checks.model import CheckContext, Finding, Severity, Stage
from jacobcli.checks.registry import rule
from jacobcli.checks.rules_common import as_list, link_location, registered
from jacobcli.loading.validated_tree import validated_tree
from jacobcli.numerics import solid_inertia
from jacobcli.numerics.solid_inertia import Solid

ZERO_MOMENT_ABS = 1e-12
"""kg m^2: a principal moment at or below this (or 1e-9 of the largest) counts as zero."""

DENSEST_MATERIAL = 22_600.0
"""kg/m^3, osmium: a link denser than this over its collision shapes does not fit in them
(the shapes are stand-ins, such as a 1 mm sphere), so they say nothing about its inertia."""

AIR_DENSITY = 1.2
"""kg/m^3: a link lighter than the air in its collision shapes has a placeholder mass (meant
massless, such as 1e-6 kg), and so a placeholder inertia: nothing to compare."""


class LinkSolid(NamedTuple):
    """What J140 compares for one link: the declared inertia and the solid's (link axes)."""

    name: str
    mass: float
    volume: float
    declared: np.ndarray
    solid: np.ndarray
    shapes: tuple[str, ...]

    @property
    def density(self) -> float:
        """The mass over the shapes' total volume (kg/m^3)."""
        return self.mass / self.volume


def _numbers(text: str | None, count: int, default: tuple[float, ...] | None) -> tuple[float, ...]:
    if text is None:
        if default is None:
            raise ValueError("missing")
        return default
    values = tuple(float(part) for part in text.split())
    if len(values) != count or not all(math.isfinite(v) for v in values):
        raise ValueError("malformed")
    return values


def _placement(element: Any) -> tuple[np.ndarray, np.ndarray]:
    origin = element.find("origin")
    xyz = _numbers(origin.get("xyz") if origin is not None else None, 3, (0.0, 0.0, 0.0))
    rpy = _numbers(origin.get("rpy") if origin is not None else None, 3, (0.0, 0.0, 0.0))
    return solid_inertia.rpy_matrix(*rpy), np.array(xyz, dtype=float)


def _shape(geometry: Any) -> tuple[float, np.ndarray, str] | None:
    """Volume, unit inertia and a description of a primitive; None for meshes and others."""
    shapes = list(geometry) if geometry is not None else []
    if len(shapes) != 1:
        return None
    shape = shapes[0]
    if shape.tag == "box":
        size = _numbers(shape.get("size"), 3, None)
        volume, unit = solid_inertia.box(size)
        text = "box " + " x ".join(f"{v:g}" for v in size) + " m"
    elif shape.tag in ("cylinder", "capsule"):
        radius = _numbers(shape.get("radius"), 1, None)[0]
        length = _numbers(shape.get("length"), 1, None)[0]
        make = solid_inertia.cylinder if shape.tag == "cylinder" else solid_inertia.capsule
        volume, unit = make(radius, length)
        text = f"{shape.tag} r {radius:g} m, length {length:g} m"
    elif shape.tag == "sphere":
        radius = _numbers(shape.get("radius"), 1, None)[0]
        volume, unit = solid_inertia.sphere(radius)
        text = f"sphere r {radius:g} m"
    else:
        return None
    return (volume, unit, text) if volume > 0 else None


def link_solid(link: Any) -> LinkSolid | None:
    """The declared and the solid inertia of a ``<link>`` element, both about their centres
    and in link axes; None unless it has a positive mass, an inertia and only primitive
    collision geometry with a volume."""
    inertial, collisions = link.find("inertial"), link.findall("collision")
    if inertial is None or not collisions:
        return None
    try:
        mass = _numbers(inertial.find("mass").get("value"), 1, None)[0]
        element = inertial.find("inertia")
        xx, xy, xz, yy, yz, zz = (
            _numbers(element.get(key, "0"), 1, None)[0]
            for key in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
        )
        rotation, _ = _placement(inertial)
        solids, shapes = [], []
        for collision in collisions:
            shape = _shape(collision.find("geometry"))
            if shape is None:
                return None
            volume, unit, text = shape
            placement = _placement(collision)
            solids.append(Solid(volume, unit, *placement))
            shapes.append(text)
    except (AttributeError, ValueError):
        return None  # malformed numbers are J110's findings
    if not mass > 0:
        return None
    declared = rotation @ np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]) @ rotation.T
    _, solid = solid_inertia.combined_inertia(solids, mass)
    volume = sum(s.volume for s in solids)
    return LinkSolid(str(link.get("name", "")), mass, volume, declared, solid, tuple(shapes))


def implausibility(link: LinkSolid, factor: float) -> tuple[str, dict[str, Any]] | None:
    """Why ``link``'s declared inertia cannot be that of its shapes (None when it can).

    Too large: along some direction ``u``, ``u^T I u`` above ``factor`` times the solid's (a
    body inside the shapes reaches at most about 4 times: all its mass on their surface).
    Too small: the trace (twice the mean squared distance of the mass from its centre, per
    kg) below 1/``factor`` of the solid's, or a zero principal moment; mass may gather near
    the centre along one direction (a motor in a long housing), not in all of them at once.
    """
    if not AIR_DENSITY <= link.density <= DENSEST_MATERIAL:
        return None
    declared = np.linalg.eigvalsh(link.declared)
    tolerance = max(ZERO_MOMENT_ABS, 1e-9 * float(abs(declared).max()))
    if declared[0] < -tolerance:
        return None  # a negative moment is J122's finding
    expected = np.linalg.eigvalsh(link.solid)
    shown = ", ".join(f"{v:.3g}" for v in expected)
    data: dict[str, Any] = {
        "principal_moments": as_list(declared),
        "solid_principal_moments": as_list(expected),
        "density": link.density,
    }
    if declared[0] <= tolerance:
        moments = ", ".join(f"{v:.3g}" for v in declared)
        return f"has a zero principal moment ({moments} kg m^2); a solid has {shown}", data
    factors = solid_inertia.relative_factors(link.declared, link.solid)
    high, direction = factors.high, factors.high_direction
    direction = direction * (1.0 if direction[np.argmax(abs(direction))] > 0 else -1.0)
    trace_ratio = float(np.trace(link.declared) / np.trace(link.solid))
    data.update(high=high, direction=as_list(direction), trace_ratio=trace_ratio)
    moments = ", ".join(f"{v:.3g}" for v in declared)
    if high > factor:
        axis = ", ".join(f"{v:.2f}" for v in np.round(direction, 2) + 0.0)
        return (
            f"inertia about ({axis}) in link axes is {high:.3g}x a solid's, above {factor:g}x "
            f"(principal moments {moments} kg m^2, solid {shown})",
            data,
        )
    if trace_ratio < 1.0 / factor:
        return (
            f"inertia is {trace_ratio:.3g}x a solid's (trace), below 1/{factor:g} "
            f"(principal moments {moments} kg m^2, solid {shown})",
            data,
        )
    return None


@rule(
    "J140",
    "inertia-implausible-for-geometry",
    severity=Severity.WARNING,
    stage=Stage.DESCRIPTION,
    options={"factor": 10.0},
)
def inertia_implausible_for_geometry(
    context: CheckContext, options: Mapping[str, Any]
) -> Iterator[Finding]:
    """A link's inertia is implausible for its collision geometry filled with its mass.

    What: for a link whose ``<collision>`` elements are all primitives (``box``, ``cylinder``,
    ``sphere``, ``capsule``), its mass spread uniformly over them (in proportion to volume;
    overlaps count twice) gives a solid's inertia about its centre, each shape rotated by its
    collision ``<origin rpy>`` and moved to the common centre (parallel axes). The declared
    ``<inertia>``, rotated by the ``<inertial>`` origin into the same link axes, is too large
    when along some direction it exceeds ``factor`` (10) times the solid's: a body inside its
    shapes reaches at most about 4 times (all its mass on their surface). It is too small when
    its trace is below 1/``factor`` of the solid's, or when a principal moment is zero (a rod
    or a point: no body with volume has one). Not checked: links with a mesh, no collision,
    no positive mass, a negative moment (J122), denser than osmium over their shapes (the
    shapes are stand-ins that cannot hold the mass, such as a 1 mm sphere) or lighter than the
    air in them (a placeholder mass such as 1e-6 kg, meant massless).

    Why: the inertia of a solid the size of the collision shapes bounds what is plausible; a
    factor of ten away is a unit mistake (g mm^2 as kg m^2), an inertia about the joint
    instead of the centre of mass, a copied tensor, or a placeholder such as ``ixx="1"`` on
    a 200 g link. Dynamics, gravity compensation and simulation then move the link wrongly.

    Failing: a 1 kg box of 10 cm (solid: 1.7e-3 kg m^2) declared with 1 kg m^2::

        <inertial><mass value="1"/>
          <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
        <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>

    Passing::

        <inertial><mass value="1"/>
          <inertia ixx="0.0017" ixy="0" ixz="0" iyy="0.0017" iyz="0" izz="0.0017"/></inertial>
        <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
    """
    description = context.description
    if description is None:
        return
    factor = float(options["factor"])
    root = validated_tree(
        description.urdf_text, description.display_name, context.load_options.limits
    )
    found = registered("J140")
    for element in root.findall("link"):
        link = link_solid(element)
        problem = implausibility(link, factor) if link is not None else None
        if link is None or problem is None:
            continue
        reason, data = problem
        message = (
            f"link '{link.name}' ({link.mass:g} kg; collision {'; '.join(link.shapes)}): {reason}"
        )
        yield found.finding(
            message,
            link_location(context, link.name),
            mass=link.mass,
            geometry=list(link.shapes),
            factor=factor,
            **data,
        )
