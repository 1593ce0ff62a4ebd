"""Inline suppressions (``<!-- jacob: ignore[...] -->``) and J011, end to end (``jacob check``).

The robot is the J302 failing sample (a planar 3R arm stretched out at q = 0: frame ``tip`` is
singular at neutral, reported on the line of ``<link name="tip"/>``). ``--severity J302=error``
makes that finding fail the gate, so every test can see whether a suppression changed the
outcome, not just the listing.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from conftest import run_jacob, validate_output
from rules_support import RULE_SAMPLES

pytestmark = pytest.mark.usefixtures("clean_env")

SINGULAR = RULE_SAMPLES / "J302_singular-at-neutral_fail.urdf"
MISSING_LINK = RULE_SAMPLES / "J104_missing-link_fail.urdf"
TIP = '<link name="tip"/>'
FAILING_J302 = ("--severity", "J302=error", "--select", "J1,J302,J011")


def robot(tmp_path: Path, *, before: str = "", same_line: str = "", top: str = "") -> Path:
    """The J302 sample with ``before`` on the line before the tip link, ``same_line`` after it
    on its line, and ``top`` as the first line inside ``<robot>``."""
    lines = SINGULAR.read_text(encoding="utf-8").replace("<!-- defect -->", "").splitlines()
    out = []
    for line in lines:
        if TIP in line:
            if before:
                out.append("  " + before)
            line = line.rstrip() + (" " + same_line if same_line else "")
        out.append(line)
        if line.startswith("<robot") and top:
            out.append("  " + top)
    path = tmp_path / "arm.urdf"
    path.write_text("\n".join(out) + "\n", encoding="utf-8")
    return path


def check(path: Path, *args: str, schema: dict | None = None) -> tuple[int, dict[str, Any]]:
    run = run_jacob(["check", str(path), *args, "--format", "json"])
    assert run.code in (0, 1), run.stderr
    document = json.loads(run.stdout)
    if schema is not None:
        validate_output(document, schema)
    return run.code, document["result"]


def ids(result: dict[str, Any], key: str = "findings") -> list[str]:
    return [f["id"] for file in result["files"] for f in file[key]]


def test_the_unsuppressed_robot_fails(tmp_path: Path) -> None:
    code, result = check(robot(tmp_path), *FAILING_J302)
    assert code == 1 and ids(result) == ["J302"]
    assert result["summary"]["suppressed"] == 0


@pytest.mark.parametrize(
    "where",
    [
        {"before": "<!-- jacob: ignore[J302] -->"},
        {"same_line": "<!-- jacob: ignore[J302] -->"},
        {"before": "<!-- jacob: ignore[J133, singular-at-neutral] -->"},
        {"before": "<!-- jacob: ignore[J3] -->"},
        {"top": "<!-- jacob: ignore-file[J302] -->"},
    ],
    ids=["line-before", "same-line", "name-in-a-list", "prefix", "whole-file"],
)
def test_a_suppression_hides_the_finding_and_the_gate_passes(
    tmp_path: Path, where: dict[str, str], output_schema: dict
) -> None:
    code, result = check(robot(tmp_path, **where), *FAILING_J302, schema=output_schema)
    assert code == 0
    assert "J302" not in ids(result)
    assert ids(result, "suppressed") == ["J302"]
    assert result["summary"]["suppressed"] == 1
    assert result["summary"]["errors"] == 0
    suppressed = result["files"][0]["suppressed"][0]
    assert suppressed["location"]["name"] == "tip"


def test_a_comment_two_lines_above_suppresses_nothing_and_is_reported(tmp_path: Path) -> None:
    path = robot(tmp_path, before="<!-- jacob: ignore[J302] -->\n")
    code, result = check(path, *FAILING_J302)
    assert code == 1 and sorted(ids(result)) == ["J011", "J302"]
    unused = next(f for f in result["files"][0]["findings"] if f["id"] == "J011")
    assert unused["severity"] == "warning"
    comment_line = path.read_text().splitlines().index("  <!-- jacob: ignore[J302] -->") + 1
    assert unused["location"]["line"] == comment_line
    assert "unused suppression ignore[J302]" in unused["message"]


def test_each_unused_id_of_a_list_is_reported(tmp_path: Path) -> None:
    path = robot(tmp_path, before="<!-- jacob: ignore[J302, J133] -->")
    code, result = check(path, *FAILING_J302)
    assert code == 0  # J302 suppressed; J011 is a warning
    j011 = [f for f in result["files"][0]["findings"] if f["id"] == "J011"]
    assert [f["data"]["selector"] for f in j011] == ["J133"]
    strict = run_jacob(["check", str(path), *FAILING_J302, "--fail-on", "warning"])
    assert strict.code == 1, strict.stdout
    assert "J011" in strict.stdout


def test_an_unused_suppression_of_a_rule_that_did_not_run_is_not_reported(
    tmp_path: Path,
) -> None:
    path = robot(tmp_path, before="<!-- jacob: ignore[J302] -->")
    code, result = check(path, "--select", "J1,J011")
    assert code == 0 and ids(result) == [] and ids(result, "suppressed") == []


def test_an_unknown_rule_id_and_a_malformed_comment_are_reported(tmp_path: Path) -> None:
    path = robot(tmp_path, before="<!-- jacob: ignore[J999] -->", top="<!-- jacob: ignore J302 -->")
    code, result = check(path, *FAILING_J302)
    assert code == 1  # nothing was suppressed: J302 still fails
    messages = [f["message"] for f in result["files"][0]["findings"] if f["id"] == "J011"]
    assert len(messages) == 2
    assert any("unknown rule id 'J999'" in m for m in messages)
    assert any("expected ignore[RULES] or ignore-file[RULES]" in m for m in messages)
    assert result["summary"]["suppressed"] == 0


def test_ignore_j011_turns_the_reports_off(tmp_path: Path) -> None:
    path = robot(tmp_path, before="<!-- jacob: ignore[J999] -->")
    with_j011 = check(path, "--select", "J1,J302,J011")[1]
    assert sorted(ids(with_j011)) == ["J011", "J302"]
    code, result = check(path, "--select", "J1,J302,J011", "--ignore", "J011")
    assert code == 0 and ids(result) == ["J302"]


def _missing_link(tmp_path: Path, comment: str) -> Path:
    text = MISSING_LINK.read_text(encoding="utf-8")
    path = tmp_path / "missing.urdf"
    path.write_text(text.replace("<robot", comment + "\n<robot", 1), encoding="utf-8")
    return path


def test_suppressing_an_error_that_stops_the_model_still_reports_rules_not_run(
    tmp_path: Path,
) -> None:
    """A suppressed J104 keeps the model from building: J010 says the model rules did not run."""
    path = _missing_link(tmp_path, "<!-- jacob: ignore-file[J104] -->")
    code, result = check(path)
    assert code == 1
    assert "J104" in ids(result, "suppressed")
    assert "J010" in ids(result)
    assert result["summary"]["complete"] is False


@pytest.mark.parametrize("rule", ["J010", "rules-not-run", "J009", "J011"])
def test_rules_not_run_internal_error_and_j011_cannot_be_suppressed(
    tmp_path: Path, rule: str
) -> None:
    path = _missing_link(tmp_path, f"<!-- jacob: ignore-file[{rule}] -->")
    code, result = check(path, "--ignore", "J104")
    assert code == 1
    assert "J010" in ids(result)
    assert ids(result, "suppressed") == []
    j011 = [f["message"] for f in result["files"][0]["findings"] if f["id"] == "J011"]
    assert len(j011) == 1 and "cannot be suppressed" in j011[0], j011


def test_in_xacro_the_comment_is_read_where_the_finding_is_located(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The tip link is written by a macro in an include: the include's comment counts, a
    comment at the same line number of the top file does not."""
    text = SINGULAR.read_text(encoding="utf-8")
    body = text[text.index("<robot") :].replace(
        '<robot name="planar_3r">',
        '<robot name="planar_3r" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <xacro:include filename="parts.xacro"/>',
    )
    body = body.replace(TIP + "  <!-- defect -->", "<xacro:tip_link/>")
    (tmp_path / "arm.urdf.xacro").write_text('<?xml version="1.0"?>\n' + body, encoding="utf-8")

    def parts(comment: str) -> None:
        (tmp_path / "parts.xacro").write_text(
            '<?xml version="1.0"?>\n<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
            f'  <xacro:macro name="tip_link">\n    {comment}\n    {TIP}\n  </xacro:macro>\n'
            "</robot>\n",
            encoding="utf-8",
        )

    monkeypatch.chdir(tmp_path)
    parts("<!-- jacob: ignore[J302] -->")
    code, result = check(Path("arm.urdf.xacro"), *FAILING_J302)
    assert code == 0, result["files"][0]["findings"]
    [suppressed] = result["files"][0]["suppressed"]
    assert suppressed["location"]["file"] == "parts.xacro"
    assert suppressed["location"]["line"] == 5

    parts("<!-- no suppression here -->")
    top = (tmp_path / "arm.urdf.xacro").read_text(encoding="utf-8").splitlines()
    top.insert(3, "  <!-- jacob: ignore[J302] -->")  # line 4 of the top file: not the include
    (tmp_path / "arm.urdf.xacro").write_text("\n".join(top) + "\n", encoding="utf-8")
    code, result = check(Path("arm.urdf.xacro"), *FAILING_J302)
    assert code == 1
    where = {f["id"]: f["location"] for f in result["files"][0]["findings"]}
    assert sorted(where) == ["J011", "J302"]  # the top file's comment covered nothing
    assert where["J302"]["file"] == "parts.xacro"
    assert (where["J011"]["file"], where["J011"]["line"]) == ("arm.urdf.xacro", 4)


