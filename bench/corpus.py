"""``jacob check`` over every URDF of example-robot-data in one process with ``--jobs 2``."""

from __future__ import annotations

from common import JACOB, ROBOTS, Row, measure_processes, mebibytes, milliseconds

TARGET_SECONDS = 60.0


def urdfs(limit: int | None = None) -> list[str]:
    """example-robot-data's URDF files, sorted; with ``limit``, that many of the smallest."""
    paths = sorted(ROBOTS.rglob("*.urdf"))
    if limit is not None:
        paths = sorted(paths, key=lambda path: path.stat().st_size)[:limit]
    return [str(path) for path in paths]


def run(repetitions: int, limit: int | None, jobs: int = 2) -> list[Row]:
    """Whole corpus, and the first file alone: the per-file cost after the start-up."""
    files = urdfs(limit)
    check = [JACOB, "check", "--jobs", str(jobs), "--format", "json", "--no-config"]
    samples = measure_processes(
        {"one file": [*check, files[0]], "corpus": [*check, *files]}, repetitions
    )
    one, corpus = samples["one file"], samples["corpus"]
    per_file = (corpus.median - one.median) / max(len(files) - 1, 1)
    return [
        Row(
            f"jacob check, 1 file ({files[0].rsplit('/', 1)[-1]})",
            milliseconds(one.median),
            memory=mebibytes(one.peak_kib),
        ),
        Row(
            f"jacob check, {len(files)} files, --jobs {jobs}",
            f"{corpus.median:.1f} s",
            target=f"<= {TARGET_SECONDS:.0f} s",
            ok=corpus.median <= TARGET_SECONDS,
            memory=mebibytes(corpus.peak_kib),
        ),
        Row("  per further file (wall, after the first)", milliseconds(per_file)),
    ]
