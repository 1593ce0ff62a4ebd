"""Inline suppressions written in a description: ``<!-- jacob: ignore[J302] -->``.

``ignore[...]`` on an element's line, or on the line before it, suppresses the findings of the
named rules located on that line; ``ignore-file[...]`` anywhere in a file suppresses them in
the whole file. Rules are named as ``--ignore`` names them (ids, prefixes, names; several
comma-separated). In xacro input the comments are read from the source file where a finding is
located (its include, its line). Suppressions are read from the text with a regular
expression, so they work in any file jacob reads (URDF, xacro, MJCF), parsed or not.

J009 ``internal-error``, J010 ``rules-not-run`` and J011 ``unused-suppression`` itself are never
suppressed: a comment cannot hide that jacob did not check something.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, NamedTuple

from jacobcli.checks.model import CheckContext, Finding, Location, Rule
from jacobcli.checks.selection import SelectorError, check_selector, matches

SUPPRESSION_RULE_ID = "J011"
SUPPRESSION_RULE_NAME = "unused-suppression"
UNSUPPRESSIBLE = frozenset({"J009", "J010", SUPPRESSION_RULE_ID})
"""internal-error, rules-not-run and unused-suppression: never hidden by a comment."""

_DIRECTIVE = re.compile(r"<!--\s*jacob\s*:(.*?)-->", re.DOTALL)
_FORM = re.compile(r"^\s*(ignore|ignore-file)\s*\[([^\]]*)\]\s*$", re.DOTALL)
_CACHE_KEY = "suppressions"
MAX_SOURCE_BYTES = 64 * 1024 * 1024
"""A source file larger than this is not read for suppressions (the loader refused it)."""


class Suppression(NamedTuple):
    """One rule selector of one ``jacob: ignore`` comment."""

    file: str
    line: int
    """The line the comment starts on."""
    end_line: int
    """The line the comment ends on: it covers its own lines and the next one."""
    selector: str
    whole_file: bool

    def covers(self, finding: Finding) -> bool:
        """True when this suppression names ``finding``'s rule at ``finding``'s place."""
        where = finding.location
        if where.file != self.file or not matches(
            finding.rule_id, finding.rule_name, self.selector
        ):
            return False
        if self.whole_file:
            return True
        return where.line is not None and self.line <= where.line <= self.end_line + 1

    def place(self) -> str:
        """``ignore[J302]`` or ``ignore-file[J133]``, as the message names it."""
        return f"{'ignore-file' if self.whole_file else 'ignore'}[{self.selector}]"


class BadSuppression(NamedTuple):
    """A ``jacob:`` comment that cannot suppress anything, and why."""

    file: str
    line: int
    text: str
    reason: str


class Suppressions(NamedTuple):
    """Every suppression comment of one checked file's sources."""

    valid: tuple[Suppression, ...] = ()
    bad: tuple[BadSuppression, ...] = ()


def parse_suppressions(text: str, file: str, rules: Sequence[Rule]) -> Suppressions:
    """The ``<!-- jacob: ... -->`` comments of ``text`` (the file named ``file``)."""
    valid: list[Suppression] = []
    bad: list[BadSuppression] = []
    for match in _DIRECTIVE.finditer(text):
        line = text.count("\n", 0, match.start()) + 1
        end_line = line + match.group(0).count("\n")
        shown = " ".join(match.group(0).split())
        form = _FORM.match(match.group(1))
        if form is None:
            reason = "expected ignore[RULES] or ignore-file[RULES]"
            bad.append(BadSuppression(file, line, shown, reason))
            continue
        whole_file = form.group(1) == "ignore-file"
        keys = [key.strip() for key in form.group(2).split(",") if key.strip()]
        if not keys:
            bad.append(BadSuppression(file, line, shown, "it names no rule"))
        for key in keys:
            try:
                selector = check_selector(key, rules)
            except SelectorError as error:
                bad.append(BadSuppression(file, line, shown, str(error)))
                continue
            locked = [r for r in rules if r.id in UNSUPPRESSIBLE and selector in (r.id, r.name)]
            if locked:
                reason = f"{locked[0].id} {locked[0].name} cannot be suppressed"
                bad.append(BadSuppression(file, line, shown, reason))
                continue
            valid.append(Suppression(file, line, end_line, selector, whole_file))
    return Suppressions(tuple(valid), tuple(bad))


def source_texts(context: CheckContext) -> dict[str, str]:
    """The text of every file a finding of ``context`` can be located in, by its shown name.

    A plain URDF is its own text; a xacro input is its source files (the top file and the
    includes its source map names, which xacro read), read from disk. A file that did not load
    has none: it is never read again (``--untrusted`` may have refused it unread), so its
    findings cannot be suppressed inline. Files that cannot be read are left out.
    """
    description = context.description
    if description is None:
        return {}
    if description.source_map is None:
        return {description.display_name: description.urdf_text}
    texts: dict[str, str] = {}
    names = {file for file, _ in description.source_map.lines.values()}
    names.add(description.display_name)
    for name in sorted(names):
        path = description.path if name == description.display_name else Path(name)
        text = _read(path) if path is not None else None
        if text is not None:
            texts[name] = text
    return texts


