"""``jacob schema`` and the shipped JSON Schemas: every command's JSON validates against its
command's schema, each schema refuses a wrong document, and the configuration schema lists
exactly the keys the configuration reader accepts."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest
from conftest import REPO, SAMPLES, run_import_probe, run_jacob, validate_output
from schema_cases import CASES

from jacobcli.checks import settings_toml
from jacobcli.checks.registry import all_rules
from jacobcli.checks.settings import load_config, validate_rule_keys
from jacobcli.checks.settings_schema import config_schema, config_schema_text
from jacobcli.errors import SettingsError
from jacobcli.output.schemas import (
    CONFIG_FILE,
    JSON_COMMANDS,
    OUTPUT_FILE,
    SCHEMA_NAMES,
    command_schema,
    result_def,
)

pytestmark = pytest.mark.usefixtures("clean_env")

SCHEMA_DIR = REPO / "jacobcli" / "schema"
CASE_IDS = [(command, index) for command, cases in CASES.items() for index in range(len(cases))]


@pytest.fixture(scope="module")
def inputs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, str]:
    """The generated files the cases name: a --q-file, Jacobian files, edited descriptions."""
    root = tmp_path_factory.mktemp("schema_inputs")
    (root / "q2.json").write_text("[[0.1, 0.2], [0.3, -0.4]]")
    exported = root / "jac.json"
    planar = SAMPLES / "planar_2r.urdf"
    run = run_jacob(["compare", planar, "-f", "tip", "--samples", "2", "--export", exported])
    assert run.code == 0, run.stderr
    document = json.loads(exported.read_text())
    for sample in document["samples"]:
        sample["jacobian"] = [row[::-1] for row in sample["jacobian"]]  # columns swapped
    (root / "jac_wrong.json").write_text(json.dumps(document))
    document["samples"][0]["jacobian"] = document["samples"][0]["jacobian"][:5]
    (root / "jac_short.json").write_text(json.dumps(document))  # a shape problem
    arm7 = (SAMPLES / "arm7.urdf").read_text()
    moved = arm7.replace('<origin xyz="0 0 0.15" rpy="0 0 0"/>', '<origin xyz="0 0 0.25"/>', 1)
    assert moved != arm7
    (root / "moved.urdf").write_text(moved)
    (root / "renamed.urdf").write_text(arm7.replace('"joint3"', '"elbow"'))
    (root / "rigid.urdf").write_text(  # no degree of freedom: directions are null
        '<robot name="rigid"><link name="a"/><link name="b"/>'
        '<joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>'
    )
    names = ("q2.json", "jac.json", "jac_wrong.json", "jac_short.json", "moved.urdf")
    names += ("renamed.urdf", "rigid.urdf")
    return {"{" + name.split(".")[0] + "}": str(root / name) for name in names}


def _document(command: str, index: int, inputs: dict[str, str]) -> dict:
    args = [
        inputs.get(a, str(REPO / a) if a.startswith("sample_urdfs") else a)
        for a in CASES[command][index]
    ]
    run = run_jacob([command, *args, "--json"])
    assert run.code in (0, 1), run.stderr
    return run.json()


@pytest.fixture(scope="module")
def documents(inputs: dict[str, str]) -> dict[tuple[str, int], dict]:
    """Every case's document, computed once."""
    return {case: _document(*case, inputs) for case in CASE_IDS}


def _validator(schema: dict) -> jsonschema.Draft202012Validator:
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def test_every_json_command_has_cases_and_a_result_schema(output_schema) -> None:
    assert set(CASES) == set(JSON_COMMANDS)
    dispatched = {
        branch["if"]["properties"]["command"]["const"]: branch["then"]["properties"]["result"]
        for branch in output_schema["allOf"]
    }
    assert set(dispatched) == set(JSON_COMMANDS)
    for command in JSON_COMMANDS:
        assert dispatched[command] == {"$ref": f"#/$defs/{result_def(command)}"}
        assert output_schema["$defs"][result_def(command)]  # not {}


