"""Structural validation of a strictly parsed URDF (see :mod:`jacobcli.loading.xml_strict`).

Checks names, the kinematic tree, joint types, numbers, axes, limits, mimics and inertias,
accumulating every problem with a stable rule id (:data:`RULES`). Nothing here recurses,
so chains and stars of tens of thousands of links are handled in linear time. Resource
caps (``max_links``, ``max_joints``, ``max_tree_depth``) raise
:class:`jacobcli.errors.ResourceLimitError`; everything else becomes a
:class:`StructureProblem`. Problems are errors except the warnings J112, J115, J120,
J123 (a tensor that breaks the triangle inequality is still positive, so dynamics stay
well defined), J124, J125, a zero mass (J121) and a missing lower/upper bound (J113).
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Literal

from lxml import etree

from jacobcli.errors import ResourceLimitError, UrdfStructureError
from jacobcli.loading.limits import DEFAULT_LIMITS, InputLimits

Severity = Literal["error", "warning", "info"]

RULES: Mapping[str, str] = MappingProxyType(
    {
        "J101": "empty-name",
        "J102": "duplicate-link-name",
        "J103": "duplicate-joint-name",
        "J104": "missing-link",
        "J105": "multiple-parents",
        "J106": "kinematic-cycle",
        "J107": "multiple-roots",
        "J108": "no-links",
        "J109": "unknown-joint-type",
        "J110": "malformed-number",
        "J111": "zero-axis",
        "J112": "non-unit-axis",
        "J113": "missing-limit",
        "J114": "inverted-limits",
        "J115": "zero-effort-or-velocity",
        "J116": "mimic-missing-target",
        "J117": "mimic-self",
        "J118": "mimic-target-fixed",
        "J119": "mimic-cycle",
        "J120": "mimic-of-mimic",
        "J121": "negative-mass",
        "J122": "inertia-not-positive-definite",
        "J123": "inertia-triangle-inequality",
        "J124": "suspicious-origin",
        "J125": "suspicious-angle-limits",
    }
)
"""Rule id -> kebab-case rule name; ids are stable (``jacob check`` uses them)."""

JOINT_TYPES = frozenset({"revolute", "continuous", "prismatic", "fixed", "floating", "planar"})
ONE_DOF_TYPES = frozenset({"revolute", "continuous", "prismatic"})
AXIS_TYPES = ONE_DOF_TYPES | {"planar"}
LIMITED_TYPES = frozenset({"revolute", "prismatic"})
RELATIVE_TOLERANCE = 1e-6
INERTIA_ABS_TOLERANCE = 1e-12  # kg m^2: below this a principal moment counts as zero
SUSPICIOUS_ORIGIN_METRES = 10.0
SUSPICIOUS_REVOLUTE_SPAN_RAD = 4 * 2 * math.pi

_FLOAT = r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
_FLOAT_VECTORS = {n: re.compile(rf"\s*{_FLOAT}(?:\s+{_FLOAT}){{{n - 1}}}\s*") for n in (1, 3)}
_CONTROL_CHARS = re.compile(r"[\x00-\x1f\x7f-\x9f]")
_LIMIT_KEYS = ("lower", "upper", "effort", "velocity")
_INERTIA_KEYS = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
_JOINT_SCALARS = {
    "dynamics": ("damping", "friction"),
    "calibration": ("rising", "falling"),
    "safety_controller": ("soft_lower_limit", "soft_upper_limit", "k_position", "k_velocity"),
    "mimic": ("multiplier", "offset"),
}
_GEOMETRY_NUMBERS = {
    "box": (("size", 3),),
    "cylinder": (("radius", 1), ("length", 1)),
    "capsule": (("radius", 1), ("length", 1)),
    "sphere": (("radius", 1),),
    "mesh": (("scale", 3),),
}


@dataclass(frozen=True)
class StructureProblem:
    """One finding about the robot description.

    ``line`` is the source line of the offending element, ``element`` its tag and
    ``subject`` the link or joint name concerned.
    """

    rule_id: str
    rule_name: str
    severity: Severity
    message: str
    line: int | None
    element: str | None
    subject: str | None

    def to_error(self, file: str | None) -> UrdfStructureError:
        """Return this problem as an exception carrying its rule id and location."""
        return UrdfStructureError(self.message, file=file, line=self.line, rule_id=self.rule_id)


@dataclass(frozen=True)
class StructureReport:
    """All problems plus the basic tree, so callers need not walk the XML again.

    ``children`` maps each link to its child links (declaration order) over joints whose
    two ends are declared links; ``joint_links`` maps each joint to ``(parent, child)``.
    ``root_link`` is set only when there is exactly one root.
    """

    problems: tuple[StructureProblem, ...]
    link_names: tuple[str, ...]
    joint_names: tuple[str, ...]
    root_link: str | None
    children: Mapping[str, tuple[str, ...]]
    joint_links: Mapping[str, tuple[str, str]]

    @property
    def errors(self) -> tuple[StructureProblem, ...]:
        """Problems of severity ``error``."""
        return tuple(p for p in self.problems if p.severity == "error")

    @property
    def warnings(self) -> tuple[StructureProblem, ...]:
        """Problems of severity ``warning``."""
        return tuple(p for p in self.problems if p.severity == "warning")

    def first_error(self) -> StructureProblem | None:
        """Return the error on the earliest line, or ``None``."""
        return next((p for p in self.problems if p.severity == "error"), None)

    def leaf_links(self) -> tuple[str, ...]:
        """Links that are the parent of no joint, in declaration order."""
        return tuple(name for name in self.link_names if not self.children.get(name))


def validate_structure(
    root: etree._Element, file: str, limits: InputLimits = DEFAULT_LIMITS
) -> StructureReport:
    """Check a ``<robot>`` element returned by ``parse_strict`` and report every problem.

    Values are checked raw, as written (no fixed-joint merging); lengths in metres, angles
    in radians.

    Raises:
        ResourceLimitError: The kinematic tree is deeper than ``limits.max_tree_depth`` or
            has more links/joints than allowed.
    """
    return _Validator(root, file, limits).run()


class _Validator:
    """One validation pass; ``owner``/``subject`` name the link or joint being checked."""

    def __init__(self, root: etree._Element, file: str, limits: InputLimits) -> None:
        self.root, self.file, self.limits = root, file, limits
        self.problems: list[StructureProblem] = []
        self.links: dict[str, etree._Element] = {}
        self.joints: dict[str, etree._Element] = {}
        self.edges: list[tuple[str, str, etree._Element]] = []
        self.named_children: set[str] = set()
        self.mimics: list[tuple[str, str | None, etree._Element]] = []
        self.inertias: list[tuple[str, etree._Element, list[float]]] = []
        self.root_link: str | None = None
        self.owner, self.subject = "", ""

    def error(self, rule_id: str, element: etree._Element, message: str) -> None:
        self.add(rule_id, "error", element, message)

    def warn(self, rule_id: str, element: etree._Element, message: str) -> None:
        self.add(rule_id, "warning", element, message)

    def add(
        self,
        rule_id: str,
        severity: Severity,
        element: etree._Element,
        message: str,
        subject: str | None = None,
    ) -> None:
        tag = element.tag if isinstance(element.tag, str) else None
        who = subject if subject is not None else (self.subject or None)
        problem = StructureProblem(
            rule_id, RULES[rule_id], severity, message, element.sourceline, tag, who
        )
        self.problems.append(problem)

    def run(self) -> StructureReport:
        link_elements = [e for e in self.root if e.tag == "link"]
        joint_elements = [e for e in self.root if e.tag == "joint"]
        self._check_counts(len(link_elements), len(joint_elements))
        for element in link_elements:
            self._declare(element, "link", self.links, "J102")
            self._check_link(element)
        for element in joint_elements:
            self._declare(element, "joint", self.joints, "J103")
            self._check_joint(element)
        self.owner, self.subject = "", ""
        self._check_mimics()
        self._check_inertias()
        children = self._check_tree(link_elements)
        self.problems.sort(key=lambda p: (p.line or 0, p.rule_id))
        joint_links = {name: (p, c) for p, c, e in self.edges if (name := e.get("name"))}
        return StructureReport(
            problems=tuple(self.problems),
            link_names=tuple(self.links),
            joint_names=tuple(self.joints),
            root_link=self.root_link,
            children=MappingProxyType({k: tuple(v) for k, v in children.items()}),
            joint_links=MappingProxyType(joint_links),
        )

    def _check_counts(self, links: int, joints: int) -> None:
        for limit, count, what in (("max_links", links, "links"), ("max_joints", joints, "joints")):
            cap = getattr(self.limits, limit)
            if count > cap:
                message = f"{count} {what}, more than {cap}"
                raise ResourceLimitError(limit, message, file=self.file, line=self.root.sourceline)

    def _declare(
        self,
        element: etree._Element,
        kind: str,
        seen: dict[str, etree._Element],
        duplicate_rule: str,
    ) -> None:
        name = element.get("name")
        self.owner, self.subject = f"{kind} '{name}'", name or ""
        if name is None or not name.strip():
            self.owner, self.subject = f"unnamed {kind}", ""
            self.error("J101", element, f"<{kind}> without a name")
            return
        if _CONTROL_CHARS.search(name):
            self.error("J101", element, f"{kind} name {name!r} contains control characters")
        if name in seen:
            first = seen[name].sourceline
            message = f"{kind} '{name}' declared again (first at line {first})"
            self.error(duplicate_rule, element, message)
        else:
            seen[name] = element

    # -- numbers -----------------------------------------------------------------------

    def numbers(
        self, element: etree._Element | None, attribute: str, count: int = 1, required: bool = False
    ) -> tuple[float, ...] | None:
        """Parse ``count`` finite floats from an attribute; ``None`` if absent or malformed."""
        if element is None:
            return None
        raw = element.get(attribute)
        if raw is None:
            if required:
                self.error(
                    "J110",
                    element,
                    f"<{element.tag}> of {self.owner} lacks attribute '{attribute}'",
                )
            return None
        if _FLOAT_VECTORS[count].fullmatch(raw):
            values = tuple(map(float, raw.split()))
            if all(map(math.isfinite, values)):
                return values
        shown = raw if len(raw) <= 40 else raw[:37] + "..."
        wanted = "a finite number" if count == 1 else f"{count} finite numbers"
        self.error(
            "J110",
            element,
            f"<{element.tag}> of {self.owner}: {attribute}={shown!r} is not {wanted}",
        )
        return None

    def scalar(
        self, element: etree._Element | None, attribute: str, required: bool = False
    ) -> float | None:
        values = self.numbers(element, attribute, 1, required)
        return values[0] if values else None

    def origin(self, parent: etree._Element) -> tuple[float, ...] | None:
        element = parent.find("origin")
        self.numbers(element, "rpy", 3)
        return self.numbers(element, "xyz", 3)

    # -- links -------------------------------------------------------------------------

    def _check_link(self, link: etree._Element) -> None:
        for part in link.iterchildren("visual", "collision"):
            self.origin(part)
            for shape in part.iterfind("geometry/*"):
                for attribute, count in _GEOMETRY_NUMBERS.get(shape.tag, ()):
                    self.numbers(shape, attribute, count)
        inertial = link.find("inertial")
        if inertial is None:
            return
        self.origin(inertial)
        mass_element, inertia = inertial.find("mass"), inertial.find("inertia")
        for tag, child in (("mass", mass_element), ("inertia", inertia)):
            if child is None:
                self.error("J110", inertial, f"<inertial> of {self.owner} has no <{tag}>")
        mass = self.scalar(mass_element, "value", required=True)
        if mass is not None and mass_element is not None and mass <= 0:
            severity: Severity = "error" if mass < 0 else "warning"
            self.add("J121", severity, mass_element, f"{self.owner} has mass {mass:g} kg")
        if inertia is not None:
            values = [self.scalar(inertia, key, required=True) for key in _INERTIA_KEYS]
            if all(value is not None for value in values):
                moments = [value for value in values if value is not None]
                self.inertias.append((self.subject, inertia, moments))

    def _check_inertias(self) -> None:
        """Principal moments must be >= 0 (J122, error) and obey the triangle inequality
        (J123, warning: physically impossible but still a usable positive tensor)."""
        if not self.inertias:
            return
        import numpy as np

        tensors = np.array(
            [
                [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]
                for _, _, (xx, xy, xz, yy, yz, zz) in self.inertias
            ]
        )
        principal = np.linalg.eigvalsh(tensors)
        for (name, element, _), moments in zip(self.inertias, principal, strict=True):
            low, mid, high = (float(m) for m in moments)
            tolerance = max(RELATIVE_TOLERANCE * max(abs(low), abs(high)), INERTIA_ABS_TOLERANCE)
            shown = f"principal moments {low:.4g}, {mid:.4g}, {high:.4g} kg m^2"
            if low < -tolerance:
                message = f"inertia of link '{name}' has a negative principal moment: {shown}"
                self.add("J122", "error", element, message, name)
            elif low + mid < high - tolerance:
                message = (
                    f"inertia of link '{name}' violates the triangle inequality "
                    f"({low:.4g} + {mid:.4g} < {high:.4g}): {shown}"
                )
                self.add("J123", "warning", element, message, name)

    # -- joints ------------------------------------------------------------------------

    def _check_joint(self, joint: etree._Element) -> None:
        first: dict[str, etree._Element] = {}
        for element in joint:
            tag = element.tag
            first.setdefault(tag, element)
            for attribute in _JOINT_SCALARS.get(tag, ()):
                self.scalar(element, attribute)
        kind = self._joint_type(joint)
        origin = first.get("origin")
        xyz = None
        if origin is not None:
            self.numbers(origin, "rpy", 3)
            xyz = self.numbers(origin, "xyz", 3)
        if xyz is not None and math.hypot(*xyz) > SUSPICIOUS_ORIGIN_METRES:
            distance = f"{math.hypot(*xyz):.3g} m"
            self.warn(
                "J124",
                origin,
                f"{self.owner} origin is {distance} from its parent link "
                f"(more than {SUSPICIOUS_ORIGIN_METRES:g} m)",
            )
        parent = self._joint_end(joint, first.get("parent"), "parent")
        child = self._joint_end(joint, first.get("child"), "child")
        if child is not None:
            self.named_children.add(child)
            if parent is not None:
                self.edges.append((parent, child, joint))
        axis = first.get("axis")
        direction = self.numbers(axis, "xyz", 3)
        if axis is not None and direction is not None and kind in AXIS_TYPES:
            norm = math.hypot(*direction)
            if norm == 0:
                self.error("J111", axis, f"{kind} {self.owner} has axis 0 0 0")
            elif abs(norm - 1) > RELATIVE_TOLERANCE:
                self.warn(
                    "J112",
                    axis,
                    f"{self.owner} axis has length {norm:.6g}, not 1 (Pinocchio normalises it)",
                )
        mimic = first.get("mimic")
        if mimic is not None:
            self.mimics.append((self.subject, mimic.get("joint"), mimic))
        self._check_limit(joint, first.get("limit"), kind, is_mimic=mimic is not None)

    def _joint_type(self, joint: etree._Element) -> str | None:
        kind = joint.get("type")
        if kind in JOINT_TYPES:
            return kind
        if kind is None:
            self.error("J109", joint, f"{self.owner} has no type")
            return None
        close = difflib.get_close_matches(kind.lower(), sorted(JOINT_TYPES), n=1)
        hint = f"; did you mean '{close[0]}'? (types are case-sensitive)" if close else ""
        self.error("J109", joint, f"{self.owner} has unknown type {kind!r}{hint}")
        return None

    def _joint_end(
        self, joint: etree._Element, element: etree._Element | None, end: str
    ) -> str | None:
        link = element.get("link") if element is not None else None
        if not link:
            self.error("J104", joint, f"{self.owner} has no <{end} link=...>")
            return None
        if link not in self.links:
            self.error("J104", joint, f"{self.owner} {end} link '{link}' is not declared")
            return None
        return link

    def _check_limit(
        self, joint: etree._Element, limit: etree._Element | None, kind: str | None, is_mimic: bool
    ) -> None:
        if limit is None:
            if kind in LIMITED_TYPES:
                self.error("J113", joint, f"{kind} {self.owner} has no <limit>")
            return
        present = limit.attrib
        lower, upper, effort, velocity = (
            self.scalar(limit, key) if key in present else None for key in _LIMIT_KEYS
        )
        missing = " and ".join(key for key in ("effort", "velocity") if key not in present)
        if missing:
            self.error("J113", limit, f"<limit> of {self.owner} lacks required {missing}")
        if kind in ONE_DOF_TYPES and not is_mimic:
            for key, value in (("effort", effort), ("velocity", velocity)):
                if value is not None and value <= 0:
                    self.warn("J115", limit, f"{self.owner} has {key} limit {value:g}")
        if kind not in LIMITED_TYPES:
            return
        unbounded = " and ".join(key for key in ("lower", "upper") if key not in present)
        if unbounded:
            self.warn(
                "J113", limit, f"<limit> of {kind} {self.owner} lacks {unbounded} (defaults to 0)"
            )
        low = 0.0 if lower is None else lower
        high = 0.0 if upper is None else upper
        if low > high:
            self.error("J114", limit, f"{self.owner} lower limit {low:g} > upper limit {high:g}")
        elif kind == "revolute" and high - low > SUSPICIOUS_REVOLUTE_SPAN_RAD:
            self.warn(
                "J125",
                limit,
                f"{self.owner} limits span {high - low:.4g} rad, more than "
                "4 turns (degrees? or should it be continuous?)",
            )

    # -- mimics ------------------------------------------------------------------------

    def _check_mimics(self) -> None:
        targets: dict[str, str] = {}
        for name, target, element in self.mimics:
            if not target:
                message = f"<mimic> of joint '{name}' names no joint"
                self.add("J116", "error", element, message, name)
            elif target == name:
                self.add("J117", "error", element, f"joint '{name}' mimics itself", name)
            elif target not in self.joints:
                message = f"joint '{name}' mimics undeclared joint '{target}'"
                self.add("J116", "error", element, message, name)
            else:
                kind = self.joints[target].get("type")
                if kind not in ONE_DOF_TYPES:
                    message = (
                        f"joint '{name}' mimics joint '{target}' of type {kind!r} "
                        "(must be revolute, continuous or prismatic)"
                    )
                    self.add("J118", "error", element, message, name)
                targets[name] = target
        in_cycle: set[str] = set()
        for cycle in _functional_cycles(targets):
            in_cycle.update(cycle)
            element = self.joints[cycle[0]].find("mimic")
            self.add("J119", "error", element, "mimic cycle: " + _show_path(cycle), cycle[0])
        for name, target in targets.items():
            if target in targets and name not in in_cycle:
                message = f"joint '{name}' mimics joint '{target}', which is itself a mimic"
                self.add("J120", "warning", self.joints[name].find("mimic"), message, name)

    # -- tree --------------------------------------------------------------------------

    def _check_tree(self, link_elements: list[etree._Element]) -> dict[str, list[str]]:
        children: dict[str, list[str]] = {name: [] for name in self.links}
        adjacency: dict[str, list[tuple[str, etree._Element]]] = {name: [] for name in self.links}
        parents: dict[str, list[etree._Element]] = {}
        for parent, child, joint in self.edges:
            children[parent].append(child)
            adjacency[parent].append((child, joint))
            parents.setdefault(child, []).append(joint)
        if not link_elements:
            self.error("J108", self.root, f"robot '{self.root.get('name')}' has no <link>")
            return children
        for child, joints in parents.items():
            if len(joints) > 1:
                names = ", ".join(f"'{j.get('name')}'" for j in joints)
                message = f"link '{child}' is the child of several joints: {names}"
                self.add("J105", "error", joints[1], message, child)
        roots = [name for name in self.links if name not in self.named_children]
        if not roots:
            message = "no root link: every link is the child of a joint"
            self.error("J107", link_elements[0], message)
        elif len(roots) > 1:
            shown = ", ".join(f"'{r}'" for r in roots[:6]) + (", ..." if len(roots) > 6 else "")
            message = f"{len(roots)} root links (links that are no joint's child): {shown}"
            self.add("J107", "error", self.links[roots[1]], message, roots[1])
        else:
            self.root_link = roots[0]
        for cycle, joint in _graph_cycles(self.links, adjacency):
            message = "kinematic cycle: " + _show_path(cycle)
            self.add("J106", "error", joint, message, joint.get("name"))
        self._check_depth(roots, children)
        return children

    def _check_depth(self, roots: list[str], children: dict[str, list[str]]) -> None:
        """Breadth-first from the roots; raise when a link lies too many joints deep."""
        depth = dict.fromkeys(roots, 0)
        frontier = list(roots)
        while frontier:
            following = []
            for link in frontier:
                for child in children[link]:
                    if child not in depth:
                        depth[child] = depth[link] + 1
                        following.append(child)
            frontier = following
            if frontier and depth[frontier[0]] > self.limits.max_tree_depth:
                deepest = frontier[0]
                message = (
                    f"kinematic tree deeper than {self.limits.max_tree_depth} joints "
                    f"(at link '{deepest}')"
                )
                line = self.links[deepest].sourceline
                raise ResourceLimitError("max_tree_depth", message, file=self.file, line=line)


def _functional_cycles(successor: Mapping[str, str]) -> list[list[str]]:
    """Cycles of a graph where each node has at most one successor (iterative)."""
    state: dict[str, int] = {}  # 1: on the current walk, 2: finished
    cycles = []
    for start in successor:
        walk: list[str] = []
        node: str | None = start
        while node is not None and node not in state:
            state[node] = 1
            walk.append(node)
            node = successor.get(node)
        if node is not None and state[node] == 1:
            cycles.append(walk[walk.index(node) :])
        for visited in walk:
            state[visited] = 2
    return cycles


def _graph_cycles(
    nodes: Mapping[str, object], adjacency: Mapping[str, list[tuple[str, etree._Element]]]
) -> list[tuple[list[str], etree._Element]]:
    """One cycle per back edge of an iterative depth-first search, each node set once.

    Returns ``(links in the cycle, joint closing it)`` pairs.
    """
    colour: dict[str, int] = {}  # 1: on the stack, 2: finished
    found: list[tuple[list[str], etree._Element]] = []
    reported: set[frozenset[str]] = set()
    for start in nodes:
        if start in colour:
            continue
        colour[start] = 1
        path, position = [start], {start: 0}
        pending = [iter(adjacency[start])]
        while pending:
            step = next(pending[-1], None)
            if step is None:
                pending.pop()
                finished = path.pop()
                del position[finished]
                colour[finished] = 2
                continue
            child, joint = step
            if colour.get(child) == 1:
                cycle = path[position[child] :]
                if frozenset(cycle) not in reported:
                    reported.add(frozenset(cycle))
                    found.append((cycle, joint))
            elif child not in colour:
                colour[child] = 1
                position[child] = len(path)
                path.append(child)
                pending.append(iter(adjacency[child]))
    return found


def _show_path(cycle: list[str], most: int = 8) -> str:
    names = [f"'{n}'" for n in cycle[:most]]
    if len(cycle) > most:
        names.append(f"... ({len(cycle)} in all)")
    return " -> ".join([*names, f"'{cycle[0]}'"])
