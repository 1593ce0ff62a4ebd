"""Rules on joint limits and couplings: J131 neutral-outside-limits, J132 mimic treatment."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

from jacobcli.checks.model import CheckContext, Finding, Severity, Stage
from jacobcli.checks.registry import rule
from jacobcli.checks.rules_common import joint_location, registered

LIMITED_TYPES = ("revolute", "prismatic")


@rule(
    "J131",
    "neutral-outside-limits",
    severity=Severity.WARNING,
    stage=Stage.DESCRIPTION,
    options={"tolerance": 1e-9},
)
def neutral_outside_limits(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """The neutral configuration (every joint at 0) lies outside a joint's limits.

    What: a revolute or prismatic joint whose ``[lower, upper]`` does not contain its neutral
    value: 0, or for an honoured mimic joint its ``offset`` (``q = multiplier * 0 + offset``).
    Joints with inverted limits are left to J114. Option ``tolerance`` (rad or m, default 1e-9).

    Why: q = 0 is Pinocchio's ``neutral`` configuration and jacob's default (``--config
    neutral``), the pose the singularity and conditioning rules (J302, J303) look at (clamped
    into the limits: the reference configuration), and the pose many simulators spawn the
    robot in. A neutral pose outside the limits is either a
    limit typo (degrees, a sign) or a robot whose zero really is out of range (then use
    ``--config mid`` and document it).

    Failing::

        <limit lower="0.2" upper="2.5" effort="30" velocity="2"/>

    Passing::

        <limit lower="-0.2" upper="2.5" effort="30" velocity="2"/>
    """
    description = context.description
    if description is None:
        return
    tolerance = float(options["tolerance"])
    found = registered("J131")
    honour_mimics = context.load_options.mimic
    for joint in description.joints:
        if joint.type not in LIMITED_TYPES or (joint.lower is None and joint.upper is None):
            continue
        lower = joint.lower if joint.lower is not None else 0.0
        upper = joint.upper if joint.upper is not None else 0.0
        if lower > upper:
            continue
        value = joint.mimic.offset if joint.mimic is not None and honour_mimics else 0.0
        if lower - tolerance <= value <= upper + tolerance:
            continue
        unit = "rad" if joint.type == "revolute" else "m"
        side, by = ("lower", lower - value) if value < lower else ("upper", value - upper)
        what = "mimic offset" if value != 0.0 else "neutral value"
        message = (
            f"joint '{joint.name}': {what} {value:g} {unit} is outside its limits "
            f"[{lower:g}, {upper:g}] {unit} (beyond the {side} limit by {by:.3g} {unit})"
        )
        yield found.finding(
            message,
            joint_location(context, joint.name),
            value=value,
            lower=lower,
            upper=upper,
            unit=unit,
            tolerance=tolerance,
        )


@rule(
    "J132",
    "mimic-treated-as-independent",
    severity=Severity.WARNING,
    stage=Stage.MODEL,
)
def mimic_treated_as_independent(
    context: CheckContext, options: Mapping[str, Any]
) -> Iterator[Finding]:
    """A mimic joint is modelled as an independent degree of freedom.

    What: a moving joint with a ``<mimic>`` that the model does not make follow its target,
    with the reason: its target is missing, fixed or itself (J116-J118), it is part of a mimic
    cycle (J119), it sits above the joint it follows in the tree, or Pinocchio cannot drive it
    from its target (a prismatic joint following a continuous joint). ``--no-mimic`` asking for
    it is information. One finding per such joint; ``nv`` then counts it as an extra column.
    jacob honours the rest: a mimic whose name sorts before its target's, a continuous joint
    mimicking a revolute one (and back), and a mimic of a mimic (composed onto the joint at the
    end of the chain).

    Why: an independent mimic joint adds a Jacobian column the robot cannot drive on its own:
    rank, null space, IK steps and torques describe a different machine.

    Failing::

        <joint name="right_finger_joint" type="prismatic">
          ... <mimic joint="left_finger"/>   <!-- no joint called left_finger -->

    Passing::

        <joint name="right_finger_joint" type="prismatic">
          ... <mimic joint="left_finger_joint" multiplier="1" offset="0"/>
    """
    robot = context.robot
    if robot is None:
        return
    found = registered("J132")
    asked = not robot.mimic_requested
    for decision in robot.mimics:
        if decision.honoured:
            continue
        message = (
            f"joint '{decision.joint}' mimics '{decision.target}' but is an independent "
            f"degree of freedom ({decision.reason}; nv = {robot.nv})"
        )
        yield found.finding(
            message,
            joint_location(context, decision.joint),
            severity=Severity.INFO if asked else Severity.WARNING,
            target=decision.target,
            multiplier=decision.multiplier,
            offset=decision.offset,
            reason=decision.reason,
            nv=robot.nv,
        )
