"""Rich and JSON rendering of ``jacob fd-check`` (no computation here)."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Sequence
from typing import TYPE_CHECKING, Any

from jacobcli.commands.fd_check import ConfigurationSummary, FdCheckResult
from jacobcli.commands.fd_identities import CheckSummary
from jacobcli.numerics.finite_difference import EpsSweep, ScalarWorst, WorstCase
from jacobcli.output.jsonable import JsonObjectStream, JsonStream
from jacobcli.output.tables import key_value_table, number
from jacobcli.output.text import safe

if TYPE_CHECKING:
    from rich.console import Console
    from rich.table import Table

    from jacobcli.commands.fd_cross_check import CrossParserSummary


def _label(labels: Sequence[str], column: int | None) -> str | None:
    return labels[column] if column is not None else None


def _worst_case_json(worst: WorstCase, labels: Sequence[str]) -> dict[str, Any]:
    return {
        "max_abs_error": worst.max_abs,
        "max_linear_error": worst.max_linear,
        "max_angular_error": worst.max_angular,
        "per_column_max_error": {
            "cols": list(labels),
            "data": worst.column_max,
        },
        "worst_configuration": worst.worst_label,
        "worst_column": _label(labels, worst.worst_column),
        "worst_error_over_allowed": worst.worst_margin,
        "failures": worst.failures,
        "count": worst.configurations,
    }


def _scalar_json(worst: ScalarWorst | None) -> dict[str, Any] | None:
    if worst is None:
        return None
    return {
        "max_error": worst.max_error,
        "allowed_at_worst": worst.allowed,
        "worst_configuration": worst.worst_label,
        "worst_error_over_allowed": worst.worst_margin,
        "failures": worst.failures,
        "passed": worst.passed,
    }


def _check_json(check: CheckSummary) -> dict[str, Any]:
    return {
        "name": check.name,
        "description": check.description,
        "applicable": check.applicable,
        "passed": check.passed,
        "note": check.note,
        **(_scalar_json(check.worst) or {}),
    }


def _cross_json(cross: CrossParserSummary, labels: Sequence[str]) -> dict[str, Any]:
    return {
        "parser": cross.parser,
        "passed": cross.passed,
        "unsupported": cross.unsupported,
        "frame_link": cross.frame_link,
        "anchor_link": cross.anchor_link,
        "mimic_followed": cross.mimic_followed,
        "compared_columns": [labels[c] for c in cross.compared_columns],
        "skipped": list(cross.skipped),
        "position_error_m": _scalar_json(cross.position),
        "orientation_error_rad": _scalar_json(cross.orientation),
        "jacobian": _worst_case_json(cross.jacobian, labels) if cross.jacobian else None,
    }


def _sweep_json(sweep: EpsSweep) -> dict[str, Any]:
    return {
        "points": [{"eps": p.eps, "max_abs_error": p.max_error} for p in sweep.points],
        "best_eps": sweep.best_eps,
        "best_error": sweep.best_error,
        "u_shaped": sweep.u_shaped,
    }


def _summary_json(result: FdCheckResult) -> dict[str, Any]:
    labels = result.column_labels
    return {
        "passed": result.passed,
        "fd_passed": result.fd_passed,
        "eps": result.eps,
        "atol": result.atol,
        "rtol": result.rtol,
        "seed": result.seed,
        "tolerance_rule": "max |J - J_fd| <= atol + rtol * max |J| at each configuration",
        "supporting_columns": [labels[c] for c in result.support_columns],
        "finite_difference": _worst_case_json(result.worst, labels),
        "worst_q": result.worst_q,
        "world_comparison": result.world_comparison,
        "checks": [_check_json(c) for c in result.checks],
        "cross_parser": _cross_json(result.cross_parser, labels) if result.cross_parser else None,
        "eps_sweep": _sweep_json(result.eps_sweep) if result.eps_sweep else None,
    }


def configuration_json(summary: ConfigurationSummary, labels: Sequence[str]) -> dict[str, Any]:
    """One configuration's record in ``result.configurations``."""
    return {
        "label": summary.label,
        "max_abs_error": summary.max_abs,
        "max_linear_error": summary.max_linear,
        "max_angular_error": summary.max_angular,
        "worst_column": _label(labels, summary.worst_column),
        "allowed": summary.allowed,
        "passed": summary.passed,
    }


def fd_check_json(result: FdCheckResult) -> dict[str, Any]:
    """The ``result`` block of the JSON envelope: every number, per-configuration summaries."""
    labels = result.column_labels
    return {
        **_summary_json(result),
        "configurations": [configuration_json(c, labels) for c in result.configurations],
    }


def fd_check_json_stream(
    summaries: Iterable[ConfigurationSummary],
    labels: Sequence[str],
    finish: Callable[[], FdCheckResult],
) -> JsonObjectStream:
    """The same block, written while the configurations are checked (nothing kept).

    ``configurations`` comes first, one record per summary as ``summaries`` yields it; the
    summary keys follow, from ``finish()`` called after the last configuration.
    """

    def members() -> Iterator[tuple[str, Any]]:
        yield "configurations", JsonStream(configuration_json(c, labels) for c in summaries)
        yield from _summary_json(finish()).items()

    return JsonObjectStream(members())


