"""Joint configurations from the command line: keywords, raw vectors, per-joint values, files.

Every configuration is a Pinocchio ``q`` of length nq. Continuous joints are stored as
(cos, sin), free-flyers as xyz + quaternion (x, y, z, w); joint values given by the user
(``--joint``) are angles in rad (or degrees with ``--degrees``) or positions in m.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from jacobcli import bounds
from jacobcli.errors import ConfigurationError

if TYPE_CHECKING:
    from jacobcli.kinematics.joints import JointInfo
    from jacobcli.kinematics.robot import Robot

KEYWORDS = ("neutral", "mid", "random")
MAX_Q_FILE_BYTES = 256 * 1024 * 1024
"""The largest ``--q-file`` read (10,000 configurations of Tiago dual take 8.5 MB as JSON)."""
UNBOUNDED_TRANSLATION_BOX = 1.0
"""Random configurations draw unbounded translations uniformly in [-1, 1] m."""


class Configuration(NamedTuple):
    """A labelled configuration ``q`` (length nq)."""

    label: str
    q: np.ndarray


class ConfigurationRequest(NamedTuple):
    """What the user asked for; resolved against a robot by :func:`resolve_configurations`."""

    keyword: str = "neutral"
    q_values: Sequence[float] | None = None
    joint_values: Mapping[str, float] | None = None
    q_file: Path | None = None
    samples: int = 0
    seed: int = 0
    degrees: bool = False
    strict_limits: bool = False


class ResolvedConfigurations(NamedTuple):
    """The configurations to evaluate, plus warnings (e.g. outside limits)."""

    configurations: tuple[Configuration, ...]
    warnings: tuple[str, ...]
    seed: int


def parse_q_text(text: str) -> list[float]:
    """Parse ``v1,v2,...`` (commas and/or spaces)."""
    parts = [p for p in text.replace(",", " ").split() if p]
    try:
        return [bounds.parse_float(p) for p in parts]  # not 1_0 (10) or true
    except ValueError as error:
        raise ConfigurationError(f"--q expects numbers separated by commas: {error}") from error


def parse_joint_assignments(items: Sequence[str]) -> dict[str, float]:
    """Parse repeated ``NAME=VALUE`` items."""
    values: dict[str, float] = {}
    for item in items:
        name, found, value = item.partition("=")
        if not found or not name.strip():
            raise ConfigurationError(f"--joint expects NAME=VALUE, got '{item}'")
        try:
            values[name.strip()] = bounds.parse_float(value)
        except ValueError as error:
            raise ConfigurationError(f"--joint {name}: '{value}' is not a number") from error
    return values


def neutral(robot: Robot) -> np.ndarray:
    """Pinocchio's neutral configuration (zero angles, identity quaternions)."""
    import pinocchio as pin

    return np.asarray(pin.neutral(robot.model), dtype=float)


def mid_range(robot: Robot) -> np.ndarray:
    """Mid-range of finite limits for scalar joints; neutral elsewhere."""
    q = neutral(robot)
    for joint in robot.joints:
        if joint.nq == 1 and joint.nv == 1 and _bounded(joint):
            q[joint.idx_q] = 0.5 * (joint.lower[0] + joint.upper[0])
    return q


def reference_configuration(robot: Robot) -> np.ndarray:
    """Neutral clamped into the limits: the pose the neutral-pose rules (J302, J303) judge.

    Every bounded scalar joint whose neutral value (0) lies outside ``[lower, upper]`` is
    moved to the nearest limit; every other coordinate keeps its neutral value. It equals the
    neutral configuration whenever neutral is reachable.
    """
    q = neutral(robot)
    for joint in robot.joints:
        if joint.nq == 1 and joint.nv == 1 and _bounded(joint):
            q[joint.idx_q] = min(max(q[joint.idx_q], joint.lower[0]), joint.upper[0])
    return q


