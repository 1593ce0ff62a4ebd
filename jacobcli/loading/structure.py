"""Structural validation of a strictly parsed URDF (see :mod:`jacobcli.loading.xml_strict`).

Checks names, the kinematic tree, joint types, numbers, axes, limits, mimics and inertias,
accumulating every problem with a stable rule id (:data:`RULES`). Nothing here recurses,
so chains and stars of tens of thousands of links are handled in linear time. Resource
caps (``max_links``, ``max_joints``, ``max_tree_depth``) raise
:class:`jacobcli.errors.ResourceLimitError`; everything else becomes a
:class:`StructureProblem`. Problems are errors except the warnings J112, J115, J120,
J123 (a tensor that breaks the triangle inequality is still positive, so dynamics stay
well defined), J124, J125, a zero mass (J121) and a missing lower/upper bound (J113).

The checks live in one module per family (names and counts here; links and inertias,
joints, mimics, the tree) and share a :class:`~jacobcli.loading.structure_pass.ValidationPass`.
"""

from __future__ import annotations

import re
from types import MappingProxyType

from lxml import etree

from jacobcli.errors import ResourceLimitError
from jacobcli.loading.limits import DEFAULT_LIMITS, InputLimits
from jacobcli.loading.source_map import SourceMap
from jacobcli.loading.structure_joints import check_joint
from jacobcli.loading.structure_links import check_inertias, check_link
from jacobcli.loading.structure_mimic import check_mimics
from jacobcli.loading.structure_pass import ValidationPass
from jacobcli.loading.structure_report import RULES, Severity, StructureProblem, StructureReport
from jacobcli.loading.structure_schema import check_schema
from jacobcli.loading.structure_tree import check_tree

__all__ = [
    "ROOT_CAUSE_RULES",
    "RULES",
    "SYMPTOM_RULES",
    "Severity",
    "StructureProblem",
    "StructureReport",
    "validate_structure",
]

ROOT_CAUSE_RULES = frozenset({"J104", "J105", "J106"})
"""Tree errors that leave links without a parent, or every link with one."""
SYMPTOM_RULES = frozenset({"J107"})
"""Errors that follow from a root cause when one is present; reported after every problem."""

_CONTROL_CHARS = re.compile(r"[\x00-\x1f\x7f-\x9f]")


def validate_structure(
    root: etree._Element,
    file: str,
    limits: InputLimits = DEFAULT_LIMITS,
    source_map: SourceMap | None = None,
) -> StructureReport:
    """Check a ``<robot>`` element returned by ``parse_strict`` and report every problem.

    Values are checked raw, as written (no fixed-joint merging); lengths in metres, angles
    in radians. Problems are in line order, except that a symptom (:data:`SYMPTOM_RULES`:
    J107 ``multiple-roots``) comes after the others when a root cause (:data:`ROOT_CAUSE_RULES`:
    a missing link, a link with two parents, a cycle) is present, so the first error is the one
    to fix.

    ``source_map`` (xacro) only changes how messages name other elements' places; problem
    lines stay lines of ``root``'s text.

    Raises:
        ResourceLimitError: The kinematic tree is deeper than ``limits.max_tree_depth`` or
            has more links/joints than allowed.
    """
    state = ValidationPass(root, file, limits, source_map)
    link_elements = [e for e in root if e.tag == "link"]
    joint_elements = [e for e in root if e.tag == "joint"]
    _check_counts(state, len(link_elements), len(joint_elements))
    for element in link_elements:
        _declare(state, element, "link", state.links, "J102")
        check_link(state, element)
    for element in joint_elements:
        _declare(state, element, "joint", state.joints, "J103")
        check_joint(state, element)
    state.owner, state.subject = "", ""
    _check_nested_robots(state, root)
    check_schema(state, root)
    check_mimics(state)
    check_inertias(state)
    children = check_tree(state, link_elements)
    joint_links = {name: (p, c) for p, c, e in state.edges if (name := e.get("name"))}
    return StructureReport(
        problems=_in_report_order(state.problems),
        link_names=tuple(state.links),
        joint_names=tuple(state.joints),
        root_link=state.root_link,
        children=MappingProxyType({k: tuple(v) for k, v in children.items()}),
        joint_links=MappingProxyType(joint_links),
    )


def _check_nested_robots(state: ValidationPass, root: etree._Element) -> None:
    """J145: a ``<robot>`` inside the robot, whose links and joints every parser drops."""
    for nested in root.iterdescendants("robot"):
        links = sum(1 for _ in nested.iterdescendants("link"))
        joints = sum(1 for _ in nested.iterdescendants("joint"))
        name = nested.get("name")
        what = f"<robot name={name!r}>" if name is not None else "<robot>"
        message = (
            f"a {what} inside robot '{root.get('name')}': its {links} link(s) and {joints} "
            "joint(s) are not part of the model (parsers read only the top level)"
        )
        state.add("J145", Severity.ERROR, nested, message, subject=name or "")


def _in_report_order(problems: list[StructureProblem]) -> tuple[StructureProblem, ...]:
    """Line order, with symptoms after everything else when one of their causes is present."""
    has_cause = any(p.rule_id in ROOT_CAUSE_RULES for p in problems)

    def key(problem: StructureProblem) -> tuple[bool, int, str]:
        symptom = has_cause and problem.rule_id in SYMPTOM_RULES
        return (symptom, problem.line or 0, problem.rule_id)

    return tuple(sorted(problems, key=key))


def _check_counts(state: ValidationPass, links: int, joints: int) -> None:
    for limit, count, what in (("max_links", links, "links"), ("max_joints", joints, "joints")):
        cap = getattr(state.limits, limit)
        if count > cap:
            message = f"{count} {what}, more than {cap}"
            raise ResourceLimitError(limit, message, file=state.file, line=state.root.sourceline)


def _declare(
    state: ValidationPass,
    element: etree._Element,
    kind: str,
    seen: dict[str, etree._Element],
    duplicate_rule: str,
) -> None:
    """Check a link or joint name (J101) and record its first declaration (J102, J103)."""
    name = element.get("name")
    state.owner, state.subject = f"{kind} '{name}'", name or ""
    if name is None or not name.strip():
        state.owner, state.subject = f"unnamed {kind}", ""
        state.error("J101", element, _missing_name_message(kind, name))
        return
    controls = list(dict.fromkeys(_CONTROL_CHARS.findall(name)))
    if controls:
        codes = ", ".join(f"U+{ord(char):04X}" for char in controls)
        plural = "s" if len(controls) > 1 else ""
        message = (
            f"{kind} name {name!r} contains the control character{plural} {codes} "
            "(names must be printable)"
        )
        state.error("J101", element, message)
    if name in seen:
        message = f"{kind} '{name}' declared again (first at {state.where(seen[name])})"
        state.error(duplicate_rule, element, message)
    else:
        seen[name] = element


def _missing_name_message(kind: str, name: str | None) -> str:
    if name is None:
        return f"<{kind}> has no name attribute"
    if not name:
        return f'<{kind}> has an empty name (name="")'
    return f"<{kind}> has a name of only whitespace ({name!r})"
