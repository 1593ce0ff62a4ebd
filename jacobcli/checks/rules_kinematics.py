"""Kinematics rules at the checked frames (J201-J206), on the ``jacob fd-check`` library.

One :func:`jacobcli.commands.fd_check.fd_check` run per file, frame and options (with the
yourdfpy cross-check and the identity checks) serves every rule here through
``context.cache``, so ``jacob check`` and ``jacob fd-check`` can never disagree. The
configurations are the neutral one and ``samples`` seeded random ones inside the limits. When
several frames are checked, their finite differences come from one
:class:`jacobcli.kinematics.fd_frames.FramesFiniteDifference` (each column perturbed once for
all of them), equal to fd-check's per-frame kernel to rounding (1e-9 in the tests); the
comparison, tolerances and verdicts are fd-check's own.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any, NamedTuple

import numpy as np

from jacobcli.checks.model import CheckContext, Finding, Rule, Severity
from jacobcli.checks.rules_common import (
    as_list,
    column_finding,
    file_location,
    frame_location,
    model_rule,
    registered,
    sample_configurations,
)
from jacobcli.commands.fd_check import (
    DEFAULT_ATOL,
    DEFAULT_RTOL,
    FdCheckResult,
    FiniteDifferenceKernel,
    fd_check,
    pinocchio_jacobian,
)
from jacobcli.kinematics.configuration import Configuration
from jacobcli.kinematics.fd_frames import CACHED_CONFIGURATIONS, FramesFiniteDifference
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.numerics.finite_difference import DEFAULT_EPS, ScalarWorst, WorstCase

FD_OPTIONS: Mapping[str, Any] = {
    "samples": 8,
    "seed": 0,
    "eps": DEFAULT_EPS,
    "atol": DEFAULT_ATOL,
    "rtol": DEFAULT_RTOL,
    "reference": Reference.LOCAL_WORLD_ALIGNED.value,
}


class FrameKinematics(NamedTuple):
    """One fd-check run for a frame, plus the largest |analytic column| over the samples."""

    result: FdCheckResult
    configurations: tuple[Configuration, ...]
    column_magnitude: np.ndarray
    samples: int


def frame_kinematics(
    context: CheckContext, frame: FrameRef, options: Mapping[str, Any]
) -> FrameKinematics:
    """The shared fd-check run for ``frame`` under ``options`` (cached per file)."""
    values = tuple(options[key] for key in FD_OPTIONS)
    key = f"fd:{frame.frame_id}:{values}"
    if key not in context.cache:
        context.cache[key] = _run_fd_check(context, frame, options)
    cached: FrameKinematics = context.cache[key]
    return cached


def _run_fd_check(
    context: CheckContext, frame: FrameRef, options: Mapping[str, Any]
) -> FrameKinematics:
    robot = context.robot
    assert robot is not None
    samples, seed = int(options["samples"]), int(options["seed"])
    reference = Reference.parse(str(options["reference"]))
    configurations = tuple(
        Configuration(label, q) for label, q in sample_configurations(robot, samples, seed)
    )
    magnitude = np.zeros(robot.nv)
    jacobian_of = pinocchio_jacobian(robot, frame, reference)

    def analytic(q: np.ndarray) -> np.ndarray:  # records the largest |J| per column (J204)
        jacobian = jacobian_of(q)
        np.maximum(magnitude, np.abs(jacobian).max(axis=0, initial=0.0), out=magnitude)
        return jacobian

    result = fd_check(
        robot,
        frame,
        reference,
        configurations,
        eps=float(options["eps"]),
        atol=float(options["atol"]),
        rtol=float(options["rtol"]),
        seed=seed,
        cross_parser=True,
        extra_checks=True,
        analytic=analytic,
        kernel=_shared_kernel(context, frame, len(configurations)),
    )
    return FrameKinematics(result, configurations, magnitude, samples)


def _shared_kernel(
    context: CheckContext, frame: FrameRef, configurations: int
) -> FiniteDifferenceKernel | None:
    """The finite differences of all the checked frames at once, seen from ``frame``.

    One perturbation per column serves every checked frame (Tiago dual: every frame in under
    3 ms a configuration, where one kernel per frame builds a reduced model each). None (the
    frame's own kernel) for a single frame or more configurations than the blocks kept.
    """
    frames = list(context.frames)
    if len(frames) < 2 or frame not in frames or configurations > CACHED_CONFIGURATIONS:
        return None
    assert context.robot is not None
    if "fd-frames" not in context.cache:
        context.cache["fd-frames"] = FramesFiniteDifference(context.robot, frames)
    shared: FramesFiniteDifference = context.cache["fd-frames"]
    return shared.kernel(frames.index(frame))


def _common_data(run: FrameKinematics) -> dict[str, Any]:
    result = run.result
    return {
        "frame": result.frame.name,
        "reference": result.reference.value,
        "eps": result.eps,
        "atol": result.atol,
        "rtol": result.rtol,
        "seed": result.seed,
        "samples": run.samples,
    }


def _q_of(run: FrameKinematics, label: str | None) -> list[float] | None:
    for configuration in run.configurations:
        if configuration.label == label:
            return as_list(configuration.q)
    return None


def _column_findings(
    found: Rule,
    context: CheckContext,
    run: FrameKinematics,
    worst: WorstCase,
    allowed: float,
    against: str,
) -> Iterator[Finding]:
    """One finding per column whose worst error exceeds ``allowed`` (the worst column first)."""
    robot = context.robot
    assert robot is not None
    labels = run.result.column_labels
    columns = [c for c in np.argsort(-worst.column_max) if worst.column_max[c] > allowed]
    if worst.worst_column is not None and worst.worst_column not in columns:
        columns.insert(0, worst.worst_column)
    q = _q_of(run, worst.worst_label)
    for column in columns:
        label = labels[int(column)]
        error = float(worst.column_max[column])
        message = (
            f"joint '{label}': column of frame '{run.result.frame.name}' differs from {against} "
            f"by {error:.3g} (allowed {allowed:.3g}: atol {run.result.atol:g} + rtol "
            f"{run.result.rtol:g} x max|J|); {worst.failures} of {worst.configurations} "
            f"configurations fail, worst at {worst.worst_label}"
        )
        lost = _step_lost_in_rounding(robot, label, q, run.result.eps)
        if lost is not None:
            message += f"; {lost}"
        yield column_finding(
            found,
            context,
            label,
            message,
            error=error,
            allowed=allowed,
            max_linear=worst.max_linear,
            max_angular=worst.max_angular,
            failures=worst.failures,
            worst_configuration=worst.worst_label,
            q=q,
            step_lost_in_rounding=lost is not None,
            **_common_data(run),
        )


def _step_lost_in_rounding(
    robot: Robot, label: str, q: list[float] | None, eps: float
) -> str | None:
    """Why a finite difference of joint ``label`` is meaningless at ``q``, if it is.

    A joint value so large that ``q ± eps`` rounds (float spacing above eps / 1000) comes from
    absurd limits (e.g. a revolute joint limited to ±1e16 rad): the file's problem, not the
    Jacobian's.
    """
    if q is None:
        return None
    joint = next((j for j in robot.joints if j.name == label and j.nq == 1), None)
    if joint is None:
        return None
    value = q[joint.idx_q]
    if np.spacing(abs(value)) <= eps * 1e-3:
        return None
    return (
        f"at {value:.3g} {'rad' if joint.is_angular else 'm'} a step of {eps:g} is lost in "
        f"rounding: its limits [{joint.lower[0]:g}, {joint.upper[0]:g}] are absurd (continuous?)"
    )


def _failing_allowed(run: FrameKinematics) -> float:
    """The smallest threshold among the failing configurations (the binding one)."""
    allowed = run.result.failing_allowed
    return run.result.atol if allowed is None else allowed


@model_rule("J201", "jacobian-fd-mismatch", FD_OPTIONS)
def jacobian_fd_mismatch(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """The analytic frame Jacobian disagrees with finite differences of the frame placement.

    What: at the neutral configuration and ``samples`` seeded random ones (``seed``), every
    column of Pinocchio's frame Jacobian (in ``reference``, default local-world-aligned) is
    compared, position and orientation rows, with manifold central differences of the frame
    placement (``q ± eps e_i`` through ``pin.integrate``, orientation through ``log3``); a
    configuration fails when ``max |J - J_fd| > atol + rtol max |J|``. Exactly as ``jacob
    fd-check``. One finding per failing column; columns of joints that do not move the frame
    must be exactly zero. Defaults: ``eps`` 1e-5, ``atol`` 1e-6, ``rtol`` 1e-5.

    Why: the Jacobian is the derivative of forward kinematics; when they disagree one of them
    is wrong (a parser bug, a mimic or joint type handled inconsistently, a non-smooth joint
    model), and every velocity controller built on it drifts.

    Failing: a model whose Jacobian column is not the derivative of its forward kinematics
    (for instance a mimic coupling one parser honours and the other ignores).

    Passing: any robot Pinocchio models consistently, such as a revolute chain::

        <joint name="elbow" type="revolute"><axis xyz="0 1 0"/> ...
    """
    if context.robot is None:
        return
    found = registered("J201")
    for frame in context.frames:
        run = frame_kinematics(context, frame, options)
        result = run.result
        if not result.fd_passed:
            allowed = _failing_allowed(run)
            yield from _column_findings(
                found, context, run, result.worst, allowed, "finite differences"
            )
        for check in result.checks:
            if check.name == "support-columns-zero" and not check.passed:
                message = (
                    f"frame '{frame.name}': columns of joints that do not move it are not zero "
                    f"(largest {check.worst.max_error:.3g} at {check.worst.worst_label})"
                )
                yield found.finding(
                    message,
                    frame_location(context, frame.name),
                    error=check.worst.max_error,
                    worst_configuration=check.worst.worst_label,
                    **_common_data(run),
                )


@model_rule("J202", "cross-parser-fk-mismatch", FD_OPTIONS)
def cross_parser_fk_mismatch(
    context: CheckContext, options: Mapping[str, Any]
) -> Iterator[Finding]:
    """Pinocchio and yourdfpy disagree on the frame's placement or finite-difference Jacobian.

    What: the same validated URDF text is read by a second, independent parser (yourdfpy) and
    at every sampled configuration the frame's world position (m) and orientation
    (``|log3(R_pin^T R_yourdfpy)|``, rad) are compared against ``atol``, and yourdfpy's
    finite-difference Jacobian against Pinocchio's analytic one (``atol + rtol max |J|``), as
    ``jacob fd-check --cross-parser``. Joints yourdfpy cannot move (``floating``, ``planar``,
    a ``--root-joint``) are left out and the comparison is made relative to the link below
    them. A frame with no URDF link (an operational frame) is reported as information.

    Why: two parsers reading one file differently means the file is ambiguous (an attribute
    one of them ignores or defaults differently, a mimic one of them does not follow), so
    simulators, planners and controllers built on different parsers move different robots.

    Failing: a construct the parsers read differently, e.g. a mimic joint chain (J120) that
    one parser resolves and the other does not.

    Passing: plain revolute, prismatic and continuous chains with explicit origins and axes.
    """
    if context.robot is None:
        return
    found = registered("J202")
    for frame in context.frames:
        run = frame_kinematics(context, frame, options)
        cross = run.result.cross_parser
        if cross is None:
            continue
        where = frame_location(context, frame.name)
        if cross.unsupported:
            yield found.finding(
                f"frame '{frame.name}': not cross-checked: {cross.unsupported}",
                where,
                severity=Severity.INFO,
                **_common_data(run),
            )
            continue
        for what, worst, unit in (
            ("position", cross.position, "m"),
            ("orientation", cross.orientation, "rad"),
        ):
            if worst is not None and not worst.passed:
                message = (
                    f"frame '{frame.name}': yourdfpy's {what} differs from Pinocchio's by "
                    f"{worst.max_error:.3g} {unit} (atol {worst.allowed:g}) at {worst.worst_label}"
                    f" ({worst.failures} of {worst.configurations} configurations)"
                )
                yield found.finding(
                    message,
                    where,
                    quantity=what,
                    error=worst.max_error,
                    unit=unit,
                    failures=worst.failures,
                    anchor_link=cross.anchor_link,
                    worst_configuration=worst.worst_label,
                    q=_q_of(run, worst.worst_label),
                    **_common_data(run),
                )
        if cross.jacobian is not None and cross.jacobian.failures:
            allowed = run.result.atol
            yield from _column_findings(
                found, context, run, cross.jacobian, allowed, "yourdfpy's finite differences"
            )


def _identity_findings(
    rule_id: str, check_name: str, what: str, context: CheckContext, options: Mapping[str, Any]
) -> Iterator[Finding]:
    """Findings of one fd-check identity check (velocity, reference frames, dJ/dt)."""
    if context.robot is None:
        return
    found = registered(rule_id)
    for frame in context.frames:
        run = frame_kinematics(context, frame, options)
        check = next((c for c in run.result.checks if c.name == check_name), None)
        if check is None or check.passed:
            continue
        worst: ScalarWorst = check.worst
        message = (
            f"frame '{frame.name}': {what} differs by {worst.max_error:.3g} (allowed "
            f"{worst.allowed:.3g}) at {worst.worst_label} ({worst.failures} of "
            f"{worst.configurations} configurations)"
        )
        yield found.finding(
            message,
            frame_location(context, frame.name),
            check=check_name,
            error=worst.max_error,
            allowed=worst.allowed,
            failures=worst.failures,
            worst_configuration=worst.worst_label,
            q=_q_of(run, worst.worst_label),
            **_common_data(run),
        )


@model_rule("J203", "reference-frame-inconsistent", FD_OPTIONS)
def reference_frame_inconsistent(
    context: CheckContext, options: Mapping[str, Any]
) -> Iterator[Finding]:
    """The frame's Jacobians in LOCAL, WORLD and LOCAL_WORLD_ALIGNED are not the same motion.

    What: at every sampled configuration, ``J_world = Ad(oMf) J_local`` and
    ``J_lwa = blockdiag(R, R) J_local`` (``R``, ``p`` the frame's world rotation and
    position, ``Ad = [[R, [p]x R], [0, R]]``) must hold within ``atol + rtol max |J|``.

    Why: a twist, an error and a Jacobian must be expressed in the same frame; if the three
    expressions of one Jacobian disagree, code mixing them (a controller in LOCAL fed a
    WORLD Jacobian) gets wrong answers that no single-frame test reveals.

    Failing: a frame whose placement and Jacobian come from inconsistent data (a bug in
    the library computing them).

    Passing: every frame of a model built by Pinocchio (this guards jacob and its libraries).
    """
    return _identity_findings(
        "J203", "reference-frames", "J_world vs Ad(oMf) J_local / J_lwa", context, options
    )


@model_rule("J204", "dead-joint", {**FD_OPTIONS, "zero_tol": 1e-12})
def dead_joint(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """A joint upstream of the frame never moves it: its Jacobian column is zero everywhere.

    What: a velocity coordinate that supports the frame (the frame lies below its joint) has
    a column whose entries are all below ``zero_tol`` (default 1e-12) at the neutral and every
    sampled configuration: a structural zero, not a singularity. Causes: a mimic joint with
    ``multiplier="0"`` (its target's column then carries nothing for this branch), an axis
    that vanished in expansion, a joint whose only motion is absorbed by a later one.

    Why: the joint can be commanded but does nothing for this frame; controllers waste it and
    rank checks count a column that is never there.

    Failing::

        <joint name="right_finger_joint" type="prismatic">
          <mimic joint="left_finger_joint" multiplier="0" offset="0"/> ...

    Passing::

        <mimic joint="left_finger_joint" multiplier="1" offset="0"/>
    """
    robot = context.robot
    if robot is None:
        return
    found = registered("J204")
    zero_tol = float(options["zero_tol"])
    for frame in context.frames:
        run = frame_kinematics(context, frame, options)
        for column in run.result.support_columns:
            magnitude = float(run.column_magnitude[column])
            if magnitude > zero_tol:
                continue
            label = run.result.column_labels[column]
            message = (
                f"joint '{label}': moves nothing at frame '{frame.name}' (largest |J| entry "
                f"{magnitude:.3g} <= {zero_tol:g} over {len(run.configurations)} configurations)"
            )
            yield column_finding(
                found,
                context,
                label,
                message,
                magnitude=magnitude,
                zero_tol=zero_tol,
                **_common_data(run),
            )


@model_rule("J205", "jacobian-velocity-mismatch", FD_OPTIONS)
def jacobian_velocity_mismatch(
    context: CheckContext, options: Mapping[str, Any]
) -> Iterator[Finding]:
    """``J q̇`` is not the frame velocity Pinocchio computes for the same ``q̇``.

    What: at every sampled configuration, with a seeded random joint velocity ``q̇`` (uniform
    in ±1, from ``seed + 1``), ``J(q) q̇`` (in ``reference``) is compared with the frame
    velocity from ``forwardKinematics(q, q̇)`` and ``getFrameVelocity`` within
    ``atol + rtol max |v|``.

    Why: the Jacobian and the velocity recursion are two computations of one quantity; a
    disagreement means the model's joint velocities are mapped inconsistently (a mimic or a
    multi-DoF joint), which breaks velocity control and state estimation.

    Failing: a model where the velocity recursion and the Jacobian disagree (a library bug).

    Passing: a consistent model; every robot in the example-robot-data corpus passes.
    """
    return _identity_findings(
        "J205", "jacobian-velocity", "J q̇ vs frame velocity", context, options
    )


@model_rule("J206", "jacobian-time-variation-mismatch", FD_OPTIONS)
def jacobian_time_variation_mismatch(
    context: CheckContext, options: Mapping[str, Any]
) -> Iterator[Finding]:
    """``dJ/dt`` disagrees with central differences of ``J`` along the joint velocity.

    What: at every sampled configuration, Pinocchio's ``computeJointJacobiansTimeVariation``
    (in ``reference``) is compared with ``(J(q + eps q̇) - J(q - eps q̇)) / (2 eps)``, moving
    ``q`` with ``pin.integrate``, within ``atol + rtol max |dJ/dt|``.

    Why: ``dJ/dt q̇`` is the drift term of operational-space and acceleration-level control;
    a wrong one makes those controllers track the wrong acceleration.

    Pinocchio 4.1 computes a wrong ``dJ/dt`` in every model with honoured mimic joints (even
    for frames no mimic joint moves); such a model gets one information finding naming the
    affected frames instead of errors, since the file is not at fault (``--no-mimic`` checks
    it).

    Failing: a model where the time variation is inconsistent with the Jacobian (a library
    bug, or a joint model whose derivative is not smooth at the samples).

    Passing: a consistent model; every robot in the example-robot-data corpus passes.
    """
    robot = context.robot
    findings = list(_identity_findings("J206", "time-variation", "dJ/dt", context, options))
    if robot is None or not findings or not any(j.kind == "mimic" for j in robot.joints):
        return iter(findings)
    worst = max(findings, key=lambda f: f.data["error"])
    message = (
        f"dJ/dt differs from finite differences at {len(findings)} frame(s) (worst "
        f"{worst.data['error']:.3g} at frame '{worst.data['frame']}'), but the model honours "
        "mimic joints, where Pinocchio's computeJointJacobiansTimeVariation is wrong even for "
        "frames no mimic joint moves: not a problem of this file (--no-mimic checks it)"
    )
    frames = [f.data["frame"] for f in findings]
    summary = registered("J206").finding(
        message,
        file_location(context),
        severity=Severity.INFO,
        frames=frames,
        error=worst.data["error"],
        **{k: v for k, v in worst.data.items() if k not in ("frame", "error")},
    )
    return iter([summary])
