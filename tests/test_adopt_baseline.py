"""``--baseline`` / ``--write-baseline``, ``--extend-select`` / ``--extend-ignore`` and
``--statistics``, end to end through ``jacob check``.

The robots are rule samples: the J302 failing sample (frame ``tip`` singular at neutral; made
to fail with ``--severity J302=error``) and the J133 failing sample (a moved link without
``<inertial>``, a warning).
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import jsonschema
import pytest
from conftest import run_jacob, validate_output
from rules_support import RULE_SAMPLES

pytestmark = pytest.mark.usefixtures("clean_env")

SINGULAR = RULE_SAMPLES / "J302_singular-at-neutral_fail.urdf"
SINGULAR_FIXED = RULE_SAMPLES / "J302_singular-at-neutral_pass.urdf"
NO_INERTIAL = RULE_SAMPLES / "J133_missing-inertial_fail.urdf"
MISSING_LINK = RULE_SAMPLES / "J104_missing-link_fail.urdf"
BASELINE_SCHEMA = json.loads(
    (Path(__file__).resolve().parents[1] / "jacobcli/schema/baseline.schema.json").read_text()
)
GATE = ("--severity", "J302=error", "--fail-on", "warning", "--select", "J1,J302")


def run_json(*args: str | Path, schema: dict | None = None) -> tuple[int, dict[str, Any]]:
    run = run_jacob(["check", *args, "--format", "json"])
    assert run.code in (0, 1), run.stderr
    document = json.loads(run.stdout)
    if schema is not None:
        validate_output(document, schema)
    return run.code, document["result"]


def finding_ids(result: dict[str, Any], key: str = "findings") -> list[str]:
    return sorted(f["id"] for file in result["files"] for f in file[key])


@pytest.fixture
def repo(tmp_path: Path) -> Path:
    """A repository with the two robots under ``urdf/`` and the baseline at its root."""
    (tmp_path / "urdf").mkdir()
    shutil.copy(SINGULAR, tmp_path / "urdf" / "arm.urdf")
    shutil.copy(NO_INERTIAL, tmp_path / "urdf" / "hand.urdf")
    return tmp_path


def test_write_baseline_then_check_with_it(repo: Path, output_schema: dict) -> None:
    before, result = run_json(repo / "urdf", *GATE)
    assert before == 1 and finding_ids(result) == ["J133", "J302"]

    baseline = repo / "jacob-baseline.json"
    written, result = run_json(repo / "urdf", *GATE, "--write-baseline", baseline)
    assert written == 0 and result["summary"]["baselined"] == 2
    document = json.loads(baseline.read_text())
    jsonschema.Draft202012Validator(BASELINE_SCHEMA).validate(document)
    entries = {entry["rule"]: entry for entry in document["findings"]}
    assert entries["J302"]["file"] == "urdf/arm.urdf"  # relative to the baseline's directory
    assert entries["J302"]["subject"] == "tip"
    assert entries["J133"]["file"] == "urdf/hand.urdf"

    code, result = run_json(repo / "urdf", *GATE, "--baseline", baseline, schema=output_schema)
    assert code == 0
    assert finding_ids(result) == []
    assert finding_ids(result, "baselined") == ["J133", "J302"]
    summary = result["summary"]
    assert (summary["baselined"], summary["baseline_unmatched"], summary["errors"]) == (2, 0, 0)


def test_an_edit_above_a_finding_keeps_it_baselined_and_a_new_finding_fails(repo: Path) -> None:
    baseline = repo / "base.json"
    run_json(repo / "urdf", *GATE, "--write-baseline", baseline)
    arm = repo / "urdf" / "arm.urdf"
    lines = arm.read_text().splitlines()
    robot_line = next(i for i, line in enumerate(lines) if line.startswith("<robot"))
    lines[robot_line + 1 : robot_line + 1] = ["  <!-- a comment -->"] * 7  # the tip moves down
    arm.write_text("\n".join(lines) + "\n")
    code, result = run_json(repo / "urdf", *GATE, "--baseline", baseline)
    assert code == 0, result["files"]
    assert finding_ids(result, "baselined") == ["J133", "J302"]

    shutil.copy(NO_INERTIAL, repo / "urdf" / "hand_copy.urdf")  # the same defect, a new file
    code, result = run_json(repo / "urdf", *GATE, "--baseline", baseline)
    assert code == 1
    new = [(f["id"], f["location"]["file"]) for file in result["files"] for f in file["findings"]]
    assert [(rule, Path(file).name) for rule, file in new] == [("J133", "hand_copy.urdf")]


def test_two_identical_findings_need_two_entries(repo: Path) -> None:
    baseline = repo / "base.json"
    run_json(repo / "urdf" / "hand.urdf", *GATE, "--write-baseline", baseline)
    code, result = run_json(repo / "urdf" / "hand.urdf", *GATE, "--baseline", baseline)
    assert code == 0
    document = json.loads(baseline.read_text())
    document["findings"] = document["findings"] * 2
    baseline.write_text(json.dumps(document))
    code, result = run_json(repo / "urdf" / "hand.urdf", *GATE, "--baseline", baseline)
    assert code == 0 and result["summary"]["baseline_unmatched"] == 1


def test_a_fixed_finding_is_reported_as_unmatched_not_as_a_failure(repo: Path) -> None:
    baseline = repo / "base.json"
    run_json(repo / "urdf", *GATE, "--write-baseline", baseline)
    shutil.copy(SINGULAR_FIXED, repo / "urdf" / "arm.urdf")
    code, result = run_json(repo / "urdf", *GATE, "--baseline", baseline)
    assert code == 0
    assert result["summary"]["baseline_unmatched"] == 1
    assert [entry["rule"] for entry in result["baseline_unmatched"]] == ["J302"]
    line = run_jacob(["check", repo / "urdf", *GATE, "--baseline", baseline, "-F", "concise"])
    assert "1 baseline entry matched nothing" in line.stdout.splitlines()[-1]


def test_rules_not_run_is_never_baselined(tmp_path: Path) -> None:
    shutil.copy(MISSING_LINK, tmp_path / "missing.urdf")
    baseline = tmp_path / "base.json"
    code, result = run_json(
        tmp_path / "missing.urdf", "--ignore", "J104", "--write-baseline", baseline
    )
    assert code == 1 and finding_ids(result) == ["J010"]
    assert json.loads(baseline.read_text())["findings"] == []
    document = {
        "baseline_version": 1,
        "tool": "jacob",
        "findings": [
            {
                "rule": "J010",
                "name": "rules-not-run",
                "file": "missing.urdf",
                "element": None,
                "subject": "",
                "fingerprint": "0" * 16,
            }
        ],
    }
    baseline.write_text(json.dumps(document))
    code, result = run_json(tmp_path / "missing.urdf", "--ignore", "J104", "--baseline", baseline)
    assert code == 1 and finding_ids(result) == ["J010"]


@pytest.mark.parametrize(
    ("content", "says"),
    [
        (None, "no such file"),
        ("{not json", "not JSON"),
        ('{"baseline_version": 2, "findings": []}', "not a jacob baseline of version 1"),
        ('{"baseline_version": 1, "findings": {}}', "'findings' must be a list"),
        ('{"baseline_version": 1, "findings": [{"rule": "J302"}]}', "findings[0] must have"),
    ],
    ids=["missing", "not-json", "version", "not-a-list", "bad-entry"],
)
def test_a_bad_baseline_is_a_one_line_usage_error(
    tmp_path: Path, content: str | None, says: str
) -> None:
    baseline = tmp_path / "base.json"
    if content is not None:
        baseline.write_text(content)
    run = run_jacob(["check", SINGULAR, "--baseline", baseline])
    assert run.code == 2 and "Traceback" not in run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("jacob: error: --baseline "), run.stderr
    assert str(baseline) in lines[0] and says in lines[0], lines[0]


def test_baseline_and_write_baseline_are_exclusive(tmp_path: Path) -> None:
    run = run_jacob(
        ["check", SINGULAR, "--baseline", tmp_path / "a", "--write-baseline", tmp_path / "b"]
    )
    assert run.code == 2 and "exclusive" in run.stderr
    assert not (tmp_path / "b").exists()


def test_write_baseline_never_overwrites_an_input(tmp_path: Path) -> None:
    arm = tmp_path / "arm.urdf"
    shutil.copy(SINGULAR, arm)
    run = run_jacob(["check", arm, "--write-baseline", arm])
    assert run.code == 2, run.stderr
    assert arm.read_text() == SINGULAR.read_text()


# --------------------------------------------------------------- --extend-select / --extend-ignore


def _configured(tmp_path: Path, toml: str) -> Path:
    shutil.copy(SINGULAR, tmp_path / "arm.urdf")
    (tmp_path / "jacob.toml").write_text(toml)
    return tmp_path / "arm.urdf"


def ran(result: dict[str, Any]) -> set[str]:
    return {r["id"] for r in result["files"][0]["rules"] if r["status"] == "ran"}


def test_extend_select_adds_to_the_configured_selection(tmp_path: Path) -> None:
    arm = _configured(tmp_path, 'select = ["J1"]\n')
    _, plain = run_json(arm)
    assert "J302" not in ran(plain) and any(i.startswith("J1") for i in ran(plain))
    _, extended = run_json(arm, "--extend-select", "J302")
    assert ran(extended) == ran(plain) | {"J302"}
    assert finding_ids(extended) == ["J302"]
    _, replaced = run_json(arm, "--select", "J302")
    assert ran(replaced) == {"J302"}


def test_extend_ignore_adds_to_the_configured_ignores(tmp_path: Path) -> None:
    arm = _configured(tmp_path, 'ignore = ["J302"]\n')
    _, extended = run_json(arm, "--extend-ignore", "J133")
    assert not {"J302", "J133"} & ran(extended)
    _, replaced = run_json(arm, "--ignore", "J133")
    assert "J302" in ran(replaced) and "J133" not in ran(replaced)


def test_extend_keys_in_the_configuration_file(tmp_path: Path) -> None:
    arm = _configured(
        tmp_path, 'select = ["J1"]\nextend-select = ["J302"]\nextend-ignore = ["J133"]\n'
    )
    _, result = run_json(arm, "--extend-ignore", "J101")
    assert "J302" in ran(result)
    assert not {"J133", "J101"} & ran(result)  # the file's and the command line's add up


@pytest.mark.parametrize("flag", ["--extend-select", "--extend-ignore"])
def test_an_unknown_rule_in_an_extend_option_names_the_option(flag: str) -> None:
    run = run_jacob(["check", SINGULAR, flag, "J9"])
    assert run.code == 2
    assert run.stderr.startswith(f"jacob: error: {flag}: no rule id starts with 'J9'"), run.stderr


def test_an_unknown_rule_in_an_extend_key_names_the_file(tmp_path: Path) -> None:
    arm = _configured(tmp_path, 'extend-ignore = ["nope"]\n')
    run = run_jacob(["check", arm])
    assert run.code == 2 and "extend-ignore" in run.stderr and "jacob.toml" in run.stderr


# --------------------------------------------------------------------------------- --statistics


def test_statistics_counts_per_rule_in_every_format(repo: Path, output_schema: dict) -> None:
    shutil.copy(NO_INERTIAL, repo / "urdf" / "hand_copy.urdf")
    code, result = run_json(repo / "urdf", *GATE)
    assert code == 1
    expected = result["summary"]["by_rule"]
    assert expected == {"J133": 2, "J302": 1}

    code, stats = run_json(repo / "urdf", *GATE, "--statistics", schema=output_schema)
    assert code == 1  # the exit code is the run's
    assert stats["statistics"] == [
        {"id": "J133", "name": "missing-inertial", "count": 2, "fixable": False},
        {"id": "J302", "name": "singular-at-neutral", "count": 1, "fixable": False},
    ]

    concise = run_jacob(["check", repo / "urdf", *GATE, "--statistics", "-F", "concise"])
    assert concise.code == 1
    lines = concise.stdout.splitlines()
    assert [line.split() for line in lines[:2]] == [
        ["2", "J133", "missing-inertial", "not", "fixable"],
        ["1", "J302", "singular-at-neutral", "not", "fixable"],
    ]
    assert "frame 'tip'" not in concise.stdout  # counts instead of the findings
    table = run_jacob(["check", repo / "urdf", *GATE, "--statistics", "-F", "table"])
    rows = [line.split() for line in table.stdout.splitlines()]
    assert ["count", "rule", "name", "fixable"] in rows
    assert ["2", "J133", "missing-inertial", "no"] in rows


def test_statistics_refuses_a_per_finding_format() -> None:
    run = run_jacob(["check", SINGULAR, "--statistics", "-F", "sarif"])
    assert run.code == 2 and "--statistics" in run.stderr and "sarif" in run.stderr


def test_a_baseline_matches_from_another_working_directory(
    repo: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Paths are relative to the baseline's directory, not to where jacob runs."""
    baseline = repo / "ci" / "base.json"
    baseline.parent.mkdir()
    monkeypatch.chdir(repo)
    run_json(Path("urdf"), *GATE, "--write-baseline", Path("ci/base.json"))
    files = sorted(entry["file"] for entry in json.loads(baseline.read_text())["findings"])
    assert files == ["../urdf/arm.urdf", "../urdf/hand.urdf"]
    monkeypatch.chdir(repo / "urdf")
    code, result = run_json(Path("."), *GATE, "--baseline", baseline)
    assert code == 0 and finding_ids(result, "baselined") == ["J133", "J302"]


