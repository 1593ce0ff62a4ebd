"""Rank and conditioning rules at the checked frames (J301-J303), on jacob's svd library.

The *expected rank* of a frame is ``min(n_support, motion_dim)``: ``n_support`` is the number of
velocity coordinates that move the frame, and ``motion_dim`` the dimension of every twist the
frame can ever have (the rank of the Jacobian columns stacked over the random samples; 3 for a
planar arm, 6 for a spatial one). The *generic rank* is the highest rank over the samples
(:func:`jacobcli.commands.svd.generic_rank`, as ``jacob svd``). Both are independent of the
reference frame and of row weights; conditioning is not, see J303.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from typing import Any, NamedTuple

import numpy as np

from jacobcli.checks.model import CheckContext, Finding, Severity
from jacobcli.checks.rules_common import (
    as_list,
    frame_location,
    joint_location,
    model_rule,
    owner_joint,
    registered,
    sample_configurations,
)
from jacobcli.commands.svd import generic_rank, svd_at
from jacobcli.kinematics.configuration import neutral
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.numerics.linalg import analyze, dependent_joints
from jacobcli.numerics.tasks import ROWS, make_task

REFERENCE = Reference.LOCAL_WORLD_ALIGNED
RANK_OPTIONS = {"samples": 32, "seed": 0, "rank_tol": 1e-6}
MIN_LENGTH_SCALE = 0.01
"""Metres; the automatic length scale never goes below this (a frame on its last joint)."""


class FrameRank(NamedTuple):
    """What J301-J303 share for one frame: support, expected and generic rank, a full-rank q."""

    support: np.ndarray
    labels: tuple[str, ...]
    expected: int
    generic: int
    generic_q: np.ndarray
    generic_label: str


def frame_rank(
    context: CheckContext, frame: FrameRef, samples: int, seed: int, rank_tol: float
) -> FrameRank:
    """The shared rank facts of ``frame`` (computed once per options and kept in the cache)."""
    key = f"rank:{frame.frame_id}:{samples}:{seed}:{rank_tol}"
    if key not in context.cache:
        assert context.robot is not None
        context.cache[key] = _frame_rank(context.robot, frame, samples, seed, rank_tol)
    result: FrameRank = context.cache[key]
    return result


def _frame_rank(
    robot: Robot, frame: FrameRef, samples: int, seed: int, rank_tol: float
) -> FrameRank:
    support = robot.supporting_velocity_indices(frame)
    labels = tuple(robot.velocity_labels()[i] for i in support)
    configurations = sample_configurations(robot, samples, seed, include_neutral=False)
    blocks = [robot.frame_jacobian(q, frame, REFERENCE)[:, support] for _, q in configurations]
    motion_dim = analyze(np.hstack(blocks), rank_tol).rank if blocks else 0
    ranks = [analyze(block, rank_tol).rank for block in blocks]
    generic = generic_rank(robot, frame, REFERENCE, samples=samples, seed=seed, rank_tol=rank_tol)
    best = int(np.argmax(ranks)) if ranks else 0
    label, q = configurations[best] if configurations else ("neutral", neutral(robot))
    return FrameRank(
        support=support,
        labels=labels,
        expected=min(len(support), motion_dim),
        generic=max([generic, *ranks]),
        generic_q=q,
        generic_label=label,
    )


def _rank_options(options: Mapping[str, Any]) -> tuple[int, int, float]:
    return int(options["samples"]), int(options["seed"]), float(options["rank_tol"])


@model_rule("J301", "structural-rank-deficiency", RANK_OPTIONS)
def structural_rank_deficiency(
    context: CheckContext, options: Mapping[str, Any]
) -> Iterator[Finding]:
    """The joints that move a frame can never reach the rank they should: some are redundant.

    What: the generic rank (highest rank of the Jacobian over ``samples`` seeded random
    configurations, ``seed``, relative tolerance ``rank_tol``) is below the expected rank
    ``min(n_support, motion_dim)``: the number of joint velocities moving the frame, capped by
    the dimension of the twists the frame can ever have (6 for a spatial arm, 3 for a planar
    one, so a planar 2R arm with rank 2 or a planar 4R arm with rank 3 is not deficient).
    The finding names the joints that combine into zero motion at every configuration, from
    the right null vectors (e.g. two joints with coincident axes), and points at the last of
    them; frames sharing the same dependent joints get one finding (``data.frames``).

    Why: such a pair of joints duplicates one motion and loses another the designer meant to
    have; usually a copy-paste origin or axis. IK and rank checks on the frame are then
    meaningless.

    Failing (joint3 has the same axis and origin as joint2)::

        <joint name="joint2" ...><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/></joint>
        <joint name="joint3" ...><origin xyz="0 0 0"/><axis xyz="0 1 0"/></joint>

    Passing::

        <joint name="joint3" ...><origin xyz="0 0 0.4"/><axis xyz="0 1 0"/></joint>
    """
    robot = context.robot
    if robot is None:
        return
    found = registered("J301")
    samples, seed, rank_tol = _rank_options(options)
    deficient: dict[str, list[tuple[FrameRef, FrameRank, list[list[str]]]]] = {}
    for frame in context.frames:
        facts = frame_rank(context, frame, samples, seed, rank_tol)
        if facts.generic >= facts.expected:
            continue
        jacobian = robot.frame_jacobian(facts.generic_q, frame, REFERENCE)[:, facts.support]
        groups = dependent_joints(jacobian, facts.labels, rank_tol)
        shown = "; ".join(" + ".join(f"'{name}'" for name in group) for group in groups)
        deficient.setdefault(shown, []).append((frame, facts, groups))
    for shown, cases in deficient.items():
        frame, facts, groups = cases[0]
        others = f" (and {len(cases) - 1} other frame(s) below them)" if len(cases) > 1 else ""
        message = (
            f"frame '{frame.name}'{others}: generic rank {facts.generic} < expected "
            f"{facts.expected} ({len(facts.support)} joint velocities); dependent joints: {shown}"
        )
        last = owner_joint(robot, groups[-1][-1]) if groups else None
        location = joint_location(context, last) if last else frame_location(context, frame.name)
        yield found.finding(
            message,
            location,
            frame=frame.name,
            frames=[case[0].name for case in cases],
            generic_rank=facts.generic,
            expected_rank=facts.expected,
            dependent_joints=groups,
            samples=samples,
            seed=seed,
            rank_tol=rank_tol,
            q=as_list(facts.generic_q),
        )


@model_rule("J302", "singular-at-neutral", RANK_OPTIONS, Severity.WARNING)
def singular_at_neutral(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """The frame's Jacobian at the neutral configuration has less than its generic rank.

    What: at q = 0 (Pinocchio's neutral, jacob's default configuration) the numerical rank is
    below the generic rank over ``samples`` random configurations: the robot starts in a
    singularity. The finding names the lost task directions (left singular vectors) and the
    joints that cancel out (right null vectors).

    Why: a fully stretched or folded zero pose is common, but velocity IK, teleoperation and
    jacob's own default views start there; choose a zero pose (or a home pose) away from it,
    or accept the warning knowingly.

    Failing: a planar 3R arm stretched out at q = 0 (every joint origin along x, all axes
    along z): no joint can move the tip along the arm, so the rank is 2 instead of 3::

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
    q0 = neutral(robot)
    for frame in context.frames:
        facts = frame_rank(context, frame, samples, seed, rank_tol)
        at_zero = svd_at(robot, frame, REFERENCE, q0, rank_tol=rank_tol, generic=facts.generic)
        if not at_zero.singular:
            continue
        lost = at_zero.left_vectors[:, at_zero.rank : facts.generic]
        directions = [_direction(lost[:, k]) for k in range(lost.shape[1])]
        jacobian = robot.frame_jacobian(q0, frame, REFERENCE)[:, facts.support]
        groups = dependent_joints(jacobian, facts.labels, rank_tol)
        message = (
            f"frame '{frame.name}': rank {at_zero.rank} at neutral < generic rank "
            f"{facts.generic}; lost direction(s): {', '.join(directions)}"
        )
        yield found.finding(
            message,
            frame_location(context, frame.name),
            frame=frame.name,
            reference=REFERENCE.value,
            rank=at_zero.rank,
            generic_rank=facts.generic,
            singular_values=as_list(at_zero.singular_values),
            lost_directions=[as_list(lost[:, k]) for k in range(lost.shape[1])],
            dependent_joints=groups,
            samples=samples,
            seed=seed,
            q=as_list(q0),
        )


