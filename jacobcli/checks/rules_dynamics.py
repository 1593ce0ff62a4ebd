"""Dynamics rules: J133 missing-inertial and J401 effort-below-gravity.

A *body* is what Pinocchio simulates as one rigid body: the child link of a moving joint plus
every link attached below it through fixed joints (their inertias are merged). With a
``free-flyer`` or ``planar`` root joint the root link's body moves too.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import TYPE_CHECKING, Any

import numpy as np
from lxml import etree

from jacobcli.checks.actuation import Actuation, read_actuation
from jacobcli.checks.model import CheckContext, Finding, Severity, Stage
from jacobcli.checks.registry import rule
from jacobcli.checks.rules_common import (
    as_list,
    column_finding,
    file_location,
    link_location,
    model_rule,
    owner_joint,
    registered,
    sample_configurations,
)
from jacobcli.commands.joint_columns import joint_columns
from jacobcli.commands.torque import gravity_torques
from jacobcli.numerics.statics import effort_ratios

if TYPE_CHECKING:
    from jacobcli.kinematics.robot import Robot
    from jacobcli.loading.description import Description


def moving_bodies(description: Description, root_moves: bool) -> dict[str, list[str]]:
    """``body link -> links merged into it`` for every body that some joint moves."""
    fixed_children: dict[str, list[str]] = {}
    heads: list[str] = [description.root_link] if root_moves and description.root_link else []
    for joint in description.joints:
        if joint.type == "fixed":
            fixed_children.setdefault(joint.parent, []).append(joint.child)
        else:
            heads.append(joint.child)
    bodies: dict[str, list[str]] = {}
    for head in heads:
        merged, pending = [], [head]
        while pending:
            link = pending.pop()
            merged.append(link)
            pending.extend(fixed_children.get(link, ()))
        bodies[head] = merged
    return bodies


@rule("J133", "missing-inertial", severity=Severity.WARNING, stage=Stage.DESCRIPTION)
def missing_inertial(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """A moving body has no ``<inertial>``: gravity and dynamics leave it out.

    What: the child link of a moving joint, and every link fixed to it, lack ``<inertial>``,
    so Pinocchio gives that rigid body zero mass (a link without ``<inertial>`` that is fixed
    to a link with one is fine: their inertias are merged). Warning. If *no* link of the robot
    has an ``<inertial>`` the description is kinematics-only: one information finding for the
    file instead, and J401 does not run.

    Why: gravity torques, inverse dynamics and simulation silently ignore the body; a gripper
    or tool without mass makes every torque check optimistic. Massless intermediate links
    (two joints with coincident origins) are a common modelling choice: give them a small
    inertial, or lower this rule's severity in the configuration.

    Failing::

        <joint name="wrist" type="revolute"> ... <child link="hand"/> ... </joint>
        <link name="hand"/>

    Passing::

        <link name="hand">
          <inertial><mass value="0.6"/>
            <inertia ixx="1e-3" ixy="0" ixz="0" iyy="1e-3" iyz="0" izz="1e-3"/></inertial>
        </link>
    """
    description = context.description
    if description is None:
        return
    found = registered("J133")
    if all(link.mass is None for link in description.links):
        message = f"no link has an <inertial> ({len(description.links)} links): kinematics only"
        yield found.finding(message, file_location(context), severity=Severity.INFO)
        return
    masses = {link.name: link.mass for link in description.links}
    movers = {joint.child: joint.name for joint in description.joints if joint.type != "fixed"}
    root_moves = context.load_options.root_joint != "fixed"
    for head, merged in moving_bodies(description, root_moves).items():
        if any(masses.get(link) is not None for link in merged):
            continue
        mover = movers.get(head, f"{context.load_options.root_joint} root joint")
        fixed = f" nor the {len(merged) - 1} link(s) fixed to it" if len(merged) > 1 else ""
        message = (
            f"link '{head}' (moved by '{mover}') has no <inertial>{fixed}: "
            "it is massless for gravity and dynamics"
        )
        yield found.finding(message, link_location(context, head), joint=mover, merged=merged)


@model_rule(
    "J401", "effort-below-gravity", {"samples": 16, "seed": 0, "margin": 1.0}, Severity.WARNING
)
def effort_below_gravity(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """A joint's motor alone cannot hold the robot against gravity at some configuration.

    What: the gravity torque ``g(q)`` (``pinocchio.computeGeneralizedGravity``, the torque
    library of ``jacob torque --gravity``) is evaluated at the neutral configuration and at
    ``samples`` seeded random configurations inside the limits (``seed``); a finding names
    each joint whose ``|g_i(q)|`` exceeds ``margin`` times its URDF ``effort`` limit, at its
    worst configuration. Joints without a finite positive effort limit are skipped (a zero
    limit is J115's finding); a robot with no inertial data at all is skipped (see J133).

    Only what a motor must hold is judged, as far as the description tells:

    - a joint with no actuator is skipped: the description names its actuated joints (a
      ``<transmission>``, or a ``<ros2_control>`` joint with a command interface) and not
      this one (TIAGo's passive suspension), or a spring holds it (``<dynamics
      spring_stiffness>``, Gazebo ``<springStiffness>``), or it is a mimic joint Pinocchio
      could not honour (its target's actuator drives it);
    - the weight of a link whose gravity the description turns off (Gazebo
      ``<turnGravityOff>true</turnGravityOff>`` or ``<gravity>false</gravity>``: a spring
      counterbalance, as on PR2's arms) is left out of ``g(q)``.

    Every finding's data says what was left out and why (``skipped``: joint -> reason;
    ``counterbalanced_links``).

    Why: a robot that cannot hold itself up cannot do anything else; usually the effort is
    in the wrong unit, or a mass is (kg written as g).

    Failing: a 1 m link of 5 kg on a horizontal shoulder needs about 24.5 N m::

        <limit lower="-1.57" upper="1.57" effort="10" velocity="2"/>

    Passing::

        <limit lower="-1.57" upper="1.57" effort="60" velocity="2"/>
    """
    robot = context.robot
    if robot is None or robot.nv == 0:
        return
    if all(link.mass is None for link in robot.description.links):
        return
    samples, seed, margin = int(options["samples"]), int(options["seed"]), float(options["margin"])
    actuation = read_actuation(robot.description)
    skipped = unactuated_joints(robot, actuation)
    held = sorted(
        link.name
        for link in robot.description.links
        if link.name in actuation.weightless and link.mass
    )
    loaded = robot_without_weight(context, frozenset(held)) if held else robot
    columns = joint_columns(robot)
    configurations = sample_configurations(robot, samples, seed)
    torques = np.array([gravity_torques(loaded, q) for _, q in configurations])
    ratios = np.array([effort_ratios(t, columns.effort_limits) for t in torques])
    found = registered("J401")
    for column, label in enumerate(columns.labels):
        if not columns.effort_limits[column] > 0 or owner_joint(robot, label) in skipped:
            continue  # a zero or negative effort is J115's finding
        column_ratios = np.nan_to_num(ratios[:, column], nan=-1.0)
        worst = int(np.argmax(column_ratios))
        if column_ratios[worst] <= margin:
            continue
        torque, limit = float(torques[worst, column]), float(columns.effort_limits[column])
        unit = columns.effort_units[column]
        where, q = configurations[worst]
        left_out = f" (the weight of {len(held)} counterbalanced link(s) left out)" if held else ""
        message = (
            f"joint '{label}': the motor alone cannot hold the robot against gravity at "
            f"{where}: it needs {abs(torque):.4g} {unit}, above its effort limit {limit:.4g} "
            f"{unit} (x{column_ratios[worst]:.3g}){left_out}"
        )
        yield column_finding(
            found,
            context,
            label,
            message,
            torque=torque,
            effort_limit=limit,
            ratio=float(column_ratios[worst]),
            margin=margin,
            configuration=where,
            q=as_list(q),
            samples=samples,
            seed=seed,
            skipped=skipped,
            counterbalanced_links=held,
        )


def unactuated_joints(robot: Robot, actuation: Actuation) -> dict[str, str]:
    """``joint -> why no motor holds it`` for the moving joints the description says so of."""
    skipped: dict[str, str] = {}
    for joint in robot.joints:
        if joint.nv == 0:
            continue
        urdf = robot.description.urdf_joint(joint.name)
        if urdf is not None and urdf.mimic is not None:
            skipped[joint.name] = f"mimics '{urdf.mimic.joint}': its target's actuator drives it"
        elif joint.name in actuation.springs:
            stiffness = actuation.springs[joint.name]
            skipped[joint.name] = f"a spring holds it (stiffness {stiffness:g})"
        elif actuation.actuated and joint.name not in actuation.actuated:
            skipped[joint.name] = (
                "no <transmission> or <ros2_control> command interface names it, while "
                f"{len(actuation.actuated)} other joint(s) have one"
            )
    return skipped


def robot_without_weight(context: CheckContext, links: frozenset[str]) -> Robot:
    """The checked robot rebuilt with the ``<inertial>`` of ``links`` removed (for g(q) only)."""
    from jacobcli.loading.loader import robot_from_description
    from jacobcli.loading.xml_strict import parse_strict

    robot = context.robot
    assert robot is not None
    description = robot.description
    root = parse_strict(description.urdf_text.encode(), description.display_name)
    for link in root.iterfind("link"):
        inertial = link.find("inertial")
        if link.get("name") in links and inertial is not None:
            link.remove(inertial)
    text = etree.tostring(root, encoding="unicode")
    return robot_from_description(description._replace(urdf_text=text), context.load_options)
