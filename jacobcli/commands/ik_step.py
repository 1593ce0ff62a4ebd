"""``jacob ik-step``: one damped least-squares velocity IK step, or a resolved-rate loop.

The pose error is ``log6(oMf^-1 oMdes)``, a twist in the frame's LOCAL axes, then mapped to the
chosen reference with the same adjoint as the Jacobian (LWA: rotation ``R``; WORLD: ``oMf``),
so twist, error and Jacobian are always expressed in one frame. The desired task twist is
``gain * error`` (or the given ``--twist``); ``qdot`` solves it by DLS, plus an optional
null-space term; ``q_next = integrate(q, qdot dt)``.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np
import pinocchio as pin

from jacobcli.commands.joint_columns import joint_columns
from jacobcli.commands.svd import generic_rank
from jacobcli.errors import UsageError
from jacobcli.kinematics.configuration import limit_violations, mid_range
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.numerics.dls import (
    DEFAULT_DAMPING,
    DEFAULT_EPSILON,
    DEFAULT_LAMBDA_MAX,
    NullSpaceTerm,
    adaptive_damping,
    damped_solve,
    null_space_term,
    velocity_limit_scale,
)
from jacobcli.numerics.linalg import DEFAULT_ABS_TOL, DEFAULT_RANK_TOL, analyze
from jacobcli.numerics.tasks import TaskSpec, task_matrix, task_vector

NULLSPACE_TASKS = ("mid-range",)
MAX_ITERATIONS = 100_000
"""The most resolved-rate steps of one ``--iterations`` run (each ~50 us on a 7-DoF arm)."""


class PoseTarget(NamedTuple):
    """A desired world placement; ``None`` parts are kept from the frame's initial placement."""

    translation: np.ndarray | None = None
    rotation: np.ndarray | None = None


class IkSettings(NamedTuple):
    """How a step is computed: task rows/weights, damping, gain (1/s), dt (s), null space."""

    task: TaskSpec
    damping: float = DEFAULT_DAMPING
    adaptive: bool = False
    epsilon: float = DEFAULT_EPSILON
    lambda_max: float = DEFAULT_LAMBDA_MAX
    gain: float = 1.0
    dt: float = 0.01
    nullspace: str | None = None
    nullspace_gain: float = 1.0
    respect_velocity_limits: bool = False
    rank_tol: float = DEFAULT_RANK_TOL
    abs_tol: float = DEFAULT_ABS_TOL


class IkStep(NamedTuple):
    """One step at ``q``.

    ``desired`` and ``achieved`` are task-row twists (m/s, rad/s, unweighted) in the reference
    frame; ``achieved = J qdot`` after any velocity-limit scaling. ``pose_error`` is the 6-D
    error in the reference frame (None for a twist target); ``error_norm`` its weighted task
    norm. ``gains``/``pinv_gains`` are per singular direction of the weighted task Jacobian.
    """

    q: np.ndarray
    qdot: np.ndarray
    q_next: np.ndarray
    desired: np.ndarray
    achieved: np.ndarray
    tracking_error: np.ndarray
    tracking_error_norm: float
    pose_error: np.ndarray | None
    error_norm: float | None
    damping: float
    sigma_min: float
    singular_values: np.ndarray
    gains: np.ndarray
    pinv_gains: np.ndarray
    nullspace: NullSpaceTerm | None
    velocity_exceeded: tuple[str, ...]
    velocity_scale: float


class IkRun(NamedTuple):
    """The first step at a configuration and, for a pose target, the loop's convergence trace.

    ``trace`` holds the error norm at q_0, q_1, ... (the last at ``q_final``);
    ``outside_limits`` names the joints ``q_final`` puts outside their position limits (the
    velocity-level step does not enforce them).
    """

    label: str
    q: np.ndarray
    step: IkStep
    target_translation: np.ndarray | None
    target_rotation: np.ndarray | None
    trace: tuple[float, ...]
    iterations: int
    converged: bool | None
    q_final: np.ndarray
    outside_limits: tuple[str, ...]


