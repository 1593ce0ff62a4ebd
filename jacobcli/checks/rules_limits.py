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
    neutral``), the pose the singularity and conditioning rules (J302, J303) look at, and the
    pose many simulators spawn the robot in. A neutral pose outside the limits is either a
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

    What: the URDF has ``<mimic>`` joints but the model treats them as independent joints:
    either Pinocchio could not honour the mimics (warning; the reason is quoted, e.g. a
    mimic target it cannot use), or ``--no-mimic`` asked for it (information). One finding
    per mimic joint; ``nv`` then counts the mimic joints as extra columns.

    Why: an independent mimic joint adds a Jacobian column the robot cannot drive on its own:
    rank, null space, IK steps and torques describe a different machine.

    Failing::

        <joint name="right_finger_joint" type="prismatic">
          ... <mimic joint="left_finger"/>   <!-- no joint called left_finger -->

    Passing::

        <joint name="right_finger_joint" type="prismatic">
          ... <mimic joint="left_finger_joint" multiplier="1" offset="0"/>
    """
    robot, description = context.robot, context.description
    if robot is None or description is None:
        return
    mimics = [joint for joint in description.joints if joint.mimic is not None]
    if not mimics or robot.mimic_applied:
        return
    found = registered("J132")
    requested = robot.mimic_requested
    reason = "; ".join(w for w in robot.warnings if "mimic" in w) if requested else "--no-mimic"
    for joint in mimics:
        assert joint.mimic is not None
        why = "Pinocchio could not honour the mimic joints" if requested else "--no-mimic was given"
        message = (
            f"joint '{joint.name}' mimics '{joint.mimic.joint}' but is an independent "
            f"degree of freedom ({why}; nv = {robot.nv})"
        )
        yield found.finding(
            message,
            joint_location(context, joint.name),
            severity=Severity.WARNING if requested else Severity.INFO,
            target=joint.mimic.joint,
            multiplier=joint.mimic.multiplier,
            offset=joint.mimic.offset,
            reason=reason,
            nv=robot.nv,
        )
