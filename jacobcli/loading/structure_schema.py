"""J127 ``urdf-schema``: elements and attributes checked against the URDF specification.

The specification is the ROS URDF XML format as urdfdom reads it (its ``urdf.xsd``): what may
appear in ``<robot>``, ``<link>``, ``<joint>`` and their parts, and which attributes each
element has. Parsers silently ignore what they do not know, so a misspelt name (``<orgin>``,
``typ=``, ``<axis xzy=...>``) leaves the default in place (identity origin, axis ``1 0 0``)
without a word. Extension elements robots carry (``<gazebo>``, ``<ros2_control>``,
``<transmission>``, ``<sensor>``) are accepted and not looked into.

Severity, by what the unknown name does to the robot:

- error: a near miss of a name the element lacks (``<orgin>``, ``typ=``, ``<axis xzy=...>``),
  or an unknown attribute on an element whose only attribute is missing (``<axis v="0 0 1">``):
  the default is in force, the robot checked is not the one written (the message names the
  default), and the model is not built, since its findings would only be consequences;
- warning: a URDF element in a place where URDF does not read it (``<origin>`` directly in a
  ``<link>``): the author meant something parsers ignore;
- info: any other name, an extension of some tool (PyBullet's ``<contact>``, a driver's limit
  attributes): true, harmless to the kinematics, and not checked; reported once per name and
  element kind per file so a description full of extensions gets a few lines, not hundreds.

``<material>`` inside ``<collision>`` is accepted: exporters write it, nothing reads it and a
collision has no appearance to get wrong.
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType
from typing import NamedTuple

from lxml import etree

from jacobcli.loading.structure_pass import ValidationPass
from jacobcli.severity import Severity


class ElementSpec(NamedTuple):
    """What an element may hold: attributes (name -> default, None if required or no default)
    and child elements (tag -> spec). ``opaque`` elements are extensions not looked into."""

    attributes: Mapping[str, str | None] = MappingProxyType({})
    children: Mapping[str, ElementSpec] = MappingProxyType({})
    opaque: bool = False


def _spec(
    attributes: Mapping[str, str | None] | None = None,
    children: Mapping[str, ElementSpec] | None = None,
) -> ElementSpec:
    return ElementSpec(MappingProxyType(dict(attributes or {})), MappingProxyType(children or {}))


OPAQUE = ElementSpec(opaque=True)
_ORIGIN = _spec({"xyz": "0 0 0", "rpy": "0 0 0"})
_GEOMETRY = _spec(
    children={
        "box": _spec({"size": None}),
        "cylinder": _spec({"radius": None, "length": None}),
        "sphere": _spec({"radius": None}),
        "capsule": _spec({"radius": None, "length": None}),
        "mesh": _spec({"filename": None, "scale": "1 1 1"}),
    }
)
_MATERIAL = _spec(
    {"name": None}, {"color": _spec({"rgba": None}), "texture": _spec({"filename": None})}
)
_LINK = _spec(
    {"name": None, "type": None},
    {
        "inertial": _spec(
            children={
                "origin": _ORIGIN,
                "mass": _spec({"value": None}),
                "inertia": _spec(dict.fromkeys(("ixx", "ixy", "ixz", "iyy", "iyz", "izz"))),
            }
        ),
        "visual": _spec(
            {"name": None}, {"origin": _ORIGIN, "geometry": _GEOMETRY, "material": _MATERIAL}
        ),
        "collision": _spec(
            {"name": None},
            {
                "origin": _ORIGIN,
                "geometry": _GEOMETRY,
                "verbose": _spec({"value": None}),
                "material": OPAQUE,
            },
        ),
    },
)
_LIMIT_KEYS = ("lower", "upper", "effort", "velocity", "acceleration", "deceleration", "jerk")
_JOINT = _spec(
    {"name": None, "type": None},
    {
        "origin": _ORIGIN,
        "parent": _spec({"link": None}),
        "child": _spec({"link": None}),
        "axis": _spec({"xyz": "1 0 0"}),
        "calibration": _spec(dict.fromkeys(("reference_position", "rising", "falling"))),
        "dynamics": _spec(
            {"damping": "0", "friction": "0", "spring_reference": "0", "spring_stiffness": "0"}
        ),
        "limit": _spec({**dict.fromkeys(_LIMIT_KEYS), "lower": "0", "upper": "0"}),
        "safety_controller": _spec(
            {
                "soft_lower_limit": "0",
                "soft_upper_limit": "0",
                "k_position": "0",
                "k_velocity": None,
            }
        ),
        "mimic": _spec({"joint": None, "multiplier": "1", "offset": "0"}),
    },
)


def _all_tags(spec: ElementSpec) -> set[str]:
    tags: set[str] = set()
    pending = [spec]
    while pending:
        current = pending.pop()
        for tag, child in current.children.items():
            if tag not in tags:
                tags.add(tag)
                pending.append(child)
    return tags


ROBOT = _spec(
    {"name": None, "version": "1.0"},
    {
        "link": _LINK,
        "joint": _JOINT,
        "material": _MATERIAL,
        "transmission": OPAQUE,
        "gazebo": OPAQUE,
        "ros2_control": OPAQUE,
        "sensor": OPAQUE,
    },
)
"""The URDF specification, from ``<robot>`` down."""
_URDF_TAGS = frozenset(_all_tags(ROBOT))


ELEMENT_DEFAULTS = MappingProxyType(
    {"origin": 'the identity (xyz="0 0 0" rpy="0 0 0")', "axis": 'xyz="1 0 0"'}
)
"""What a parser uses when an optional element is missing (named when one is misspelt)."""


def check_schema(state: ValidationPass, root: etree._Element) -> None:
    """Report every element and attribute of ``root`` that the URDF specification lacks."""
    extensions: set[tuple[str, str]] = set()
    pending: list[tuple[etree._Element, ElementSpec]] = [(root, ROBOT)]
    while pending:  # linear and flat: descriptions have hundreds of thousands of elements
        element, spec = pending.pop()
        _check_attributes(state, element, spec, extensions)
        children = spec.children
        for child in element:
            child_spec = children.get(child.tag)
            if child_spec is None:
                if isinstance(child.tag, str):
                    _unknown_element(state, child, spec, extensions)
            elif child_spec.children:
                pending.append((child, child_spec))
            elif not child_spec.opaque:  # a leaf (<parent>, <axis>, ...): no need to queue it
                _check_attributes(state, child, child_spec, extensions)


def _check_attributes(
    state: ValidationPass,
    element: etree._Element,
    spec: ElementSpec,
    extensions: set[tuple[str, str]],
) -> None:
    allowed = spec.attributes
    for name in element.keys():  # noqa: SIM118 - lxml: keys() lists attributes, not children
        if name not in allowed:
            _unknown_attribute(state, element, str(name), spec, extensions)


def _where(element: etree._Element) -> str:
    """``joint 'elbow'``, ``<geometry> of link 'forearm'``, ``<robot>``."""
    if element.tag in ("link", "joint"):
        return f"{element.tag} '{element.get('name')}'"
    if element.tag == "robot":
        return "<robot>"
    owner = next((a for a in element.iterancestors() if a.tag in ("link", "joint")), None)
    return f"<{element.tag}>" + (f" of {_where(owner)}" if owner is not None else "")


def _unknown_attribute(
    state: ValidationPass,
    element: etree._Element,
    name: str,
    spec: ElementSpec,
    extensions: set[tuple[str, str]],
) -> None:
    if name.startswith("{"):
        return  # namespaced attributes (xmlns-bound extensions) are not URDF's
    missing = [a for a in spec.attributes if a not in element.attrib]
    message = f"{_where(element)} has an attribute '{name}' URDF does not define"
    meant = _near_miss(name, missing)
    if meant is None and len(spec.attributes) == 1 and missing:
        meant = missing[0]  # <axis v="0 0 1">: the element's one attribute is missing
    if meant is None:
        _extension(state, element, f"{element.tag}@{name}", message, extensions)
        return
    default = spec.attributes[meant]
    used = f', so the default {meant}="{default}" is used' if default else ""
    message += f": did you mean '{meant}'? It is missing{used}"
    state.add("J127", Severity.ERROR, element, message, subject=_subject(element))


def _unknown_element(
    state: ValidationPass,
    element: etree._Element,
    parent: ElementSpec,
    extensions: set[tuple[str, str]],
) -> None:
    tag = str(element.tag)
    if tag == "robot":
        return  # a nested robot is J145 nested-robot's error
    container = element.getparent()
    assert container is not None
    where = _where(container)
    present = {str(c.tag) for c in container}
    meant = _near_miss(tag, [t for t in parent.children if t not in present])
    message = f"{where} has an element <{tag}> URDF does not define"
    if meant is not None:
        default = ELEMENT_DEFAULTS.get(meant)
        used = f", so the default {default} is used" if default else ""
        message += f": did you mean <{meant}>? It is missing{used}"
        state.add("J127", Severity.ERROR, element, message, subject=_subject(element))
    elif tag in _URDF_TAGS:
        message = (
            f"{where} has a <{tag}> element, which URDF does not read there "
            "(parsers ignore it: it has no effect)"
        )
        state.add("J127", Severity.WARNING, element, message, subject=_subject(element))
    else:
        _extension(state, element, f"{container.tag}/{tag}", message, extensions)


def _extension(
    state: ValidationPass,
    element: etree._Element,
    key: str,
    message: str,
    seen: set[tuple[str, str]],
) -> None:
    """An extension name: info, once per name and element kind (the first occurrence)."""
    kind = _kind(element)
    if (kind, key) in seen:
        return
    seen.add((kind, key))
    state.add(
        "J127",
        Severity.INFO,
        element,
        f"{message} (an extension parsers ignore; not checked; reported once per file)",
        subject=_subject(element),
    )


def _kind(element: etree._Element) -> str:
    return next((str(a.tag) for a in element.iterancestors() if a.tag in ("link", "joint")), "")


def _subject(element: etree._Element) -> str | None:
    for ancestor in (element, *element.iterancestors()):
        if ancestor.tag in ("link", "joint"):
            return ancestor.get("name")
    return None


def _near_miss(name: str, candidates: list[str]) -> str | None:
    """The candidate ``name`` is a typo of (one edit or one swap away, same first letter, or a
    reordering of the same letters), if exactly one is."""
    hits = [c for c in candidates if _is_typo(name.lower(), c.lower())]
    return hits[0] if len(hits) == 1 else None


def _is_typo(written: str, meant: str) -> bool:
    if written == meant or min(len(written), len(meant)) < 3:
        return False
    if sorted(written) == sorted(meant):
        return True  # letters swapped: xzy for xyz
    return written[0] == meant[0] and _distance(written, meant) <= (1 if len(meant) <= 4 else 2)


def _distance(a: str, b: str) -> int:
    """Levenshtein distance (names are short)."""
    previous = list(range(len(b) + 1))
    for i, char_a in enumerate(a, 1):
        current = [i]
        for j, char_b in enumerate(b, 1):
            current.append(
                min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (char_a != char_b))
            )
        previous = current
    return previous[-1]
