r"""The text policy, format by format, on the hostile-names corpus (``tests/hostile/names.py``).

Every ``jacob check`` format is written from one run of the corpus (``--output-format``) and
checked for what its readers need: JSON and GitLab Code Quality are UTF-8 and parse, with the
names exact (a byte that is not UTF-8 as ``\xff``); SARIF validates against the vendored OASIS
2.1.0 schema and its URIs are RFC 3986, percent-encoding the file names' bytes; JUnit parses
and validates against jacob's stated dialect (``tests/data/junit``); tables, ``concise``,
GitHub annotations and Markdown keep one record per line and show no control, format,
separator or noncharacter code point raw. Streams that cannot encode (``PYTHONIOENCODING=ascii``,
``LANG=C``) get the same documents, escaped.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import unicodedata
import urllib.parse
from pathlib import Path

import jsonschema
import pytest
from conftest import run_jacob, validate_output
from hostile.names import FILE_NAMES, HostileTree, write_tree
from lxml import etree

from jacobcli.checks.registry import all_rules

DATA = Path(__file__).parent / "data"
SARIF_SCHEMA = json.loads((DATA / "sarif" / "sarif-schema-2.1.0.json").read_text("utf-8"))
JUNIT_SCHEMA = etree.XMLSchema(etree.parse(str(DATA / "junit" / "jacob-junit.xsd")))
JACOB = Path(sys.executable).with_name("jacob")
FORMATS = ("table", "concise", "json", "junit", "github", "sarif", "markdown", "gitlab")
RFC3986_PATH = re.compile(r"(?:[A-Za-z0-9\-._~!$&'()*+,;=:@/]|%[0-9A-F]{2})*")
"""An RFC 3986 path (``pchar`` and ``/``): what a relative SARIF ``uri`` may hold."""
FINDING_LINE = re.compile(r": J\d{3} \[(?:error|warning|info)\] ")
HANG_GUARD = 120 * float(os.environ.get("JACOB_TEST_TIME_FACTOR", "1"))


def shown(path: bytes) -> str:
    r"""A file name as JSON must hold it: exact Unicode, a byte that is not UTF-8 as ``\xff``."""
    return path.decode("utf-8", "backslashreplace")


def raw_unsafe(text: str) -> list[str]:
    """The code points no human output may print raw (newline excepted: records are split on
    it): controls, format characters, surrogates, line/paragraph separators, noncharacters."""
    return [
        char
        for char in text
        if char != "\n"
        and (
            unicodedata.category(char) in {"Cc", "Cf", "Cs", "Zl", "Zp"}
            or 0xFDD0 <= ord(char) <= 0xFDEF
            or ord(char) & 0xFFFE == 0xFFFE
        )
    ]


def strings(value: object) -> list[str]:
    """Every string in a parsed JSON document, keys included."""
    if isinstance(value, str):
        return [value]
    if isinstance(value, dict):
        return [s for key, item in value.items() for s in (key, *strings(item))]
    if isinstance(value, list):
        return [s for item in value for s in strings(item)]
    return []


def uris(value: object) -> list[str]:
    """Every ``uri`` value in a SARIF log."""
    if isinstance(value, dict):
        own = [value["uri"]] if isinstance(value.get("uri"), str) else []
        return own + [u for item in value.values() for u in uris(item)]
    if isinstance(value, list):
        return [u for item in value for u in uris(item)]
    return []


@pytest.fixture(scope="module")
def corpus(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, HostileTree]:
    """The corpus tree in a fresh directory."""
    root = tmp_path_factory.mktemp("names")
    return root, write_tree(root)


@pytest.fixture(scope="module")
def reports(corpus: tuple[Path, HostileTree]) -> dict[str, bytes]:
    """Every format of one ``check`` run over the corpus, as the bytes written to its file."""
    root, tree = corpus
    previous = Path.cwd()
    os.chdir(root)
    try:
        extra = [f"--output-format={name}:{root / ('report.' + name)}" for name in FORMATS]
        run = run_jacob(["check", tree.directory, "--no-config", "--color=never", *extra])
    finally:
        os.chdir(previous)
    assert run.code == 1, run.stderr
    assert "Traceback" not in run.stderr
    return {name: (root / f"report.{name}").read_bytes() for name in FORMATS}


@pytest.fixture(scope="module")
def document(reports: dict[str, bytes]) -> dict:
    """The JSON report, parsed from strict UTF-8."""
    return json.loads(reports["json"].decode("utf-8"))


def findings_of(document: dict) -> list[dict]:
    return [f for entry in document["result"]["files"] for f in entry["findings"]]


def test_the_corpus_is_on_disk_with_its_exact_names(corpus: tuple[Path, HostileTree]) -> None:
    root, tree = corpus
    on_disk = set(os.listdir(os.fsencode(root / tree.directory)))
    assert on_disk == set(FILE_NAMES)


def test_json_is_utf8_and_keeps_every_name_exactly(document: dict, corpus, output_schema) -> None:
    _, tree = corpus
    validate_output(document, output_schema)
    paths = [entry["path"] for entry in document["result"]["files"]]
    assert sorted(paths) == sorted(shown(path) for path in tree.files)
    assert "hostile/bad\\xff\\xfe.urdf" in paths and "hostile/new\nline.urdf" in paths
    for text in strings(document):
        text.encode("utf-8")  # no lone surrogate: every string is Unicode
    names = {f["location"].get("name") for f in findings_of(document)}
    assert {"j\ntwo", "j\u202etwo", "l\u0085ink", "j::error::two"} <= names
    assert len(findings_of(document)) >= len(FILE_NAMES)


def test_gitlab_code_quality_is_utf8_json_with_exact_paths(reports, document) -> None:
    issues = json.loads(reports["gitlab"].decode("utf-8"))
    expected = {f["location"]["file"] for f in findings_of(document)}
    assert {issue["location"]["path"] for issue in issues} == expected
    assert len({issue["fingerprint"] for issue in issues}) == len(issues)


def test_sarif_validates_and_its_uris_are_rfc3986_of_the_name_bytes(reports, corpus) -> None:
    _, tree = corpus
    log = json.loads(reports["sarif"].decode("utf-8"))
    jsonschema.Draft4Validator(SARIF_SCHEMA).validate(log)
    relative = set()
    for uri in uris(log):
        parsed = urllib.parse.urlsplit(uri)
        assert RFC3986_PATH.fullmatch(parsed.path), uri
        assert not parsed.query and not parsed.fragment, uri
        if not parsed.scheme:
            relative.add(urllib.parse.unquote_to_bytes(uri))
    assert relative == set(tree.files[:-2])  # the files with results
    assert "hostile/caf%C3%A9.urdf" in uris(log) and "hostile/bad%FF%FE.urdf" in uris(log)


def test_junit_parses_and_validates_against_the_stated_dialect(reports, corpus) -> None:
    _, tree = corpus
    root = etree.fromstring(reports["junit"], etree.XMLParser(resolve_entities=False))
    JUNIT_SCHEMA.assertValid(root)
    suites = root.findall("testsuite")
    assert len(suites) == len(tree.files)
    files = {suite.get("file") for suite in suites}
    assert {"hostile/caf\u00e9.urdf", "hostile/xml\"<&>'.urdf", "hostile/back\\slash.urdf"} <= files
    for text in [
        *files,
        *(e.text or "" for e in root.iter()),
        *(m for e in root.iter() for m in e.attrib.values()),
    ]:
        assert not raw_unsafe(text), ascii(text)
    assert int(root.get("failures")) > 0


def test_junit_dialect_schema_rejects_what_junit_10_rejects() -> None:
    suite = '<testsuite name="f" tests="0" failures="0" errors="0" skipped="0" time="0.000" '
    suite += 'timestamp="2026-01-01T00:00:00" file="f"'
    head = '<testsuites name="j" tests="0" failures="0" errors="0" time="0.000">'
    good = f"{head}{suite}/></testsuites>"
    assert JUNIT_SCHEMA.validate(etree.fromstring(good))
    for bad in (
        good.replace('time="0.000">', 'time="0.000" skipped="0">'),  # skipped on testsuites
        good.replace(
            "/></testsuites>",
            '><testcase name="c" classname="f" file="f"/></testsuite></testsuites>',
        ),
    ):
        assert not JUNIT_SCHEMA.validate(etree.fromstring(bad))


def _human_lines(data: bytes) -> list[str]:
    text = data.decode("utf-8")
    assert text.endswith("\n")
    lines = text[:-1].split("\n")
    for line in lines:
        assert not raw_unsafe(line), ascii(line)
    return lines


def test_concise_is_one_line_per_finding(reports, document) -> None:
    lines = _human_lines(reports["concise"])
    records = [line for line in lines if FINDING_LINE.search(line)]
    assert len(records) == len(findings_of(document))
    assert all(line.startswith("hostile/") for line in lines[:-1])


def test_github_annotations_are_one_command_per_line(reports, document) -> None:
    lines = _human_lines(reports["github"])
    commands = [line for line in lines if line.startswith("::")]
    others = [line for line in lines if not line.startswith("::")]
    assert len(others) == 2 and others[0].startswith("jacob: GitHub shows 10 error")
    annotations = 0
    for line in commands:
        match = re.fullmatch(r"::(error|warning|notice) ([^:]*)::(.*)", line)
        assert match, line
        properties = dict(item.split("=", 1) for item in match.group(2).split(","))
        assert set(properties) <= {"file", "line", "title"}
        assert properties["file"].startswith("hostile/")
        annotations += bool(re.match(r"J\d{3} ", properties["title"]))
    assert annotations == len(findings_of(document))


def test_table_keeps_one_row_per_finding_off_a_terminal(reports, document) -> None:
    lines = _human_lines(reports["table"])
    rows = [line for line in lines if re.match(r"\s*(\d+|-)\s+J\d{3} ", line)]
    assert len(rows) == len(findings_of(document))
    headers = [line for line in lines if line.startswith(("hostile/", "ok hostile/"))]
    assert len(headers) == len(FILE_NAMES) - sum(1 for line in lines if "incomplete" in line)


def test_table_rows_do_not_wrap_at_narrow_columns(corpus, reports, clean_env) -> None:
    root, tree = corpus
    clean_env.setenv("COLUMNS", "40")
    clean_env.chdir(root)
    run = run_jacob(["check", tree.directory, "--no-config", "-F", "table", "--color=never"])
    narrow = run.stdout.split("\n")
    wide = reports["table"].decode("utf-8").split("\n")
    assert [line.rstrip() for line in narrow] == [line.rstrip() for line in wide]
    assert max(len(line) for line in narrow) > 40


def test_markdown_keeps_table_rows_whole(reports) -> None:
    """Every row of a Markdown table has its table's number of cells (unescaped pipes)."""
    lines = _human_lines(reports["markdown"])
    tables: list[list[str]] = []
    for previous, line in zip(["", *lines], lines, strict=False):
        if line.startswith("|"):
            if not previous.startswith("|"):
                tables.append([])
            tables[-1].append(line)
    assert len(tables) >= 2
    for rows in tables:
        widths = {len(re.findall(r"(?<!\\)\|", re.sub(r"\\\\", "", row))) for row in rows}
        assert len(widths) == 1, rows


