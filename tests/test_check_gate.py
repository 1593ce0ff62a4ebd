"""The gate never passes silently: file classification, rules not run, J010, selectors, stdin.

Every test runs ``jacob check`` (in process, ``--format json`` unless the text is the point) on
small files written here and asserts what ran, on which frames, and the exit code.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from conftest import hang_guard

from jacobcli.checks.classify import (
    FileKind,
    classify_load_error,
    classify_source,
    undefined_symbol,
)
from jacobcli.errors import NotARobotError, XacroError

XACRO_NS = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'
INERTIAL = (
    '<inertial><mass value="{mass}"/>'
    '<inertia ixx="{ixx}" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>'
)
LIMIT = '<limit lower="-2" upper="2" effort="100" velocity="1"/>'


def arm(tool_ixx: str = "0.01", *, name: str = "arm", tool_limit: str = LIMIT) -> str:
    """A planar 2R arm, base -> upper -> tool; ``tool_ixx`` < 0 makes J122 fire on ``tool``."""
    return f"""<robot name="{name}">
  <link name="base"/>
  <link name="upper">{INERTIAL.format(mass=1, ixx=0.01)}</link>
  <link name="tool">{INERTIAL.format(mass=0.001, ixx=tool_ixx)}</link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <axis xyz="0 0 1"/>{LIMIT}</joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="tool"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>{tool_limit}</joint>
</robot>
"""


MACRO_LIBRARY = f"""<robot {XACRO_NS}>
  <xacro:macro name="segment" params="name parent">
    <link name="${{name}}"/>
    <joint name="${{name}}_joint" type="revolute"><parent link="${{parent}}"/>
      <child link="${{name}}"/><axis xyz="0 0 1"/>{LIMIT}</joint>
  </xacro:macro>
</robot>
"""
INCLUDING_LIBRARY = f"""<robot {XACRO_NS}>
  <xacro:include filename="segment.xacro"/>
  <xacro:property name="length" value="0.5"/>
</robot>
"""
TOP_LEVEL = f"""<robot name="arm" {XACRO_NS}>
  <xacro:include filename="build.xacro"/>
</robot>
"""
BUILDS_THE_ROBOT = f"""<robot {XACRO_NS}>
  <xacro:include filename="segment.xacro"/>
  <link name="base"/>
  <xacro:segment name="upper" parent="base"/>
  <xacro:segment name="tool" parent="upper"/>
</robot>
"""
FRAGMENT = f"""<robot {XACRO_NS}>
  <xacro:sensor name="camera" parent="base" roll="${{10 * deg_to_rad}}"/>
</robot>
"""
TYPO_ROBOT = f"""<robot name="arm" {XACRO_NS}>
  <link name="${{undefined_prefix}}base"/>
</robot>
"""
SRDF = """<robot name="arm">
  <group name="manipulator"><chain base_link="base" tip_link="tool"/></group>
  <disable_collisions link1="base" link2="upper" reason="Adjacent"/>