def test_entries_a_run_could_not_match_are_not_unmatched(repo: Path) -> None:
    """A run on one file (pre-commit) or with --select leaves the other entries alone."""
    baseline = repo / "base.json"
    run_json(repo / "urdf", *GATE, "--write-baseline", baseline)
    code, result = run_json(repo / "urdf" / "hand.urdf", *GATE, "--baseline", baseline)
    assert code == 0 and result["summary"]["baseline_unmatched"] == 0
    assert finding_ids(result, "baselined") == ["J133"]
    code, result = run_json(repo / "urdf", "--select", "J1", "--baseline", baseline)
    assert code == 0 and result["summary"]["baseline_unmatched"] == 0
    shutil.copy(SINGULAR_FIXED, repo / "urdf" / "arm.urdf")  # fixed, and checked: unmatched
    code, result = run_json(repo / "urdf" / "arm.urdf", *GATE, "--baseline", baseline)
    assert [entry["file"] for entry in result["baseline_unmatched"]] == ["urdf/arm.urdf"]


def test_extend_lists_from_the_environment(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    arm = _configured(tmp_path, 'ignore = ["J302"]\n')
    monkeypatch.setenv("JACOB_EXTEND_IGNORE", "J133")
    _, result = run_json(arm, "--extend-ignore", "J101")
    assert not {"J302", "J133", "J101"} & ran(result)
    monkeypatch.setenv("JACOB_EXTEND_SELECT", "J9")
    run = run_jacob(["check", arm])
    assert run.code == 2
    assert run.stderr.startswith("jacob: error: JACOB_EXTEND_SELECT: no rule id starts"), run.stderr
