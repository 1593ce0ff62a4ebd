"""``--format markdown``: a report for GitHub step summaries, PR and MR comments.

A verdict heading, a summary table, the findings by rule, then the findings grouped by file,
each line linked to the commit when the CI names it (:mod:`jacobcli.output.repository`), and
the rules that did not run on a file. Everything taken from the robot files (names, messages,
paths) is escaped, so a robot cannot inject Markdown, HTML, mentions or table cells. At most
:data:`MAX_FINDINGS` findings are listed (a PR comment holds 65,536 characters).
"""

from __future__ import annotations

import re
from collections import Counter
from typing import TYPE_CHECKING, TextIO

from jacobcli.checks.model import Severity
from jacobcli.output.reporters import ReportStyle, summary_line
from jacobcli.output.repository import Repository, current_repository
from jacobcli.output.text import one_line

if TYPE_CHECKING:
    from jacobcli.checks.model import Finding
    from jacobcli.checks.report import CheckReport

MAX_FINDINGS = 200
_SPECIAL = re.compile(r"([\\`*_\[\]|~$@])")
_AUTOLINK = re.compile(r"(?<=:)//|(?<=www)\.", re.IGNORECASE)
_HTML = {"&": "&amp;", "<": "&lt;", ">": "&gt;"}
SEVERITY_ICONS = {Severity.ERROR: "🔴", Severity.WARNING: "🟡", Severity.INFO: "🔵"}


def escape(text: object) -> str:
    """``text`` on one line, safe in a Markdown paragraph, heading or table cell."""
    escaped = _SPECIAL.sub(r"\\\1", one_line(text))
    escaped = _AUTOLINK.sub(lambda m: "\\/\\/" if m.group(0) == "//" else "\\.", escaped)
    return "".join(_HTML.get(ch, ch) for ch in escaped)


def _verdict(report: CheckReport) -> str:
    failing = bool(report.exit_code())
    icon = "❌" if failing else "✅"
    return f"## {icon} jacob check: {escape(summary_line(report))}"


def _summary_table(report: CheckReport) -> list[str]:
    summary = report.summary()
    not_run = sum(len(group.rule_ids) for group in report.not_run())
    rows = [
        ("Files checked", summary.files),
        ("Files with findings", summary.files_with_findings),
        ("Errors", summary.errors),
        ("Warnings", summary.warnings),
        ("Infos", summary.infos),
        ("Rules not run (rule × file)", not_run),
        ("Files skipped (not robots)", len(report.skipped())),
        ("Fails on", f"{report.fail_on.value}{' (--exit-zero)' if report.exit_zero else ''}"),
        ("Exit code", int(report.exit_code())),
    ]
    return ["| | |", "|---|---:|", *(f"| {name} | {value} |" for name, value in rows)]


def _by_rule(report: CheckReport) -> list[str]:
    findings = report.findings()
    if not findings:
        return []
    counts = Counter((f.rule_id, f.rule_name, f.severity) for f in findings)
    lines = ["### Findings by rule", "", "| Rule | Severity | Findings |", "|---|---|---:|"]
    for (rule_id, name, severity), count in sorted(counts.items(), key=lambda i: i[0][0]):
        lines.append(f"| `{rule_id}` {escape(name)} | {severity.value} | {count} |")
    return [*lines, ""]


def _where(finding: Finding, repository: Repository) -> str:
    line = finding.location.line
    if not line:
        return "—"
    link = repository.link(finding.location.file, line)
    return f"[{line}]({link})" if link else str(line)


def _finding_row(finding: Finding, repository: Repository) -> str:
    subject, kind = finding.location.name, finding.location.element or "element"
    about = f" ({escape(kind)} {escape(subject)})" if subject else ""
    return (
        f"| {_where(finding, repository)} | {SEVERITY_ICONS[finding.severity]} "
        f"{finding.severity.value} | `{finding.rule_id}` {escape(finding.rule_name)} | "
        f"{escape(finding.message)}{about} |"
    )


def _file_heading(path: str, count: int, repository: Repository) -> str:
    shown = escape(repository.shown(path))
    link = repository.link(path)
    title = f"[{shown}]({link})" if link else shown
    return f"#### {title} ({count} finding{'' if count == 1 else 's'})"


def _files(report: CheckReport, repository: Repository) -> list[str]:
    lines: list[str] = []
    budget = MAX_FINDINGS
    by_file: dict[str, list[Finding]] = {}
    for finding in report.findings():
        by_file.setdefault(finding.location.file, []).append(finding)
    for path, findings in by_file.items():
        if budget <= 0:
            break
        shown = findings[:budget]
        budget -= len(shown)
        lines += [_file_heading(path, len(findings), repository), ""]
        lines += ["| Line | Severity | Rule | Message |", "|---:|---|---|---|"]
        lines += [_finding_row(f, repository) for f in shown]
        lines.append("")
    hidden = len(report.findings()) - MAX_FINDINGS
    if hidden > 0:
        lines += [f"_… and {hidden} more findings, not listed here (see the job log)._", ""]
    return ["### Findings by file", "", *lines] if lines else []


def _not_checked(report: CheckReport, repository: Repository) -> list[str]:
    rows = [
        f"| {escape(repository.shown(group.path))} | {len(group.rule_ids)} rule(s) "
        f"({escape(', '.join(group.rule_ids))}): {escape(group.reason)} |"
        for group in report.not_run()
    ]
    rows += [
        f"| {escape(repository.shown(result.path))} | not checked ({escape(result.kind.value)}): "
        f"{escape(result.skip_reason or 'not a robot')} |"
        for result in report.skipped()
    ]
    if not rows:
        return []
    return ["### Rules that did not run", "", "| File | Not run |", "|---|---|", *rows, ""]


def markdown_document(report: CheckReport, repository: Repository | None = None) -> str:
    """The whole Markdown report (``repository`` defaults to this run's)."""
    repository = repository or current_repository()
    parts = [_verdict(report), "", *_summary_table(report), ""]
    parts += _by_rule(report)
    parts += _files(report, repository)
    parts += _not_checked(report, repository)
    return "\n".join(parts).rstrip("\n") + "\n"


def write(report: CheckReport, stream: TextIO, style: ReportStyle) -> None:
    """Write the Markdown report."""
    stream.write(markdown_document(report))
