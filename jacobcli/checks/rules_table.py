"""The table of ``jacob check`` rules, generated from the registry.

The documentation site's rules index (``docs/rules/index.md``) is this table, built from the
registry every time the site is built, so it cannot go stale; ``python -m
jacobcli.checks.rules_table`` prints it (for a changelog or a pull request).
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence

from jacobcli.checks.model import Rule


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def markdown_table(rules: Sequence[Rule], link: Callable[[Rule], str] | None = None) -> str:
    """The rules as a Markdown table: id, name, default severity, stage, summary.

    ``link`` gives the target of each rule's id and name (its documentation page), if any.
    """
    lines = ["| id | name | severity | stage | what it finds |", "|---|---|---|---|---|"]
    for r in rules:
        ident, name = r.id, f"`{r.name}`"
        if link is not None:
            ident, name = f"[{ident}]({link(r)})", f"[{name}]({link(r)})"
        lines.append(
            f"| {ident} | {name} | {r.severity.value} | {r.stage.value} | {_cell(r.summary)} |"
        )
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    """Print the table."""
    from jacobcli.checks.registry import all_rules

    if list(sys.argv[1:] if argv is None else argv):
        sys.stderr.write(
            "usage: python -m jacobcli.checks.rules_table (the table is printed; the docs "
            "site's docs/rules/index.md generates it from the registry, nothing to write)\n"
        )
        return 2
    sys.stdout.write(markdown_table(all_rules()) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
