"""``jacob rule``: the documentation of one rule, or the list of every rule."""

from __future__ import annotations

import sys
from typing import Annotated, Any

import typer

from jacobcli.cli import options
from jacobcli.errors import UsageError

RULE_FORMATS = ("text", "json")


def rule_command(
    key: Annotated[
        str | None,
        typer.Argument(help="Rule id (J201) or name (jacobian-fd-mismatch).", show_default=False),
    ] = None,
    show_all: options.ShowAll = False,
    output_format: options.format_option(RULE_FORMATS, "text") = "text",  # type: ignore[valid-type]
    json_flag: options.JsonFlag = False,
) -> int:
    """Explain a rule (what, why, a failing and a passing example), or list them all.

    ``--format json`` writes the versioned envelope (command ``rule``); its ``result`` holds
    ``rules`` (``--all``) or the rule with its ``doc`` and ``options``.
    """
    from jacobcli.checks.registry import all_rules as registered_rules
    from jacobcli.checks.registry import get_rule
    from jacobcli.output.envelope import make_envelope
    from jacobcli.output.jsonable import write_json
    from jacobcli.output.report_json import rule_json
    from jacobcli.output.text import plain

    as_json = json_flag or output_format == "json"
    if show_all == (key is not None):
        raise UsageError("pass a rule id or name, or --all")
    if show_all:
        rules = registered_rules()
        if as_json:
            result: dict[str, Any] = {"rules": [rule_json(r) for r in rules]}
            write_json(make_envelope("rule", result=result), sys.stdout)
            return 0
        for rule in rules:
            sys.stdout.write(
                f"{rule.id}  {rule.name:<36} {rule.severity.value:<8} {rule.stage.value:<12} "
                f"{plain(rule.summary)}\n"
            )
        return 0
    found = get_rule(key or "")
    if found is None:
        raise UsageError(f"no rule '{key}' (jacob rule --all lists them)")
    if as_json:
        result = {**rule_json(found), "doc": found.doc, "options": dict(found.options)}
        write_json(make_envelope("rule", result=result), sys.stdout)
        return 0
    sys.stdout.write(
        f"{found.id} {found.name} (default severity {found.severity.value}, "
        f"stage {found.stage.value})\n\n{found.doc}\n"
    )
    if found.options:
        sys.stdout.write("\nOptions ([tool.jacob.rules." + found.id + "]):\n")
        for name, value in found.options.items():
            sys.stdout.write(f"  {name} = {value!r}\n")
    return 0
