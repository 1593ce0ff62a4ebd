"""``check --baseline`` / ``--write-baseline`` / ``--statistics``: adopting on a legacy repo.

The baseline itself (entries, fingerprints, matching) is :mod:`jacobcli.checks.baseline`;
this module checks the options before the run and writes or applies the baseline after it.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path

from jacobcli.checks.baseline import (
    BaselineEntry,
    apply_baseline,
    baseline_entries,
    baseline_text,
    load_baseline,
)
from jacobcli.checks.report import CheckReport
from jacobcli.errors import UsageError
from jacobcli.output.text import one_line

STATISTICS_FORMATS = ("table", "concise", "json")
"""The formats ``--statistics`` writes (the others are one document per finding)."""


def check_options(
    baseline: Path | None, write: Path | None, statistics: bool, output_format: str
) -> tuple[BaselineEntry, ...]:
    """Refuse conflicting options and read ``--baseline`` before any file is checked."""
    if baseline is not None and write is not None:
        raise UsageError(
            "--baseline and --write-baseline are exclusive: write the baseline once, then "
            "check with it"
        )
    if statistics and output_format not in STATISTICS_FORMATS:
        raise UsageError(
            f"--statistics writes {', '.join(STATISTICS_FORMATS)}, not --format {output_format}"
        )
    if write is not None and not write.parent.is_dir():
        raise UsageError(f"--write-baseline {write}: no directory {write.parent} to write it in")
    return load_baseline(baseline) if baseline is not None else ()


def check_baseline_target(write: Path | None, inputs: Sequence[str]) -> None:
    """Refuse, before checking, a ``--write-baseline`` path that is an input or a device."""
    if write is not None:
        from jacobcli.output.files import check_target

        check_target(write, inputs)


def adopted(
    report: CheckReport,
    baseline: Path | None,
    entries: Sequence[BaselineEntry],
    write: Path | None,
    inputs: Sequence[str],
    quiet: bool,
) -> CheckReport:
    """``report`` with the baseline applied; ``--write-baseline`` writes it first (so every
    current finding is accepted in this run too)."""
    if write is not None:
        from jacobcli.output.files import write_file

        written = baseline_entries(report, write)
        write_file(write, baseline_text(written), inputs, what="the baseline")
        if not quiet:
            sys.stderr.write(
                f"jacob: wrote {len(written)} finding{'' if len(written) == 1 else 's'} "
                f"to the baseline {one_line(write)}\n"
            )
        return apply_baseline(report, written, write)
    if baseline is not None:
        return apply_baseline(report, entries, baseline)
    return report
