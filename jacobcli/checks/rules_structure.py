"""Structure rules (J101-J126, J144, J145): the strict validator's problems, one rule per id.

:mod:`jacobcli.loading.structure` finds the problems while loading (``description.problems``);
each rule here reports the problems of its own id with the validator's severity, line,
element and subject. The ids and names are the validator's (``structure.RULES``). This module
holds the name and tree rules (J101-J110, J145); :mod:`jacobcli.checks.rules_structure_values` the
axis, limit, mimic, inertia and origin rules (J111-J126).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

from jacobcli.checks.model import CheckContext, Finding, Location, Severity, Stage
from jacobcli.checks.registry import rule
from jacobcli.checks.rules_common import registered
from jacobcli.loading.structure import RULES

_TREE_DOCS: dict[str, tuple[Severity, str]] = {
    "J101": (
        Severity.ERROR,
        """A link or joint has no name, an empty name, or control characters in its name.

        What: ``<link>``/``<joint>`` without ``name``, with ``name=""`` or with characters such
        as tab or newline in it.

        Why: everything in URDF refers to links and joints by name; an unnamed element cannot be
        a parent, child, mimic target or frame, and parsers disagree on what to do with it.

        Failing::

            <link name=""/>

        Passing::

            <link name="forearm"/>
        """,
    ),
    "J102": (
        Severity.ERROR,
        """Two links share a name.

        What: a second ``<link>`` reuses the name of an earlier one (the message gives the
        first line).

        Why: joints refer to links by name; parsers silently keep one of the two, so the robot
        you check is not the robot you wrote.

        Failing::

            <link name="link1"/>
            <link name="link1"/>

        Passing::

            <link name="link1"/>
            <link name="link2"/>
        """,
    ),
    "J103": (
        Severity.ERROR,
        """Two joints share a name.

        What: a second ``<joint>`` reuses the name of an earlier one.

        Why: controllers, mimics and ``--joint NAME=VALUE`` address joints by name; a
        duplicate makes the configuration ambiguous and one parser drops a joint.

        Failing::

            <joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>
            <joint name="j1" type="fixed"><parent link="b"/><child link="c"/></joint>

        Passing: give the second joint its own name, ``j2``.
        """,
    ),
    "J104": (
        Severity.ERROR,
        """A joint's parent or child link is missing or not declared.

        What: ``<parent link=...>``/``<child link=...>`` is absent, empty, or names a link no
        ``<link>`` declares (typo, or a link removed by a xacro argument).

        Why: the joint connects nothing; the tree is broken and parsers refuse the file.

        Failing::

            <joint name="j2" type="revolute"><parent link="ghost_link"/><child link="l2"/>...

        Passing::

            <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>...
        """,
    ),
    "J105": (
        Severity.ERROR,
        """A link is the child of more than one joint.

        What: two joints name the same ``<child link=...>``.

        Why: URDF describes a tree; a link with two parents is a closed chain URDF cannot
        express, and parsers keep only one of the joints.

        Failing::

            <joint name="a" type="fixed"><parent link="base"/><child link="l2"/></joint>
            <joint name="b" type="fixed"><parent link="l1"/><child link="l2"/></joint>

        Passing: each link is the child of at most one joint (model closed loops with a
        separate constraint, not a second joint).
        """,
    ),
    "J106": (
        Severity.ERROR,
        """The joints form a kinematic cycle.

        What: following parent -> child from some link leads back to it (the message lists the
        links of the cycle and names the joint closing it).

        Why: a kinematic tree has no cycles; recursive parsers loop or overflow on one.

        Failing::

            a -> b (joint ab), b -> c (joint bc), c -> a (joint ca)

        Passing::

            a -> b (joint ab), b -> c (joint bc)
        """,
    ),
    "J107": (
        Severity.ERROR,
        """The robot has no root link or several root links.

        What: a root is a link that is no joint's child; there must be exactly one.
        Several roots usually mean a link was never attached; none means a cycle.

        Why: Pinocchio and yourdfpy build the model from the single root; other parts are lost.

        Failing::

            <link name="base"/><link name="forgotten_camera"/>   <!-- no joint to it -->

        Passing::

            <joint name="camera_mount" type="fixed">
              <parent link="base"/><child link="forgotten_camera"/>
            </joint>
        """,
    ),
    "J108": (
        Severity.ERROR,
        """The robot declares no link.

        What: ``<robot>`` has no ``<link>`` child at all.

        Why: there is nothing to model. (A xacro macro library that expands to no links is
        reported by J004 ``not-a-robot`` as information instead.)

        Failing::

            <robot name="empty"/>

        Passing::

            <robot name="one"><link name="base"/></robot>
        """,
    ),
    "J109": (
        Severity.ERROR,
        """A joint has no type or an unknown type.

        What: ``type`` is missing or not one of ``revolute``, ``continuous``, ``prismatic``,
        ``fixed``, ``floating``, ``planar``. Types are case-sensitive; the message suggests the
        closest one.

        Why: parsers refuse or silently mis-read the joint.

        Failing::

            <joint name="elbow" type="Revolute">

        Passing::

            <joint name="elbow" type="revolute">
        """,
    ),
    "J110": (
        Severity.ERROR,
        """A number is malformed, not finite, or a required numeric attribute is missing.

        What: an ``xyz``, ``rpy``, ``axis``, limit, inertia, mass, geometry or mimic attribute
        that is not the right count of finite numbers (``"1,0,0"``, ``"nan"``, ``"0 0"``), or an
        ``<inertial>`` without ``<mass>``/``<inertia>``.

        Why: parsers read malformed numbers differently (zero, garbage, or an exception), so
        Pinocchio and yourdfpy would build different robots.

        Failing::

            <origin xyz="0,0,0.3" rpy="0 0 0"/>

        Passing::

            <origin xyz="0 0 0.3" rpy="0 0 0"/>
        """,
    ),
    "J145": (
        Severity.ERROR,
        """A ``<robot>`` inside the robot: its links and joints are not part of the model.

        What: a ``<robot>`` element anywhere below the top-level ``<robot>`` (a whole file
        pasted into another, or an include done by hand). The message counts the links and
        joints it holds.

        Why: URDF has one ``<robot>``; urdfdom (Pinocchio), yourdfpy and jacob read only the
        top level's links and joints, so the nested robot's parts vanish without a word and
        every check passes on a robot that is not the one written.

        Failing::

            <robot name="arm"> ... <robot name="gripper"><link name="finger"/> ...</robot></robot>

        Passing: the gripper's links and joints at the top level, or a xacro include::

            <robot name="arm"> ... <link name="finger"/> ... </robot>
        """,
    ),
}


def _structure_rule(rule_id: str, severity: Severity, doc: str) -> None:
    """Register the rule reporting the validator's problems of id ``rule_id``."""

    def check(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
        description = context.description
        if description is None:
            return
        found = registered(rule_id)
        for problem in description.problems:
            if problem.rule_id != rule_id:
                continue
            location = Location(
                file=description.display_name,
                line=problem.line,
                element=problem.element,
                name=problem.subject,
            )
            yield found.finding(problem.message, location, severity=Severity(problem.severity))

    check.__doc__ = doc
    check.__name__ = RULES[rule_id].replace("-", "_")
    rule(rule_id, RULES[rule_id], severity=severity, stage=Stage.DESCRIPTION)(check)


def register_structure_rules(docs: Mapping[str, tuple[Severity, str]]) -> None:
    """Register one rule per ``id -> (default severity, documentation)`` entry."""
    for rule_id, (severity, doc) in docs.items():
        _structure_rule(rule_id, severity, doc)


register_structure_rules(_TREE_DOCS)
