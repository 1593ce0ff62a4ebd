"""Rank and conditioning rules at the checked frames (J301-J303), on jacob's svd library.

The *expected rank* of a frame is ``min(n_support, motion_dim)``: ``n_support`` is the number of
velocity coordinates that move the frame, and ``motion_dim`` the dimension of every twist the
frame can ever have (its *generic range*: the span of its Jacobian over the random samples; 3
for a planar arm, 6 for a spatial one). The *generic rank* is the highest rank over the samples
(:func:`jacobcli.commands.svd.generic_range`, as ``jacob svd``). Both are independent of the
reference frame and of row weights; conditioning is not, see J303. J302 and J303 judge the
*reference configuration*: neutral, clamped into the joint limits
(:func:`jacobcli.kinematics.configuration.reference_configuration`).
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from typing import Any, NamedTuple

import numpy as np

from jacobcli.checks.model import CheckContext, Finding, Severity
from jacobcli.checks.rank_facts import (
    REFERENCE,
    FrameRank,
    chains,
    frame_rank,
    independent_robot,
    losing_joint,
    mimic_joint_names,
    part_joints,
)
from jacobcli.checks.rules_common import (
    as_list,
    frame_location,
    joint_location,
    model_rule,
    owner_joint,
    registered,
)
from jacobcli.checks.sampled import sampled
from jacobcli.commands.svd import SvdEvaluation, svd_at
from jacobcli.kinematics.configuration import reference_configuration
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.numerics.linalg import (
    analyze,
    condition_number,
    dependent_joints,
    numerical_ranks,
    structural_dependencies,
)
from jacobcli.numerics.tasks import ROWS, make_task, task_matrix

RANK_OPTIONS = {"samples": 32, "seed": 0, "rank_tol": 1e-6}
MIN_LENGTH_SCALE = 0.01
"""Metres; the automatic length scale never goes below this (a frame on its last joint)."""


def _rank_options(options: Mapping[str, Any]) -> tuple[int, int, float]:
    return int(options["samples"]), int(options["seed"]), float(options["rank_tol"])


@model_rule("J301", "structural-rank-deficiency", RANK_OPTIONS)
def structural_rank_deficiency(
    context: CheckContext, options: Mapping[str, Any]
) -> Iterator[Finding]:
    """Joints that move a frame cancel out at every configuration, and the frame loses rank.

    What: some joints moving a checked frame combine into zero motion with the same weights
    at every one of ``samples`` seeded random configurations (``seed``; relative tolerance
    ``rank_tol``): two revolute joints with coincident axes, two parallel prismatic joints,
    and this lowers the frame's generic rank below its expected rank ``min(n_joints,
    motion_dim)`` (motion_dim: 6 for a spatial arm, 3 for a planar one). The finding names
    those joints and points at the last of them; frames sharing them get one finding
    (``data.frames``).

    Not judged, by construction (``data.left_out`` names them per frame):

    - **mimic joints**, honoured or not: a mimic linkage (a parallelogram lever, coupled
      fingers) repeats an axis by design. The rule looks at the independent joints only,
      each with a column of its own (a model that honours mimics is rebuilt without them).
    - **the joint of a part**: a single rigid body at the end of the tree, moved by one joint
      of its own, hanging from a body that carries something else someone uses (another
      moving branch, or a tool frame: a link with no visual or collision in a description
      that has geometry). A servo horn coaxial with the wrist beside a gripper, a spindle, a
      wheel: its spin duplicates an axis the chain already has, and no frame beside it loses
      anything.
    - **redundancy**: joints whose combination into zero motion changes with the
      configuration (a planar chain of four or more parallel joints, or a finger of six
      flexion joints on an abduction joint) are a redundant design, not a defect; nor is a
      duplicate that leaves the rank at its expected value (a coaxial pair in a planar 4R arm).

    Why: a pair of joints that duplicates one motion loses another the designer meant to
    have; usually a copy-paste origin or axis. IK and rank checks on the frame are then
    meaningless.

    Failing (joint3 has the same axis and origin as joint2)::

        <joint name="joint2" ...><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/></joint>
        <joint name="joint3" ...><origin xyz="0 0 0"/><axis xyz="0 1 0"/></joint>

    Passing::

        <joint name="joint3" ...><origin xyz="0 0 0.4"/><axis xyz="0 1 0"/></joint>
    """
    if context.robot is None or context.description is None:
        return
    found = registered("J301")
    samples, seed, rank_tol = _rank_options(options)
    robot = independent_robot(context)
    mimics = mimic_joint_names(context.description)
    shared = sampled(robot)  # the draws (and Jacobians) of the other sampling rules
    parts = part_joints(context.description)
    deficient: dict[str, list[tuple[str, dict[str, Any]]]] = {}
    for checked in context.frames:
        frame = robot.frame(checked.name)
        part = parts.get(checked.name) if checked.kind == "link" else None
        moving = {owner_joint(robot, label) for label in _labels(robot, frame)}
        left_out = {"mimic": sorted(mimics & moving), "part": [part] if part else []}
        columns = _judged_columns(robot, frame, mimics | {part} if part else mimics)
        if samples == 0 or columns.size == 0:
            continue
        blocks = [jacobian[:, columns] for jacobian in shared.jacobians(frame, samples, seed)]
        generic = int(numerical_ranks(np.array(blocks), rank_tol).max())
        expected = min(columns.size, analyze(np.hstack(blocks), rank_tol).rank)
        if generic >= expected:
            continue
        labels = [robot.velocity_labels()[i] for i in columns]
        groups = structural_dependencies(blocks, labels, rank_tol)
        if not groups:
            continue  # redundancy that changes with the configuration
        shown = "; ".join(" + ".join(f"'{name}'" for name in group) for group in groups)
        facts: dict[str, Any] = {
            "generic_rank": generic,
            "expected_rank": expected,
            "joints": labels,
            "dependent_joints": groups,
            "left_out": {key: value for key, value in left_out.items() if value},
        }
        deficient.setdefault(shown, []).append((frame.name, facts))
    for shown, cases in deficient.items():
        name, facts = cases[0]
        others = f" (and {len(cases) - 1} other frame(s))" if len(cases) > 1 else ""
        message = (
            f"frame '{name}'{others}: generic rank {facts['generic_rank']} < expected "
            f"{facts['expected_rank']} ({len(facts['joints'])} joint velocities): {shown} "
            "cancel out at every configuration"
        )
        last = owner_joint(robot, facts["dependent_joints"][-1][-1])
        yield found.finding(
            message,
            joint_location(context, last),
            frame=name,
            frames=[case[0] for case in cases],
            **facts,
            samples=samples,
            seed=seed,
            rank_tol=rank_tol,
        )


def _labels(robot: Robot, frame: FrameRef) -> list[str]:
    labels = robot.velocity_labels()
    return [labels[int(i)] for i in robot.supporting_velocity_indices(frame)]


def _judged_columns(
    robot: Robot, frame: FrameRef, left_out: set[str] | frozenset[str]
) -> np.ndarray:
    """The frame's supporting velocity indices, without those of the ``left_out`` joints."""
    labels = robot.velocity_labels()
    support = robot.supporting_velocity_indices(frame)
    kept = [int(i) for i in support if owner_joint(robot, labels[int(i)]) not in left_out]
    return np.array(kept, dtype=int)


