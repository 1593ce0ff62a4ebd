"""Dynamics rules: J133 missing-inertial, J134 massless-joint-load, J401 effort-below-gravity.

J133 and J134 judge masses where they matter: a moving joint that moves no mass at all (a
singular joint-space inertia matrix). A massless link fixed to a massive one, or between two
joints whose child carries mass, is a normal modelling choice and not reported.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np
from lxml import etree

from jacobcli.checks.actuation import Actuation, read_actuation
from jacobcli.checks.link_tree import LinkTree
from jacobcli.checks.model import CheckContext, Finding, Severity, Stage
from jacobcli.checks.registry import rule
from jacobcli.checks.rules_common import (
    as_list,
    column_finding,
    file_location,
    joint_location,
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
    from jacobcli.loading.description import Description, UrdfJoint, UrdfLink


class MasslessLoad(NamedTuple):
    """A moving joint whose every moved link is massless (J133, J134)."""

    joint: UrdfJoint
    links: list[str]
    zero_mass_links: list[str]


def massless_loads(description: Description) -> list[MasslessLoad]:
    """The topmost moving joints that move no mass at all.

    Every link a joint moves (its child and everything below it, through any joint) has no
    ``<inertial>`` or a zero mass, and, for a joint that only rotates, no rotational inertia
    either: the joint-space inertia matrix then has a zero row (it is singular). A joint
    below one already found is not listed again. Linear in the number of links.
    """
    links = {link.name: link for link in description.links}
    tree = LinkTree(description)
    order = tree.top_down()
    massive = {name: bool(link.mass) for name, link in links.items()}
    turning = {name: _moment(link) for name, link in links.items()}
    for joint in reversed(order):  # children before parents: subtree sums
        massive[joint.parent] = massive.get(joint.parent, False) or massive.get(joint.child, False)
        turning[joint.parent] = turning.get(joint.parent, False) or turning.get(joint.child, False)
    found: list[MasslessLoad] = []
    covered: set[str] = set()
    for joint in order:
        if joint.type == "fixed" or joint.parent in covered or massive.get(joint.child, False):
            continue
        if joint.type in ("revolute", "continuous") and turning.get(joint.child, False):
            continue
        moved = [name for name in tree.subtree(joint.child) if name in links]
        covered.update(moved)
        zeros = [name for name in moved if links[name].mass == 0.0]
        found.append(MasslessLoad(joint, moved, zeros))
    return found


@rule("J133", "missing-inertial", severity=Severity.WARNING, stage=Stage.DESCRIPTION)
def missing_inertial(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """A moving joint moves no mass: no link it moves has an ``<inertial>``.

    What: the child link of a moving joint and every link below it (through any joint) lack
    ``<inertial>``, so Pinocchio gives everything the joint moves zero mass and its
    joint-space inertia matrix is singular. One finding per topmost such joint, at its child
    link. A link without ``<inertial>`` fixed to a massive link (their inertias are merged),
    or between two joints whose child has mass (a spherical joint written as three revolute
    joints with massless "virtual" links between them) is a normal modelling choice and not
    reported; a zero written as ``<mass value="0"/>`` is J134's. If *no* link of the robot
    has an ``<inertial>`` the description is kinematics-only: one information finding for the
    file instead, and J401 does not run.

    Why: gravity torques, inverse dynamics and simulation silently ignore the body; a gripper
    or tool without mass makes every torque check optimistic, and forward dynamics divides
    by zero.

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
    for load in massless_loads(description):
        if load.zero_mass_links:
            continue  # a mass written as 0: J134's
        joint, head = load.joint, load.joint.child
        more = f" nor the {len(load.links) - 1} link(s) below it" if len(load.links) > 1 else ""
        message = (
            f"link '{head}' (moved by '{joint.name}') has no <inertial>{more}: the joint "
            "moves no mass (gravity and dynamics leave it out; its inertia matrix is singular)"
        )
        yield found.finding(
            message, link_location(context, head), joint=joint.name, links=load.links
        )


@rule("J134", "massless-joint-load", severity=Severity.WARNING, stage=Stage.DESCRIPTION)
def massless_joint_load(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """A moving joint carries no mass at all, and a link it moves says ``<mass value="0"/>``.

    What: every link a moving joint moves (its child and everything below it, through any
    joints) has zero mass, at least one of them written as ``<mass value="0"/>`` (a subtree
    with no ``<inertial>`` at all is J133's finding), and, for a joint that only rotates,
    zero rotational inertia too. Then the joint-space inertia matrix has a zero row: it is
    singular, and forward dynamics (simulation, computed-torque control) divides by zero.
    One finding per topmost such joint, at the joint, naming the zero-mass links. A massless
    link elsewhere is normal and not reported: a marker or tool frame on a fixed joint, or an
    intermediate link between two joints whose child carries mass (J121 reports negative
    masses).

    Why: a zero mass on the last moving body (a finger, a wheel, a sensor on a joint) is
    usually a placeholder left in; give the body its real (or a small) mass.

    Failing (the last joint moves only this link)::

        <link name="hand"><inertial><mass value="0"/>
          <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>

    Passing::

        <link name="hand"><inertial><mass value="0.3"/>
          <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    """
    description = context.description
    if description is None or all(link.mass is None for link in description.links):
        return  # kinematics only: J133 says so
    found = registered("J134")
    for load in massless_loads(description):
        if not load.zero_mass_links:
            continue  # no <inertial> at all: J133's
        zeros = load.zero_mass_links
        shown = ", ".join(f"'{name}'" for name in zeros[:5]) + (" ..." if len(zeros) > 5 else "")
        message = (
            f"joint '{load.joint.name}' moves no mass: {len(load.links)} link(s) below it, mass 0 "
            f"written on {shown}; the joint-space inertia matrix is singular"
        )
        yield found.finding(
            message,
            joint_location(context, load.joint.name),
            links=load.links,
            zero_mass_links=zeros,
        )


def _moment(link: UrdfLink) -> bool:
    """True when the link declares a non-zero rotational inertia."""
    return link.inertia is not None and any(value != 0.0 for value in link.inertia)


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
