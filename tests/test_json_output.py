"""Machine and human output: the JSON envelope and schema, strict JSON, colour, escaping."""

from __future__ import annotations

import io
import json
import math
import re
import unicodedata

import jsonschema
import numpy as np
import pytest
from conftest import SAMPLES, hang_guard, validate_output
from hypothesis import given, settings
from hypothesis import strategies as st

from jacobcli.output.console import make_console
from jacobcli.output.jsonable import (
    JsonObjectStream,
    JsonStream,
    dumps_strict,
    labelled_matrix,
    to_jsonable,
    write_json,
)
from jacobcli.output.text import plain, safe

pytestmark = pytest.mark.usefixtures("clean_env")  # no NO_COLOR, JACOB_*, ROS paths

PLANAR = SAMPLES / "planar_2r.urdf"
ENVELOPE_KEYS = {
    "schema_version",
    "tool",
    "command",
    "input",
    "model",
    "frame",
    "reference",
    "row_order",
    "q",
    "warnings",
    "settings",
    "result",
}


@pytest.mark.parametrize(
    "args",
    [
        [PLANAR, "--frame", "tip"],
        [PLANAR],
        [PLANAR, "--tree", "--frames"],
        [SAMPLES / "continuous_wheel.urdf", "--frame", "tool", "--samples", "2", "-r", "world"],
        [SAMPLES / "floating_base.urdf", "--frame", "left_foot", "--config", "random"],
        [SAMPLES / "gripper_mimic.urdf", "--frame", "tcp", "--joint", "left_finger_joint=0.5"],
        [SAMPLES / "xacro_arm" / "urdf" / "arm.urdf.xacro", "--xacro-arg", "fore_len:=0.4"],
    ],
    ids=["frame", "summary", "tree", "continuous", "floating", "mimic-warning", "xacro"],
)
def test_json_validates_against_the_schema(jacob, output_schema, args) -> None:
    run = jacob(["inspect", *args, "--json"])
    assert run.code == 0, run.stderr
    doc = run.json()
    validate_output(doc, output_schema)
    assert set(doc) >= ENVELOPE_KEYS
    assert doc["schema_version"] == 1 and doc["command"] == "inspect"
    assert doc["tool"]["name"] == "jacob"
    assert doc["row_order"] == ["vx", "vy", "vz", "wx", "wy", "wz"]
    assert "NaN" not in run.stdout and "Infinity" not in run.stdout
    model = doc["model"]
    assert len(model["velocity_labels"]) == model["nv"]
    assert len(model["configuration_labels"]) == model["nq"]
    for evaluation in doc["result"].get("evaluations", []):
        jac = evaluation["jacobian"]
        jsonschema.validate(jac, {**output_schema["$defs"]["matrix"], "$defs": {}})
        assert jac["rows"] == doc["row_order"]
        assert jac["cols"] == model["velocity_labels"]
        assert np.array(jac["data"]).shape == (6, model["nv"])
        assert len(evaluation["q"]) == model["nq"]


def test_schema_rejects_broken_documents(jacob, output_schema) -> None:
    doc = jacob(["inspect", PLANAR, "--frame", "tip", "--json"]).json()
    for key, value in [
        ("schema_version", 2),
        ("row_order", ["wx", "wy", "wz", "vx", "vy", "vz"]),
        ("reference", "body"),
        ("q", [0.0, "x"]),
    ]:
        with pytest.raises(jsonschema.ValidationError):
            validate_output({**doc, key: value}, output_schema)
    missing = dict(doc)
    del missing["model"]
    with pytest.raises(jsonschema.ValidationError):
        validate_output(missing, output_schema)


def test_warnings_go_to_stderr_and_into_the_document(jacob) -> None:
    run = jacob(["inspect", PLANAR, "--frame", "tip", "--q", "4,0", "--json"])
    assert run.code == 0
    json.loads(run.stdout)  # stdout is exactly one JSON document
    assert run.stderr.count("jacob: warning:") == 1
    (warning,) = run.json()["warnings"]
    assert "joint1 = 4 outside" in warning


def test_errors_never_reach_stdout_in_json_mode(jacob) -> None:
    run = jacob(["inspect", PLANAR, "--frame", "nope", "--json"])
    assert run.code == 2 and run.stdout == ""