</robot>
"""


def write(directory: Path, name: str, text: str) -> Path:
    path = directory / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def check_json(jacob, *args: object) -> tuple[int, dict]:
    run = jacob(["check", *map(str, args), "--format", "json", "--no-config", "--samples", "2"])
    assert run.stdout, run.stderr
    return run.code, run.json()["result"]


def ran(file: dict) -> set[str]:
    return {rule["id"] for rule in file["rules"] if rule["status"] == "ran"}


def test_undefined_symbol_is_read_from_xacros_messages() -> None:
    assert undefined_symbol("xacro: unknown macro name: xacro:sensor") == "sensor"
    assert undefined_symbol("name 'deg_to_rad' is not defined when evaluating") == "deg_to_rad"
    assert undefined_symbol("Undefined substitution argument name") is None  # an arg to pass
    assert undefined_symbol("Undefined parameters [parent] (in macro m)") is None  # a bad call


def test_classification_from_the_source_and_from_the_error(tmp_path: Path) -> None:
    library = write(tmp_path, "segment.xacro", MACRO_LIBRARY)
    assert classify_source(library).kind is FileKind.MACRO_LIBRARY
    # an include could bring links: only the expansion can tell
    assert classify_source(write(tmp_path, "lib2.xacro", INCLUDING_LIBRARY)) is None
    assert classify_source(write(tmp_path, "top.urdf.xacro", TOP_LEVEL)) is None
    assert classify_source(write(tmp_path, "moveit.srdf", SRDF)).kind is FileKind.SRDF
    assert classify_source(write(tmp_path, "moveit.xml.xacro", SRDF)).kind is FileKind.SRDF
    assert classify_source(write(tmp_path, "a.SRDF.xacro", "<robot/>")).kind is FileKind.SRDF
    fragment = write(tmp_path, "fragment.xacro", FRAGMENT)
    found = classify_load_error(XacroError("xacro: unknown macro name: xacro:sensor"), fragment)
    assert found is not None and found.kind is FileKind.FRAGMENT and "'sensor'" in found.reason
    typo = write(tmp_path, "typo.urdf.xacro", TYPO_ROBOT)
    message = "xacro: name 'undefined_prefix' is not defined when evaluating expression"
    assert classify_load_error(XacroError(message), typo) is None  # a robot's own mistake
    assert classify_load_error(NotARobotError("no link"), library).kind is FileKind.MACRO_LIBRARY
    # an argument: a fragment when the file declares none, a top level's J002 when it does
    undeclared = XacroError("xacro: Undefined substitution argument robot_name")
    gripper = write(
        tmp_path, "gripper.xacro", TYPO_ROBOT.replace("${undefined_prefix}", "$(arg robot_name)/")
    )
    assert classify_load_error(undeclared, gripper).kind is FileKind.FRAGMENT
    top = write(
        tmp_path,
        "top_args.xacro",
        TYPO_ROBOT.replace("<link", '<xacro:arg name="x" default="1"/><link'),
    )
    assert classify_load_error(undeclared, top) is None
    placeholder = write(tmp_path, "empty.urdf", "<robot>\n  <!-- extras go here -->\n</robot>\n")
    assert classify_source(placeholder).kind is FileKind.FRAGMENT
    assert classify_source(write(tmp_path, "named.urdf", '<robot name="r"/>')) is None  # J108


def test_a_top_level_that_only_includes_is_a_robot(jacob, tmp_path: Path) -> None:
    write(tmp_path, "segment.xacro", MACRO_LIBRARY)
    write(tmp_path, "build.xacro", BUILDS_THE_ROBOT)
    top = write(tmp_path, "top.urdf.xacro", TOP_LEVEL)
    code, result = check_json(jacob, top, "--select", "J2")
    (file,) = result["files"]
    assert code == 0 and file["kind"] == "robot" and file["frames"] == ["tool"]
    assert {"J201", "J203", "J204"} <= ran(file)
    assert result["summary"]["complete"] is True


def test_a_sweep_checks_robots_and_counts_what_it_skips(jacob, tmp_path: Path) -> None:
    write(tmp_path, "segment.xacro", MACRO_LIBRARY)
    write(tmp_path, "lib2.xacro", INCLUDING_LIBRARY)  # needs expanding to know
    write(tmp_path, "build.xacro", BUILDS_THE_ROBOT)
    write(tmp_path, "top.urdf.xacro", TOP_LEVEL)
    write(tmp_path, "fragment.xacro", FRAGMENT)
    write(tmp_path, "arm.srdf.xacro", SRDF)
    code, result = check_json(jacob, tmp_path, "--select", "J1,J2", "--ignore", "J133")
    checked = sorted(Path(f["path"]).name for f in result["files"])
    assert checked == ["top.urdf.xacro"], result["files"]
    assert code == 0 and result["summary"]["errors"] == 0
    skipped = {Path(s["path"]).name: s["kind"] for s in result["skipped"]}
    assert skipped == {
        "segment.xacro": "macro-library",
        "lib2.xacro": "macro-library",
        "build.xacro": "fragment",  # it builds links, but its <robot> has no name
        "fragment.xacro": "fragment",
        "arm.srdf.xacro": "srdf",
    }
    assert result["summary"]["skipped"] == {"macro-library": 2, "fragment": 2, "srdf": 1}
    concise = jacob(["check", str(tmp_path), "--no-config", "--select", "J1", "--ignore", "J133"])
    assert "All checks passed (1 file checked; 5 skipped: 2 include fragments, 2 macro " in (
        concise.stdout
    )


@pytest.mark.parametrize(
    ("name", "text", "kind", "words"),
    [
        ("segment.xacro", MACRO_LIBRARY, "macro-library", "expands to no <link>"),
        ("fragment.xacro", FRAGMENT, "fragment", "uses 'sensor'"),
        ("build.xacro", BUILDS_THE_ROBOT, "fragment", "<robot> has no name"),
        ("arm.srdf.xacro", SRDF, "srdf", "an SRDF"),
    ],
)
def test_a_named_file_that_is_not_a_robot_is_j004_and_never_green(
    jacob, tmp_path: Path, name: str, text: str, kind: str, words: str
) -> None:
    write(tmp_path, "segment.xacro", MACRO_LIBRARY)
    path = write(tmp_path, name, text)
    code, result = check_json(jacob, path)
    (file,) = result["files"]
    (finding,) = file["findings"]
    assert code == 1 and (finding["id"], finding["severity"]) == ("J004", "error")
    assert finding["data"]["kind"] == kind == file["kind"] and words in finding["message"]
    assert result["summary"]["robots"] == 0 and result["summary"]["complete"] is False
    assert {group["reason"] for group in result["not_run"]} == {
        f"not a robot ({FileKind(kind).noun})"
    }
    # downgraded (as the pre-commit hook does), it is visible and the run is not "passed"
    info = jacob(["check", str(path), "--no-config", "--severity", "J004=info"])
    assert info.code == 0 and "J004 [info]" in info.stdout
    assert "All checks passed" not in info.stdout and "1 not a robot" in info.stdout


def test_a_typo_in_a_robot_stays_a_xacro_error(jacob, tmp_path: Path) -> None:
    code, result = check_json(jacob, write(tmp_path, "typo.urdf.xacro", TYPO_ROBOT))
    assert code == 1 and [f["id"] for f in result["files"][0]["findings"]] == ["J002"]


@pytest.mark.parametrize(
    "extra",
    [(), ("--ignore", "J122"), ("--severity", "J122=warning"), ("--select", "J2,J3")],
    ids=["default", "ignored", "downgraded", "selected"],
)
def test_inertia_errors_never_block_the_jacobian_rules(
    jacob, tmp_path: Path, extra: tuple[str, ...]
) -> None:
    """TIAGo's 1 mg antenna with an indefinite inertia must not skip the Jacobian rules."""
    path = write(tmp_path, "arm.urdf", arm(tool_ixx="-0.001"))
    code, result = check_json(jacob, path, *extra)
    (file,) = result["files"]
    assert file["frames"] == ["tool"]
    assert {"J201", "J203", "J204", "J205", "J301", "J302"} <= ran(file)
    assert result["not_run"] == [] and result["summary"]["complete"] is True
    j122 = [(f["severity"], f["location"]["name"]) for f in file["findings"] if f["id"] == "J122"]
    expected = {
        (): [("error", "tool")],
        ("--ignore", "J122"): [],
        ("--severity", "J122=warning"): [("warning", "tool")],
        ("--select", "J2,J3"): [],
    }[extra]
    assert j122 == expected and code == (1 if not extra else 0)


