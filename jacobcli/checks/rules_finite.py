"""J143 non-finite-kinematics: the model's placements, Jacobians or gravity overflow.

The rule probes the checked frames itself; every other model rule that meets a non-finite
result (:class:`~jacobcli.errors.NonFiniteKinematicsError`, raised at the kinematics seam
:mod:`jacobcli.kinematics.finite`) reports it through :func:`non_finite_findings` instead of
crashing into ``J009 internal-error``, so a NaN Jacobian never passes a gate.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

from jacobcli.checks.model import CheckContext, Finding, Severity
from jacobcli.checks.rules_common import (
    file_location,
    frame_location,
    joint_location,
    model_rule,
    registered,
    sample_configurations,
)
from jacobcli.errors import NonFiniteKinematicsError

RULE_ID = "J143"
_REPORTED = "non-finite:reported"
"""``context.cache`` key: the causes already reported for this file (one finding each)."""


@model_rule(RULE_ID, "non-finite-kinematics", {"samples": 8, "seed": 0})
def non_finite_kinematics(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """The model's kinematics is not finite: a placement, Jacobian or gravity torque overflows.

    What: every number of the file may be finite and still overflow double precision once
    composed: two joint origins of ``1e308`` along a chain place the next link at infinity,
    and its Jacobian, its singular values and its gravity torque are NaN or infinite. The
    rule evaluates each checked frame's placement and Jacobian, and the gravity torques, at
    the neutral configuration and ``samples`` seeded random ones; the finding names the
    quantity, the configuration and the first joint whose world placement overflows. Any
    other model rule that meets a non-finite result reports it as this finding (under its
    own id, as "could not be checked", when J143 is not selected), never as an internal error.

    Why: no verdict can be drawn from NaN (it compares false with every tolerance), so a
    model jacob cannot evaluate must fail the gate. Origins this large are a units or
    generator bug (J124 warns from 10 m).

    Failing: origins at the limit of double precision::

        <joint name="j2" type="revolute"><origin xyz="1e308 1e308 0"/> ...
        <joint name="j3" type="revolute"><origin xyz="1e308 1e308 0"/> ...

    Passing: origins in metres::

        <joint name="j2" type="revolute"><origin xyz="0.3 0 0"/> ...
    """
    robot = context.robot
    if robot is None:
        return
    from jacobcli.commands.torque import gravity_torques
    from jacobcli.kinematics.reference import Reference

    configurations = sample_configurations(robot, int(options["samples"]), int(options["seed"]))
    massive = any(link.mass for link in robot.description.links)
    for _, q in configurations:
        try:
            for frame in context.frames:
                robot.frame_placement(q, frame)
                robot.frame_jacobian(q, frame, Reference.LOCAL_WORLD_ALIGNED)
            if massive:
                gravity_torques(robot, q)
        except NonFiniteKinematicsError as error:
            yield from non_finite_findings(context, error, RULE_ID)
            return


def non_finite_findings(
    context: CheckContext, error: NonFiniteKinematicsError, met_by: str
) -> Iterator[Finding]:
    """The finding for ``error``, met while running rule ``met_by`` (none if already reported).

    It is J143's when J143 runs on the file, else ``met_by``'s own (error severity: the rule
    could not check the model). One finding per overflowing joint (or quantity) and file.
    """
    reported: set[tuple[str, str]] = context.cache.setdefault(_REPORTED, set())
    selected = context.rule_ids is None or RULE_ID in context.rule_ids
    owner = RULE_ID if selected else met_by
    key = (owner, error.joint or error.quantity)
    if key in reported:
        return
    reported.add(key)
    message = " ".join(error.message.split())
    if owner != RULE_ID:
        message = f"could not be checked: {message}"
    if error.joint is not None:
        where = joint_location(context, error.joint)
    elif error.frame is not None:
        where = frame_location(context, error.frame)
    else:
        where = file_location(context)
    yield registered(owner).finding(
        message,
        where,
        severity=Severity.ERROR,
        quantity=error.quantity,
        frame=error.frame,
        joint=error.joint,
        q=error.configuration,
        met_by=met_by,
    )
