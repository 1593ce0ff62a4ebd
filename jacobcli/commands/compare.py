"""``jacob compare``: check Jacobians computed elsewhere against jacob's, and say what is off.

The user's matrices are read in the convention they declare (frame, reference, row order,
column names); per sample the max absolute error against jacob's Jacobian is reported, and when
a sample fails :mod:`jacobcli.commands.compare_diagnosis` finds the convention they do follow.
``export_jacobians`` writes jacob's own Jacobians in a chosen convention for other tools.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any, NamedTuple

import numpy as np

from jacobcli.commands.compare_bank import ReferenceBank
from jacobcli.commands.compare_diagnosis import Diagnoser, Scored
from jacobcli.commands.compare_hypotheses import (
    Explanation,
    Hypothesis,
    drop_frames_explained_by_offset,
)
from jacobcli.commands.compare_robot import (
    declared_convention,
    robot_facts,
    urdf_column_order,
)
from jacobcli.errors import ConfigurationError, InputError, UsageError
from jacobcli.kinematics.configuration import Configuration, from_joint_values, from_vector
from jacobcli.kinematics.reference import ROW_LABELS, Reference
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.loading.user_jacobians import ROW_ORDERS, UserJacobianSet, UserSample

DEFAULT_ATOL = 1e-6
DEFAULT_RTOL = 1e-6
JOINT_ORDERS = ("pinocchio", "urdf")
DIAGNOSIS_SAMPLES = 12
"""The diagnosis searches on at most this many samples (spread over the file), then confirms
what it finds on every sample."""


class SampleResult(NamedTuple):
    """One sample read in the declared convention: its error against jacob's Jacobian.

    ``user`` is the user's matrix in jacob's layout (rows in jacob's order ``[v; w]``, one
    column per velocity index, zeros where the user gave no column) or None when its shape fits
    no such layout. ``worst`` is (row, column) of the largest difference; the column may be one
    of the user's that jacob has no place for.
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
    declared_rows: tuple[str, ...] = ()
    """The row labels as declared, in the user's row order."""
    diagnosed_samples: int = 0
    """How many samples the diagnosis searched on (all of them, up to DIAGNOSIS_SAMPLES)."""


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
    scored: Scored | None,
    labels: Sequence[str],
) -> tuple[list[SampleResult], str | None]:
    problem = None
    if scored is None:
        shapes = sorted({f"{s.jacobian.shape[0]} x {s.jacobian.shape[1]}" for s in samples})
        problem = (
            f"the matrices ({', '.join(shapes)}) fit no declared layout: jacob expects 6 or 3 "
            f"rows and nv = {len(labels)} columns (or one per joint listed in 'joints')"
        )
    results = []
    base = diagnoser.bank.jacobians(diagnoser.declared.frame, diagnoser.declared.reference)
    nv = len(labels)
    for s, (sample, q) in enumerate(zip(samples, qs, strict=True)):
        if scored is None:
            results.append(SampleResult(sample.label, q, math.inf, None, False, None, base[s]))
            continue
        user, jacob = scored.user[s], scored.predicted[s]
        error = np.abs(user - jacob)
        ok = bool(np.all(error <= diagnoser.atol + diagnoser.rtol * np.abs(jacob)))
        ok = ok and user.shape[1] == nv
        worst = None
        if error.size:
            row, col = np.unravel_index(int(np.argmax(error)), error.shape)
            names = tuple(labels) + scored.reading.extra_names
            worst = (ROW_LABELS[scored.rows[int(row)]], names[int(col)])
        results.append(
            SampleResult(
                sample.label,
                q,
                float(error.max(initial=0.0)),
                worst,
                ok,
                user[:, :nv],
                jacob[:, :nv],
            )
        )
    return results, problem


def _diagnose(
    diagnoser: Diagnoser, users: Sequence[np.ndarray]
) -> tuple[tuple[Explanation, ...], tuple[Explanation, ...], int]:
    """Search on a bounded spread of the samples, confirm on all: (diagnosis, closest, searched)."""
    count = len(users)
    if count <= DIAGNOSIS_SAMPLES:
        return *diagnoser.diagnose(), count
    picks = sorted({int(i) for i in np.linspace(0, count - 1, DIAGNOSIS_SAMPLES).round()})
    search = Diagnoser(
        [users[i] for i in picks],
        diagnoser.bank.subset(picks),
        diagnoser.declared,
        diagnoser.facts,
        diagnoser.atol,
        diagnoser.rtol,
    )
    passing, near = search.search()
    diagnoser.twins = search.twins
    confirmed = [s for s in (diagnoser.score(p.hypothesis) for p in passing + near) if s]
    explained = [s for s in confirmed if diagnoser.passes(s)]
    if explained:
        fewest = min(s.hypothesis.mistakes() for s in explained)
        best = [diagnoser.explain(s) for s in explained if s.hypothesis.mistakes() == fewest]
        return drop_frames_explained_by_offset(best), (), len(picks)
    ranked = sorted(confirmed, key=diagnoser.rank)
    return (), tuple(diagnoser.explain(s) for s in ranked[:3]), len(picks)


def _shared(values: set[Any], what: str) -> Any:
    if len(values) > 1:
        raise InputError(f"every sample must {what} the same way (or not at all)")
    return next(iter(values), None)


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

    ``rows`` is the declared row order (``vw`` default, or the file's) unless the matrices label
    their rows; ``degrees`` reads sample angles in degrees. Errors are absolute, in the
    matrices' units (m/rad or 1); a sample passes when every entry is within
    ``atol + rtol * |jacob's entry|``.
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
    joints = _shared({s.joints for s in samples if s.joints is not None}, "list its 'joints'")
    row_labels = _shared({s.rows for s in samples if s.rows is not None}, "label its rows")
    qs = [sample_configuration(robot, s, degrees) for s in samples]
    facts = robot_facts(robot)
    mimic_ids = tuple(robot.joint(m.joint).joint_id for m in facts.mimics)
    bank = ReferenceBank(robot, tuple(qs), mimic_ids)
    declared = declared_convention(robot, frame_ref, ref, rows, row_labels, joints, facts)
    users = [s.jacobian for s in samples]
    diagnoser = Diagnoser(users, bank, declared, facts, atol, rtol)
    scored = diagnoser.score(Hypothesis())
    results, problem = _per_sample(samples, qs, diagnoser, scored, facts.labels)
    passed = all(r.passed for r in results)
    diagnosis, closest, searched = ((), (), 0) if passed else _diagnose(diagnoser, users)
    said = declared.rows_for(samples[0].jacobian.shape[0]) or ()
    return CompareResult(
        frame=frame_ref,
        reference=ref,
        rows=rows,
        row_labels=tuple(ROW_LABELS[r] for r in scored.rows) if scored else ROW_LABELS,
        columns=facts.labels,
        atol=atol,
        rtol=rtol,
        samples=tuple(results),
        max_error=max(r.max_error for r in results),
        passed=passed,
        shape_problem=problem,
        diagnosis=diagnosis,
        closest=closest,
        declared_rows=tuple(ROW_LABELS[r] for r in said),
        diagnosed_samples=searched,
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
