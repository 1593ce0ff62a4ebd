"""jacob diff: identical files, a 1 cm joint-origin change, renames, gates, git:REV:path."""

from __future__ import annotations

import shutil
import subprocess

import numpy as np
import pytest
from conftest import SAMPLES, validate_output

from jacobcli.commands.diff import diff_robots
from jacobcli.loading.loader import LoadOptions, load_robot

ARM7 = SAMPLES / "arm7.urdf"
TEXT = ARM7.read_text()
JOINT1_ORIGIN = '<origin xyz="0 0 0.15" rpy="0 0 0"/>'
UPSTREAM = {"base_link"}


@pytest.fixture(scope="module")
def old_robot():
    return load_robot(LoadOptions(str(ARM7)))


def _write(tmp_path, text, name="new.urdf"):
    path = tmp_path / name
    path.write_text(text)
    return path


def _moved(tmp_path):
    assert TEXT.count(JOINT1_ORIGIN) == 1
    return _write(tmp_path, TEXT.replace(JOINT1_ORIGIN, '<origin xyz="0.01 0 0.15" rpy="0 0 0"/>'))


def test_identical_files_report_no_change(old_robot):
    result = diff_robots(old_robot, old_robot, old_label="a", new_label="a", samples=5)
    assert result.identical and result.structure.identical
    assert all(f.max_position == 0 and f.max_jacobian == 0 for f in result.frames)
    assert max(f.max_rotation for f in result.frames) < 1e-12


def test_one_centimetre_origin_change_is_exact_downstream(tmp_path, old_robot):
    new = load_robot(LoadOptions(str(_moved(tmp_path))))
    result = diff_robots(old_robot, new, old_label="old", new_label="new", samples=8, seed=4)
    (change,) = result.structure.changes
    assert (change.name, change.field) == ("joint1", "origin_xyz")
    assert change.new == (0.01, 0.0, 0.15) and change.line is not None
    by_name = {f.frame: f for f in result.frames}
    for name, frame in by_name.items():
        if name in UPSTREAM:
            assert frame.max_position == 0 and frame.max_jacobian == 0
        else:
            # joint1 sits on the fixed base: every downstream frame is translated by exactly 1 cm.
            assert frame.max_position == pytest.approx(0.01, abs=1e-12)
            assert frame.max_rotation < 1e-12
    # A pure translation of the whole moving chain leaves LWA Jacobians unchanged.
    assert max(f.max_jacobian for f in result.frames) < 1e-12
    assert max(f.max_singular_value for f in result.frames) < 1e-12


def test_rename_is_paired(tmp_path, old_robot):
    renamed = TEXT.replace('"joint3"', '"elbow_roll"').replace('"link3"', '"upper3"')
    new = load_robot(LoadOptions(str(_write(tmp_path, renamed))))
    result = diff_robots(old_robot, new, old_label="old", new_label="new", samples=3)
    s = result.structure
    assert [(r.old, r.new) for r in s.renamed_joints] == [("joint3", "elbow_roll")]
    assert [(r.old, r.new) for r in s.renamed_links] == [("link3", "upper3")]
    assert s.added_joints == s.removed_joints == () and s.changes == ()
    assert not any(f.changed for f in result.frames)
    assert {"elbow_roll", "upper3"} <= {f.frame for f in result.frames}


def test_removed_joint_and_changed_limits_and_mass(tmp_path, old_robot):
    start = TEXT.index('  <joint name="tcp_joint"')
    text = TEXT[:start] + "</robot>\n"
    text = text.replace(
        'lower="-2.0" upper="2.0" effort="150"', 'lower="-1.5" upper="2.0" effort="120"'
    )
    text = text.replace('<mass value="4"/>', '<mass value="4.5"/>')
    new = load_robot(LoadOptions(str(_write(tmp_path, text))))
    s = diff_robots(old_robot, new, old_label="o", new_label="n", samples=1).structure
    assert s.removed_joints == ("tcp_joint",) and s.removed_links == ("tcp",)
    fields = {(c.name, c.field): (c.old, c.new) for c in s.changes}
    assert fields[("joint2", "lower")] == (-2.0, -1.5)
    assert fields[("joint2", "effort")] == (150.0, 120.0)
    assert fields[("base_link", "mass")] == (4.0, 4.5)


