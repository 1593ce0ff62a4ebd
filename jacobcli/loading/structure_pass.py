"""The state of one structural validation pass: declared elements, problems, number parsing.

The rule modules (:mod:`~jacobcli.loading.structure_links`,
:mod:`~jacobcli.loading.structure_joints`, :mod:`~jacobcli.loading.structure_mimic`,
:mod:`~jacobcli.loading.structure_tree`) read and extend a :class:`ValidationPass`.
"""

from __future__ import annotations

import math
import re

from lxml import etree

from jacobcli.loading.limits import InputLimits
from jacobcli.loading.source_map import SourceMap
from jacobcli.loading.structure_report import RULES, Severity, StructureProblem

RELATIVE_TOLERANCE = 1e-6

_FLOAT = r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
_FLOAT_VECTORS = {n: re.compile(rf"\s*{_FLOAT}(?:\s+{_FLOAT}){{{n - 1}}}\s*") for n in (1, 3)}


class ValidationPass:
    """One validation pass; ``owner``/``subject`` name the link or joint being checked.

    Attributes:
        links: Declared links by name (first declaration wins).
        joints: Declared joints by name (first declaration wins).
        edges: ``(parent, child, joint element)`` for joints whose two ends are declared.
        named_children: Declared links named as some joint's child.
        mimics: ``(joint name, target joint name, <mimic> element)``.
        inertias: ``(link name, <inertia> element, [ixx, ixy, ixz, iyy, iyz, izz])``.
    """

    def __init__(
        self,
        root: etree._Element,
        file: str,
        limits: InputLimits,
        source_map: SourceMap | None = None,
    ) -> None:
        self.root, self.file, self.limits = root, file, limits
        self.source_map = source_map
        self.problems: list[StructureProblem] = []
        self.links: dict[str, etree._Element] = {}
        self.joints: dict[str, etree._Element] = {}
        self.edges: list[tuple[str, str, etree._Element]] = []
        self.named_children: set[str] = set()
        self.mimics: list[tuple[str, str | None, etree._Element]] = []
        self.inertias: list[tuple[str, etree._Element, list[float]]] = []
        self.root_link: str | None = None
        self.owner, self.subject = "", ""

    def where(self, element: etree._Element) -> str:
        """Where ``element`` was written, for a message: ``line 12``, ``macro.xacro line 40``."""
        if self.source_map is None:
            return f"line {element.sourceline}"
        file, line = self.source_map.locate(element.sourceline)
        if line is None:
            return file
        return f"line {line}" if file == self.source_map.top else f"{file} line {line}"

    def error(self, rule_id: str, element: etree._Element, message: str) -> None:
        """Record an error about the current subject."""
        self.add(rule_id, Severity.ERROR, element, message)

    def warn(self, rule_id: str, element: etree._Element, message: str) -> None:
        """Record a warning about the current subject."""
        self.add(rule_id, Severity.WARNING, element, message)

    def add(
        self,
        rule_id: str,
        severity: Severity,
        element: etree._Element,
        message: str,
        subject: str | None = None,
    ) -> None:
        """Record a problem located at ``element``; ``subject`` overrides the current one."""
        tag = element.tag if isinstance(element.tag, str) else None
        who = subject if subject is not None else (self.subject or None)
        problem = StructureProblem(
            rule_id, RULES[rule_id], severity, message, element.sourceline, tag, who
        )
        self.problems.append(problem)

    def numbers(
        self, element: etree._Element | None, attribute: str, count: int = 1, required: bool = False
    ) -> tuple[float, ...] | None:
        """Parse ``count`` finite floats from an attribute; ``None`` if absent or malformed.

        A malformed value, or a missing one when ``required``, is recorded as J110.
        """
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
        """Parse one finite float (see :meth:`numbers`)."""
        values = self.numbers(element, attribute, 1, required)
        return values[0] if values else None

    def origin(self, parent: etree._Element) -> tuple[float, ...] | None:
        """Check ``parent``'s ``<origin>`` and return its ``xyz`` (metres), if well formed."""
        element = parent.find("origin")
        self.numbers(element, "rpy", 3)
        return self.numbers(element, "xyz", 3)


def show_cycle(cycle: list[str], most: int = 8) -> str:
    """``'a' -> 'b' -> 'a'``, eliding after ``most`` names."""
    names = [f"'{n}'" for n in cycle[:most]]
    if len(cycle) > most:
        names.append(f"... ({len(cycle)} in all)")
    return " -> ".join([*names, f"'{cycle[0]}'"])
