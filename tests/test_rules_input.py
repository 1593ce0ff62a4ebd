"""Input rules (J001-J009), rule options and the documentation every rule carries."""

from __future__ import annotations

import pytest
from rules_support import RULE_SAMPLES, make_context, run_all

from jacobcli.checks.model import CheckContext, Severity, Stage
from jacobcli.checks.registry import all_rules, get_rule
from jacobcli.checks.rules_common import rule_options, run_rule
from jacobcli.checks.rules_input import input_rule_id
from jacobcli.errors import (
    InputError,
    InternalError,
    ModelBuildError,
    NotARobotError,
    PackageNotFoundError,
    RefusedInputError,
    ResourceLimitError,
    XacroError,
    XmlSyntaxError,
)
from jacobcli.loading.loader import LoadOptions
from jacobcli.loading.structure import RULES as STRUCTURE_RULES

ERRORS = [
    (XmlSyntaxError("bad", file="a.urdf", line=3), "J001"),
    (XacroError("xacro: boom", file="a.xacro"), "J002"),
    (PackageNotFoundError("pkg", ["/x (--package-path)"], file="a.xacro"), "J003"),
    (NotARobotError("no links", file="m.xacro"), "J004"),
    (ResourceLimitError("max_bytes", "too big", file="a.urdf"), "J005"),
    (RefusedInputError("xacro is code", file="a.xacro"), "J006"),
    (ModelBuildError("Pinocchio could not build the model: x", file="a.urdf"), "J007"),
    (InputError("no such file", file="a.urdf"), "J008"),
    (InternalError("xacro worker failed (signal SIGSEGV)", file="a.xacro"), "J009"),
]


def _failed_context(error: Exception) -> CheckContext:
    return CheckContext(file="a.urdf", load_options=LoadOptions("a.urdf"), load_error=error)


@pytest.mark.parametrize(("error", "rule_id"), ERRORS, ids=[r for _, r in ERRORS])
def test_each_load_error_is_exactly_one_input_finding(error: Exception, rule_id: str) -> None:
    assert input_rule_id(error) == rule_id
    findings = run_all(_failed_context(error))
    assert [f.rule_id for f in findings] == [rule_id]
    assert findings[0].location.file == error.file
    assert findings[0].location.line == error.line
    assert findings[0].data["error_type"] == type(error).__name__


def test_input_finding_data_names_limit_and_search_places() -> None:
    limit = run_rule(_failed_context(ResourceLimitError("max_tree_depth", "deep")), "J005")
    assert limit[0].data["limit"] == "max_tree_depth"
    package = run_rule(_failed_context(PackageNotFoundError("pkg", ["/a", "/b"])), "J003")
    assert package[0].data["searched"] == ["/a", "/b"]
    assert "looked in: /a, /b" in package[0].message


def test_a_named_macro_library_is_an_error() -> None:
    """Named on the command line and not a robot: nothing was checked, so it is not green."""
    context = make_context(RULE_SAMPLES / "J004_not-a-robot_fail.urdf.xacro")
    (finding,) = run_all(context)
    assert (finding.rule_id, finding.severity) == ("J004", Severity.ERROR)
    assert finding.data["kind"] == "macro-library"


def test_untrusted_xacro_is_refused() -> None:
    context = make_context(RULE_SAMPLES / "J002_xacro-error_pass.urdf.xacro", untrusted=True)
    assert [f.rule_id for f in run_all(context)] == ["J006"]


def test_missing_file_is_an_input_error(tmp_path) -> None:
    context = make_context(tmp_path / "absent.urdf")
    (finding,) = run_all(context)
    assert finding.rule_id == "J008"
    assert "no such file" in finding.message


def test_no_finding_without_a_load_error() -> None:
    context = make_context(RULE_SAMPLES / "J008_input-error_pass.urdf")
    input_rules = [r for r in all_rules() if r.stage is Stage.INPUT]
    assert all(not list(r.check(context, rule_options(context, r))) for r in input_rules)


def test_rule_options_merge_defaults_globals_and_rule_tables() -> None:
    rule = get_rule("J201")
    assert rule is not None
    settings = {
        "samples": 3,
        "atol": 1e-4,
        "threshold": 5.0,  # not a J201 option: ignored
        "rules": {"J201": {"eps": 1e-6}, "jacobian-fd-mismatch": {"seed": 7}},
    }
    context = CheckContext(file="x", load_options=LoadOptions("x"), settings=settings)
    options = rule_options(context, rule)
    assert options["samples"] == 3 and options["atol"] == 1e-4
    assert options["eps"] == 1e-6 and options["seed"] == 7
    assert "threshold" not in options
    assert options["rtol"] == rule.options["rtol"]


def test_every_rule_is_documented_with_failing_and_passing_examples() -> None:
    rules = all_rules()
    assert len({r.id for r in rules}) == len(rules) >= 43
    for rule in rules:
        assert rule.summary and rule.summary.endswith("."), rule.id
        assert "Failing" in rule.doc and "Passing" in rule.doc, rule.id
        assert "What:" in rule.doc and "Why:" in rule.doc, rule.id


def test_structure_rules_cover_every_validator_id() -> None:
    registered = {r.id: r.name for r in all_rules() if r.stage is Stage.DESCRIPTION}
    for rule_id, name in STRUCTURE_RULES.items():
        assert registered.get(rule_id) == name
