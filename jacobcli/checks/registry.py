"""The explicit registry of ``jacob check`` rules.

Rule modules register with the :func:`rule` decorator; :func:`all_rules` imports every rule
module listed in ``RULE_MODULES`` once. Ids are never reused, even for removed rules.
"""

from __future__ import annotations

import functools
import importlib
import inspect
from collections.abc import Callable, Iterator, Mapping
from typing import Any

from jacobcli.checks.model import CheckContext, CheckFunction, Finding, Rule, Severity, Stage
from jacobcli.errors import NonFiniteKinematicsError

RULE_MODULES: tuple[str, ...] = (
    "rules_input",
    "rules_gate",
    "rules_suppressions",
    "rules_structure",
    "rules_structure_values",
    "rules_structure_loading",
    "rules_assets",
    "rules_geometry",
    "rules_transmissions",
    "rules_limits",
    "rules_dynamics",
    "rules_kinematics",
    "rules_identities",
    "rules_rank",
    "rules_finite",
)
"""Modules under ``jacobcli.checks`` that define rules (imported by :func:`all_rules`)."""

_RULES: dict[str, Rule] = {}


def rule(
    rule_id: str,
    name: str,
    *,
    severity: Severity,
    stage: Stage,
    options: Mapping[str, Any] | None = None,
) -> Callable[[CheckFunction], CheckFunction]:
    """Register ``check`` as rule ``rule_id`` / ``name``; its docstring is the documentation.

    The docstring's first line is the summary; the rest explains what, why, and shows a failing
    and a passing snippet.
    """

    def register(check: CheckFunction) -> CheckFunction:
        doc = inspect.cleandoc(check.__doc__ or "")
        if not doc:
            raise ValueError(f"rule {rule_id} has no docstring")
        for existing in _RULES.values():
            if existing.id == rule_id or existing.name == name:
                raise ValueError(f"rule {rule_id} / {name} registered twice")
        _RULES[rule_id] = Rule(
            id=rule_id,
            name=name,
            severity=severity,
            stage=stage,
            summary=doc.splitlines()[0],
            doc=doc,
            options=dict(options or {}),
            check=_non_finite_guarded(rule_id, check) if stage is Stage.MODEL else check,
        )
        return check

    return register


def _non_finite_guarded(rule_id: str, check: CheckFunction) -> CheckFunction:
    """``check``, reporting a non-finite result as a finding (J143) instead of raising.

    Every model rule computes on the robot; a model whose numbers overflow makes them raise
    :class:`~jacobcli.errors.NonFiniteKinematicsError`, which is the file's fault, not jacob's.
    """

    @functools.wraps(check)
    def guarded(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
        try:
            yield from check(context, options)
        except NonFiniteKinematicsError as error:
            from jacobcli.checks.rules_finite import non_finite_findings

            yield from non_finite_findings(context, error, rule_id)

    return guarded


def all_rules() -> list[Rule]:
    """Every registered rule, sorted by id."""
    for module in RULE_MODULES:
        importlib.import_module(f"jacobcli.checks.{module}")
    return [_RULES[key] for key in sorted(_RULES)]


def get_rule(key: str) -> Rule | None:
    """Look a rule up by id (``J201``) or name (``jacobian-fd-mismatch``)."""
    for candidate in all_rules():
        if key.upper() == candidate.id or key == candidate.name:
            return candidate
    return None
