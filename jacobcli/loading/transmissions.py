"""The joints a description's transmissions and ros2_control blocks name (lxml only).

Two formats name the joints an actuator drives:

- ROS 1 ``<transmission>``: ``<joint name=...>`` children, and PR2's mechanism-model
  elements whose tag ends in ``joint`` (``flexJoint``, ``rollJoint``, ``gap_joint``,
  ``passive_joint``, ``simulated_actuated_joint``); ``<actuator>`` names a motor, not a joint.
- ros2_control ``<ros2_control><joint name=...>``: a joint with a ``<command_interface>`` is
  commanded; one with state interfaces only is measured, not driven.

Used by the transmission rules (J141, J142) and meant for any rule that asks which joints have
an actuator.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, NamedTuple

if TYPE_CHECKING:
    from jacobcli.loading.description import Description


class JointReference(NamedTuple):
    """One joint named by a transmission or a ros2_control block.

    ``source`` is ``transmission`` or ``ros2_control``; ``owner`` the block's name; ``role``
    the element's tag (``joint``, ``flexJoint``, ``passive_joint``, ...); ``commanded`` is
    False only for a ros2_control joint without a command interface; ``line`` is the
    element's line in the (expanded) URDF text.
    """

    joint: str
    source: str
    owner: str
    role: str
    commanded: bool
    line: int | None


def _local(tag: Any) -> str:
    return tag.rpartition("}")[2] if isinstance(tag, str) else ""


def _names_a_joint(element: Any) -> bool:
    return element.get("name") is not None and _local(element.tag).lower().endswith("joint")


def read_joint_references(root: Any) -> tuple[JointReference, ...]:
    """Every joint reference under the ``<robot>`` element ``root``, in document order."""
    references = []
    for block in root.iter():
        kind = _local(block.tag)
        if kind == "transmission":
            owner = str(block.get("name", ""))
            references += [
                JointReference(str(e.get("name")), kind, owner, _local(e.tag), True, e.sourceline)
                for e in block.iterdescendants()
                if _names_a_joint(e)
            ]
        elif kind == "ros2_control":
            owner = str(block.get("name", ""))
            for element in block.iterchildren():
                if _local(element.tag) != "joint" or element.get("name") is None:
                    continue
                commanded = any(
                    _local(child.tag) == "command_interface" for child in element.iterchildren()
                )
                references.append(
                    JointReference(
                        str(element.get("name")),
                        kind,
                        owner,
                        "joint",
                        commanded,
                        element.sourceline,
                    )
                )
    return tuple(references)


def joint_references(description: Description) -> tuple[JointReference, ...]:
    """The joint references of a validated description (its expanded URDF text)."""
    from jacobcli.loading.validated_tree import validated_tree

    return read_joint_references(validated_tree(description.urdf_text, description.display_name))


def driven_joints(references: tuple[JointReference, ...]) -> frozenset[str]:
    """Joints some transmission drives or some ros2_control block commands."""
    return frozenset(r.joint for r in references if r.commanded)
