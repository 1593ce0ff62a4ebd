"""What drives each joint and what holds each link, read from the description's extra elements.

J401 asks whether *the motor alone* can hold a joint against gravity. A description tells
more than its ``<joint>`` elements: ``<transmission>`` and ``<ros2_control>`` name the joints
that have an actuator, ``<dynamics spring_stiffness>`` and Gazebo ``<springStiffness>`` name
springs, and Gazebo's ``<turnGravityOff>`` / ``<gravity>false</gravity>`` on a link say that
its weight is held by something else (PR2 models its arms' spring counterbalance this way).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

if TYPE_CHECKING:
    from lxml import etree

    from jacobcli.loading.description import Description

_FALSE = ("false", "0")
_TRUE = ("true", "1")


class Actuation(NamedTuple):
    """Actuation facts of one description.

    ``actuated``: joints a ``<transmission>`` names, or a ``<ros2_control>`` block with a
    command interface (empty when the description names none: then nothing can be told).
    ``springs``: joint -> spring stiffness (URDF ``<dynamics spring_stiffness>`` or Gazebo
    ``<springStiffness>``, positive values only). ``weightless``: links whose gravity the
    description turns off (their weight is held by a counterbalance, not by a motor).
    """

    actuated: frozenset[str]
    springs: dict[str, float]
    weightless: frozenset[str]


def read_actuation(description: Description) -> Actuation:
    """Read :class:`Actuation` from the description's (expanded) URDF text."""
    from jacobcli.loading.transmissions import driven_joints, read_joint_references
    from jacobcli.loading.validated_tree import validated_tree

    if description.source_format == "mjcf":
        from jacobcli.loading.mjcf import actuated_joints

        return Actuation(actuated_joints(description), {}, frozenset())
    root = validated_tree(description.urdf_text, description.display_name)
    actuated = set(driven_joints(read_joint_references(root)))
    springs: dict[str, float] = {}
    for joint in root.iterfind("joint"):
        dynamics = joint.find("dynamics")
        stiffness = _number(dynamics.get("spring_stiffness") if dynamics is not None else None)
        if stiffness is not None and stiffness > 0:
            springs[str(joint.get("name", ""))] = stiffness
    weightless = set()
    for gazebo in root.iter("gazebo"):
        reference = str(gazebo.get("reference", ""))
        stiffness = _number(_text(gazebo, "springStiffness"))
        if reference and stiffness is not None and stiffness > 0:
            springs.setdefault(reference, stiffness)
        if _text(gazebo, "turnGravityOff") in _TRUE or _text(gazebo, "gravity") in _FALSE:
            weightless.add(reference)
    return Actuation(frozenset(actuated - {""}), springs, frozenset(weightless - {""}))


def _text(element: etree._Element, tag: str) -> str | None:
    child = element.find(tag)
    if child is None:
        return None
    return (child.text or child.get("value") or "").strip().lower()


def _number(text: str | None) -> float | None:
    try:
        return float(text) if text is not None else None
    except ValueError:
        return None
