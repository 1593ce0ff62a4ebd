"""Helpers for the rule tests: a CheckContext built like ``jacob check`` builds it, and rule runs.

Independent of the engine: the description is loaded with ``raise_on_error=False``, the model is
built only when the description has no structural error, and the frames default to the leaf
links.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from jacobcli.checks.model import CheckContext, Finding, Stage
from jacobcli.checks.registry import all_rules
from jacobcli.checks.rules_common import rule_options
from jacobcli.errors import JacobError
from jacobcli.loading.loader import LoadOptions, load_description, robot_from_description

SAMPLES_ROOT = Path(__file__).resolve().parents[1] / "sample_urdfs"
RULE_SAMPLES = SAMPLES_ROOT / "rules"
DEFECT_MARK = "<!-- defect -->"
_EXPECT = re.compile(r"expect: (J\d{3}) (error|warning|info)")


def make_context(
    path: Path | str,
    frames: Sequence[str] | None = None,
    settings: Mapping[str, Any] | None = None,
    **load: Any,
) -> CheckContext:
    """Load ``path`` as far as it goes into a :class:`CheckContext`."""
    options = LoadOptions(location=str(path), **load)
    context = CheckContext(file=str(path), load_options=options, settings=dict(settings or {}))
    try:
        context.description = load_description(options, raise_on_error=False)
        if any(p.severity == "error" for p in context.description.problems):
            return context
        context.robot = robot_from_description(context.description, options)
        names = frames if frames is not None else context.robot.leaf_links()
        context.frames = tuple(context.robot.frame(name) for name in names)
    except JacobError as error:
        context.load_error = error
    return context


def run_all(context: CheckContext) -> list[Finding]:
    """Every registered rule whose stage the context reached, with its merged options."""
    reached = {Stage.INPUT}
    if context.description is not None:
        reached.add(Stage.DESCRIPTION)
    if context.robot is not None:
        reached.add(Stage.MODEL)
    findings: list[Finding] = []
    for rule in all_rules():
        if rule.stage in reached:
            findings.extend(rule.check(context, rule_options(context, rule)))
    return findings


def expectation(path: Path) -> tuple[str, str, int | None]:
    """``(rule id, severity, line)`` from a failing sample's header and its defect mark."""
    text = path.read_text(encoding="utf-8")
    match = _EXPECT.search(text)
    assert match, f"{path.name}: no 'expect: J### severity' in the header"
    lines = [number for number, line in enumerate(text.splitlines(), 1) if DEFECT_MARK in line]
    return match.group(1), match.group(2), lines[0] if lines else None
