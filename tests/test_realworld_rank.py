"""Rank, mass and effort rules on real, correct robot descriptions (issue 11 section 2).

Each case asserts the correct outcome read from the files (``../shared/realworld/README.md``)
and that the rule in question really ran, so nothing passes by not being checked.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import realworld

from jacobcli.checks.actuation import read_actuation
from jacobcli.checks.engine import static_links
from jacobcli.checks.model import CheckContext
from jacobcli.checks.rules_common import run_rule, sample_configurations
from jacobcli.checks.rules_dynamics import unactuated_joints
from jacobcli.commands.joint_columns import joint_columns
from jacobcli.commands.torque import gravity_torques
from jacobcli.loading.loader import LoadOptions, load_description, robot_from_description

JACOB = Path(sys.executable).with_name("jacob")
TIMEOUT = 300 * float(os.environ.get("JACOB_TEST_TIME_FACTOR", "1"))
XSARM = "interbotix_ros_manipulators/interbotix_ros_xsarms/interbotix_xsarm_descriptions/urdf"
TIAGO_PACKAGES = (
    "tiago_robot",
    "pmb2_robot",
    "pal_hey5",
    "pal_gripper",
    "pal_urdf_utils",
    "pal_robotiq_gripper",
)


def check(*args: str | Path) -> tuple[int, dict[str, Any]]:
    """``jacob check -F json ARGS`` in a subprocess: exit code and report."""
    done = subprocess.run(
        [str(JACOB), "check", "-F", "json", *map(str, args)],
        capture_output=True,
        text=True,
        timeout=TIMEOUT,
        check=False,
    )
    assert "Traceback" not in done.stderr, done.stderr
    return done.returncode, json.loads(done.stdout)


def findings(report: dict[str, Any], rule_id: str) -> list[dict[str, Any]]:
    return [f for file in report["result"]["files"] for f in file["findings"] if f["id"] == rule_id]


def ran(report: dict[str, Any], rule_id: str) -> bool:
    """True when ``rule_id`` ran on every file of the report."""
    statuses = [
        r["status"]
        for file in report["result"]["files"]
        for r in file["rules"]
        if r["id"] == rule_id
    ]
    return bool(statuses) and all(status == "ran" for status in statuses)


def model_context(path: Path, *package_paths: Path, **load: Any) -> CheckContext:
    """A context with the model built even when an inertia is J122-invalid (TIAGo's antenna):
    the kinematic and torque rules are judged here, whatever the gate does with J122."""
    options = LoadOptions(location=str(path), package_paths=[str(p) for p in package_paths], **load)
    context = CheckContext(file=str(path), load_options=options)
    context.description = load_description(options, raise_on_error=False)
    context.robot = robot_from_description(context.description, options)
    static = static_links(context.description, context.robot.root_joint)
    leaves = [name for name in context.robot.leaf_links() if name not in static]
    context.frames = tuple(context.robot.frame(name) for name in leaves)
    return context


def test_abb_irb2400_parallelogram_lever_passes() -> None:
    abb = realworld("abb")
    path = realworld("abb/abb_irb2400_support/urdf/irb2400_12_155.xacro")
    code, report = check(path, "--package-path", abb)
    assert code == 0 and report["result"]["summary"]["errors"] == 0
    assert ran(report, "J301") and not findings(report, "J301")
    for mimic in (True, False):  # honoured or independent, the lever is not a defect
        context = model_context(path, abb, mimic=mimic)
        assert context.frames and run_rule(context, "J301") == []


def test_interbotix_px150_servo_horn_is_not_a_rank_defect() -> None:
    path = realworld(f"{XSARM}/px150.urdf.xacro")
    code, report = check(path)
    assert code == 0 and ran(report, "J301") and not findings(report, "J301")
    frames = {frame for file in report["result"]["files"] for frame in file["frames"]}
    assert "px150/gripper_prop_link" in frames  # judged, and passes
    # Without the gripper bar the horn hangs beside the ee_arm_link tool frame alone.
    bare = model_context(path, xacro_args={"show_gripper_bar": "false"})
    assert "px150/gripper_prop_link" in [f.name for f in bare.frames]
    assert run_rule(bare, "J301") == []


def test_interbotix_xsarm_sweep_has_no_error() -> None:
    code, report = check(realworld(XSARM))
    assert report["result"]["summary"]["files"] == 13
    assert report["result"]["summary"]["errors"] == 0 and code == 0
    assert ran(report, "J301") and ran(report, "J302")


def test_pr2_counterbalanced_shoulders_are_not_blamed() -> None:
    path = realworld("pr2_common/pr2_description/robots/pr2.urdf.xacro")
    code, report = check(path, "--select", "J401", "--fail-on", "warning")
    assert code == 0 and ran(report, "J401")
    blamed = {f["location"]["name"] for f in findings(report, "J401")}
    assert not blamed & {"r_shoulder_lift_joint", "l_shoulder_lift_joint"}
    # The real outcome: with the arms' weight in g(q) the shoulders would exceed their limit.
    context = model_context(path)
    robot = context.robot
    assert robot is not None
    actuation = read_actuation(robot.description)
    assert {"r_shoulder_lift_link", "r_upper_arm_link"} <= actuation.weightless
    columns = joint_columns(robot)
    lift = columns.labels.index("r_shoulder_lift_joint")
    worst = max(abs(gravity_torques(robot, q)[lift]) for _, q in sample_configurations(robot, 4, 0))
    assert worst > columns.effort_limits[lift]


def test_tiago_passive_suspension_has_no_effort_finding() -> None:
    root = realworld("")
    path = realworld("tiago_robot/tiago_description/robots/tiago.urdf.xacro")
    context = model_context(path, *(root / name for name in TIAGO_PACKAGES))
    robot = context.robot
    assert robot is not None and robot.nv == 58
    suspension = {"suspension_left_joint", "suspension_right_joint"}
    skipped = unactuated_joints(robot, read_actuation(robot.description))
    assert suspension <= set(skipped)
    assert all("no <transmission>" in skipped[name] for name in suspension)
    assert "arm_1_joint" not in skipped and "torso_lift_joint" not in skipped
    assert not {f.location.name for f in run_rule(context, "J401")} & suspension
    # Gravity on the suspension exceeds its 100 N limit: skipping it is what keeps it quiet.
    columns = joint_columns(robot)
    index = columns.labels.index("suspension_left_joint")
    torques = [abs(gravity_torques(robot, q)[index]) for _, q in sample_configurations(robot, 4, 0)]
    assert max(torques) > columns.effort_limits[index]


def test_ur5e_singular_zero_pose_is_information_only() -> None:
    path = realworld("universal_robot/ur_description/urdf/ur5e.xacro")
    code, report = check(path, "--ignore", "J130", "--fail-on", "warning")
    assert code == 0 and ran(report, "J302")
    (singular,) = findings(report, "J302")
    assert singular["severity"] == "info" and singular["data"]["configuration"] == "reference"
    (lost,) = singular["data"]["lost_directions"]
    assert np.linalg.norm(lost) == pytest.approx(1.0)
    assert not findings(report, "J303")