class SamplingPlan(NamedTuple):
    """What :func:`random_configuration` draws for one robot, worked out once.

    ``low``/``high`` bound the draws for unbounded coordinates in joint order; ``is_translation``
    says which of them are written into q directly (``target`` is then a q index, else a v
    index). Bounded scalar joints are drawn afterwards at ``bounded_q``.
    """

    neutral: np.ndarray
    low: np.ndarray
    high: np.ndarray
    is_translation: np.ndarray
    target: np.ndarray
    bounded_q: np.ndarray
    lower: np.ndarray
    upper: np.ndarray


def sampling_plan(robot: Robot) -> SamplingPlan:
    """Precompute the draws of :func:`random_configuration` (reuse it for many samples)."""
    low, high, is_translation, target = [], [], [], []
    bounded_q, lower, upper = [], [], []
    for joint in robot.joints:
        if joint.nq == 1 and joint.nv == 1 and _bounded(joint):
            low_q, high_q = _sampling_window(joint)
            bounded_q.append(joint.idx_q)
            lower.append(low_q)
            upper.append(high_q)
            continue
        if joint.nv == 0 or (joint.nq == 1 and _bounded(joint)):
            continue
        for offset, label in enumerate(joint.velocity_labels):
            translation = label.endswith((":vx", ":vy", ":vz")) or joint.kind == "prismatic"
            half = UNBOUNDED_TRANSLATION_BOX if translation else math.pi
            low.append(-half)
            high.append(half)
            is_translation.append(translation)
            target.append((joint.idx_q if translation else joint.idx_v) + offset)
    return SamplingPlan(
        neutral=neutral(robot),
        low=np.array(low, dtype=float),
        high=np.array(high, dtype=float),
        is_translation=np.array(is_translation, dtype=bool),
        target=np.array(target, dtype=int),
        bounded_q=np.array(bounded_q, dtype=int),
        lower=np.array(lower, dtype=float),
        upper=np.array(upper, dtype=float),
    )


def _sampling_window(joint: JointInfo) -> tuple[float, float]:
    """The part of a scalar joint's range that random samples are drawn from.

    Ranges wider than one turn (or, for prismatic joints, wider than the unbounded box) are
    cut to a window of that width around the value closest to zero: limits such as
    +-1e16 rad stand for "unbounded", and angles that large lose every digit of a
    finite-difference step.
    """
    lower, upper = joint.lower[0], joint.upper[0]
    half = UNBOUNDED_TRANSLATION_BOX if joint.kind == "prismatic" else math.pi
    if upper - lower <= 2 * half:
        return lower, upper
    centre = min(max(0.0, lower + half), upper - half)
    return centre - half, centre + half


def random_configuration(
    robot: Robot, rng: np.random.Generator, plan: SamplingPlan | None = None
) -> np.ndarray:
    """A random configuration inside the limits.

    Bounded scalar joints: uniform in [lower, upper] (ranges wider than a turn, or than the
    unbounded box for prismatic joints, are cut to that width around zero). Continuous joints:
    angle uniform in
    [-pi, pi]. Unbounded translations: uniform in the box of half-width
    ``UNBOUNDED_TRANSLATION_BOX``. Rotations of free-flyer, planar and spherical joints: the
    exponential of a tangent vector uniform in [-pi, pi]^k (quaternions stay normalised).
    Pass a :func:`sampling_plan` when drawing many configurations (same draws, faster).
    """
    plan = plan or sampling_plan(robot)
    values = rng.uniform(plan.low, plan.high)
    v = np.zeros(robot.nv)
    rotations = ~plan.is_translation
    v[plan.target[rotations]] = values[rotations]
    # Translations are written into q directly: integrating a free-flyer or planar twist
    # couples them with the rotation and would leave the box.
    q = robot.integrate(plan.neutral, v)
    q[plan.target[plan.is_translation]] = values[plan.is_translation]
    q[plan.bounded_q] = rng.uniform(plan.lower, plan.upper)
    return q


def _bounded(joint: JointInfo) -> bool:
    return (
        len(joint.lower) == 1
        and math.isfinite(joint.lower[0])
        and math.isfinite(joint.upper[0])
        and joint.lower[0] <= joint.upper[0]
    )


