"""CI report formats of ``jacob check``: SARIF against the OASIS schema, stable fingerprints,
URI encoding, JUnit clocks, Markdown summaries, GitLab Code Quality and ``--output-format``."""

from __future__ import annotations

import json
import re
import shutil
import xml.etree.ElementTree as ET
from datetime import datetime
from pathlib import Path

import jsonschema
import pytest
from check_fakes import install_fake_rules
from conftest import SAMPLES, run_jacob

from jacobcli.checks.model import Finding, Location, Severity
from jacobcli.checks.registry import all_rules
from jacobcli.checks.report import CheckReport, FileResult
from jacobcli.output.doc_markdown import doc_markdown
from jacobcli.output.fingerprint import fingerprints, message_template
from jacobcli.output.report_markdown import escape, markdown_document
from jacobcli.output.report_sarif import FINGERPRINT_KEY, artifact_location
from jacobcli.output.repository import Repository, current_repository, uri_path

SARIF_SCHEMA = json.loads(
    (Path(__file__).parent / "data" / "sarif" / "sarif-schema-2.1.0.json").read_text("utf-8")
)
CI_VARIABLES = (
    "GITHUB_WORKSPACE",
    "GITHUB_SERVER_URL",
    "GITHUB_REPOSITORY",
    "GITHUB_SHA",
    "CI_PROJECT_DIR",
    "CI_PROJECT_URL",
    "CI_COMMIT_SHA",
)
ZERO_AXIS = SAMPLES / "broken" / "zero_axis.urdf"
MALFORMED = SAMPLES / "broken" / "malformed.urdf"


@pytest.fixture
def workspace(clean_env: pytest.MonkeyPatch, tmp_path: Path) -> Path:
    """A repository checkout in ``tmp_path/repo`` (the working directory), no CI variables,
    holding a broken arm under a non-ASCII name and a malformed file."""
    for name in CI_VARIABLES:
        clean_env.delenv(name, raising=False)
    repo = tmp_path / "repo"
    (repo / ".git").mkdir(parents=True)
    (repo / "urdf").mkdir()
    shutil.copy(ZERO_AXIS, repo / "urdf" / "a€b.urdf")
    shutil.copy(MALFORMED, repo / "urdf" / "malformed.urdf")
    clean_env.chdir(repo)
    return repo


def validate_sarif(document: dict) -> None:
    jsonschema.Draft4Validator(SARIF_SCHEMA).validate(document)


def check(*args: str) -> tuple[int, str, str]:
    run = run_jacob(["check", *args, "--no-config"])
    return run.code, run.stdout, run.stderr


# --- SARIF -----------------------------------------------------------------------------------


def test_vendored_schema_is_the_oasis_2_1_0_schema() -> None:
    assert SARIF_SCHEMA["id"].startswith("https://docs.oasis-open.org/sarif/sarif/v2.1.0/")
    assert "partialFingerprints" in SARIF_SCHEMA["definitions"]["result"]["properties"]
    with pytest.raises(jsonschema.ValidationError):  # the validator does reject a bad log
        validate_sarif({"version": "2.1.0", "runs": [{"tool": {}}]})


def test_real_run_validates_against_the_oasis_schema(workspace: Path) -> None:
    code, out, _ = check("urdf", "--format", "sarif")
    assert code == 1
    log = json.loads(out)
    validate_sarif(log)
    (run,) = log["runs"]
    assert run["originalUriBaseIds"]["%SRCROOT%"]["uri"] == workspace.as_uri() + "/"
    locations = {
        r["ruleId"]: r["locations"][0]["physicalLocation"]["artifactLocation"]
        for r in run["results"]
    }
    assert locations["J111"] == {"uri": "urdf/a%E2%82%ACb.urdf", "uriBaseId": "%SRCROOT%"}
    assert locations["J001"] == {"uri": "urdf/malformed.urdf", "uriBaseId": "%SRCROOT%"}
    for rule in run["tool"]["driver"]["rules"]:
        assert rule["help"]["markdown"].startswith(f"**{rule['id']} {rule['name']}**")
    (invocation,) = run["invocations"]
    assert invocation["exitCode"] == 1 and invocation["executionSuccessful"] is True
    notes = {  # what did not run is said, per file, with every rule id in the properties
        n["locations"][0]["physicalLocation"]["artifactLocation"]["uri"]: n
        for n in invocation["toolExecutionNotifications"]
    }
    malformed = notes["urdf/malformed.urdf"]
    assert "J201" in malformed["properties"]["rules"]
    assert "the file did not load" in malformed["message"]["text"]
    euro = notes["urdf/a%E2%82%ACb.urdf"]  # the model stage was not reached
    assert euro["level"] == "warning" and "J201" in euro["properties"]["rules"]


