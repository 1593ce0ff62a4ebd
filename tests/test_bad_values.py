"""The bad-values matrix: every number option x every source x inf/nan/huge/negative/wrong type.

A value reaches jacob from the command line, a ``JACOB_*`` variable, ``jacob.toml``,
``[tool.jacob]`` in ``pyproject.toml`` or a rule table. Whatever it is, the run never ends in
exit 3 or a J009 internal-error finding; a value the option's bound refuses is exit 2 with one
line naming the source and the allowed range; a value it accepts runs (exit 0 or 1).
"""

from __future__ import annotations

import math
import shutil
import sys
from pathlib import Path
from typing import Any, NamedTuple

import pytest
from conftest import SAMPLES, run_jacob

from jacobcli import bounds
from jacobcli.checks.registry import all_rules
from jacobcli.cli.app import COMMAND_TABLE, build_command

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib

pytestmark = pytest.mark.usefixtures("clean_env")

PLANAR = SAMPLES / "planar_2r.urdf"

TEXT_VALUES = {
    "inf": "inf",
    "nan": "nan",
    "overflow": "1e400",
    "huge": "1e20",
    "negative": "-1",
    "float": "1.5",
    "word": "abc",
    "underscore": "1_0",
    "boolean": "true",
}
"""Values as the command line and the environment give them (text)."""
TOML_VALUES = {
    "inf": "inf",
    "nan": "nan",
    "overflow": "1e400",
    "huge": "1e20",
    "negative": "-1",
    "float": "1.5",
    "string": '"8"',
    "boolean": "true",
    "array": "[1]",
    "table": "{ a = 1 }",
}
"""Values as TOML literals (``1e400`` parses as inf)."""


class Setting(NamedTuple):
    """One check setting: its file key, variable (or None), bound, and whether a flag sets it."""

    key: str
    env: str | None
    bound: bounds.Bound
    flag: bool = True


SETTINGS = (
    Setting("samples", "JACOB_SAMPLES", bounds.SAMPLES),
    Setting("seed", "JACOB_SEED", bounds.SEED),
    Setting("jobs", "JACOB_JOBS", bounds.JOBS),
    Setting("file-timeout", "JACOB_FILE_TIMEOUT", bounds.SECONDS),
    Setting("atol", None, bounds.NON_NEGATIVE, flag=False),
    Setting("rtol", None, bounds.NON_NEGATIVE, flag=False),
    Setting("eps", None, bounds.STEP, flag=False),
)


def refused(bound: bounds.Bound, value: Any, *, text: bool) -> bool:
    """Whether ``bound`` refuses ``value`` (the expectation, from the one declaration)."""
    try:
        bound.convert(value, text=text)
    except bounds.BadValue:
        return True
    return False


def toml_value(literal: str) -> Any:
    return tomllib.loads(f"v = {literal}")["v"]


def assert_outcome(run: Any, *, refuse: bool, source: str, bound: bounds.Bound | None) -> None:
    """No exit 3, no traceback, no J009; a refusal is one line naming source and range."""
    assert run.code != 3 and "Traceback" not in run.stderr, run.stderr
    assert "J009" not in run.stdout and "internal-error" not in run.stdout, run.stdout[-2000:]
    if refuse:
        assert run.code == 2, (source, run.code, run.stdout[-500:], run.stderr)
        lines = run.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("jacob: error: "), run.stderr
        assert source in lines[0], (source, lines[0])
        if bound is not None:
            assert bound.describe() in lines[0], (bound.describe(), lines[0])
    else:
        assert run.code in (0, 1), (source, run.code, run.stderr)


@pytest.fixture
def robot_dir(tmp_path: Path) -> Path:
    shutil.copy(PLANAR, tmp_path / "planar_2r.urdf")
    return tmp_path


def check(directory: Path, *args: str) -> Any:
    """``jacob check`` of the one robot, only J201 and J301 (a fast run when one is made)."""
    robot = str(directory / "planar_2r.urdf")
    return run_jacob(["check", robot, "--select", "J201,J301", "--format", "concise", *args])


# ---------------------------------------------------------------------------------------------
# check settings: command line, environment, jacob.toml, [tool.jacob]


