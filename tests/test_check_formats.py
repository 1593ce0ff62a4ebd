"""``jacob check`` report formats: golden files, parsed-back JUnit/SARIF/JSON, escaping.

Regenerate the golden files: ``JACOB_UPDATE_GOLDEN=1 .venv/bin/pytest tests/test_check_formats.py``.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import jsonschema
import pytest
from check_fakes import install_fake_rules

from jacobcli import __version__
from jacobcli.checks.model import Finding, Location, Severity
from jacobcli.checks.registry import all_rules
from jacobcli.checks.report import CheckReport, FileResult, RuleRun, RunStatus, junit_cases
from jacobcli.cli.main import main
from jacobcli.output.report_github import annotation, escape_data, escape_property

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden" / "check"
SCHEMA = json.loads((ROOT / "jacobcli" / "schema" / "jacob-output.schema.json").read_text())
FILES = [
    "sample_urdfs/planar_2r.urdf",
    "sample_urdfs/broken/malformed.urdf",
    "sample_urdfs/broken/zero_axis.urdf",
]
UPDATE = bool(os.environ.get("JACOB_UPDATE_GOLDEN"))  # read before the fixture clears JACOB_*
ARGS = [*FILES, "-f", "link2", "-f", "tip", "--no-config", "--seed", "7"]


@pytest.fixture
def fake(monkeypatch: pytest.MonkeyPatch) -> None:
    install_fake_rules(monkeypatch)
    monkeypatch.chdir(ROOT)


def run(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = main(["check", *args])
    captured = capsys.readouterr()
    out = captured.out.replace(__version__, "<version>").replace(ROOT.as_uri(), "file://<root>")
    out = re.sub(r' (time|timestamp)="[^"]*"', r' \1="masked"', out)  # JUnit clocks
    return code, out, captured.err


@pytest.mark.parametrize(
    ("name", "extra"),
    [
        ("concise", ["--format", "concise"]),
        ("table", ["--format", "table", "--color", "never"]),
        ("json", ["--format", "json"]),
        ("junit", ["--format", "junit"]),
        ("github", ["--format", "github"]),
        ("sarif", ["--format", "sarif"]),
        ("concise_fail_on_warning", ["--fail-on", "warning", "--select", "J1"]),
        ("concise_exit_zero", ["--exit-zero", "--severity", "J112=error", "-q"]),
    ],
)
def test_golden(
    fake: None, capsys: pytest.CaptureFixture[str], name: str, extra: list[str]
) -> None:
    code, out, _ = run(capsys, *ARGS, *extra)
    golden = GOLDEN / f"{name}.txt"
    actual = f"exit {code}\n{out}"
    if UPDATE:
        golden.write_text(actual, encoding="utf-8")
    assert actual == golden.read_text(encoding="utf-8")


def test_exit_codes(fake: None, capsys: pytest.CaptureFixture[str]) -> None:
    assert run(capsys, *ARGS)[0] == 1
    assert run(capsys, "sample_urdfs/planar_2r.urdf", "--no-config")[0] == 0  # a warning only
    assert run(capsys, "sample_urdfs/planar_2r.urdf", "--fail-on", "warning", "--no-config")[0] == 1
    assert run(capsys, *ARGS, "--exit-zero")[0] == 0
    code, _, err = run(capsys, *ARGS, "--select", "J777")
    assert code == 2 and "unknown rule id 'J777'" in err


def test_concise_is_the_default_off_a_terminal(
    fake: None, capsys: pytest.CaptureFixture[str]
) -> None:
    _, out, _ = run(capsys, *ARGS)
    assert out.splitlines()[0] == (
        "sample_urdfs/planar_2r.urdf:52:1: J112 [warning] joint2 is bad\\x1b[31m name: 50%, "
        '"q" <&>\\nsecond line (fake-joint-two)'
    )


def test_json_validates_against_the_schema(fake: None, capsys: pytest.CaptureFixture[str]) -> None:
    _, out, err = run(capsys, *ARGS, "--format", "json")
    document = json.loads(out)
    jsonschema.validate(document, SCHEMA)
    result = document["result"]
    assert document["command"] == "check"
    assert result["summary"]["errors"] == 3 and result["summary"]["exit_code"] == 1
    # zero_axis.urdf: no fake rule reports its J111, so its model rule J201 did not run: J010
    assert result["not_run"] == [
        {
            "path": "sample_urdfs/broken/malformed.urdf",
            "reason": "the file did not load",
            "rules": ["J112", "J201"],
        },
        {
            "path": "sample_urdfs/broken/zero_axis.urdf",
            "reason": "the description has structural errors: J111 (first: line 32)",
            "rules": ["J201"],
        },
    ]
    assert result["summary"]["rules_not_run"] == 3 and not result["summary"]["complete"]
    planar = result["files"][0]
    assert planar["frames"] == ["link2", "tip"]
    fd = next(f for f in planar["findings"] if f["id"] == "J201")
    assert fd["data"]["seed"] == 7 and fd["data"]["error"] is None  # NaN written as null
    assert document["non_finite"]
    assert document["settings"]["seed"] == 7
    assert "Found 3 errors" in err  # the summary goes to stderr, never into the document
    result["files"][0]["findings"][0]["severity"] = "fatal"
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(document, SCHEMA)  # the check_result definition applies
    result["files"][0]["findings"][0]["severity"] = "warning"
    quiet = json.loads(run(capsys, *ARGS, "--format", "json", "-q")[1])
    assert quiet["result"] == result


def test_junit_parses_and_counts(fake: None, capsys: pytest.CaptureFixture[str]) -> None:
    _, out, _ = run(capsys, *ARGS, "--format", "junit")
    root = ET.fromstring(out.encode())
    cases = root.findall(".//testcase")
    assert int(root.get("tests")) == len(cases)
    failed = [c for c in cases if c.find("failure") is not None]
    assert int(root.get("failures")) == len(failed) == 3
    assert {c.get("name") for c in failed} == {
        "J201 fake-frame-check [link2]",
        "J001 fake-load-error",
        "J010 rules-not-run",
    }
    passing = [c for c in cases if len(c) == 0]
    assert passing, "passing checks are test cases too"
    planar = root.find("testsuite[@name='sample_urdfs/planar_2r.urdf']")
    assert [c.get("name") for c in planar if c.get("name").startswith("J201")] == [
        "J201 fake-frame-check [link2]",
        "J201 fake-frame-check [tip]",  # one case per checked frame, the passing one included
    ]
    warning = next(c for c in cases if c.get("name") == "J112 fake-joint-two [joint2]")
    assert warning.find("failure") is None and "joint2 is bad" in warning.find("system-out").text
    assert "\x1b" not in out
    suites = root.findall("testsuite")
    assert sum(int(s.get("skipped")) for s in suites) == len(root.findall(".//skipped")) > 0


def test_junit_cases_per_frame_for_frame_rules_only() -> None:
    rules = {r.id: r for r in all_rules()}
    frames = ("left_tool", "right_tool", "head")

    def finding(rule_id: str, severity: Severity, **data: object) -> Finding:
        rule = rules[rule_id]
        where = Location("r.urdf", None, "link", str(data.get("frame", "")) or "j1")
        return Finding(rule_id, rule.name, severity, "bad", where, data)

    found = (
        finding("J201", Severity.ERROR, frame="right_tool"),
        finding("J303", Severity.WARNING, frame="head"),
        finding("J401", Severity.ERROR),
    )
    runs = tuple(RuleRun(i, rules[i].name, RunStatus.RAN) for i in ("J201", "J303", "J401", "J102"))
    result = FileResult("r.urdf", found, runs, frames)
    report = CheckReport((result,), tuple(rules[r.rule_id] for r in runs))
    cases = {case.name: case for case in junit_cases(report)}
    assert list(cases) == [
        "J201 jacobian-fd-mismatch [left_tool]",
        "J201 jacobian-fd-mismatch [right_tool]",
        "J201 jacobian-fd-mismatch [head]",
        "J303 ill-conditioned-at-neutral [left_tool]",
        "J303 ill-conditioned-at-neutral [right_tool]",
        "J303 ill-conditioned-at-neutral [head]",
        "J401 effort-below-gravity [j1]",  # a joint rule: one case per finding's subject
        "J102 duplicate-link-name",  # a description rule that found nothing: one case
    ]
    assert [len(c.failures) for c in cases.values()] == [0, 1, 0, 0, 0, 0, 1, 0]
    assert len(cases["J303 ill-conditioned-at-neutral [head]"].notes) == 1


def test_sarif_parses_with_rule_metadata(fake: None, capsys: pytest.CaptureFixture[str]) -> None:
    _, out, _ = run(capsys, *ARGS, "--format", "sarif")
    log = json.loads(out)
    assert log["version"] == "2.1.0"
    (sarif_run,) = log["runs"]
    rules = sarif_run["tool"]["driver"]["rules"]
    assert [r["id"] for r in rules] == ["J001", "J009", "J010", "J112", "J201"]
    for result in sarif_run["results"]:
        assert rules[result["ruleIndex"]]["id"] == result["ruleId"]
        assert result["level"] in ("error", "warning", "note")
    levels = sorted(r["level"] for r in sarif_run["results"])
    assert levels == ["error", "error", "error", "warning", "warning"]
    (invocation,) = sarif_run["invocations"]
    not_run = {n["properties"]["rules"][0] for n in invocation["toolExecutionNotifications"]}
    assert not_run == {"J112", "J201"}
    uris = {
        r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"]
        for r in sarif_run["results"]
    }
    assert "sample_urdfs/broken/malformed.urdf" in uris


def test_output_file_keeps_a_summary_on_stderr(
    fake: None, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    target = tmp_path / "report.xml"
    code, out, err = run(capsys, *ARGS, "--format", "junit", "-o", str(target))
    assert code == 1 and out == ""
    assert "Found 3 errors" in err and str(target) in err
    ET.parse(target)


def test_github_escaping_and_order() -> None:
    assert escape_data("50%\r\nnext") == "50%25\\r\\nnext"  # one line: a record never splits
    assert escape_property("a:b,c%") == "a%3Ab%2Cc%25"
    finding = Finding(
        "J112", "non-unit-axis", Severity.WARNING, "x\x1b[2J", Location("dir,a:b.urdf", 3)
    )
    assert annotation(finding) == (
        "::warning file=dir%2Ca%3Ab.urdf,line=3,title=J112 non-unit-axis::x\\x1b[2J"
    )


def test_github_counts_what_the_annotation_cap_hides(
    fake: None, capsys: pytest.CaptureFixture[str]
) -> None:
    files = ["sample_urdfs/planar_2r.urdf"] * 1 + ["sample_urdfs/broken/malformed.urdf"]
    _, out, _ = run(capsys, *files, "--format", "github", "--no-config")
    assert "more errors" not in out  # under the cap
    lines = out.splitlines()
    assert lines[0].startswith("::error ") and lines[1].startswith("::warning ")


def test_verbose_table_says_why_frames_were_left_out(tmp_path: Path, clean_env: object) -> None:
    """A rule that ran carries the engine's note (leaf links no joint moves) in --verbose."""
    urdf = tmp_path / "camera_on_arm.urdf"
    urdf.write_text(
        """<robot name="r">
  <link name="base"/><link name="arm"/><link name="camera"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="mount" type="fixed"><parent link="base"/><child link="camera"/></joint>
</robot>
""",
        encoding="utf-8",
    )
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = main(["check", str(urdf), "--format", "table", "--verbose", "--color", "never"])
    text = " ".join(out.getvalue().split())
    assert code == 0, text
    assert "(frames: arm)" in text
    assert "J201 jacobian-fd-mismatch: ran (1 leaf link(s) moved by no joint not checked" in text
