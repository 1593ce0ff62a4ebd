"""Whole-process start-up: jacob's commands against ``python -c 'import typer|pinocchio'``."""

from __future__ import annotations

from common import (
    JACOB,
    PANDA,
    PANDA_FRAME,
    PYTHON,
    TIAGO_DUAL,
    TIAGO_TOOL,
    Row,
    Sample,
    measure_processes,
    mebibytes,
    milliseconds,
)

ANCHORS = {
    "python -c pass": [PYTHON, "-c", "pass"],
    "import typer": [PYTHON, "-c", "import typer"],
    "import pinocchio": [PYTHON, "-c", "import pinocchio"],
    "import typer, rich, pinocchio": [PYTHON, "-c", "import typer, rich, pinocchio"],
    "the same, garbage collection off": [
        PYTHON,
        "-c",
        "import gc; gc.disable(); import typer, rich, pinocchio",
    ],
}
"""The last anchor shows what jacob's start-up gains from pausing the cyclic collector
(:mod:`jacobcli.cli.collector`) on the imports alone; the targets are against ``import
pinocchio`` as Python runs it by default."""
USAGE_ERROR = "jacob inspect --bogus (usage error)"
LIGHT = {
    "jacob --help": [JACOB, "--help"],
    "jacob --version": [JACOB, "--version"],
    USAGE_ERROR: [JACOB, "inspect", "--bogus"],
}
_PANDA = [str(PANDA), "-f", PANDA_FRAME, "--json"]
PINOCCHIO_ONLY = {
    "jacob inspect panda": [JACOB, "inspect", *_PANDA],
    "jacob svd panda": [JACOB, "svd", *_PANDA],
    "jacob ik-step panda": [JACOB, "ik-step", *_PANDA, "--twist", "0 0 0.05 0 0 0"],
    "jacob torque panda": [JACOB, "torque", *_PANDA, "--wrench", "0,0,-10,0,0,0"],
    "jacob fd-check panda (25 configurations)": [JACOB, "fd-check", *_PANDA],
    "jacob fd-check panda --samples 0 (1 configuration)": [
        JACOB,
        "fd-check",
        *_PANDA,
        "--samples",
        "0",
    ],
}
MAX_LIGHT_RATIO = 1.5
MAX_COMMAND_RATIO = 1.3
MAX_COMMAND_KIB = 100 * 1024
MAX_TIAGO_SECONDS = 1.0


def tiago_fd_check(configurations: int) -> list[str]:
    """``jacob fd-check`` on Tiago dual's left arm tool at neutral + random configurations."""
    return [
        JACOB,
        "fd-check",
        str(TIAGO_DUAL),
        "-f",
        TIAGO_TOOL,
        "--samples",
        str(configurations - 1),
        "--json",
    ]


def _row(name: str, sample: Sample, anchor: str = "", base: Sample | None = None) -> Row:
    return Row(
        name=name,
        value=milliseconds(sample.median),
        anchor=anchor,
        ratio=sample.median / base.median if base else None,
        memory=mebibytes(sample.peak_kib),
    )


def run(repetitions: int, tiago_configurations: int, env: dict[str, str] | None) -> list[Row]:
    """Measure everything interleaved; rows judged against their targets."""
    tiago_name = f"jacob fd-check tiago dual ({tiago_configurations} configurations)"
    commands = {
        **ANCHORS,
        **LIGHT,
        **PINOCCHIO_ONLY,
        tiago_name: tiago_fd_check(tiago_configurations),
    }
    samples = measure_processes(commands, repetitions, env, frozenset({USAGE_ERROR}))
    typer_anchor, pin_anchor = samples["import typer"], samples["import pinocchio"]
    rows = [_row(name, samples[name]) for name in ANCHORS]
    for name in LIGHT:
        row = _row(name, samples[name], "import typer", typer_anchor)
        rows.append(
            Row(
                **{
                    **row.__dict__,
                    "target": f"<= {MAX_LIGHT_RATIO}x",
                    "ok": row.ratio <= MAX_LIGHT_RATIO,
                }
            )
        )
    for name in PINOCCHIO_ONLY:
        row = _row(name, samples[name], "import pinocchio", pin_anchor)
        ok = row.ratio <= MAX_COMMAND_RATIO and samples[name].peak_kib <= MAX_COMMAND_KIB
        rows.append(
            Row(**{**row.__dict__, "target": f"<= {MAX_COMMAND_RATIO}x, <= 100 MiB", "ok": ok})
        )
    tiago = _row(tiago_name, samples[tiago_name], "import pinocchio", pin_anchor)
    ok = samples[tiago_name].median <= MAX_TIAGO_SECONDS
    rows.append(Row(**{**tiago.__dict__, "target": "<= 1 s", "ok": ok}))
    return rows