@pytest.mark.parametrize(("command", "index"), CASE_IDS, ids=[f"{c}-{i}" for c, i in CASE_IDS])
def test_json_validates_against_its_command_schema(documents, output_schema, command, index):
    document = documents[command, index]
    assert document["command"] == command
    validate_output(document, output_schema)
    _validator(command_schema(command)).validate(document)


def test_the_cases_reach_the_optional_parts(documents) -> None:
    """The cases produce what the schemas describe beyond the defaults (so it is validated)."""
    results = {key: doc["result"] for key, doc in documents.items()}
    inspect = [r for (c, _), r in results.items() if c == "inspect"]
    assert any("tree" in r and "frames" in r for r in inspect)
    assert any("reach" in r for r in inspect)
    assert any("motion" in e for r in inspect for e in r.get("evaluations", []))
    assert any(j["mimic_decision"] for r in inspect for j in r["joints"])
    svd = [e for (c, _), r in results.items() if c == "svd" for e in r["evaluations"]]
    assert any(e["weakest_direction"] is None for e in svd)
    assert any(e["weakest_direction"] for e in svd)
    fd = [r for (c, _), r in results.items() if c == "fd-check"]
    assert any(r["cross_parser"] for r in fd) and any(r["eps_sweep"] for r in fd)
    compare = [r for (c, _), r in results.items() if c == "compare"]
    assert any(r["diagnosis"] for r in compare) and any(r["passed"] for r in compare)
    assert any(r["shape_problem"] for r in compare)
    diff = [r for (c, _), r in results.items() if c == "diff"]
    assert any(r["gate_violations"] for r in diff)
    assert any(r["structure"]["changes"] for r in diff)
    assert any(r["structure"]["renamed_joints"] or r["structure"]["added_joints"] for r in diff)
    ik = [r for (c, _), r in results.items() if c == "ik-step"]
    assert any(run["target"] for r in ik for run in r["runs"])
    assert any(run["step"]["nullspace"] for r in ik for run in r["runs"])
    torque = [r for (c, _), r in results.items() if c == "torque"]
    assert any(r["capacity"] for r in torque) and any(r["payload"] for r in torque)
    assert any(r["capacity"] and r["capacity"]["remedies"] for r in torque)
    check = [r for (c, _), r in results.items() if c == "check"]
    assert any(f["findings"] for r in check for f in r["files"])
    assert any(r.get("not_run") for r in check)


def _wrong(value):
    """A value of another JSON type than ``value`` (for null: an object no record matches)."""
    if value is None:
        return {"unexpected": [1]}
    if isinstance(value, str):
        return 12345
    if isinstance(value, list):
        return {"not": "a list"}
    return "not-a-" + type(value).__name__


@pytest.mark.parametrize("command", JSON_COMMANDS)
def test_each_command_schema_refuses_a_wrong_type_in_a_required_field(documents, command):
    validator = _validator(command_schema(command))
    document = documents[command, 0]
    validator.validate(document)
    schema = command_schema(command)["$defs"][result_def(command)]
    if "oneOf" in schema:  # rule: the listing or one rule
        schema = schema["oneOf"][0] if "rules" in document["result"] else schema["oneOf"][1]
    required = schema["required"]
    assert required
    for key in required:
        broken = {
            **document,
            "result": {**document["result"], key: _wrong(document["result"][key])},
        }
        with pytest.raises(jsonschema.ValidationError):
            validator.validate(broken)
        missing = {**document, "result": dict(document["result"])}
        del missing["result"][key]
        with pytest.raises(jsonschema.ValidationError):
            validator.validate(missing)
    other = next(c for c in JSON_COMMANDS if c != command)
    with pytest.raises(jsonschema.ValidationError):
        validator.validate({**document, "command": other})  # the command is fixed


@pytest.mark.parametrize("command", [c for c in JSON_COMMANDS if c != "check"])
def test_closed_results_refuse_an_unknown_key(documents, command) -> None:
    document = documents[command, 0]
    broken = {**document, "result": {**document["result"], "surprise": 1}}
    with pytest.raises(jsonschema.ValidationError):
        _validator(command_schema(command)).validate(broken)


