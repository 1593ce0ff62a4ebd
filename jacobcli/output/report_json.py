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
        "kind": result.kind.value,
        "sha256": result.sha256,
        "config": result.config,
        "frames": list(result.frames),
        "notes": list(result.notes),
        "findings": [finding_json(f) for f in result.findings],
        "suppressed": [finding_json(f) for f in result.suppressed],
        "baselined": [finding_json(f) for f in result.baselined],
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
    """The ``result`` of the check envelope.

    ``summary``, the checked ``files`` (each rule's status and reason in ``rules``), the
    selected rules that did not run (``not_run``, per file and reason), the files a sweep
    skipped as not robots (``skipped``) and the rules that took part (``rules``).
    """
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
            "robots": summary.robots,
            "skipped": dict(summary.skipped),
            "rules_not_run": summary.rules_not_run,
            "files_with_rules_not_run": summary.files_with_rules_not_run,
            "complete": report.complete(),
            "suppressed": summary.suppressed,
            "baselined": summary.baselined,
            "baseline_unmatched": summary.baseline_unmatched,
        },
        "files": [_file_json(result) for result in report.checked()],
        "not_run": [
            {"path": group.path, "reason": group.reason, "rules": list(group.rule_ids)}
            for group in report.not_run()
        ],
        "skipped": [
            {"path": result.path, "kind": result.kind.value, "reason": result.skip_reason}
            for result in report.skipped()
        ],
        "rules": [rule_json(rule) for rule in report.rules],
        "baseline_unmatched": [dict(entry.as_json()) for entry in report.baseline_unmatched],
    }


def write(report: CheckReport, stream: TextIO, style: ReportStyle) -> None:
    """Write the envelope."""
    write_json(
        make_envelope("check", result=check_result(report), settings=report.settings), stream
    )