def test_an_ignored_structural_error_lets_the_model_build(jacob, tmp_path: Path) -> None:
    """J114 inverted limits leave a buildable model: ignoring it runs the kinematic rules."""
    inverted = '<limit lower="2" upper="-2" effort="100" velocity="1"/>'
    path = write(tmp_path, "arm.urdf", arm(tool_limit=inverted))
    code, result = check_json(jacob, path)
    (file,) = result["files"]
    assert code == 1 and "J114" in {f["id"] for f in file["findings"]}
    assert {g["reason"] for g in result["not_run"]} == {
        "the description has structural errors: J114 (first: line 8)"
    }
    code, result = check_json(jacob, path, "--ignore", "J114")
    (file,) = result["files"]
    assert file["frames"] == ["tool"] and "J201" in ran(file) and result["not_run"] == []


@pytest.mark.parametrize(
    ("extra", "cause"),
    [
        (("--ignore", "J104,J107"), "the description has structural errors: J104, J107"),
        (("--severity", "J1=warning"), "the description has structural errors: J104, J107"),
    ],
)
def test_a_model_that_cannot_be_built_is_j010_when_its_error_is_silenced(
    jacob, tmp_path: Path, extra: tuple[str, ...], cause: str
) -> None:
    text = arm().replace('<child link="tool"/>', '<child link="hand"/>')
    code, result = check_json(jacob, write(tmp_path, "arm.urdf", text), *extra)
    (file,) = result["files"]
    (j010,) = [f for f in file["findings"] if f["id"] == "J010"]
    assert code == 1 and j010["severity"] == "error" and j010["data"]["reason"].startswith(cause)
    assert "J201" in j010["data"]["rules"] and file["frames"] == []
    assert (
        jacob(["check", str(tmp_path / "arm.urdf"), "--no-config", *extra]).stdout.count(
            "rules not run"
        )
        == 1
    )


