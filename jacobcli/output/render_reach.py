"""Rich and JSON rendering of ``jacob inspect --reach``."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from jacobcli.commands.reach import ReachReport
from jacobcli.output.tables import number, vector
from jacobcli.output.text import safe

if TYPE_CHECKING:
    from rich.console import Console


def reach_json(report: ReachReport) -> dict[str, Any]:
    """The ``reach`` block: distances (m) from the root link, percentiles, bounding box."""
    s = report.summary
    return {
        "frame": report.frame.name,
        "base": report.base,
        "samples": s.samples,
        "seed": report.seed,
        "max_distance": s.maximum,
        "min_distance": s.minimum,
        "mean_distance": s.mean,
        "percentiles": [{"percentile": p, "distance": d} for p, d in s.percentiles],
        "farthest_q": report.farthest_q,
        "bounding_box": {"min": s.box_min, "max": s.box_max, "expressed_in": report.base},
        "windowed_joints": list(report.windowed_joints),
    }


def render_reach(console: Console, report: ReachReport) -> None:
    """The reach summary: max distance, percentiles and bounding box."""
    from rich.table import Table

    s = report.summary
    console.print(
        f"\n[bold]Reach[/bold] of {safe(report.frame.name)} from {safe(report.base)} over "
        f"{s.samples} seeded samples (seed {report.seed}): max {number(s.maximum, 5)} m, "
        f"mean {number(s.mean, 5)} m, min {number(s.minimum, 5)} m"
    )
    console.print(f"  farthest at q = {vector(report.farthest_q, 5)}")
    table = Table(title="Distance percentiles (m)", header_style="bold")
    for p, _ in s.percentiles:
        table.add_column(f"p{number(p)}", justify="right")
    table.add_row(*(number(d, 5) for _, d in s.percentiles))
    console.print(table)
    box = ", ".join(
        f"{axis} [{number(float(lo), 5)}, {number(float(hi), 5)}]"
        for axis, lo, hi in zip("xyz", s.box_min, s.box_max, strict=True)
    )
    console.print(f"  bounding box in {safe(report.base)} (m): {box}")