def rotation_from(rpy: Any = None, quaternion: Any = None) -> np.ndarray | None:
    """Rotation matrix from roll-pitch-yaw (rad, URDF order) or a quaternion (x, y, z, w)."""
    if rpy is not None and quaternion is not None:
        raise UsageError("give --target-rpy or --target-quat, not both")
    if rpy is not None:
        if len(rpy) != 3:
            raise UsageError("--target-rpy expects 3 angles r,p,y (rad)")
        return np.asarray(pin.rpy.rpyToMatrix(*[float(v) for v in rpy]), dtype=float)
    if quaternion is not None:
        quat = np.asarray(quaternion, dtype=float)
        if quat.shape != (4,) or np.linalg.norm(quat) == 0:
            raise UsageError("--target-quat expects 4 numbers x,y,z,w, not all zero")
        x, y, z, w = quat / np.linalg.norm(quat)
        return np.asarray(pin.Quaternion(w, x, y, z).toRotationMatrix(), dtype=float)
    return None


def _to_reference(reference: Reference, placement: Any) -> np.ndarray:
    """6x6 adjoint mapping a LOCAL twist of the frame to ``reference``."""
    if reference is Reference.LOCAL:
        return np.eye(6)
    if reference is Reference.LOCAL_WORLD_ALIGNED:
        return np.asarray(pin.SE3(placement.rotation, np.zeros(3)).action)
    return np.asarray(placement.action)


def desired_placement(robot: Robot, frame: FrameRef, q: np.ndarray, target: PoseTarget) -> Any:
    """The target ``pin.SE3``, with missing parts taken from the frame's placement at ``q``."""
    current = robot.frame_placement(q, frame)
    rotation = current.rotation if target.rotation is None else target.rotation
    translation = current.translation if target.translation is None else target.translation
    return pin.SE3(np.asarray(rotation, dtype=float), np.asarray(translation, dtype=float))


def pose_error(
    robot: Robot, frame: FrameRef, reference: Reference, q: np.ndarray, desired: Any
) -> np.ndarray:
    """``log6(oMf^-1 oMdes)`` (LOCAL) mapped to ``reference``: [v; w] in m and rad."""
    placement = robot.frame_placement(q, frame)
    local = np.asarray(pin.log6(placement.actInv(desired)).vector, dtype=float)
    return _to_reference(reference, placement) @ local


def _secondary(robot: Robot, q: np.ndarray, settings: IkSettings) -> np.ndarray | None:
    if settings.nullspace is None:
        return None
    if settings.nullspace != "mid-range":
        raise UsageError(f"--nullspace: unknown task '{settings.nullspace}' (mid-range)")
    return settings.nullspace_gain * robot.difference(q, mid_range(robot))


