"""The data of ``jacob check``: rules, findings and what a rule sees of a robot.

A rule is a function ``check(context, options) -> Iterable[Finding]`` registered with a stable
id (``J201``), a kebab-case name (``jacobian-fd-mismatch``), a default severity and option
defaults; its docstring is its user documentation. Rules never print.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from enum import Enum
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, NamedTuple

from jacobcli.severity import Severity

if TYPE_CHECKING:
    from jacobcli.errors import JacobError
    from jacobcli.kinematics.robot import FrameRef, Robot
    from jacobcli.loading.description import Description
    from jacobcli.loading.loader import LoadOptions


class Stage(str, Enum):
    """What a rule needs: the raw input, the validated description, or the Pinocchio model."""

    INPUT = "input"
    DESCRIPTION = "description"
    MODEL = "model"


class Location(NamedTuple):
    """Where a finding points: file, line (1-based, when known), element kind and name."""

    file: str
    line: int | None = None
    element: str | None = None
    name: str | None = None


class Finding(NamedTuple):
    """One problem found by one rule, with machine-readable detail in ``data``."""

    rule_id: str
    rule_name: str
    severity: Severity
    message: str
    location: Location
    data: Mapping[str, Any] = MappingProxyType({})


@dataclass
class CheckContext:
    """What rules see of one file. ``robot`` is None for rules of the earlier stages."""

    file: str
    load_options: LoadOptions
    description: Description | None = None
    robot: Robot | None = None
    frames: tuple[FrameRef, ...] = ()
    settings: Mapping[str, Any] = field(default_factory=dict)
    load_error: JacobError | None = None
    """The error that stopped loading (input-stage rules turn it into a finding)."""
    cache: dict[str, Any] = field(default_factory=dict)
    """Results shared between rules of one file (e.g. one fd-check run serving J201 and J203)."""
    rule_ids: frozenset[str] | None = None
    """Ids of the rules that run on this file (None: any), so shared work that only one rule
    needs (the yourdfpy cross-check of J202) is skipped when that rule does not run."""


CheckFunction = Callable[[CheckContext, Mapping[str, Any]], Iterable[Finding]]


class Rule(NamedTuple):
    """A registered check: stable id and name, default severity, options, documentation."""

    id: str
    name: str
    severity: Severity
    stage: Stage
    summary: str
    doc: str
    options: Mapping[str, Any]
    check: CheckFunction

    def finding(
        self,
        message: str,
        location: Location,
        *,
        severity: Severity | None = None,
        **data: Any,
    ) -> Finding:
        """A finding of this rule (default severity unless overridden)."""
        return Finding(
            rule_id=self.id,
            rule_name=self.name,
            severity=severity or self.severity,
            message=message,
            location=location,
            data=data,
        )
