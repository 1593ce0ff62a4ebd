"""The loading pipeline: sources, xacro, packages, strict parse, root joints and mimic joints."""

from __future__ import annotations

import hashlib
import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from conftest import SAMPLES, erd, run_jacob
from lxml import etree

from jacobcli.errors import (
    InputError,
    PackageNotFoundError,
    RefusedInputError,
    ResourceLimitError,
    UrdfStructureError,
    UsageError,
    XmlSyntaxError,
)
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.limits import InputLimits
from jacobcli.loading.loader import LoadOptions, load_description, load_robot, parse_xacro_args
from jacobcli.loading.pinocchio_build import build_model

pytestmark = pytest.mark.usefixtures("clean_env")  # no NO_COLOR, JACOB_*, ROS paths

XACRO_PKG = SAMPLES / "xacro_arm"
XACRO = XACRO_PKG / "urdf" / "arm.urdf.xacro"
EXPANDED = XACRO_PKG / "urdf" / "arm_expanded.urdf"
BASE_TO_TOOL = 0.10 + 0.15 + 0.08 + 0.05  # base, column, wrist, tool offset (m)


def tool_height(robot) -> float:
    q = np.zeros(robot.nq)
    return float(robot.frame_placement(q, robot.frame("tool")).translation[2])


# ----- sources ------------------------------------------------------------------------------


def test_description_fields_come_from_the_text() -> None:
    path = SAMPLES / "floating_base.urdf"
    description = load_description(LoadOptions(str(path)))
    root = etree.parse(str(path)).getroot()
    assert description.sha256 == hashlib.sha256(path.read_bytes()).hexdigest()
    assert description.robot_name == root.get("name")
    assert [link.name for link in description.links] == [e.get("name") for e in root.iter("link")]
    assert [j.name for j in description.joints] == [e.get("name") for e in root.iter("joint")]
    assert description.root_link == "world"
    assert description.leaf_links == ("left_foot", "right_foot")
    assert description.path == path and description.base_dir == path.parent
    assert not description.from_xacro


def test_stdin_source(clean_env) -> None:
    data = (SAMPLES / "planar_2r.urdf").read_bytes()
    run = run_jacob(["inspect", "-", "--frame", "tip", "--json"], input=data)
    assert run.code == 0, run.stderr
    doc = run.json()
    assert doc["input"]["path"] == "<stdin>"
    assert doc["input"]["sha256"] == hashlib.sha256(data).hexdigest()
    assert doc["model"]["nv"] == 2
    assert run_jacob(["inspect", "--urdf", "-"], input=data).code == 0


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda tmp: tmp / "absent.urdf", "no such file"),
        (lambda tmp: tmp, "is a directory"),
    ],
    ids=["missing", "directory"],
)
def test_unreadable_inputs(tmp_path, make, message) -> None:
    target = make(tmp_path)
    with pytest.raises(InputError, match=message):
        load_description(LoadOptions(str(target)))
    run = run_jacob(["inspect", target])
    assert run.code == 2 and run.stderr == f"jacob: error: {target}: {message}" + (
        ", not a robot description\n" if message == "is a directory" else "\n"
    )


def test_size_limit(tmp_path) -> None:
    path = tmp_path / "big.urdf"
    path.write_bytes((SAMPLES / "planar_2r.urdf").read_bytes())
    with pytest.raises(ResourceLimitError, match="max_bytes"):
        load_description(LoadOptions(str(path), limits=InputLimits(max_bytes=100)))


def test_malformed_xml_names_file_and_line() -> None:
    path = SAMPLES / "broken" / "malformed.urdf"
    with pytest.raises(XmlSyntaxError) as caught:
        load_description(LoadOptions(str(path)))
    assert caught.value.line == 27
    run = run_jacob(["inspect", path])
    assert run.code == 2
    assert run.stderr.startswith(f"jacob: error: {path}:27: ")
    assert len(run.stderr.splitlines()) == 1


def test_structural_error_is_exit_2_with_rule(tmp_path) -> None:
    run = run_jacob(["inspect", SAMPLES / "broken" / "cycle.urdf"])
    assert run.code == 2
    assert "J106" in run.stderr or "J107" in run.stderr
    with pytest.raises(UrdfStructureError):
        load_description(LoadOptions(str(SAMPLES / "broken" / "duplicate_link.urdf")))


def test_inertia_only_errors_warn_and_still_load(tmp_path) -> None:
    text = (SAMPLES / "planar_2r.urdf").read_text()
    bad = text.replace('<mass value="2.0"/>', '<mass value="-2.0"/>')
    assert bad != text
    path = tmp_path / "negative_mass.urdf"
    path.write_text(bad)
    robot = load_robot(LoadOptions(str(path)))
    assert robot.nv == 2
    assert any("J121" in w and "kinematics are unaffected" in w for w in robot.warnings)
    run = run_jacob(["inspect", path, "--frame", "tip"])
    assert run.code == 0 and "jacob: warning:" in run.stderr and "J121" in run.stderr


