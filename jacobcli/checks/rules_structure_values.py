"""Structure rules J111-J126 and J144: axes, limits, mimics, inertias, origins and duplicates.

Registered through :func:`jacobcli.checks.rules_structure.register_structure_rules`; see that
module for how a validator problem becomes a finding.
"""

from __future__ import annotations

from jacobcli.checks.model import Severity
from jacobcli.checks.rules_structure import register_structure_rules

_VALUE_DOCS: dict[str, tuple[Severity, str]] = {
    "J111": (
        Severity.ERROR,
        """A revolute, continuous, prismatic or planar joint has no usable axis (``0 0 0``).

        What: ``<axis xyz="0 0 0"/>``, or an axis shorter than 1e-9 or longer than 1e150:
        Pinocchio leaves an axis below ~1.5e-154 unnormalised (its squared length underflows)
        and turns one above ~1.3e154 into zero (it overflows).

        Why: the joint has no direction: its Jacobian column is zero (or NaN after
        normalisation) and the joint silently does nothing, or moves by a denormal amount that
        breaks every identity between Pinocchio's algorithms.

        Failing::

            <axis xyz="0 0 0"/>
            <axis xyz="1e-300 0 0"/>

        Passing::

            <axis xyz="0 0 1"/>
        """,
    ),
    "J112": (
        Severity.WARNING,
        """A joint axis is not a unit vector.

        What: ``|axis|`` differs from 1 by more than 1e-6.

        Why: Pinocchio normalises the axis, other tools may not (a prismatic joint would then
        move ``|axis|`` metres per unit); the intent is ambiguous.

        Failing::

            <axis xyz="0 0 2"/>

        Passing::

            <axis xyz="0 0 1"/>
        """,
    ),
    "J113": (
        Severity.ERROR,
        """A joint lacks ``<limit>`` or required limit attributes.

        What: a revolute or prismatic joint without ``<limit>`` (error), a ``<limit>`` without
        ``effort`` or ``velocity`` (error: the URDF spec requires them), or without ``lower`` /
        ``upper`` (warning: they default to 0, which locks the joint).

        Why: parsers differ on defaults; a joint limited to [0, 0] cannot move.

        Failing::

            <joint name="elbow" type="revolute"> ... (no <limit>) </joint>

        Passing::

            <limit lower="-2.0" upper="2.0" effort="30" velocity="2.5"/>
        """,
    ),
    "J114": (
        Severity.ERROR,
        """A joint's lower limit is greater than its upper limit.

        What: ``lower > upper`` in ``<limit>``.

        Why: no configuration satisfies the limits; samplers and controllers clamp into an
        empty range.

        Failing::

            <limit lower="1.5" upper="-1.5" effort="30" velocity="2"/>

        Passing::

            <limit lower="-1.5" upper="1.5" effort="30" velocity="2"/>
        """,
    ),
    "J115": (
        Severity.WARNING,
        """An actuated joint has a zero or negative effort or velocity limit.

        What: ``effort <= 0`` or ``velocity <= 0`` on a revolute, continuous or prismatic joint
        that is not a mimic.

        Why: the joint may not exert force or move, which is almost always a placeholder value
        that will make controllers and torque checks refuse every command.

        Failing::

            <limit lower="-1" upper="1" effort="0" velocity="2"/>

        Passing::

            <limit lower="-1" upper="1" effort="40" velocity="2"/>
        """,
    ),
    "J116": (
        Severity.ERROR,
        """A mimic joint names no joint, or a joint that is not declared.

        What: ``<mimic joint=...>`` is missing, empty, or names no declared joint.

        Why: Pinocchio cannot honour the mimic and treats the joint as independent, so the model
        has more degrees of freedom than the robot.

        Failing::

            <mimic joint="no_such_joint" multiplier="1" offset="0"/>

        Passing::

            <mimic joint="left_finger_joint" multiplier="1" offset="0"/>
        """,
    ),
    "J117": (
        Severity.ERROR,
        """A joint mimics itself.

        What: ``<mimic joint=...>`` names the joint it is in.

        Why: ``q = m q + o`` has no meaning as a coupling; parsers loop or ignore it.

        Failing::

            <joint name="finger" type="prismatic"> <mimic joint="finger"/> ...

        Passing::

            <joint name="finger" type="prismatic"> <mimic joint="other_finger"/> ...
        """,
    ),
    "J118": (
        Severity.ERROR,
        """A joint mimics a joint that is not revolute, continuous or prismatic.

        What: the mimic target is fixed, floating or planar.

        Why: a mimic copies one scalar coordinate; those joints have none (or several).

        Failing::

            <mimic joint="tool_mount"/>   <!-- tool_mount is type="fixed" -->

        Passing::

            <mimic joint="left_finger_joint"/>   <!-- a prismatic joint -->
        """,
    ),
    "J119": (
        Severity.ERROR,
        """Mimic joints form a cycle.

        What: a mimics b, b mimics a (or a longer loop).

        Why: no joint in the loop is independent; the coupling is undefined.

        Failing::

            a: <mimic joint="b"/>     b: <mimic joint="a"/>

        Passing::

            a: (independent)          b: <mimic joint="a"/>
        """,
    ),
    "J120": (
        Severity.WARNING,
        """A joint mimics a joint that is itself a mimic.

        What: a chain of mimics (c mimics b, b mimics a).

        Why: the URDF spec does not define chains; some parsers resolve them (jacob composes
        the chain onto the independent joint), others refuse them (Pinocchio 4.1's parser) or
        ignore the second link. Point every mimic at the independent joint instead.

        Failing::

            b: <mimic joint="a" multiplier="2"/>   c: <mimic joint="b" multiplier="3"/>

        Passing::

            b: <mimic joint="a" multiplier="2"/>   c: <mimic joint="a" multiplier="6"/>
        """,
    ),
    "J121": (
        Severity.ERROR,
        """A link has a negative mass.

        What: ``<mass value=...>`` below zero. A zero mass is not this rule's: J134
        (``massless-joint-load``) reports it where a moving joint then carries no mass at all.

        Why: negative mass is physically impossible and breaks every dynamics algorithm.

        Failing::

            <mass value="-1.0"/>

        Passing::

            <mass value="1.2"/>
        """,
    ),
    "J122": (
        Severity.ERROR,
        """A link's inertia tensor has a negative principal moment.

        What: the 3 x 3 tensor built from ``ixx ixy ixz iyy iyz izz`` has a negative eigenvalue
        (the diagonal may still be positive: large products of inertia do it).

        Why: the tensor is not positive semi-definite, so kinetic energy can be negative;
        simulators explode or refuse the model.

        Failing::

            <inertia ixx="0.01" ixy="0.02" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>

        Passing::

            <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
        """,
    ),
    "J123": (
        Severity.WARNING,
        """A link's principal moments violate the triangle inequality.

        What: two principal moments sum to less than the third (I1 + I2 < I3).

        Why: no real mass distribution has such an inertia; it usually comes from a unit or
        copy-paste mistake. The tensor is still positive, so computations run.

        Failing::

            <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.05"/>

        Passing::

            <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.05"/>
        """,
    ),
    "J124": (
        Severity.WARNING,
        """A joint origin lies more than 10 m from its parent link.

        What: ``|origin xyz|`` greater than 10 m.

        Why: nearly always a unit mistake (millimetres written as metres).

        Failing::

            <origin xyz="0 0 350" rpy="0 0 0"/>

        Passing::

            <origin xyz="0 0 0.350" rpy="0 0 0"/>
        """,
    ),
    "J125": (
        Severity.WARNING,
        """A revolute joint's limits span more than four turns.

        What: ``upper - lower > 8 pi`` rad.

        Why: usually limits written in degrees, or a joint that should be ``continuous``.

        Failing::

            <limit lower="-170" upper="170" effort="10" velocity="1"/>

        Passing::

            <limit lower="-2.967" upper="2.967" effort="10" velocity="1"/>
        """,
    ),
    "J126": (
        Severity.WARNING,
        """A joint has a second ``<origin>``, ``<axis>``, ``<limit>`` or another single element.

        What: ``<parent>``, ``<child>``, ``<origin>``, ``<axis>``, ``<limit>`` or ``<mimic>``
        twice in one ``<joint>``.

        Why: URDF allows each once; urdfdom (Pinocchio), yourdfpy and jacob read the first and
        silently drop the rest, so an edit made to the second copy (a merge or copy-paste
        left-over) changes nothing.

        Failing::

            <origin xyz="0 0 0.3" rpy="0 0 0"/>
            <origin xyz="0 0 0.35" rpy="0 0 0"/>

        Passing::

            <origin xyz="0 0 0.35" rpy="0 0 0"/>
        """,
    ),
    "J144": (
        Severity.WARNING,
        """A link has a second ``<inertial>``, ``<mass>``, ``<geometry>`` or another single element.

        What: ``<inertial>`` twice in one ``<link>``; ``<origin>``, ``<mass>`` or ``<inertia>``
        twice in one ``<inertial>``; ``<origin>``, ``<geometry>`` or ``<material>`` twice in one
        ``<visual>`` or ``<collision>``; two shapes in one ``<geometry>``. (Several ``<visual>``
        and ``<collision>`` elements are allowed.) J126 is the same check for joints.

        Why: URDF allows each once; urdfdom (Pinocchio), yourdfpy and jacob read the first and
        silently drop the rest, so the mass you edited in the second copy is not the mass the
        dynamics use.

        Failing::

            <inertial><mass value="2.0"/><mass value="2.5"/> ... </inertial>

        Passing::

            <inertial><mass value="2.5"/> ... </inertial>
        """,
    ),
}

register_structure_rules(_VALUE_DOCS)