@pytest.mark.parametrize("value", TEXT_VALUES, ids=str)
@pytest.mark.parametrize("setting", [s for s in SETTINGS if s.flag], ids=lambda s: s.key)
def test_a_check_setting_on_the_command_line(robot_dir: Path, setting: Setting, value: str) -> None:
    text = TEXT_VALUES[value]
    run = check(robot_dir, f"--{setting.key}={text}")
    source = f"--{setting.key}"
    assert_outcome(
        run, refuse=refused(setting.bound, text, text=True), source=source, bound=setting.bound
    )


@pytest.mark.parametrize("value", TEXT_VALUES, ids=str)
@pytest.mark.parametrize("setting", [s for s in SETTINGS if s.env], ids=lambda s: s.key)
def test_a_check_setting_in_the_environment(
    robot_dir: Path, monkeypatch: pytest.MonkeyPatch, setting: Setting, value: str
) -> None:
    text = TEXT_VALUES[value]
    assert setting.env is not None
    monkeypatch.setenv(setting.env, text)
    run = check(robot_dir)
    refuse = refused(setting.bound, text, text=True)
    assert_outcome(run, refuse=refuse, source=setting.env, bound=setting.bound)


@pytest.mark.parametrize("value", TOML_VALUES, ids=str)
@pytest.mark.parametrize("file", ["jacob.toml", "pyproject.toml"])
@pytest.mark.parametrize("setting", SETTINGS, ids=lambda s: s.key)
def test_a_check_setting_in_a_configuration_file(
    robot_dir: Path, setting: Setting, file: str, value: str
) -> None:
    literal = TOML_VALUES[value]
    table = "[tool.jacob]\n" if file == "pyproject.toml" else ""
    (robot_dir / file).write_text(f"{table}{setting.key} = {literal}\n", encoding="utf-8")
    run = check(robot_dir)
    key = f"tool.jacob.{setting.key}" if file == "pyproject.toml" else f"{setting.key}:"
    refuse = refused(setting.bound, toml_value(literal), text=False)
    assert_outcome(run, refuse=refuse, source=key, bound=setting.bound)
    if refuse:
        assert file in run.stderr


def _rule_option_cases() -> list[tuple[str, str]]:
    """(rule, option) for each numeric rule option name, on the first rule declaring it."""
    cases: dict[str, str] = {}
    for rule in all_rules():
        for name in rule.options:
            if name in bounds.RULE_OPTIONS:
                cases.setdefault(name, rule.id)
    return sorted((rule, name) for name, rule in cases.items())


RULE_OPTION_CASES = _rule_option_cases()


def test_every_numeric_rule_option_has_a_bound() -> None:
    for rule in all_rules():
        for name, default in rule.options.items():
            if isinstance(default, int | float) and not isinstance(default, bool):
                assert name in bounds.RULE_OPTIONS, (rule.id, name)
                bounds.RULE_OPTIONS[name].convert(default, text=False)  # the default is inside


@pytest.mark.parametrize("value", TOML_VALUES, ids=str)
@pytest.mark.parametrize("file", ["jacob.toml", "pyproject.toml"])
@pytest.mark.parametrize(("rule", "option"), RULE_OPTION_CASES, ids=lambda v: str(v))
def test_a_rule_option_in_a_configuration_file(
    robot_dir: Path, rule: str, option: str, file: str, value: str
) -> None:
    literal = TOML_VALUES[value]
    table = f"[tool.jacob.rules.{rule}]" if file == "pyproject.toml" else f"[rules.{rule}]"
    (robot_dir / file).write_text(f"{table}\n{option} = {literal}\n", encoding="utf-8")
    run = run_jacob(
        ["check", str(robot_dir / "planar_2r.urdf"), "--select", rule, "--format", "concise"]
    )
    bound = bounds.RULE_OPTIONS[option]
    refuse = refused(bound, toml_value(literal), text=False)
    assert_outcome(run, refuse=refuse, source=f"{rule}: {option}", bound=bound)


# ---------------------------------------------------------------------------------------------
# every bounded option of every command, on the command line


BASE_ARGS = {
    "inspect": [str(PLANAR), "-f", "tip", "--reach"],
    "svd": [str(PLANAR), "-f", "tip"],
    "ik-step": [str(PLANAR), "-f", "tip", "--target-xyz", "1,0.5,0"],
    "torque": [str(PLANAR), "-f", "tip", "--wrench", "0,0,-1,0,0,0"],
    "fd-check": [str(PLANAR), "-f", "tip"],
    "diff": [str(PLANAR), str(PLANAR), "--samples", "2"],
    "check": [str(PLANAR), "--select", "J201", "--format", "concise"],
}


