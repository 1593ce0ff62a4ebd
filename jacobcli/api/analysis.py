"""The analyses of one frame: finite-difference check, SVD, an IK step, joint torques.

Each function takes the :class:`~jacobcli.api.robot.Robot` first and is also its method
(``jacobcli.svd(robot, "tool0")`` is ``robot.svd("tool0")``). They return the records the CLI
prints (``jacob fd-check``, ``svd``, ``ik-step``, ``torque`` call them), never print, and raise
the :class:`~jacobcli.errors.JacobError` tree.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from jacobcli.api.inputs import ConfigurationLike, ConfigurationsLike, ReferenceLike
from jacobcli.api.inputs import configurations_of as _configurations_of
from jacobcli.api.inputs import reference_of as _reference_of
from jacobcli.errors import UsageError
from jacobcli.kinematics.reference import Reference
from jacobcli.numerics.finite_difference import DEFAULT_ATOL, DEFAULT_EPS, DEFAULT_RTOL

if TYPE_CHECKING:
    from jacobcli.api.robot import FrameLike, Robot
    from jacobcli.commands.fd_check import FdChecker, FdCheckResult
    from jacobcli.commands.ik_step import IkRun, IkSettings, PoseTarget
    from jacobcli.commands.svd import SvdReport
    from jacobcli.commands.torque import TorqueReport
    from jacobcli.kinematics.configuration import Configuration
    from jacobcli.numerics.tasks import TaskSpec

LWA = Reference.LOCAL_WORLD_ALIGNED
FD_CHECK_SAMPLES = 24
"""Random configurations ``fd_check`` draws when no configuration is given (as the CLI)."""


def fd_checker(
    robot: Robot,
    frame: FrameLike,
    *,
    reference: ReferenceLike = LWA,
    eps: float = DEFAULT_EPS,
    atol: float = DEFAULT_ATOL,
    rtol: float = DEFAULT_RTOL,
    seed: int = 0,
    cross_parser: bool = False,
    extra_checks: bool = True,
) -> FdChecker:
    """The :class:`~jacobcli.commands.fd_check.FdChecker` of :func:`fd_check`, to feed one
    configuration at a time (``checker.check(configuration)``, then ``checker.result()``).

    Raises:
        UsageError: ``eps`` outside (0, 1), or a negative tolerance.
    """
    from jacobcli.commands.fd_check import FdChecker

    if not 0.0 < eps < 1.0:
        raise UsageError(f"eps (--eps) must be in (0, 1), got {eps}")
    if atol < 0 or rtol < 0 or math.isnan(atol) or math.isnan(rtol):
        raise UsageError("atol and rtol (--atol, --rtol) must be non-negative")
    return FdChecker(
        robot.kinematics,
        robot.frame(frame),
        _reference_of(reference),
        eps=eps,
        atol=atol,
        rtol=rtol,
        seed=seed,
        cross_parser=cross_parser,
        extra_checks=extra_checks,
    )


def fd_check(
    robot: Robot,
    frame: FrameLike,
    q: ConfigurationsLike | ConfigurationLike = None,
    *,
    samples: int | None = None,
    seed: int = 0,
    reference: ReferenceLike = LWA,
    eps: float = DEFAULT_EPS,
    atol: float = DEFAULT_ATOL,
    rtol: float = DEFAULT_RTOL,
    cross_parser: bool = False,
    extra_checks: bool = True,
    eps_sweep: bool = False,
) -> FdCheckResult:
    """Compare the frame Jacobian with manifold central differences (``jacob fd-check``).

    A configuration passes when ``max |J - J_fd| <= atol + rtol * max |J|``; the identity
    checks (J q̇, reference frames, dJ/dt, null space) run too unless ``extra_checks`` is off.

    Args:
        robot: the robot.
        frame: frame name.
        q: configurations to check (see :mod:`jacobcli.api.inputs`); None: random samples only.
        samples: random configurations added (default 24 when ``q`` is None, else 0).
        seed: seed of the samples and of the identity checks' joint velocities.
        reference: expression frame of the Jacobian.
        eps: central-difference step (rad or m).
        atol: absolute tolerance (Jacobian units).
        rtol: relative tolerance, times ``max |J|``.
        cross_parser: also compare with yourdfpy's forward kinematics (slower).
        extra_checks: run the identity checks.
        eps_sweep: also sweep the step from 1e-1 to 1e-10.

    Returns:
        The :class:`~jacobcli.commands.fd_check.FdCheckResult`; ``result.passed`` is the verdict.
    """
    count = (FD_CHECK_SAMPLES if q is None else 0) if samples is None else samples
    resolved = _configurations_of(
        robot.kinematics, q if q is not None else [], samples=count, seed=seed
    )
    checker = fd_checker(
        robot,
        frame,
        reference=reference,
        eps=eps,
        atol=atol,
        rtol=rtol,
        seed=seed,
        cross_parser=cross_parser,
        extra_checks=extra_checks,
    )
    records = [checker.check(c) for c in resolved.configurations]
    return checker.result(records, sweep_over=resolved.configurations if eps_sweep else ())


def svd(
    robot: Robot,
    frame: FrameLike,
    q: ConfigurationsLike | ConfigurationLike = None,
    *,
    task: str | TaskSpec = "all",
    weights: Sequence[float] | None = None,
    length_scale: float | None = None,
    samples: int = 0,
    seed: int = 0,
    reference: ReferenceLike = LWA,
    rank_tol: float = 1e-6,
    abs_tol: float = 1e-10,
    generic_samples: int = 32,
    near_singular: float = 1e-2,
) -> SvdReport:
    """Singular values, rank against the generic rank, conditioning and directions (``jacob svd``).

    Args:
        robot: the robot.
        frame: frame name.
        q: configurations (None: neutral, unless ``samples``).
        task: rows: ``"all"``, ``"linear"``, ``"angular"``, a list such as ``"vx,vy,wz"``, or a
            :class:`~jacobcli.numerics.tasks.TaskSpec`.
        weights: one positive weight per task row.
        length_scale: metres; angular rows are multiplied by it.
        samples: random configurations added.
        seed: seed of the samples and of the generic-rank estimate.
        reference: expression frame of the Jacobian.
        rank_tol: a singular value counts if above ``rank_tol * sigma_max`` ...
        abs_tol: ... and above this floor.
        generic_samples: random configurations estimating the generic rank.
        near_singular: statistics count configurations whose sigma_min is below this.

    Returns:
        The :class:`~jacobcli.commands.svd.SvdReport`, one evaluation per configuration.
    """
    from jacobcli.commands.svd import svd_report
    from jacobcli.numerics.tasks import make_task

    if generic_samples < 1:
        raise UsageError("generic_samples (--generic-samples) must be at least 1")
    spec = task if not isinstance(task, str) else make_task(task, weights, length_scale)
    resolved = _configurations_of(robot.kinematics, q, samples=samples, seed=seed)
    return svd_report(
        robot.kinematics,
        robot.frame(frame),
        _reference_of(reference),
        resolved.configurations,
        spec,
        rank_tol=rank_tol,
        abs_tol=abs_tol,
        near_singular=near_singular,
        generic_samples=generic_samples,
        seed=seed,
    )


class IkPlan(NamedTuple):
    """What :func:`ik_step` solves: the settings, one target (a twist or a pose), the loop."""

    settings: IkSettings
    twist: np.ndarray | None
    target: PoseTarget | None
    iterations: int
    tol: float


def ik_plan(
    *,
    twist: Sequence[float] | np.ndarray | None = None,
    target_xyz: Sequence[float] | np.ndarray | None = None,
    target_rpy: Sequence[float] | np.ndarray | None = None,
    target_quat: Sequence[float] | np.ndarray | None = None,
    gain: float = 1.0,
    task: str | None = None,
    task_weights: Sequence[float] | None = None,
    length_scale: float | None = None,
    damping: float = 1e-3,
    adaptive_damping: bool = False,
    damping_epsilon: float = 0.05,
    damping_max: float = 0.1,
    nullspace: str | None = None,
    nullspace_gain: float = 1.0,
    dt: float = 0.01,
    respect_velocity_limits: bool = False,
    iterations: int = 1,
    tol: float = 1e-4,
    rank_tol: float = 1e-6,
) -> IkPlan:
    """Check the options of :func:`ik_step` and assemble them (arguments as there).

    Raises:
        UsageError: no target or two, a target of the wrong size, ``dt``/``tol`` not positive,
            negative damping.
    """
    from jacobcli.commands.ik_step import IkSettings, PoseTarget, rotation_from
    from jacobcli.numerics.tasks import make_task

    pose_given = target_xyz is not None or target_rpy is not None or target_quat is not None
    if (twist is None) == (not pose_given):
        raise UsageError(
            "give exactly one target: --twist, or --target-xyz/--target-rpy/--target-quat"
        )
    if not (dt > 0 and damping >= 0 and tol > 0):
        raise UsageError("--dt and --tol must be positive and --damping non-negative")
    if task is None:  # a target position alone asks for no orientation: do not hold the current
        position_only = target_xyz is not None and target_rpy is None and target_quat is None
        task = "linear" if position_only else "all"
    spec = make_task(task, list(task_weights) if task_weights else None, length_scale)
    twist_values = target = None
    if twist is not None:
        twist_values = np.asarray(twist, dtype=float).reshape(-1)
        if twist_values.shape != (6,):
            raise UsageError("--twist expects 6 numbers: vx vy vz wx wy wz")
    else:
        if target_xyz is not None and len(target_xyz) != 3:
            raise UsageError("--target-xyz expects 3 numbers x,y,z")
        target = PoseTarget(
            translation=np.asarray(target_xyz, dtype=float) if target_xyz is not None else None,
            rotation=rotation_from(target_rpy, target_quat),
        )
    settings = IkSettings(
        task=spec,
        damping=damping,
        adaptive=adaptive_damping,
        epsilon=damping_epsilon,
        lambda_max=damping_max,
        gain=gain,
        dt=dt,
        nullspace=nullspace,
        nullspace_gain=nullspace_gain,
        respect_velocity_limits=respect_velocity_limits,
        rank_tol=rank_tol,
    )
    return IkPlan(settings, twist_values, target, iterations, tol)


def ik_runs(
    robot: Robot,
    frame: FrameLike,
    configurations: Sequence[Configuration],
    plan: IkPlan,
    *,
    reference: ReferenceLike = LWA,
    seed: int = 0,
) -> tuple[int, tuple[IkRun, ...]]:
    """:func:`ik_step` from each configuration, with one generic rank: ``(generic rank, runs)``."""
    from jacobcli.commands.ik_step import ik_run
    from jacobcli.commands.svd import generic_rank

    found, ref = robot.frame(frame), _reference_of(reference)
    settings = plan.settings
    generic = generic_rank(
        robot.kinematics, found, ref, settings.task, seed=seed, rank_tol=settings.rank_tol
    )
    runs = tuple(
        ik_run(
            robot.kinematics,
            found,
            ref,
            c.q,
            settings,
            twist=plan.twist,
            target=plan.target,
            iterations=plan.iterations,
            tol=plan.tol,
            label=c.label,
            generic=generic,
        )
        for c in configurations
    )
    return generic, runs


def ik_step(
    robot: Robot,
    frame: FrameLike,
    q: ConfigurationLike = None,
    *,
    reference: ReferenceLike = LWA,
    seed: int = 0,
    **options: Any,
) -> IkRun:
    """One damped least-squares velocity IK step (or a resolved-rate loop) from ``q``.

    Give exactly one target: ``twist`` (6 numbers, m/s and rad/s, in ``reference``) or a pose,
    ``target_xyz`` (m, world) and/or ``target_rpy`` (rad) / ``target_quat`` (x, y, z, w).

    Args:
        robot: the robot.
        frame: frame name.
        q: the configuration (None: neutral).
        reference: expression frame of the twist, error and Jacobian.
        seed: seed of the generic-rank estimate (adaptive damping's sigma_min).
        **options: the target and the solver, as ``jacob ik-step``'s options: ``twist``,
            ``target_xyz``, ``target_rpy``, ``target_quat``, ``gain`` (1/s), ``task`` (default
            ``linear`` for a position alone, else ``all``), ``task_weights``, ``length_scale``,
            ``damping``, ``adaptive_damping``, ``damping_epsilon``, ``damping_max``,
            ``nullspace`` (``"mid-range"``), ``nullspace_gain``, ``dt`` (s),
            ``respect_velocity_limits``, ``iterations``, ``tol``, ``rank_tol``
            (see :func:`ik_plan`).

    Returns:
        The :class:`~jacobcli.commands.ik_step.IkRun`: ``run.step.qdot``, ``run.step.q_next``,
        the tracking error, the gains and, for a pose target, the convergence trace.
    """
    plan = ik_plan(**options)
    resolved = _configurations_of(robot.kinematics, q)
    _, runs = ik_runs(robot, frame, resolved.configurations, plan, reference=reference, seed=seed)
    return runs[0]


def torque(
    robot: Robot,
    frame: FrameLike,
    wrench: Sequence[float] = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    q: ConfigurationsLike | ConfigurationLike = None,
    *,
    gravity: bool = False,
    samples: int = 0,
    seed: int = 0,
    reference: ReferenceLike = LWA,
    payload: float | None = None,
    payload_com: Sequence[float] = (0.0, 0.0, 0.0),
) -> TorqueReport:
    """Joint torques ``tau = J^T w`` (plus ``g(q)`` with ``gravity``) against the effort limits.

    Args:
        robot: the robot.
        frame: frame name.
        wrench: ``[fx, fy, fz, tx, ty, tz]`` (N, N m) the robot exerts on the environment at
            the frame, in ``reference``.
        q: configurations (None: neutral, unless ``samples``).
        gravity: add the torques holding the pose against gravity.
        samples: random configurations added.
        seed: their seed.
        reference: expression frame of the wrench.
        payload: a mass (kg) held at the frame; its weight is added as a wrench.
        payload_com: the payload's centre of mass in the frame (m).

    Returns:
        The :class:`~jacobcli.commands.torque.TorqueReport`: per configuration the torques and
        effort ratios; ``report.any_over_limit``.
    """
    from jacobcli.commands.torque import Payload, torque_report

    values = np.asarray(wrench, dtype=float).reshape(-1)
    if values.shape != (6,) or not np.all(np.isfinite(values)):
        raise UsageError("--wrench expects 6 finite numbers: fx,fy,fz,tx,ty,tz")
    resolved = _configurations_of(robot.kinematics, q, samples=samples, seed=seed)
    held = None
    if payload is not None:
        com = np.asarray(payload_com, dtype=float).reshape(-1)
        if not (payload >= 0 and np.isfinite(payload)) or com.shape != (3,):
            raise UsageError("a payload is a finite mass >= 0 kg with a centre x,y,z")
        held = Payload(float(payload), com)
    return torque_report(
        robot.kinematics,
        robot.frame(frame),
        _reference_of(reference),
        resolved.configurations,
        values,
        gravity=gravity,
        payload=held,
    )
