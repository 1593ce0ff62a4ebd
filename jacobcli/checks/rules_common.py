"""What every rule module shares: option merging, locations and seeded sample configurations.

Options of a rule are its registered defaults, overridden by the global keys of
``context.settings`` that the rule declares (``samples``, ``seed``, ``atol``, ``rtol``, ...),
overridden in turn by ``context.settings["rules"][<id or name>]``. The engine calls
:func:`rule_options` and passes the result to ``rule.check(context, options)``.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from jacobcli.checks.model import (
    CheckContext,
    CheckFunction,
    Finding,
    Location,
    Rule,
    Severity,
    Stage,
)
from jacobcli.checks.registry import get_rule, rule

if TYPE_CHECKING:
    from jacobcli.kinematics.robot import Robot

GLOBAL_OPTION_KEYS = ("samples", "seed", "atol", "rtol", "eps")
"""Keys of ``context.settings`` that override a rule's option of the same name."""


def rule_options(context: CheckContext, rule: Rule) -> dict[str, Any]:
    """The options ``rule`` runs with for ``context``: defaults < global keys < per-rule table.

    The per-rule table is ``context.settings["rules"][rule.id]`` (or ``[rule.name]``); a global
    key only applies to rules that declare an option of that name.
    """
    options = dict(rule.options)
    settings = context.settings
    for key in GLOBAL_OPTION_KEYS:
        if key in options and settings.get(key) is not None:
            options[key] = settings[key]
    tables = settings.get("rules") or {}
    for key in (rule.name, rule.id):
        table = tables.get(key)
        if isinstance(table, Mapping):
            options.update(table)
    return options


def model_rule(
    rule_id: str,
    name: str,
    options: Mapping[str, Any],
    severity: Severity = Severity.ERROR,
) -> Callable[[CheckFunction], CheckFunction]:
    """Register a model-stage rule (it runs on the loaded robot) with :func:`registry.rule`."""
    return rule(rule_id, name, severity=severity, stage=Stage.MODEL, options=options)


def registered(rule_id: str) -> Rule:
    """The registered rule ``rule_id`` (rule functions use it to build findings)."""
    found = get_rule(rule_id)
    if found is None:
        raise KeyError(f"rule {rule_id} is not registered")
    return found


def run_rule(context: CheckContext, rule_id: str) -> list[Finding]:
    """Run one rule on ``context`` with its merged options (tests and the corpus use it)."""
    rule = registered(rule_id)
    return list(rule.check(context, rule_options(context, rule)))


def file_location(context: CheckContext, line: int | None = None) -> Location:
    """The input file itself (optionally one line of it)."""
    return Location(file=_display_name(context), line=line)


def joint_location(context: CheckContext, name: str) -> Location:
    """The ``<joint>`` called ``name``, with its URDF line when known."""
    joint = context.description.urdf_joint(name) if context.description else None
    return Location(_display_name(context), joint.line if joint else None, "joint", name)


def column_finding(
    found: Rule, context: CheckContext, label: str, message: str, **data: Any
) -> Finding:
    """A finding about velocity column ``label``, at the ``<joint>`` owning it (``column`` set).

    ``base:wz`` belongs to the joint ``base``; ``data`` is the rest of the finding's data.
    """
    assert context.robot is not None
    where = joint_location(context, owner_joint(context.robot, label))
    return found.finding(message, where, column=label, **data)


def link_location(context: CheckContext, name: str) -> Location:
    """The ``<link>`` called ``name``, with its URDF line when known."""
    lines = (
        {link.name: link.line for link in context.description.links} if context.description else {}
    )
    return Location(_display_name(context), lines.get(name), "link", name)


def frame_location(context: CheckContext, frame_name: str) -> Location:
    """A checked frame: its link (or joint) element when the URDF declares one."""
    description = context.description
    if description is not None and any(link.name == frame_name for link in description.links):
        return link_location(context, frame_name)
    if description is not None and description.urdf_joint(frame_name) is not None:
        return joint_location(context, frame_name)
    return Location(_display_name(context), None, "frame", frame_name)


def _display_name(context: CheckContext) -> str:
    if context.description is not None:
        return context.description.display_name
    return context.file


def sample_configurations(
    robot: Robot, samples: int, seed: int, *, include_neutral: bool = True
) -> list[tuple[str, np.ndarray]]:
    """``neutral`` (optionally) then ``random[i]`` configurations inside the limits.

    The same ``(samples, seed)`` always gives the same list (``np.random.default_rng(seed)``):
    the first ``samples`` draws of the robot's one seeded sequence, drawn once for every rule
    (:mod:`jacobcli.checks.sampled`).
    """
    from jacobcli.checks.sampled import sampled
    from jacobcli.kinematics.configuration import neutral

    labelled = [("neutral", neutral(robot))] if include_neutral else []
    draws = sampled(robot).draws(samples, seed)
    labelled += [(f"random[{i}]", q) for i, q in enumerate(draws)]
    return labelled


def owner_joint(robot: Robot, label: str) -> str:
    """The joint name of a velocity label (``base:wz`` -> ``base``; ``elbow`` -> ``elbow``)."""
    names = {joint.name for joint in robot.joints}
    if label in names:
        return label
    head = label.rpartition(":")[0]
    return head if head in names else label


def as_list(values: Iterable[float]) -> list[float]:
    """Plain floats for finding data (JSON-ready)."""
    return [float(v) for v in values]
