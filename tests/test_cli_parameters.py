"""One command-line surface: a flag means one thing, with one default and one help text.

The test walks every command's parameters (each command built from the static table, as
``jacob <cmd>`` builds it) and compares every spelling of every option across commands.
"""

from __future__ import annotations

import re
from collections import defaultdict
from typing import Any

import pytest
from conftest import run_jacob

from jacobcli.cli import options
from jacobcli.cli.app import COMMAND_TABLE, build_command

pytestmark = pytest.mark.usefixtures("clean_env")

FORMAT_FLAGS = {"--format", "-F"}
"""``--format`` takes one value set per kind of output (analysis commands ``table|json``, plus
``dot|mermaid`` for ``inspect --tree``; ``check`` and ``diff`` their report formats; ``rule``
``text|json``): its choices and default differ by command, its meaning and help do not."""


def _options() -> dict[str, list[tuple[str, Any]]]:
    """Every option spelling -> [(command, parameter)] over all commands."""
    found: dict[str, list[tuple[str, Any]]] = defaultdict(list)
    for entry in COMMAND_TABLE:
        for param in build_command(entry.name).params:
            if param.param_type_name == "option":
                for flag in (*param.opts, *param.secondary_opts):
                    found[flag].append((entry.name, param))
    return found


OPTIONS = _options()


def _bound(param: Any) -> str | None:
    bound = getattr(param.callback, "bound", None)
    return bound.describe() if bound is not None else None


def _signature(param: Any, *, choices: bool = True) -> dict[str, Any]:
    kind = param.bare_type() if callable(param.bare_type) else param.bare_type
    signature = {
        "long form": max((*param.opts, *param.secondary_opts), key=len),
        "help": param.help,
        "flag": param.is_flag,
        "repeatable": param.multiple,
        "metavar": param.metavar,
        "bound": _bound(param),
    }
    if choices:
        signature |= {"name": param.name, "default": repr(param.default), "type": repr(kind)}
    return signature


@pytest.mark.parametrize("flag", sorted(OPTIONS))
def test_a_flag_has_one_meaning_one_default_and_one_help_text(flag: str) -> None:
    uses = OPTIONS[flag]
    choices = flag not in FORMAT_FLAGS
    first_command, first = uses[0]
    expected = _signature(first, choices=choices)
    for command, param in uses[1:]:
        assert _signature(param, choices=choices) == expected, (
            f"{flag} differs between {first_command} and {command}"
        )


def test_the_walk_sees_every_command_and_the_shared_groups() -> None:
    commands = {command for uses in OPTIONS.values() for command, _ in uses}
    assert commands == {entry.name for entry in COMMAND_TABLE}
    assert {c for c, _ in OPTIONS["--untrusted"]} >= {"inspect", "check", "diff", "expand"}
    assert {c for c, _ in OPTIONS["--root-joint"]} >= {"inspect", "check", "diff"}
    assert {c for c, _ in OPTIONS["--json"]} >= {c for c, _ in OPTIONS["--format"]}


def test_jobs_has_no_short_form_and_j_is_only_joint() -> None:
    assert {p.opts[0] for _, p in OPTIONS["--jobs"]} == {"--jobs"}
    assert all("-j" not in p.opts for _, p in OPTIONS["--jobs"])
    assert {p.name for _, p in OPTIONS["-j"]} == {"joint"}


def test_every_command_with_output_has_format_and_json() -> None:
    """Every command but ``report`` (it writes one HTML file) takes --format and --json."""
    with_format = {c for c, _ in OPTIONS["--format"]}
    assert with_format == {entry.name for entry in COMMAND_TABLE} - {"report"}
    assert {c for c, _ in OPTIONS["--json"]} == with_format


@pytest.mark.parametrize("entry", COMMAND_TABLE, ids=lambda e: e.name)
def test_help_shows_every_choice_and_every_range(entry: Any) -> None:
    run = run_jacob([entry.name, "--help"])
    assert run.code == 0, run.stderr
    text = " ".join(run.stdout.split())
    assert not re.search(r"--[a-z-]+ <str>", text), "an option says <str>, not what it takes"
    for param in build_command(entry.name).params:
        if param.param_type_name != "option" or param.hidden:
            continue
        choices = getattr(param.type_descriptor, "choices", None) or _literal(param)
        if choices:
            assert f"<{'|'.join(choices)}>" in text, (entry.name, param.opts, choices)
        bound = _bound(param)
        if bound is not None:
            assert f"[{bound}" in text, (entry.name, param.opts, bound)


def _literal(param: Any) -> tuple[str, ...]:
    from typing import Literal, get_args, get_origin

    kind = param.bare_type() if callable(param.bare_type) else param.bare_type
    return tuple(get_args(kind)) if get_origin(kind) is Literal else ()


def test_root_help_shows_the_run_budgets_and_debug() -> None:
    run = run_jacob(["--help"])
    text = " ".join(run.stdout.split())
    for flag in ("--debug", "--time-limit", "--memory-limit"):
        assert flag in text
    assert "[0 (off) or a finite number > 0 and <= 604800 seconds]" in text


def test_config_is_a_deprecated_alias_of_at() -> None:
    """``--config`` (the named configuration) is hidden, and names its new spelling."""
    assert all(p.hidden for _, p in OPTIONS["--config"])
    old = run_jacob(["inspect", options_sample(), "--config", "neutral", "--json"])
    new = run_jacob(["inspect", options_sample(), "--at", "neutral", "--json"])
    assert old.code == new.code == 0, old.stderr
    assert "--config (-c) NAME is deprecated: use --at NAME" in old.stderr
    assert old.json()["q"] == new.json()["q"]
    both = run_jacob(["inspect", options_sample(), "--config", "mid", "--at", "neutral"])
    assert both.code == 2


def options_sample() -> str:
    from conftest import SAMPLES

    return str(SAMPLES / "planar_2r.urdf")


def test_the_shared_groups_are_declared_once() -> None:
    """Every shared parameter name is declared by exactly one group function."""
    names = [
        p.name
        for group in (
            options.input_parameters(),
            options.frame_parameters(),
            options.configuration_parameters(),
            options.output_parameters(options.ANALYSIS_FORMATS),
        )
        for p in group
    ]
    assert len(names) == len(set(names)) == len(options.SHARED_NAMES)