def test_cli_gates_and_json(jacob, tmp_path, output_schema):
    moved = _moved(tmp_path)
    ok = jacob(["diff", ARM7, moved, "--samples", "3", "--max-pose-change", "0.02"])
    assert ok.code == 0 and "moves" in ok.stdout and "1 cm" in ok.stdout
    failed = jacob(["diff", ARM7, moved, "--samples", "3", "--max-pose-change", "0.005", "--json"])
    assert failed.code == 1
    document = failed.json()
    validate_output(document, output_schema)
    violations = document["result"]["gate_violations"]
    assert {v["frame"] for v in violations} >= {"tcp", "flange"}
    assert all(v["value"] == pytest.approx(0.01) for v in violations)
    github = jacob(
        ["diff", ARM7, moved, "--samples", "2", "--max-pose-change", "0.005", "--format", "github"]
    )
    assert github.code == 1 and "::error file=" in github.stdout
    same = jacob(
        ["diff", ARM7, ARM7, "--samples", "2", "--max-pose-change", "0", "--format", "concise"]
    )
    assert same.code == 0 and "no kinematic or structural change" in same.stdout


@pytest.mark.skipif(shutil.which("git") is None, reason="git not installed")
def test_git_revision_input(jacob, tmp_path, monkeypatch):
    repo = tmp_path / "repo"
    (repo / "robots").mkdir(parents=True)
    target = repo / "robots" / "arm.urdf"
    target.write_text(TEXT)

    def git(*args: str) -> None:
        subprocess.run(["git", *args], cwd=repo, check=True, capture_output=True)

    git("init", "-q")
    git("-c", "user.name=t", "-c", "user.email=t@t", "add", "robots/arm.urdf")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "one")
    target.write_text(TEXT.replace(JOINT1_ORIGIN, '<origin xyz="0 0.03 0.15" rpy="0 0 0"/>'))
    monkeypatch.chdir(repo / "robots")
    run = jacob(["diff", "git:HEAD:robots/arm.urdf", "arm.urdf", "--json", "--samples", "2"])
    assert run.code == 0, run.stderr
    result = run.json()["result"]
    assert result["old"] == "git:HEAD:robots/arm.urdf"
    tcp = next(f for f in result["frames"] if f["frame"] == "tcp")
    assert tcp["max_position"] == pytest.approx(0.03, abs=1e-12)
    bad = jacob(["diff", "git:--output=x:arm.urdf", "arm.urdf"])
    assert bad.code == 2
    ranged = jacob(["diff", "git:HEAD~1..HEAD:robots/arm.urdf", "arm.urdf"])
    assert ranged.code == 2 and "is a range of revisions" in ranged.stderr
    missing = jacob(["diff", "git:HEAD:robots/none.urdf", "arm.urdf"])
    assert missing.code == 2 and "git show failed" in missing.stderr


def test_new_joint_sits_at_neutral(tmp_path, old_robot):
    """Splitting tcp_joint with a new revolute joint: at neutral the tcp does not move."""
    text = TEXT.replace(
        '<joint name="tcp_joint" type="fixed">\n    <parent link="flange"/>',
        '<joint name="tool_spin" type="revolute">\n    <parent link="flange"/>\n'
        '    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>',
    )
    new = load_robot(LoadOptions(str(_write(tmp_path, text))))
    result = diff_robots(old_robot, new, old_label="o", new_label="n", samples=4)
    tcp = next(f for f in result.frames if f.frame == "tcp")
    assert result.structure.removed_joints == ("tcp_joint",)
    assert result.structure.added_joints == ("tool_spin",)
    assert result.frames_only_old == ("tcp_joint",) and result.frames_only_new == ("tool_spin",)
    assert tcp.max_position < 1e-12
    # Only the new column differs (old: none, i.e. zero): the flange z axis in world axes,
    # [z x (p_tcp - p_flange); z], at the same neutral + 4 seeded configurations.
    from jacobcli.kinematics.configuration import neutral, random_configuration

    rng = np.random.default_rng(0)
    qs = [neutral(old_robot)] + [random_configuration(old_robot, rng) for _ in range(4)]
    flange, tool = old_robot.frame("flange"), old_robot.frame("tcp")
    expected = 0.0
    for q in qs:
        axis = old_robot.frame_placement(q, flange).rotation[:, 2]
        offset = old_robot.frame_placement(q, tool).translation
        offset = offset - old_robot.frame_placement(q, flange).translation
        expected = max(expected, float(np.abs(np.r_[np.cross(axis, offset), axis]).max()))
    assert tcp.max_jacobian == pytest.approx(expected, abs=1e-12)
    assert np.isfinite(tcp.manipulability_new[0])


