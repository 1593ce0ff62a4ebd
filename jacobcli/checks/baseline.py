"""``--baseline``: findings accepted on a legacy repository, so only new ones fail.

A baseline file (JSON, ``jacobcli/schema/baseline.schema.json``) lists findings by rule id,
file path (relative to the baseline's directory, ``/``-separated), element, subject (the frame,
joint or link) and a fingerprint of the message with every number taken out, so an edit above
a finding (its line moves) or a changed value of the same defect keeps it accepted. Entries
are matched as a multiset: two identical findings need two entries. J009 ``internal-error`` and
J010 ``rules-not-run`` are never written nor accepted: a baseline cannot hide that jacob did not
check something.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
from collections import Counter
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any, NamedTuple

from jacobcli.checks.model import Finding
from jacobcli.checks.report import CheckReport, finding_subject
from jacobcli.errors import UsageError

BASELINE_VERSION = 1
NEVER_BASELINED = frozenset({"J009", "J010"})
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
_FINGERPRINT = re.compile(r"^[0-9a-f]{16}$")
_KEYS = ("rule", "name", "file", "element", "subject", "fingerprint")


class BaselineEntry(NamedTuple):
    """One accepted finding."""

    rule: str
    name: str
    file: str
    element: str | None
    subject: str
    fingerprint: str

    def key(self) -> tuple[str, str, str | None, str, str]:
        """What matching compares (the rule name may be renamed, its id never changes)."""
        return (self.rule, self.file, self.element, self.subject, self.fingerprint)

    def as_json(self) -> dict[str, Any]:
        """The entry as written in the baseline file."""
        return dict(zip(_KEYS, self, strict=True))


def fingerprint(finding: Finding) -> str:
    """16 hex digits of the rule id and the message with its numbers replaced by ``#``."""
    text = _NUMBER.sub("#", " ".join(finding.message.split()))
    return hashlib.sha256(f"{finding.rule_id}\n{text}".encode()).hexdigest()[:16]


def relative_file(file: str, root: Path) -> str:
    """``file`` (as findings name it) relative to ``root``, ``/``-separated."""
    if file.startswith("<"):  # <stdin>
        return file
    try:
        return Path(os.path.relpath(os.path.abspath(file), os.path.abspath(root))).as_posix()
    except ValueError:  # another drive
        return Path(os.path.abspath(file)).as_posix()


def entry_of(finding: Finding, root: Path) -> BaselineEntry:
    """The baseline entry of ``finding`` for a baseline in directory ``root``."""
    return BaselineEntry(
        rule=finding.rule_id,
        name=finding.rule_name,
        file=relative_file(finding.location.file, root),
        element=finding.location.element,
        subject=finding_subject(finding),
        fingerprint=fingerprint(finding),
    )


def baseline_entries(report: CheckReport, path: Path) -> tuple[BaselineEntry, ...]:
    """The entries accepting every current finding of ``report`` (J009/J010 aside), sorted,
    for a baseline written to ``path``."""
    root = path.absolute().parent
    return tuple(
        sorted(entry_of(f, root) for f in report.findings() if f.rule_id not in NEVER_BASELINED)
    )


def baseline_text(entries: Sequence[BaselineEntry]) -> str:
    """The baseline file holding ``entries``."""
    document = {
        "baseline_version": BASELINE_VERSION,
        "tool": "jacob",
        "findings": [entry.as_json() for entry in entries],
    }
    return json.dumps(document, indent=2, ensure_ascii=False) + "\n"


def load_baseline(path: Path) -> tuple[BaselineEntry, ...]:
    """The entries of the baseline file ``path``; a bad file is a :class:`UsageError`."""
    where = f"--baseline {path}"
    try:
        document = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise UsageError(f"{where}: no such file (write one with --write-baseline)") from None
    except (OSError, UnicodeDecodeError) as error:
        raise UsageError(f"{where}: cannot read it: {error}") from None
    except json.JSONDecodeError as error:
        raise UsageError(f"{where}: not JSON (line {error.lineno}: {error.msg})") from None
    if not isinstance(document, dict) or document.get("baseline_version") != BASELINE_VERSION:
        raise UsageError(
            f"{where}: not a jacob baseline of version {BASELINE_VERSION} "
            "(expected an object with baseline_version 1)"
        )
    items = document.get("findings")
    if not isinstance(items, list):
        raise UsageError(f"{where}: 'findings' must be a list")
    return tuple(_entry(item, number, where) for number, item in enumerate(items))


def _entry(item: Any, number: int, where: str) -> BaselineEntry:
    if not isinstance(item, dict) or set(item) != set(_KEYS):
        raise UsageError(f"{where}: findings[{number}] must have exactly {', '.join(_KEYS)}")
    texts = ("rule", "name", "file", "subject", "fingerprint")
    if not all(isinstance(item[key], str) for key in texts) or not (
        item["element"] is None or isinstance(item["element"], str)
    ):
        raise UsageError(f"{where}: findings[{number}]: every value must be a string")
    if not re.fullmatch(r"J\d{3}", item["rule"]) or not _FINGERPRINT.match(item["fingerprint"]):
        raise UsageError(f"{where}: findings[{number}]: bad rule id or fingerprint")
    return BaselineEntry(*(item[key] for key in _KEYS))


def apply_baseline(
    report: CheckReport, entries: Sequence[BaselineEntry], path: Path
) -> CheckReport:
    """``report`` with the findings ``entries`` accept moved to each file's ``baselined``,
    and the entries that matched nothing in ``baseline_unmatched``.

    Only entries this run could have matched count as unmatched: their file was checked (or
    a finding is located in it, an include) and their rule ran. A run on the changed files
    alone (pre-commit), or with ``--select``, leaves the other entries alone.
    """
    root = path.absolute().parent
    left = Counter(entry.key() for entry in entries)
    seen = _files_seen(report, root)
    ran = {run.rule_id for r in report.checked() for run in r.runs if run.status.value == "ran"}
    files = []
    for result in report.files:
        kept: list[Finding] = []
        accepted: list[Finding] = []
        for finding in result.findings:
            key = entry_of(finding, root).key()
            if finding.rule_id not in NEVER_BASELINED and left[key] > 0:
                left[key] -= 1
                accepted.append(finding)
            else:
                kept.append(finding)
        files.append(result._replace(findings=tuple(kept), baselined=tuple(accepted)))
    checked = [e for e in entries if e.file in seen and e.rule in ran]
    return report._replace(files=tuple(files), baseline_unmatched=_unmatched(checked, left))


def _files_seen(report: CheckReport, root: Path) -> set[str]:
    """The checked files and the files their findings are located in, as entries name them."""
    seen = set()
    for result in report.checked():
        seen.add(relative_file(result.path, root))
        for finding in (*result.findings, *result.suppressed):
            seen.add(relative_file(finding.location.file, root))
    return seen


def _unmatched(entries: Iterable[BaselineEntry], left: Counter[Any]) -> tuple[BaselineEntry, ...]:
    unmatched = []
    for entry in entries:
        if left[entry.key()] > 0:
            left[entry.key()] -= 1
            unmatched.append(entry)
    return tuple(unmatched)