def test_continuous_columns_follow_nv(jacob) -> None:
    doc = jacob(["inspect", SAMPLES / "continuous_wheel.urdf", "-f", "tool", "--json"]).json()
    jac = doc["result"]["evaluations"][0]["jacobian"]
    assert (doc["model"]["nq"], doc["model"]["nv"]) == (7, 5)
    assert jac["cols"] == [
        "turntable_joint",
        "shoulder_joint",
        "elbow_joint",
        "wrist_joint",
        "spindle_joint",
    ]
    assert doc["model"]["configuration_labels"][:2] == [
        "turntable_joint:cos",
        "turntable_joint:sin",
    ]


# ----- strict JSON --------------------------------------------------------------------------


def test_non_finite_values_become_null_and_are_listed() -> None:
    document = {
        "a": math.nan,
        "b": [1.0, math.inf, np.float64(-np.inf)],
        "c": {"m": np.array([[1.0, np.nan], [2.0, 3.0]])},
        "d": np.float32(2.5),
        "e": np.int64(3),
        "f": np.bool_(True),
    }
    text = dumps_strict(document)
    parsed = json.loads(text)
    assert parsed["a"] is None and parsed["b"] == [1.0, None, None]
    assert parsed["c"]["m"] == [[1.0, None], [2.0, 3.0]]
    assert (parsed["d"], parsed["e"], parsed["f"]) == (2.5, 3, True)
    assert parsed["non_finite"] == ["$.a", "$.b[1]", "$.b[2]", "$.c.m[0][1]"]
    assert "NaN" not in text and "Infinity" not in text


def test_finite_documents_have_no_non_finite_key() -> None:
    assert "non_finite" not in json.loads(dumps_strict({"x": [1.0, 2.0]}))


def test_to_jsonable_refuses_unknown_types() -> None:
    with pytest.raises(TypeError, match=r"at \$\.x"):
        to_jsonable({"x": object()})


def test_labelled_matrix_is_row_major() -> None:
    matrix = np.arange(6.0).reshape(2, 3)
    block = to_jsonable(labelled_matrix(matrix, ["r0", "r1"], ["a", "b", "c"]))
    assert block == {"rows": ["r0", "r1"], "cols": ["a", "b", "c"], "data": [[0, 1, 2], [3, 4, 5]]}


# ----- colour ----------------------------------------------------------------------------


def _ansi(console_color: str) -> bool:
    stream = io.StringIO()
    console = make_console(console_color, file=stream)
    console.print("[red]x[/red]")
    return "\x1b[31m" in stream.getvalue()


@pytest.mark.parametrize(
    ("env", "color", "ansi"),
    [
        ({}, "auto", False),  # not a terminal
        ({}, "always", True),
        ({}, "never", False),
        ({"FORCE_COLOR": "1"}, "auto", True),
        ({"FORCE_COLOR": "1"}, "never", False),
        ({"NO_COLOR": "1", "FORCE_COLOR": "1"}, "auto", False),
    ],
)
def test_color_choices(clean_env, env, color, ansi) -> None:
    for name, value in env.items():
        clean_env.setenv(name, value)
    assert _ansi(color) is ansi


def test_no_color_removes_colour_even_when_forced_to_a_terminal(clean_env) -> None:
    clean_env.setenv("NO_COLOR", "1")
    clean_env.setenv("FORCE_COLOR", "1")
    stream = io.StringIO()
    console = make_console("auto", file=stream)
    console.print("[red]x[/red]")
    assert "\x1b[31" not in stream.getvalue()
    always = io.StringIO()
    make_console("always", file=always).print("[red]x[/red]")
    assert "\x1b[31" in always.getvalue()  # --color always wins over NO_COLOR


def test_piped_table_output_has_no_ansi(jacob) -> None:
    run = jacob(["inspect", PLANAR, "--frame", "tip", "--tree", "--frames"])
    assert run.code == 0 and "\x1b" not in run.stdout
    forced = jacob(["inspect", PLANAR, "--color", "always"])
    assert "\x1b[" in forced.stdout


# ----- names from files are data, not markup -------------------------------------------------

HOSTILE = ["[/]", "[link=https://evil.invalid]click[/link]", "[bold]x[/bold]", "a\\[b]"]


