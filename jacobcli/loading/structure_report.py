"""Result types of structural validation: rule ids, one problem, the whole report."""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType
from typing import NamedTuple

from jacobcli.errors import UrdfStructureError
from jacobcli.severity import Severity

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
        "J126": "duplicate-joint-element",
        "J127": "urdf-schema",
        "J128": "package-found-twice",
        "J129": "xacro-environment",
        "J144": "duplicate-link-element",
        "J145": "nested-robot",
    }
)
"""Rule id -> kebab-case rule name; ids are stable (``jacob check`` uses them)."""


class StructureProblem(NamedTuple):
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


class StructureReport(NamedTuple):
    """All problems plus the basic tree, so callers need not walk the XML again.

    ``problems`` are in line order, except that a problem caused by another one comes after
    its causes (see :func:`jacobcli.loading.structure.validate_structure`). ``children``
    maps each link to its child links (declaration order) over joints whose two ends are
    declared links; ``joint_links`` maps each joint to ``(parent, child)``. ``root_link``
    is set only when there is exactly one root.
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
        """Return the first error in report order (a root cause, not a symptom), or ``None``."""
        return next((p for p in self.problems if p.severity == "error"), None)

    def leaf_links(self) -> tuple[str, ...]:
        """Links that are the parent of no joint, in declaration order."""
        return tuple(name for name in self.link_names if not self.children.get(name))
