"""Shared bench helpers: timed child processes with their peak memory, medians and the table."""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
PYTHON = sys.executable
JACOB = str(Path(PYTHON).with_name("jacob"))
ROBOTS = next(
    Path(sys.prefix).glob("lib/python*/site-packages/cmeel.prefix/share/example-robot-data/robots"),
    Path("example-robot-data-not-installed"),
)
PANDA = ROBOTS / "panda_description/urdf/panda.urdf"
PANDA_FRAME = "panda_hand"
TIAGO_DUAL = ROBOTS / "tiago_description/robots/tiago_dual.urdf"
TIAGO_TOOL = "arm_left_tool_link"
TIME = Path("/usr/bin/time")


@dataclass
class Sample:
    """Repeated measurements of one command (seconds) and its peak resident memory (KiB)."""

    seconds: list[float] = field(default_factory=list)
    peak_kib: int = 0

    @property
    def median(self) -> float:
        """Median wall time in seconds."""
        return statistics.median(self.seconds)


def run_child(argv: Sequence[str], env: dict[str, str] | None = None) -> tuple[float, int, int]:
    """Run ``argv`` to completion, output discarded: (wall seconds, peak RSS KiB, exit code).

    The peak comes from ``/usr/bin/time -f %M`` when installed: a child forked from this process
    would otherwise report this process's own RSS at the fork (``ru_maxrss`` includes it).
    """
    with tempfile.NamedTemporaryFile("r") as peak_file:
        wrapped = list(argv)
        if TIME.exists():
            wrapped = [str(TIME), "-f", "%M", "-o", peak_file.name, *wrapped]
        start = time.perf_counter()
        child = subprocess.Popen(
            wrapped, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env, cwd=REPO
        )
        _, status, usage = os.wait4(child.pid, 0)
        elapsed = time.perf_counter() - start
        child.returncode = os.waitstatus_to_exitcode(status)
        reported = peak_file.read().split()
    peak = int(reported[-1]) if reported and reported[-1].isdigit() else int(usage.ru_maxrss)
    return elapsed, peak, child.returncode


def measure_processes(
    commands: dict[str, Sequence[str]],
    repetitions: int,
    env: dict[str, str] | None = None,
    usage_errors: frozenset[str] = frozenset(),
) -> dict[str, Sample]:
    """Time every command ``repetitions`` times, interleaved so machine load hits all alike.

    A command must exit 0 or 1 (findings), or 2 if it is named in ``usage_errors``.
    """
    samples = {name: Sample() for name in commands}
    for _ in range(repetitions):
        for name, argv in commands.items():
            seconds, peak, code = run_child(argv, env)
            if code not in (0, 1) and not (code == 2 and name in usage_errors):
                raise RuntimeError(f"{name}: exit {code}: {' '.join(argv)}")
            samples[name].seconds.append(seconds)
            samples[name].peak_kib = max(samples[name].peak_kib, peak)
    return samples


def per_call(
    functions: dict[str, tuple[Callable[[], object], int]], repetitions: int
) -> dict[str, float]:
    """Median seconds per call of each ``name: (function, calls per round)``, rounds interleaved."""
    rounds: dict[str, list[float]] = {name: [] for name in functions}
    for _ in range(repetitions):
        for name, (function, calls) in functions.items():
            start = time.perf_counter()
            for _ in range(calls):
                function()
            rounds[name].append((time.perf_counter() - start) / calls)
    return {name: statistics.median(values) for name, values in rounds.items()}


@dataclass(frozen=True)
class Row:
    """One line of the report: a measurement, its anchor, and the target it is judged by."""

    name: str
    value: str
    anchor: str = ""
    ratio: float | None = None
    target: str = ""
    ok: bool | None = None
    memory: str = ""


def milliseconds(seconds: float) -> str:
    """``12.3 ms``."""
    return f"{seconds * 1e3:.1f} ms"


def microseconds(seconds: float) -> str:
    """``45.6 us``."""
    return f"{seconds * 1e6:.1f} us"


def mebibytes(kib: int) -> str:
    """``75.3 MiB``."""
    return f"{kib / 1024:.1f} MiB"


def print_table(title: str, rows: Sequence[Row], out=sys.stdout) -> None:
    """A plain-text table (no rich: the bench measures jacob, not its own imports)."""
    headers = ("measurement", "median", "anchor", "ratio", "target", "ok", "peak RSS")
    cells = [
        (
            row.name,
            row.value,
            row.anchor,
            "" if row.ratio is None else f"{row.ratio:.2f}x",
            row.target,
            "" if row.ok is None else ("yes" if row.ok else "NO"),
            row.memory,
        )
        for row in rows
    ]
    widths = [max(len(h), *(len(c[i]) for c in cells)) for i, h in enumerate(headers)]
    out.write(f"\n{title}\n")
    out.write("| " + " | ".join(h.ljust(w) for h, w in zip(headers, widths, strict=True)) + " |\n")
    out.write("|" + "|".join("-" * (w + 2) for w in widths) + "|\n")
    for cell in cells:
        out.write("| " + " | ".join(c.ljust(w) for c, w in zip(cell, widths, strict=True)) + " |\n")
    out.flush()