def test_a_silenced_load_error_is_j010_naming_it(jacob, tmp_path: Path) -> None:
    path = write(tmp_path, "typo.urdf.xacro", TYPO_ROBOT)
    for extra in (("--ignore", "J002"), ("--severity", "J002=warning")):
        code, result = check_json(jacob, path, *extra)
        ids = [f["id"] for f in result["files"][0]["findings"]]
        assert code == 1 and "J010" in ids and "J009" not in ids, ids
        (j010,) = [f for f in result["files"][0]["findings"] if f["id"] == "J010"]
        assert "undefined_prefix" in j010["message"]
    code, result = check_json(jacob, path, "--ignore", "J002,J010")
    assert code == 0 and result["summary"]["complete"] is False  # asked for, still not "passed"


def test_a_robot_no_joint_moves_reports_why_its_frame_rules_did_not_run(
    jacob, tmp_path: Path
) -> None:
    fixed = (
        '<robot name="fixture"><link name="base"/><link name="plate"/><joint name="j" '
        'type="fixed"><parent link="base"/><child link="plate"/></joint></robot>'
    )
    run = jacob(["check", str(write(tmp_path, "fixture.urdf", fixed)), "--no-config"])
    assert run.code == 0 and "All checks passed" not in run.stdout
    assert "no frame to check: no joint moves any leaf link" in run.stdout
    _, result = check_json(jacob, tmp_path / "fixture.urdf")
    (group,) = result["not_run"]
    assert "J201" in group["rules"] and not [r for r in group["rules"] if r.startswith("J1")]
    assert not any(f["id"] == "J010" for f in result["files"][0]["findings"])


@pytest.mark.parametrize(
    ("args", "entry"),
    [
        (["--select", "J9"], "--select: no rule id starts with 'J9'"),
        (["--ignore", "J2,J77"], "--ignore: no rule id starts with 'J77'"),
        (["--select", "J999"], "--select: unknown rule id 'J999'"),
        (["--severity", "J55=warning"], "--severity: no rule id starts with 'J55'"),
        (["--ignore", "jacobian-fd"], "--ignore: unknown rule 'jacobian-fd'"),
    ],
)
def test_selectors_that_match_no_rule_are_usage_errors(jacob, args: list[str], entry: str) -> None:
    run = jacob(["check", "sample_urdfs/planar_2r.urdf", "--no-config", *args])
    assert run.code == 2 and run.stdout == "" and entry in run.stderr


