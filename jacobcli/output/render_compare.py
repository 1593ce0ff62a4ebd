"""Rich and JSON rendering of ``jacob compare`` (and of ``--export``)."""

from __future__ import annotations

from typing import Any

from rich.console import Console
from rich.table import Table

from jacobcli.commands.compare import CompareResult
from jacobcli.commands.compare_hypotheses import Explanation
from jacobcli.output.jsonable import labelled_matrix, to_jsonable
from jacobcli.output.tables import number, vector
from jacobcli.output.text import safe


def _explanation_json(e: Explanation) -> dict[str, Any]:
    return {
        "summary": "; ".join(e.messages) or "the declared convention",
        "mistakes": list(e.kinds),
        "messages": list(e.messages),
        "residual": e.residual,
        "relative_residual": e.relative_residual,
        "passes": e.passed,
        "reference": e.reference,
        "frame": e.frame,
        "frame_twins": list(e.frame_twins),
        "offset": list(e.offset) if e.offset is not None else None,
        "offset_frames": list(e.offset_frames),
        "column_map": list(e.column_map) if e.column_map is not None else None,
        "worst": {"row": e.worst[0], "col": e.worst[1]} if e.worst else None,
        "column_mismatch": e.column_mismatch,
        "sign_flipped": list(e.sign_flipped),
        "missing_columns": list(e.missing_columns),
        "extra_columns": list(e.extra_columns),
        "mimic_folds": [
            {"mimic": f.mimic, "target": f.target, "multiplier": f.multiplier, "column": f.column}
            for f in e.mimic_folds
        ],
    }


def compare_json(result: CompareResult) -> dict[str, Any]:
    """The ``result`` block of the JSON envelope for ``jacob compare``."""
    return to_jsonable(
        {
            "passed": result.passed,
            "max_error": result.max_error,
            "atol": result.atol,
            "rtol": result.rtol,
            "declared": {
                "frame": result.frame.name,
                "reference": result.reference.value,
                "rows": result.rows,
                "row_labels": list(result.declared_rows),
            },
            "explained": bool(result.diagnosis),
            "diagnosed_samples": result.diagnosed_samples,
            "shape_problem": result.shape_problem,
            "samples": [
                {
                    "label": s.label,
                    "q": s.q,
                    "max_error": s.max_error,
                    "worst": {"row": s.worst[0], "col": s.worst[1]} if s.worst else None,
                    "passed": s.passed,
                    "jacob": labelled_matrix(s.jacob, result.row_labels, result.columns),
                    "user": labelled_matrix(s.user, result.row_labels, result.columns)
                    if s.user is not None
                    else None,
                }
                for s in result.samples
            ],
            "diagnosis": [_explanation_json(e) for e in result.diagnosis],
            "closest": [_explanation_json(e) for e in result.closest],
        }
    )


SHOWN_SAMPLES = 50
"""The table lists at most this many samples (the worst, in file order); JSON lists all."""


def _samples_table(result: CompareResult) -> Table:
    samples = result.samples
    caption = None
    if len(samples) > SHOWN_SAMPLES:
        ranked = sorted(range(len(samples)), key=lambda i: -samples[i].max_error)
        samples = tuple(samples[i] for i in sorted(ranked[:SHOWN_SAMPLES]))
        caption = (
            f"the {SHOWN_SAMPLES} worst of {len(result.samples)} samples; --json lists every one"
        )
    table = Table(title="Samples", header_style="bold", caption=caption)
    for column, justify in (("sample", "left"), ("max error", "right"), ("worst entry", "left")):
        table.add_column(column, justify=justify)  # type: ignore[arg-type]
    table.add_column("verdict")
    for s in samples:
        worst = f"{s.worst[0]} / {safe(s.worst[1])}" if s.worst else "-"
        verdict = "[green]pass[/green]" if s.passed else "[red]FAIL[/red]"
        table.add_row(safe(s.label), number(s.max_error, 4), worst, verdict)
    return table


def _explanation_line(e: Explanation) -> str:
    text = "; ".join(safe(m) for m in e.messages) or "your declared convention"
    # a correction that explains the data leaves rounding noise: its "worst entry" means nothing
    shown = e.worst if e.worst and not e.passed else None
    worst = f"; worst entry {safe(shown[0])} / {safe(shown[1])}" if shown else ""
    return f"{text} [dim](residual {number(e.residual, 3)}{worst})[/dim]"


def _declared_rows(result: CompareResult) -> tuple[str, ...]:
    if result.declared_rows:
        return result.declared_rows
    labels = result.row_labels
    return labels[3:] + labels[:3] if result.rows == "wv" and len(labels) == 6 else labels


def _first_kind(result: CompareResult) -> str:
    rows = _declared_rows(result)
    return "angular first" if rows and rows[0].startswith("w") else "linear first"


def render_compare(console: Console, result: CompareResult) -> None:
    """Print per-sample errors, the verdict and the diagnosis."""
    console.print(
        f"[bold]Declared[/bold]: frame {safe(result.frame.name)}, reference "
        f"{result.reference.value}, rows {safe('[' + ', '.join(_declared_rows(result)) + ']')} "
        f"({_first_kind(result)}), "
        f"tolerance {number(result.atol)} + {number(result.rtol)} |J|"
    )
    if result.shape_problem:
        console.print(f"[red]shape[/red]: {safe(result.shape_problem)}")
    console.print(_samples_table(result))
    passed = sum(s.passed for s in result.samples)
    verdict = "[green]PASS[/green]" if result.passed else "[red]FAIL[/red]"
    console.print(
        f"{verdict}: {passed} of {len(result.samples)} samples within tolerance; "
        f"max error {number(result.max_error, 4)}"
    )
    if result.diagnosis:
        console.print("[bold]Diagnosis[/bold] (explains every sample):")
        for e in result.diagnosis:
            console.print(f"  - {_explanation_line(e)}")
            if e.offset is not None:
                console.print(f"    offset in {safe(result.frame.name)} axes: {vector(e.offset)} m")
    elif result.closest:
        console.print(
            "[bold]Diagnosis[/bold]: nothing explains every sample (no convention mistake, or "
            "pair of them, fits the tolerance)."
        )
        best, *others = result.closest
        if best.mistakes == 0:
            console.print(
                "  closest is your declared convention (the differences are numerical, e.g. "
                f"from finite differences): {_explanation_line(best)}"
            )
        else:
            console.print(f"  best partial explanation (does not fit): {_explanation_line(best)}")
        for e in others:
            console.print(f"  - also partial: {_explanation_line(e)}")


def render_export(console: Console, path: str, samples: int, frame: str, convention: str) -> None:
    """One line saying what ``--export`` wrote."""
    console.print(
        f"wrote {samples} Jacobian{'s' if samples != 1 else ''} of {safe(frame)} "
        f"({safe(convention)}) to {safe(path)}"
    )
