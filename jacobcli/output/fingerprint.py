"""Finding fingerprints that stay the same across runs, checkouts and line moves.

A fingerprint hashes what identifies a problem, not where it happens to be printed: the rule,
the file relative to the repository root, the element and name it is about (and the frame of a
per-frame rule), and the message with its numbers masked (errors and condition numbers change
with the seed; the problem does not). The line and the absolute path are left out, so code
scanning and GitLab keep one alert per problem while lines above it are edited.
"""

from __future__ import annotations

import hashlib
import re
from collections.abc import Callable, Iterable, Mapping

from jacobcli.checks.model import Finding

_NUMBER = re.compile(r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?")


def message_template(message: str) -> str:
    """``message`` with every number replaced by ``#`` (``error 3.2e-05 > 1e-06`` ->
    ``error # > #``)."""
    return _NUMBER.sub("#", message)


def identity(finding: Finding, path: str) -> str:
    """The fields that identify ``finding`` in the file ``path`` (relative to the root)."""
    frame = finding.data.get("frame") if isinstance(finding.data, Mapping) else None
    location = finding.location
    parts = (
        finding.rule_id,
        path,
        location.element or "",
        location.name or "",
        frame if isinstance(frame, str) else "",
        message_template(finding.message),
    )
    return "\x1f".join(parts)


def fingerprints(findings: Iterable[Finding], path_of: Callable[[Finding], str]) -> list[str]:
    """One hex SHA-256 per finding, in order; a repeated identity gets its occurrence number
    mixed in, so that no two findings of one report share a fingerprint."""
    seen: dict[str, int] = {}
    result = []
    for finding in findings:
        key = identity(finding, path_of(finding))
        count = seen.get(key, 0)
        seen[key] = count + 1
        text = key if count == 0 else f"{key}\x1f{count}"
        result.append(hashlib.sha256(text.encode("utf-8", "surrogateescape")).hexdigest())
    return result
