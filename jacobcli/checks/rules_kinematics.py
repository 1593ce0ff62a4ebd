"""Finite-difference rules at the checked frames: J201 (analytic vs FD), J202 (Pinocchio vs
yourdfpy), J204 (dead joints), on the shared run of :mod:`jacobcli.checks.frame_kinematics`."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

import numpy as np

from jacobcli.checks.frame_kinematics import (
    FD_OPTIONS,
    FrameKinematics,
    common_data,
    frame_kinematics,
    q_of,
)
from jacobcli.checks.model import CheckContext, Finding, Rule, Severity
from jacobcli.checks.rules_common import (
    column_finding,
    frame_location,
    model_rule,
    registered,
)
from jacobcli.kinematics.robot import Robot
from jacobcli.numerics.finite_difference import WorstCase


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
    q = q_of(run, worst.worst_label)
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
            **common_data(run),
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
                    **common_data(run),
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
                **common_data(run),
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
                    q=q_of(run, worst.worst_label),
                    **common_data(run),
                )
        if cross.jacobian is not None and cross.jacobian.failures:
            allowed = run.result.atol
            yield from _column_findings(
                found, context, run, cross.jacobian, allowed, "yourdfpy's finite differences"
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
                **common_data(run),
            )
