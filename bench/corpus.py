"""``jacob check`` over every URDF of example-robot-data, ``--jobs 2`` and ``--jobs 1`` (issue 16).

Anchor: ``python -c "import pinocchio"`` in the same rounds. Targets: the whole corpus with
every rule at ``--jobs 2`` in at most 12x the anchor, and ``--jobs 2`` at least 1.7x faster
than ``--jobs 1`` on this machine's two cores.
"""

from __future__ import annotations

from common import JACOB, PYTHON, ROBOTS, Row, measure_processes, mebibytes, milliseconds

CORPUS_RATIO = 12.0
JOBS_SPEEDUP = 1.7


def urdfs(limit: int | None = None) -> list[str]:
    """example-robot-data's URDF files, sorted; with ``limit``, that many of the smallest."""
    paths = sorted(ROBOTS.rglob("*.urdf"))
    if limit is not None:
        paths = sorted(paths, key=lambda path: path.stat().st_size)[:limit]
    return [str(path) for path in paths]


def check_command(files: list[str], jobs: int) -> list[str]:
    """``jacob check`` of ``files``, every rule, JSON to /dev/null, no configuration file."""
    return [JACOB, "check", "--jobs", str(jobs), "--format", "json", "--no-config", "--", *files]


def run(repetitions: int, limit: int | None) -> list[Row]:
    """Corpus at two worker counts and the first file alone, next to ``import pinocchio``."""
    files = urdfs(limit)
    samples = measure_processes(
        {
            "import pinocchio": [PYTHON, "-c", "import pinocchio"],
            "one file": check_command(files[:1], 2),
            "jobs 2": check_command(files, 2),
            "jobs 1": check_command(files, 1),
        },
        repetitions,
    )
    anchor, one = samples["import pinocchio"], samples["one file"]
    two, single = samples["jobs 2"], samples["jobs 1"]
    per_file = (two.median - one.median) / max(len(files) - 1, 1)
    ratio = two.median / anchor.median
    speedup = single.median / two.median
    return [
        Row("python -c 'import pinocchio'", milliseconds(anchor.median)),
        Row(
            f"jacob check, 1 file ({files[0].rsplit('/', 1)[-1]})",
            milliseconds(one.median),
            anchor="import pinocchio",
            ratio=one.median / anchor.median,
            memory=mebibytes(one.peak_kib),
        ),
        Row(
            f"jacob check, {len(files)} files, every rule, --jobs 2",
            f"{two.median:.2f} s",
            anchor="import pinocchio",
            ratio=ratio,
            target=f"<= {CORPUS_RATIO:.0f}x",
            ok=ratio <= CORPUS_RATIO,
            memory=mebibytes(two.peak_kib),
        ),
        Row(
            f"the same, --jobs 1 (speed-up of --jobs 2: {speedup:.2f}x)",
            f"{single.median:.2f} s",
            anchor="--jobs 2",
            ratio=single.median / two.median,
            target=f">= {JOBS_SPEEDUP}x",
            ok=speedup >= JOBS_SPEEDUP,
            memory=mebibytes(single.peak_kib),
        ),
        Row("  per further file (wall, --jobs 2, after the first)", milliseconds(per_file)),
    ]