@model_rule("J302", "singular-at-neutral", RANK_OPTIONS, Severity.INFO)
def singular_at_neutral(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """A kinematic chain is singular at the reference configuration (neutral, within limits).

    What: at the reference configuration (every joint at 0, or at its nearest limit when 0 is
    outside its limits) the Jacobian's numerical rank is below its generic rank over
    ``samples`` random configurations. One finding per kinematic chain: frames whose chain
    first loses rank at the same joint are one finding, reported at the frame with the
    fewest joints (``data.frames`` lists them all, ``data.joint`` names that joint). The
    finding names the lost task directions: the part of the frame's generic range the
    Jacobian no longer reaches (for more than one, a basis aligned with task rows where
    possible, stated as a subspace) and the joints that cancel out. Information by default.

    Why: a fully stretched or folded zero pose is common and often deliberate, but velocity
    IK, teleoperation and jacob's own default views start there; choose a zero (or home)
    pose away from it, or raise the severity if a singular start matters to you.

    Failing: a planar 3R arm stretched out at q = 0 (every joint origin along x, all axes
    along z): no joint can move the tip along the arm (vx), so the rank is 2 instead of 3::

        <joint name="elbow" type="revolute"><origin xyz="1 0 0" rpy="0 0 0"/>
          <axis xyz="0 0 1"/> ...

    Passing: the elbow bent at q = 0::

        <joint name="elbow" type="revolute"><origin xyz="1 0 0" rpy="0 0 1.2"/>
          <axis xyz="0 0 1"/> ...
    """
    robot = context.robot
    if robot is None:
        return
    found = registered("J302")
    samples, seed, rank_tol = _rank_options(options)
    q_ref = reference_configuration(robot)
    evaluated: dict[str, tuple[FrameRank, SvdEvaluation]] = {}
    keys = []
    for frame in context.frames:
        facts = frame_rank(context, frame, samples, seed, rank_tol)
        jacobian = robot.frame_jacobian(q_ref, frame, REFERENCE)
        if analyze(jacobian, rank_tol).rank >= facts.generic.rank:
            continue  # not singular: svd_at's verdict, without decomposing the generic range
        generic = facts.generic.range(rank_tol)
        at_ref = svd_at(robot, frame, REFERENCE, q_ref, rank_tol=rank_tol, generic=generic)
        joint = losing_joint(
            robot, facts, jacobian, lambda cols, g: analyze(cols, rank_tol).rank < g, rank_tol
        )
        evaluated[frame.name] = (facts, at_ref)
        keys.append((joint, len(facts.support), frame))
    for chain in chains(keys):
        frame = chain[0]
        facts, at_ref = evaluated[frame.name]
        joint = next(joint for joint, _, key in keys if key == frame)
        lost = at_ref.lost_directions
        jacobian = robot.frame_jacobian(q_ref, frame, REFERENCE)[:, facts.support]
        others = f" (and {len(chain) - 1} other frame(s) of its chain)" if len(chain) > 1 else ""
        message = (
            f"frame '{frame.name}'{others}: rank {at_ref.rank} at the reference configuration "
            f"< generic rank {at_ref.generic_rank} (the chain loses rank at joint '{joint}'); "
            f"{describe_lost(lost, at_ref.rank_deficiency)}"
        )
        yield found.finding(
            message,
            frame_location(context, frame.name),
            frame=frame.name,
            frames=[member.name for member in chain],
            joint=joint,
            reference=REFERENCE.value,
            configuration="reference",
            rank=at_ref.rank,
            generic_rank=at_ref.generic_rank,
            singular_values=as_list(at_ref.singular_values),
            lost_directions=[as_list(lost[:, k]) for k in range(lost.shape[1])],
            lost_subspace=lost.shape[1] > 1,
            dependent_joints=dependent_joints(jacobian, facts.labels, rank_tol),
            samples=samples,
            seed=seed,
            q=as_list(q_ref),
        )


def describe_lost(lost: np.ndarray, deficiency: int) -> str:
    """``lost direction: [+1.00 vx]``, or the subspace the lost directions lie in."""
    shown = ", ".join(direction(lost[:, k]) for k in range(lost.shape[1]))
    if lost.shape[1] == 0:
        return "no lost direction within the generic range"
    if lost.shape[1] == 1:
        return f"lost direction: {shown}"
    if lost.shape[1] == deficiency:
        return f"lost subspace ({lost.shape[1]} directions) spanned by {shown}"
    return f"{deficiency} direction(s) lost within the subspace spanned by {shown}"


def direction(vector: np.ndarray) -> str:
    """``[+0.71 vx -0.71 wz]``: the significant components of a task direction."""
    parts = [f"{value:+.2f} {ROWS[i]}" for i, value in enumerate(vector) if abs(value) > 0.05]
    return "[" + " ".join(parts) + "]"


@model_rule(
    "J303",
    "ill-conditioned-at-neutral",
    {**RANK_OPTIONS, "threshold": 1000.0, "length_scale": 0.0},
    Severity.WARNING,
)
def ill_conditioned_at_neutral(
    context: CheckContext, options: Mapping[str, Any]
) -> Iterator[Finding]:
    """A chain's weighted Jacobian at the reference configuration is ill-conditioned.

    What: at the reference configuration (neutral, clamped into the joint limits) the
    condition number ``sigma_1 / sigma_r`` (r = the generic rank) of the Jacobian with its
    angular rows multiplied by a length scale L (metres) exceeds ``threshold`` (default 1000).
    Scaling the angular rows makes rad/s comparable with m/s (a rotation of 1 rad moves a
    point at distance L by L metres), so the number does not depend on whether the robot is
    measured in metres or millimetres. ``length_scale`` 0 (default) picks L automatically:
    the largest distance at the reference configuration from the frame origin to the origin
    of a joint moving it (the frame's reach), at least 0.01 m. One finding per kinematic
    chain (frames whose chain first exceeds the threshold at the same joint). A singular
    reference configuration is J302's business and is not reported again here.

    Why: near a singularity small task velocities need huge joint velocities and the
    Jacobian's inverse amplifies noise; a zero pose that is nearly singular is a poor default.

    Failing: an arm whose elbow is bent by 0.001 rad at q = 0 (almost stretched).

    Passing: the same arm with the elbow bent by 0.5 rad at q = 0.
    """
    robot = context.robot
    if robot is None:
        return
    found = registered("J303")
    samples, seed, rank_tol = _rank_options(options)
    threshold = float(options["threshold"])
    q_ref = reference_configuration(robot)
    evaluated: dict[str, tuple[Conditioning, float]] = {}
    keys = []
    for frame in context.frames:
        facts = frame_rank(context, frame, samples, seed, rank_tol)
        if facts.generic.rank == 0:
            continue
        length = float(options["length_scale"]) or reach(robot, frame, q_ref)
        task = make_task(length_scale=length)
        weighted = task_matrix(robot.frame_jacobian(q_ref, frame, REFERENCE), task)
        at_ref = conditioning(weighted, facts.generic.rank, rank_tol)
        if at_ref.singular or not at_ref.condition_number > threshold:
            continue

        def loses(columns: np.ndarray, generic: int) -> bool:
            s = analyze(columns, rank_tol).singular_values
            return generic > 0 and condition_number(s, generic) > threshold

        joint = losing_joint(robot, facts, weighted, loses, rank_tol)
        evaluated[frame.name] = (at_ref, length)
        keys.append((joint, len(facts.support), frame))
    for chain in chains(keys):
        frame = chain[0]
        at_ref, length = evaluated[frame.name]
        others = f" (and {len(chain) - 1} other frame(s) of its chain)" if len(chain) > 1 else ""
        message = (
            f"frame '{frame.name}'{others}: condition number {at_ref.condition_number:.3g} at "
            f"the reference configuration (threshold {threshold:g}; angular rows scaled by "
            f"L = {length:.3g} m)"
        )
        yield found.finding(
            message,
            frame_location(context, frame.name),
            frame=frame.name,
            frames=[member.name for member in chain],
            reference=REFERENCE.value,
            configuration="reference",
            condition_number=at_ref.condition_number,
            threshold=threshold,
            length_scale=length,
            singular_values=as_list(at_ref.singular_values),
            generic_rank=at_ref.generic_rank,
            q=as_list(q_ref),
        )


class Conditioning(NamedTuple):
    """The weighted Jacobian at the reference configuration, as J303 judges it.

    What :func:`~jacobcli.commands.svd.svd_at` reports of it: ``singular`` when its rank is
    below the generic rank, the condition number over the generic rank (raised to the rank
    reached here when that is higher), the singular values.
    """

    singular: bool
    condition_number: float
    singular_values: np.ndarray
    generic_rank: int


def conditioning(weighted: np.ndarray, generic_rank: int, rank_tol: float) -> Conditioning:
    """:class:`Conditioning` of the weighted Jacobian against the frame's generic rank."""
    svd = analyze(weighted, rank_tol)
    rank = max(generic_rank, svd.rank)
    return Conditioning(
        singular=svd.rank < rank,
        condition_number=condition_number(svd.singular_values, rank),
        singular_values=svd.singular_values,
        generic_rank=rank,
    )


def reach(robot: Robot, frame: FrameRef, q: np.ndarray) -> float:
    """Largest finite distance from the frame origin to a supporting joint origin at ``q``
    (at least 0.01 m; distances that overflow, from absurd origins, are left out)."""
    frame_origin = robot.frame_placement(q, frame).translation
    joint_id = int(robot.model.frames[frame.frame_id].parentJoint)
    distances = [
        float(np.linalg.norm(robot.data.oMi[int(j)].translation - frame_origin))
        for j in robot.model.supports[joint_id]
        if int(j) > 0
    ]
    return max([MIN_LENGTH_SCALE, *(d for d in distances if math.isfinite(d))])
