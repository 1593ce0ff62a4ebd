"""A generated repository of 1,000 descriptions (issue 16): time linear in files, memory flat.

The example-robot-data URDFs are copied round-robin into a temporary tree (``robot_0001/``...)
until it holds ``count`` files; ``jacob check --jobs 2`` runs on a quarter of it and on all of
it. Targets: the time per file of the whole at most 1.2x that of the quarter, and the peak RSS
(the largest process: parent or one worker) at most 16 MiB above it.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from common import Row, measure_processes, mebibytes
from corpus import check_command, urdfs

PER_FILE_RATIO = 1.2
MEMORY_GROWTH_MIB = 16.0


def repository(root: Path, count: int) -> list[str]:
    """``count`` copies of the corpus's URDFs under ``root``, one directory per copy."""
    corpus = urdfs()
    files = []
    for index in range(count):
        source = Path(corpus[index % len(corpus)])
        target = root / f"robot_{index:04d}" / source.name
        target.parent.mkdir()
        shutil.copyfile(source, target)
        files.append(str(target))
    return files


def run(repetitions: int, count: int) -> list[Row]:
    """The quarter and the whole repository, interleaved."""
    with tempfile.TemporaryDirectory(prefix="jacob-bench-") as folder:
        files = repository(Path(folder), count)
        quarter = files[: max(count // 4, 1)]
        samples = measure_processes(
            {"quarter": check_command(quarter, 2), "whole": check_command(files, 2)},
            repetitions,
        )
    part, whole = samples["quarter"], samples["whole"]
    per_part, per_whole = part.median / len(quarter), whole.median / len(files)
    growth = (whole.peak_kib - part.peak_kib) / 1024
    return [
        Row(
            f"jacob check --jobs 2, {len(quarter)} generated files",
            f"{part.median:.1f} s",
            memory=mebibytes(part.peak_kib),
        ),
        Row(
            f"jacob check --jobs 2, {len(files)} generated files ({per_whole * 1e3:.0f} ms a file)",
            f"{whole.median:.1f} s",
            anchor=f"{len(quarter)} files, per file",
            ratio=per_whole / per_part,
            target=f"<= {PER_FILE_RATIO}x",
            ok=per_whole / per_part <= PER_FILE_RATIO,
            memory=mebibytes(whole.peak_kib),
        ),
        Row(
            "  peak RSS growth, quarter to whole",
            f"{growth:.1f} MiB",
            target=f"<= {MEMORY_GROWTH_MIB:.0f} MiB",
            ok=growth <= MEMORY_GROWTH_MIB,
        ),
    ]
