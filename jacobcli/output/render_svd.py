"""Rich and JSON rendering of ``jacob svd``."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from jacobcli.commands.svd import SvdEvaluation, SvdReport, SvdStatistics
from jacobcli.output.jsonable import JsonStream, labelled_matrix, to_jsonable
from jacobcli.output.tables import key_value_table, matrix_table, number, vector
from jacobcli.output.text import safe

if TYPE_CHECKING:
    from rich.console import Console
    from rich.table import Table


def _sigma_labels(count: int) -> list[str]:
    return [f"s{i + 1}" for i in range(count)]


def _evaluation_json(report: SvdReport, e: SvdEvaluation) -> dict[str, Any]:
    sigmas = _sigma_labels(e.singular_values.size)
    return {
        "label": e.label,
        "q": e.q,
        "singular_values": e.singular_values,
        "rank_threshold": e.threshold,
        "rank": e.rank,
        "generic_rank": e.generic_rank,
        "rank_deficiency": e.rank_deficiency,
        "singular": e.singular,
        "condition_number": e.condition_number,
        "min_singular_value": e.min_singular_value,
        "manipulability": e.manipulability,
        "nullspace_dim": e.nullspace_dim,
        "left_vectors": labelled_matrix(e.left_vectors, report.task.labels, sigmas),
        "right_vectors": labelled_matrix(e.right_vectors, report.columns, sigmas),
        "lost_directions": labelled_matrix(
            e.lost_directions,
            report.task.labels,
            [f"lost{i + 1}" for i in range(e.lost_directions.shape[1])],
        ),
        "weakest_direction": _labelled(e.weakest_direction, report.task.labels),
        "weakest_joint_combination": _labelled(e.weakest_joints, report.columns),
    }


def _labelled(values: Any, labels: tuple[str, ...]) -> dict[str, float] | None:
    """``{label: value}`` (None stays None); repeated labels keep their first value."""
    if values is None:
        return None
    pairs: dict[str, float] = {}
    for label, value in zip(labels, values, strict=True):
        pairs.setdefault(label, float(value))
    return pairs


def svd_json(report: SvdReport) -> dict[str, Any]:
    """The ``result`` block: task, generic rank, one evaluation per configuration, statistics."""
    return {
        "task": {
            "rows": list(report.task.labels),
            "weights": list(report.task.weights),
            "length_scale": report.task.length_scale,
        },
        "mixed_units": report.task.mixed_units,
        "generic_rank": report.generic_rank,
        "evaluations": JsonStream(_evaluation_json(report, e) for e in report.evaluations),
        "statistics": _statistics_json(report.statistics),
    }


def _statistics_json(statistics: SvdStatistics | None) -> dict[str, Any] | None:
    """Workspace statistics; the number of configurations is ``count`` in the schema."""
    if statistics is None:
        return None
    fields = to_jsonable(statistics._asdict())
    return {"count": fields.pop("configurations"), **fields}


def _dominant(vector_values: Any, labels: tuple[str, ...]) -> str:
    """The labels carrying most of a unit vector, as ``+0.71 vx -0.71 wz``."""
    pairs = sorted(zip(vector_values, labels, strict=False), key=lambda p: -abs(p[0]))
    kept = [f"{v:+.2f} {safe(name)}" for v, name in pairs if abs(v) >= 0.1][:4]
    return " ".join(kept) or "-"


def _evaluation(console: Console, report: SvdReport, e: SvdEvaluation) -> None:
    status = (
        f"[bold red]singular[/bold red] (rank drops by {e.rank_deficiency})"
        if e.singular
        else "not singular"
    )
    console.print(f"\n[bold]Configuration[/bold] {safe(e.label)}: q = {vector(e.q)}")
    pairs = [
        ("rank", f"{e.rank} of generic rank {e.generic_rank}: {status}"),
        ("singular values", vector(e.singular_values)),
        ("rank threshold", number(e.threshold)),
        ("min singular value", number(e.min_singular_value)),
        ("condition number", number(e.condition_number)),
        ("manipulability", number(e.manipulability)),
        ("null-space dim", str(e.nullspace_dim)),
    ]
    lost = e.lost_directions
    if lost.shape[1] > 0:
        shown = ", ".join(
            f"[{_dominant(lost[:, k], report.task.labels)}]" for k in range(lost.shape[1])
        )
        name = (
            "lost direction" if lost.shape[1] == 1 else f"lost subspace ({lost.shape[1]}-D), basis"
        )
        pairs.append((name, shown))
    if e.weakest_direction is not None and e.weakest_joints is not None:
        pairs.append(("weakest task direction", _dominant(e.weakest_direction, report.task.labels)))
        pairs.append(("its joint combination", _dominant(e.weakest_joints, report.columns)))
    console.print(key_value_table(pairs))
    sigmas = _sigma_labels(e.singular_values.size)
    console.print(
        matrix_table(e.left_vectors, report.task.labels, sigmas, title="Left singular vectors")
    )
    console.print(
        matrix_table(e.right_vectors, report.columns, sigmas, title="Right singular vectors")
    )


WORST_ROWS = 10
"""Configurations listed by default when there are many (``--all``: every one)."""
BAR_WIDTH = 40
"""Columns of the longest bar of the terminal histogram."""


def worst_first(evaluations: Sequence[SvdEvaluation], count: int) -> list[SvdEvaluation]:
    """The ``count`` evaluations with the smallest sigma_min (NaN last), smallest first."""
    order = sorted(
        range(len(evaluations)),
        key=lambda i: (
            math.isnan(evaluations[i].min_singular_value),
            evaluations[i].min_singular_value,
        ),
    )
    return [evaluations[i] for i in order[:count]]


def _overview(report: SvdReport, rows: Sequence[SvdEvaluation], title: str) -> Table:
    from rich.table import Table

    table = Table(title=title, header_style="bold")
    for name in ("configuration", "rank", "sigma_min", "condition", "manipulability", ""):
        table.add_column(name, justify="left" if name in ("configuration", "") else "right")
    for e in rows:
        table.add_row(
            safe(e.label),
            f"{e.rank}/{e.generic_rank}",
            number(e.min_singular_value),
            number(e.condition_number),
            number(e.manipulability),
            "[bold red]singular[/bold red]" if e.singular else "",
        )
    return table


def _listed(report: SvdReport, show_all: bool) -> Table:
    """Every configuration (``--all`` or at most ten), else the ten worst by sigma_min."""
    evaluations = report.evaluations
    if show_all or len(evaluations) <= WORST_ROWS:
        return _overview(report, evaluations, "Configurations")
    title = f"The {WORST_ROWS} worst of {len(evaluations)} configurations (--all: every one)"
    return _overview(report, worst_first(evaluations, WORST_ROWS), title)


def _sigma_histogram(console: Console, report: SvdReport, stats: SvdStatistics) -> None:
    """A bar per sigma_min bin: red below the near-singular threshold, yellow across it."""
    from jacobcli.numerics.histogram import histogram

    bins = histogram(e.min_singular_value for e in report.evaluations)
    if not bins.counts:
        return
    console.print(f"\n[bold]Minimum singular value[/bold] over {bins.total} configurations")
    peak = max(bins.counts)
    edges = bins.edges if len(bins.edges) > 1 else (bins.edges[0], bins.edges[0])
    for i, count in enumerate(bins.counts):
        low, high = edges[i], edges[min(i + 1, len(edges) - 1)]
        width = round(BAR_WIDTH * count / peak) if peak else 0
        threshold = stats.near_singular_threshold
        colour = "red" if high < threshold else "yellow" if low < threshold else "green"
        bar = "█" * width or ("▏" if count else "")
        console.print(
            f"  {number(low, 3):>9} .. {number(high, 3):<9} [{colour}]{bar}[/{colour}] {count}"
        )
    if bins.missing:
        console.print(f"  ({bins.missing} without a value: no joint moves the frame)")


def render_svd(console: Console, report: SvdReport, *, show_all: bool = False) -> None:
    """Print one block per configuration; for several, the ten worst (or ``show_all``: every
    one), a histogram of sigma_min, the worst in detail and the statistics."""
    task = report.task
    weights = f" weights {vector(task.weights)}" if task.weighted else ""
    console.print(
        f"[bold]Frame[/bold] {safe(report.frame.name)} ({report.reference.value}); task "
        f"{', '.join(task.labels)}{weights}; generic rank {report.generic_rank} "
        f"(highest over up to {report.generic_samples} samples, stopping at full rank; seed "
        f"{report.seed}); rank tolerance "
        f"{number(report.rank_tol)} relative, {number(report.abs_tol)} absolute"
    )
    if task.mixed_units:
        console.print("[yellow]mixed units:[/yellow] linear and angular rows are unweighted")
    stats = report.statistics
    if stats is None:
        for e in report.evaluations:
            _evaluation(console, report, e)
        return
    console.print(_listed(report, show_all))
    _sigma_histogram(console, report, stats)
    console.print(f"\nDetail of the worst configuration, {safe(stats.worst_label)}:")
    _evaluation(console, report, report.evaluations[stats.worst_index])
    console.print(
        key_value_table(
            [
                ("configurations", str(stats.configurations)),
                (
                    "min singular value (min / median / max)",
                    f"{number(stats.min_sigma_min)} / {number(stats.median_sigma_min)} / "
                    f"{number(stats.max_sigma_min)}",
                ),
                (
                    "manipulability (min / median / max)",
                    f"{number(stats.min_manipulability)} / "
                    f"{number(stats.median_manipulability)} / "
                    f"{number(stats.max_manipulability)}",
                ),
                (
                    f"near-singular (< {number(stats.near_singular_threshold)})",
                    f"{100 * stats.near_singular_fraction:.1f} %",
                ),
                ("worst configuration", safe(stats.worst_label)),
            ],
            title="Workspace statistics",
        )
    )
