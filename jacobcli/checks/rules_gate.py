"""The gate's own rule (J010): selected rules that could not run on a file are a finding.

The engine (:mod:`jacobcli.checks.engine`) decides which rules ran; it reports J010 itself after
the stages, so the rule's ``check`` here finds nothing on its own.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

from jacobcli.checks.model import CheckContext, Finding, Severity, Stage
from jacobcli.checks.registry import rule

RULES_NOT_RUN_ID = "J010"
RULES_NOT_RUN_NAME = "rules-not-run"


@rule(RULES_NOT_RUN_ID, RULES_NOT_RUN_NAME, severity=Severity.ERROR, stage=Stage.INPUT)
def rules_not_run(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """Selected rules could not run on this file, and no error already says why.

    What: the model stage (or the description stage) was not reached, so the rules you selected
    there did not run: the file did not load, its kinematic tree is invalid, or Pinocchio could
    not build the model; and the finding that says so was ignored or downgraded below error
    (``--ignore J002``, ``--severity J113=warning``). The message names the rules and the cause.
    A file that did not load while only input rules that found nothing were selected
    (``--select J002`` on malformed XML) is J010 too: nothing in it was checked.
    It is not reported when an error finding already stops the file (one cause, one error), nor
    for a file that is not a robot (J004 reports that). It applies whatever ``--select`` says;
    only ``--ignore J010`` turns it off: no inline ``jacob: ignore`` comment suppresses it (J011
    reports such a comment) and no ``--baseline`` accepts it.

    Why: a gate must never be green for a file it could not check. An ignored error still
    stops the model from being built; without this finding the run would pass with
    ``frames: []``.

    Failing (``--ignore J104``: the joint's child link is not declared, so no model can be
    built and the J2xx/J3xx rules cannot run)::

        <link name="a"/>
        <joint name="j1" type="revolute"><parent link="a"/><child link="b"/>
          <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>

    Passing: the same robot with ``<link name="b"/>`` declared, so every rule runs.
    """
    return iter(())
