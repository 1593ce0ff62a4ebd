"""Model-stage rules in detail: rank, kinematics, dynamics; and through the engine and CLI."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from rules_support import RULE_SAMPLES, SAMPLES_ROOT, make_context, run_all

from jacobcli.checks.frame_kinematics import FD_OPTIONS, frame_kinematics
from jacobcli.checks.model import Severity
from jacobcli.checks.rules_common import run_rule
from jacobcli.kinematics.reference import Reference

SETTINGS = {"samples": 4}


def test_coincident_axes_name_the_dependent_pair() -> None:
    context = make_context(SAMPLES_ROOT / "broken" / "coincident_axes.urdf", settings=SETTINGS)
    (finding,) = run_rule(context, "J301")
    assert finding.data["dependent_joints"] == [["joint2", "joint3"]]
    assert finding.data["generic_rank"] == 5 and finding.data["expected_rank"] == 6
    assert finding.location.name == "joint3"


def test_planar_arms_are_not_rank_deficient() -> None:
    for name in ("planar_2r.urdf", "arm7.urdf"):
        context = make_context(SAMPLES_ROOT / name, settings=SETTINGS)
        assert run_rule(context, "J301") == []


def test_singular_neutral_names_the_lost_direction() -> None:
    context = make_context(RULE_SAMPLES / "J302_singular-at-neutral_fail.urdf", settings=SETTINGS)
    (finding,) = run_rule(context, "J302")
    assert (finding.data["rank"], finding.data["generic_rank"]) == (2, 3)
    (lost,) = np.array(finding.data["lost_directions"])
    robot, frame = context.robot, context.frames[0]
    assert robot is not None
    jacobian = robot.frame_jacobian(
        np.array(finding.data["q"]), frame, Reference.LOCAL_WORLD_ALIGNED
    )
    assert np.linalg.norm(jacobian.T @ lost) < 1e-9  # not reached by the current Jacobian
    assert abs(lost[0]) == pytest.approx(1.0, abs=1e-12)  # +-vx, in the arm's plane
    assert run_rule(context, "J303") == []  # singular is J302's, not J303's


def test_conditioning_threshold_is_an_option() -> None:
    path = RULE_SAMPLES / "J303_ill-conditioned-at-neutral_pass.urdf"
    assert run_rule(make_context(path), "J303") == []
    strict = make_context(path, settings={"rules": {"J303": {"threshold": 1.0}}})
    (finding,) = run_rule(strict, "J303")
    assert finding.data["threshold"] == 1.0 and finding.data["length_scale"] > 0.5


def test_one_fd_check_run_serves_every_kinematics_rule() -> None:
    context = make_context(RULE_SAMPLES / "J201_jacobian-fd-mismatch_pass.urdf", settings=SETTINGS)
    for rule_id in ("J201", "J202", "J203", "J204", "J205", "J206"):
        assert run_rule(context, rule_id) == []
    assert len([key for key in context.cache if key.startswith("fd:")]) == 1
    run = frame_kinematics(context, context.frames[0], {**FD_OPTIONS, "samples": 4})
    assert run.result.passed and run.result.cross_parser is not None


def test_fd_mismatch_from_absurd_limits_is_named() -> None:
    path = RULE_SAMPLES / "J201_jacobian-fd-mismatch_fail.urdf"
    context = make_context(path, settings=SETTINGS)
    findings = run_rule(context, "J201")
    assert {f.location.name for f in findings} == {"wrist"}
    assert all("lost in rounding" in f.message for f in findings)
    assert findings[0].data["seed"] == 0 and len(findings[0].data["q"]) == 3


def test_time_variation_of_a_frame_after_a_mimic_branch_is_right() -> None:
    """Pinocchio's own dJ/dt of 'hand' is wrong on this mimic model; jacob's (folded) is
    the central difference of J, so J206 finds nothing with or without --no-mimic."""
    import pinocchio as pin

    path = Path(__file__).parent / "data" / "mimic" / "arm_after_mimic_branch.urdf"
    context = make_context(path, settings=SETTINGS)
    assert run_rule(context, "J206") == []
    assert run_rule(make_context(path, settings=SETTINGS, mimic=False), "J206") == []
    robot = context.robot
    assert robot is not None and robot.mimic_applied
    frame = robot.frame("hand")
    q = robot.integrate(pin.neutral(robot.model), np.array([0.3, -0.5, 0.8, 0.4]))
    v = np.array([0.9, -0.4, 1.2, 0.7])
    eps = 1e-6
    expected = (
        robot.frame_jacobian(robot.integrate(q, eps * v), frame, Reference.LOCAL_WORLD_ALIGNED)
        - robot.frame_jacobian(robot.integrate(q, -eps * v), frame, Reference.LOCAL_WORLD_ALIGNED)
    ) / (2 * eps)
    ours = robot.frame_jacobian_time_variation(q, v, frame, Reference.LOCAL_WORLD_ALIGNED)
    np.testing.assert_allclose(ours, expected, atol=1e-7)
    data = robot.model.createData()
    pin.computeJointJacobiansTimeVariation(robot.model, data, q, v)
    theirs = pin.getFrameJacobianTimeVariation(
        robot.model, data, frame.frame_id, pin.LOCAL_WORLD_ALIGNED
    )
    assert np.abs(theirs - expected).max() > 0.1


def test_no_mimic_is_information() -> None:
    context = make_context(SAMPLES_ROOT / "gripper_mimic.urdf", mimic=False)
    (finding,) = run_rule(context, "J132")
    assert finding.severity is Severity.INFO and finding.location.name == "right_finger_joint"


def test_gravity_rule_reports_worst_configuration() -> None:
    path = RULE_SAMPLES / "J401_effort-below-gravity_fail.urdf"
    (finding,) = run_rule(make_context(path, settings=SETTINGS), "J401")
    assert finding.location.name == "elbow" and finding.data["ratio"] > 1
    assert abs(finding.data["torque"]) > finding.data["effort_limit"] == 0.5
    assert np.isfinite(finding.data["q"]).all()


def test_kinematics_only_description_is_one_information_finding(tmp_path) -> None:
    text = (RULE_SAMPLES / "J133_missing-inertial_pass.urdf").read_text()
    start = text.index("<inertial>")
    while start >= 0:
        text = text[:start] + text[text.index("</inertial>", start) + len("</inertial>") :]
        start = text.find("<inertial>")
    path = tmp_path / "massless.urdf"
    path.write_text(text)
    context = make_context(path)
    (finding,) = run_rule(context, "J133")
    assert finding.severity is Severity.INFO and finding.location.line is None
    assert run_rule(context, "J401") == []


def test_seeded_runs_are_reproducible() -> None:
    path = RULE_SAMPLES / "J401_effort-below-gravity_fail.urdf"
    first = run_all(make_context(path, settings={"samples": 3, "seed": 5}))
    second = run_all(make_context(path, settings={"samples": 3, "seed": 5}))
    assert [f.data for f in first] == [f.data for f in second]


def test_engine_and_cli_agree_with_the_rules() -> None:
    from jacobcli.checks.engine import CheckPlan, FileRequest, check_file
    from jacobcli.checks.registry import all_rules
    from jacobcli.loading.loader import LoadOptions

    fail = RULE_SAMPLES / "J301_structural-rank-deficiency_fail.urdf"
    result = check_file(
        FileRequest(LoadOptions(str(fail)), settings=SETTINGS), CheckPlan(tuple(all_rules()))
    )
    assert "J301" in {f.rule_id for f in result.findings}
    jacob = [sys.executable, "-m", "jacobcli", "check"]
    failed = subprocess.run([*jacob, str(fail), "--samples", "4"], capture_output=True)
    assert failed.returncode == 1, failed.stderr
    assert b"J301" in failed.stdout
    ok = RULE_SAMPLES / "J301_structural-rank-deficiency_pass.urdf"
    passed = subprocess.run([*jacob, str(ok), "--samples", "4"], capture_output=True)
    assert passed.returncode == 0, passed.stdout
    broken = subprocess.run([*jacob, str(RULE_SAMPLES / "J001_malformed-xml_fail.urdf")])
    assert broken.returncode == 1  # an input finding is a finding