def _subprocess_check(root: Path, directory: str, name: str, env: dict[str, str]) -> bytes:
    environment = {k: v for k, v in os.environ.items() if not k.startswith(("JACOB_", "LC_"))}
    environment.pop("PYTHONIOENCODING", None)
    environment.pop("PYTHONUTF8", None)
    environment.update(env)
    done = subprocess.run(
        [str(JACOB), "check", directory, "--no-config", "-F", name, "--color=never"],
        cwd=root,
        env=environment,
        capture_output=True,
        timeout=HANG_GUARD,
    )
    assert done.returncode == 1, done.stderr.decode("utf-8", "replace")
    assert b"Traceback" not in done.stderr
    done.stderr.decode("ascii" if env.get("PYTHONIOENCODING") == "ascii" else "utf-8")
    return done.stdout


@pytest.mark.parametrize("name", FORMATS)
def test_an_ascii_stream_gets_every_format_escaped_and_valid(name: str, corpus) -> None:
    root, tree = corpus
    data = _subprocess_check(root, tree.directory, name, {"PYTHONIOENCODING": "ascii"})
    text = data.decode("ascii")  # not one byte the stream could not encode
    if name in ("json", "sarif", "gitlab"):
        parsed = json.loads(text)
        if name == "sarif":
            jsonschema.Draft4Validator(SARIF_SCHEMA).validate(parsed)
        if name == "json":
            paths = {entry["path"] for entry in parsed["result"]["files"]}
            assert paths == {shown(path) for path in tree.files}  # exact, as JSON escapes
    elif name == "junit":
        root_element = etree.fromstring(data)
        JUNIT_SCHEMA.assertValid(root_element)
        assert "hostile/caf\u00e9.urdf" in {s.get("file") for s in root_element}
    else:
        _human_lines(data)
        assert "caf\\u00e9" in text or "caf\\xe9" in text or "caf%C3%A9" in text


