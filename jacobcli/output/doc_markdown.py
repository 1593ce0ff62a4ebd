"""A rule's docstring (reStructuredText-like) as Markdown, for SARIF rule help and reports.

Rule docstrings use three constructs: inline literals (````|axis|````), paragraphs that open
with a label (``What:``, ``Why:``, ``Failing:``, ``Passing:``), and literal blocks introduced by
``::`` and indented. They become `` `code` ``, a bold label and a fenced block.
"""

from __future__ import annotations

import re
import textwrap

_LITERAL = re.compile(r"``(.+?)``", re.DOTALL)
_LABEL = re.compile(
    r"^(What|Why|Failing|Passing|Fix|Options|Note|Example)s?:(?=\s|$)", re.MULTILINE
)


def _inline(text: str) -> str:
    def code(match: re.Match[str]) -> str:
        body = " ".join(match.group(1).split())
        fence = "``" if "`" in body else "`"
        return f"{fence}{body}{fence}"

    text = _LITERAL.sub(code, text)
    return _LABEL.sub(lambda m: f"**{m.group(0)}**", text)


def _block(lines: list[str]) -> list[str]:
    body = textwrap.dedent("\n".join(lines)).strip("\n")
    language = "xml" if body.lstrip().startswith("<") else ""
    fence = "~~~" if "```" in body else "```"
    return [f"{fence}{language}", body, fence]


def doc_markdown(doc: str) -> str:
    """``doc`` as Markdown: literal blocks fenced, inline literals in backticks, labels bold."""
    lines = textwrap.dedent(doc).strip("\n").splitlines()
    out: list[str] = []
    text: list[str] = []
    index = 0
    while index < len(lines):
        line = lines[index]
        index += 1
        if not line.rstrip().endswith("::"):
            text.append(line)
            continue
        intro = line.rstrip()[:-2].rstrip()
        text.append(intro + ":" if intro else "")
        out.extend(_inline("\n".join(text)).splitlines())
        text = []
        block: list[str] = []
        while index < len(lines) and (not lines[index].strip() or lines[index][:1].isspace()):
            block.append(lines[index])
            index += 1
        while block and not block[-1].strip():
            block.pop()
        out.extend(["", *_block(block), ""])
    out.extend(_inline("\n".join(text)).splitlines())
    return "\n".join(out).strip("\n") + "\n"