def _read(path: Path) -> str | None:
    try:
        if path.stat().st_size > MAX_SOURCE_BYTES:
            return None
        return path.read_bytes().decode("utf-8", errors="replace")
    except OSError:
        return None


def suppressions_of(context: CheckContext) -> Suppressions:
    """The suppressions of ``context``'s sources (read once per file, kept in its cache);
    rule selectors are checked against every registered rule, selected or not."""
    from jacobcli.checks.registry import all_rules

    cached = context.cache.get(_CACHE_KEY)
    if isinstance(cached, Suppressions):
        return cached
    rules = all_rules()
    valid: list[Suppression] = []
    bad: list[BadSuppression] = []
    for name, text in source_texts(context).items():
        if "jacob" not in text:
            continue
        found = parse_suppressions(text, name, rules)
        valid.extend(found.valid)
        bad.extend(found.bad)
    result = Suppressions(tuple(valid), tuple(bad))
    context.cache[_CACHE_KEY] = result
    return result


class Applied(NamedTuple):
    """Findings after the suppressions: kept, suppressed, and the suppressions never used."""

    kept: tuple[Finding, ...]
    suppressed: tuple[Finding, ...]
    unused: tuple[Suppression, ...]


def apply_suppressions(
    findings: Sequence[Finding], suppressions: Sequence[Suppression], ran: Mapping[str, str]
) -> Applied:
    """Split ``findings`` by ``suppressions``; ``ran`` maps the ids of the rules that ran on
    the file to their names. A suppression is unused when a rule it names ran and it covered
    no finding (a rule that did not run cannot tell)."""
    used: set[Suppression] = set()
    kept: list[Finding] = []
    suppressed: list[Finding] = []
    for finding in findings:
        covering = (
            []
            if finding.rule_id in UNSUPPRESSIBLE
            else [s for s in suppressions if s.covers(finding)]
        )
        used.update(covering)
        (suppressed if covering else kept).append(finding)
    unused = tuple(
        s
        for s in suppressions
        if s not in used and any(matches(i, n, s.selector) for i, n in ran.items())
    )
    return Applied(tuple(kept), tuple(suppressed), unused)


def unused_finding(rule: Rule, suppression: Suppression) -> Finding:
    """J011 for a suppression that suppressed nothing."""
    where = "in this file" if suppression.whole_file else "on this line or the next"
    return rule.finding(
        f"unused suppression {suppression.place()}: no {suppression.selector} finding {where}",
        Location(file=suppression.file, line=suppression.line, element="comment"),
        selector=suppression.selector,
        whole_file=suppression.whole_file,
        reason="unused",
    )


def bad_finding(rule: Rule, bad: BadSuppression) -> Finding:
    """J011 for a ``jacob:`` comment that names an unknown or unsuppressible rule."""
    return rule.finding(
        f"suppression {bad.text} suppresses nothing: {bad.reason}",
        Location(file=bad.file, line=bad.line, element="comment"),
        comment=bad.text,
        reason="invalid",
    )


def located_in_source(finding: Finding) -> bool:
    """True for J011, whose findings are located in the source files already."""
    return finding.rule_id == SUPPRESSION_RULE_ID


def suppress(context: CheckContext, findings: Sequence[Finding], runs: Sequence[Any]) -> Applied:
    """Apply the file's suppressions to ``findings``; ``runs`` are the file's
    :class:`~jacobcli.checks.report.RuleRun` records (which rules ran).

    In an include, which other robots share, a suppression is judged unused only when the
    lines it covers wrote an element of this robot (a macro this robot does not call is not
    its business), and an ``ignore-file`` there never is; the input file's always are.
    """
    found = suppressions_of(context)
    if not found.valid:
        return Applied(tuple(findings), (), ())
    ran = {
        run.rule_id: run.rule_name
        for run in runs
        if run.status.value == "ran" and run.rule_id not in UNSUPPRESSIBLE
    }
    applied = apply_suppressions(findings, found.valid, ran)
    description = context.description
    if description is None or description.source_map is None:
        return applied
    origins = set(description.source_map.lines.values())

    def judged(suppression: Suppression) -> bool:
        if suppression.file == description.display_name:
            return True
        if suppression.whole_file:
            return False
        covered = range(suppression.line, suppression.end_line + 2)
        return any((suppression.file, line) in origins for line in covered)

    return applied._replace(unused=tuple(s for s in applied.unused if judged(s)))
