"""The loading cases of ``../shared/realworld/README.md``, with the outcomes that README names.

Source lines of xacro findings (UR5e ROS 1), the xacro argument a UR ROS 2 file needs, the
checkout winning over an installed copy (built in ``tmp_path`` from the UR description), a
``.urdf`` holding xacro (TurtleBot3), environment variables read by xacro (Husky: 15 links, 17
with ``HUSKY_LMS1XX_ENABLED=1`` passed through) and paths relative to the working directory.
"""

from __future__ import annotations

import os
import re
import shutil
from pathlib import Path

import pytest
from conftest import JacobRun, realworld, run_jacob
from lxml import etree

UR5E = "universal_robot/ur_description/urdf/ur5e.xacro"
UR_ROS2 = "Universal_Robots_ROS2_Description/urdf/ur.urdf.xacro"
BURGER = "turtlebot3/turtlebot3_description/urdf/turtlebot3_burger.urdf"
HUSKY = "husky/husky_description/urdf/husky.urdf.xacro"
HUSKY_PACKAGES = (
    "husky",
    "fath_pivot_mount_description",
    "LMS1xx",
    "flir_camera_driver",
    "velodyne_simulator",
    "realsense-ros",
)


@pytest.fixture(autouse=True)
def xacro_hang_guard(clean_env: pytest.MonkeyPatch) -> None:
    """A clean environment, and a generous xacro time limit (a hang guard on a loaded machine)."""
    clean_env.setenv("JACOB_XACRO_TIMEOUT", "60")


@pytest.fixture
def in_corpus(clean_env: pytest.MonkeyPatch) -> Path:
    """Run from the corpus directory, so relative paths are the README's."""
    root = realworld()
    clean_env.chdir(root)
    return root


def check_json(*args: str | Path) -> tuple[JacobRun, dict]:
    run = run_jacob(["check", *args, "--format", "json", "--seed", "1", "--samples", "2"])
    assert run.code in (0, 1), run.stderr
    (result,) = run.json()["result"]["files"]
    return run, result


def assert_real_lines(findings: list[dict], root: Path) -> None:
    """Every finding's line is a line of the file that holds the element, quoting it."""
    for finding in findings:
        location = finding["location"]
        assert not os.path.isabs(location["file"]), location
        if location["line"] is None:
            continue
        lines = (root / location["file"]).read_text(encoding="utf-8").splitlines()
        assert 1 <= location["line"] <= len(lines), finding
        text = lines[location["line"] - 1]
        element = location.get("element")
        if element:
            assert f"<{element}" in text, (finding, text)


def test_ur5e_ros1_findings_point_at_real_lines_of_the_files_that_hold_them(
    in_corpus: Path,
) -> None:
    run, result = check_json(UR5E)
    assert run.code == 0
    findings = result["findings"]
    assert findings, "J130 (no meshes in the corpus) is expected"
    assert_real_lines(findings, in_corpus)
    meshes = [f for f in findings if f["id"] == "J130"]
    assert {f["location"]["file"] for f in meshes} == {
        "universal_robot/ur_description/urdf/inc/ur_macro.xacro"
    }
    macro = (in_corpus / meshes[0]["location"]["file"]).read_text().splitlines()
    for finding in meshes:  # the line defines the mesh of that link, inside the macro body
        assert "<mesh filename=" in macro[finding["location"]["line"] - 1]
    top_lines = len((in_corpus / UR5E).read_text().splitlines())
    assert top_lines == 22
    assert all(
        f["location"]["line"] is None or f["location"]["line"] <= top_lines
        for f in findings
        if f["location"]["file"] == UR5E
    )


def test_abb_findings_in_included_macros_point_at_real_lines(in_corpus: Path) -> None:
    _run, result = check_json(
        "abb/abb_irb2400_support/urdf/irb2400_12_155.xacro", "--package-path", "abb"
    )
    # J301 on the parallelogram lever is the rank rules' business (issue 11, section 2)
    files = {f["location"]["file"] for f in result["findings"]}
    assert "abb/abb_irb2400_support/urdf/irb2400_12_155_macro.xacro" in files
    assert_real_lines(result["findings"], in_corpus)