def _verdict(passed: bool) -> str:
    return "[green]pass[/green]" if passed else "[bold red]FAIL[/bold red]"


def _checks_table(result: FdCheckResult) -> Table:
    from rich.table import Table

    table = Table(title="Checks", header_style="bold")
    for column in ("check", "max error", "allowed at worst", "worst configuration", "result"):
        table.add_column(
            column, justify="right" if "error" in column or "allowed" in column else "left"
        )
    table.add_row(
        "finite differences",
        number(result.worst.max_abs, 3),
        "-",
        safe(result.worst.worst_label or "-"),
        _verdict(result.fd_passed),
    )
    for check in result.checks:
        if not check.applicable:
            table.add_row(safe(check.name), "-", "-", "-", "n/a")
            continue
        table.add_row(
            safe(check.name),
            number(check.worst.max_error, 3),
            number(check.worst.allowed, 3),
            safe(check.worst.worst_label or "-"),
            _verdict(check.passed),
        )
    return table


def _columns_table(result: FdCheckResult) -> Table:
    from rich.table import Table

    table = Table(title="Max |J - J_fd| per column", header_style="bold")
    table.add_column("column")
    table.add_column("max error", justify="right")
    for c in result.support_columns:
        table.add_row(safe(result.column_labels[c]), number(float(result.worst.column_max[c]), 3))
    return table


def _cross_lines(console: Console, cross: CrossParserSummary, labels: Sequence[str]) -> None:
    console.print(f"\n[bold]Cross-check with {cross.parser}[/bold]: {_verdict(cross.passed)}")
    if cross.unsupported:
        console.print(f"not compared: {safe(cross.unsupported)}")
        return
    pairs = [
        ("frame link / anchor", f"{safe(cross.frame_link)} / {safe(cross.anchor_link)}"),
        ("mimic joints", "followed" if cross.mimic_followed else "independent in both"),
        ("compared columns", safe(", ".join(labels[c] for c in cross.compared_columns)) or "-"),
    ]
    if cross.position and cross.orientation:
        pairs.append(("max position error (m)", number(cross.position.max_error, 3)))
        pairs.append(("max orientation error (rad)", number(cross.orientation.max_error, 3)))
    if cross.jacobian:
        worst = cross.jacobian
        pairs.append(
            (
                "max |J - J_fd(yourdfpy)|",
                f"{number(worst.max_abs, 3)} (column {safe(_label(labels, worst.worst_column))}, "
                f"{safe(worst.worst_label)})",
            )
        )
    pairs.extend(("skipped", safe(s)) for s in cross.skipped)
    console.print(key_value_table(pairs))


def _sweep_table(sweep: EpsSweep) -> Table:
    from rich.table import Table

    table = Table(title="Step sweep: max |J - J_fd|", header_style="bold")
    table.add_column("eps", justify="right")
    table.add_column("max error", justify="right")
    for point in sweep.points:
        mark = "  <- best" if point.eps == sweep.best_eps else ""
        table.add_row(number(point.eps, 2), number(point.max_error, 3) + mark)
    return table


def render_fd_check(console: Console, result: FdCheckResult) -> None:
    """Print the fd-check report: summary, checks, per-column errors, cross-check, sweep."""
    worst = result.worst
    labels = result.column_labels
    console.print(
        key_value_table(
            [
                ("frame", f"{safe(result.frame.name)} ({result.frame.kind})"),
                ("reference", result.reference.value),
                ("configurations", str(worst.configurations)),
                ("eps / atol / rtol", f"{result.eps:g} / {result.atol:g} / {result.rtol:g}"),
                ("seed", str(result.seed)),
                ("max |J - J_fd|", number(worst.max_abs, 3)),
                (
                    "linear / angular rows",
                    f"{number(worst.max_linear, 3)} / {number(worst.max_angular, 3)}",
                ),
                (
                    "worst",
                    f"configuration {safe(worst.worst_label or '-')}, column "
                    f"{safe(_label(labels, worst.worst_column) or '-')}",
                ),
                ("failed configurations", f"{worst.failures} of {worst.configurations}"),
            ],
            title="Finite-difference check",
        )
    )
    if result.world_comparison:
        console.print(f"note: {safe(result.world_comparison)}")
    console.print(_checks_table(result))
    console.print(_columns_table(result))
    if result.cross_parser is not None:
        _cross_lines(console, result.cross_parser, labels)
    if result.eps_sweep is not None:
        console.print(_sweep_table(result.eps_sweep))
        shape = "U-shaped" if result.eps_sweep.u_shaped else "not U-shaped"
        console.print(
            f"best step {number(result.eps_sweep.best_eps, 2)} "
            f"(error {number(result.eps_sweep.best_error, 3)}; curve {shape}: truncation at "
            "large steps, rounding at small ones)"
        )
    console.print(f"\n[bold]Result[/bold]: {_verdict(result.passed)}")
