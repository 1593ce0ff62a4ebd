"""Checking one file: load it stage by stage and run every applicable rule.

Stages: INPUT (read, expand xacro, strict parse; a :class:`~jacobcli.errors.JacobError` becomes
``context.load_error``, which the input rules report), DESCRIPTION (the structure rules) and
MODEL (build the Pinocchio model, resolve the frames, run the model rules). Loading, the file's
classification (robot or not) and which structural errors stop the model are
:mod:`jacobcli.checks.stages`. The model is built before the input rules run, so a
:class:`~jacobcli.errors.ModelBuildError` or an unknown ``--frame`` is reported by them too. A
rule that raises is reported as ``internal-error`` naming the rule; the other rules still run.

Every selected rule is in the result's ``runs``, ran or skipped with the reason. A file that is
not a robot is reported by J004 when it was named on the command line, and comes back unchecked
(counted as skipped) when a sweep found it. When selected rules could not run and no error
finding says why (it was ignored or downgraded), J010 ``rules-not-run`` says so.

Inline ``jacob: ignore`` comments (:mod:`jacobcli.checks.suppressions`) are applied to the
findings located at their source, before J010 is decided (a suppressed error that stopped the
model leaves J010 to say so); J011 reports the suppressions that covered nothing.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import fields, is_dataclass
from enum import Enum
from types import MappingProxyType
from typing import Any, NamedTuple

from jacobcli.checks.classify import Classification, FileKind
from jacobcli.checks.model import CheckContext, Finding, Location, Rule, Severity, Stage
from jacobcli.checks.report import FileResult, RuleRun, RunStatus, checks_each_frame
from jacobcli.checks.selection import RuleSelection, matches
from jacobcli.checks.stages import NOT_LOADED, prepare, standard_input, static_links
from jacobcli.checks.suppressions import (
    SUPPRESSION_RULE_ID,
    located_in_source,
    suppress,
    unused_finding,
)
from jacobcli.errors import NotARobotError
from jacobcli.loading.description import Description
from jacobcli.loading.loader import LoadOptions

__all__ = [
    "CheckPlan",
    "FileRequest",
    "check_file",
    "internal_error_rule",
    "internal_finding",
    "rules_not_run_rule",
    "static_links",
]

INTERNAL_ERROR_NAME = "internal-error"
RULES_NOT_RUN_NAME = "rules-not-run"
Progress = Callable[[str], None]
"""Told what is about to run (``"running rule J201 (jacobian-fd-mismatch)"``), to name a crash."""


class FileRequest(NamedTuple):
    """One file to check: how to load it, which frames, and the settings rules see.

    ``named`` is False for a file found by a directory sweep or a glob (a file that is not a
    robot is then skipped, not reported); ``stdin`` holds standard input's bytes for ``-``;
    ``selection`` and ``fail_on`` come from the file's nearest configuration (None: the plan's).
    """

    load_options: LoadOptions
    frames: tuple[str, ...] = ()
    settings: Mapping[str, Any] = MappingProxyType({})
    named: bool = True
    stdin: bytes | None = None
    selection: RuleSelection | None = None
    fail_on: Severity | None = None
    config: str | None = None


class CheckPlan(NamedTuple):
    """The candidate rules and the selection that filters them per file."""

    rules: tuple[Rule, ...]
    selection: RuleSelection = RuleSelection()

    def internal_rule(self) -> Rule:
        """The rule internal errors are reported under (``J009 internal-error``)."""
        return internal_error_rule(self.rules)


def _registered(rules: Sequence[Rule], name: str) -> Rule | None:
    for candidate in rules:
        if candidate.name == name:
            return candidate
    from jacobcli.checks.registry import get_rule

    return get_rule(name)


def internal_error_rule(rules: Sequence[Rule] = ()) -> Rule:
    """``internal-error`` from ``rules`` or the registry (a stand-in if neither has it)."""
    summary = "jacob itself failed: a rule crashed, or a native library crashed."
    found = _registered(rules, INTERNAL_ERROR_NAME)
    return found or _stand_in("J009", INTERNAL_ERROR_NAME, summary)


def rules_not_run_rule(rules: Sequence[Rule] = ()) -> Rule:
    """``rules-not-run`` (J010) from ``rules`` or the registry (a stand-in if neither has it)."""
    return _registered(rules, RULES_NOT_RUN_NAME) or _stand_in(
        "J010", RULES_NOT_RUN_NAME, "Selected rules could not run on this file."
    )


def _stand_in(rule_id: str, name: str, summary: str) -> Rule:
    return Rule(
        id=rule_id,
        name=name,
        severity=Severity.ERROR,
        stage=Stage.INPUT,
        summary=summary,
        doc=summary,
        options={},
        check=lambda context, options: (),
    )


def internal_finding(rule: Rule, file: str, message: str, **data: Any) -> Finding:
    """An internal-error finding about ``file``."""
    return rule.finding(message, Location(file=file), **data)


def check_file(
    request: FileRequest, plan: CheckPlan, *, progress: Progress | None = None
) -> FileResult:
    """Check one file with the rules of ``plan`` that apply to it."""
    started = time.monotonic()
    tell = progress or (lambda what: None)
    location = request.load_options.location
    selection = request.selection or plan.selection
    rules = selection.rules_for(plan.rules, location)
    internal = plan.internal_rule()
    context = CheckContext(
        file=location,
        load_options=request.load_options,
        settings=request.settings,
        rule_ids=frozenset(r.id for r in rules),
    )
    with standard_input(request.stdin):
        prepared = prepare(context, request.frames, rules, selection, tell)
    display = context.description.display_name if context.description else _shown(location)
    classification = prepared.classification
    if classification is not None and not request.named:
        return FileResult(
            path=display,
            findings=(),
            kind=classification.kind,
            checked=False,
            skip_reason=classification.reason,
            seconds=time.monotonic() - started,
            config=request.config,
        )
    findings: list[Finding] = []
    if prepared.crashed is not None:
        findings.append(_crash(internal, display, *prepared.crashed))
    if classification is not None:
        context.load_error = _not_a_robot(classification, display)
    runs: list[RuleRun] = []
    running = {rule.id for rule in rules}
    deselected = any(r.stage is Stage.INPUT and r.id not in running for r in plan.rules)
    before_input = len(findings)
    _run_input_stage(rules, deselected, context, internal, display, findings, runs, tell)
    unread = context.load_error is not None and len(findings) == before_input
    later: dict[Stage, str | None]
    if classification is not None:
        not_robot = f"not a robot ({classification.kind.noun})"
        later = {Stage.DESCRIPTION: not_robot, Stage.MODEL: not_robot}
    else:
        later = {
            Stage.DESCRIPTION: None if context.description else NOT_LOADED,
            Stage.MODEL: prepared.model_skipped,
        }
    for stage, reason in later.items():
        stage_rules = [r for r in rules if r.stage is stage]
        if reason is None:
            stage_rules = _applicable(stage_rules, context, runs)
        else:
            runs.extend(RuleRun(r.id, r.name, RunStatus.SKIPPED, reason) for r in stage_rules)
            continue
        if stage is Stage.MODEL and not context.frames:
            idle = [r for r in stage_rules if checks_each_frame(r)]
            why = _no_frames(prepared.frames_note)
            runs.extend(RuleRun(r.id, r.name, RunStatus.SKIPPED, why) for r in idle)
            stage_rules = [r for r in stage_rules if r not in idle]
        note = prepared.frames_note if stage is Stage.MODEL else None
        _run_rules(stage_rules, context, internal, display, findings, runs, tell, note)
    located = [selection.apply_severity(_at_source(f, context.description)) for f in findings]
    applied = suppress(context, located, runs)
    reported = list(applied.kept)
    if applied.unused and SUPPRESSION_RULE_ID in running:
        unused_rule = next(r for r in rules if r.id == SUPPRESSION_RULE_ID)
        reported.extend(
            selection.apply_severity(unused_finding(unused_rule, s)) for s in applied.unused
        )
    if classification is None:
        cause = context.load_error.one_line() if context.load_error else None
        reported.extend(
            _rules_not_run(plan, selection, location, display, reported, runs, cause, unread)
        )
    return FileResult(
        path=display,
        findings=tuple(reported),
        runs=tuple(runs),
        frames=tuple(frame.name for frame in context.frames),
        sha256=context.description.sha256 if context.description else None,
        seconds=time.monotonic() - started,
        kind=classification.kind if classification else FileKind.ROBOT,
        notes=(prepared.frames_note,) if prepared.frames_note else (),
        fail_on=request.fail_on,
        config=request.config,
        suppressed=applied.suppressed,
    )


def _at_source(finding: Finding, description: Description | None) -> Finding:
    """``finding`` located where its element was written (xacro: the source file and line)."""
    where = finding.location
    if description is None or where.file != description.display_name or located_in_source(finding):
        return finding
    file, line = description.locate(where.line)
    return finding._replace(location=where._replace(file=file, line=line))


def _shown(location: str) -> str:
    return "<stdin>" if location == "-" else location


def _not_a_robot(classification: Classification, display: str) -> NotARobotError:
    error = NotARobotError(classification.reason, file=display)
    error.kind = classification.kind.value  # type: ignore[attr-defined]  # J004's data
    return error


def _run_input_stage(
    rules: Sequence[Rule],
    deselected: bool,
    context: CheckContext,
    internal: Rule,
    display: str,
    findings: list[Finding],
    runs: list[RuleRun],
    tell: Progress,
) -> None:
    """Run the input rules; a load error none of them reported becomes internal-error.

    When some input rules do not run on this file (ignored), an unreported load error is
    theirs: J010 names it instead.
    """
    input_rules = [r for r in rules if r.stage is Stage.INPUT]
    before = len(findings)
    _run_rules(input_rules, context, internal, display, findings, runs, tell)
    error = context.load_error
    if error is not None and len(findings) == before and not deselected:
        findings.append(
            internal.finding(
                " ".join(error.message.split()),
                Location(file=error.file or display, line=error.line),
                error_type=type(error).__name__,
            )
        )


def _no_frames(note: str | None) -> str:
    if note:
        return "no frame to check: no joint moves any leaf link (their Jacobians are zero)"
    return "no frame to check"


NOT_BLOCKING = ("no frame", "a URDF rule")
"""Reasons a rule did not run that are no gap in the check (nothing to check, not applicable)."""

URDF_ONLY_MODEL_RULES = frozenset({"J202"})
"""Model-stage rules that read the URDF text itself (J202 parses it a second time)."""


def _applicable(rules: Sequence[Rule], context: CheckContext, runs: list[RuleRun]) -> list[Rule]:
    """The rules that apply to the description's format; the others are recorded as not run
    (and leave ``context.rule_ids``, so no shared work is done for them).

    The URDF structure rules (the description stage) and J202 do not apply to MJCF input.
    """
    description = context.description
    if description is None or description.source_format == "urdf":
        return list(rules)
    reason = f"a URDF rule: it does not apply to {description.source_format.upper()} input"
    keep = []
    for rule in rules:
        if rule.stage is Stage.DESCRIPTION or rule.id in URDF_ONLY_MODEL_RULES:
            runs.append(RuleRun(rule.id, rule.name, RunStatus.SKIPPED, reason))
        else:
            keep.append(rule)
    if context.rule_ids is not None:
        context.rule_ids = frozenset(context.rule_ids - {r.id for r in rules if r not in keep})
    return keep


def _rules_not_run(
    plan: CheckPlan,
    selection: RuleSelection,
    location: str,
    display: str,
    reported: Sequence[Finding],
    runs: Sequence[RuleRun],
    cause: str | None,
    unread: bool = False,
) -> list[Finding]:
    """J010 when selected rules could not run and no error finding says why (``cause``: the
    load error, ignored or downgraded). Rules with nothing to check or that do not apply to the
    file's format (:data:`NOT_BLOCKING`) are shown as not run but are no gap. ``unread``: the
    file did not load and no finding said so (only input rules that found nothing were
    selected): J010 too, since nothing was checked."""
    blocked = [
        run
        for run in runs
        if run.status is RunStatus.SKIPPED and not (run.reason or "").startswith(NOT_BLOCKING)
    ]
    if not (blocked or unread) or any(f.severity is Severity.ERROR for f in reported):
        return []
    rule = rules_not_run_rule(plan.rules)
    ignored = (*selection.ignore, *selection.ignored_for(location))
    if any(matches(rule.id, rule.name, key) for key in ignored):
        return []
    because = f" ({cause})" if cause else ""
    if not blocked:
        reason = NOT_LOADED
        finding = rule.finding(
            f"the file did not load{because}: the selected rules checked nothing",
            Location(file=display),
            rules=[],
            reason=reason,
            cause=cause,
        )
        return [selection.apply_severity(finding)]
    reason = blocked[0].reason or "not run"
    ids = [run.rule_id for run in blocked]
    finding = rule.finding(
        f"{len(ids)} selected rule{'' if len(ids) == 1 else 's'} did not run "
        f"({_id_list(ids)}): {reason}{because}",
        Location(file=display),
        rules=ids,
        reason=reason,
        cause=cause,
    )
    return [selection.apply_severity(finding)]


def _id_list(ids: Sequence[str], shown: int = 8) -> str:
    head = ", ".join(ids[:shown])
    return head + (f" and {len(ids) - shown} more" if len(ids) > shown else "")


def _run_rules(
    rules: Sequence[Rule],
    context: CheckContext,
    internal: Rule,
    display: str,
    findings: list[Finding],
    runs: list[RuleRun],
    tell: Progress,
    note: str | None = None,
) -> None:
    from jacobcli.checks.rules_common import rule_options

    for rule in rules:
        tell(f"running rule {rule.id} ({rule.name})")
        try:
            produced = [_portable(f) for f in rule.check(context, rule_options(context, rule))]
        except MemoryError:
            raise  # the batch runner reports the memory budget by name
        except Exception as error:
            findings.append(
                _crash(internal, display, f"running rule {rule.id} ({rule.name})", error)
            )
        else:
            findings.extend(produced)
        runs.append(RuleRun(rule.id, rule.name, RunStatus.RAN, note))


def _crash(internal: Rule, file: str, what: str, error: Exception) -> Finding:
    text = " ".join(str(error).split()) or "(no message)"
    return internal.finding(
        f"internal error while {what}: {type(error).__name__}: {text}",
        Location(file=file),
        while_running=what,
        exception=type(error).__name__,
    )


def _portable(finding: Finding) -> Finding:
    """``finding`` with its data reduced to plain Python (it crosses a pipe and becomes JSON)."""
    if not isinstance(finding, Finding):
        raise TypeError(f"a rule yielded {type(finding).__name__}, not a Finding")
    data = {str(key): _plain(value) for key, value in dict(finding.data).items()}
    return Finding(
        rule_id=finding.rule_id,
        rule_name=finding.rule_name,
        severity=Severity(finding.severity),
        message=str(finding.message),
        location=finding.location,
        data=data,
    )


def _plain(value: Any) -> Any:
    if value is None or isinstance(value, bool | int | float | str):
        return value  # NaN and infinity stay: the JSON writer nulls and lists them
    if isinstance(value, Enum):
        return _plain(value.value)
    if hasattr(value, "tolist") and hasattr(value, "dtype"):
        return _plain(value.tolist())
    if isinstance(value, tuple) and hasattr(value, "_fields"):  # a NamedTuple record
        return {name: _plain(item) for name, item in zip(value._fields, value, strict=True)}
    if is_dataclass(value) and not isinstance(value, type):
        return {f.name: _plain(getattr(value, f.name)) for f in fields(value)}
    if isinstance(value, Mapping):
        return {str(key): _plain(item) for key, item in value.items()}
    if isinstance(value, list | tuple | set | frozenset):
        return [_plain(item) for item in value]
    return str(value)
