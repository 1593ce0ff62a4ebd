"""The draws and Jacobians the sampling rules share (jacobcli.checks.sampled), and what sharing
must never change: a rule's findings do not depend on which other rules ran before it."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import erd

from jacobcli.checks.engine import CheckPlan, FileRequest, check_file
from jacobcli.checks.registry import all_rules
from jacobcli.checks.rules_common import sample_configurations
from jacobcli.checks.sampled import REFERENCE, SampledKinematics, sampled
from jacobcli.checks.selection import RuleSelection
from jacobcli.kinematics.configuration import neutral, random_configuration
from jacobcli.loading.loader import LoadOptions, load_robot

HUMANOID = "simple_humanoid_description/urdf/simple_humanoid.urdf"


def test_draws_are_prefixes_of_one_seeded_sequence_whatever_was_drawn_before() -> None:
    robot = load_robot(LoadOptions(location=str(erd(HUMANOID))))
    rng = np.random.default_rng(5)
    expected = [random_configuration(robot, rng) for _ in range(32)]
    shared = SampledKinematics(robot)
    assert len(shared.draws(32, 5)) == 32
    for count in (0, 3, 8, 32):
        draws = shared.draws(count, 5)
        assert len(draws) == count
        assert all(np.array_equal(a, b) for a, b in zip(draws, expected, strict=False))
    draws = shared.draws(3, 5)
    draws[0][:] = 99.0  # the caller's copy: the next caller sees the sequence untouched
    assert np.array_equal(shared.draws(1, 5)[0], expected[0])
    other = shared.draws(2, 6)
    assert not np.array_equal(other[0], expected[0])  # another seed, another sequence


def test_sample_configurations_are_neutral_then_the_shared_draws() -> None:
    robot = load_robot(LoadOptions(location=str(erd(HUMANOID))))
    labelled = sample_configurations(robot, 4, 0)
    assert [label for label, _ in labelled] == ["neutral"] + [f"random[{i}]" for i in range(4)]
    assert np.array_equal(labelled[0][1], neutral(robot))
    draws = sampled(robot).draws(4, 0)
    assert all(np.array_equal(q, d) for (_, q), d in zip(labelled[1:], draws, strict=True))
    assert len(sample_configurations(robot, 2, 0, include_neutral=False)) == 2


def test_shared_jacobians_are_pinocchios_at_the_draws() -> None:
    robot = load_robot(LoadOptions(location=str(erd("panda_description/urdf/panda.urdf"))))
    frame = robot.frame("panda_hand")
    shared = SampledKinematics(robot)
    jacobians = list(shared.jacobians(frame, 5, 0))
    for q, jacobian in zip(shared.draws(5, 0), jacobians, strict=True):
        assert np.array_equal(jacobian, robot.frame_jacobian(q, frame, REFERENCE))
    jacobians[0][:] = 0.0  # a copy as well
    assert np.abs(shared.jacobian(frame, 0, 0)).max() > 0.1


def _findings(path: str, select: tuple[str, ...]) -> dict[str, list[tuple[str, str]]]:
    plan = CheckPlan(tuple(all_rules()), RuleSelection(select=select))
    result = check_file(FileRequest(LoadOptions(location=path)), plan)
    found: dict[str, list[tuple[str, str]]] = {}
    for finding in result.findings:
        found.setdefault(finding.rule_id, []).append((finding.message, repr(finding.data)))
    return found


@pytest.mark.parametrize("rule", ["J401", "J201", "J302"])
def test_a_rules_findings_do_not_depend_on_the_rules_that_ran_before(rule: str) -> None:
    """J301 draws 32 configurations first; J401 and J201 still judge their own 8 (and J302
    its generic rank), to the bit."""
    path = str(erd(HUMANOID))
    alone = _findings(path, (rule,))
    after_others = _findings(path, ("J201", "J301", "J302", rule))
    assert alone.get(rule) == after_others.get(rule)
    if rule == "J401":
        assert alone[rule]  # the humanoid's waist motors are too weak: something to compare
