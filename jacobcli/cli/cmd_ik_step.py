"""``jacob ik-step``: one damped least-squares velocity IK step (or a resolved-rate loop)."""

from __future__ import annotations

from functools import partial
from typing import Annotated, Literal

import typer

from jacobcli import bounds
from jacobcli.cli import runtime
from jacobcli.cli.options import (
    CommonArgs,
    LengthScale,
    RankTol,
    Task,
    bounded,
    shared_options,
)

TARGET = "Target"
SOLVER = "Solver"
target_option = partial(typer.Option, rich_help_panel=TARGET)
solver_option = partial(typer.Option, rich_help_panel=SOLVER)
SOLVER_PANEL = {"rich_help_panel": SOLVER}


@shared_options()
def ik_step_command(
    common: CommonArgs,
    twist: Annotated[
        str | None,
        target_option(
            "--twist",
            metavar="'VX VY VZ WX WY WZ'",
            help="Desired twist 'vx vy vz wx wy wz' (m/s, rad/s) in --reference.",
        ),
    ] = None,
    target_xyz: Annotated[
        str | None,
        target_option("--target-xyz", metavar="X,Y,Z", help="Target position x,y,z (m, world)."),
    ] = None,
    target_rpy: Annotated[
        str | None,
        target_option(
            "--target-rpy", metavar="R,P,Y", help="Target orientation r,p,y (rad, world)."
        ),
    ] = None,
    target_quat: Annotated[
        str | None,
        target_option(
            "--target-quat", metavar="X,Y,Z,W", help="Target orientation quaternion x,y,z,w."
        ),
    ] = None,
    gain: Annotated[
        float, bounded(bounds.NON_NEGATIVE, "--gain", help="Pose error gain (1/s).", **SOLVER_PANEL)
    ] = 1.0,
    task: Task = None,
    task_weights: Annotated[
        str | None,
        solver_option("--task-weights", metavar="W1,W2,...", help="One weight per task row."),
    ] = None,
    length_scale: LengthScale = None,
    damping: Annotated[
        float, bounded(bounds.NON_NEGATIVE, "--damping", help="DLS damping lambda.", **SOLVER_PANEL)
    ] = 1e-3,
    adaptive_damping: Annotated[
        bool,
        solver_option(
            "--adaptive-damping",
            help="Raise lambda when sigma_min < epsilon: lambda^2 = damping^2 + "
            "(1 - (sigma_min/epsilon)^2) lambda_max^2.",
        ),
    ] = False,
    damping_epsilon: Annotated[
        float,
        bounded(
            bounds.POSITIVE,
            "--damping-epsilon",
            help="Adaptive damping threshold epsilon.",
            **SOLVER_PANEL,
        ),
    ] = 0.05,
    damping_max: Annotated[
        float,
        bounded(
            bounds.NON_NEGATIVE,
            "--damping-max",
            help="Adaptive damping lambda_max.",
            **SOLVER_PANEL,
        ),
    ] = 0.1,
    nullspace: Annotated[
        Literal["mid-range"] | None,
        solver_option("--nullspace", help="Secondary task in the null space."),
    ] = None,
    nullspace_gain: Annotated[
        float,
        bounded(
            bounds.NON_NEGATIVE,
            "--nullspace-gain",
            help="Secondary task gain (1/s).",
            **SOLVER_PANEL,
        ),
    ] = 1.0,
    dt: Annotated[
        float,
        bounded(
            bounds.POSITIVE,
            "--dt",
            help="Step duration (s): q_next = integrate(q, qdot dt).",
            **SOLVER_PANEL,
        ),
    ] = 0.01,
    respect_velocity_limits: Annotated[
        bool,
        solver_option(
            "--respect-velocity-limits",
            help="Scale qdot uniformly to stay within the URDF velocity limits.",
        ),
    ] = False,
    iterations: Annotated[
        int,
        bounded(
            bounds.ITERATIONS,
            "--iterations",
            help="Resolved-rate loop: at most K steps.",
            **SOLVER_PANEL,
        ),
    ] = 1,
    tol: Annotated[
        float,
        bounded(
            bounds.POSITIVE,
            "--tol",
            help="Stop when the task pose error norm is below this.",
            **SOLVER_PANEL,
        ),
    ] = 1e-4,
    rank_tol: RankTol = 1e-6,
) -> int:
    """One velocity IK step toward a twist or pose: qdot, q_next, tracking, gains, limits."""
    import numpy as np

    from jacobcli.errors import UsageError
    from jacobcli.numerics.tasks import make_task, parse_numbers

    pose_given = target_xyz is not None or target_rpy is not None or target_quat is not None
    if (twist is None) == (not pose_given):
        raise UsageError(
            "give exactly one target: --twist, or --target-xyz/--target-rpy/--target-quat"
        )
    if task is None:
        # A target position alone asks for no orientation: do not hold the current one.
        position_only = target_xyz is not None and target_rpy is None and target_quat is None
        task = "linear" if position_only else "all"
    spec = make_task(  # checked before loading; ik_plan builds the same
        task, parse_numbers(task_weights, "--task-weights") if task_weights else None, length_scale
    )
    twist_values = xyz = rpy = quat = None
    if twist is not None:
        twist_values = np.asarray(parse_numbers(twist, "--twist"))
        if twist_values.shape != (6,):
            raise UsageError("--twist expects 6 numbers: vx vy vz wx wy wz")
    else:
        xyz = parse_numbers(target_xyz, "--target-xyz") if target_xyz else None
        if xyz is not None and len(xyz) != 3:
            raise UsageError("--target-xyz expects 3 numbers x,y,z")
        rpy = parse_numbers(target_rpy, "--target-rpy") if target_rpy else None
        quat = parse_numbers(target_quat, "--target-quat") if target_quat else None
    robot, frame, reference, resolved, warnings = runtime.frame_inputs(common)
    # Pinocchio (and the IK modules) only for a file that loaded
    from jacobcli.api.analysis import ik_plan, ik_runs
    from jacobcli.api.robot import Robot
    from jacobcli.commands.joint_columns import joint_columns
    from jacobcli.output.render_ik_step import ik_json, render_ik

    plan = ik_plan(
        twist=twist_values,
        target_xyz=xyz,
        target_rpy=rpy,
        target_quat=quat,
        gain=gain,
        task=task,
        task_weights=parse_numbers(task_weights, "--task-weights") if task_weights else None,
        length_scale=length_scale,
        damping=damping,
        adaptive_damping=adaptive_damping,
        damping_epsilon=damping_epsilon,
        damping_max=damping_max,
        nullspace=nullspace,
        nullspace_gain=nullspace_gain,
        dt=dt,
        respect_velocity_limits=respect_velocity_limits,
        iterations=iterations,
        tol=tol,
        rank_tol=rank_tol,
    )
    generic, runs = ik_runs(
        Robot(robot), frame, resolved.configurations, plan, reference=reference, seed=common.seed
    )
    for run in runs:
        if run.step.velocity_exceeded and not respect_velocity_limits:
            warnings.append(
                f"{run.label}: qdot exceeds the velocity limit of "
                + ", ".join(run.step.velocity_exceeded)
                + " (--respect-velocity-limits scales the step)"
            )
        if run.outside_limits:
            warnings.append(
                f"{run.label}: q_next is outside the limits: " + "; ".join(run.outside_limits)
            )
        if run.converged is False and iterations > 1:
            warnings.append(f"{run.label}: did not converge in {run.iterations} iterations")
    runtime.warn(common, warnings, file=robot.description.display_name)
    columns = joint_columns(robot)
    if common.json:
        json_settings = {
            "task": list(spec.labels),
            "task_weights": list(spec.weights),
            "gain": gain,
            "damping": damping,
            "adaptive_damping": adaptive_damping,
            "damping_epsilon": damping_epsilon,
            "damping_max": damping_max,
            "nullspace": nullspace,
            "nullspace_gain": nullspace_gain,
            "dt": dt,
            "respect_velocity_limits": respect_velocity_limits,
            "iterations": iterations,
            "tol": tol,
            "rank_tol": rank_tol,
            "generic_rank": generic,
            "seed": common.seed,
        }
        result = ik_json(runs, spec, columns, reference)
        runtime.emit_frame_json(
            "ik-step", common, robot, frame, resolved, result, warnings, json_settings
        )
    else:
        render_ik(runtime.stdout_console(common), runs, spec, columns, reference, frame)
    return 0