def from_joint_values(robot: Robot, values: Mapping[str, float], degrees: bool) -> np.ndarray:
    """Neutral configuration with the named scalar joints set (rad or m; deg if asked)."""
    q = neutral(robot)
    for name, value in values.items():
        if not math.isfinite(value):
            raise ConfigurationError(f"joint '{name}': value is not finite")
        joint = robot.joint(name)
        angle = math.radians(value) if degrees and joint.is_angular else value
        if joint.kind == "continuous":
            q[joint.idx_q : joint.idx_q + 2] = (math.cos(angle), math.sin(angle))
        elif joint.nq == 1:
            q[joint.idx_q] = angle
        elif joint.kind == "mimic":
            decision = joint.mimic_decision
            driver = decision.root if decision is not None else joint.mimic_of
            raise ConfigurationError(
                f"joint '{name}' mimics '{joint.mimic_of}'"
                + (f" (which follows '{driver}')" if driver != joint.mimic_of else "")
                + f": set '{driver}' instead"
            )
        else:
            raise ConfigurationError(
                f"joint '{name}' is a {joint.kind} joint with nq = {joint.nq}: use --q"
            )
    return q


_UNIT_BLOCKS = {
    "free-flyer": slice(3, 7),
    "planar": slice(2, 4),
    "spherical": slice(0, 4),
    "continuous": slice(0, 2),
}
"""Where each joint kind keeps its unit quaternion or (cos, sin) pair inside its q block."""


def from_vector(
    robot: Robot, values: Sequence[float], degrees: bool, *, source: str = "--q"
) -> np.ndarray:
    """A raw Pinocchio configuration of length nq (quaternions are normalised)."""
    q = np.asarray(values, dtype=float).reshape(-1)
    if q.shape[0] != robot.nq:
        labels = ", ".join(robot.configuration_labels())
        raise ConfigurationError(
            f"{source} has {q.shape[0]} values but the model needs nq = {robot.nq} ({labels})"
        )
    if not np.all(np.isfinite(q)):
        raise ConfigurationError(f"{source} contains NaN or infinite values")
    for joint in robot.joints:
        unit = _UNIT_BLOCKS.get(joint.kind)
        if unit is None:
            continue
        block = q[joint.idx_q : joint.idx_q + joint.nq][unit]
        if np.linalg.norm(block) < 1e-9:
            what = "(cos, sin) pair" if len(block) == 2 else "quaternion"
            raise ConfigurationError(f"{source}: the {what} of joint '{joint.name}' is zero")
    if degrees:
        for joint in robot.joints:
            if joint.nq == 1 and joint.is_angular:
                q[joint.idx_q] = math.radians(q[joint.idx_q])
    import pinocchio as pin

    return np.asarray(pin.normalize(robot.model, q), dtype=float)


