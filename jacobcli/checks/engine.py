"""Checking one file: load it stage by stage and run every applicable rule.

Stages: INPUT (read, expand xacro, strict parse; a :class:`~jacobcli.errors.JacobError` becomes
``context.load_error``, which the input rules report), DESCRIPTION (the structure rules; an
error-severity structure problem stops here, so an invalid tree never reaches Pinocchio) and
MODEL (build the Pinocchio model, resolve the frames, run the model rules). The model is built
before the input rules run, so a :class:`~jacobcli.errors.ModelBuildError` or an unknown
``--frame`` is reported by them too. A rule that raises is reported as ``internal-error``
naming the rule; the other rules still run.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import fields, is_dataclass
from enum import Enum
from types import MappingProxyType
from typing import Any, NamedTuple

from jacobcli.checks.model import CheckContext, Finding, Location, Rule, Severity, Stage
from jacobcli.checks.report import FileResult, RuleRun, RunStatus
from jacobcli.checks.selection import RuleSelection
from jacobcli.errors import JacobError
from jacobcli.loading.description import Description, UrdfJoint
from jacobcli.loading.loader import LoadOptions

INTERNAL_ERROR_NAME = "internal-error"
Progress = Callable[[str], None]
"""Told what is about to run (``"running rule J201 (jacobian-fd-mismatch)"``), to name a crash."""


class FileRequest(NamedTuple):
    """One file to check: how to load it, which frames, and the settings rules see."""

    load_options: LoadOptions
    frames: tuple[str, ...] = ()
    settings: Mapping[str, Any] = MappingProxyType({})


class CheckPlan(NamedTuple):
    """The candidate rules and the selection that filters them per file."""

    rules: tuple[Rule, ...]
    selection: RuleSelection = RuleSelection()

    def internal_rule(self) -> Rule:
        """The rule internal errors are reported under (``J009 internal-error``)."""
        return internal_error_rule(self.rules)


def internal_error_rule(rules: Sequence[Rule] = ()) -> Rule:
    """``internal-error`` from ``rules`` or the registry (a stand-in if neither has it)."""
    for candidate in rules:
        if candidate.name == INTERNAL_ERROR_NAME:
            return candidate
    from jacobcli.checks.registry import get_rule

    return get_rule(INTERNAL_ERROR_NAME) or Rule(
        id="J009",
        name=INTERNAL_ERROR_NAME,
        severity=Severity.ERROR,
        stage=Stage.INPUT,
        summary="jacob itself failed: a rule crashed, or a native library crashed.",
        doc="jacob itself failed: a rule crashed, or a native library crashed.",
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
    rules = plan.selection.rules_for(plan.rules, location)
    internal = plan.internal_rule()
    context = CheckContext(
        file=location,
        load_options=request.load_options,
        settings=request.settings,
        rule_ids=frozenset(r.id for r in rules),
    )
    findings: list[Finding] = []
    skip_reason, frames_note = _load(context, request, internal, findings, tell)
    display = context.description.display_name if context.description else location
    runs: list[RuleRun] = []

    input_rules = [r for r in rules if r.stage is Stage.INPUT]
    before = len(findings)
    _run_rules(input_rules, context, internal, display, findings, runs, tell)
    if context.load_error is not None and len(findings) == before:
        findings.append(
            internal.finding(
                " ".join(context.load_error.message.split()),
                Location(file=context.load_error.file or display, line=context.load_error.line),
                error_type=type(context.load_error).__name__,
            )
        )
    later = {
        Stage.DESCRIPTION: None if context.description else "the file did not load",
        Stage.MODEL: None if context.robot else skip_reason,
    }
    for stage, reason in later.items():
        stage_rules = [r for r in rules if r.stage is stage]
        if reason is None:
            stage_rules = _applicable(stage_rules, context, runs)
        if reason is None:
            note = frames_note if stage is Stage.MODEL else None
            _run_rules(stage_rules, context, internal, display, findings, runs, tell, note)
        else:
            runs.extend(RuleRun(r.id, r.name, RunStatus.SKIPPED, reason) for r in stage_rules)
    return FileResult(
        path=display,
        findings=tuple(
            plan.selection.apply_severity(_at_source(f, context.description)) for f in findings
        ),
        runs=tuple(runs),
        frames=tuple(frame.name for frame in context.frames),
        sha256=context.description.sha256 if context.description else None,
        seconds=time.monotonic() - started,
    )


def _at_source(finding: Finding, description: Description | None) -> Finding:
    """``finding`` located where its element was written (xacro: the source file and line)."""
    where = finding.location
    if description is None or where.file != description.display_name:
        return finding
    file, line = description.locate(where.line)
    return finding._replace(location=where._replace(file=file, line=line))


def _load(
    context: CheckContext,
    request: FileRequest,
    internal: Rule,
    findings: list[Finding],
    tell: Progress,
) -> tuple[str | None, str | None]:
    """Load description, model and frames into ``context``.

    Returns:
        Why the MODEL stage is skipped (None: it runs), and a note on the frames: without
        ``--frame`` the leaf links are checked, except those no joint moves (no moving joint
        between them and the root, and a fixed root joint), whose Jacobian is zero whatever
        the model: a 9000-link fixed star is checked in no time, and the note says so.
    """
    from jacobcli.loading.loader import load_description, robot_from_description

    options = request.load_options
    note = None
    try:
        tell("reading and parsing the file")
        context.description = load_description(options, raise_on_error=False)
    except JacobError as error:
        context.load_error = error
        return "the file did not load", None
    except MemoryError:
        raise  # the batch runner reports the memory budget by name
    except Exception as error:  # a bug in the loader: report it, check the other files
        findings.append(_crash(internal, context.file, "loading the file", error))
        return "the file did not load", None
    description = context.description
    if any(getattr(p, "severity", None) == "error" for p in description.problems):
        return "the description has structural errors", None
    try:
        tell("building the Pinocchio model")
        context.robot = robot_from_description(description, options)
    except JacobError as error:
        context.load_error = error
        return "the Pinocchio model did not build", None
    except MemoryError:
        raise
    except Exception as error:
        findings.append(_crash(internal, description.display_name, "building the model", error))
        return "the Pinocchio model did not build", None
    names = request.frames
    if not names:
        static = static_links(description, context.robot.root_joint)
        names = tuple(n for n in context.robot.leaf_links() if n not in static)
        skipped = len(context.robot.leaf_links()) - len(names)
        if skipped:
            note = f"{skipped} leaf link(s) moved by no joint not checked (zero Jacobian)"
    frames = []
    for name in names:
        try:
            frames.append(context.robot.frame(name))
        except JacobError as error:
            context.load_error = context.load_error or error
    context.frames = tuple(frames)
    return None, note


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


def static_links(description: Description, root_joint: str) -> frozenset[str]:
    """Links with only fixed joints between them and the root, under a fixed root joint.

    No joint moves such a link: its Jacobian is zero in every configuration.
    """
    if root_joint != "fixed":
        return frozenset()
    below: dict[str, list[UrdfJoint]] = {}
    for joint in description.joints:
        below.setdefault(joint.parent, []).append(joint)
    static, todo = set(), [description.root_link]
    while todo:  # iterative: a 1000-deep chain must not recurse
        link = todo.pop()
        static.add(link)
        todo.extend(j.child for j in below.get(link, ()) if j.type == "fixed")
    return frozenset(static)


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