@pytest.mark.parametrize("name", ("concise", "junit"))
def test_the_c_locale_writes_valid_documents(name: str, corpus) -> None:
    root, tree = corpus
    data = _subprocess_check(root, tree.directory, name, {"LANG": "C", "LC_ALL": "C"})
    if name in ("json", "sarif"):
        json.loads(data.decode("utf-8"))
    elif name == "junit":
        JUNIT_SCHEMA.assertValid(etree.fromstring(data))
    else:
        _human_lines(data)


def test_every_rule_name_is_plain_ascii() -> None:
    """Rule ids and names reach every format unescaped: they are the tool's own ASCII words."""
    for rule in all_rules():
        assert re.fullmatch(r"J\d{3}", rule.id) and re.fullmatch(r"[a-z0-9-]+", rule.name)


def test_report_paths_on_stderr_stay_on_one_line(corpus, clean_env) -> None:
    root, tree = corpus
    clean_env.chdir(root)
    target, extra = root / "out\n1.sarif", root / "out\u202e2.json"
    args = ["check", tree.directory, "--no-config", "-F", "sarif", "-o", target]
    run = run_jacob([*args, f"--output-format=json:{extra}"])
    assert run.code == 1
    lines = run.stderr.rstrip("\n").split("\n")
    assert len(lines) == 2, run.stderr
    assert "out\\n1.sarif" in run.stderr and "out\\u202e2.json" in run.stderr
    assert not raw_unsafe(run.stderr.replace("\n", ""))
    for written in (target, extra):
        json.loads(written.read_text("utf-8"))


