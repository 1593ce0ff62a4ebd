"""``--format github``: GitHub Actions workflow commands, most severe first.

GitHub shows at most 10 error and 10 warning annotations per step; the last line says how
many more are only in the log. Selected rules that did not run are a ``notice`` per file and
reason. Values are human text on one line (:func:`jacobcli.output.text.one_line`: a newline in a
name is the two characters ``\\n``), then escaped as the runner expects (``%`` everywhere;
``:`` and ``,`` too inside properties).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, TextIO

from jacobcli.checks.model import Severity
from jacobcli.output.reporters import ReportStyle, not_run_line, summary_line
from jacobcli.output.text import one_line

if TYPE_CHECKING:
    from jacobcli.checks.model import Finding
    from jacobcli.checks.report import CheckReport, NotRun

ANNOTATION_CAP = 10
COMMANDS = {Severity.ERROR: "error", Severity.WARNING: "warning", Severity.INFO: "notice"}


def escape_data(text: object) -> str:
    """Escape a command's message: one line, then ``%`` as the runner expects."""
    return one_line(text).replace("%", "%25")


def escape_property(text: object) -> str:
    """Escape a property value (``file=``, ``title=``)."""
    return escape_data(text).replace(":", "%3A").replace(",", "%2C")


def annotation(finding: Finding) -> str:
    """``::error file=...,line=...,title=J201 name::message``."""
    properties = [f"file={escape_property(finding.location.file)}"]
    if finding.location.line:
        properties.append(f"line={finding.location.line}")
    properties.append(f"title={escape_property(f'{finding.rule_id} {finding.rule_name}')}")
    return f"::{COMMANDS[finding.severity]} {','.join(properties)}::{escape_data(finding.message)}"


def not_run_annotation(group: NotRun) -> str:
    """``::notice file=...,title=jacob: rules not run::N rules not run (...): reason``."""
    properties = f"file={escape_property(group.path)},title={escape_property('rules not run')}"
    message = not_run_line(group).removeprefix(f"{group.path}: ")
    return f"::notice {properties}::{escape_data(message)}"


def write(report: CheckReport, stream: TextIO, style: ReportStyle) -> None:
    """Write the annotations, the rules that did not run, the capped count and the summary."""
    findings = sorted(report.findings(), key=lambda f: -f.severity.rank)
    for finding in findings:
        stream.write(annotation(finding) + "\n")
    for group in report.not_run():
        stream.write(not_run_annotation(group) + "\n")
    hidden = {
        severity: max(0, sum(1 for f in findings if f.severity is severity) - ANNOTATION_CAP)
        for severity in (Severity.ERROR, Severity.WARNING)
    }
    if any(hidden.values()):
        stream.write(
            f"jacob: GitHub shows {ANNOTATION_CAP} error and {ANNOTATION_CAP} warning annotations "
            f"per step; {hidden[Severity.ERROR]} more errors and {hidden[Severity.WARNING]} more "
            "warnings are only in this log.\n"
        )
    if not style.quiet:
        stream.write(summary_line(report) + "\n")
