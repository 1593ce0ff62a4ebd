"""``jacob compare``: check Jacobians computed elsewhere against jacob's, and say what is off.

The user's matrices are read in the convention they declare (frame, reference, row order,
column names); per sample the max absolute error against jacob's Jacobian is reported, and when
a sample fails :mod:`jacobcli.commands.compare_diagnosis` finds the convention they do follow.
``export_jacobians`` writes jacob's own Jacobians in a chosen convention for other tools.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import NamedTuple

import numpy as np

from jacobcli.commands.compare_bank import ReferenceBank
from jacobcli.commands.compare_diagnosis import (
    Declared,
    Diagnoser,
    Explanation,
    Hypothesis,
    RobotFacts,
)
from jacobcli.errors import ConfigurationError, InputError, UsageError
from jacobcli.kinematics.configuration import Configuration, from_joint_values, from_vector
from jacobcli.kinematics.reference import ROW_LABELS, Reference
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.loading.user_jacobians import ROW_ORDERS, UserJacobianSet, UserSample

DEFAULT_ATOL = 1e-6
DEFAULT_RTOL = 1e-6
JOINT_ORDERS = ("pinocchio", "urdf")


class SampleResult(NamedTuple):
    """One sample read in the declared convention: its error against jacob's Jacobian.

    ``user`` is the user's matrix in jacob's layout (rows ``[v; w]``, one column per velocity
    index, zeros where the user gave no column) or None when its shape fits no such layout.
    """

    label: str
    q: np.ndarray
    max_error: float
    worst: tuple[str, str] | None
    passed: bool
    user: np.ndarray | None
    jacob: np.ndarray


class CompareResult(NamedTuple):
    """Per-sample errors, the overall verdict and, on failure, the diagnosis."""

    frame: FrameRef
    reference: Reference
    rows: str
    row_labels: tuple[str, ...]
    columns: tuple[str, ...]
    atol: float
    rtol: float
    samples: tuple[SampleResult, ...]
    max_error: float
    passed: bool
    shape_problem: str | None
    diagnosis: tuple[Explanation, ...]
    closest: tuple[Explanation, ...]


def urdf_column_order(robot: Robot) -> tuple[int, ...]:
    """Velocity indices ordered by URDF joint declaration (joints not in the URDF first)."""
    declared = [j.name for j in robot.description.joints]
    position = {name: i for i, name in enumerate(declared)}
    joints = sorted(
        (j for j in robot.joints if j.nv > 0),
        key=lambda j: (j.name in position, position.get(j.name, -1)),
    )
    return tuple(j.idx_v + k for j in joints for k in range(j.nv))


def robot_facts(robot: Robot) -> RobotFacts:
    """Labels, URDF column order, revolute columns and frame names of ``robot``."""
    angular = [False] * robot.nv
    for joint in robot.joints:
        for k in range(joint.nv):
            angular[joint.idx_v + k] = joint.is_angular
    return RobotFacts(
        labels=tuple(robot.velocity_labels()),
        urdf_order=urdf_column_order(robot),
        angular_columns=tuple(angular),
        frame_names=tuple(str(f.name) for f in robot.model.frames),
        frame_kinds=tuple(robot.frame_at(i).kind for i in range(robot.model.nframes)),
        nq=robot.nq,
    )


def columns_from_names(robot: Robot, names: Sequence[str]) -> list[int]:
    """Velocity index of each named column (a label, or a joint name once per its nv)."""
    labels = robot.velocity_labels()
    used: dict[str, int] = {}
    indices = []
    for name in names:
        if name in labels and labels.count(name) == 1:
            index = labels.index(name)
        else:
            joint = next((j for j in robot.joints if j.name == name and j.nv > 0), None)
            offset = used.get(name, 0)
            if joint is None or offset >= joint.nv:
                raise InputError(
                    f"column '{name}' names no velocity coordinate; columns: {', '.join(labels)}"
                )
            index, used[name] = joint.idx_v + offset, offset + 1
        if index in indices:
            raise InputError(f"column '{name}' is listed twice")
        indices.append(index)
    return indices


def _column_rule(
    robot: Robot, frame: FrameRef, joints: tuple[str, ...] | None
) -> Callable[[int], list[int] | None]:
    """For n user columns: the named ones, all nv, or the joints moving the frame (else None)."""
    named = columns_from_names(robot, joints) if joints is not None else None
    supporting = [int(i) for i in robot.supporting_velocity_indices(frame)]

    def columns_for(n: int) -> list[int] | None:
        if named is not None:
            return named if len(named) == n else None
        if n == robot.nv:
            return list(range(n))
        if n == len(supporting):
            return supporting
        return None

    return columns_for


def sample_configuration(robot: Robot, sample: UserSample, degrees: bool = False) -> np.ndarray:
    """The Pinocchio q of a user sample (joint values in rad or m, or a raw nq vector)."""
    try:
        if sample.q_joints is not None:
            return from_joint_values(robot, sample.q_joints, degrees)
        if sample.q_vector is not None:
            return from_vector(robot, sample.q_vector, degrees)
    except ConfigurationError as error:
        raise ConfigurationError(f"{sample.label}: {error.message}", file=error.file) from error
    raise ConfigurationError(f"{sample.label}: no configuration (pass --q, --q-file, ...)")


def _per_sample(
    samples: Sequence[UserSample],
    qs: Sequence[np.ndarray],
    diagnoser: Diagnoser,
    labels: Sequence[str],
) -> tuple[list[SampleResult], str | None]:
    scored = diagnoser.score(Hypothesis())
    problem = None
    if scored is None:
        shapes = sorted({f"{s.jacobian.shape[0]} x {s.jacobian.shape[1]}" for s in samples})
        problem = (
            f"the matrices ({', '.join(shapes)}) fit no declared layout: jacob expects 6 or 3 "
            f"rows and nv = {len(labels)} columns (or one per joint listed in 'joints')"
        )
    results = []
    base = diagnoser.bank.jacobians(diagnoser.declared.frame, diagnoser.declared.reference)
    for s, (sample, q) in enumerate(zip(samples, qs, strict=True)):
        if scored is None:
            results.append(SampleResult(sample.label, q, math.inf, None, False, None, base[s]))
            continue
        user, jacob = scored.user[s], scored.predicted[s]
        error = np.abs(user - jacob)
        row, col = np.unravel_index(int(np.argmax(error)), error.shape)
        ok = bool(np.all(error <= diagnoser.atol + diagnoser.rtol * np.abs(jacob)))
        worst = (ROW_LABELS[int(row)], labels[int(col)]) if error.size else None
        results.append(
            SampleResult(sample.label, q, float(error.max(initial=0.0)), worst, ok, user, jacob)
        )
    return results, problem


def compare_jacobians(
    robot: Robot,
    frame: FrameRef | str,
    reference: Reference | str,
    samples: UserJacobianSet | Sequence[UserSample],
    atol: float = DEFAULT_ATOL,
    rtol: float = DEFAULT_RTOL,
    *,
    rows: str | None = None,
    degrees: bool = False,
) -> CompareResult:
    """Compare user Jacobians with jacob's for ``frame`` in ``reference`` (all samples).

    ``rows`` is the declared row order (``vw`` default, or the file's); ``degrees`` reads
    sample angles in degrees. Errors are absolute, in the matrices' units (m/rad or 1);
    a sample passes when every entry is within ``atol + rtol * |jacob's entry|``.
    """
    frame_ref = robot.frame(frame) if isinstance(frame, str) else frame
    ref = Reference.parse(reference) if isinstance(reference, str) else reference
    if isinstance(samples, UserJacobianSet):
        rows = rows or samples.rows
        samples = samples.samples
    rows = rows or "vw"
    if rows not in ROW_ORDERS:
        raise UsageError(f"row order must be vw or wv, got '{rows}'")
    if not samples:
        raise InputError("no samples to compare")
    joint_lists = {s.joints for s in samples if s.joints is not None}
    if len(joint_lists) > 1:
        raise InputError("every sample must list the same 'joints' (or none)")
    joints = next(iter(joint_lists), None)
    qs = [sample_configuration(robot, s, degrees) for s in samples]
    bank = ReferenceBank(robot, tuple(qs))
    declared = Declared(
        frame=frame_ref.frame_id,
        frame_name=frame_ref.name,
        reference=ref,
        rows=rows,
        columns_for=_column_rule(robot, frame_ref, joints),
    )
    facts = robot_facts(robot)
    diagnoser = Diagnoser([s.jacobian for s in samples], bank, declared, facts, atol, rtol)
    results, problem = _per_sample(samples, qs, diagnoser, facts.labels)
    passed = all(r.passed for r in results)
    diagnosis, closest = ((), ()) if passed else diagnoser.diagnose()
    user_rows = {r.user.shape[0] for r in results if r.user is not None}
    return CompareResult(
        frame=frame_ref,
        reference=ref,
        rows=rows,
        row_labels=ROW_LABELS[: min(user_rows)] if user_rows else ROW_LABELS,
        columns=facts.labels,
        atol=atol,
        rtol=rtol,
        samples=tuple(results),
        max_error=max(r.max_error for r in results),
        passed=passed,
        shape_problem=problem,
        diagnosis=diagnosis,
        closest=closest,
    )


def _joint_values(robot: Robot, q: np.ndarray) -> dict[str, float] | None:
    """``{joint: value}`` (continuous joints as an angle) if every joint is scalar, else None."""
    values: dict[str, float] = {}
    for joint in robot.joints:
        if joint.kind == "continuous":
            values[joint.name] = math.atan2(q[joint.idx_q + 1], q[joint.idx_q])
        elif joint.nq == 1:
            values[joint.name] = float(q[joint.idx_q])
        elif joint.nq != 0:
            return None
    return values


def export_jacobians(
    robot: Robot,
    frame: FrameRef,
    reference: Reference,
    configurations: Sequence[Configuration],
    *,
    rows: str = "vw",
    joint_order: str = "pinocchio",
    joint_values: bool = True,
) -> UserJacobianSet:
    """jacob's Jacobians of ``frame`` at ``configurations``, in the requested convention.

    ``rows`` ``vw``/``wv``; ``joint_order`` ``pinocchio`` (velocity order) or ``urdf`` (joint
    declaration order); with ``joint_values`` q is written as ``{joint: value}`` when every joint
    is scalar, else as the raw nq vector.
    """
    if rows not in ROW_ORDERS:
        raise UsageError(f"--rows must be vw or wv, got '{rows}'")
    if joint_order not in JOINT_ORDERS:
        raise UsageError(f"--joint-order must be pinocchio or urdf, got '{joint_order}'")
    order = list(urdf_column_order(robot)) if joint_order == "urdf" else list(range(robot.nv))
    labels = robot.velocity_labels()
    samples = []
    for configuration in configurations:
        jac = robot.frame_jacobian(configuration.q, frame, reference)[:, order]
        if rows == "wv":
            jac = np.vstack([jac[3:6], jac[0:3]])
        named = _joint_values(robot, configuration.q) if joint_values else None
        samples.append(
            UserSample(
                label=configuration.label,
                jacobian=jac,
                q_vector=None if named is not None else tuple(float(v) for v in configuration.q),
                q_joints=named,
                joints=tuple(labels[i] for i in order),
            )
        )
    return UserJacobianSet(
        path=None, samples=tuple(samples), frame=frame.name, reference=reference.value, rows=rows
    )