# ----- xacro ------------------------------------------------------------------------------


def test_parse_xacro_args() -> None:
    assert parse_xacro_args(["a:=1", "b=2", "c:=x=y", "d:="]) == {
        "a": "1",
        "b": "2",
        "c": "x=y",
        "d": "",
    }
    for bad in ("novalue", ":=1", "=1"):
        with pytest.raises(UsageError):
            parse_xacro_args([bad])


def test_xacro_expands_to_the_committed_plain_urdf() -> None:
    from_xacro = load_robot(LoadOptions(str(XACRO)))
    plain = load_robot(LoadOptions(str(EXPANDED)))
    assert from_xacro.description.from_xacro and not plain.description.from_xacro
    assert (from_xacro.nq, from_xacro.nv) == (plain.nq, plain.nv) == (4, 4)
    assert from_xacro.frame_names() == plain.frame_names()
    assert from_xacro.velocity_labels() == plain.velocity_labels()
    for a, b in zip(from_xacro.joints, plain.joints, strict=True):
        assert a == b  # every JointInfo field: names, kinds, axes, limits, indices
    rng = np.random.default_rng(7)
    for _ in range(3):
        q = rng.uniform(-1, 1, 4)
        for name in ("tool", "wrist", "column"):
            fa, fb = from_xacro.frame(name), plain.frame(name)
            np.testing.assert_allclose(
                from_xacro.frame_placement(q, fa).homogeneous,
                plain.frame_placement(q, fb).homogeneous,
                atol=1e-12,
            )
            np.testing.assert_allclose(
                from_xacro.frame_jacobian(q, fa, Reference.WORLD),
                plain.frame_jacobian(q, fb, Reference.WORLD),
                atol=1e-12,
            )
    assert tool_height(plain) == pytest.approx(BASE_TO_TOOL + 0.35 + 0.30)


@pytest.mark.parametrize("spelling", ["upper_len:=0.5", "upper_len=0.5"])
def test_xacro_args_change_the_model(spelling) -> None:
    robot = load_robot(LoadOptions(str(XACRO), xacro_args=parse_xacro_args([spelling])))
    assert tool_height(robot) == pytest.approx(BASE_TO_TOOL + 0.5 + 0.30)
    assert robot.description.xacro_args == {"upper_len": "0.5"}


def test_xacro_prefix_arg_and_cli_json(tmp_path) -> None:
    run = run_jacob(
        ["inspect", XACRO, "--xacro-arg", "prefix:=left_", "--frame", "left_tool", "--json"]
    )
    assert run.code == 0, run.stderr
    doc = run.json()
    assert doc["input"]["xacro"] is True
    assert doc["input"]["xacro_args"] == {"prefix": "left_"}
    assert doc["input"]["sha256"] == hashlib.sha256(XACRO.read_bytes()).hexdigest()
    assert all(label.startswith("left_") for label in doc["model"]["velocity_labels"])


def test_xacro_forced_for_other_extensions_and_refused_on_stdin(tmp_path) -> None:
    copy = tmp_path / "jacob_sample_arm" / "urdf" / "arm.xml"
    shutil.copytree(XACRO_PKG, tmp_path / "jacob_sample_arm")
    shutil.copy(XACRO, copy)
    assert load_robot(LoadOptions(str(copy), xacro=True)).nv == 4
    run = run_jacob(["inspect", "-", "--xacro"], input=XACRO.read_bytes())
    assert run.code == 2 and "xacro cannot be read from standard input" in run.stderr


def test_untrusted_refuses_xacro(monkeypatch) -> None:
    with pytest.raises(RefusedInputError):
        load_description(LoadOptions(str(XACRO), untrusted=True))
    monkeypatch.setenv("JACOB_UNTRUSTED", "1")
    run = run_jacob(["inspect", XACRO])
    assert run.code == 2 and "jacob: error:" in run.stderr


# ----- packages without ROS ------------------------------------------------------------------


@pytest.fixture
def detached_xacro(tmp_path, clean_env) -> Path:
    """The xacro outside its package: $(find jacob_sample_arm) needs a search path."""
    target = tmp_path / "elsewhere"
    target.mkdir()
    for name in ("arm.urdf.xacro", "macros.xacro"):
        shutil.copy(XACRO_PKG / "urdf" / name, target / name)
    return target / "arm.urdf.xacro"