def _bounded_options() -> list[tuple[str, str, bounds.Bound]]:
    """(command, flag, bound) of every bounded option, on each command that has a base run."""
    found = []
    for entry in COMMAND_TABLE:
        if entry.name not in BASE_ARGS:
            continue
        for param in build_command(entry.name).params:
            bound = getattr(param.callback, "bound", None)
            if param.param_type_name == "option" and bound is not None:
                found.append((entry.name, max(param.opts, key=len), bound))
    return found


BOUNDED_OPTIONS = _bounded_options()


def test_every_number_option_is_declared_with_a_bound() -> None:
    """An ``int``/``float`` option without a bound would escape the matrix (and --help)."""
    for entry in COMMAND_TABLE:
        for param in build_command(entry.name).params:
            kind = getattr(param.type_descriptor, "annotation", None)
            if param.param_type_name == "option" and kind in (int, float):
                assert getattr(param.callback, "bound", None) is not None, (entry.name, param.opts)


def test_the_matrix_covers_every_bounded_option() -> None:
    flags = {flag for _, flag, _ in BOUNDED_OPTIONS}
    for entry in COMMAND_TABLE:
        for param in build_command(entry.name).params:
            if getattr(param.callback, "bound", None) is not None:
                assert max(param.opts, key=len) in flags, (entry.name, param.opts)


@pytest.mark.parametrize("value", TEXT_VALUES, ids=str)
@pytest.mark.parametrize(
    ("command", "flag", "bound"), BOUNDED_OPTIONS, ids=lambda v: v if isinstance(v, str) else ""
)
def test_a_command_option_on_the_command_line(
    command: str, flag: str, bound: bounds.Bound, value: str
) -> None:
    text = TEXT_VALUES[value]
    counts = ("--samples", "--generic-samples", "--reach-samples")
    if flag in counts and not refused(bound, text, text=True):
        text = "2"  # an accepted count is run small: the matrix is about refusals
    run = run_jacob([command, *BASE_ARGS[command], f"{flag}={text}"])
    assert_outcome(run, refuse=refused(bound, text, text=True), source=flag, bound=bound)


# ---------------------------------------------------------------------------------------------
# the run budgets: root options and their variables


BUDGETS = (
    ("--time-limit", "JACOB_TIME_LIMIT", bounds.TIME_LIMIT),
    ("--memory-limit", "JACOB_MEMORY_LIMIT", bounds.MEMORY_LIMIT_MIB),
)


@pytest.mark.parametrize("value", TEXT_VALUES, ids=str)
@pytest.mark.parametrize(("flag", "env", "bound"), BUDGETS, ids=lambda v: str(v)[:14])
def test_a_run_budget_from_the_command_line_and_the_environment(
    monkeypatch: pytest.MonkeyPatch, flag: str, env: str, bound: bounds.Bound, value: str
) -> None:
    text = TEXT_VALUES[value]
    refuse = refused(bound, text, text=True)
    if not refuse:
        return  # an accepted budget is applied to the test process itself: tested in test_budget
    run = run_jacob([flag, text, "inspect", str(PLANAR)])
    assert_outcome(run, refuse=True, source=flag, bound=bound)
    monkeypatch.setenv(env, text)
    run = run_jacob(["inspect", str(PLANAR)])
    assert_outcome(run, refuse=True, source=env, bound=bound)


@pytest.mark.parametrize("value", TEXT_VALUES, ids=str)
def test_the_xacro_timeout_variable(monkeypatch: pytest.MonkeyPatch, value: str) -> None:
    text = TEXT_VALUES[value]
    monkeypatch.setenv("JACOB_XACRO_TIMEOUT", text)
    xacro = SAMPLES / "xacro_arm" / "urdf" / "arm.urdf.xacro"
    run = run_jacob(["expand", str(xacro)])
    refuse = refused(bounds.SECONDS, text, text=True)
    assert_outcome(run, refuse=refuse, source="JACOB_XACRO_TIMEOUT", bound=bounds.SECONDS)