def test_one_rule_is_closed_too(documents) -> None:
    validator = _validator(command_schema("rule"))
    document = documents["rule", 1]
    assert document["result"]["id"] == "J201" and "doc" in document["result"]
    validator.validate(document)
    for broken in ({"surprise": 1}, {"doc": 3}, {"severity": "fatal"}):
        with pytest.raises(jsonschema.ValidationError):
            validator.validate({**document, "result": {**document["result"], **broken}})


def test_a_nested_wrong_type_is_refused(documents, output_schema) -> None:
    document = json.loads(json.dumps(documents["inspect", 1]))
    document["result"]["evaluations"][0]["jacobian"]["data"][0][0] = "1.0"
    with pytest.raises(jsonschema.ValidationError):
        validate_output(document, output_schema)
    document = json.loads(json.dumps(documents["fd-check", 0]))
    document["result"]["configurations"][0]["passed"] = "yes"
    with pytest.raises(jsonschema.ValidationError):
        validate_output(document, output_schema)


def test_non_finite_numbers_are_null_in_the_schema(documents, output_schema) -> None:
    document = json.loads(json.dumps(documents["svd", 0]))
    document["result"]["evaluations"][0]["condition_number"] = None  # inf at a singularity
    validate_output(document, output_schema)


# ----- jacob schema ----------------------------------------------------------------------


def test_schema_lists_the_names(jacob) -> None:
    run = jacob(["schema"])
    assert run.code == 0
    assert run.stdout.split() == list(SCHEMA_NAMES)


@pytest.mark.parametrize("name", SCHEMA_NAMES)
def test_schema_prints_the_shipped_schema(jacob, name: str) -> None:
    run = jacob(["schema", name])
    assert run.code == 0, run.stderr
    printed = json.loads(run.stdout)
    jsonschema.Draft202012Validator.check_schema(printed)
    if name == "config":
        assert run.stdout == (SCHEMA_DIR / CONFIG_FILE).read_text(encoding="utf-8")
    elif name == "output":
        assert run.stdout == (SCHEMA_DIR / OUTPUT_FILE).read_text(encoding="utf-8")
    else:
        shipped = json.loads((SCHEMA_DIR / OUTPUT_FILE).read_text(encoding="utf-8"))
        assert printed["$defs"] == shipped["$defs"]
        assert printed["properties"] == shipped["properties"]
        assert printed["allOf"][1:] == shipped["allOf"]
        assert printed["allOf"][0] == {"properties": {"command": {"const": name}}}
        assert name in printed["$id"] and name in printed["title"]


def test_schema_refuses_an_unknown_name(jacob) -> None:
    run = jacob(["schema", "nope"])
    assert run.code == 2 and run.stdout == ""
    assert "no schema 'nope'" in run.stderr
    for name in SCHEMA_NAMES:
        assert name in run.stderr


# ----- the configuration schema -----------------------------------------------------------

EXAMPLES = {
    "robots": [
        {
            "path": "arm.urdf",
            "frames": ["tool0"],
            "xacro-args": {"arm": "left"},
            "packages": {"pkg": "."},
            "root-joint": "free-flyer",
            "mimic": False,
        }
    ],
    "select": ["J1", "J201"],
    "ignore": "J302 J303",
    "extend-select": ["J3"],
    "extend-ignore": "J133",
    "severity": {"J112": "warning"},
    "per-file-ignores": {"legacy/*.urdf": ["J112"]},
    "fail-on": "warning",
    "samples": 5,
    "seed": 3,
    "atol": 1e-6,
    "rtol": 0.0,
    "eps": 1e-7,
    "jobs": 2,
    "file-timeout": 30.0,
    "file-memory": "2G",
    "output-format": "sarif",
    "rules": {"J201": {"eps": 1e-6}, "jacobian-fd-mismatch": {"atol": 1e-5}},
    "exclude": ["legacy/*"],
}
WRONG = {
    "robots": {"path": "x"},
    "select": 3,
    "ignore": [1],
    "extend-select": {"J1": 1},
    "extend-ignore": [2],
    "severity": {"J112": "fatal"},
    "per-file-ignores": ["J112"],
    "fail-on": "never",
    "samples": -1,
    "seed": 1.5,
    "atol": -1.0,
    "rtol": "0",
    "eps": 0.0,
    "jobs": 0,
    "file-timeout": 0.0,
    "file-memory": 0,
    "output-format": "xml",
    "rules": {"J999": {}},
    "exclude": [""],
}