def test_unresolvable_package_lists_where_it_looked(detached_xacro) -> None:
    with pytest.raises(PackageNotFoundError) as caught:
        load_description(LoadOptions(str(detached_xacro)))
    assert caught.value.package == "jacob_sample_arm"
    run = run_jacob(["inspect", detached_xacro])
    assert run.code == 2
    (line,) = run.stderr.splitlines()
    assert "package 'jacob_sample_arm' not found; looked in:" in line
    assert str(detached_xacro.parent) in line
    assert "--package jacob_sample_arm=DIR" in line


def test_package_option(detached_xacro) -> None:
    options = LoadOptions(str(detached_xacro), packages=(f"jacob_sample_arm={XACRO_PKG}",))
    assert load_robot(options).nv == 4
    run = run_jacob(["inspect", detached_xacro, "--package", f"jacob_sample_arm={XACRO_PKG}"])
    assert run.code == 0, run.stderr


def test_package_path_option(detached_xacro) -> None:
    run = run_jacob(["inspect", detached_xacro, "--package-path", SAMPLES])
    assert run.code == 0, run.stderr


def test_ros_package_path(detached_xacro, monkeypatch) -> None:
    monkeypatch.setenv("ROS_PACKAGE_PATH", str(SAMPLES))
    assert run_jacob(["inspect", detached_xacro]).code == 0


def test_ament_prefix_path(detached_xacro, tmp_path, monkeypatch) -> None:
    prefix = tmp_path / "install"
    shutil.copytree(XACRO_PKG, prefix / "share" / "jacob_sample_arm")
    monkeypatch.setenv("AMENT_PREFIX_PATH", str(prefix))
    run = run_jacob(["inspect", detached_xacro, "--json"])
    assert run.code == 0, run.stderr
    assert run.json()["model"]["nv"] == 4


def test_walk_up_finds_the_package(tmp_path, clean_env) -> None:
    copy = tmp_path / "ws" / "src" / "arm_pkg"  # directory name differs from the package name
    shutil.copytree(XACRO_PKG, copy)
    assert load_robot(LoadOptions(str(copy / "urdf" / "arm.urdf.xacro"))).nv == 4


# ----- root joints and mimic joints ----------------------------------------------------------


@pytest.mark.parametrize(
    ("root", "nq", "nv", "first"),
    [("fixed", 2, 2, "revolute"), ("free-flyer", 9, 8, "free-flyer"), ("planar", 6, 5, "planar")],
)
def test_root_joints(root, nq, nv, first) -> None:
    robot = load_robot(LoadOptions(str(SAMPLES / "planar_2r.urdf"), root_joint=root))
    assert (robot.nq, robot.nv, robot.joints[0].kind) == (nq, nv, first)
    run = run_jacob(["inspect", SAMPLES / "planar_2r.urdf", "--root-joint", root, "--json"])
    model = run.json()["model"]
    assert (model["nq"], model["nv"], model["root_joint"]) == (nq, nv, root)
    assert model["floating_base"] is (root != "fixed")


def test_unknown_root_joint_is_a_usage_error() -> None:
    run = run_jacob(["inspect", SAMPLES / "planar_2r.urdf", "--root-joint", "ball"])
    assert run.code == 2 and "'--root-joint': expected fixed, free-flyer or planar, got 'ball'" in (
        run.stderr
    )


def test_urdf_floating_joint_is_honoured() -> None:
    robot = load_robot(LoadOptions(str(SAMPLES / "floating_base.urdf")))
    assert (robot.nq, robot.nv) == (11, 10)
    assert robot.joints[0].kind == "free-flyer" and robot.joints[0].urdf_type == "floating"
    run = run_jacob(["inspect", SAMPLES / "floating_base.urdf", "--json"])
    assert run.json()["model"]["floating_base"] is True


@pytest.mark.parametrize(("mimic", "dims"), [(True, (3, 3)), (False, (4, 4))])
def test_mimic_treatment_in_the_summary(mimic, dims) -> None:
    args = ["inspect", SAMPLES / "gripper_mimic.urdf", "--json"] + ([] if mimic else ["--no-mimic"])
    model = run_jacob(args).json()["model"]
    assert (model["nq"], model["nv"]) == dims
    assert model["mimic_requested"] is mimic and model["mimic_applied"] is mimic
    (entry,) = model["mimic_joints"]
    assert entry["joint"] == "right_finger_joint" and entry["target"] == "left_finger_joint"
    assert entry["honoured"] is mimic


