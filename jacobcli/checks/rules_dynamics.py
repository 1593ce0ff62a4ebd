"""Dynamics rules: J133 missing-inertial and J401 effort-below-gravity.

A *body* is what Pinocchio simulates as one rigid body: the child link of a moving joint plus
every link attached below it through fixed joints (their inertias are merged). With a
``free-flyer`` or ``planar`` root joint the root link's body moves too.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from jacobcli.checks.model import CheckContext, Finding, Severity, Stage
from jacobcli.checks.registry import rule
from jacobcli.checks.rules_common import (
    as_list,
    column_finding,
    file_location,
    link_location,
    model_rule,
    registered,
    sample_configurations,
)
from jacobcli.commands.joint_columns import joint_columns
from jacobcli.commands.torque import gravity_torques
from jacobcli.numerics.statics import effort_ratios

if TYPE_CHECKING:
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
    """A joint's effort limit cannot hold the robot against gravity at some configuration.

    What: the gravity torque ``g(q)`` (``pinocchio.computeGeneralizedGravity``, the torque
    library of ``jacob torque --gravity``) is evaluated at the neutral configuration and at
    ``samples`` seeded random configurations inside the limits (``seed``); a finding names
    each joint whose ``|g_i(q)|`` exceeds ``margin`` times its URDF ``effort`` limit, at its
    worst configuration. Joints without a finite positive effort limit are skipped (a zero
    limit is J115's finding); a robot with no inertial data at all is skipped (see J133).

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
    columns = joint_columns(robot)
    configurations = sample_configurations(robot, samples, seed)
    torques = np.array([gravity_torques(robot, q) for _, q in configurations])
    ratios = np.array([effort_ratios(t, columns.effort_limits) for t in torques])
    found = registered("J401")
    for column, label in enumerate(columns.labels):
        if not columns.effort_limits[column] > 0:
            continue  # a zero or negative effort is J115's finding
        column_ratios = np.nan_to_num(ratios[:, column], nan=-1.0)
        worst = int(np.argmax(column_ratios))
        if column_ratios[worst] <= margin:
            continue
        torque, limit = float(torques[worst, column]), float(columns.effort_limits[column])
        unit = columns.effort_units[column]
        where, q = configurations[worst]
        message = (
            f"joint '{label}': gravity needs {abs(torque):.4g} {unit} at {where}, "
            f"above its effort limit {limit:.4g} {unit} (x{column_ratios[worst]:.3g})"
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
        )