def ik_step(
    robot: Robot,
    frame: FrameRef,
    reference: Reference,
    q: np.ndarray,
    settings: IkSettings,
    *,
    twist: np.ndarray | None = None,
    desired: Any = None,
    generic: int | None = None,
) -> IkStep:
    """One DLS step toward a twist (in ``reference``) or a desired ``pin.SE3`` placement.

    ``generic`` is the task's generic rank, used to pick sigma_min for adaptive damping
    (estimated when None).
    """
    task = settings.task
    error = None
    if desired is not None:
        error = pose_error(robot, frame, reference, q, desired)
        xi = settings.gain * error
    elif twist is not None:
        xi = np.asarray(twist, dtype=float)
    else:
        raise UsageError("ik-step needs a target: --twist, or --target-xyz/--target-rpy/--quat")
    jacobian = robot.frame_jacobian(q, frame, reference)
    weighted = task_matrix(jacobian, task)
    s = analyze(weighted, settings.rank_tol, settings.abs_tol).singular_values
    if generic is None:
        generic = generic_rank(
            robot, frame, reference, task, rank_tol=settings.rank_tol, abs_tol=settings.abs_tol
        )
    sigma_min = float(s[generic - 1]) if generic > 0 else 0.0
    damping = settings.damping
    if settings.adaptive:
        damping = adaptive_damping(
            sigma_min, settings.damping, settings.epsilon, settings.lambda_max
        )
    solution = damped_solve(
        weighted, task_vector(xi, task), damping, settings.rank_tol, settings.abs_tol
    )
    qdot = solution.qdot
    secondary = _secondary(robot, q, settings)
    nullspace = None
    if secondary is not None:
        nullspace = null_space_term(
            weighted, secondary, solution.inverse, settings.rank_tol, settings.abs_tol
        )
        qdot = qdot + nullspace.projected
    columns = joint_columns(robot)
    limits = columns.velocity_limits
    exceeded = tuple(
        columns.labels[i]
        for i in range(robot.nv)
        if np.isfinite(limits[i]) and abs(qdot[i]) > limits[i]
    )
    scale = velocity_limit_scale(qdot, limits) if settings.respect_velocity_limits else 1.0
    qdot = qdot * scale
    selected = list(task.rows)
    achieved = (jacobian @ qdot)[selected]
    tracking = xi[selected] - achieved
    return IkStep(
        q=q,
        qdot=qdot,
        q_next=robot.integrate(q, qdot * settings.dt),
        desired=xi[selected],
        achieved=achieved,
        tracking_error=tracking,
        tracking_error_norm=float(np.linalg.norm(tracking)),
        pose_error=error,
        error_norm=float(np.linalg.norm(task_vector(error, task))) if error is not None else None,
        damping=float(damping),
        sigma_min=sigma_min,
        singular_values=s,
        gains=solution.gains,
        pinv_gains=solution.pinv_gains,
        nullspace=nullspace,
        velocity_exceeded=exceeded,
        velocity_scale=scale,
    )


def ik_run(
    robot: Robot,
    frame: FrameRef,
    reference: Reference,
    q: np.ndarray,
    settings: IkSettings,
    *,
    twist: np.ndarray | None = None,
    target: PoseTarget | None = None,
    iterations: int = 1,
    tol: float = 1e-4,
    label: str = "q",
    generic: int | None = None,
) -> IkRun:
    """Up to ``iterations`` steps toward ``target`` (stopping below ``tol``), or one twist step.

    The error norm is the weighted task norm of the pose error in ``reference`` (m and rad).
    """
    if not 1 <= iterations <= MAX_ITERATIONS:
        raise UsageError(f"--iterations must be between 1 and {MAX_ITERATIONS}, got {iterations}")
    if twist is not None and iterations > 1:
        raise UsageError("--iterations needs a pose target (a twist is a single step)")
    if generic is None:
        generic = generic_rank(
            robot,
            frame,
            reference,
            settings.task,
            rank_tol=settings.rank_tol,
            abs_tol=settings.abs_tol,
        )
    desired = desired_placement(robot, frame, q, target) if target is not None else None
    first = ik_step(
        robot, frame, reference, q, settings, twist=twist, desired=desired, generic=generic
    )
    if desired is None:
        outside = tuple(limit_violations(robot, first.q_next))
        return IkRun(label, q, first, None, None, (), 1, None, first.q_next, outside)
    trace = [float(first.error_norm or 0.0)]
    current, step, taken = q, first, 0
    while taken < iterations and trace[-1] >= tol:
        if taken > 0:
            step = ik_step(
                robot, frame, reference, current, settings, desired=desired, generic=generic
            )
        current = step.q_next
        taken += 1
        final = pose_error(robot, frame, reference, current, desired)
        trace.append(float(np.linalg.norm(task_vector(final, settings.task))))
    return IkRun(
        label=label,
        q=q,
        step=first,
        target_translation=np.asarray(desired.translation, dtype=float),
        target_rotation=np.asarray(desired.rotation, dtype=float),
        trace=tuple(trace),
        iterations=taken,
        converged=trace[-1] < tol,
        q_final=current,
        outside_limits=tuple(limit_violations(robot, current)),
    )
