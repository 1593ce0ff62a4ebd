"""The README's table of ``jacob check`` rules, generated from the registry.

``python -m jacobcli.checks.rules_table`` prints it; ``--write README.md`` replaces the text
between the ``<!-- rules-table:start -->`` and ``<!-- rules-table:end -->`` markers
(a test fails when the README and the registry disagree).
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path

from jacobcli.checks.model import Rule

START = "<!-- rules-table:start -->"
END = "<!-- rules-table:end -->"


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def markdown_table(rules: Sequence[Rule]) -> str:
    """The rules as a Markdown table: id, name, default severity, stage, summary."""
    lines = ["| id | name | severity | stage | what it finds |", "|---|---|---|---|---|"]
    lines += [
        f"| {r.id} | `{r.name}` | {r.severity.value} | {r.stage.value} | {_cell(r.summary)} |"
        for r in rules
    ]
    return "\n".join(lines)


def replace_table(document: str, table: str) -> str:
    """``document`` with the text between the markers replaced by ``table``."""
    head, found, rest = document.partition(START)
    _, found_end, tail = rest.partition(END)
    if not found or not found_end:
        raise ValueError(f"the document has no {START} ... {END} markers")
    return f"{head}{START}\n{table}\n{END}{tail}"


def main(argv: Sequence[str] | None = None) -> int:
    """Print the table, or with ``--write FILE`` update it in place."""
    from jacobcli.checks.registry import all_rules

    args = list(sys.argv[1:] if argv is None else argv)
    table = markdown_table(all_rules())
    if args[:1] == ["--write"] and len(args) == 2:
        path = Path(args[1])
        path.write_text(replace_table(path.read_text(encoding="utf-8"), table), encoding="utf-8")
        return 0
    if args:
        sys.stderr.write("usage: python -m jacobcli.checks.rules_table [--write README.md]\n")
        return 2
    sys.stdout.write(table + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