@pytest.mark.parametrize("text", ["1e400", "1e20", "-1", "inf", "nan", "abc", "true", "0"])
@pytest.mark.parametrize("where", ["--file-memory", "JACOB_FILE_MEMORY", "file-memory"])
def test_a_size_from_every_source(
    robot_dir: Path, monkeypatch: pytest.MonkeyPatch, where: str, text: str
) -> None:
    if where == "--file-memory":
        run = check(robot_dir, f"--file-memory={text}")
    elif where.startswith("JACOB_"):
        monkeypatch.setenv(where, text)
        run = check(robot_dir)
    else:
        literal = (
            text if text in ("inf", "nan", "true", "1e400", "1e20", "-1", "0") else f'"{text}"'
        )
        (robot_dir / "jacob.toml").write_text(f"{where} = {literal}\n", encoding="utf-8")
        run = check(robot_dir)
    assert_outcome(run, refuse=True, source=where, bound=None)
    assert "at most 16T" in run.stderr


def test_the_expectations_are_not_vacuous() -> None:
    """Each value kind is refused by some bound and 'huge' is accepted by an unbounded one."""
    assert all(refused(bounds.SAMPLES, t, text=True) for t in TEXT_VALUES.values())
    assert not refused(bounds.NON_NEGATIVE, "1e20", text=True)
    assert refused(bounds.NON_NEGATIVE, math.nan, text=False)
    assert refused(bounds.NON_NEGATIVE, "8", text=False)  # a TOML string is not a number


# ---------------------------------------------------------------------------------------------
# vectors and configurations: each entry parsed as a plain decimal, conflicting inputs refused


VECTOR_OPTIONS = (
    ("inspect", "--q", 2),
    ("inspect", "--qdot", 2),
    ("ik-step", "--twist", 6),
    ("ik-step", "--target-xyz", 3),
    ("ik-step", "--target-rpy", 3),
    ("torque", "--wrench", 6),
    ("svd", "--weights", 6),
)


@pytest.mark.parametrize("entry", ["inf", "nan", "1e400", "1_0", "true", "abc", "0x10"])
@pytest.mark.parametrize(("command", "flag", "size"), VECTOR_OPTIONS, ids=lambda v: str(v))
def test_a_vector_entry_that_is_not_a_finite_decimal_is_refused(
    command: str, flag: str, size: int, entry: str
) -> None:
    vector = ",".join([entry] + ["1"] * (size - 1))
    base = [a for a in BASE_ARGS[command] if a not in ("--target-xyz", "1,0.5,0")]
    args = [command, *base, f"{flag}={vector}"]
    if command == "ik-step" and flag != "--target-xyz":
        args += [] if flag == "--twist" else ["--target-xyz", "1,0.5,0"]
    run = run_jacob(args)
    assert run.code == 2, (args, run.stdout[-300:], run.stderr)
    assert flag in run.stderr and len(run.stderr.strip().splitlines()) == 1


def test_a_joint_value_that_is_not_a_finite_decimal_is_refused() -> None:
    for value in ("inf", "nan", "1_0", "true", "1e400"):
        run = run_jacob(["inspect", str(PLANAR), "-f", "tip", "--joint", f"shoulder={value}"])
        assert run.code == 2 and "shoulder" in run.stderr, (value, run.stderr)


def test_underscores_are_not_digit_separators() -> None:
    """``--q 1_0`` is not 10, and ``--samples 1_0`` is not 10 samples."""
    assert run_jacob(["inspect", str(PLANAR), "--q", "1_0,0"]).code == 2
    assert run_jacob(["svd", str(PLANAR), "-f", "tip", "--samples", "1_0"]).code == 2
    assert run_jacob(["inspect", str(PLANAR), "--q", "1_0,0", "-f", "tip"]).code == 2
    tip = run_jacob(["inspect", str(PLANAR), "--q", "10,0", "-f", "tip", "--json"])
    assert tip.json()["q"] == [10.0, 0.0]


@pytest.mark.parametrize(
    "extra",
    [
        ["--joint", "shoulder=1"],
        ["--at", "mid"],
        ["--config", "mid"],
        ["--q-file", str(SAMPLES / "absent.json")],
    ],
    ids=lambda a: a[0],
)
def test_two_configuration_inputs_are_a_usage_error(extra: list[str]) -> None:
    run = run_jacob(["inspect", str(PLANAR), "-f", "tip", "--q", "0,0", *extra])
    assert run.code == 2 and "both give the configuration" in run.stderr, run.stderr


