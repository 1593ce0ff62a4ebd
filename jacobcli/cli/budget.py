"""Process-wide wall-clock and memory budgets for every jacob command.

Every command loads an untrusted robot description and computes on it, so every command runs
inside a budget: a wall-clock limit (``signal.setitimer`` + ``SIGALRM``, raised as an exception
in the main thread) and an address-space limit (``RLIMIT_AS`` soft limit, so an allocation fails
with ``MemoryError`` instead of the machine swapping). Either one, when hit, becomes a
:class:`~jacobcli.errors.ResourceLimitError` naming it (``time_limit``, ``memory_limit``) and
exit code 2.

Configured with the global options ``--time-limit SECONDS`` and ``--memory-limit MiB`` (taken
out of the argument list before Typer sees it, like ``--debug``, so they work anywhere on the
command line) or the environment variables ``JACOB_TIME_LIMIT`` and ``JACOB_MEMORY_LIMIT``; ``0``
disables a limit. The memory limit never raises an existing lower limit (a ``prlimit`` or a CI
runner's), and both are restored when the command returns, so :func:`enforced` can wrap
in-process calls of :func:`jacobcli.cli.main.main` in tests.

The time limit is checked between Python bytecodes: a single native call (one Pinocchio or lxml
call) is not interrupted, but every native call jacob makes is bounded by the input caps of
:class:`jacobcli.loading.limits.InputLimits`.
"""

from __future__ import annotations

import contextlib
import os
import resource
import signal
import threading
import time
from collections.abc import Iterator, Mapping, Sequence
from types import FrameType
from typing import NamedTuple

from jacobcli import bounds
from jacobcli.errors import ResourceLimitError, UsageError

MIB = 1024 * 1024
DEFAULT_TIME_LIMIT_SECONDS = 300.0
DEFAULT_MEMORY_LIMIT_MIB = 4096
TIME_OPTION = "--time-limit"
MEMORY_OPTION = "--memory-limit"
TIME_ENV = "JACOB_TIME_LIMIT"
MEMORY_ENV = "JACOB_MEMORY_LIMIT"
ALARM_REPEAT_SECONDS = 1.0
PER_FILE_BUDGET_COMMANDS = ("check",)
"""Batch commands whose default wall clock is per file (``--file-timeout``), not per process."""
MIN_MEMORY_LIMIT_MIB = bounds.MIN_MEMORY_LIMIT_MIB


class Budget(NamedTuple):
    """Limits for one jacob run.

    Attributes:
        time_seconds: Wall-clock seconds for the whole command (0: unlimited).
        memory_mib: Address space of the process in MiB (0: unlimited).
    """

    time_seconds: float = DEFAULT_TIME_LIMIT_SECONDS
    memory_mib: int = DEFAULT_MEMORY_LIMIT_MIB

    def time_exceeded(self) -> ResourceLimitError:
        """The error raised when the wall-clock budget runs out (naming the noted input)."""
        what = f"jacob ran longer than {self.time_seconds:g} s"
        return _exceeded("time_limit", what, f"{TIME_OPTION} SECONDS", TIME_ENV)

    def memory_exceeded(self) -> ResourceLimitError:
        """The error raised when an allocation fails under the memory budget."""
        what = f"jacob needed more than {self.memory_mib} MiB of memory"
        return _exceeded("memory_limit", what, f"{MEMORY_OPTION} MiB", MEMORY_ENV)


def _exceeded(limit: str, what: str, option: str, variable: str) -> ResourceLimitError:
    """A budget error saying what ran out and how to raise the limit, naming the noted input."""
    message = f"{what}; raise it with {option} or {variable} (0 disables it)"
    return ResourceLimitError(limit, message, file=_noted_input.get("location"))


_noted_input: dict[str, str] = {}
"""The input of the running command, for budget errors (cleared by :func:`enforced`)."""


def note_input(location: str) -> None:
    """Record the robot file the command works on, so a budget error can name it."""
    _noted_input["location"] = location


