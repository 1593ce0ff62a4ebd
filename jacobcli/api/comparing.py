"""Comparing Jacobians: yours against jacob's (``compare``), and two robots (``diff``)."""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, Union

import numpy as np

from jacobcli.api.inputs import ConfigurationLike, ConfigurationsLike, ReferenceLike
from jacobcli.api.inputs import configurations_of as _configurations_of
from jacobcli.api.inputs import reference_of as _reference_of
from jacobcli.errors import UsageError
from jacobcli.kinematics.reference import Reference

if TYPE_CHECKING:
    from jacobcli.api.robot import FrameLike, Robot
    from jacobcli.commands.compare import CompareResult
    from jacobcli.commands.diff import DiffResult, GateViolation
    from jacobcli.kinematics.configuration import Configuration
    from jacobcli.kinematics.robot import Robot as Kinematics
    from jacobcli.loading.user_jacobians import UserJacobianSet

JacobiansLike = Union[str, "os.PathLike[str]", np.ndarray, Sequence[np.ndarray], "UserJacobianSet"]
"""Your Jacobians: a file (.json, .csv, .npz, .npy as ``jacob compare --jacobian`` reads), one
matrix, an (n, rows, cols) array or a list of matrices, or a loaded set."""


def _user_set(jacobians: JacobiansLike) -> UserJacobianSet:
    from jacobcli.loading.user_jacobians import UserJacobianSet, UserSample, load_user_jacobians

    if isinstance(jacobians, UserJacobianSet):
        return jacobians
    if isinstance(jacobians, (str, os.PathLike)):
        return load_user_jacobians(Path(jacobians))
    matrices = np.asarray(jacobians, dtype=float)
    if matrices.ndim == 2:
        matrices = matrices[None]
    if matrices.ndim != 3 or matrices.shape[0] == 0:
        raise UsageError(
            f"expected a Jacobian matrix or a stack of them, got shape {matrices.shape}"
        )
    labels = ["J"] if matrices.shape[0] == 1 else [f"J[{i}]" for i in range(matrices.shape[0])]
    return UserJacobianSet(
        path=None,
        samples=tuple(UserSample(label, m) for label, m in zip(labels, matrices, strict=True)),
    )


def with_configurations(
    kinematics: Kinematics,
    jacobians: UserJacobianSet,
    configurations: Sequence[Configuration] | None,
) -> UserJacobianSet:
    """``jacobians`` with each sample's configuration, from ``configurations`` where the samples
    carry none (matrices, .npy files): one configuration per sample, in order.

    Raises:
        UsageError: some samples carry a configuration and some do not, configurations are
            given for samples that carry their own, or the counts differ.
    """
    missing = [s for s in jacobians.samples if s.q_vector is None and s.q_joints is None]
    if not missing:
        if configurations:
            raise UsageError(
                "the Jacobians carry their own configurations: drop --q/--joint/--q-file/"
                "--config/--samples"
            )
        return jacobians
    if len(missing) != len(jacobians.samples):
        raise UsageError("some samples in the file have a configuration and some do not")
    given = list(configurations or ())
    if len(given) != len(jacobians.samples):
        raise UsageError(
            f"{len(jacobians.samples)} Jacobians but {len(given)} configurations were given "
            "(--q, --joint, --q-file, --config, --samples)"
        )
    samples = tuple(
        s._replace(label=c.label, q_vector=tuple(float(v) for v in c.q))
        for s, c in zip(jacobians.samples, given, strict=True)
    )
    return jacobians._replace(samples=samples)


