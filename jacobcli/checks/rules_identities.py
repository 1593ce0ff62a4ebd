"""Identity rules at the checked frames: J203 (reference frames), J205 (``J q̇`` vs the
frame velocity), J206 (``dJ/dt`` vs finite differences of ``J``), on the shared run of
:mod:`jacobcli.checks.frame_kinematics`."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

from jacobcli.checks.frame_kinematics import FD_OPTIONS, common_data, frame_kinematics, q_of
from jacobcli.checks.model import CheckContext, Finding
from jacobcli.checks.rules_common import frame_location, model_rule, registered
from jacobcli.numerics.finite_difference import ScalarWorst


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
            q=q_of(run, worst.worst_label),
            **common_data(run),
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

    On a model with honoured mimic joints ``dJ/dt`` is computed on the model without them and
    folded with the mimic map (Pinocchio 4.1's own time variation is wrong there), so mimic
    models are checked like any other.

    Failing: a model where the time variation is inconsistent with the Jacobian (a library
    bug, or a joint model whose derivative is not smooth at the samples).

    Passing: a consistent model; every robot in the example-robot-data corpus passes.
    """
    return _identity_findings("J206", "time-variation", "dJ/dt", context, options)
