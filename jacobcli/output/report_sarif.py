"""``--format sarif``: SARIF 2.1.0 for GitHub code scanning, rule metadata from the registry.

Selected rules that did not run, and files a sweep skipped as not robots, are the invocation's
``toolExecutionNotifications`` (warning and note).
"""

from __future__ import annotations

from pathlib import PurePosixPath, PureWindowsPath
from typing import TYPE_CHECKING, Any, TextIO

from jacobcli import __version__
from jacobcli.checks.model import Severity
from jacobcli.output.jsonable import dumps_strict
from jacobcli.output.reporters import ReportStyle, not_run_line, skipped_line

if TYPE_CHECKING:
    from jacobcli.checks.model import Finding, Rule
    from jacobcli.checks.report import CheckReport

SARIF_SCHEMA = "https://json.schemastore.org/sarif-2.1.0.json"
LEVELS = {Severity.ERROR: "error", Severity.WARNING: "warning", Severity.INFO: "note"}


def artifact_uri(path: str) -> str:
    """A file path as a SARIF artifact URI (relative posix, or ``file://`` when absolute)."""
    posix = path.replace("\\", "/") if PureWindowsPath(path).drive == "" else path
    pure = PurePosixPath(posix)
    if pure.is_absolute():
        return pure.as_uri()
    return "".join(ch if ch.isalnum() or ch in "/._-~" else f"%{ord(ch):02X}" for ch in posix)


def _descriptor(rule: Rule) -> dict[str, Any]:
    return {
        "id": rule.id,
        "name": rule.name,
        "shortDescription": {"text": rule.summary},
        "fullDescription": {"text": rule.doc},
        "help": {"text": rule.doc},
        "defaultConfiguration": {"level": LEVELS[rule.severity]},
        "properties": {"stage": rule.stage.value},
    }


def _result(finding: Finding, index: dict[str, int]) -> dict[str, Any]:
    physical: dict[str, Any] = {"artifactLocation": {"uri": artifact_uri(finding.location.file)}}
    if finding.location.line:
        physical["region"] = {"startLine": finding.location.line}
    result: dict[str, Any] = {
        "ruleId": finding.rule_id,
        "level": LEVELS[finding.severity],
        "message": {"text": finding.message},
        "locations": [{"physicalLocation": physical}],
        "properties": {"name": finding.rule_name, "data": dict(finding.data)},
    }
    if finding.rule_id in index:
        result["ruleIndex"] = index[finding.rule_id]
    if finding.location.name:
        result["locations"][0]["logicalLocations"] = [
            {"name": finding.location.name, "kind": finding.location.element or "element"}
        ]
    return result


def _notifications(report: CheckReport) -> list[dict[str, Any]]:
    """Selected rules that did not run (warning) and files skipped as not robots (note)."""
    notes: list[dict[str, Any]] = []
    for group in report.not_run():
        notes.append(
            {
                "level": "warning",
                "message": {"text": not_run_line(group)},
                "locations": [_file_location(group.path)],
                "properties": {"rules": list(group.rule_ids), "reason": group.reason},
            }
        )
    for result in report.skipped():
        notes.append(
            {
                "level": "note",
                "message": {"text": skipped_line(result)},
                "locations": [_file_location(result.path)],
                "properties": {"kind": result.kind.value},
            }
        )
    return notes


def _file_location(path: str) -> dict[str, Any]:
    return {"physicalLocation": {"artifactLocation": {"uri": artifact_uri(path)}}}


def sarif_document(report: CheckReport) -> dict[str, Any]:
    """The SARIF log of a report."""
    index = {rule.id: i for i, rule in enumerate(report.rules)}
    return {
        "$schema": SARIF_SCHEMA,
        "version": "2.1.0",
        "runs": [
            {
                "tool": {
                    "driver": {
                        "name": "jacob",
                        "version": __version__,
                        "informationUri": "https://github.com/jacob-urdf/jacob",
                        "rules": [_descriptor(rule) for rule in report.rules],
                    }
                },
                "results": [_result(f, index) for f in report.findings()],
                "invocations": [
                    {
                        "executionSuccessful": True,
                        "toolExecutionNotifications": _notifications(report),
                    }
                ],
            }
        ],
    }


def write(report: CheckReport, stream: TextIO, style: ReportStyle) -> None:
    """Write the SARIF document."""
    stream.write(dumps_strict(sarif_document(report)))
    stream.write("\n")
