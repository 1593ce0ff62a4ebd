"""The one fd-check run per file, frame and options that serves the rules J201-J206.

One :func:`jacobcli.commands.fd_check.fd_check` run (with the yourdfpy cross-check and the
identity checks) per frame is kept in ``context.cache``, so ``jacob check`` and
``jacob fd-check`` can never disagree. The configurations are the neutral one and ``samples``
seeded random ones inside the limits, the rank rules' draws (:mod:`jacobcli.checks.sampled`):
a frame's Jacobian at a draw is computed once for both. When several frames are checked, their
finite differences come from one :class:`jacobcli.kinematics.fd_frames.FramesFiniteDifference` (each
column perturbed once for all of them), equal to fd-check's per-frame kernel to rounding (1e-9
in the tests); the comparison, tolerances and verdicts are fd-check's own.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, NamedTuple

import numpy as np

from jacobcli.checks.model import CheckContext
from jacobcli.checks.rules_common import as_list, sample_configurations
from jacobcli.checks.sampled import REFERENCE as SHARED_REFERENCE
from jacobcli.checks.sampled import sampled
from jacobcli.commands.fd_check import (
    FdCheckResult,
    FiniteDifferenceKernel,
    fd_check,
    pinocchio_jacobian,
)
from jacobcli.kinematics.configuration import Configuration
from jacobcli.kinematics.fd_frames import CACHED_CONFIGURATIONS, FramesFiniteDifference
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef
from jacobcli.numerics.finite_difference import DEFAULT_ATOL, DEFAULT_EPS, DEFAULT_RTOL

SECOND_PARSER_RULE = "J202"
"""The one rule that needs the yourdfpy cross-check (yourdfpy's parser, ~50 ms to import)."""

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
    labelled = sample_configurations(robot, samples, seed)  # neutral, then the draws
    configurations = tuple(Configuration(label, q) for label, q in labelled)
    magnitude = np.zeros(robot.nv)
    jacobian_of = pinocchio_jacobian(robot, frame, reference)
    shared = sampled(robot)
    draw_of = {id(c.q): (index, c.q) for index, c in enumerate(configurations[1:])}

    owned = {id(c.q): c.q for c in configurations}
    computed: dict[int, np.ndarray] = {}  # id(c.q) -> its J, for the cross-check

    def analytic(q: np.ndarray) -> np.ndarray:  # records the largest |J| per column (J204)
        draw = draw_of.get(id(q))
        if draw is not None and draw[1] is q and reference is SHARED_REFERENCE:
            jacobian = shared.jacobian(frame, draw[0], seed)  # the rank rules' too
        else:
            jacobian = jacobian_of(q)
        np.maximum(magnitude, np.abs(jacobian).max(axis=0, initial=0.0), out=magnitude)
        if owned.get(id(q)) is q:
            computed.setdefault(id(q), jacobian)
        return jacobian

    eps, atol, rtol = float(options["eps"]), float(options["atol"]), float(options["rtol"])
    result = fd_check(
        robot,
        frame,
        reference,
        configurations,
        eps=eps,
        atol=atol,
        rtol=rtol,
        seed=seed,
        extra_checks=True,
        analytic=analytic,
        kernel=_shared_kernel(context, frame, len(configurations)),
    )
    if context.rule_ids is None or SECOND_PARSER_RULE in context.rule_ids:
        # fd-check's cross-check (``cross_parser=True``), every configuration in one batch
        from jacobcli.commands.fd_cross_check import CrossParserTracker

        cross = CrossParserTracker(robot, frame, reference, eps, atol, rtol)
        cross.add_all(
            [
                (c.label, c.q, computed[id(c.q)] if id(c.q) in computed else analytic(c.q))
                for c in configurations
            ]
        )
        result = result._replace(cross_parser=cross.result())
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


def common_data(run: FrameKinematics) -> dict[str, Any]:
    """The settings of ``run`` every finding of these rules carries in its data."""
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


def q_of(run: FrameKinematics, label: str | None) -> list[float] | None:
    """The configuration labelled ``label`` in ``run`` as a list (None when absent)."""
    for configuration in run.configurations:
        if configuration.label == label:
            return as_list(configuration.q)
    return None
