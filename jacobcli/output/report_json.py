"""``--format json``: the versioned envelope with ``command: "check"`` (same shape at any -v/-q)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, TextIO

from jacobcli.output.envelope import make_envelope
from jacobcli.output.jsonable import write_json
from jacobcli.output.reporters import ReportStyle

if TYPE_CHECKING:
    from jacobcli.checks.model import Finding, Rule
    from jacobcli.checks.report import CheckReport, FileResult


def finding_json(finding: Finding) -> dict[str, Any]:
    """A finding as ``{id, name, severity, message, location, data}``."""
    location = finding.location
    return {
        "id": finding.rule_id,
        "name": finding.rule_name,
        "severity": finding.severity.value,
        "message": finding.message,
        "location": {
            "file": location.file,
            "line": location.line,
            "element": location.element,
            "name": location.name,
        },
        "data": dict(finding.data),
    }


def rule_json(rule: Rule) -> dict[str, Any]:
    """A rule's metadata."""
    return {
        "id": rule.id,
        "name": rule.name,
        "severity": rule.severity.value,
        "stage": rule.stage.value,
        "summary": rule.summary,
    }


def _file_json(result: FileResult) -> dict[str, Any]:
    return {
        "path": result.path,
        "sha256": result.sha256,
        "frames": list(result.frames),
        "findings": [finding_json(f) for f in result.findings],
        "rules": [
            {
                "id": run.rule_id,
                "name": run.rule_name,
                "status": run.status.value,
                "reason": run.reason,
            }
            for run in result.runs
        ],
    }


def check_result(report: CheckReport) -> dict[str, Any]:
    """The ``result`` of the check envelope: summary, files and the rules that took part."""
    summary = report.summary()
    return {
        "summary": {
            "files": summary.files,
            "files_with_findings": summary.files_with_findings,
            "errors": summary.errors,
            "warnings": summary.warnings,
            "infos": summary.infos,
            "by_rule": dict(summary.by_rule),
            "fail_on": report.fail_on.value,
            "exit_code": int(report.exit_code()),
        },
        "files": [_file_json(result) for result in report.files],
        "rules": [rule_json(rule) for rule in report.rules],
    }


def write(report: CheckReport, stream: TextIO, style: ReportStyle) -> None:
    """Write the envelope."""
    write_json(
        make_envelope("check", result=check_result(report), settings=report.settings), stream
    )
