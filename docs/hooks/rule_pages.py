"""One page per ``jacob check`` rule, written from the registry.

The rule's docstring is its page (reStructuredText literal blocks become fenced code), followed
by its options and its failing and passing samples from ``sample_urdfs/rules/``.
"""

from __future__ import annotations

import re
import textwrap
from pathlib import Path
from typing import Any

from cli_reference import cell

SAMPLES = Path("sample_urdfs") / "rules"
DEFECT_MARK = "<!-- defect -->"
_LABEL = re.compile(r"^([A-Z][a-z]+(?: \([^)]*\))?):(?=\s|$)")


def rules() -> list[Any]:
    """Every registered rule, sorted by id."""
    from jacobcli.checks.registry import all_rules

    return all_rules()


def page_path(rule: Any) -> str:
    """Where the rule's page lives, relative to the docs directory."""
    return f"rules/{rule.id}.md"


def nav_entries() -> list[dict[str, str]]:
    """The rule pages as mkdocs ``nav`` items: ``{"J201 jacobian-fd-mismatch": path}``."""
    return [{f"{rule.id} {rule.name}": page_path(rule)} for rule in rules()]


def index_table() -> str:
    """The table of every rule, linked to its page (used on ``rules/index.md``)."""
    from jacobcli.checks.rules_table import markdown_table

    return markdown_table(rules(), link=lambda rule: f"{rule.id}.md")


def docstring_markdown(doc: str) -> str:
    """A rule docstring as Markdown: ``Label::`` + indented block -> fenced code, labels bold."""
    lines = doc.splitlines()
    out: list[str] = []
    index = 0
    while index < len(lines):
        line = lines[index]
        literal = line.rstrip().endswith("::")
        text = line.rstrip()[:-1] if literal else line
        if not out or not out[-1].strip():
            text = _LABEL.sub(r"**\1:**", text)
        if text.lstrip().startswith("- ") and out and out[-1].strip() and not _is_item(out[-1]):
            out.append("")
        out.append(text)
        index += 1
        if literal:
            block, index = _indented_block(lines, index)
            out += ["", f"```{_language(block)}", *block, "```", ""]
    return "\n".join(out).strip() + "\n"


def _is_item(line: str) -> bool:
    return line.lstrip().startswith("- ") or line.startswith("  ")


def _indented_block(lines: list[str], index: int) -> tuple[list[str], int]:
    """The indented lines from ``index`` (blank lines inside kept), dedented."""
    block: list[str] = []
    while index < len(lines) and not lines[index].strip():
        index += 1
    while index < len(lines) and (not lines[index].strip() or lines[index].startswith(" ")):
        block.append(lines[index])
        index += 1
    while block and not block[-1].strip():
        block.pop()
    return textwrap.dedent("\n".join(block)).splitlines(), index


def _language(block: list[str]) -> str:
    first = block[0].lstrip() if block else ""
    if first.startswith("<"):
        return "xml"
    if first.split(" ", 1)[0] in ("jacob", "xacro"):
        return "sh"
    if first.startswith("["):
        return "toml"
    return "text"


def samples(rule: Any, root: Path) -> list[Path]:
    """The rule's failing and passing samples (``J201_<name>_fail.urdf``, ``..._pass...``)."""
    directory = root / SAMPLES
    return sorted(directory.glob(f"{rule.id}_*_fail.*")) + sorted(
        directory.glob(f"{rule.id}_*_pass.*")
    )


def _sample_block(path: Path, root: Path) -> str:
    text = path.read_text(encoding="utf-8")
    marked = [number for number, line in enumerate(text.splitlines(), 1) if DEFECT_MARK in line]
    highlight = f' hl_lines="{" ".join(map(str, marked))}"' if marked else ""
    kind = "Failing" if path.stem.split(".")[0].endswith("_fail") else "Passing"
    relative = path.relative_to(root).as_posix()
    body = textwrap.indent(f"```xml{highlight}\n{text.rstrip()}\n```", "    ")
    command = f"jacob check {relative} --select {relative.split('/')[-1].split('_')[0]}"
    return f'=== "{kind}: {path.name}"\n\n    `{command}`\n\n{body}\n'


def _options(rule: Any) -> str:
    if not rule.options:
        return "This rule has no options.\n"
    lines = [
        f"Set them in `[tool.jacob.rules.{rule.id}]` (see [configuration](../configuration.md)):",
        "",
        "| option | default |",
        "|---|---|",
    ]
    lines += [f"| `{name}` | `{value!r}` |" for name, value in rule.options.items()]
    lines += [
        "",
        "```toml",
        f"[tool.jacob.rules.{rule.id}]",
        *(f"{name} = {_toml(value)}" for name, value in rule.options.items()),
        "```",
    ]
    return "\n".join(lines) + "\n"


def _toml(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return f'"{value}"'
    return repr(value)


def page(rule: Any, root: Path) -> str:
    """The whole Markdown page of ``rule``."""
    found = samples(rule, root)
    sample_text = (
        "\n".join(_sample_block(path, root) for path in found)
        if found
        else (
            "No sample pair in `sample_urdfs/rules/`: what this rule reports is not a property "
            "of a small robot file alone (see above for what triggers it), so its tests build "
            "the situation instead.\n"
        )
    )
    return "\n".join(
        [
            f"# {rule.id} `{rule.name}`",
            "",
            "| default severity | stage | select it | silence it |",
            "|---|---|---|---|",
            f"| {rule.severity.value} | {rule.stage.value} | `--select {rule.id}` "
            f"| `--ignore {rule.id}` |",
            "",
            docstring_markdown(rule.doc),
            "## Options",
            "",
            _options(rule),
            "## Samples",
            "",
            sample_text,
            f"`jacob rule {rule.id}` prints this documentation in the terminal. "
            f"[All rules](index.md) · [{cell(rule.stage.value)} stage](index.md#stages)",
            "",
        ]
    )