XACRO_MAIN = """<?xml version="1.0"?>
<robot name="pkg_arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="$(find my_arm)/urdf/arm.xacro"/>
  <xacro:include filename="parts/tool.xacro"/>
  <link name="base"/>
  <xacro:arm parent="base"/>
  <xacro:tool parent="link1"/>
</robot>
"""
XACRO_ARM = """<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="arm" params="parent">
    <joint name="joint1" type="revolute">
      <parent link="${parent}"/><child link="link1"/>
      <origin xyz="0 0 ${height}" rpy="0 0 0"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/>
    </joint>
    <link name="link1"/>
  </xacro:macro>
  <xacro:property name="height" value="0.15"/>
</robot>
"""
XACRO_TOOL = """<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="tool" params="parent">
    <joint name="tool_joint" type="fixed">
      <parent link="${parent}"/><child link="tool"/><origin xyz="0.1 0 0" rpy="0 0 0"/>
    </joint>
    <link name="tool"/>
  </xacro:macro>
</robot>
"""


@pytest.mark.skipif(shutil.which("git") is None, reason="git not installed")
def test_a_xacro_at_a_revision_brings_its_includes_and_packages(jacob, tmp_path, monkeypatch):
    """Includes (relative and through $(find)) are read as they were at the revision."""
    repo = tmp_path / "repo"
    files = {
        "my_arm/package.xml": "<package><name>my_arm</name></package>\n",
        "my_arm/urdf/robot.urdf.xacro": XACRO_MAIN,
        "my_arm/urdf/arm.xacro": XACRO_ARM,
        "my_arm/urdf/parts/tool.xacro": XACRO_TOOL,
    }
    for relative, text in files.items():
        (repo / relative).parent.mkdir(parents=True, exist_ok=True)
        (repo / relative).write_text(text)

    def git(*args: str) -> None:
        subprocess.run(["git", *args], cwd=repo, check=True, capture_output=True)

    git("init", "-q")
    git("-c", "user.name=t", "-c", "user.email=t@t", "add", ".")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "one")
    # The working copy raises joint1 by 2 cm and moves the tool out by 1 cm
    (repo / "my_arm/urdf/arm.xacro").write_text(XACRO_ARM.replace('value="0.15"', 'value="0.17"'))
    (repo / "my_arm/urdf/parts/tool.xacro").write_text(XACRO_TOOL.replace("0.1 0 0", "0.11 0 0"))
    monkeypatch.chdir(repo / "my_arm" / "urdf")
    old = "git:HEAD:my_arm/urdf/robot.urdf.xacro"
    run = jacob(["diff", old, "robot.urdf.xacro", "--json", "--samples", "0"])
    assert run.code == 0, run.stderr
    result = run.json()["result"]
    tool = next(f for f in result["frames"] if f["frame"] == "tool")
    assert tool["max_position"] == pytest.approx(np.hypot(0.02, 0.01), abs=1e-12)
    same = jacob(["diff", old, old, "--json", "--samples", "0"])
    assert same.code == 0, same.stderr
    assert same.json()["result"]["identical"] is True
    monkeypatch.setattr("jacobcli.loading.revisions.MAX_TREE_FILES", 3)
    capped = jacob(["diff", old, "robot.urdf.xacro", "--samples", "0"])
    assert capped.code == 2 and "more than 3 description files" in capped.stderr


def test_a_changed_mimic_reads_with_its_field_names(jacob, tmp_path):
    changed = tmp_path / "gripper.urdf"
    text = (SAMPLES / "gripper_mimic.urdf").read_text()
    mimic = '<mimic joint="left_finger_joint" multiplier='
    assert text.count(mimic + '"1"') == 1
    changed.write_text(text.replace(mimic + '"1"', mimic + '"2"'))
    run = jacob(["diff", SAMPLES / "gripper_mimic.urdf", changed, "--samples", "0"])
    assert run.code == 0, run.stderr
    line = " ".join(run.stdout.split())
    assert "(joint=left_finger_joint, multiplier=1, offset=0) -> " in line
    assert "(joint=left_finger_joint, multiplier=2, offset=0)" in line
