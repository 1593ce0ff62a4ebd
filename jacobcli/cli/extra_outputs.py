"""``jacob check --output-format FORMAT:PATH``: more reports from the same run.

CI wants annotations on stdout and SARIF, JUnit or a Markdown summary in files without
running the check twice: each ``FORMAT:PATH`` writes one more report to ``PATH``.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, NamedTuple

from jacobcli.errors import UsageError
from jacobcli.output.reporters import FORMATS, ReportStyle, reporter
from jacobcli.output.text import one_line

if TYPE_CHECKING:
    from jacobcli.checks.report import CheckReport


class ExtraOutput(NamedTuple):
    """One more report: its format and the file it goes to."""

    format: str
    path: Path


def parse(specs: Sequence[str]) -> list[ExtraOutput]:
    """``FORMAT:PATH`` items, checked before any file is checked (usage errors exit 2)."""
    outputs = []
    for spec in specs:
        name, found, path = spec.partition(":")
        if not found or not path:
            raise UsageError(f"--output-format expects FORMAT:PATH, got '{spec}'")
        if name not in FORMATS:
            raise UsageError(
                f"--output-format {spec}: the format must be one of {', '.join(FORMATS)}"
            )
        target = Path(path)
        if not target.parent.is_dir():
            raise UsageError(f"--output-format {spec}: no directory {target.parent} to write it in")
        outputs.append(ExtraOutput(name, target))
    return outputs


def write_all(
    report: CheckReport,
    outputs: Sequence[ExtraOutput],
    style: ReportStyle,
    inputs: Sequence[str] = (),
) -> None:
    """Write each extra report atomically, never over one of ``inputs``; name each on stderr
    (unless quiet)."""
    for output in outputs:
        note = write_report_file(output.path, report, output.format, style, inputs)
        if note:
            sys.stderr.write(f"jacob: warning: {one_line(note)}\n")
        if not style.quiet:
            sys.stderr.write(
                f"jacob: report ({output.format}) written to {one_line(output.path)}\n"
            )


def write_report_file(
    path: Path, report: CheckReport, name: str, style: ReportStyle, inputs: Sequence[str]
) -> str | None:
    """Write the report atomically to ``path`` (never over one of ``inputs``); the warning to
    print when ``path`` was a symbolic link that was replaced."""
    import io

    from jacobcli.output.files import write_file

    text = io.StringIO()
    reporter(name, statistics=style.statistics)(report, text, style)
    return write_file(path, text.getvalue(), inputs, what="the report").note()
