"""The check engine and batch runner with fake rules: stages, selection, severities, isolation."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

import pytest
from conftest import IMPORT_PROBE, hang_guard

from jacobcli.checks.batch import GIB, Budget, check_files
from jacobcli.checks.engine import CheckPlan, FileRequest, check_file
from jacobcli.checks.model import CheckContext, Finding, Location, Rule, Severity, Stage
from jacobcli.checks.report import CheckReport, RunStatus, junit_cases
from jacobcli.checks.selection import RuleSelection, SelectorError, check_selector
from jacobcli.errors import ExitCode
from jacobcli.loading.loader import LoadOptions

SAMPLES = Path(__file__).resolve().parent.parent / "sample_urdfs"
ARM7 = str(SAMPLES / "arm7.urdf")
PLANAR = str(SAMPLES / "planar_2r.urdf")
FLOATING = str(SAMPLES / "floating_base.urdf")
MALFORMED = str(SAMPLES / "broken" / "malformed.urdf")
CYCLE = str(SAMPLES / "broken" / "cycle.urdf")


def make_rule(rule_id: str, name: str, stage: Stage, check: Any, severity=Severity.WARNING) -> Rule:
    return Rule(rule_id, name, severity, stage, f"{name}.", f"{name}.", {}, check)


def _load_error(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    if context.load_error is not None:
        yield LOAD.finding(context.load_error.message, Location(context.file))


def _joint_twos(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    assert context.description is not None
    for joint in context.description.joints:
        if joint.name.endswith("2"):
            yield AXIS.finding(
                f"joint {joint.name}", Location(context.file, joint.line, "joint", joint.name)
            )


def _per_frame(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    assert context.robot is not None
    for frame in context.frames:
        yield FRAME.finding(f"checked {frame.name}", Location(context.file), frame=frame.name)


def _raises(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    raise ValueError("rule bug")


LOAD = make_rule("J900", "fake-load", Stage.INPUT, _load_error, Severity.ERROR)
AXIS = make_rule("J910", "fake-axis", Stage.DESCRIPTION, _joint_twos)
FRAME = make_rule("J950", "fake-frame", Stage.MODEL, _per_frame, Severity.INFO)
RAISES = make_rule("J911", "fake-raises", Stage.DESCRIPTION, _raises, Severity.ERROR)
RULES = (LOAD, AXIS, FRAME)


def request(path: str, *frames: str) -> FileRequest:
    return FileRequest(LoadOptions(location=path), frames=tuple(frames))


def ids(findings: tuple[Finding, ...] | list[Finding]) -> list[str]:
    return [f.rule_id for f in findings]


def test_stages_run_in_order_and_frames_default_to_leaf_links() -> None:
    result = check_file(request(FLOATING), CheckPlan(RULES))
    assert ids(result.findings) == ["J950", "J950"]
    assert [f.data["frame"] for f in result.findings] == ["left_foot", "right_foot"]
    assert result.frames == ("left_foot", "right_foot")
    assert all(run.status is RunStatus.RAN for run in result.runs)


def test_explicit_frames_and_unknown_frame_is_a_load_finding() -> None:
    result = check_file(request(ARM7, "flange", "no_such_frame"), CheckPlan(RULES))
    assert result.frames == ("flange",)
    assert ids(result.findings) == ["J900", "J910", "J950"]
    assert "no_such_frame" in result.findings[0].message


def test_unparsable_file_is_a_finding_and_later_stages_are_skipped() -> None:
    result = check_file(request(MALFORMED), CheckPlan(RULES))
    assert ids(result.findings) == ["J900"]
    assert result.findings[0].severity is Severity.ERROR
    skipped = {run.rule_id: run.reason for run in result.runs if run.status is RunStatus.SKIPPED}
    assert skipped == {"J910": "the file did not load", "J950": "the file did not load"}


def test_load_error_without_an_input_rule_falls_back_to_internal_error() -> None:
    result = check_file(request(MALFORMED), CheckPlan((AXIS, FRAME)))
    assert ids(result.findings) == ["J009"]
    assert result.findings[0].data["error_type"] == "XmlSyntaxError"


def test_structural_errors_skip_the_model_stage() -> None:
    result = check_file(request(CYCLE), CheckPlan(RULES))
    runs = {run.rule_id: run for run in result.runs}
    assert runs["J910"].status is RunStatus.RAN
    assert runs["J950"].status is RunStatus.SKIPPED
    assert runs["J950"].reason.startswith("the description has structural errors: J106")
    # no registered rule reports the cycle here, so the file gets J010 rules-not-run
    (j010,) = [f for f in result.findings if f.rule_id == "J010"]
    assert j010.severity is Severity.ERROR and j010.data["rules"] == ["J950"]


def test_a_raising_rule_becomes_internal_error_and_the_others_run() -> None:
    result = check_file(request(ARM7), CheckPlan((*RULES, RAISES)))
    internal = [f for f in result.findings if f.rule_id == "J009"]
    assert len(internal) == 1
    assert "J911 (fake-raises)" in internal[0].message
    assert "ValueError: rule bug" in internal[0].message
    assert "J950" in ids(result.findings)


@pytest.mark.parametrize(
    ("select", "ignore", "expected"),
    [
        ((), (), ["J910", "J950"]),
        (("J9",), ("J95",), ["J910"]),
        (("fake-frame",), (), ["J950"]),
        (("ALL",), ("J910",), ["J950"]),
        (("J910",), (), ["J910"]),
    ],
)
def test_selection_by_id_prefix_and_name(select, ignore, expected) -> None:
    selection = RuleSelection(select=select, ignore=ignore)
    result = check_file(request(ARM7), CheckPlan(RULES, selection))
    assert sorted(set(ids(result.findings))) == expected


def test_selector_validation() -> None:
    assert check_selector("j910", RULES) == "J910"
    assert check_selector("J9", RULES) == "J9"
    with pytest.raises(SelectorError, match="no rule id starts with 'J2'"):
        check_selector("J2", RULES)  # a prefix that matches no rule is an error too, as in ruff
    assert check_selector("fake-axis", RULES) == "fake-axis"
    with pytest.raises(SelectorError, match="unknown rule id 'J999'"):
        check_selector("J999", RULES)
    with pytest.raises(SelectorError, match="unknown rule 'no-such-rule'"):
        check_selector("no-such-rule", RULES)


def test_severity_override_most_specific_wins() -> None:
    selection = RuleSelection(severity={"J9": Severity.INFO, "fake-axis": Severity.ERROR})
    result = check_file(request(ARM7), CheckPlan(RULES, selection))
    levels = {f.rule_id: f.severity for f in result.findings}
    assert levels == {"J910": Severity.ERROR, "J950": Severity.INFO}


def test_per_file_ignores_match_relative_to_root() -> None:
    selection = RuleSelection(per_file_ignores=(("broken/*.urdf", ("J910",)),), root=str(SAMPLES))
    assert selection.ignored_for(str(SAMPLES / "broken" / "zero_axis.urdf")) == ("J910",)
    assert selection.ignored_for(ARM7) == ()
    broken = check_file(
        request(str(SAMPLES / "broken" / "zero_axis.urdf")), CheckPlan(RULES, selection)
    )
    assert "J910" not in ids(broken.findings)
    assert "J910" not in [run.rule_id for run in broken.runs]
    assert "J910" in ids(check_file(request(ARM7), CheckPlan(RULES, selection)).findings)


def test_fail_on_and_exit_zero() -> None:
    result = check_file(request(ARM7), CheckPlan(RULES))  # warnings and infos only
    report = CheckReport(files=(result,), rules=RULES)
    assert report.exit_code() is ExitCode.OK
    assert CheckReport((result,), RULES, fail_on=Severity.WARNING).exit_code() is ExitCode.FINDINGS
    strict = CheckReport((result,), RULES, fail_on=Severity.INFO, exit_zero=True)
    assert strict.exit_code() is ExitCode.OK
    summary = report.summary()
    assert (summary.errors, summary.warnings, summary.infos) == (0, 1, 1)


def test_junit_cases_include_passing_checks_and_fail_only_at_the_threshold() -> None:
    planar = check_file(request(PLANAR), CheckPlan(RULES))
    broken = check_file(request(MALFORMED), CheckPlan(RULES))
    cases = junit_cases(CheckReport((planar, broken), RULES))
    by_name = {(c.classname, c.name): c for c in cases}
    assert not by_name[(PLANAR, "J900 fake-load")].failures  # passing case
    assert by_name[(PLANAR, "J910 fake-axis [joint2]")].notes  # warning below --fail-on
    assert by_name[(MALFORMED, "J900 fake-load")].failures
    assert by_name[(MALFORMED, "J950 fake-frame")].skipped == "the file did not load"


def _segfault_on_planar(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    if context.robot is not None and context.robot.name == "planar_2r":
        os.kill(os.getpid(), signal.SIGSEGV)
    return iter(())


def _sleep_on_planar(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    if context.robot is not None and context.robot.name == "planar_2r":
        time.sleep(30)
    return iter(())


def _allocate_on_planar(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    if context.robot is not None and context.robot.name == "planar_2r":
        bytearray(64 * GIB)
    return iter(())


def test_a_native_crash_is_a_finding_for_that_file_and_the_others_are_checked() -> None:
    crash = make_rule("J960", "fake-segfault", Stage.MODEL, _segfault_on_planar)
    results = check_files(
        [request(ARM7), request(PLANAR), request(FLOATING)], CheckPlan((*RULES, crash)), jobs=2
    )
    assert [Path(r.path).name for r in results] == [
        "arm7.urdf",
        "planar_2r.urdf",
        "floating_base.urdf",
    ]
    (finding,) = results[1].findings
    assert finding.rule_id == "J009"
    assert "SIGSEGV" in finding.message and "J960 (fake-segfault)" in finding.message
    assert finding.data["failure"] == "crash"
    assert "J950" in ids(results[0].findings) and "J950" in ids(results[2].findings)


def test_the_time_budget_is_reported_by_name() -> None:
    slow = make_rule("J961", "fake-slow", Stage.MODEL, _sleep_on_planar)
    started = time.monotonic()
    results = check_files(
        [request(PLANAR), request(ARM7)], CheckPlan((*RULES, slow)), budget=Budget(seconds=1.5)
    )
    assert time.monotonic() - started < hang_guard()
    (finding,) = results[0].findings
    assert "--file-timeout" in finding.message and "J961 (fake-slow)" in finding.message
    assert finding.data["failure"] == "timeout"
    assert "J950" in ids(results[1].findings)


def test_the_memory_budget_is_reported_by_name() -> None:
    hungry = make_rule("J962", "fake-hungry", Stage.MODEL, _allocate_on_planar)
    results = check_files(
        [request(PLANAR)], CheckPlan((*RULES, hungry)), budget=Budget(memory=8 * GIB)
    )
    (finding,) = results[0].findings
    assert "--file-memory" in finding.message and "8 GiB" in finding.message
    assert finding.data["failure"] == "memory"


STATIC_CAMERA = (
    '<link name="cam"/><joint name="cam_mount" type="fixed">'
    '<parent link="base_link"/><child link="cam"/></joint></robot>'
)


def test_leaf_links_no_joint_moves_are_skipped_and_said_so(tmp_path: Path) -> None:
    path = tmp_path / "camera.urdf"
    path.write_text(Path(PLANAR).read_text().replace("</robot>", STATIC_CAMERA))
    result = check_file(request(str(path)), CheckPlan(RULES))
    assert result.frames == ("tip",)
    assert [f.data["frame"] for f in result.findings if f.rule_id == "J950"] == ["tip"]
    model_run = next(run for run in result.runs if run.rule_id == "J950")
    assert model_run.reason == "1 leaf link(s) moved by no joint not checked (zero Jacobian)"
    assert all(run.reason is None for run in result.runs if run.rule_id != "J950")
    named = check_file(request(str(path), "cam"), CheckPlan(RULES))  # asked for: checked
    assert (
        named.frames == ("cam",)
        and next(r for r in named.runs if r.rule_id == "J950").reason is None
    )
    floating = FileRequest(LoadOptions(location=str(path), root_joint="free-flyer"))
    assert check_file(floating, CheckPlan(RULES)).frames == ("tip", "cam")  # the root moves it


def test_static_links_of_a_fixed_tree(tmp_path: Path) -> None:
    from jacobcli.checks.engine import static_links
    from jacobcli.loading.loader import load_description

    path = tmp_path / "camera.urdf"
    path.write_text(Path(PLANAR).read_text().replace("</robot>", STATIC_CAMERA))
    description = load_description(LoadOptions(location=str(path)))
    assert static_links(description, "fixed") == {"base_link", "cam"}
    assert static_links(description, "planar") == frozenset()


def _modules_of_check(*args: str) -> tuple[int, set[str]]:
    """``jacob check`` in a fresh interpreter: its exit code and every module it imported."""
    probe = IMPORT_PROBE.replace("{m.split('.')[0] for m in sys.modules}", "set(sys.modules)")
    assert probe != IMPORT_PROBE
    done = subprocess.run(
        [sys.executable, "-c", probe, "check", *args],
        capture_output=True,
        text=True,
        timeout=hang_guard(120),
    )
    lines = done.stderr.splitlines()
    modules = next(line for line in lines if line.startswith("MODULES "))
    code = next(line for line in lines if line.startswith("CODE "))
    return int(code.split()[1]), set(json.loads(modules.split(" ", 1)[1]))


def test_without_j202_the_second_parser_is_never_imported() -> None:
    """yourdfpy's parser is imported only for the rule that uses it, and never trimesh's meshes
    or scipy (~1 s of CPU that J202 does not use)."""
    files = [str(SAMPLES / "arm7.urdf"), str(SAMPLES / "planar_2r.urdf")]
    code, modules = _modules_of_check(*files, "--format", "concise")
    assert code == 0 and "jacobcli.kinematics._yourdfpy_urdf" in modules  # preloaded
    assert not {"yourdfpy", "trimesh", "scipy"} & {m.split(".")[0] for m in modules}
    code, modules = _modules_of_check(*files, "--ignore", "J202", "--format", "concise")
    assert code == 0
    top = {m.split(".")[0] for m in modules}
    assert "pinocchio" in top and not {"yourdfpy", "trimesh", "scipy"} & top
    assert not any(m.startswith("jacobcli.kinematics._yourdfpy") for m in modules)


def test_the_kinematics_rules_find_the_same_without_j202() -> None:
    """Skipping the cross-check changes nothing but J202's own findings."""
    from jacobcli.checks.registry import all_rules

    broken = SAMPLES / "rules" / "J201_jacobian-fd-mismatch_fail.urdf"
    request = FileRequest(LoadOptions(str(broken)))
    every = check_file(request, CheckPlan(tuple(all_rules())))
    without = check_file(request, CheckPlan(tuple(all_rules()), RuleSelection(ignore=("J202",))))
    assert any(f.rule_id == "J201" for f in every.findings)
    assert [f for f in every.findings if f.rule_id != "J202"] == list(without.findings)


@pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning")
def test_an_absurd_origin_gives_findings_not_internal_errors(tmp_path: Path) -> None:
    """Distances that overflow (1e308 m origins) must not break the rank rules' length scale."""
    from jacobcli.checks.registry import all_rules

    text = (SAMPLES / "planar_2r.urdf").read_text()
    original = '<origin xyz="1.0 0 0" rpy="0 0 0"/>'
    assert text.count(original) == 1
    path = tmp_path / "far.urdf"
    path.write_text(text.replace(original, '<origin xyz="1e308 1e308 0" rpy="0 0 0"/>'))
    result = check_file(FileRequest(LoadOptions(str(path))), CheckPlan(tuple(all_rules())))
    ids = {f.rule_id for f in result.findings}
    assert "J009" not in ids, [f.message for f in result.findings if f.rule_id == "J009"]
    assert "J124" in ids  # the origin itself is reported