def test_ur_ros2_needs_the_name_argument_and_says_so(in_corpus: Path) -> None:
    run, result = check_json(UR_ROS2, "--xacro-arg", "ur_type:=ur5e")
    assert run.code == 1
    (finding,) = result["findings"]
    assert finding["id"] == "J002"
    assert "--xacro-arg name:=" in finding["message"]
    run, result = check_json(UR_ROS2, "--xacro-arg", "ur_type:=ur5e", "--xacro-arg", "name:=ur")
    assert [f for f in result["findings"] if f["severity"] == "error"] == []
    assert run.code == 0
    assert_real_lines(result["findings"], in_corpus)


def zeroed_checkout(tmp_path: Path) -> tuple[Path, Path]:
    """A checkout of ur_description with every <axis> zeroed, and an unmodified installed copy."""
    source = realworld("universal_robot/ur_description")
    installed = tmp_path / "opt" / "ros" / "noetic" / "share" / "ur_description"
    shutil.copytree(source, installed)
    checkout = tmp_path / "ws" / "src" / "ur_description"
    shutil.copytree(source, checkout)
    zeroed = 0
    for path in checkout.rglob("*.xacro"):
        text = path.read_text(encoding="utf-8")
        new, count = re.subn(r'<axis\s+xyz="[^"]*"', '<axis xyz="0 0 0"', text)
        zeroed += count
        path.write_text(new, encoding="utf-8")
    assert zeroed >= 6
    return checkout, installed


@pytest.mark.parametrize("variable", ["AMENT_PREFIX_PATH", "ROS_PACKAGE_PATH"])
def test_the_checkout_wins_over_an_installed_copy(
    tmp_path: Path, clean_env: pytest.MonkeyPatch, variable: str
) -> None:
    checkout, installed = zeroed_checkout(tmp_path)
    prefix = installed.parents[1] if variable == "AMENT_PREFIX_PATH" else installed.parent
    clean_env.setenv(variable, str(prefix))
    clean_env.chdir(tmp_path)
    run, result = check_json(checkout / "urdf" / "ur5e.xacro")
    assert run.code == 1
    zero = [f for f in result["findings"] if f["id"] == "J111"]
    assert len(zero) == 6, result["findings"]
    macro = "ws/src/ur_description/urdf/inc/ur_macro.xacro"
    assert {f["location"]["file"] for f in zero} == {macro}
    (twice,) = [f for f in result["findings"] if f["id"] == "J128"]
    assert twice["severity"] == "warning"
    message = twice["message"]
    assert "ws/src/ur_description (the input's package)" in message
    assert f"{installed.relative_to(tmp_path)} (environment)" in message
    assert message.endswith("using ws/src/ur_description")


def test_sibling_packages_of_a_swept_directory_resolve_without_package_path(
    tmp_path: Path, clean_env: pytest.MonkeyPatch
) -> None:
    """A repository of two packages: the robot in one includes the other's macro."""
    repo = tmp_path / "repo"
    shutil.copytree(realworld("universal_robot/ur_description"), repo / "arms" / "ur_description")
    robot = repo / "robots" / "cell_description"
    (robot / "urdf").mkdir(parents=True)
    (robot / "package.xml").write_text(
        "<package format='3'><name>cell_description</name></package>"
    )
    (robot / "urdf" / "cell.urdf.xacro").write_text(
        '<robot name="cell" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <xacro:include filename="$(find ur_description)/urdf/inc/ur5e_macro.xacro"/>\n'
        '  <xacro:ur5e_robot prefix=""/>\n'
        "</robot>\n"
    )
    clean_env.chdir(tmp_path)
    lone = run_jacob(["check", robot / "urdf" / "cell.urdf.xacro", "--format", "concise"])
    assert lone.code == 1 and "J003" in lone.stdout and "'ur_description'" in lone.stdout
    swept = run_jacob(["check", "repo", "--format", "json", "--samples", "2"])
    files = {r["path"]: r for r in swept.json()["result"]["files"]}
    cell = files["repo/robots/cell_description/urdf/cell.urdf.xacro"]
    assert [f for f in cell["findings"] if f["severity"] == "error"] == []


