"""The whole example-robot-data corpus through every rule, every leaf frame, few samples.

Nothing may crash; the corpus's known defects must be found; and every Jacobian or
cross-parser mismatch must be a named problem of its file (absurd limits), never noise.
"""

from __future__ import annotations

from collections import defaultdict

import pytest
from conftest import ERD_ROBOTS
from rules_support import make_context

from jacobcli.checks.model import Finding, Stage
from jacobcli.checks.registry import all_rules
from jacobcli.checks.rules_common import rule_options

pytestmark = pytest.mark.skipif(ERD_ROBOTS is None, reason="example-robot-data not installed")
SETTINGS = {"samples": 1, "rules": {"J301": {"samples": 8}, "J302": {"samples": 8}}}


@pytest.fixture(scope="module")
def corpus() -> dict[str, list[Finding]]:
    """Findings per file (relative to ``robots/``); a crashing rule fails the fixture."""
    assert ERD_ROBOTS is not None
    results: dict[str, list[Finding]] = {}
    crashes = []
    rules = all_rules()
    for path in sorted(ERD_ROBOTS.rglob("*.urdf")):
        context = make_context(path, settings=SETTINGS)
        reached = {Stage.INPUT}
        reached |= {Stage.DESCRIPTION} if context.description else set()
        reached |= {Stage.MODEL} if context.robot else set()
        findings: list[Finding] = []
        for rule in (r for r in rules if r.stage in reached):
            try:
                findings.extend(rule.check(context, rule_options(context, rule)))
            except Exception as error:  # collect every crash, then fail once
                crashes.append(f"{path.name} {rule.id}: {type(error).__name__}: {error}")
        results[str(path.relative_to(ERD_ROBOTS))] = findings
    assert not crashes, crashes
    return results


def _ids(findings: list[Finding]) -> set[str]:
    return {f.rule_id for f in findings}


def test_whole_corpus_is_checked(corpus: dict[str, list[Finding]]) -> None:
    assert len(corpus) == 69


def test_unnamed_robot_is_an_input_finding(corpus: dict[str, list[Finding]]) -> None:
    assert _ids(corpus["ur_description/urdf/ur3.urdf"]) == {"J008"}


def test_missing_mimic_target_is_found(corpus: dict[str, list[Finding]]) -> None:
    findings = corpus["alex_description/urdf/alex_psyonic_hands.urdf"]
    missing = [f for f in findings if f.rule_id == "J116"]
    assert len(missing) == 8
    assert any("'index_q1'" in f.message for f in missing)


def test_inertia_problems_are_found(corpus: dict[str, list[Finding]]) -> None:
    romeo = corpus["romeo_description/urdf/romeo_laas_small.urdf"]
    negative = [f.location.name for f in romeo if f.rule_id == "J122"]
    assert "body" in negative and "LHipPitch_link" in negative


def test_jacobian_mismatches_are_named_problems_of_their_file(
    corpus: dict[str, list[Finding]],
) -> None:
    by_rule: dict[str, set[str]] = defaultdict(set)
    for file, findings in corpus.items():
        for finding in findings:
            by_rule[finding.rule_id].add(file)
            if finding.rule_id in ("J201", "J202"):
                assert "lost in rounding" in finding.message, finding.message
    # No file of the corpus has a wrong Jacobian. (iris' rotors, limited to +-1e16 rad, used to
    # show FD steps lost in rounding until random samples were kept within a turn of zero.)
    assert not by_rule["J201"] and not by_rule["J202"]
    assert not by_rule["J203"] and not by_rule["J204"] and not by_rule["J205"]
    # dJ/dt on mimic models (PR2, Panda, TALOS, TIAGo Pro...) is folded through the model
    # without mimics: Pinocchio 4.1's own time variation there was wrong.
    assert not by_rule["J206"]


def test_collinear_yaw_axes_of_romeo_are_a_structural_deficiency(
    corpus: dict[str, list[Finding]],
) -> None:
    (finding,) = [
        f for f in corpus["romeo_description/urdf/romeo_small.urdf"] if f.rule_id == "J301"
    ]
    assert finding.data["dependent_joints"] == [["TrunkYaw", "NeckYaw"]]
    assert "gaze" in finding.data["frames"]