def _toml(value) -> str:
    return (
        json.dumps(value)
        if not isinstance(value, dict)
        else ("{" + ", ".join(f'"{k}" = {_toml(v)}' for k, v in value.items()) + "}")
    )


def _write(tmp_path: Path, table: dict) -> Path:
    lines = []
    for key, value in table.items():
        if key == "robots":
            items = ", ".join(_toml(item) for item in value) if isinstance(value, list) else None
            lines.append(f"robots = [{items}]" if items is not None else f"robots = {_toml(value)}")
        else:
            lines.append(f"{key} = {_toml(value)}")
    path = tmp_path / "jacob.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


def _accepted(path: Path) -> None:
    layer = load_config(path)
    validate_rule_keys(layer, all_rules(), "the file")


def test_the_shipped_config_schema_is_generated_from_the_declarations() -> None:
    shipped = (SCHEMA_DIR / CONFIG_FILE).read_text(encoding="utf-8")
    assert shipped == config_schema_text(), "python -m jacobcli.checks.settings_schema"


def test_every_accepted_key_is_in_the_schema_and_every_schema_key_is_accepted(tmp_path) -> None:
    schema = config_schema()
    kebab = {key for key in schema["properties"] if "_" not in key}
    assert kebab == settings_toml._TOP_KEYS == set(EXAMPLES) == set(WRONG)
    robot = {key for key in schema["$defs"]["robot"]["properties"] if "_" not in key}
    assert robot == settings_toml._ROBOT_KEYS == set(EXAMPLES["robots"][0])
    validator = _validator(schema)
    validator.validate(EXAMPLES)
    _accepted(_write(tmp_path, EXAMPLES))
    snake = {key.replace("-", "_"): value for key, value in EXAMPLES.items()}
    snake["robots"] = [{key.replace("-", "_"): v for key, v in EXAMPLES["robots"][0].items()}]
    assert set(snake) | set(EXAMPLES) == set(schema["properties"])
    validator.validate(snake)
    _accepted(_write(tmp_path, snake))
    for key, value in EXAMPLES.items():
        validator.validate({key: value})
        _accepted(_write(tmp_path, {key: value}))
    for key, value in WRONG.items():
        assert list(validator.iter_errors({key: value})), key
        with pytest.raises(SettingsError):
            _accepted(_write(tmp_path, {key: value}))
    for refused in ({"nope": 1}, {"robots": [{"path": "a", "nope": 1}]}, {"robots": [{}]}):
        assert list(validator.iter_errors(refused))
        with pytest.raises(SettingsError):
            _accepted(_write(tmp_path, refused))


def test_every_rule_option_is_in_the_schema_with_its_default(tmp_path) -> None:
    schema = config_schema()
    validator = _validator(schema)
    for rule in all_rules():
        table = schema["$defs"][f"rule_{rule.id}"]
        assert {k for k in table["properties"] if "-" not in k} == set(rule.options), rule.id
        defaults = dict(rule.options)
        for key in (rule.id, rule.id.lower(), rule.name):
            validator.validate({"rules": {key: defaults}})
            _accepted(_write(tmp_path, {"rules": {key: defaults}}))
        unknown = {"rules": {rule.id: {"no_such_option": 1}}}
        assert list(validator.iter_errors(unknown))
        with pytest.raises(SettingsError):
            _accepted(_write(tmp_path, unknown))
        for name, default in rule.options.items():
            wrong = {"rules": {rule.id: {name: "x" if not isinstance(default, str) else 1}}}
            assert list(validator.iter_errors(wrong)), (rule.id, name)
            with pytest.raises(SettingsError):
                _accepted(_write(tmp_path, wrong))


@pytest.mark.parametrize("name", ["check", "config"])
def test_schema_imports_nothing_heavy(name: str) -> None:
    code, modules = run_import_probe("schema", name)
    assert code == 0 and "typer" in modules
    heavy = {"pinocchio", "yourdfpy", "numpy", "rich", "lxml", "jsonschema"}
    assert not modules & heavy, sorted(modules & heavy)