def test_configured_selectors_that_match_no_rule_name_the_file(jacob, tmp_path: Path) -> None:
    shutil.copy(Path("sample_urdfs/planar_2r.urdf"), tmp_path / "arm.urdf")
    (tmp_path / "jacob.toml").write_text('ignore = ["J2", "J88"]\n')
    run = jacob(["check", str(tmp_path / "arm.urdf")])
    assert run.code == 2 and "jacob.toml" in run.stderr and "'J88'" in run.stderr


def test_standard_input_is_checked(jacob, tmp_path: Path) -> None:
    text = arm(name="piped")
    run = jacob(["check", "-", "--format", "json", "--no-config", "--select", "J2"], input=text)
    (file,) = run.json()["result"]["files"]
    assert run.code == 0 and file["path"] == "<stdin>" and file["frames"] == ["tool"]
    assert "J201" in ran(file) and file["sha256"] is not None


def test_json_of_the_gate_validates(jacob, tmp_path: Path, output_schema: dict) -> None:
    from conftest import validate_output

    write(tmp_path, "segment.xacro", MACRO_LIBRARY)
    write(tmp_path, "arm.urdf", arm().replace('<child link="tool"/>', '<child link="hand"/>'))
    run = jacob(["check", str(tmp_path), "--format", "json", "--no-config", "--ignore", "J104"])
    document = json.loads(run.stdout)
    validate_output(document, output_schema)
    assert document["result"]["skipped"][0]["kind"] == "macro-library"
    assert document["result"]["not_run"][0]["rules"]


ZERO_EFFORT = '<limit lower="-2" upper="2" effort="0" velocity="1"/>'


@pytest.fixture
def two_projects(tmp_path: Path) -> Path:
    """``strict/`` raises J115 to error, ``lenient/`` ignores it; ``plain/`` has no config, and
    ``picky/`` fails on warnings. Each holds the same arm with a zero effort limit (J115)."""
    for name, config in (
        ("strict", '[severity]\nJ115 = "error"\n'),
        ("lenient", 'ignore = ["J115"]\n'),
        ("plain", None),
        ("picky", 'fail-on = "warning"\n'),
    ):
        write(tmp_path, f"{name}/arm.urdf", arm(tool_limit=ZERO_EFFORT))
        if config is not None:
            write(tmp_path, f"{name}/jacob.toml", config)
    write(tmp_path, "jacob.toml", "")  # the root: nothing set, so nothing leaks upwards
    return tmp_path


@pytest.mark.parametrize("order", ["forward", "reversed"])
def test_each_file_uses_its_nearest_configuration(jacob, two_projects: Path, order: str) -> None:
    files = [two_projects / "strict/arm.urdf", two_projects / "lenient/arm.urdf"]
    if order == "reversed":
        files.reverse()
    run = jacob(["check", *map(str, files), "--format", "json", "--select", "J1"])
    by_dir = {Path(f["path"]).parent.name: f for f in run.json()["result"]["files"]}
    assert [(f["id"], f["severity"]) for f in by_dir["strict"]["findings"]] == [("J115", "error")]
    assert by_dir["lenient"]["findings"] == []
    assert "J115" not in ran(by_dir["lenient"]) and "J115" in ran(by_dir["strict"])
    assert by_dir["strict"]["config"] == str((two_projects / "strict/jacob.toml").resolve())
    assert run.code == 1