def test_unresolved_packages_of_a_file_are_named_in_one_error(
    tmp_path: Path, clean_env: pytest.MonkeyPatch
) -> None:
    robot = tmp_path / "r.urdf.xacro"
    robot.write_text(
        '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <xacro:property name="mesh" value="$(find ghost_meshes)/arm.stl"/>\n'
        '  <xacro:include filename="$(find ghost_macros)/arm.xacro"/>\n'
        '  <link name="base"/>\n'
        "</robot>\n"
    )
    _run, result = check_json(robot)
    (finding,) = result["findings"]
    assert finding["id"] == "J003"
    message = finding["message"]
    assert message.startswith("packages ") and " not found; " in message
    for name in ("ghost_meshes", "ghost_macros"):
        assert f"'{name}'" in message and f"--package {name}=DIR" in message


def test_a_urdf_holding_xacro_is_expanded_and_refused_when_untrusted(in_corpus: Path) -> None:
    _run, result = check_json(BURGER)
    assert [f for f in result["findings"] if f["severity"] == "error"] == []
    assert all("${" not in (f["location"].get("name") or "") for f in result["findings"])
    expanded = run_jacob(["expand", BURGER])
    assert expanded.code == 0
    names = etree.fromstring(expanded.stdout.encode()).xpath("/robot/link/@name")
    assert "base_footprint" in names and not any("${" in name for name in names)
    refused = run_jacob(["check", BURGER, "--untrusted", "--format", "concise"])
    assert refused.code == 1
    assert "J006" in refused.stdout and "holds xacro" in refused.stdout


def husky(*extra: str) -> list[str]:
    paths = [arg for name in HUSKY_PACKAGES for arg in ("--package-path", name)]
    return [HUSKY, *paths, *extra]


def husky_links(*extra: str) -> tuple[int, str]:
    run = run_jacob(["expand", *husky(*extra)])
    assert run.code == 0, run.stderr
    return len(etree.fromstring(run.stdout.encode()).findall("link")), run.stderr


def test_husky_reads_its_environment_and_is_told_how_to_set_it(in_corpus: Path) -> None:
    links, stderr = husky_links()
    assert links == 15
    assert "HUSKY_LMS1XX_ENABLED (not passed: default '0' used)" in stderr
    assert "--xacro-env NAME" in stderr and "--xacro-arg" in stderr
    _run, result = check_json(*husky())
    (note,) = [f for f in result["findings"] if f["id"] == "J129"]
    assert note["severity"] == "info" and "HUSKY_LMS1XX_ENABLED" in note["message"]
    os.environ["HUSKY_LMS1XX_ENABLED"] = "1"  # clean_env restores the environment
    try:
        assert husky_links()[0] == 15  # not passed through: still scrubbed
        links, stderr = husky_links("--xacro-env", "HUSKY_LMS1XX_ENABLED")
    finally:
        del os.environ["HUSKY_LMS1XX_ENABLED"]
    assert links == 17
    assert "HUSKY_LMS1XX_ENABLED (passed with --xacro-env)" in stderr


def test_husky_findings_in_included_files_carry_relative_paths(in_corpus: Path) -> None:
    _run, result = check_json(*husky())
    files = {f["location"]["file"] for f in result["findings"]}
    assert any(file != HUSKY for file in files), files  # findings inside included files
    assert_real_lines(result["findings"], in_corpus)
    github = run_jacob(["check", *husky(), "--format", "github", "--samples", "2"])
    for line in github.stdout.splitlines():
        match = re.search(r"file=([^,:]+)", line)
        if match:
            assert not match.group(1).startswith("/"), line
            assert (in_corpus / match.group(1)).is_file(), line