def _load_q_file(robot: Robot, path: Path, degrees: bool) -> list[Configuration]:
    from jacobcli.loading.arrays import load_npy
    from jacobcli.loading.source import read_capped

    if not path.exists():
        raise ConfigurationError("no such file", file=str(path))
    if path.suffix.lower() == ".npz":
        raise ConfigurationError(
            "--q-file takes a JSON file or one .npy array, not a .npz archive", file=str(path)
        )
    data = read_capped(path, MAX_Q_FILE_BYTES, "the configuration file")
    if path.suffix.lower() == ".npy":
        try:
            array = load_npy(data)
        except (ValueError, OSError) as error:
            raise ConfigurationError(f"cannot read .npy: {error}", file=str(path)) from error
        if array.ndim > 2 or array.dtype.kind not in "iuf":
            raise ConfigurationError(
                f"a .npy configuration file holds a 1-D or 2-D array of numbers, not "
                f"{array.ndim}-D {array.dtype}",
                file=str(path),
            )
        rows = np.atleast_2d(array)
        if rows.shape[0] == 0 or rows.size == 0:
            raise ConfigurationError("holds no configurations", file=str(path))
        return [
            Configuration(label, from_vector(robot, row, degrees, source=label))
            for label, row in ((f"{path.name}[{i}]", row) for i, row in enumerate(rows))
        ]
    try:
        content: Any = json.loads(data.decode("utf-8"))
    except RecursionError as error:
        raise ConfigurationError("JSON nested too deeply", file=str(path)) from error
    except (ValueError, OSError) as error:
        raise ConfigurationError(f"not valid JSON: {error}", file=str(path)) from error
    if isinstance(content, list) and content and all(_is_number(v) for v in content):
        items: list[Any] = [content]  # a single vector
    else:
        items = content if isinstance(content, list) else [content]
    if not items:
        raise ConfigurationError("holds no configurations", file=str(path))
    configurations = []
    for i, item in enumerate(items):
        label = f"{path.name}[{i}]"
        if isinstance(item, Mapping):
            q = from_joint_values(robot, _float_mapping(item, path), degrees)
        elif isinstance(item, list) and all(_is_number(v) for v in item):
            q = from_vector(robot, item, degrees, source=label)
        else:
            raise ConfigurationError(
                f"entry {i} is neither a list of numbers nor a {{joint: value}} object",
                file=str(path),
            )
        configurations.append(Configuration(label, q))
    return configurations


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _float_mapping(item: Mapping[str, Any], path: Path) -> dict[str, float]:
    values = {}
    for name, value in item.items():
        if not _is_number(value):
            raise ConfigurationError(f"joint '{name}': value is not a number", file=str(path))
        values[str(name)] = float(value)
    return values


def limit_violations(robot: Robot, q: np.ndarray, tolerance: float = 1e-9) -> list[str]:
    """Names of scalar joints whose value in ``q`` lies outside their finite limits."""
    outside = []
    for joint in robot.joints:
        if joint.nq == 1 and _bounded(joint):
            value = q[joint.idx_q]
            if value < joint.lower[0] - tolerance or value > joint.upper[0] + tolerance:
                bounds = f"[{joint.lower[0]:.6g}, {joint.upper[0]:.6g}]"
                outside.append(f"{joint.name} = {value:.6g} outside {bounds}")
    return outside


def resolve_configurations(robot: Robot, request: ConfigurationRequest) -> ResolvedConfigurations:
    """Turn a request into the list of configurations to evaluate (explicit ones first)."""
    configurations: list[Configuration] = []
    if request.q_file is not None:
        configurations.extend(_load_q_file(robot, request.q_file, request.degrees))
    if request.q_values is not None:
        configurations.append(
            Configuration("q", from_vector(robot, request.q_values, request.degrees))
        )
    if request.joint_values:
        configurations.append(
            Configuration("joints", from_joint_values(robot, request.joint_values, request.degrees))
        )
    if not configurations:
        keyword = request.keyword
        if keyword not in KEYWORDS:
            raise ConfigurationError(
                f"unknown configuration keyword '{keyword}' ({', '.join(KEYWORDS)})"
            )
        if keyword == "mid":
            configurations.append(Configuration("mid", mid_range(robot)))
        elif keyword == "neutral":
            configurations.append(Configuration("neutral", neutral(robot)))
    # Random samples are drawn inside the limits; only the explicit ones can violate them.
    warnings = []
    for configuration in configurations:
        outside = limit_violations(robot, configuration.q)
        if outside:
            message = f"configuration '{configuration.label}' is outside the limits: " + "; ".join(
                outside
            )
            if request.strict_limits:
                raise ConfigurationError(message, file=robot.description.display_name)
            warnings.append(message)
    count = (
        request.samples
        if request.samples > 0
        else (1 if request.keyword == "random" and not configurations else 0)
    )
    if count:  # numpy.random costs ~5 ms to import: only when sampling
        rng = np.random.default_rng(request.seed)
        plan = sampling_plan(robot)
    for i in range(count):
        configurations.append(Configuration(f"random[{i}]", random_configuration(robot, rng, plan)))
    return ResolvedConfigurations(tuple(configurations), tuple(warnings), request.seed)