def test_a_shared_include_is_judged_only_where_it_wrote_this_robot(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A suppression before a macro this robot does not call is not unused here; one before
    the macro it calls, covering nothing, is."""
    text = SINGULAR.read_text(encoding="utf-8")
    body = text[text.index("<robot") :].replace(
        '<robot name="planar_3r">',
        '<robot name="planar_3r" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <xacro:include filename="parts.xacro"/>',
    )
    body = body.replace(TIP + "  <!-- defect -->", "<xacro:tip_link/>")
    (tmp_path / "arm.urdf.xacro").write_text('<?xml version="1.0"?>\n' + body, encoding="utf-8")
    (tmp_path / "parts.xacro").write_text(
        '<?xml version="1.0"?>\n<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <xacro:macro name="tip_link">\n    <!-- jacob: ignore[J133] -->\n'
        f"    {TIP}\n  </xacro:macro>\n"
        '  <xacro:macro name="other_tool">\n    <!-- jacob: ignore[J302] -->\n'
        '    <link name="tool"/>\n  </xacro:macro>\n'
        "  <!-- jacob: ignore-file[J101] -->\n</robot>\n",
        encoding="utf-8",
    )
    monkeypatch.chdir(tmp_path)
    code, result = check(Path("arm.urdf.xacro"), "--select", "J1,J302,J011")
    assert code == 0 and sorted(f["id"] for f in result["files"][0]["findings"]) == ["J011", "J302"]
    j011 = [
        (f["location"]["file"], f["location"]["line"], f["data"]["selector"])
        for f in result["files"][0]["findings"]
        if f["id"] == "J011"
    ]
    assert j011 == [("parts.xacro", 4, "J133")]


def test_the_summary_line_counts_suppressed_findings(tmp_path: Path) -> None:
    path = robot(tmp_path, before="<!-- jacob: ignore[J302] -->")
    run = run_jacob(["check", str(path), *FAILING_J302, "--format", "concise"])
    assert run.code == 0
    assert "1 suppressed" in run.stdout.splitlines()[-1]
    assert "J302" not in run.stdout.replace("J302=error", "")
