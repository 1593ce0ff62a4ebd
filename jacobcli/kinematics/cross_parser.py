"""A second opinion on forward kinematics: yourdfpy's parser and FK, in Pinocchio's joint order.

yourdfpy reads the same validated URDF tree (never a file, never meshes, never lxml's recover
mode): every ``<joint>`` element as written and each ``<link>``'s name (visuals, collisions,
inertials and materials play no part in the comparison and are not given to it). What is used
of yourdfpy: its parser and model classes (``URDF._parse_robot``: joint types, parents and
children, origins through ``trimesh.transformations.compose_matrix``, axes, limits, mimics) and
its ``URDF`` built without a scene (the actuated joints), loaded without trimesh's mesh
machinery (:mod:`jacobcli.kinematics.yourdfpy_parser`). Link placements compose, joint by
joint from the anchor down, the transform yourdfpy defines for each joint of its parsed model
(``URDF._forward_kinematics_joint``: its origin matrix, then
``trimesh.transformations.rotation_matrix`` about the axis or ``translation_matrix`` along it as
written, mimic joints ``multiplier * target + offset``); the finite differences compose the
configurations of one check in one numpy pass, element by element the same formulas. yourdfpy's
own scene graph is not built: its queries recurse once per link (``RecursionError`` on a
1000-deep chain) and cost ~2 ms each. One second parser serves every frame of a robot
(:func:`second_parser`). Pinocchio configurations are mapped onto yourdfpy's actuated joints by
name: revolute and prismatic joints take ``q[idx_q]``, continuous joints ``atan2(sin, cos)`` of
their (cos, sin) pair. The mimic joints Pinocchio's model honours are followed here too, from
yourdfpy's own reading of each ``<mimic>`` (a mimic of a mimic composed down its chain); the
mimic tags of joints the model keeps independent are dropped, so both parsers model the same
robot.

yourdfpy models ``floating`` and ``planar`` joints as fixed and knows nothing of a root joint
Pinocchio adds (``--root-joint``). Placements are therefore compared relative to an *anchor*
link: the URDF root, or the child of the last such joint on the frame's chain. The anchor's
world placement is taken from Pinocchio, and only the columns of joints between the anchor and
the frame are compared; the others are reported as skipped.
"""

from __future__ import annotations

import copy
import functools
import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from jacobcli.errors import JacobError
from jacobcli.kinematics.cross_chain import (
    SECOND_PARSER_MOVES,
    ChainComposer,
    ChainValues,
    JointValueMap,
)
from jacobcli.kinematics.yourdfpy_parser import yourdfpy_urdf

if TYPE_CHECKING:
    from jacobcli.kinematics.robot import FrameRef, Robot


class CrossParserUnsupported(JacobError):
    """The frame cannot be located in yourdfpy's model (e.g. an operational frame)."""


class CrossChain(NamedTuple):
    """What the second parser compares for one frame.

    ``frame_link`` is the URDF link coinciding with the frame; ``anchor_link`` the link the
    placement is taken relative to (its world placement from Pinocchio, ``anchor_frame_id``);
    ``columns`` the velocity indices compared; ``skipped`` says what was left out and why.
    """

    frame_link: str
    anchor_link: str
    anchor_frame_id: int
    values: tuple[JointValueMap, ...]
    columns: np.ndarray
    skipped: tuple[str, ...]
    joints: tuple[Any, ...] = ()
    """yourdfpy's joints from the anchor down to the frame link, composed in this order."""


@functools.lru_cache(maxsize=2)
def _kinematic_tree(urdf_text: str, file: str, honoured: frozenset[str]) -> Any:
    """yourdfpy's parse of the validated text's links (names) and joints (all they hold).

    Visuals, collisions, inertials and materials are not given to yourdfpy: the comparison
    uses none of them (they were most of its parsing time). Cached: ``jacob check`` asks once
    per frame of the same robot; yourdfpy never modifies the parsed model.
    """
    from lxml import etree

    from jacobcli.loading.validated_tree import validated_tree

    root = validated_tree(urdf_text, file)
    kinematic = etree.Element("robot", dict(root.attrib))
    for link in root.iterfind("link"):
        etree.SubElement(kinematic, "link", dict(link.attrib))
    for joint in root.iterfind("joint"):
        kinematic.append(copy.deepcopy(joint))
    parsed = yourdfpy_urdf().URDF._parse_robot(xml_element=kinematic)
    for joint in parsed.joints:
        if joint.name not in honoured:
            joint.mimic = None
    return parsed


def _parse_second(urdf_text: str, file: str, honoured: frozenset[str]) -> Any:
    return yourdfpy_urdf().URDF(
        robot=_kinematic_tree(urdf_text, file, honoured),
        build_scene_graph=False,
        build_collision_scene_graph=False,
        load_meshes=False,
        load_collision_meshes=False,
    )


_RECENT: list[SecondParserKinematics] = []
"""The second parsers of the last robots asked for (:func:`second_parser`)."""


def second_parser(robot: Robot) -> SecondParserKinematics:
    """The :class:`SecondParserKinematics` of ``robot``, built once for all its frames.

    ``jacob check`` compares every checked frame of a file: yourdfpy's ``URDF`` and the
    composed chains are built once per robot (the last two robots are kept).
    """
    for second in _RECENT:
        if second.robot is robot:
            return second
    second = SecondParserKinematics(robot)
    _RECENT.insert(0, second)
    del _RECENT[2:]
    return second


