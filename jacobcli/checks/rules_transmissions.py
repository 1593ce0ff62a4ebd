"""Transmission rules: J141 transmission-unknown-joint, J142 joint-without-transmission.

Which joints a description's ``<transmission>`` and ``<ros2_control>`` elements name is read
by :mod:`jacobcli.loading.transmissions`.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterator, Mapping
from typing import Any

from jacobcli.checks.model import CheckContext, Finding, Location, Severity, Stage
from jacobcli.checks.registry import rule
from jacobcli.checks.rules_common import joint_location, registered
from jacobcli.loading.transmissions import driven_joints, joint_references

DRIVABLE_TYPES = frozenset({"revolute", "continuous", "prismatic"})
"""Joint types an actuator drives (floating and planar joints place a base, fixed ones none)."""


@rule("J141", "transmission-unknown-joint", severity=Severity.ERROR, stage=Stage.DESCRIPTION)
def transmission_unknown_joint(
    context: CheckContext, options: Mapping[str, Any]
) -> Iterator[Finding]:
    """A transmission or ros2_control block names a joint the robot does not have.

    What: every joint a ROS 1 ``<transmission>`` names (``<joint name=...>``, and PR2's
    ``flexJoint``, ``rollJoint``, ``gap_joint``, ``passive_joint``,
    ``simulated_actuated_joint``) and every ``<ros2_control><joint name=...>`` must be a
    ``<joint>`` of the robot. Error, at the naming element, with the closest joint names.

    Why: the controller manager (ros_control, ros2_control) refuses to load the hardware
    interface, or silently leaves the joint without a controller; roboticstoolbox refuses the
    file. Usually a joint was renamed or a prefix was dropped, or the transmissions were
    copied from a larger robot (example-robot-data's ``talos_left_arm`` keeps the transmission
    of ``arm_left_1_joint``, a joint the cut-down arm no longer has).

    Failing::

        <joint name="shoulder" type="revolute"> ... </joint>
        <transmission name="shoulder_trans">
          <joint name="shoulder_joint"/>   <!-- no such joint -->
          <actuator name="shoulder_motor"/>
        </transmission>

    Passing::

        <transmission name="shoulder_trans">
          <joint name="shoulder"/>
          <actuator name="shoulder_motor"/>
        </transmission>
    """
    description = context.description
    if description is None:
        return
    joints = [joint.name for joint in description.joints]
    known = set(joints)
    found = registered("J141")
    for reference in joint_references(description):
        if reference.joint in known:
            continue
        close = difflib.get_close_matches(reference.joint, joints, n=3, cutoff=0.6)
        hint = f"; did you mean {', '.join(repr(n) for n in close)}?" if close else ""
        block = "<ros2_control>" if reference.source == "ros2_control" else "<transmission>"
        message = (
            f"{block} '{reference.owner}' names joint '{reference.joint}' "
            f"(<{reference.role}>), which the robot does not have{hint}"
        )
        location = Location(
            description.display_name, reference.line, reference.source, reference.joint
        )
        yield found.finding(
            message,
            location,
            joint=reference.joint,
            source=reference.source,
            owner=reference.owner,
            role=reference.role,
            suggestions=close,
        )


@rule("J142", "joint-without-transmission", severity=Severity.INFO, stage=Stage.DESCRIPTION)
def joint_without_transmission(
    context: CheckContext, options: Mapping[str, Any]
) -> Iterator[Finding]:
    """A moving joint no transmission drives, while others are driven.

    What: when the description's ``<transmission>`` or ``<ros2_control>`` elements drive some
    joints (a ros2_control joint counts with a ``<command_interface>``), each revolute,
    continuous or prismatic joint that none names, and that does not mimic another, is
    reported as information. A description without any transmission is not checked (many
    describe kinematics only).

    Why: a joint with no actuator is passive: a suspension, a caster, a spring-loaded or
    hand-moved joint. That is often intended, but a forgotten transmission leaves a joint
    without a controller, and gravity or effort checks that assume a motor there are wrong
    (J401 skips such joints).

    Failing: two joints, one transmission::

        <transmission name="shoulder_trans"><joint name="shoulder"/>...</transmission>
        <!-- nothing names "elbow" -->

    Passing::

        <transmission name="shoulder_trans"><joint name="shoulder"/>...</transmission>
        <transmission name="elbow_trans"><joint name="elbow"/>...</transmission>
    """
    description = context.description
    if description is None:
        return
    references = joint_references(description)
    driven = driven_joints(references) & {joint.name for joint in description.joints}
    if not driven:
        return
    named = {r.joint for r in references}
    found = registered("J142")
    for joint in description.joints:
        if joint.type not in DRIVABLE_TYPES or joint.mimic is not None or joint.name in driven:
            continue
        measured = " (a <ros2_control> block only measures it)" if joint.name in named else ""
        message = (
            f"{joint.type} joint '{joint.name}' is driven by no transmission{measured}, while "
            f"{len(driven)} other joint(s) are: passive, or a transmission is missing"
        )
        yield found.finding(message, joint_location(context, joint.name), joint=joint.name)