def test_non_finite_data_stays_inside_the_result_properties(
    clean_env: pytest.MonkeyPatch, monkeypatch: pytest.MonkeyPatch
) -> None:
    install_fake_rules(monkeypatch)
    monkeypatch.chdir(SAMPLES.parent)
    run = run_jacob(["check", "sample_urdfs/planar_2r.urdf", "-f", "link2", "--format", "sarif"])
    log = json.loads(run.stdout)
    validate_sarif(log)  # a top-level "non_finite" key would fail additionalProperties
    (result,) = [r for r in log["runs"][0]["results"] if r["ruleId"] == "J201"]
    assert result["properties"]["data"]["error"] is None
    assert result["properties"]["non_finite"] == ["data.error"]


def test_uris_percent_encode_utf8_bytes_per_rfc_3986(tmp_path: Path) -> None:
    assert uri_path("a€b.urdf") == "a%E2%82%ACb.urdf"
    assert uri_path("dir with space/r#1?.urdf") == "dir%20with%20space/r%231%3F.urdf"
    assert uri_path("keep-these_~.urdf") == "keep-these_~.urdf"
    repository = Repository(root=tmp_path / "repo", cwd=tmp_path / "repo" / "sub")
    assert artifact_location("x€.urdf", repository) == {
        "uri": "sub/x%E2%82%AC.urdf",
        "uriBaseId": "%SRCROOT%",
    }
    outside = artifact_location("../../other/é.urdf", repository)
    assert outside == {"uri": (tmp_path / "other" / "é.urdf").as_uri()}
    assert "%C3%A9" in outside["uri"]


def _finding(message: str, line: int | None, file: str = "urdf/arm.urdf") -> Finding:
    return Finding(
        "J303",
        "ill-conditioned-at-neutral",
        Severity.WARNING,
        message,
        Location(file, line, "link", "tool0"),
        {"frame": "tool0"},
    )


def test_fingerprints_ignore_lines_numbers_and_the_checkout(tmp_path: Path) -> None:
    assert message_template("cond 1.2e+08 > 1e6 at q=-0.5") == "cond # > # at q=#"
    first = Repository(root=tmp_path / "a", cwd=tmp_path / "a")
    second = Repository(root=tmp_path / "b", cwd=tmp_path / "b" / "urdf")

    def one(finding: Finding, repository: Repository) -> str:
        (value,) = fingerprints([finding], lambda f: repository.shown(f.location.file))
        return value

    base = one(_finding("condition number 1.5e+08 above 1e+06", 12), first)
    moved = _finding("condition number 3.1e+08 above 1e+06", 40, file="arm.urdf")
    assert one(moved, second) == base  # other line, other value, other checkout: same problem
    assert one(_finding("condition number 1.5e+08 above 1e+06", 12, "urdf/b.urdf"), first) != base
    other_rule = _finding("condition number 1.5e+08 above 1e+06", 12)._replace(rule_id="J302")
    assert one(other_rule, first) != base
    twice = fingerprints([_finding("x", 1), _finding("x", 1)], lambda f: f.location.file)
    assert len(set(twice)) == 2  # duplicates are told apart, in order


def test_sarif_fingerprints_are_the_same_in_two_checkouts_and_runs(
    workspace: Path, tmp_path: Path, clean_env: pytest.MonkeyPatch
) -> None:
    def prints() -> dict[str, str]:
        log = json.loads(check("urdf", "--format", "sarif")[1])
        return {
            r["ruleId"]: r["partialFingerprints"][FINGERPRINT_KEY]
            for r in log["runs"][0]["results"]
        }

    here = prints()
    assert prints() == here
    copy = tmp_path / "elsewhere" / "checkout"
    shutil.copytree(workspace, copy)
    clean_env.chdir(copy)
    assert prints() == here
    assert all(re.fullmatch(r"[0-9a-f]{64}", value) for value in here.values())


