"""Batch inputs: ``jacob fd-check --q-file`` with N configurations on Tiago dual; linearity, RSS.

The JSON output streams one record per configuration and the table keeps only worst cases, so
peak memory must not grow with N beyond the configurations themselves (the ``.npy`` input):
the growth from the smaller to the larger file is judged against that.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
from common import JACOB, TIAGO_DUAL, TIAGO_TOOL, Row, measure_processes, mebibytes, milliseconds

from jacobcli.kinematics.configuration import random_configuration, sampling_plan
from jacobcli.loading.loader import LoadOptions, load_robot

MAX_GROWTH_KIB = 16 * 1024
"""Peak RSS growth allowed from the smaller to the larger batch, beyond the larger input."""


def write_q_file(count: int, directory: Path, robot: object | None = None) -> Path:
    """``count`` seeded random Tiago dual configurations inside the limits, as ``.npy``."""
    robot = robot or load_robot(LoadOptions(location=str(TIAGO_DUAL)))
    rng = np.random.default_rng(1)
    plan = sampling_plan(robot)
    path = directory / f"tiago_dual_{count}.npy"
    np.save(path, np.array([random_configuration(robot, rng, plan) for _ in range(count)]))
    return path


def run(repetitions: int, counts: tuple[int, int]) -> list[Row]:
    """Time and peak RSS for the smaller and the larger file; per-configuration cost of each."""
    small, large = counts
    robot = load_robot(LoadOptions(location=str(TIAGO_DUAL)))
    with tempfile.TemporaryDirectory() as tmp:
        commands = {}
        sizes = {}
        for count in counts:
            q_file = write_q_file(count, Path(tmp), robot)
            sizes[count] = q_file.stat().st_size // 1024
            base = [JACOB, "fd-check", str(TIAGO_DUAL), "-f", TIAGO_TOOL, "--q-file", str(q_file)]
            commands[f"{count} json"] = [*base, "--json"]
            commands[f"{count} table"] = base
        samples = measure_processes(commands, repetitions)
    rows = []
    for output in ("json", "table"):
        a, b = samples[f"{small} {output}"], samples[f"{large} {output}"]
        marginal = (b.median - a.median) / (large - small)
        for count, sample in ((small, a), (large, b)):
            rows.append(
                Row(
                    f"fd-check tiago dual --q-file {count} ({output})",
                    milliseconds(sample.median),
                    memory=mebibytes(sample.peak_kib),
                )
            )
        rows.append(
            Row(
                f"  marginal cost per configuration ({output})",
                f"{marginal * 1e6:.0f} us",
                anchor=f"{small} -> {large}",
            )
        )
        growth = b.peak_kib - a.peak_kib
        allowed = sizes[large] + MAX_GROWTH_KIB
        rows.append(
            Row(
                f"  peak RSS growth ({output})",
                mebibytes(growth),
                anchor=f"{small} -> {large}",
                target=f"<= input {mebibytes(sizes[large])} + {mebibytes(MAX_GROWTH_KIB)}",
                ok=growth <= allowed,
            )
        )
    return rows