@pytest.mark.parametrize(
    "command",
    [["inspect"], ["inspect", "-F", "json"], ["inspect", "--format", "dot"], ["svd", "-F", "json"]],
)
def test_other_commands_on_an_ascii_stream(command: list[str], corpus) -> None:
    """A robot whose names hold a tag character and bidi isolates, in a file whose name is not
    UTF-8: ASCII out, JSON with the names exact, text with them escaped."""
    root, tree = corpus
    source = root / os.fsdecode(tree.files[-1])
    copy = os.fsdecode(os.fsencode(root) + b"/arm\xff\n.urdf")
    Path(copy).write_bytes(source.read_bytes())
    environment = {k: v for k, v in os.environ.items() if not k.startswith(("JACOB_", "LC_"))}
    environment["PYTHONIOENCODING"] = "ascii"
    done = subprocess.run(
        [str(JACOB), *command, copy],
        cwd=root,
        env=environment,
        capture_output=True,
        timeout=HANG_GUARD,
    )
    assert done.returncode == 0, done.stderr
    text, errors = done.stdout.decode("ascii"), done.stderr.decode("ascii")
    assert "Traceback" not in errors
    if "json" in command:
        document = json.loads(text)
        if command[0] == "inspect":
            assert "l\u2066ink\u2069" in strings(document)
        assert any(s.endswith("arm\\xff\n.urdf") for s in strings(document))
    else:
        assert "\\u2066" in text and not raw_unsafe(text.replace("\n", ""))