def _direction(vector: np.ndarray) -> str:
    """``+0.71 vx -0.71 wz``: the significant components of a task direction."""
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
    """The frame's weighted Jacobian at neutral has a condition number above ``threshold``.

    What: at q = 0 the condition number ``sigma_1 / sigma_r`` (r = the generic rank) of the
    Jacobian with its angular rows multiplied by a length scale L (metres) exceeds
    ``threshold`` (default 1000). Scaling the angular rows makes rad/s comparable with m/s
    (a rotation of 1 rad moves a point at distance L by L metres), so the number does not
    depend on whether the robot is measured in metres or millimetres. ``length_scale`` 0
    (default) picks L automatically: the largest distance at neutral from the frame origin to
    the origin of a joint moving it (the frame's reach), at least 0.01 m. A singular neutral
    pose is J302's business and is not reported again here.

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
    q0 = neutral(robot)
    for frame in context.frames:
        facts = frame_rank(context, frame, samples, seed, rank_tol)
        if facts.generic == 0:
            continue
        length = float(options["length_scale"]) or reach(robot, frame, q0)
        task = make_task(length_scale=length)
        at_zero = svd_at(
            robot, frame, REFERENCE, q0, task, rank_tol=rank_tol, generic=facts.generic
        )
        if at_zero.singular or not at_zero.condition_number > threshold:
            continue
        message = (
            f"frame '{frame.name}': condition number {at_zero.condition_number:.3g} at neutral "
            f"(threshold {threshold:g}; angular rows scaled by L = {length:.3g} m)"
        )
        yield found.finding(
            message,
            frame_location(context, frame.name),
            frame=frame.name,
            reference=REFERENCE.value,
            condition_number=at_zero.condition_number,
            threshold=threshold,
            length_scale=length,
            singular_values=as_list(at_zero.singular_values),
            generic_rank=facts.generic,
            q=as_list(q0),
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
