"""Which rules run, on which files, at which severity.

A rule is named by its id (``J201``), an id prefix (``J2``, ``J20``; ``J`` or ``ALL`` for
every rule) or its kebab-case name (``jacobian-fd-mismatch``). ``select`` (empty: every rule)
is applied first, then ``ignore``; per-file ignores remove rules for files matching a glob;
severity overrides replace a rule's severity, the most specific key winning (id or name over a
longer prefix over a shorter one).
"""

from __future__ import annotations

import contextlib
import fnmatch
import functools
import re
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path, PurePath
from types import MappingProxyType
from typing import NamedTuple

from jacobcli.checks.model import Finding, Rule, Severity

_ID = re.compile(r"^J\d{3}$")
_PREFIX = re.compile(r"^J\d{0,2}$")


class SelectorError(ValueError):
    """A rule selector names no rule (the caller adds where it came from)."""


def check_selector(key: str, rules: Sequence[Rule]) -> str:
    """Return ``key`` normalised (ids upper-case), or raise :class:`SelectorError`."""
    text = key.strip()
    upper = text.upper()
    if upper in ("ALL", "J"):
        return upper
    if _PREFIX.match(upper):
        if any(rule.id.startswith(upper) for rule in rules):
            return upper
        raise SelectorError(f"no rule id starts with '{text}' ({_id_range(rules)})")
    if _ID.match(upper):
        if any(rule.id == upper for rule in rules):
            return upper
        raise SelectorError(f"unknown rule id '{text}' ({_id_range(rules)})")
    if any(rule.name == text for rule in rules):
        return text
    raise SelectorError(
        f"unknown rule '{text}' (expected an id like J201, a prefix like J2, or a name)"
    )


def _id_range(rules: Sequence[Rule]) -> str:
    """``rules are J001-J401`` (or ``no rules``), for the message of an unknown selector."""
    ids = sorted(rule.id for rule in rules)
    return f"rules are {ids[0]}-{ids[-1]}; jacob rule --all lists them" if ids else "no rules"


def matches(rule_id: str, rule_name: str, key: str) -> bool:
    """True when selector ``key`` names the rule ``rule_id`` / ``rule_name``."""
    upper = key.upper()
    if upper in ("ALL", "J"):
        return True
    if _ID.match(upper):
        return rule_id == upper
    if _PREFIX.match(upper):
        return rule_id.startswith(upper)
    return rule_name == key


def _specificity(key: str) -> int:
    upper = key.upper()
    if upper in ("ALL", "J"):
        return 0
    if _PREFIX.match(upper):
        return len(upper)
    return 10  # a full id or a name


class RuleSelection(NamedTuple):
    """Selection, ignores, per-file ignores and severity overrides, already validated."""

    select: tuple[str, ...] = ()
    ignore: tuple[str, ...] = ()
    severity: Mapping[str, Severity] = MappingProxyType({})
    per_file_ignores: tuple[tuple[str, tuple[str, ...]], ...] = ()
    """(glob, selectors) pairs; globs are matched against the path relative to ``root``."""
    root: str | None = None

    def selected(self, rules: Iterable[Rule]) -> list[Rule]:
        """The rules that run at all: selected, then not ignored."""
        chosen = []
        for rule in rules:
            if self.select and not any(matches(rule.id, rule.name, key) for key in self.select):
                continue
            if any(matches(rule.id, rule.name, key) for key in self.ignore):
                continue
            chosen.append(rule)
        return chosen

    def ignored_for(self, path: str) -> tuple[str, ...]:
        """The selectors per-file-ignored for ``path``."""
        candidates = _path_forms(path, self.root)
        ignored: list[str] = []
        for glob, keys in compiled_globs(self.per_file_ignores):
            if any(glob.matches(form) for form in candidates):
                ignored.extend(keys)
        return tuple(ignored)

    def rules_for(self, rules: Iterable[Rule], path: str) -> list[Rule]:
        """The selected rules that apply to ``path`` (per-file ignores removed)."""
        ignored = self.ignored_for(path)
        return [
            r for r in self.selected(rules) if not any(matches(r.id, r.name, k) for k in ignored)
        ]

    def severity_of(self, rule_id: str, rule_name: str) -> Severity | None:
        """The overriding severity for a rule, or None to keep the finding's own."""
        best: tuple[int, Severity] | None = None
        for key, level in self.severity.items():
            if matches(rule_id, rule_name, key):
                rank = _specificity(key)
                if best is None or rank > best[0]:
                    best = (rank, level)
        return best[1] if best else None

    def apply_severity(self, finding: Finding) -> Finding:
        """``finding`` with its rule's severity override applied."""
        level = self.severity_of(finding.rule_id, finding.rule_name)
        if level is None or level == finding.severity:
            return finding
        return finding._replace(severity=level)


class Glob:
    """One ``fnmatch`` glob, prepared once: literal and ``*``-only globs match without a regex.

    ``*`` matches any text (``/`` included, as :func:`fnmatch.fnmatchcase`); a glob with ``?``
    or ``[...]`` is compiled to a regex on first use. Matching a ``*``-only glob is linear in
    the text, so thousands of per-file-ignores cost thousands of string tests per file.
    """

    def __init__(self, pattern: str) -> None:
        self.pattern = pattern
        self._parts = pattern.split("*") if not any(c in pattern for c in "?[") else None
        self._regex: re.Pattern[str] | None = None

    def matches(self, text: str) -> bool:
        """True when ``text`` matches the glob (as ``fnmatch.fnmatchcase``)."""
        parts = self._parts
        if parts is None:
            if self._regex is None:
                self._regex = re.compile(fnmatch.translate(self.pattern))
            return self._regex.match(text) is not None
        if len(parts) == 1:
            return text == parts[0]
        first, *middle, last = parts
        if len(text) < len(first) + len(last) or not text.startswith(first):
            return False
        if not text.endswith(last):
            return False
        position, end = len(first), len(text) - len(last)
        for part in middle:
            found = text.find(part, position, end)
            if found < 0:
                return False
            position = found + len(part)
        return True


@functools.lru_cache(maxsize=16)
def compiled_globs(
    pairs: tuple[tuple[str, tuple[str, ...]], ...],
) -> tuple[tuple[Glob, tuple[str, ...]], ...]:
    """The per-file-ignores ``(glob, selectors)`` pairs with each glob prepared once per run.

    The run calls this before checking (so forked children inherit it), and each child
    matches its file against the prepared globs.
    """
    return tuple((Glob(pattern), keys) for pattern, keys in pairs)


def _path_forms(path: str, root: str | None) -> list[str]:
    """``path`` as given, relative to ``root`` (when inside it), and its file name (posix)."""
    pure = PurePath(path)
    forms = [pure.as_posix(), pure.name]
    if root is not None:
        with contextlib.suppress(ValueError, OSError):
            forms.append(Path(path).resolve().relative_to(Path(root).resolve()).as_posix())
    return forms
