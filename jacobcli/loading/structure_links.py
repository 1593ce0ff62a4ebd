"""Link checks: numbers, duplicate elements (J144), negative masses (J121), inertias (J122, J123).

A zero mass is judged where it matters, with the tree in view: J134 (``checks/rules_dynamics``).
"""

from __future__ import annotations

from collections.abc import Mapping

from lxml import etree

from jacobcli.loading.structure_pass import RELATIVE_TOLERANCE, ValidationPass
from jacobcli.severity import Severity

INERTIA_ABS_TOLERANCE = 1e-12  # kg m^2: below this a principal moment counts as zero

_INERTIA_KEYS = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
_GEOMETRY_NUMBERS = {
    "box": (("size", 3),),
    "cylinder": (("radius", 1), ("length", 1)),
    "capsule": (("radius", 1), ("length", 1)),
    "sphere": (("radius", 1),),
    "mesh": (("scale", 3),),
}


SINGLE_LINK_ELEMENTS: Mapping[str, frozenset[str]] = {
    "link": frozenset({"inertial"}),
    "inertial": frozenset({"origin", "mass", "inertia"}),
    "visual": frozenset({"origin", "geometry", "material"}),
    "collision": frozenset({"origin", "geometry"}),
}
"""Elements URDF allows once inside a link (and its parts): parsers read the first only."""


def check_duplicates(state: ValidationPass, link: etree._Element) -> None:
    """J144: a second ``<inertial>``, ``<mass>``, ``<geometry>`` (or a second shape in one
    ``<geometry>``) that every parser silently drops."""
    parts = [link, *link.iterchildren("inertial", "visual", "collision")]
    for part in parts:
        single = SINGLE_LINK_ELEMENTS[part.tag]
        first: dict[str, etree._Element] = {}
        for element in part.iterchildren(*single):
            if element.tag in first:
                state.warn(
                    "J144",
                    element,
                    f"{state.owner} has a second <{element.tag}> in its <{part.tag}> (the first "
                    f"is at {state.where(first[element.tag])}); parsers read only the first",
                )
            first.setdefault(element.tag, element)
        for geometry in part.iterchildren("geometry") if part.tag != "link" else ():
            shapes = [e for e in geometry if isinstance(e.tag, str)]
            for extra in shapes[1:]:
                state.warn(
                    "J144",
                    extra,
                    f"{state.owner} has a second shape <{extra.tag}> in one <geometry> (the first "
                    f"is <{shapes[0].tag}>); parsers read only the first",
                )


def check_link(state: ValidationPass, link: etree._Element) -> None:
    """Check a ``<link>``'s numbers and mass; queue its inertia for :func:`check_inertias`."""
    check_duplicates(state, link)
    for part in link.iterchildren("visual", "collision"):
        state.origin(part)
        for shape in part.iterfind("geometry/*"):
            for attribute, count in _GEOMETRY_NUMBERS.get(shape.tag, ()):
                state.numbers(shape, attribute, count)
    inertial = link.find("inertial")
    if inertial is None:
        return
    state.origin(inertial)
    mass_element, inertia = inertial.find("mass"), inertial.find("inertia")
    for tag, child in (("mass", mass_element), ("inertia", inertia)):
        if child is None:
            state.error("J110", inertial, f"<inertial> of {state.owner} has no <{tag}>")
    mass = state.scalar(mass_element, "value", required=True)
    if mass is not None and mass_element is not None and mass < 0:
        state.add("J121", Severity.ERROR, mass_element, f"{state.owner} has mass {mass:g} kg")
    if inertia is not None:
        values = [state.scalar(inertia, key, required=True) for key in _INERTIA_KEYS]
        if all(value is not None for value in values):
            moments = [value for value in values if value is not None]
            state.inertias.append((state.subject, inertia, moments))


def check_inertias(state: ValidationPass) -> None:
    """Check every queued inertia tensor at once (one batched eigenvalue call).

    Principal moments must be >= 0 (J122, error) and obey the triangle inequality (J123,
    warning: physically impossible but still a usable positive tensor).
    """
    if not state.inertias:
        return
    import numpy as np

    tensors = np.array(
        [
            [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]
            for _, _, (xx, xy, xz, yy, yz, zz) in state.inertias
        ]
    )
    principal = np.linalg.eigvalsh(tensors)
    for (name, element, _), moments in zip(state.inertias, principal, strict=True):
        low, mid, high = (float(m) for m in moments)
        tolerance = max(RELATIVE_TOLERANCE * max(abs(low), abs(high)), INERTIA_ABS_TOLERANCE)
        shown = f"principal moments {low:.4g}, {mid:.4g}, {high:.4g} kg m^2"
        if low < -tolerance:
            message = f"inertia of link '{name}' has a negative principal moment: {shown}"
            state.add("J122", Severity.ERROR, element, message, name)
        elif low + mid < high - tolerance:
            message = (
                f"inertia of link '{name}' violates the triangle inequality "
                f"({low:.4g} + {mid:.4g} < {high:.4g}): {shown}"
            )
            state.add("J123", Severity.WARNING, element, message, name)