def split_budget_arguments(
    args: Sequence[str], environ: Mapping[str, str] | None = None
) -> tuple[list[str], Budget]:
    """Take ``--time-limit``/``--memory-limit`` out of ``args`` and return the rest and the budget.

    Options win over ``JACOB_TIME_LIMIT``/``JACOB_MEMORY_LIMIT``, which win over the defaults.
    ``jacob check`` has no process-wide default time limit: it budgets each file instead.
    Both ``--time-limit 30`` and ``--time-limit=30`` are accepted; arguments after ``--`` are
    left alone.

    Raises:
        UsageError: A value is missing or outside :data:`jacobcli.bounds.TIME_LIMIT` /
            :data:`jacobcli.bounds.MEMORY_LIMIT_MIB` (naming the option or variable).
    """
    environ = os.environ if environ is None else environ
    values: dict[str, str] = {}
    for variable in (TIME_ENV, MEMORY_ENV):
        if environ.get(variable, "").strip():
            values[variable] = environ[variable]
    rest: list[str] = []
    items = iter(args)
    for item in items:
        if item == "--":
            rest.append(item)
            rest.extend(items)
            break
        name, equals, value = item.partition("=")
        if name not in (TIME_OPTION, MEMORY_OPTION):
            rest.append(item)
            continue
        if not equals:
            value = next(items, "")
            if not value or value.startswith("--"):
                raise UsageError(f"{name} needs a value")
        values[name] = value
    command = next((item for item in rest if not item.startswith("-")), "")
    default_time = 0.0 if command in PER_FILE_BUDGET_COMMANDS else DEFAULT_TIME_LIMIT_SECONDS
    time_seconds = _checked(bounds.TIME_LIMIT, TIME_OPTION, TIME_ENV, values, default_time)
    memory = _checked(
        bounds.MEMORY_LIMIT_MIB, MEMORY_OPTION, MEMORY_ENV, values, DEFAULT_MEMORY_LIMIT_MIB
    )
    return rest, Budget(time_seconds=float(time_seconds), memory_mib=int(memory))


def _checked(
    bound: bounds.Bound, option: str, variable: str, values: Mapping[str, str], default: float
) -> float:
    """The value of ``option`` (else ``variable``, else ``default``), checked against ``bound``."""
    if option in values:
        return float(bound.check(values[option], option))
    if variable in values:
        return float(bound.check(values[variable], variable))
    return default


@contextlib.contextmanager
def enforced(budget: Budget) -> Iterator[None]:
    """Run the body under ``budget``; restore the previous timer and memory limit afterwards.

    Raises:
        ResourceLimitError: ``time_limit`` when the alarm fires, ``memory_limit`` when the body
            raises ``MemoryError`` (or cannot map a shared library).
    """
    _noted_input.clear()
    with _memory_limit(budget.memory_mib), _alarm(budget):
        try:
            yield
        except MemoryError:
            raise budget.memory_exceeded() from None
        except ImportError as error:
            if budget.memory_mib and _MAP_FAILURE in str(error):  # no room to load a library
                raise budget.memory_exceeded() from None
            raise


_MAP_FAILURE = "failed to map segment"


@contextlib.contextmanager
def _memory_limit(mib: int) -> Iterator[None]:
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    wanted = mib * MIB
    lower = [limit for limit in (soft, hard) if limit != resource.RLIM_INFINITY]
    if mib == 0 or (lower and min(lower) <= wanted):
        yield  # unlimited, or an outer limit is already at least as tight
        return
    resource.setrlimit(resource.RLIMIT_AS, (wanted, hard))
    try:
        yield
    finally:
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))


@contextlib.contextmanager
def _alarm(budget: Budget) -> Iterator[None]:
    if budget.time_seconds == 0 or threading.current_thread() is not threading.main_thread():
        yield  # signal handlers can only be installed from the main thread
        return

    def on_alarm(signum: int, frame: FrameType | None) -> None:
        raise budget.time_exceeded()

    started = time.monotonic()
    previous_handler = signal.signal(signal.SIGALRM, on_alarm)
    previous_delay, previous_interval = 0.0, 0.0
    try:
        # Armed inside the try: a limit so short that the alarm fires before the next bytecode
        # must still reach the finally below, or the repeating timer would outlive the command.
        # Re-fire every second: code that swallows the first exception still cannot run on.
        previous_delay, previous_interval = signal.setitimer(
            signal.ITIMER_REAL, budget.time_seconds, ALARM_REPEAT_SECONDS
        )
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous_handler)
        if previous_delay > 0:  # an outer timer (pytest-timeout, say) keeps running
            remaining = max(previous_delay - (time.monotonic() - started), 0.001)
            signal.setitimer(signal.ITIMER_REAL, remaining, previous_interval)
