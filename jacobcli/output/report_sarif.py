"""``--format sarif``: SARIF 2.1.0 for GitHub code scanning, rule metadata from the registry.

Files inside the repository root (see :mod:`jacobcli.output.repository`) are URIs relative to
``%SRCROOT%``, whose absolute location is in ``originalUriBaseIds``; files outside it are
absolute ``file://`` URIs. Selected rules that did not run, and files a sweep skipped as not
robots, are the invocation's ``toolExecutionNotifications`` (warning and note). Each result
carries ``partialFingerprints`` that survive reruns and line moves
(:mod:`jacobcli.output.fingerprint`), and each rule its docstring as Markdown help.
"""

from __future__ import annotations

import posixpath
from pathlib import PureWindowsPath
from typing import TYPE_CHECKING, Any, TextIO

from jacobcli import __version__
from jacobcli.checks.model import Severity
from jacobcli.output.doc_markdown import doc_markdown
from jacobcli.output.fingerprint import fingerprints
from jacobcli.output.jsonable import to_jsonable, write_json
from jacobcli.output.reporters import ReportStyle, not_run_line, skipped_line
from jacobcli.output.repository import (
    Repository,
    current_repository,
    file_uri,
    is_file_path,
    uri_path,
)

if TYPE_CHECKING:
    from jacobcli.checks.model import Finding, Rule
    from jacobcli.checks.report import CheckReport

SARIF_SCHEMA = "https://json.schemastore.org/sarif-2.1.0.json"
SRCROOT = "%SRCROOT%"
FINGERPRINT_KEY = "jacobFindingHash/v1"
INFORMATION_URI = "https://github.com/jacob-urdf/jacob"
INTERNAL_ERROR = "internal-error"
LEVELS = {Severity.ERROR: "error", Severity.WARNING: "warning", Severity.INFO: "note"}


def artifact_location(path: str, repository: Repository) -> dict[str, str]:
    """``{"uri", "uriBaseId"}`` relative to the root, or an absolute ``file://`` URI."""
    relative = repository.relative(path)
    if relative is not None:
        return {"uri": uri_path(relative), "uriBaseId": SRCROOT}
    if not is_file_path(path):
        return {"uri": uri_path(path)}
    posix = path.replace("\\", "/") if PureWindowsPath(path).drive == "" else path
    absolute = posixpath.normpath(posixpath.join(repository.cwd.as_posix(), posix))
    return {"uri": file_uri(absolute)}


def _descriptor(rule: Rule) -> dict[str, Any]:
    header = f"**{rule.id} {rule.name}** ({rule.severity.value}, {rule.stage.value} stage)\n\n"
    return {
        "id": rule.id,
        "name": rule.name,
        "shortDescription": {"text": rule.summary},
        "fullDescription": {"text": rule.doc},
        "help": {"text": rule.doc, "markdown": header + doc_markdown(rule.doc)},
        "defaultConfiguration": {"level": LEVELS[rule.severity]},
        "properties": {"stage": rule.stage.value},
    }


def _properties(finding: Finding) -> dict[str, Any]:
    """The finding's name and data; NaN/inf become null, their keys listed in ``non_finite``
    (SARIF allows no other top-level member)."""
    non_finite: list[str] = []
    data = to_jsonable(dict(finding.data), non_finite, "data")
    properties = {"name": finding.rule_name, "data": data}
    if non_finite:
        properties["non_finite"] = non_finite
    return properties


def _result(
    finding: Finding, index: dict[str, int], repository: Repository, fingerprint: str
) -> dict[str, Any]:
    physical: dict[str, Any] = {
        "artifactLocation": artifact_location(finding.location.file, repository)
    }
    if finding.location.line:
        physical["region"] = {"startLine": finding.location.line}
    result: dict[str, Any] = {
        "ruleId": finding.rule_id,
        "level": LEVELS[finding.severity],
        "message": {"text": finding.message},
        "locations": [{"physicalLocation": physical}],
        "partialFingerprints": {FINGERPRINT_KEY: fingerprint},
        "properties": _properties(finding),
    }
    if finding.rule_id in index:
        result["ruleIndex"] = index[finding.rule_id]
    if finding.location.name:
        result["locations"][0]["logicalLocations"] = [
            {"name": finding.location.name, "kind": finding.location.element or "element"}
        ]
    return result


def _notifications(report: CheckReport, repository: Repository) -> list[dict[str, Any]]:
    """Selected rules that did not run (warning: the log must not read as clean where nothing
    was checked) and files a sweep skipped as not robots (note)."""
    notes: list[dict[str, Any]] = []
    for group in report.not_run():
        notes.append(
            {
                "level": "warning",
                "message": {"text": not_run_line(group)},
                "locations": [_file_location(group.path, repository)],
                "properties": {"rules": list(group.rule_ids), "reason": group.reason},
            }
        )
    for result in report.skipped():
        notes.append(
            {
                "level": "note",
                "message": {"text": skipped_line(result)},
                "locations": [_file_location(result.path, repository)],
                "properties": {"kind": result.kind.value},
            }
        )
    return notes


def _file_location(path: str, repository: Repository) -> dict[str, Any]:
    return {"physicalLocation": {"artifactLocation": artifact_location(path, repository)}}


def _directory_uri(repository: Repository) -> str:
    uri = file_uri(repository.root.as_posix())
    return uri if uri.endswith("/") else uri + "/"


def sarif_document(report: CheckReport, repository: Repository | None = None) -> dict[str, Any]:
    """The SARIF log of a report (``repository`` defaults to this run's)."""
    repository = repository or current_repository()
    index = {rule.id: i for i, rule in enumerate(report.rules)}
    findings = report.findings()
    hashes = fingerprints(findings, lambda f: repository.shown(f.location.file))
    return {
        "$schema": SARIF_SCHEMA,
        "version": "2.1.0",
        "runs": [
            {
                "tool": {
                    "driver": {
                        "name": "jacob",
                        "version": __version__,
                        "informationUri": INFORMATION_URI,
                        "rules": [_descriptor(rule) for rule in report.rules],
                    }
                },
                "originalUriBaseIds": {SRCROOT: {"uri": _directory_uri(repository)}},
                "results": [
                    _result(finding, index, repository, fingerprint)
                    for finding, fingerprint in zip(findings, hashes, strict=True)
                ],
                "invocations": [
                    {
                        "executionSuccessful": not any(
                            f.rule_name == INTERNAL_ERROR for f in findings
                        ),
                        "exitCode": int(report.exit_code()),
                        "toolExecutionNotifications": _notifications(report, repository),
                    }
                ],
            }
        ],
    }


def write(report: CheckReport, stream: TextIO, style: ReportStyle) -> None:
    """Write the SARIF document."""
    write_json(sarif_document(report), stream)