def test_unhonourable_mimics_alone_become_independent_with_a_warning() -> None:
    """Alex's 8 finger mimics name joints the file lacks: those 8, and only they, are free."""
    path = erd("alex_description/urdf/alex_psyonic_hands.urdf")
    description = load_description(LoadOptions(str(path)), raise_on_error=False)
    text = description.urdf_text
    moving = [j for j in description.joints if j.type in ("revolute", "continuous", "prismatic")]
    broken = [j.name for j in moving if j.mimic is not None]
    assert len(broken) == 8
    built = build_model(
        text, root_joint="fixed", mimic=True, file="alex", joints=description.joints
    )
    assert not built.mimic_applied and built.model.nv == len(moving)
    assert [d.joint for d in built.mimics if not d.honoured] == broken
    (warning,) = built.warnings
    assert warning.startswith(f"mimic joint '{broken[0]}' cannot be honoured (it mimics '")
    assert "which is not a joint of this file) (and 7 more; J132 names each)" in warning
    assert warning.endswith("they are independent joints")
    no_mimic = build_model(
        text, root_joint="fixed", mimic=False, file="alex", joints=description.joints
    )
    assert no_mimic.warnings == () and no_mimic.model.nv == len(moving)
    assert {d.reason for d in no_mimic.mimics} == {"--no-mimic was given"}


def test_invalid_mimic_target_falls_back_to_independent_joints_for_inspect() -> None:
    """The validator's J116 is not fatal for inspect: jacob warns and loads independent joints."""
    path = erd("alex_description/urdf/alex_psyonic_hands.urdf")
    root = etree.fromstring(path.read_bytes())
    moving = [
        j for j in root.findall("joint") if j.get("type") in ("revolute", "continuous", "prismatic")
    ]
    run = run_jacob(["inspect", path, "--json"])
    assert run.code == 0, run.stderr
    (line,) = run.stderr.splitlines()
    assert line.startswith(f"jacob: warning: {path}: mimic joint 'Left_index_q2' cannot be")
    assert "(and 7 more; J132 names each): they are independent joints" in line
    model = json.loads(run.stdout)["model"]
    assert model["mimic_applied"] is False and model["nv"] == len(moving)
    assert all(not entry["honoured"] for entry in model["mimic_joints"])
    assert (
        model["mimic_joints"][0]["reason"]
        == "it mimics 'index_q1', which is not a joint of this file"
    )


def test_pinocchio_diagnostics_do_not_leak_to_stderr(capfd) -> None:
    description = load_description(
        LoadOptions(str(erd("alex_description/urdf/alex_psyonic_hands.urdf"))), raise_on_error=False
    )
    build_model(
        description.urdf_text,
        root_joint="fixed",
        mimic=True,
        file="alex",
        joints=description.joints,
    )
    captured = capfd.readouterr()
    assert captured.err == "" and captured.out == ""


def test_mimic_treatment_in_the_table(clean_env) -> None:
    honoured = run_jacob(["inspect", SAMPLES / "gripper_mimic.urdf"]).stdout
    assert "right_finger_joint = 1 * left_finger_joint + 0 (honoured)" in honoured
    assert "mimic of left_finger_joint" in honoured
    independent = run_jacob(["inspect", SAMPLES / "gripper_mimic.urdf", "--no-mimic"]).stdout
    assert "(treated as independent joints)" in independent


@pytest.mark.parametrize("memfd", [True, False], ids=["memfd", "temporary-file"])
def test_parser_output_on_descriptor_2_is_captured_and_the_descriptor_restored(
    memfd: bool, monkeypatch: pytest.MonkeyPatch
) -> None:
    import os

    from jacobcli.loading.pinocchio_build import captured_stderr_fd

    if not memfd:
        monkeypatch.delattr(os, "memfd_create", raising=False)
    before = os.fstat(2)
    with captured_stderr_fd() as lines:
        os.write(2, b"Error: joint 'j1' has no parent\n\n  second line  \n")
    assert lines == ["Error: joint 'j1' has no parent", "second line"]
    after = os.fstat(2)
    assert (after.st_dev, after.st_ino) == (before.st_dev, before.st_ino)


def test_a_urdf_joint_named_root_joint_keeps_its_name_beside_a_floating_base(tmp_path) -> None:
    """Pinocchio names the free-flyer 'root_joint' too: jacob's becomes 'jacob_root_joint'."""
    path = tmp_path / "named.urdf"
    path.write_text(
        '<robot name="r"><link name="a"/><link name="b"/>'
        '<joint name="root_joint" type="revolute"><parent link="a"/><child link="b"/>'
        '<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
        "</robot>"
    )
    robot = load_robot(LoadOptions(str(path), root_joint="free-flyer"))
    assert [(j.name, j.kind) for j in robot.joints] == [
        ("jacob_root_joint", "free-flyer"),
        ("root_joint", "revolute"),
    ]
    assert any("is named 'jacob_root_joint'" in w for w in robot.warnings)
    run = run_jacob(["inspect", path, "--root-joint", "free-flyer", "--joint", "root_joint=0.5"])
    assert run.code == 0, run.stderr
    fixed = load_robot(LoadOptions(str(path)))
    assert [j.name for j in fixed.joints] == ["root_joint"] and not fixed.warnings