def test_rule_help_markdown_fences_the_samples() -> None:
    rule = next(r for r in all_rules() if r.id == "J112")
    markdown = doc_markdown(rule.doc)
    assert "**What:** `|axis|` differs from 1" in markdown
    assert '**Failing:**\n\n```xml\n<axis xyz="0 0 2"/>\n```' in markdown
    assert "``|axis|``" not in markdown and "::" not in markdown
    for rule in all_rules():
        text = doc_markdown(rule.doc)
        assert text.count("```") % 2 == 0, rule.id


# --- JUnit ----------------------------------------------------------------------------------


def test_junit_has_times_timestamps_and_a_class_per_file(workspace: Path) -> None:
    _, out, _ = check("urdf", "--format", "junit")
    root = ET.fromstring(out.encode())
    suites = root.findall("testsuite")
    assert [s.get("name") for s in suites] == ["urdf/a€b.urdf", "urdf/malformed.urdf"]
    total = sum(float(s.get("time")) for s in suites)  # each rounded to a millisecond
    assert float(root.get("time")) == pytest.approx(total, abs=0.0005 * (len(suites) + 1))
    for suite in suites:
        assert float(suite.get("time")) > 0
        stamp = datetime.fromisoformat(suite.get("timestamp"))
        assert stamp.tzinfo is None and abs((datetime.utcnow() - stamp).total_seconds()) < 3600
        assert {case.get("classname") for case in suite} == {suite.get("name")}


# --- Markdown -------------------------------------------------------------------------------


def test_markdown_links_lines_on_github(workspace: Path, clean_env: pytest.MonkeyPatch) -> None:
    clean_env.setenv("GITHUB_WORKSPACE", str(workspace))
    clean_env.setenv("GITHUB_SERVER_URL", "https://github.example")
    clean_env.setenv("GITHUB_REPOSITORY", "team/robots")
    clean_env.setenv("GITHUB_SHA", "0123abc")
    clean_env.chdir(workspace / "urdf")
    code, out, _ = check(".", "--format", "markdown")
    assert code == 1
    assert out.startswith("## ❌ jacob check: Found 2 errors")
    blob = "https://github.example/team/robots/blob/0123abc/urdf"
    assert f"#### [urdf/a€b\\.urdf]({blob}/a%E2%82%ACb.urdf) (1 finding)" not in out  # . plain
    assert f"#### [urdf/a€b.urdf]({blob}/a%E2%82%ACb.urdf) (1 finding)" in out
    assert f"| [32]({blob}/a%E2%82%ACb.urdf#L32) | 🔴 error | `J111` zero-axis |" in out
    assert f"| [27]({blob}/malformed.urdf#L27) |" in out
    assert "| Files checked | 2 |" in out and "| Errors | 2 |" in out


def test_markdown_without_a_repository_url_has_plain_paths(workspace: Path) -> None:
    _, out, _ = check("urdf", "--format", "markdown")
    assert "](" not in out
    assert "#### urdf/a€b.urdf (1 finding)" in out
    assert "| 32 | 🔴 error | `J111` zero-axis |" in out
    assert "### Rules that did not run" in out and "urdf/malformed.urdf" in out


def test_markdown_escapes_what_the_robot_wrote() -> None:
    hostile = "x|y <img src=1> *b* [l](http://e.vil) @team `c` $m$ ~~s~~\nnext\x1b[2J"
    assert escape(hostile) == (
        "x\\|y &lt;img src=1&gt; \\*b\\* \\[l\\](http:\\/\\/e.vil) \\@team \\`c\\` \\$m\\$ "
        "\\~\\~s\\~\\~\\\\nnext\\\\x1b\\[2J"
    )
    rule = next(r for r in all_rules() if r.id == "J111")
    finding = Finding(
        rule.id, rule.name, rule.severity, hostile, Location(f"a|{hostile}.urdf", 3, "joint", "j|1")
    )
    report = CheckReport((FileResult(finding.location.file, (finding,)),), (rule,))
    text = markdown_document(report, Repository(Path("/r"), Path("/r"), "https://h/o/r/blob/s"))
    row = next(line for line in text.splitlines() if line.startswith("| [3]("))
    assert len(re.findall(r"(?<!\\)\|", row)) == 5  # four cells: no injected column
    assert "<img" not in text and "\n- " not in text and "@team" not in text.replace("\\@", "")


