"""``--format junit``: JUnit XML for GitLab, Jenkins and ``colcon test-result``.

One ``<testsuite>`` per file and one ``<testcase>`` per rule and subject, passing checks
included: the per-frame rules (J2xx, J3xx) have one case per checked frame, so the count means
something (see :func:`jacobcli.checks.report.junit_cases`). A case fails (``<failure>``) when
a finding is at or above ``--fail-on``, so the failures are exactly what fails the run;
findings below the threshold (warnings by default) are listed in the case's ``<system-out>``.
``internal-error`` findings are ``<error>``s; rules whose stage was not reached are
``<skipped>``. Each suite has the file's checking ``time`` (seconds) and a ``timestamp`` (UTC,
when the report was written; the run has no other clock), the root the total time.

The dialect is the common ``junit-10`` one (Jenkins xUnit, GitLab, colcon): ``testsuites``
carries ``name``, ``tests``, ``failures``, ``errors`` and ``time``; each ``testsuite`` those and
``skipped``, ``timestamp`` and ``file``; each ``testcase`` ``name``, ``classname`` (the file) and
``time``. Text follows :mod:`jacobcli.output.text` (human text on one line, nothing XML forbids);
on a stream that cannot encode a character it is a character reference (``&#233;``).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from datetime import datetime, timezone
from typing import TYPE_CHECKING, TextIO

from jacobcli.checks.report import JUnitCase, junit_cases
from jacobcli.output.reporters import ReportStyle
from jacobcli.output.text import is_unicode_stream, one_line, xml_text

if TYPE_CHECKING:
    from jacobcli.checks.model import Finding
    from jacobcli.checks.report import CheckReport

INTERNAL_ERROR = "internal-error"


def _text(value: object) -> str:
    """XML-safe human text on one line."""
    return xml_text(value)


def _describe(finding: Finding) -> str:
    """``path:line: J201 [error] message (name)``, one line whatever the names hold."""
    line = f":{finding.location.line}" if finding.location.line else ""
    return one_line(
        f"{finding.location.file}{line}: {finding.rule_id} [{finding.severity.value}] "
        f"{finding.message} ({finding.rule_name})"
    )


def _case_element(case: JUnitCase) -> ET.Element:
    element = ET.Element("testcase", {"classname": _text(case.classname), "name": _text(case.name)})
    if case.skipped is not None:
        ET.SubElement(element, "skipped", {"message": _text(case.skipped)})
    for finding in case.failures:
        tag = "error" if finding.rule_name == INTERNAL_ERROR else "failure"
        child = ET.SubElement(
            element, tag, {"message": _text(finding.message), "type": finding.rule_id}
        )
        child.text = xml_text(_describe(finding))
    if case.notes:
        out = ET.SubElement(element, "system-out")
        out.text = xml_text("\n".join(_describe(f) for f in case.notes), lines=True)
    return element


def _counts(cases: list[JUnitCase]) -> dict[str, str]:
    failures = sum(1 for c in cases if any(f.rule_name != INTERNAL_ERROR for f in c.failures))
    errors = sum(
        1
        for c in cases
        if any(f.rule_name == INTERNAL_ERROR for f in c.failures)
        and not any(f.rule_name != INTERNAL_ERROR for f in c.failures)
    )
    skipped = sum(1 for c in cases if c.skipped is not None)
    return {
        "tests": str(len(cases)),
        "failures": str(failures),
        "errors": str(errors),
        "skipped": str(skipped),
    }


def _seconds(value: float) -> str:
    return f"{max(value, 0.0):.3f}"


def junit_document(report: CheckReport, written: datetime | None = None) -> ET.Element:
    """The ``<testsuites>`` element of a report (``written``: the suites' timestamp)."""
    cases = junit_cases(report)
    stamp = (written or datetime.now(timezone.utc)).astimezone(timezone.utc)
    timestamp = stamp.replace(tzinfo=None, microsecond=0).isoformat()
    total = sum(result.seconds for result in report.files)
    counts = _counts(cases)
    del counts["skipped"]  # not a testsuites attribute in junit-10: each suite has its count
    root = ET.Element("testsuites", {"name": "jacob check", **counts, "time": _seconds(total)})
    for result in report.files:
        own = [c for c in cases if c.classname == result.path]
        attributes = {
            "name": _text(result.path),
            **_counts(own),
            "time": _seconds(result.seconds),
            "timestamp": timestamp,
            "file": _text(result.path),
        }
        suite = ET.SubElement(root, "testsuite", attributes)
        suite.extend(_case_element(case) for case in own)
    return root


def write(report: CheckReport, stream: TextIO, style: ReportStyle) -> None:
    """Write the JUnit XML document."""
    root = junit_document(report)
    ET.indent(root)
    text = ET.tostring(root, encoding="unicode")
    if not is_unicode_stream(stream):  # still UTF-8: ASCII with character references
        text = text.encode("ascii", "xmlcharrefreplace").decode("ascii")
    stream.write('<?xml version="1.0" encoding="utf-8"?>\n')
    stream.write(text)
    stream.write("\n")
