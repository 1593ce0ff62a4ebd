"""The typed result of ``jacob check``: per-file results, summary counts and JUnit test cases.

Computed by :mod:`jacobcli.checks.engine` and :mod:`jacobcli.checks.batch`; rendered by the
``jacobcli.output.report_*`` modules, which compute nothing themselves.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from enum import Enum
from types import MappingProxyType
from typing import Any, NamedTuple

from jacobcli.checks.classify import FileKind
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
    """The rule did not run: its stage was not reached (the file did not load, its tree is
    invalid, the model did not build), the file is not a robot, or it had nothing to check
    (no frame moves). ``RuleRun.reason`` says which."""


class RuleRun(NamedTuple):
    """One rule applied (or not) to one file; ``reason`` says why it was skipped."""

    rule_id: str
    rule_name: str
    status: RunStatus
    reason: str | None = None


class FileResult(NamedTuple):
    """Everything ``jacob check`` found about one file.

    A file found by a directory sweep or a glob that is not a robot (a macro library, an
    include fragment, SRDF) has ``checked`` False and ``skip_reason`` set: it is counted as
    skipped, not checked. A file named on the command line is always ``checked``; when it is
    not a robot, ``kind`` says what it is and J004 reports it.
    """

    path: str
    findings: tuple[Finding, ...]
    runs: tuple[RuleRun, ...] = ()
    frames: tuple[str, ...] = ()
    sha256: str | None = None
    seconds: float = 0.0
    kind: FileKind = FileKind.ROBOT
    checked: bool = True
    skip_reason: str | None = None
    notes: tuple[str, ...] = ()
    """What was left out on purpose, in one line each (leaf links no joint moves)."""
    fail_on: Severity | None = None
    """This file's ``fail-on`` (its nearest configuration); None: the run's."""
    config: str | None = None
    """The configuration file this file was checked with (None: none)."""
    suppressed: tuple[Finding, ...] = ()
    """Findings an inline ``jacob: ignore`` comment suppressed (they never fail the run)."""
    baselined: tuple[Finding, ...] = ()
    """Findings the ``--baseline`` file accepts (they never fail the run)."""

    def worst(self) -> Severity | None:
        """The most severe finding's severity, or None when there is none."""
        if not self.findings:
            return None
        return max((f.severity for f in self.findings), key=lambda s: s.rank)


class NotRun(NamedTuple):
    """Selected rules that did not run on one file, for one reason."""

    path: str
    reason: str
    rule_ids: tuple[str, ...]


class Summary(NamedTuple):
    """Counts over the whole run."""

    files: int
    """Files checked (every file named on the command line, and the robots found)."""
    files_with_findings: int
    errors: int
    warnings: int
    infos: int
    by_rule: Mapping[str, int]
    skipped: Mapping[str, int] = MappingProxyType({})
    """Files found by sweeps and globs that are not robots, by kind (``macro-library``)."""
    rules_not_run: int = 0
    """(file, rule) pairs where a selected rule did not run."""
    files_with_rules_not_run: int = 0
    robots: int = 0
    """Checked files that are robots (the others are named files that are not)."""
    suppressed: int = 0
    """Findings inline ``jacob: ignore`` comments suppressed."""
    baselined: int = 0
    """Findings the ``--baseline`` file accepted."""
    baseline_unmatched: int = 0
    """Entries of the ``--baseline`` file that matched no finding (fixed since)."""

    @property
    def findings(self) -> int:
        """All findings, whatever their severity."""
        return self.errors + self.warnings + self.infos