# --- GitLab Code Quality --------------------------------------------------------------------


def test_gitlab_code_quality_issues(workspace: Path, clean_env: pytest.MonkeyPatch) -> None:
    clean_env.setenv("CI_PROJECT_DIR", str(workspace))
    clean_env.chdir(workspace / "urdf")
    code, out, _ = check(".", "--format", "gitlab")
    issues = json.loads(out)
    assert code == 1 and len(issues) == 2
    by_rule = {issue["check_name"].split()[0]: issue for issue in issues}
    assert by_rule["J111"]["check_name"] == "J111 zero-axis"
    assert by_rule["J111"]["location"] == {"path": "urdf/a€b.urdf", "lines": {"begin": 32}}
    assert by_rule["J001"]["location"]["path"] == "urdf/malformed.urdf"
    assert {issue["severity"] for issue in issues} == {"major"}
    assert "'joint2'" in by_rule["J111"]["description"]
    assert len({issue["fingerprint"] for issue in issues}) == 2
    assert json.loads(check(".", "--format", "gitlab")[1]) == issues  # stable across runs


def test_gitlab_severities_and_unknown_lines() -> None:
    from jacobcli.output.report_gitlab import gitlab_document

    rules = {r.id: r for r in all_rules()}
    found = tuple(
        Finding(i, rules[i].name, severity, "m", Location("r.urdf", None))
        for i, severity in (("J112", Severity.WARNING), ("J303", Severity.INFO))
    )
    report = CheckReport((FileResult("r.urdf", found),), tuple(rules[f.rule_id] for f in found))
    issues = gitlab_document(report, Repository(Path("/w"), Path("/w")))
    assert [i["severity"] for i in issues] == ["minor", "info"]
    assert [i["location"]["lines"]["begin"] for i in issues] == [1, 1]


# --- Several reports from one run -----------------------------------------------------------


def test_one_run_writes_several_reports(workspace: Path, tmp_path: Path) -> None:
    sarif, junit, summary = tmp_path / "j.sarif", tmp_path / "j.xml", tmp_path / "s.md"
    code, out, err = check(
        "urdf",
        "--format",
        "github",
        "--output-format",
        f"sarif:{sarif}",
        "--output-format",
        f"junit:{junit}",
        "--output-format",
        f"markdown:{summary}",
    )
    assert code == 1
    assert out.startswith("::error file=urdf/a€b.urdf,line=32,title=J111 zero-axis::")
    validate_sarif(json.loads(sarif.read_text("utf-8")))
    assert len(ET.parse(junit).getroot().findall("testsuite")) == 2
    assert summary.read_text("utf-8").startswith("## ❌ jacob check:")
    for path in (sarif, junit, summary):
        assert f"written to {path}" in err


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("sarif", "expects FORMAT:PATH"),
        ("pdf:x.pdf", "the format must be one of"),
        ("sarif:/no/such/dir/x.sarif", "no directory /no/such/dir"),
    ],
)
def test_output_format_usage_errors_exit_2_before_checking(
    workspace: Path, spec: str, message: str
) -> None:
    code, out, err = check("urdf", "--output-format", spec)
    assert code == 2 and out == ""
    assert message in err and err.count("\n") == 1


def test_repository_root_from_ci_variables_git_or_cwd(tmp_path: Path) -> None:
    (tmp_path / "repo" / ".git").mkdir(parents=True)
    inner = tmp_path / "repo" / "a" / "b"
    inner.mkdir(parents=True)
    assert current_repository({}, inner).root == tmp_path / "repo"
    assert current_repository({"CI_PROJECT_DIR": str(tmp_path)}, inner).root == tmp_path
    assert current_repository({}, tmp_path).root == tmp_path  # no .git: the working directory
    gitlab = current_repository({"CI_PROJECT_URL": "https://gl/g/p", "CI_COMMIT_SHA": "9f"}, inner)
    assert gitlab.link("x.urdf", 4) == "https://gl/g/p/-/blob/9f/a/b/x.urdf#L4"
    assert gitlab.link("-", 4) is None
