"""``jacob rule``: the documentation of one rule, or the list of every rule."""

from __future__ import annotations

from typing import Annotated

import typer


def rule_command(
    key: Annotated[
        str | None,
        typer.Argument(help="Rule id (J201) or name (jacobian-fd-mismatch).", show_default=False),
    ] = None,
    all_rules: Annotated[bool, typer.Option("--all", help="List every rule.")] = False,
    output_format: Annotated[str, typer.Option("--format", "-F", help="text or json.")] = "text",
) -> int:
    """Explain a rule (what, why, a failing and a passing example), or list them all."""
    import sys

    from jacobcli.checks.registry import all_rules as registered_rules
    from jacobcli.checks.registry import get_rule
    from jacobcli.errors import UsageError
    from jacobcli.output.jsonable import write_json
    from jacobcli.output.report_json import rule_json
    from jacobcli.output.text import plain

    if output_format not in ("text", "json"):
        raise UsageError(f"--format must be text or json, got '{output_format}'")
    if all_rules == (key is not None):
        raise UsageError("pass a rule id or name, or --all")
    if all_rules:
        rules = registered_rules()
        if output_format == "json":
            write_json({"rules": [rule_json(r) for r in rules]}, sys.stdout)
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
    if output_format == "json":
        write_json(
            {**rule_json(found), "doc": found.doc, "options": dict(found.options)}, sys.stdout
        )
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
