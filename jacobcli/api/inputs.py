"""What the Python API accepts for references and configurations, turned into jacob's types.

A *configuration* is whatever a user has at hand: a numpy array or a list of nq numbers (the
Pinocchio ``q``), a ``{joint: value}`` mapping (rad or m; other joints at neutral), or a keyword:
``"neutral"``, ``"mid"`` (mid-range of the limits) or ``"random"`` (drawn inside the limits from
``seed``). Several configurations are an (n, nq) array, a list of the above, or the
:class:`~jacobcli.kinematics.configuration.Configuration` records the CLI resolves.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from jacobcli.errors import ConfigurationError, UsageError
from jacobcli.kinematics.configuration import (
    KEYWORDS,
    Configuration,
    ResolvedConfigurations,
    from_joint_values,
    from_vector,
    limit_violations,
    mid_range,
    neutral,
    random_configuration,
    sampling_plan,
)
from jacobcli.kinematics.reference import Reference

if TYPE_CHECKING:
    from jacobcli.kinematics.robot import Robot as Kinematics

ConfigurationLike = np.ndarray | Sequence[float] | Mapping[str, float] | str | None
"""One configuration: an nq array or list, a ``{joint: value}`` mapping, a keyword, or None
(neutral)."""

ConfigurationsLike = (
    np.ndarray
    | Sequence[np.ndarray | Sequence[float] | Mapping[str, float] | str | Configuration]
    | None
)
"""Several configurations: an (n, nq) array or a sequence of :data:`ConfigurationLike` or of
:class:`Configuration` records (a flat list of numbers is one configuration)."""

ReferenceLike = Reference | str
"""A :class:`~jacobcli.kinematics.reference.Reference` or its name: ``"local"``, ``"world"``,
``"local-world-aligned"`` (also ``"lwa"``, any case, ``_`` for ``-``)."""


def reference_of(value: ReferenceLike) -> Reference:
    """The :class:`Reference` named by ``value``.

    Raises:
        UsageError: ``value`` names no reference frame.
    """
    if isinstance(value, Reference):
        return value
    try:
        return Reference.parse(str(value))
    except ValueError as error:
        raise UsageError(str(error)) from error


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)


def configuration_of(
    kinematics: Kinematics, q: ConfigurationLike, *, seed: int = 0, degrees: bool = False
) -> np.ndarray:
    """The Pinocchio ``q`` (length nq) of one :data:`ConfigurationLike`.

    Vectors are checked (length nq, finite, no zero quaternion) and normalised like ``--q``;
    ``degrees`` reads angles (vector or mapping) in degrees.

    Raises:
        ConfigurationError: a wrong length, a non-finite value, an unknown joint or keyword.
    """
    try:
        if q is None:
            return neutral(kinematics)
        if isinstance(q, str):
            return _keyword(kinematics, q, seed)
        if isinstance(q, Mapping):
            return from_joint_values(kinematics, {str(k): float(v) for k, v in q.items()}, degrees)
        values = np.asarray(q, dtype=float)
        if values.ndim != 1:
            raise ConfigurationError(
                f"a configuration is a vector of nq = {kinematics.nq} values, got shape "
                f"{values.shape}"
            )
        return from_vector(kinematics, values.tolist(), degrees, source="q")
    except (TypeError, ValueError) as error:
        raise ConfigurationError(f"not a configuration: {error}") from error
    except ConfigurationError as error:
        error.file = error.file or kinematics.description.display_name
        raise


def _keyword(kinematics: Kinematics, keyword: str, seed: int) -> np.ndarray:
    if keyword == "neutral":
        return neutral(kinematics)
    if keyword == "mid":
        return mid_range(kinematics)
    if keyword == "random":
        return random_configuration(kinematics, np.random.default_rng(seed))
    raise ConfigurationError(f"unknown configuration keyword '{keyword}' ({', '.join(KEYWORDS)})")


def _items(q: ConfigurationsLike | ConfigurationLike) -> list[Any]:
    """The configurations in ``q``, one item each (a flat list of numbers is one)."""
    if q is None:
        return []
    if isinstance(q, (str, Mapping, Configuration)):
        return [q]
    if isinstance(q, np.ndarray):
        return [q] if q.ndim <= 1 else list(q)
    items = list(q)
    if items and all(_is_number(v) for v in items):
        return [items]
    return items


def configurations_of(
    kinematics: Kinematics,
    q: ConfigurationsLike | ConfigurationLike,
    *,
    samples: int = 0,
    seed: int = 0,
    degrees: bool = False,
    strict_limits: bool = False,
) -> ResolvedConfigurations:
    """The labelled configurations of ``q`` (neutral when None and no samples), then ``samples``
    random ones drawn inside the limits from ``seed``.

    Labels: ``q`` for one, ``q[i]`` for several, the keyword for a keyword, ``random[i]`` for
    the samples; :class:`Configuration` records keep theirs. Explicit configurations outside
    the limits give warnings (errors with ``strict_limits``).

    Raises:
        ConfigurationError: a configuration is invalid (see :func:`configuration_of`), or
            ``strict_limits`` and one is outside the limits.
        UsageError: ``samples`` is negative.
    """
    if samples < 0:
        raise UsageError(f"samples must be >= 0, got {samples}")
    items = _items(q)
    if q is None and samples == 0:
        items = ["neutral"]
    configurations = []
    for i, item in enumerate(items):
        if isinstance(item, Configuration):
            configurations.append(item)
            continue
        label = item if isinstance(item, str) else ("q" if len(items) == 1 else f"q[{i}]")
        configurations.append(
            Configuration(label, configuration_of(kinematics, item, seed=seed, degrees=degrees))
        )
    warnings = []
    for configuration in configurations:
        outside = limit_violations(kinematics, configuration.q)
        if outside:
            message = f"configuration '{configuration.label}' is outside the limits: " + "; ".join(
                outside
            )
            if strict_limits:
                raise ConfigurationError(message, file=kinematics.description.display_name)
            warnings.append(message)
    if samples:
        rng = np.random.default_rng(seed)
        plan = sampling_plan(kinematics)
        configurations.extend(
            Configuration(f"random[{i}]", random_configuration(kinematics, rng, plan))
            for i in range(samples)
        )
    return ResolvedConfigurations(tuple(configurations), tuple(warnings), seed)