def hostile_urdf(tmp_path):
    base, link, tip = HOSTILE[0], HOSTILE[1], HOSTILE[3]
    path = tmp_path / "hostile.urdf"
    path.write_text(
        f'<robot name="{HOSTILE[2]}">'
        f'<link name="{base}"/><link name="{link}"/><link name="{tip}"/>'
        f'<joint name="{HOSTILE[2]}" type="revolute"><parent link="{base}"/>'
        f'<child link="{link}"/><axis xyz="0 0 1"/>'
        '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
        f'<joint name="[j]" type="fixed"><parent link="{link}"/><child link="{tip}"/></joint>'
        "</robot>"
    )
    return path


@pytest.mark.parametrize("color", ["never", "always"])
def test_markup_in_names_prints_literally(jacob, tmp_path, color) -> None:
    path = hostile_urdf(tmp_path)
    run = jacob(["inspect", path, "--tree", "--frames", "--frame", HOSTILE[1], "--color", color])
    assert run.code == 0, run.stderr
    visible = run.stdout
    if color == "always":
        assert "\x1b]8;" not in visible  # no OSC 8 hyperlink
        visible = re.sub(r"\x1b\[[0-9;]*m", "", visible)
    for name in HOSTILE:
        assert name in visible, name
    assert "[j]" in visible


def test_json_keeps_names_verbatim(jacob, tmp_path) -> None:
    path = hostile_urdf(tmp_path)
    doc = jacob(["inspect", path, "--frame", HOSTILE[1], "--json"]).json()
    assert doc["model"]["name"] == HOSTILE[2]
    assert doc["frame"]["name"] == HOSTILE[1]


def test_plain_and_safe() -> None:
    assert plain("a\x1b[31mb\x9bc\u202ed") == "a\\x1b[31mb\\u009bc\\u202ed"
    assert plain("tab\tand\nnewline") == "tab\tand\nnewline"
    assert safe("tab\tand\nnewline") == "tab\\tand\\nnewline"  # one line, for tables
    from rich.text import Text

    for name in HOSTILE:
        assert Text.from_markup(safe(name)).plain == name


def test_escape_characters_in_a_file_name_are_stripped(jacob, tmp_path) -> None:
    path = tmp_path / "evil\x1b]8;;x.invalid\x07name\x1b[2J.urdf"
    path.write_bytes(PLANAR.read_bytes())
    table = jacob(["inspect", path, "--color", "always", "--frame", "tip", "--q", "9,0"])
    assert table.code == 0
    assert "\x1b]" not in table.stdout and "\x1b[2J" not in table.stdout
    assert "\x1b" not in table.stderr and "\x07" not in table.stderr
    assert "jacob: warning:" in table.stderr
    missing = jacob(["inspect", tmp_path / "gone\x1b[2J.urdf"])
    assert missing.code == 2 and "\x1b" not in missing.stderr


def test_json_never_contains_ansi_even_with_color_always(jacob) -> None:
    run = jacob(["inspect", PLANAR, "--frame", "tip", "--json", "--color", "always", "--tree"])
    assert run.code == 0 and "\x1b" not in run.stdout
    json.loads(run.stdout)


# ----- streaming ---------------------------------------------------------------------------


def _reference_dumps(document) -> str:
    """What the writer must produce: ``json.dumps(indent=2)`` of the converted document."""
    non_finite: list[str] = []
    safe_document = to_jsonable(document, non_finite)
    if non_finite:
        safe_document["non_finite"] = non_finite
    text = json.dumps(safe_document, allow_nan=False, ensure_ascii=False, indent=2)
    return "".join(_json_escaped(char) for char in text)