def compare(
    robot: Robot,
    jacobians: JacobiansLike,
    q: ConfigurationsLike | ConfigurationLike = None,
    *,
    frame: FrameLike | None = None,
    reference: ReferenceLike | None = None,
    rows: str | None = None,
    atol: float = 1e-6,
    rtol: float = 1e-6,
    degrees: bool = False,
    samples: int = 0,
    seed: int = 0,
) -> CompareResult:
    """Check Jacobians computed elsewhere against jacob's, and diagnose convention mistakes.

    Each sample passes when every entry is within ``atol + rtol * |jacob's entry|``; when one
    fails, ``result.diagnosis`` names the convention the matrices do follow (another reference
    frame or frame, rows swapped, joint order, degrees, sign flips, dropped or extra columns,
    mimic joints unfolded...), or ``result.closest`` the best partial explanations.

    Args:
        robot: the robot.
        jacobians: your matrices (see :data:`JacobiansLike`).
        q: their configurations, one per matrix, for matrices that carry none.
        frame: the frame they are of (default: the file's, else the unique leaf link).
        reference: their reference frame (default: the file's, else LOCAL_WORLD_ALIGNED).
        rows: their row order, ``"vw"`` or ``"wv"`` (default: the file's, else ``"vw"``).
        atol: absolute tolerance.
        rtol: relative tolerance.
        degrees: the configurations' angles are in degrees.
        samples: random configurations for the matrices (instead of ``q``).
        seed: their seed.

    Returns:
        The :class:`~jacobcli.commands.compare.CompareResult`; ``result.passed`` is the verdict.
    """
    from jacobcli.commands.compare import compare_jacobians

    if atol < 0 or rtol < 0:
        raise UsageError("--atol and --rtol must be non-negative")
    kinematics = robot.kinematics
    user = _user_set(jacobians)
    name = frame if frame is not None else user.frame
    found = robot.frame(name) if name is not None else kinematics.default_frame()
    ref = _reference_of(reference or user.reference or Reference.LOCAL_WORLD_ALIGNED)
    given = None
    if q is not None or samples:
        resolved = _configurations_of(kinematics, q, samples=samples, seed=seed, degrees=degrees)
        given = resolved.configurations
    user = with_configurations(kinematics, user, given)
    return compare_jacobians(
        kinematics, found, ref, user, atol, rtol, rows=rows or user.rows, degrees=degrees
    )


def _robot(value: Robot | str | os.PathLike[str], options: dict[str, Any]) -> Robot:
    from jacobcli.api.loading import load
    from jacobcli.api.robot import Robot

    if isinstance(value, Robot):
        return value
    location = os.fspath(value)
    from jacobcli.loading.revisions import is_revision, materialize

    if not is_revision(location):
        return load(location, **options)
    import tempfile

    with tempfile.TemporaryDirectory(prefix="jacob-diff-") as directory:
        return load(materialize(location, Path(directory)), **options)


def _label(value: Robot | str | os.PathLike[str]) -> str:
    from jacobcli.api.robot import Robot

    return value.source if isinstance(value, Robot) else os.fspath(value)


def diff(
    old: Robot | str | os.PathLike[str],
    new: Robot | str | os.PathLike[str],
    *,
    samples: int = 20,
    seed: int = 0,
    reference: ReferenceLike = Reference.LOCAL_WORLD_ALIGNED,
    frames: Sequence[str] = (),
    old_label: str | None = None,
    new_label: str | None = None,
    **load_options: Any,
) -> DiffResult:
    """What changed between two descriptions and how far it moves every frame (``jacob diff``).

    Shared joints (by name, or a likely rename) take the same values at neutral and ``samples``
    seeded random configurations; per frame in both, the largest change of its placement (m,
    rad), Jacobian entries, singular values and manipulability.

    Args:
        old: the old robot, a path, or ``git:REV:path``.
        new: the new one.
        samples: random configurations besides neutral.
        seed: their seed.
        reference: expression frame of the Jacobians.
        frames: only these frames (default: every frame in both).
        old_label: how to name ``old`` in the result (default: its path).
        new_label: how to name ``new``.
        **load_options: options of :func:`jacobcli.load` for paths.

    Returns:
        The :class:`~jacobcli.commands.diff.DiffResult`; see :func:`diff_violations` for gates.
    """
    from jacobcli.commands.diff import diff_robots

    if samples < 0:
        raise UsageError("--samples must be >= 0")
    before, after = _robot(old, load_options), _robot(new, load_options)
    return diff_robots(
        before.kinematics,
        after.kinematics,
        old_label=old_label
        or (os.fspath(old) if not hasattr(old, "kinematics") else before.source),
        new_label=new_label or (os.fspath(new) if not hasattr(new, "kinematics") else after.source),
        samples=samples,
        seed=seed,
        reference=_reference_of(reference),
        frames=tuple(frames),
    )


def diff_violations(
    result: DiffResult,
    *,
    max_pose_change: float | None = None,
    max_rotation_change: float | None = None,
    max_jacobian_change: float | None = None,
) -> tuple[GateViolation, ...]:
    """The frames of a :func:`diff` whose change exceeds a gate (m, rad, Jacobian units),
    largest first.

    Args:
        result: the diff.
        max_pose_change: metres a frame may move (None: no gate).
        max_rotation_change: radians it may turn.
        max_jacobian_change: how much a Jacobian entry may change.

    Raises:
        UsageError: a negative gate.
    """
    from jacobcli.commands.diff import Gates, gate_violations

    limits = (max_pose_change, max_rotation_change, max_jacobian_change)
    if any(g is not None and not g >= 0 for g in limits):
        raise UsageError("gates must be non-negative")
    return gate_violations(result, Gates(*limits))