class SecondParserKinematics:
    """yourdfpy's forward kinematics for the frames of a :class:`Robot`."""

    def __init__(self, robot: Robot) -> None:
        self.robot = robot
        self.mimic_followed = robot.mimic_applied
        honoured = frozenset(d.joint for d in robot.mimics if d.honoured)
        self.urdf = _parse_second(
            robot.description.urdf_text, robot.description.display_name, honoured
        )
        self._parent_joint = {joint.child: joint for joint in self.urdf.robot.joints}
        self._joints = {joint.name: joint for joint in self.urdf.robot.joints}
        self._actuated = frozenset(str(name) for name in self.urdf.actuated_joint_names)
        self._composers: dict[str, tuple[ChainValues, ChainComposer]] = {}

    def frame_link(self, frame: FrameRef) -> str:
        """The URDF link whose placement equals ``frame`` (links and joint frames only)."""
        if frame.kind == "link":
            return frame.name
        if frame.kind in ("joint", "fixed-joint") and frame.name in self._joints:
            return str(self._joints[frame.name].child)
        raise CrossParserUnsupported(
            f"frame '{frame.name}' ({frame.kind}) has no URDF link for the second parser",
            file=self.robot.description.display_name,
        )

    def chain(self, frame: FrameRef) -> CrossChain:
        """Anchor, joint mapping and compared columns for ``frame``."""
        link = self.frame_link(frame)
        path = []  # joints from the frame's link up to the URDF root
        current = link
        while current in self._parent_joint:
            joint = self._parent_joint[current]
            path.append(joint)
            current = joint.parent
        anchor = current
        skipped = []
        if self.robot.root_joint != "fixed":
            skipped.append(f"Pinocchio's root joint ({self.robot.root_joint}): not in the URDF")
        for joint in reversed(path):  # root to frame: the last unmodelled joint wins
            if joint.type != "fixed" and joint.type not in SECOND_PARSER_MOVES:
                anchor = joint.child
                skipped.append(f"{joint.name} ({joint.type}): yourdfpy models it as fixed")
        below_anchor = []
        for joint in path:
            if joint.child == anchor:
                break
            below_anchor.append(joint)
        names = self._needed_joint_names(below_anchor)
        values = tuple(self._value_map(name) for name in names)
        anchor_ref = self.robot.frame(anchor)
        compared = np.setdiff1d(
            self.robot.supporting_velocity_indices(frame),
            self.robot.supporting_velocity_indices(anchor_ref),
        )
        return CrossChain(
            frame_link=link,
            anchor_link=anchor,
            anchor_frame_id=anchor_ref.frame_id,
            values=values,
            columns=compared.astype(int),
            skipped=tuple(skipped),
            joints=tuple(reversed(below_anchor)),
        )

    def _needed_joint_names(self, joints: list[Any]) -> list[str]:
        actuated = self._actuated
        names: dict[str, None] = {}
        for joint in joints:
            driver = self._driver(joint)
            if joint.mimic is not None and driver in actuated:
                names.setdefault(driver, None)
            elif joint.name in actuated and joint.type in SECOND_PARSER_MOVES:
                names.setdefault(str(joint.name), None)
        return list(names)

    def _driver(self, joint: Any) -> str:
        """The joint at the end of ``joint``'s mimic chain (``joint`` itself if no mimic)."""
        seen = {joint.name}
        while joint.mimic is not None and joint.mimic.joint in self._joints:
            joint = self._joints[joint.mimic.joint]
            if joint.name in seen:  # a cycle: never honoured, so never reached
                break
            seen.add(joint.name)
        return str(joint.mimic.joint if joint.mimic is not None else joint.name)

    def _value_map(self, name: str) -> JointValueMap:
        info = self.robot.joint(name)
        return JointValueMap(name=name, idx_q=info.idx_q, continuous=info.kind == "continuous")

    def joint_values(self, chain: CrossChain, q: np.ndarray) -> dict[str, float]:
        """yourdfpy values (rad or m) of the chain's joints at the Pinocchio configuration q."""
        return {
            m.name: math.atan2(q[m.idx_q + 1], q[m.idx_q]) if m.continuous else float(q[m.idx_q])
            for m in chain.values
        }

    def relative_placement(self, chain: CrossChain, q: np.ndarray) -> np.ndarray:
        """yourdfpy's 4 x 4 transform anchor -> frame link at q (composed iteratively)."""
        return self.relative_placements(chain, [q])[0]

    def relative_placements(self, chain: CrossChain, qs: Sequence[np.ndarray]) -> np.ndarray:
        """(n, 4, 4): :meth:`relative_placement` at each configuration of ``qs``."""
        key = f"{chain.anchor_link}\0{chain.frame_link}"
        if key not in self._composers:  # anchor and link fix the joints in between
            maps = {m.name: m for m in chain.values}
            values = ChainValues(chain.joints, maps, self._actuated, self._joints)
            self._composers[key] = (values, ChainComposer(chain.joints))
        values, composer = self._composers[key]
        return composer.transforms(values.rows(qs))
