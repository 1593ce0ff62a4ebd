"""Joint checks: type (J109), ends (J104), origin (J124), axis (J111, J112), limits (J113-J115,
J125) and the joint's other numbers (J110)."""

from __future__ import annotations

import difflib
import math

from lxml import etree

from jacobcli.loading.structure_pass import RELATIVE_TOLERANCE, ValidationPass

JOINT_TYPES = frozenset({"revolute", "continuous", "prismatic", "fixed", "floating", "planar"})
ONE_DOF_TYPES = frozenset({"revolute", "continuous", "prismatic"})
AXIS_TYPES = ONE_DOF_TYPES | {"planar"}
LIMITED_TYPES = frozenset({"revolute", "prismatic"})
SUSPICIOUS_ORIGIN_METRES = 10.0
MIN_AXIS_LENGTH = 1e-9
"""Shorter axes are noise, not directions (Eigen leaves one below 1.5e-154 unnormalised)."""
MAX_AXIS_LENGTH = 1e150
"""Longer axes overflow when squared: Pinocchio's normalised axis becomes zero."""
SUSPICIOUS_REVOLUTE_SPAN_RAD = 4 * 2 * math.pi

_LIMIT_KEYS = ("lower", "upper", "effort", "velocity")
SINGLE_ELEMENTS = frozenset({"parent", "child", "origin", "axis", "limit", "mimic"})
"""A joint's elements that URDF allows once: parsers take the first and ignore the rest."""
_JOINT_SCALARS = {
    "dynamics": ("damping", "friction"),
    "calibration": ("rising", "falling"),
    "safety_controller": ("soft_lower_limit", "soft_upper_limit", "k_position", "k_velocity"),
    "mimic": ("multiplier", "offset"),
}


def check_joint(state: ValidationPass, joint: etree._Element) -> None:
    """Check one ``<joint>``; record its edge and its mimic for the tree and mimic checks."""
    first: dict[str, etree._Element] = {}
    for element in joint:
        tag = element.tag
        if tag in SINGLE_ELEMENTS and tag in first:
            state.warn(
                "J126",
                element,
                f"{state.owner} has a second <{tag}> (the first is at "
                f"{state.where(first[tag])}); parsers read only the first",
            )
        first.setdefault(tag, element)
        for attribute in _JOINT_SCALARS.get(tag, ()):
            state.scalar(element, attribute)
    kind = _joint_type(state, joint)
    _check_origin(state, first.get("origin"))
    parent = _joint_end(state, joint, first.get("parent"), "parent")
    child = _joint_end(state, joint, first.get("child"), "child")
    if child is not None:
        state.named_children.add(child)
        if parent is not None:
            state.edges.append((parent, child, joint))
    _check_axis(state, first.get("axis"), kind)
    mimic = first.get("mimic")
    if mimic is not None:
        state.mimics.append((state.subject, mimic.get("joint"), mimic))
    _check_limit(state, joint, first.get("limit"), kind, is_mimic=mimic is not None)


def _check_origin(state: ValidationPass, origin: etree._Element | None) -> None:
    if origin is None:
        return
    state.numbers(origin, "rpy", 3)
    xyz = state.numbers(origin, "xyz", 3)
    if xyz is not None and math.hypot(*xyz) > SUSPICIOUS_ORIGIN_METRES:
        distance = f"{math.hypot(*xyz):.3g} m"
        state.warn(
            "J124",
            origin,
            f"{state.owner} origin is {distance} from its parent link "
            f"(more than {SUSPICIOUS_ORIGIN_METRES:g} m)",
        )


def _check_axis(state: ValidationPass, axis: etree._Element | None, kind: str | None) -> None:
    direction = state.numbers(axis, "xyz", 3)
    if axis is None or direction is None or kind not in AXIS_TYPES:
        return
    norm = math.hypot(*direction)
    if norm == 0:
        state.error("J111", axis, f"{kind} {state.owner} has axis 0 0 0")
    elif norm < MIN_AXIS_LENGTH or norm > MAX_AXIS_LENGTH:
        state.error(
            "J111",
            axis,
            f"{kind} {state.owner} has axis {axis.get('xyz', '').strip()} of length {norm:.3g}: "
            f"too {'short' if norm < 1 else 'long'} to be a direction (Pinocchio cannot "
            "normalise it)",
        )
    elif abs(norm - 1) > RELATIVE_TOLERANCE:
        state.warn(
            "J112",
            axis,
            f"{state.owner} axis has length {norm:.6g}, not 1 (Pinocchio normalises it)",
        )


def _joint_type(state: ValidationPass, joint: etree._Element) -> str | None:
    kind = joint.get("type")
    if kind in JOINT_TYPES:
        return kind
    if kind is None:
        state.error("J109", joint, f"{state.owner} has no type")
        return None
    close = difflib.get_close_matches(kind.lower(), sorted(JOINT_TYPES), n=1)
    hint = f"; did you mean '{close[0]}'? (types are case-sensitive)" if close else ""
    state.error("J109", joint, f"{state.owner} has unknown type {kind!r}{hint}")
    return None


def _joint_end(
    state: ValidationPass, joint: etree._Element, element: etree._Element | None, end: str
) -> str | None:
    link = element.get("link") if element is not None else None
    if not link:
        state.error("J104", joint, f"{state.owner} has no <{end} link=...>")
        return None
    if link not in state.links:
        state.error("J104", joint, f"{state.owner} {end} link '{link}' is not declared")
        return None
    return link


def _check_limit(
    state: ValidationPass,
    joint: etree._Element,
    limit: etree._Element | None,
    kind: str | None,
    is_mimic: bool,
) -> None:
    if limit is None:
        if kind in LIMITED_TYPES:
            state.error("J113", joint, f"{kind} {state.owner} has no <limit>")
        return
    present = limit.attrib
    lower, upper, effort, velocity = (
        state.scalar(limit, key) if key in present else None for key in _LIMIT_KEYS
    )
    missing = " and ".join(key for key in ("effort", "velocity") if key not in present)
    if missing:
        state.error("J113", limit, f"<limit> of {state.owner} lacks required {missing}")
    if kind in ONE_DOF_TYPES and not is_mimic:
        for key, value in (("effort", effort), ("velocity", velocity)):
            if value is not None and value <= 0:
                state.warn("J115", limit, f"{state.owner} has {key} limit {value:g}")
    if kind not in LIMITED_TYPES:
        return
    unbounded = " and ".join(key for key in ("lower", "upper") if key not in present)
    if unbounded:
        state.warn(
            "J113", limit, f"<limit> of {kind} {state.owner} lacks {unbounded} (defaults to 0)"
        )
    low = 0.0 if lower is None else lower
    high = 0.0 if upper is None else upper
    if low > high:
        state.error("J114", limit, f"{state.owner} lower limit {low:g} > upper limit {high:g}")
    elif kind == "revolute" and high - low > SUSPICIOUS_REVOLUTE_SPAN_RAD:
        state.warn(
            "J125",
            limit,
            f"{state.owner} limits span {high - low:.4g} rad, more than "
            "4 turns (degrees? or should it be continuous?)",
        )
