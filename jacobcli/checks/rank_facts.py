"""What the rank rules (J301-J303) compute about a checked frame, once per file.

* :func:`frame_rank`: the joints moving a frame, its generic rank over seeded samples and the
  sampled Jacobians of that rank.
* :func:`losing_joint`: along a frame's chain (its moving joints, root first), the joint at
  which a configuration first loses rank (or conditioning): frames that lose it at the same
  joint are one kinematic chain for J302 and J303, and get one finding.
* :func:`independent_robot` and :func:`part_joints`: what J301 leaves out (mimic joints,
  honoured or not, and the joint of a part that only spins beside the rest of the robot).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from jacobcli.checks.link_tree import LinkTree
from jacobcli.checks.model import CheckContext
from jacobcli.checks.rules_common import owner_joint
from jacobcli.checks.sampled import REFERENCE, sampled
from jacobcli.commands.svd import GenericSamples, generic_samples
from jacobcli.errors import JacobError
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.numerics.linalg import numerical_ranks

if TYPE_CHECKING:
    from jacobcli.loading.description import Description


class FrameRank(NamedTuple):
    """What J301-J303 share for one frame.

    ``support`` are the velocity indices of the joints moving the frame (root first),
    ``labels`` their labels, ``generic`` the frame's generic rank and the sampled Jacobians of
    that rank (:class:`GenericSamples`; its range, an SVD of all of them, is decomposed only
    where a lost direction is reported).
    """

    support: np.ndarray
    labels: tuple[str, ...]
    generic: GenericSamples


def frame_rank(
    context: CheckContext, frame: FrameRef, samples: int, seed: int, rank_tol: float
) -> FrameRank:
    """The shared rank facts of ``frame`` (computed once per options, kept in the cache)."""
    key = f"rank:{frame.frame_id}:{samples}:{seed}:{rank_tol}"
    if key not in context.cache:
        assert context.robot is not None
        robot = context.robot
        support = robot.supporting_velocity_indices(frame)
        shared = sampled(robot)  # the draws and Jacobians J201-J206 use too
        draws = shared.draws(samples, seed)
        pairs = zip(draws, shared.jacobians(frame, samples, seed), strict=True)
        found = generic_samples(
            robot,
            frame,
            REFERENCE,
            samples=samples,
            seed=seed,
            rank_tol=rank_tol,
            sampled=pairs,
        )
        labels = tuple(robot.velocity_labels()[i] for i in support)
        context.cache[key] = FrameRank(support, labels, found)
    result: FrameRank = context.cache[key]
    return result


def losing_joint(
    robot: Robot,
    facts: FrameRank,
    jacobian: np.ndarray,
    loses: Callable[[np.ndarray, int], bool],
    rank_tol: float,
) -> str:
    """The first joint along the frame's chain at which ``jacobian`` (6 x nv) loses.

    ``loses(columns, generic)`` judges the leading columns of the chain (root first, the
    frame's supporting columns only) against their generic rank over the sampled Jacobians;
    the answer is the joint owning the last column of the shortest losing prefix (the last
    joint of the chain when no prefix loses on its own).
    """
    support = facts.support
    labels = robot.velocity_labels()
    for count in range(1, len(support) + 1):
        columns = support[:count]
        blocks = [block[:, columns] for block in facts.generic.jacobians]
        generic = int(numerical_ranks(np.array(blocks), rank_tol).max()) if blocks else 0
        if loses(jacobian[:, columns], generic):
            return owner_joint(robot, labels[int(columns[-1])])
    return owner_joint(robot, labels[int(support[-1])]) if len(support) else ""


def chains(keys: Sequence[tuple[str, int, FrameRef]]) -> list[list[FrameRef]]:
    """Frames grouped by their losing joint (``(joint, support size, frame)`` triples).

    Each group lists its frames with the fewest supporting joints first (the frame closest to
    the joint that loses; ties keep the checked order): the first is the one reported.
    """
    groups: dict[str, list[tuple[int, int, FrameRef]]] = {}
    for order, (joint, size, frame) in enumerate(keys):
        groups.setdefault(joint, []).append((size, order, frame))
    return [[frame for _, _, frame in sorted(group)] for group in groups.values()]


def mimic_joint_names(description: Description) -> frozenset[str]:
    """Joints with a ``<mimic>`` element (whether Pinocchio honours them or not)."""
    return frozenset(joint.name for joint in description.joints if joint.mimic is not None)


def independent_robot(context: CheckContext) -> Robot:
    """The checked robot with every mimic joint an independent joint of its own column.

    ``context.robot`` itself unless it honours some mimic joint; otherwise the same
    description is built again without mimics (kept in the cache), so a mimic joint's motion
    is a column apart from its target's instead of being folded into it.
    """
    robot = context.robot
    assert robot is not None
    if not any(joint.kind == "mimic" for joint in robot.joints):
        return robot
    if "rank:independent-robot" not in context.cache:
        from jacobcli.loading.loader import robot_from_description

        options = context.load_options._replace(mimic=False)
        try:
            rebuilt = robot_from_description(robot.description, options)
        except JacobError:  # not expected for a model that built with mimics; stay safe
            rebuilt = robot
        context.cache["rank:independent-robot"] = rebuilt
    independent: Robot = context.cache["rank:independent-robot"]
    return independent


def part_joints(description: Description) -> dict[str, str]:
    """``link -> its own joint`` for every link that is a *part* spinning beside the robot.

    A part is one rigid body at the end of the tree (the link and the links fixed to it, no
    moving joint below) moved by one joint of its own, and hanging from a body that carries
    something else someone uses: another moving branch (beside the part), or a tool frame (a
    link with no ``<visual>`` or ``<collision>``, like ``ee_link``, in a description that has
    geometry). A servo horn beside a gripper (Interbotix ``gripper_prop_link``), a finger
    beside a tool frame, a wheel or a spindle are parts; the last body of a single serial
    chain is not.
    """
    tree = LinkTree(description)
    bare = _links_without_geometry(description)
    order = tree.top_down()
    moves_below: dict[str, bool] = {}
    for joint in reversed(order):  # children before parents: does anything move below?
        below = joint.type != "fixed" or moves_below.get(joint.child, False)
        moves_below[joint.parent] = moves_below.get(joint.parent, False) or below
    parts: dict[str, str] = {}
    for mover in order:
        if mover.type == "fixed" or moves_below.get(mover.child, False):
            continue  # a fixed joint, or something moves below: not a single rigid body
        beside = any(
            member in bare
            or any(j.type != "fixed" and j.child != mover.child for j in tree.below.get(member, ()))
            for member in tree.rigid_body(mover.parent)
        )
        if beside:
            for link in tree.subtree(mover.child):
                parts[link] = mover.name
    return parts


def _links_without_geometry(description: Description) -> frozenset[str]:
    """Links with no ``<visual>`` and no ``<collision>`` (frames: ``tool0``, ``ee_link``).

    Empty for a description without any geometry (kinematics only): there a bare link says
    nothing about what it is for.
    """
    from jacobcli.loading.validated_tree import validated_tree

    if description.source_format == "mjcf":
        from jacobcli.loading.mjcf import bodies_with_geometry

        shaped = bodies_with_geometry(description)
    else:
        root = validated_tree(description.urdf_text, description.display_name)
        shaped = {
            str(link.get("name", "")): link.find("visual") is not None
            or link.find("collision") is not None
            for link in root.iterfind("link")
        }
    if not any(shaped.values()):
        return frozenset()
    return frozenset(name for name, has_shape in shaped.items() if not has_shape)
