"""Every rule sample in ``sample_urdfs/rules``: the failing one is found, the passing one is not.

A failing sample's header says ``expect: J### <severity>`` and the offending element's line
carries ``<!-- defect -->``; the finding must have that rule id, severity and line.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from rules_support import RULE_SAMPLES, expectation, make_context, run_all

from jacobcli.checks.registry import all_rules

FAILING = sorted(RULE_SAMPLES.glob("J*_fail.urdf*"))
PASSING = sorted(RULE_SAMPLES.glob("J*_pass.urdf*"))
SETTINGS = {"samples": 4}


def _rule_id(path: Path) -> str:
    return path.name.split("_", 1)[0]


def test_samples_exist_for_rules() -> None:
    ids = {rule.id for rule in all_rules()}
    assert {_rule_id(p) for p in FAILING} <= ids
    assert len(FAILING) == len(PASSING) >= 40


@pytest.mark.parametrize("path", FAILING, ids=lambda p: p.name)
def test_failing_sample_is_found(path: Path) -> None:
    rule_id, severity, line = expectation(path)
    context = make_context(path, settings=SETTINGS)
    own = [f for f in run_all(context) if f.rule_id == rule_id]
    assert own, f"{path.name}: no {rule_id} finding"
    assert any(f.severity.value == severity for f in own), [f.severity for f in own]
    if line is not None:
        assert line in [f.location.line for f in own], [f.location for f in own]
    assert all(f.message and "\n" not in f.message for f in own)


@pytest.mark.parametrize("path", PASSING, ids=lambda p: p.name)
def test_passing_sample_is_clean(path: Path) -> None:
    rule_id = _rule_id(path)
    context = make_context(path, settings=SETTINGS)
    assert context.load_error is None, context.load_error
    found = [f.message for f in run_all(context) if f.rule_id == rule_id]
    assert not found
