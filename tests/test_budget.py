"""The process-wide time and memory budget of every jacob command."""

from __future__ import annotations

import resource
import signal

import pytest
from conftest import SAMPLES

from jacobcli.cli.budget import (
    DEFAULT_MEMORY_LIMIT_MIB,
    DEFAULT_TIME_LIMIT_SECONDS,
    MIB,
    Budget,
    enforced,
    split_budget_arguments,
)
from jacobcli.errors import ResourceLimitError, UsageError


def test_options_are_taken_out_anywhere_and_win_over_the_environment() -> None:
    """``--time-limit 5`` and ``--memory-limit=512`` anywhere; the rest is left for Typer."""
    environ = {"JACOB_TIME_LIMIT": "9", "JACOB_MEMORY_LIMIT": "1024"}
    rest, budget = split_budget_arguments(
        ["inspect", "--time-limit", "5", "a.urdf", "--memory-limit=512", "--", "--time-limit"],
        environ,
    )
    assert rest == ["inspect", "a.urdf", "--", "--time-limit"]
    assert budget == Budget(time_seconds=5.0, memory_mib=512)
    assert split_budget_arguments(["x"], environ)[1] == Budget(9.0, 1024)
    assert split_budget_arguments(["x"], {})[1] == Budget(
        DEFAULT_TIME_LIMIT_SECONDS, DEFAULT_MEMORY_LIMIT_MIB
    )


@pytest.mark.parametrize(
    "args",
    [
        ["--time-limit"],
        ["--time-limit", "--json"],
        ["--time-limit", "soon"],
        ["--time-limit=-1"],
        ["--time-limit=nan"],
        ["--memory-limit=1.5"],
        ["--memory-limit=100"],
    ],
)
def test_bad_values_are_usage_errors(args: list[str]) -> None:
    """Missing, non-numeric, negative, non-finite and too small values are refused."""
    with pytest.raises(UsageError):
        split_budget_arguments(args, {})


def test_time_limit_raises_by_name_and_restores_the_alarm() -> None:
    """A busy loop ends with ``time_limit``; the previous SIGALRM handler is back afterwards."""
    before = signal.getsignal(signal.SIGALRM)
    with pytest.raises(ResourceLimitError) as raised, enforced(Budget(0.05, 0)):
        while True:
            pass
    assert raised.value.limit == "time_limit"
    assert signal.getsignal(signal.SIGALRM) is before
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)


def test_a_swallowed_time_limit_fires_again() -> None:
    """Code that catches the first alarm cannot run on: the alarm repeats."""
    caught = 0
    with pytest.raises(ResourceLimitError), enforced(Budget(0.05, 0)):
        while True:
            try:
                while True:
                    pass
            except ResourceLimitError:
                caught += 1
                if caught > 1:
                    raise
    assert caught == 2


def _address_space_mib() -> int:
    with open("/proc/self/status", encoding="ascii") as status:
        for line in status:
            if line.startswith("VmSize:"):
                return int(line.split()[1]) // 1024
    raise AssertionError("no VmSize")


def test_memory_limit_turns_memory_error_into_a_named_limit() -> None:
    """An allocation beyond the budget is ``memory_limit``; the old rlimit is restored."""
    before = resource.getrlimit(resource.RLIMIT_AS)
    budget = Budget(0, _address_space_mib() + 300)
    with pytest.raises(ResourceLimitError) as raised, enforced(budget):
        bytearray(2048 * MIB)
    assert raised.value.limit == "memory_limit"
    assert resource.getrlimit(resource.RLIMIT_AS) == before


def test_memory_limit_never_raises_a_tighter_outer_limit() -> None:
    """Under a lower soft limit (a prlimit, a CI runner) the budget leaves it alone."""
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    outer = (_address_space_mib() + 500) * MIB
    resource.setrlimit(resource.RLIMIT_AS, (outer, hard))
    try:
        with enforced(Budget(0, DEFAULT_MEMORY_LIMIT_MIB * 1024)):
            assert resource.getrlimit(resource.RLIMIT_AS)[0] == outer
    finally:
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))


def test_cli_reports_the_budget_as_exit_2(jacob) -> None:
    """Through ``main``: a one-line ``time_limit`` error and exit code 2."""
    run = jacob(["--time-limit", "0.000001", "inspect", str(SAMPLES / "planar_2r.urdf")])
    assert run.code == 2
    assert run.stderr.strip().splitlines()[-1].endswith("(limit: time_limit)")


def test_check_budgets_time_per_file_not_per_process() -> None:
    """A batch ``check`` may run longer than one file's budget; an explicit limit still applies."""
    _, budget = split_budget_arguments(["check", "robots/"], environ={})
    assert budget.time_seconds == 0
    _, budget = split_budget_arguments(["inspect", "robot.urdf"], environ={})
    assert budget.time_seconds == DEFAULT_TIME_LIMIT_SECONDS
    _, budget = split_budget_arguments(["check", "--time-limit", "7", "robots/"], environ={})
    assert budget.time_seconds == 7
