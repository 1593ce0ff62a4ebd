"""The suppression rule (J011): a ``jacob: ignore`` comment that suppresses nothing.

Suppressions themselves are :mod:`jacobcli.checks.suppressions`. This rule's ``check`` reports
the comments that can never suppress anything (an unknown rule, J009/J010/J011, a malformed
comment); the engine reports the valid ones that covered no finding of a rule that ran.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

from jacobcli.checks.model import CheckContext, Finding, Severity, Stage
from jacobcli.checks.registry import rule
from jacobcli.checks.rules_common import registered
from jacobcli.checks.suppressions import (
    SUPPRESSION_RULE_ID,
    SUPPRESSION_RULE_NAME,
    bad_finding,
    suppressions_of,
)


@rule(SUPPRESSION_RULE_ID, SUPPRESSION_RULE_NAME, severity=Severity.WARNING, stage=Stage.INPUT)
def unused_suppression(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """A ``<!-- jacob: ignore[...] -->`` comment suppresses nothing.

    What: inline suppressions accept a finding on purpose, in the description itself.
    ``<!-- jacob: ignore[J302] -->`` on an element's line, or on the line before it, suppresses
    the findings of the named rules located on that line; ``<!-- jacob: ignore-file[J133] -->``
    anywhere in a file suppresses them in the whole file. Rules are named as ``--ignore`` names
    them: ids, prefixes or names, several comma-separated (``ignore[J302, missing-inertial]``).
    In a xacro input the comment is read in the source file and at the line where the finding
    is located (the include that wrote the element). A finding with no line (about the whole
    file) is suppressed by ``ignore-file`` only; the findings of a file that did not load
    (J001-J008) cannot be suppressed inline, since such a file is never read again (use
    ``--baseline`` or ``per-file-ignores``). Suppressed findings are counted
    (``suppressed`` in the JSON summary) and never fail the run.

    This rule reports a suppression that suppressed nothing: a rule it names ran on the file
    and found nothing there (like ruff's RUF100); a comment naming an unknown rule; a comment
    that is not ``ignore[...]`` or ``ignore-file[...]``; and a comment naming J009
    ``internal-error``, J010 ``rules-not-run`` or J011 itself, which can never be suppressed:
    a comment cannot hide that jacob crashed or did not check something. A suppression of a
    rule that did not run on the file (not selected, or its stage was not reached) is not
    reported, nor, in an include that other robots share, one whose lines wrote no element of
    this robot (an uncalled macro) or an include's ``ignore-file``. ``--ignore J011`` turns
    the rule off.

    Why: a stale suppression hides the next real defect on that line, and a misspelt one
    suppresses nothing while looking as if it did.

    Failing (the comment names a rule id that does not exist)::

        <!-- jacob: ignore[J999] -->
        <link name="base_link"/>

    Passing: ``<!-- jacob: ignore[J302] -->`` on the line before the joint whose frame J302
    reports, so the comment suppresses that finding.
    """
    me = registered(SUPPRESSION_RULE_ID)
    for bad in suppressions_of(context).bad:
        yield bad_finding(me, bad)
