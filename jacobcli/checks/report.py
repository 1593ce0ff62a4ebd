"""The typed result of ``jacob check``: per-file results, summary counts and JUnit test cases.

Computed by :mod:`jacobcli.checks.engine` and :mod:`jacobcli.checks.batch`; rendered by the
``jacobcli.output.report_*`` modules, which compute nothing themselves.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from enum import Enum
from types import MappingProxyType
from typing import Any, NamedTuple

from jacobcli.checks.model import Finding, Rule, Severity, Stage
from jacobcli.errors import ExitCode

FRAME_RULE_FAMILIES = ("J2", "J3")
"""Model-stage rule families that check each checked frame: the Jacobian (J2xx: finite
differences, cross-parser, identities, dead joints) and its rank (J3xx). Their findings name the
frame in ``data["frame"]``."""


class RunStatus(str, Enum):
    """What happened to one rule on one file."""

    RAN = "ran"
    SKIPPED = "skipped"
    """The rule's stage was not reached (the file did not load, or its tree is invalid)."""


class RuleRun(NamedTuple):
    """One rule applied (or not) to one file; ``reason`` says why it was skipped."""

    rule_id: str
    rule_name: str
    status: RunStatus
    reason: str | None = None


class FileResult(NamedTuple):
    """Everything ``jacob check`` found about one file."""

    path: str
    findings: tuple[Finding, ...]
    runs: tuple[RuleRun, ...] = ()
    frames: tuple[str, ...] = ()
    sha256: str | None = None
    seconds: float = 0.0

    def worst(self) -> Severity | None:
        """The most severe finding's severity, or None when there is none."""
        if not self.findings:
            return None
        return max((f.severity for f in self.findings), key=lambda s: s.rank)


class Summary(NamedTuple):
    """Counts over the whole run."""

    files: int
    files_with_findings: int
    errors: int
    warnings: int
    infos: int
    by_rule: Mapping[str, int]

    @property
    def findings(self) -> int:
        """All findings, whatever their severity."""
        return self.errors + self.warnings + self.infos


class JUnitCase(NamedTuple):
    """One JUnit test case: one rule on one subject (the file, or a frame/joint/link in it)."""

    classname: str
    name: str
    rule_id: str
    failures: tuple[Finding, ...] = ()
    notes: tuple[Finding, ...] = ()
    skipped: str | None = None


class CheckReport(NamedTuple):
    """The report of one ``jacob check`` run, in input order."""

    files: tuple[FileResult, ...]
    rules: tuple[Rule, ...]
    fail_on: Severity = Severity.ERROR
    exit_zero: bool = False
    settings: Mapping[str, Any] = MappingProxyType({})

    def findings(self) -> list[Finding]:
        """Every finding, file by file."""
        return [finding for result in self.files for finding in result.findings]

    def summary(self) -> Summary:
        """Counts of files and findings by severity and by rule."""
        counts = {severity: 0 for severity in Severity}
        by_rule: dict[str, int] = {}
        for finding in self.findings():
            counts[finding.severity] += 1
            by_rule[finding.rule_id] = by_rule.get(finding.rule_id, 0) + 1
        return Summary(
            files=len(self.files),
            files_with_findings=sum(1 for result in self.files if result.findings),
            errors=counts[Severity.ERROR],
            warnings=counts[Severity.WARNING],
            infos=counts[Severity.INFO],
            by_rule=dict(sorted(by_rule.items())),
        )

    def failing(self, finding: Finding) -> bool:
        """True when ``finding`` is at or above ``--fail-on`` (it fails the run)."""
        return finding.severity.rank >= self.fail_on.rank

    def exit_code(self) -> ExitCode:
        """0 when nothing is at or above ``fail_on`` (or ``exit_zero``), else 1."""
        if self.exit_zero or not any(self.failing(f) for f in self.findings()):
            return ExitCode.OK
        return ExitCode.FINDINGS

    def rule(self, rule_id: str) -> Rule | None:
        """The metadata of a rule that took part in the run."""
        return next((r for r in self.rules if r.id == rule_id), None)


def finding_subject(finding: Finding) -> str:
    """What a finding is about inside its file: a frame, a joint or link name, or ''."""
    frame = finding.data.get("frame") if isinstance(finding.data, Mapping) else None
    if isinstance(frame, str) and frame:
        return frame
    return finding.location.name or ""


def junit_cases(report: CheckReport) -> list[JUnitCase]:
    """One test case per rule and subject, passing checks included.

    A per-frame rule (see :func:`checks_each_frame`) is one case per checked frame, failing
    where a finding about that frame is at or above ``fail_on``; any other rule that found
    nothing on a file is one passing case, and one with findings is one case per subject.
    Findings below ``fail_on`` are kept as notes. Rules whose stage was not reached are skipped
    cases.
    """
    cases: list[JUnitCase] = []
    for result in report.files:
        by_rule: dict[str, dict[str, list[Finding]]] = {}
        for finding in result.findings:
            subjects = by_rule.setdefault(finding.rule_id, {})
            subjects.setdefault(finding_subject(finding), []).append(finding)
        seen: set[str] = set()
        for run in result.runs:
            seen.add(run.rule_id)
            frames = result.frames if checks_each_frame(report.rule(run.rule_id)) else ()
            subjects = by_rule.get(run.rule_id, {})
            cases.extend(_cases_for(result.path, run, subjects, frames, report))
        for rule_id, subjects in by_rule.items():  # findings of rules outside the run list
            if rule_id not in seen:
                name = subjects[next(iter(subjects))][0].rule_name
                run = RuleRun(rule_id, name, RunStatus.RAN)
                cases.extend(_cases_for(result.path, run, subjects, (), report))
    return cases


def checks_each_frame(rule: Rule | None) -> bool:
    """True for a model-stage rule of :data:`FRAME_RULE_FAMILIES` (its subjects are frames)."""
    return (
        rule is not None and rule.stage is Stage.MODEL and rule.id.startswith(FRAME_RULE_FAMILIES)
    )


def _cases_for(
    path: str,
    run: RuleRun,
    subjects: Mapping[str, Sequence[Finding]],
    frames: Sequence[str],
    report: CheckReport,
) -> list[JUnitCase]:
    """The cases of one rule on one file: one per frame in ``frames``, then other subjects."""
    title = f"{run.rule_id} {run.rule_name}"
    if run.status is RunStatus.SKIPPED:
        return [JUnitCase(path, title, run.rule_id, skipped=run.reason or "not run")]
    if not subjects and not frames:
        return [JUnitCase(path, title, run.rule_id)]
    ordered = {frame: subjects.get(frame, ()) for frame in frames}
    ordered.update(
        (subject, found) for subject, found in subjects.items() if subject not in ordered
    )
    cases = []
    for subject, findings in ordered.items():
        failures = tuple(f for f in findings if report.failing(f))
        notes = tuple(f for f in findings if not report.failing(f))
        name = f"{title} [{subject}]" if subject else title
        cases.append(JUnitCase(path, name, run.rule_id, failures=failures, notes=notes))
    return cases
