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


WITHOUT_SAMPLES = {
    "J006": "refused only under a trust policy (--untrusted): test_untrusted_confinement.py",
    "J007": "Pinocchio refusing a file jacob's validation accepted: each known case became a "
    "structure rule with samples, so no file is known to reach it",
    "J009": "a bug in jacob or a caught native crash: test_check_engine.py injects one",
    "J010": "needs a selection that silences the error stopping the file: test_check_gate.py",
    "J203": "an identity of Pinocchio's kinematics (LOCAL, WORLD and LWA are one motion): a "
    "failing file would be a Pinocchio bug",
    "J205": "an identity of Pinocchio's kinematics (J q-dot is the frame velocity)",
    "J206": "an identity of Pinocchio's kinematics (dJ/dt; mimic models are folded)",
}
"""Rules with no failing/passing sample pair, and why (the test keeps this list exact)."""


def test_samples_exist_for_rules() -> None:
    ids = {rule.id for rule in all_rules()}
    failing = {_rule_id(p) for p in FAILING}
    passing = {_rule_id(p) for p in PASSING}
    assert failing <= ids and failing == passing
    assert ids - failing == set(WITHOUT_SAMPLES), "give the rule samples or a reason here"
    assert all(reason.strip() for reason in WITHOUT_SAMPLES.values())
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