def _json_escaped(char: str) -> str:
    """A character json.dumps leaves raw as the text policy writes it: controls, format
    characters, line separators and noncharacters as (UTF-16) \\u escapes."""
    code = ord(char)
    if code < 0x7F:  # json escapes C0 controls itself; a raw newline is the indentation
        return char
    unsafe = unicodedata.category(char) in ("Cc", "Cf", "Zl", "Zp")
    unsafe |= 0xFDD0 <= code <= 0xFDEF or code & 0xFFFE == 0xFFFE
    unsafe |= 0x13430 <= code <= 0x1343F  # format controls in Unicode 15, unassigned in 14
    if not unsafe:
        return char
    units = char.encode("utf-16-be")
    return "".join(
        f"\\u{int.from_bytes(units[i : i + 2], 'big'):04x}" for i in (0, 2)[: len(units) // 2]
    )


def test_streamed_text_is_exactly_json_dumps_of_the_document() -> None:
    document = {
        "a\x9b\u202e": [{"x": math.nan, "n\u2066": "\x7fé\x1b"}, {}, []],
        "b": {"c": [], "d": {}, "e": np.arange(4.0).reshape(2, 2), "f": [[1, math.inf]]},
        "g": [1, 2.5, None, True, "s"],
        "h": {},
    }
    assert dumps_strict(document) == _reference_dumps(document)
    assert dumps_strict({}) == "{}"


class _Recorder(io.StringIO):
    """A stream that notes, for each write, how many items were produced by then."""

    def __init__(self, produced: list[int]) -> None:
        super().__init__()
        self.produced, self.seen = produced, []

    def write(self, text: str) -> int:
        self.seen.append((len(self.produced), text))
        return super().write(text)


def test_a_stream_is_written_item_by_item_and_non_finite_comes_last() -> None:
    produced: list[int] = []

    def items():
        for i in range(3):
            produced.append(i)
            yield {"i": i, "value": math.nan if i == 1 else float(i)}

    summary_asked = []

    def members():
        yield "records", JsonStream(items())
        summary_asked.append(len(produced))
        yield "count", len(produced)

    stream = _Recorder(produced)
    write_json({"head": 1, "result": JsonObjectStream(members())}, stream)
    document = json.loads(stream.getvalue())
    assert document["result"] == {
        "records": [{"i": 0, "value": 0.0}, {"i": 1, "value": None}, {"i": 2, "value": 2.0}],
        "count": 3,
    }
    assert document["non_finite"] == ["$.result.records[1].value"]
    assert list(document)[-1] == "non_finite" and summary_asked == [3]
    produced_when_written = [n for n, text in stream.seen if '"value": ' in text]
    assert produced_when_written == [1, 2, 3]  # each record written before the next is made


def test_a_stream_can_be_written_only_once() -> None:
    stream = JsonStream([1, 2])
    assert json.loads(dumps_strict({"s": stream})) == {"s": [1, 2]}
    with pytest.raises(RuntimeError, match="only once"):
        dumps_strict({"s": stream})
    with pytest.raises(TypeError, match="only be written by write_json"):
        to_jsonable({"s": JsonStream([])})


def test_fd_check_json_streams_each_configuration_as_it_is_checked(jacob, output_schema) -> None:
    run = jacob(["fd-check", SAMPLES / "arm7.urdf", "-f", "tcp", "--samples", "5", "--json"])
    assert run.code == 0, run.stderr
    doc = run.json()
    validate_output(doc, output_schema)
    result = doc["result"]
    assert [c["label"] for c in result["configurations"]] == ["neutral"] + [
        f"random[{i}]" for i in range(5)
    ]
    assert result["finite_difference"]["count"] == 6 and result["passed"] is True
    assert next(iter(result)) == "configurations"  # written first, the summary after it
    table = jacob(["fd-check", SAMPLES / "arm7.urdf", "-f", "tcp", "--samples", "5"])
    assert table.code == 0 and "0 of 6" in table.stdout


def test_fd_check_json_to_a_closed_pipe_exits_quietly(tmp_path) -> None:
    import subprocess
    import sys

    command = [sys.executable, "-m", "jacobcli", "fd-check", str(SAMPLES / "arm7.urdf")]
    command += ["-f", "tcp", "--samples", "3000", "--no-extra-checks", "--json"]
    with subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE) as child:
        assert child.stdout is not None and child.stderr is not None
        child.stdout.read(100)
        child.stdout.close()
        errors = child.stderr.read()
        assert child.wait(timeout=hang_guard(120)) == 0, errors
    assert b"internal error" not in errors


_SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(alphabet=st.characters(codec="utf-8", exclude_categories=("Cs",))),
)
_VALUES = st.recursive(
    _SCALARS,
    lambda children: (
        st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=4), children, max_size=4)
    ),
    max_leaves=20,
)


@settings(max_examples=300, deadline=None)
@given(st.dictionaries(st.text(max_size=4), _VALUES, max_size=5))
def test_streamed_text_equals_json_dumps_for_any_document(document) -> None:
    assert dumps_strict(document) == _reference_dumps(document)
