"""``--format gitlab``: a GitLab Code Quality report (a JSON array of issues).

Each finding is one issue: ``description``, ``check_name`` (``J201 jacobian-fd-mismatch``), a
``fingerprint`` stable across runs (:mod:`jacobcli.output.fingerprint`), ``severity``
(error -> major, warning -> minor, info -> info) and ``location.path`` relative to the
repository root (``CI_PROJECT_DIR`` in GitLab CI) with ``location.lines.begin`` (1 when the
line is unknown). Upload it with ``artifacts: reports: codequality: jacob-quality.json``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, TextIO

from jacobcli.checks.model import Severity
from jacobcli.output.fingerprint import fingerprints
from jacobcli.output.jsonable import write_json_array
from jacobcli.output.reporters import ReportStyle
from jacobcli.output.repository import Repository, current_repository

if TYPE_CHECKING:
    from jacobcli.checks.model import Finding
    from jacobcli.checks.report import CheckReport

SEVERITIES = {Severity.ERROR: "major", Severity.WARNING: "minor", Severity.INFO: "info"}


def _issue(finding: Finding, path: str, fingerprint: str) -> dict[str, Any]:
    return {
        "type": "issue",
        "description": finding.message,
        "check_name": f"{finding.rule_id} {finding.rule_name}",
        "fingerprint": fingerprint,
        "severity": SEVERITIES[finding.severity],
        "categories": ["Bug Risk"],
        "location": {"path": path, "lines": {"begin": finding.location.line or 1}},
    }


def gitlab_document(report: CheckReport, repository: Repository | None = None) -> list[Any]:
    """The Code Quality issues of a report (``repository`` defaults to this run's)."""
    repository = repository or current_repository()
    findings = report.findings()
    paths = [repository.shown(f.location.file) for f in findings]
    hashes = fingerprints(findings, lambda f: repository.shown(f.location.file))
    return [_issue(*item) for item in zip(findings, paths, hashes, strict=True)]


def write(report: CheckReport, stream: TextIO, style: ReportStyle) -> None:
    """Write the Code Quality JSON array (strings as every JSON output: no control character
    reaches a log, and the document is valid UTF-8 whatever the file names)."""
    write_json_array(gitlab_document(report), stream)
