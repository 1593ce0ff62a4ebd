"""The benchmark suite still runs (quick mode: one repetition, a few configurations; ~5 s).

Nothing here asserts a time: CI machines are noisy. It checks the tables come out.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from conftest import hang_guard

pytestmark = pytest.mark.bench

BENCH = Path(__file__).resolve().parents[1] / "bench" / "run.py"


def test_bench_runs_in_quick_mode() -> None:
    done = subprocess.run(
        [sys.executable, str(BENCH), "--quick"],
        capture_output=True,
        text=True,
        timeout=hang_guard(600),
    )
    assert done.returncode == 0, done.stderr[-2000:]
    for title in (
        "Start-up and whole commands",
        "Finite-difference check, per configuration",
        "Python API Jacobians, per configuration",
        "Batch --q-file",
        "jacob check over example-robot-data",
        "jacob check on one file",
        "A generated repository",
    ):
        assert title in done.stdout
    assert "import pinocchio" in done.stdout
    assert "jacob fd-check tiago dual" in done.stdout
    assert "--samples 0" in done.stdout and "FramesFiniteDifference" in done.stdout
    assert "peak RSS growth (json)" in done.stdout and "MiB" in done.stdout
    assert "--jobs 1" in done.stdout and "pre-commit hook" in done.stdout
    assert "UR5e" in done.stdout and "generated files" in done.stdout