# ---------------------------------------------------------------------------------------------
# the shape of the configuration: unknown keys, a [tool.jacob] that is not a table, deep nesting


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("[tool]\njacob = 3\n", "tool.jacob must be a table"),
        ('[tool]\njacob = "strict"\n', "tool.jacob must be a table"),
        ("[tool]\njacob = [1]\n", "tool.jacob must be a table"),
        ("[tool]\njacob = { samples = -3 }\n", "tool.jacob.samples: expected an integer"),
        ("tool.jacob.samples = -3\n", "tool.jacob.samples: expected an integer"),
        ("[tool.jacob]\nsamples.x = 3\n", "tool.jacob.samples: expected an integer"),
        ("[tool.jacob]\nsamples = { x = 3 }\n", "tool.jacob.samples: expected an integer"),
        ("[tool.jacob]\ncolour = 1\n", "unknown key 'tool.jacob.colour'"),
        ("[tool.jacob.rules.J201]\nfoo = 1\n", "tool.jacob.rules.J201: unknown option 'foo'"),
        ("[tool.jacob.rules.J999]\neps = 1\n", "tool.jacob.rules.J999: unknown rule 'J999'"),
        ("[tool.jacob.rules]\nJ201 = 3\n", "tool.jacob.rules: expected tables of rule options"),
        ("[tool.jacob]\nselect = " + "[" * 5000 + "]" * 5000 + "\n", "nested too deeply"),
        ("[tool.jacob]\nrules = " + "{a=" * 3000 + "1" + "}" * 3000 + "\n", "nested too deeply"),
    ],
    ids=lambda v: v[:24] if isinstance(v, str) else "",
)
def test_a_configuration_of_the_wrong_shape_names_the_key(
    robot_dir: Path, text: str, message: str
) -> None:
    (robot_dir / "pyproject.toml").write_text(text, encoding="utf-8")
    run = check(robot_dir)
    assert_outcome(run, refuse=True, source="pyproject.toml", bound=None)
    assert message in run.stderr


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ('output-format = "xml"', "output-format: expected one of table, concise, json"),
        ("output-format = 3", "output-format: expected one of table"),
        ('[[robots]]\npath = "planar_2r.urdf"\nframes = [1]', "robots[0].frames: expected"),
        ('[[robots]]\npath = "planar_2r.urdf"\nmimic = 1', "robots[0].mimic: expected true"),
        ("[[robots]]\npath = 3", "robots[0].path: expected a string"),
        ("fail-on = true", "fail-on: expected error, warning or info"),
        ("[severity]\nJ201 = 3", "severity.J201: expected a string"),
    ],
    ids=lambda v: v[:24] if isinstance(v, str) else "",
)
def test_a_wrong_value_in_jacob_toml_names_its_key(
    robot_dir: Path, text: str, message: str
) -> None:
    (robot_dir / "jacob.toml").write_text(text + "\n", encoding="utf-8")
    run = check(robot_dir)
    assert_outcome(run, refuse=True, source="jacob.toml", bound=None)
    assert message in run.stderr


@pytest.mark.parametrize("value", ["xml", "JSON", "1e400"])
def test_a_wrong_report_format_in_the_environment_names_the_variable(
    robot_dir: Path, monkeypatch: pytest.MonkeyPatch, value: str
) -> None:
    monkeypatch.setenv("JACOB_FORMAT", value)
    run = check(robot_dir)  # refused though the command line's --format would win
    assert_outcome(run, refuse=True, source="JACOB_FORMAT: expected one of", bound=None)


def test_thousands_of_per_file_ignores_load_and_match_in_linear_time(robot_dir: Path) -> None:
    lines = [f'"generated_{i}/*.urdf" = ["J201"]' for i in range(30_000)]
    (robot_dir / "jacob.toml").write_text(
        "[per-file-ignores]\n" + "\n".join(lines) + '\n"planar_*.urdf" = ["J301"]\n',
        encoding="utf-8",
    )
    run = run_jacob(["check", str(robot_dir), "--select", "J301", "--format", "json"])
    assert run.code == 0, run.stderr
    rules = {r["id"]: r["status"] for r in run.json()["result"]["files"][0]["rules"]}
    assert rules.get("J301") != "ran"  # the last of 30,001 patterns applied
