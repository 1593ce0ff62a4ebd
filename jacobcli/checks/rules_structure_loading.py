"""Structure rules J127-J129: the URDF schema, packages found twice, environment xacro read.

Registered through :func:`jacobcli.checks.rules_structure.register_structure_rules`; the
problems come from :mod:`jacobcli.loading.structure_schema` (J127) and
:mod:`jacobcli.loading.load_notes` (J128, J129).
"""

from __future__ import annotations

from jacobcli.checks.model import Severity
from jacobcli.checks.rules_structure import register_structure_rules

_LOADING_DOCS: dict[str, tuple[Severity, str]] = {
    "J127": (
        Severity.WARNING,
        """An element or attribute the URDF specification does not define.

        What: the description is checked against the URDF format as urdfdom reads it (its
        ``urdf.xsd``): ``<robot>``, ``<link>``, ``<joint>`` and their parts
        (``inertial``, ``visual``, ``collision``, ``geometry``, ``material``, ``origin``,
        ``axis``, ``limit``, ``dynamics``, ``mimic``, ``safety_controller``,
        ``calibration``) with their attributes. ``<gazebo>``, ``<ros2_control>``,
        ``<transmission>`` and ``<sensor>`` are extensions and are not looked into.

        Severity: **error** when the name is a near miss of one the element lacks
        (``<orgin>``, ``typ=``, ``<axis xzy=...>``), or an unknown attribute of an element
        whose only attribute is missing: parsers then use the default (identity origin,
        axis ``1 0 0``) and the robot checked is not the one written, so the message names
        the default and the model rules, whose findings would be consequences, do not run.
        **warning** for a URDF element where URDF does not read it (``<origin>`` directly in
        a ``<link>``: it has no effect). **info**, once per name and element kind, for any
        other name: an extension of some tool (PyBullet's ``<contact>``), which parsers
        ignore and jacob does not check.

        Why: every URDF parser silently ignores what it does not know; a misspelt name is
        the commonest URDF defect and nothing else reports it.

        Failing::

            <axis xzy="0 0 1"/>        <!-- axis default 1 0 0 used -->

        Passing::

            <axis xyz="0 0 1"/>
        """,
    ),
    "J128": (
        Severity.WARNING,
        """A ROS package used by the description was found in more than one place.

        What: ``$(find pkg)`` or a ``package://pkg/`` URI names a package that exists in two
        or more of the places jacob searches (the package holding the input, the swept
        directory and the input's repository, ``--package-path``, ``ROS_PACKAGE_PATH`` /
        ``AMENT_PREFIX_PATH``). The message names every place and the one used: the first in
        that order, so a checkout wins over an installed copy.

        Why: two copies of a package usually differ (a checkout and an installed release);
        a check that silently read the other copy would pass or fail the wrong files.

        Failing::

            ur_description in ./src/ur_description and in /opt/ros/humble/share

        Passing: one copy of each package, or ``--package NAME=DIR`` naming the one to use.
        """,
    ),
    "J129": (
        Severity.INFO,
        """The xacro file read environment variables (``$(env)``, ``$(optenv)``).

        What: jacob runs xacro with a scrubbed environment (no secrets reach the xacro
        child), so ``$(optenv NAME default)`` gets its default and ``$(env NAME)`` fails.
        The finding lists each variable read and what xacro got.

        Why: the robot checked may not be the robot ROS builds with its environment set
        (Husky builds 15 links without ``HUSKY_LMS1XX_ENABLED``, 17 with it). Pass a
        variable through with ``--xacro-env NAME``, or set the file's arguments with
        ``--xacro-arg NAME:=VALUE``.

        Failing::

            <xacro:if value="$(optenv ROBOT_HAS_LIDAR 0)">

        Passing::

            <xacro:arg name="lidar" default="false"/>
            <xacro:if value="$(arg lidar)">
        """,
    ),
}

register_structure_rules(_LOADING_DOCS)