class RuleCount(NamedTuple):
    """``--statistics``: how many findings one rule produced (jacob fixes nothing itself)."""

    rule_id: str
    rule_name: str
    findings: int
    fixable: bool = False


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
    baseline_unmatched: tuple[Any, ...] = ()
    """The :class:`~jacobcli.checks.baseline.BaselineEntry` items no finding matched."""

    def findings(self) -> list[Finding]:
        """Every finding, file by file."""
        return [finding for result in self.files for finding in result.findings]

    def checked(self) -> list[FileResult]:
        """The files that were checked (named on the command line, or robots), in order."""
        return [result for result in self.files if result.checked]

    def skipped(self) -> list[FileResult]:
        """The files found by sweeps and globs that are not robots (not checked), in order."""
        return [result for result in self.files if not result.checked]

    def not_run(self) -> list[NotRun]:
        """Selected rules that did not run, grouped per file and reason, in input order."""
        groups: list[NotRun] = []
        for result in self.checked():
            by_reason: dict[str, list[str]] = {}
            for run in result.runs:
                if run.status is RunStatus.SKIPPED:
                    by_reason.setdefault(run.reason or "not run", []).append(run.rule_id)
            groups.extend(
                NotRun(result.path, reason, tuple(ids)) for reason, ids in by_reason.items()
            )
        return groups

    def summary(self) -> Summary:
        """Counts of files and findings by severity and by rule, skipped files, rules not run."""
        counts = {severity: 0 for severity in Severity}
        by_rule: dict[str, int] = {}
        for finding in self.findings():
            counts[finding.severity] += 1
            by_rule[finding.rule_id] = by_rule.get(finding.rule_id, 0) + 1
        skipped: dict[str, int] = {}
        for result in self.skipped():
            skipped[result.kind.value] = skipped.get(result.kind.value, 0) + 1
        not_run = self.not_run()
        checked = self.checked()
        return Summary(
            files=len(checked),
            files_with_findings=sum(1 for result in checked if result.findings),
            errors=counts[Severity.ERROR],
            warnings=counts[Severity.WARNING],
            infos=counts[Severity.INFO],
            by_rule=dict(sorted(by_rule.items())),
            skipped=skipped,
            rules_not_run=sum(len(group.rule_ids) for group in not_run),
            files_with_rules_not_run=len({group.path for group in not_run}),
            robots=sum(1 for result in checked if result.kind is FileKind.ROBOT),
            suppressed=sum(len(result.suppressed) for result in checked),
            baselined=sum(len(result.baselined) for result in checked),
            baseline_unmatched=len(self.baseline_unmatched),
        )

    def statistics(self) -> list[RuleCount]:
        """Findings per rule, the most frequent first (then by id)."""
        counts: dict[tuple[str, str], int] = {}
        for finding in self.findings():
            key = (finding.rule_id, finding.rule_name)
            counts[key] = counts.get(key, 0) + 1
        ordered = sorted(counts.items(), key=lambda item: (-item[1], item[0][0]))
        return [RuleCount(rule_id, name, count) for (rule_id, name), count in ordered]

    def fail_on_for(self, result: FileResult | None) -> Severity:
        """The ``fail-on`` threshold of ``result`` (its own configuration's, else the run's)."""
        if result is not None and result.fail_on is not None:
            return result.fail_on
        return self.fail_on

    def failing(self, finding: Finding, result: FileResult | None = None) -> bool:
        """True when ``finding`` (of ``result``) is at or above its file's ``fail-on``."""
        return finding.severity.rank >= self.fail_on_for(result).rank

    def exit_code(self) -> ExitCode:
        """0 when nothing is at or above ``fail_on`` (or ``exit_zero``), else 1."""
        failing = any(self.failing(f, result) for result in self.files for f in result.findings)
        if self.exit_zero or not failing:
            return ExitCode.OK
        return ExitCode.FINDINGS

    def complete(self) -> bool:
        """True when every selected rule ran on every checked file and each one is a robot."""
        summary = self.summary()
        if self.ran_nothing():
            return False
        return summary.files > 0 and not summary.rules_not_run and summary.robots == summary.files

    def ran_nothing(self) -> bool:
        """True when files were checked but the selection left no rule for any of them
        (``--ignore ALL``): no rule was even considered and nothing was found."""
        checked = self.checked()
        return bool(checked) and not any(result.findings or result.runs for result in checked)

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
        if not result.checked:
            reason = f"not checked: {result.skip_reason or result.kind.value}"
            cases.append(JUnitCase(result.path, "jacob classification", "", skipped=reason))
            continue
        by_rule: dict[str, dict[str, list[Finding]]] = {}
        for finding in result.findings:
            subjects = by_rule.setdefault(finding.rule_id, {})
            subjects.setdefault(finding_subject(finding), []).append(finding)
        seen: set[str] = set()
        for run in result.runs:
            seen.add(run.rule_id)
            frames = result.frames if checks_each_frame(report.rule(run.rule_id)) else ()
            subjects = by_rule.get(run.rule_id, {})
            cases.extend(_cases_for(result, run, subjects, frames, report))
        for rule_id, subjects in by_rule.items():  # findings of rules outside the run list
            if rule_id not in seen:
                name = subjects[next(iter(subjects))][0].rule_name
                run = RuleRun(rule_id, name, RunStatus.RAN)
                cases.extend(_cases_for(result, run, subjects, (), report))
    return cases


def checks_each_frame(rule: Rule | None) -> bool:
    """True for a model-stage rule of :data:`FRAME_RULE_FAMILIES` (its subjects are frames)."""
    return (
        rule is not None and rule.stage is Stage.MODEL and rule.id.startswith(FRAME_RULE_FAMILIES)
    )


def _cases_for(
    result: FileResult,
    run: RuleRun,
    subjects: Mapping[str, Sequence[Finding]],
    frames: Sequence[str],
    report: CheckReport,
) -> list[JUnitCase]:
    """The cases of one rule on one file: one per frame in ``frames``, then other subjects."""
    path = result.path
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
        failures = tuple(f for f in findings if report.failing(f, result))
        notes = tuple(f for f in findings if not report.failing(f, result))
        name = f"{title} [{subject}]" if subject else title
        cases.append(JUnitCase(path, name, run.rule_id, failures=failures, notes=notes))
    return cases
