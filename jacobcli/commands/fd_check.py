"""``jacob fd-check``: is a frame Jacobian right? Finite differences, identities, a second parser.

Library API (stable; ``jacob check`` rules such as J201 ``jacobian-fd-mismatch`` call it):

- :func:`fd_check` runs everything over a list of configurations and returns a
  :class:`FdCheckResult` with one :class:`ConfigurationSummary` per configuration;
- :class:`FdChecker` is the same check one configuration at a time, keeping only worst cases
  and counts: ``jacob fd-check`` streams each summary into its JSON output (or drops it for
  the table) instead of keeping 10,000 of them;
- :func:`compare_jacobian` judges one analytic Jacobian against a reference one;
- :func:`jacobian_fd_sweep` is the error-against-step study of ``--eps-sweep``;
- :func:`jacobcli.kinematics.fd_kernel.fd_jacobian` is the finite-difference Jacobian itself.

Tolerances: a configuration passes when ``max |J - J_fd| <= atol + rtol * max |J|``; the
identity checks use the same rule with their own magnitudes, the placement cross-check uses
``atol`` (m and rad).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Sequence
from typing import TYPE_CHECKING, NamedTuple, Protocol

import numpy as np

from jacobcli.commands.fd_identities import CheckSummary, IdentityTrackers
from jacobcli.kinematics.configuration import Configuration
from jacobcli.kinematics.consistency import IdentityEvaluator
from jacobcli.kinematics.fd_kernel import WORLD_COMPARISON, FrameFiniteDifference
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.numerics.finite_difference import (
    DEFAULT_ATOL,
    DEFAULT_EPS,
    DEFAULT_RTOL,
    SWEEP_STEPS,
    EpsSweep,
    ErrorStats,
    ScalarWorstTracker,
    WorstCase,
    WorstCaseAccumulator,
    allowed_error,
    error_stats,
    summarize_sweep,
)

if TYPE_CHECKING:  # the cross-check (and yourdfpy) is imported only when asked for
    from jacobcli.commands.fd_cross_check import CrossParserSummary, CrossParserTracker

IDENTITY_CHECK_LIMIT = 200
"""The identity checks (a)-(d) run at the first this-many configurations (they test Pinocchio's
algorithms, not the file, and cost ~2x the FD kernel); the FD comparison runs at all of them."""
VELOCITY_SEED_OFFSET = 1
"""Joint velocities of checks (a) and (c) come from ``default_rng(seed + 1)``, uniform in ±1."""

AnalyticJacobian = Callable[[np.ndarray], np.ndarray]
"""``q -> 6 x nv`` Jacobian under test (default: Pinocchio's ``computeFrameJacobian``)."""


class FiniteDifferenceKernel(Protocol):
    """What :class:`FdChecker` needs of a finite-difference kernel (6 x k blocks on ``columns``).

    :class:`jacobcli.kinematics.fd_kernel.FrameFiniteDifference` is one; so are the per-frame
    views of :class:`jacobcli.kinematics.fd_frames.FramesFiniteDifference`.
    """

    columns: np.ndarray

    def block(self, q: np.ndarray, reference: Reference, eps: float) -> np.ndarray:
        """The 6 x k finite-difference Jacobian of the ``columns`` at ``q``."""
        ...


class JacobianComparison(NamedTuple):
    """One analytic Jacobian judged against a reference: statistics, threshold, verdict."""

    stats: ErrorStats
    allowed: float
    passed: bool


def compare_jacobian(
    analytic: np.ndarray, reference: np.ndarray, *, atol: float, rtol: float
) -> JacobianComparison:
    """Judge ``analytic`` against ``reference`` (same shape, 6 x k): ``atol + rtol max|J|``."""
    stats = error_stats(analytic, reference)
    scale = float(np.max(np.abs(analytic), initial=0.0))
    allowed = allowed_error(atol, rtol, scale)
    return JacobianComparison(stats=stats, allowed=allowed, passed=bool(stats.max_abs <= allowed))


class ConfigurationSummary(NamedTuple):
    """Summary numbers of the finite-difference comparison at one configuration."""

    label: str
    max_abs: float
    max_linear: float
    max_angular: float
    worst_column: int | None
    allowed: float
    passed: bool


class FdCheckResult(NamedTuple):
    """Everything ``jacob fd-check`` found for one frame.

    ``column_max`` has one entry per velocity index (nv); non-supporting columns are 0 by
    construction (and checked to be exactly zero in the analytic Jacobian). ``worst_q`` is
    the configuration with the largest ``error / allowed``.
    """

    frame: FrameRef
    reference: Reference
    eps: float
    atol: float
    rtol: float
    seed: int
    column_labels: tuple[str, ...]
    support_columns: tuple[int, ...]
    worst: WorstCase
    worst_q: np.ndarray | None
    configurations: tuple[ConfigurationSummary, ...]
    checks: tuple[CheckSummary, ...]
    cross_parser: CrossParserSummary | None
    eps_sweep: EpsSweep | None
    world_comparison: str | None
    failing_allowed: float | None = None
    """The smallest threshold ``atol + rtol max |J|`` among the failing configurations."""

    @property
    def fd_passed(self) -> bool:
        """True when every configuration's finite-difference comparison passed."""
        return self.worst.failures == 0

    @property
    def passed(self) -> bool:
        """True when the FD comparison, every applicable check and the cross-check passed."""
        cross_ok = self.cross_parser is None or self.cross_parser.passed
        return self.fd_passed and all(c.passed for c in self.checks) and cross_ok


def pinocchio_jacobian(robot: Robot, frame: FrameRef, reference: Reference) -> AnalyticJacobian:
    """Pinocchio's frame Jacobian at ``q`` as a function (6 x nv, rows [v; w])."""
    return lambda q: robot.frame_jacobian(q, frame, reference)


def jacobian_fd_sweep(
    robot: Robot,
    frame: FrameRef,
    reference: Reference,
    configurations: Sequence[Configuration],
    *,
    steps: Sequence[float] = SWEEP_STEPS,
    analytic: AnalyticJacobian | None = None,
) -> EpsSweep:
    """Worst |J - J_fd| over ``configurations`` at each step, and the best step."""
    kernel = FrameFiniteDifference(robot, frame)
    jacobian_of = analytic or pinocchio_jacobian(robot, frame, reference)
    analytic_blocks = [jacobian_of(c.q)[:, kernel.columns] for c in configurations]
    errors = []
    for eps in steps:
        worst = 0.0
        for configuration, block in zip(configurations, analytic_blocks, strict=True):
            fd = kernel.block(configuration.q, reference, eps)
            worst = max(worst, error_stats(block, fd).max_abs)
        errors.append(worst)
    return summarize_sweep(steps, errors)


class FdChecker:
    """:func:`fd_check` one configuration at a time, keeping worst cases and counts only.

    ``check(configuration)`` judges one configuration and returns its summary (the caller
    keeps, writes or drops it); ``result()`` freezes everything seen so far. Arguments as
    :func:`fd_check`; ``kernel`` replaces the frame's own finite-difference kernel (e.g. one
    shared by many frames).
    """

    def __init__(
        self,
        robot: Robot,
        frame: FrameRef,
        reference: Reference,
        *,
        eps: float = DEFAULT_EPS,
        atol: float = DEFAULT_ATOL,
        rtol: float = DEFAULT_RTOL,
        seed: int = 0,
        cross_parser: bool = False,
        extra_checks: bool = True,
        identity_limit: int | None = IDENTITY_CHECK_LIMIT,
        analytic: AnalyticJacobian | None = None,
        kernel: FiniteDifferenceKernel | None = None,
    ) -> None:
        self.robot, self.frame, self.reference = robot, frame, reference
        self.eps, self.atol, self.rtol, self.seed = eps, atol, rtol, seed
        self.identity_limit = identity_limit
        self.analytic = analytic
        self._jacobian_of = analytic or pinocchio_jacobian(robot, frame, reference)
        self._kernel = kernel if kernel is not None else FrameFiniteDifference(robot, frame)
        self.columns = self._kernel.columns
        outside = np.ones(robot.nv, dtype=bool)
        outside[self.columns] = False
        self._others = np.flatnonzero(outside)
        self._accumulator = WorstCaseAccumulator(robot.nv)
        self._zero_columns = ScalarWorstTracker(0.0, 0.0)
        self._identities = IdentityTrackers(atol, rtol) if extra_checks and robot.nv else None
        self._evaluator: IdentityEvaluator | None = None
        self._velocity_rng: np.random.Generator | None = None
        if self._identities is not None:
            self._evaluator = IdentityEvaluator(robot, frame, reference, self.columns)
            self._velocity_rng = np.random.default_rng(seed + VELOCITY_SEED_OFFSET)
        self._cross: CrossParserTracker | None = None
        if cross_parser:
            from jacobcli.commands.fd_cross_check import CrossParserTracker

            self._cross = CrossParserTracker(robot, frame, reference, eps, atol, rtol)
        self._worst_q: np.ndarray | None = None
        self._worst_margin = 0.0
        self._failing_allowed: float | None = None

    def check(self, configuration: Configuration) -> ConfigurationSummary:
        """Compare the Jacobian with finite differences (and run the other checks) at one q."""
        q, label, columns = configuration.q, configuration.label, self.columns
        jacobian = self._jacobian_of(q)
        self._zero_columns.add(label, float(np.abs(jacobian[:, self._others]).max(initial=0.0)))
        fd = self._kernel.block(q, self.reference, self.eps)
        comparison = compare_jacobian(jacobian[:, columns], fd, atol=self.atol, rtol=self.rtol)
        first = self._worst_q is None
        margin = self._accumulator.add(label, comparison.stats, comparison.allowed, columns)
        if first or margin > self._worst_margin:  # the accumulator's rule for its worst case
            self._worst_q, self._worst_margin = np.array(q, dtype=float), margin
        if not comparison.passed:
            allowed = comparison.allowed
            if self._failing_allowed is None or allowed < self._failing_allowed:
                self._failing_allowed = allowed
        identities = self._identities
        if identities is not None and identities.wants_more(self.identity_limit):
            assert self._evaluator is not None and self._velocity_rng is not None
            velocity = self._velocity_rng.uniform(-1.0, 1.0, self.robot.nv)
            identities.add(self._evaluator, label, q, velocity, self.eps)
        if self._cross is not None:
            self._cross.add(label, q, jacobian)
        stats = comparison.stats
        return ConfigurationSummary(
            label=label,
            max_abs=stats.max_abs,
            max_linear=stats.max_linear,
            max_angular=stats.max_angular,
            worst_column=int(columns[stats.worst_column]) if columns.size else None,
            allowed=comparison.allowed,
            passed=comparison.passed,
        )

    def records(self, configurations: Iterable[Configuration]) -> Iterator[ConfigurationSummary]:
        """Check each configuration as it is asked for, yielding its summary."""
        for configuration in configurations:
            yield self.check(configuration)

    def result(
        self,
        configurations: Sequence[ConfigurationSummary] = (),
        *,
        sweep_over: Sequence[Configuration] = (),
    ) -> FdCheckResult:
        """Everything checked so far; ``configurations``: the summaries the caller kept.

        With ``sweep_over``, the step sweep of ``--eps-sweep`` runs over those configurations.
        """
        robot, columns = self.robot, self.columns
        worst = self._accumulator.result()
        checks = [
            CheckSummary(
                "support-columns-zero",
                "analytic columns of joints that do not move the frame are exactly zero",
                bool(self._others.size),
                self._zero_columns.result(),
                note=f"{self._others.size} of {robot.nv} columns do not move the frame",
            )
        ]
        if self._identities is not None:
            checks.extend(
                self._identities.summaries(self.reference, int(columns.size), worst.configurations)
            )
        sweep = None
        if sweep_over:
            sweep = jacobian_fd_sweep(
                robot, self.frame, self.reference, sweep_over, analytic=self.analytic
            )
        return FdCheckResult(
            frame=self.frame,
            reference=self.reference,
            eps=self.eps,
            atol=self.atol,
            rtol=self.rtol,
            seed=self.seed,
            column_labels=tuple(robot.velocity_labels()),
            support_columns=tuple(int(c) for c in columns),
            worst=worst,
            worst_q=self._worst_q,
            configurations=tuple(configurations),
            checks=tuple(checks),
            cross_parser=self._cross.result() if self._cross is not None else None,
            eps_sweep=sweep,
            world_comparison=WORLD_COMPARISON if self.reference is Reference.WORLD else None,
            failing_allowed=self._failing_allowed,
        )


def fd_check(
    robot: Robot,
    frame: FrameRef,
    reference: Reference,
    configurations: Sequence[Configuration],
    *,
    eps: float = DEFAULT_EPS,
    atol: float = DEFAULT_ATOL,
    rtol: float = DEFAULT_RTOL,
    seed: int = 0,
    cross_parser: bool = False,
    extra_checks: bool = True,
    identity_limit: int | None = IDENTITY_CHECK_LIMIT,
    eps_sweep: bool = False,
    analytic: AnalyticJacobian | None = None,
    kernel: FiniteDifferenceKernel | None = None,
) -> FdCheckResult:
    """Compare ``frame``'s Jacobian with manifold central differences at every configuration.

    Args:
        robot: the loaded robot (its ``Data`` is reused).
        frame: the frame to check.
        reference: expression frame of the Jacobian (LOCAL, WORLD or LOCAL_WORLD_ALIGNED).
        configurations: where to check (Pinocchio ``q`` vectors with labels).
        eps: central-difference step along each tangent direction (rad or m).
        atol: absolute tolerance (Jacobian units: m/rad, m/m, rad/rad...).
        rtol: relative tolerance, times the configuration's ``max |J|``.
        seed: seed of the random joint velocities of the identity checks.
        cross_parser: also compare placements and FD Jacobians from yourdfpy.
        extra_checks: run the identity checks (J q̇, reference frames, dJ/dt, null space).
        identity_limit: run them at the first this-many configurations only (None: all).
        eps_sweep: also sweep the step from 1e-1 to 1e-10.
        analytic: the Jacobian under test (default: Pinocchio's).
        kernel: the finite-difference kernel (default: the frame's own).
    """
    checker = FdChecker(
        robot,
        frame,
        reference,
        eps=eps,
        atol=atol,
        rtol=rtol,
        seed=seed,
        cross_parser=cross_parser,
        extra_checks=extra_checks,
        identity_limit=identity_limit,
        analytic=analytic,
        kernel=kernel,
    )
    records = [checker.check(configuration) for configuration in configurations]
    return checker.result(records, sweep_over=configurations if eps_sweep else ())