@pytest.mark.parametrize("order", ["forward", "reversed"])
def test_fail_on_is_per_file_too(jacob, two_projects: Path, order: str) -> None:
    files = [str(two_projects / "plain/arm.urdf"), str(two_projects / "picky/arm.urdf")]
    if order == "reversed":
        files.reverse()
    assert jacob(["check", *files, "--select", "J1"]).code == 1  # picky's warning fails
    assert (
        jacob(["check", files[0] if "plain" in files[0] else files[1], "--select", "J1"]).code == 0
    )
    # --config-file makes one configuration apply to every file
    config = two_projects / "lenient/jacob.toml"
    assert jacob(["check", *files, "--select", "J1", "--config-file", str(config)]).code == 0


def test_exclude_is_per_configuration_and_forced_for_named_files(
    jacob, two_projects: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(two_projects)
    write(two_projects, "strict/legacy/old.urdf", arm(tool_limit=ZERO_EFFORT))
    (two_projects / "strict/jacob.toml").write_text('exclude = ["legacy"]\n')

    def checked(*args: str) -> list[str]:
        run = jacob(["check", "--format", "json", "--select", "J1", "--exit-zero", *args])
        return sorted(f["path"] for f in run.json()["result"]["files"])

    assert "strict/legacy/old.urdf" not in checked(".")  # strict's exclude prunes its walk
    assert checked("strict/legacy/old.urdf") == ["strict/legacy/old.urdf"]  # named: checked
    assert checked("--force-exclude", "strict/legacy/old.urdf", "plain/arm.urdf") == [
        "plain/arm.urdf"
    ]
    assert checked("--force-exclude", "--exclude", "arm.urdf", "--", "plain/arm.urdf") == []


def test_xacro_piped_into_the_installed_jacob(tmp_path: Path) -> None:
    """``xacro robot.xacro | jacob check -`` end to end: the installed scripts, a real pipe."""
    import os
    import subprocess
    import sys

    bin_dir = Path(sys.executable).parent
    jacob_script, xacro_script = bin_dir / "jacob", bin_dir / "xacro"
    assert jacob_script.exists() and xacro_script.exists(), bin_dir
    write(tmp_path, "segment.xacro", MACRO_LIBRARY)
    write(tmp_path, "build.xacro", BUILDS_THE_ROBOT)
    top = write(tmp_path, "top.urdf.xacro", TOP_LEVEL.replace('name="arm"', 'name="piped_arm"'))
    env = {k: v for k, v in os.environ.items() if not k.startswith("JACOB_")}
    timeout = hang_guard(120)
    xacro = subprocess.Popen([str(xacro_script), str(top)], stdout=subprocess.PIPE, env=env)
    assert xacro.stdout is not None
    checked = subprocess.run(
        [str(jacob_script), "check", "-", "--format", "json", "--no-config", "--samples", "2"],
        stdin=xacro.stdout,
        capture_output=True,
        text=True,
        env=env,
        timeout=timeout,
        check=False,
    )
    xacro.stdout.close()
    assert xacro.wait(timeout=timeout) == 0
    result = json.loads(checked.stdout)["result"]
    (file,) = result["files"]
    assert checked.returncode == 0, checked.stdout + checked.stderr
    assert file["path"] == "<stdin>" and file["frames"] == ["tool"]
    assert {"J201", "J203", "J204", "J301"} <= ran(file) and result["summary"]["complete"]
    assert (result["summary"]["errors"], result["summary"]["warnings"]) == (0, 0)
    assert "in 1 of 1 file checked (passing" in checked.stderr  # J133 info: no <inertial>


@pytest.mark.parametrize("name", ["table", "concise", "json", "junit", "github", "sarif"])
def test_every_format_shows_the_rules_that_did_not_run(jacob, tmp_path: Path, name: str) -> None:
    """A fixed fixture (no frame moves) next to an arm: its J2xx rules did not run, visibly."""
    import xml.etree.ElementTree as ET

    fixed = (
        '<robot name="fixture"><link name="base"/><link name="plate"/><joint name="j" '
        'type="fixed"><parent link="base"/><child link="plate"/></joint></robot>'
    )
    write(tmp_path, "fixture.urdf", fixed)
    write(tmp_path, "arm.urdf", arm())
    write(tmp_path, "segment.xacro", MACRO_LIBRARY)
    args = ["check", str(tmp_path), "--no-config", "--select", "J2", "--format", name]
    run = jacob([*args, "--color", "never"] if name == "table" else args)
    assert run.code == 0, run.stdout + run.stderr
    out = run.stdout
    reason = "no frame to check: no joint moves any leaf link"
    if name == "json":
        result = json.loads(out)["result"]
        (group,) = result["not_run"]
        assert group["path"].endswith("fixture.urdf") and reason in group["reason"]
        assert result["skipped"][0]["kind"] == "macro-library"
    elif name == "junit":
        root = ET.fromstring(out)
        skipped = [c for c in root.iter("testcase") if c.find("skipped") is not None]
        messages = {c.find("skipped").get("message") for c in skipped}
        assert any(reason in m for m in messages) and any("macro library" in m for m in messages)
        fixture = [c for c in skipped if c.get("classname").endswith("fixture.urdf")]
        assert {c.get("name").split()[0] for c in fixture} >= {"J201", "J203", "J204"}
    elif name == "sarif":
        (invocation,) = json.loads(out)["runs"][0]["invocations"]
        texts = [n["message"]["text"] for n in invocation["toolExecutionNotifications"]]
        assert any(reason in t for t in texts) and any(
            "skipped (macro-library)" in t for t in texts
        )
    else:
        text = " ".join(out.split())
        assert reason in text and "rules not run" in text
        assert "All checks passed" not in text and "1 skipped: 1 macro library" in text
        if name == "github":
            assert "::notice file=" in out


def test_inputs_that_hold_no_description_are_a_usage_error_not_green(jacob, tmp_path: Path) -> None:
    empty = tmp_path / "robots"
    empty.mkdir()
    (empty / "notes.txt").write_text("not a robot\n", encoding="utf-8")
    for inputs in ([str(empty)], [str(tmp_path / "robots" / "*.urdf")]):
        run = jacob(["check", *inputs, "--no-config"])
        assert run.code == 2 and "nothing to check" in run.stderr, run
        assert "no URDF or xacro files" in run.stderr and "All checks passed" not in run.stdout
    # beside a file that is checked, an empty directory is only a warning
    write(tmp_path, "arm.urdf", arm())
    mixed = jacob(["check", str(empty), str(tmp_path / "arm.urdf"), "--no-config"])
    assert mixed.code == 0 and "no URDF or xacro files" in mixed.stderr


def test_a_file_that_did_not_load_is_never_green_when_only_other_input_rules_run(
    jacob, tmp_path: Path
) -> None:
    # a malformed file, checked with only the xacro rule selected: J002 finds nothing, J001
    # (which would say why) is not selected, so the run says the file was not checked
    path = write(tmp_path, "broken.urdf", '<robot name="x"><link name="a">\n')
    code, result = check_json(jacob, path, "--select", "J002")
    (file,) = result["files"]
    (finding,) = file["findings"]
    assert code == 1 and (finding["id"], finding["severity"]) == ("J010", "error")
    assert "did not load" in finding["message"] and "malformed" in finding["message"]
    assert "All checks passed" not in jacob(["check", str(path), "--select", "J002"]).stdout


def test_a_selection_that_leaves_no_rule_is_a_usage_error_not_green(jacob, tmp_path: Path) -> None:
    path = write(tmp_path, "arm.urdf", arm())
    for selection in (["--ignore", "ALL"], ["--select", "J1", "--ignore", "J1"]):
        run = jacob(["check", str(path), "--no-config", *selection])
        assert run.code == 2 and "no rule to run" in run.stderr, run
        assert "All checks passed" not in run.stdout
    # one selected rule that ran and found nothing is a pass
    assert jacob(["check", str(path), "--no-config", "--select", "J112"]).code == 0
