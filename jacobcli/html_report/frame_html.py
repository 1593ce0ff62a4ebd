"""The sections of one frame: Jacobian heat map, workspace statistics, finite differences."""

from __future__ import annotations

from collections.abc import Iterable

from jacobcli.commands.svd import SvdReport
from jacobcli.html_report.collect import FrameSection
from jacobcli.html_report.svg import (
    fmt,
    heatmap_svg,
    histogram_svg,
    log_bars_svg,
    loglog_svg,
    points_svg,
)
from jacobcli.kinematics.reference import ROW_LABELS
from jacobcli.numerics.histogram import histogram
from jacobcli.output.render_svd import WORST_ROWS, worst_first
from jacobcli.output.text import html_text as escape


def key_values(pairs: list[tuple[str, str]], css: str = "kv") -> str:
    """A two-column table of already-escaped values."""
    rows = "".join(f"<tr><th>{escape(k)}</th><td>{v}</td></tr>" for k, v in pairs)
    return f'<table class="{css}">{rows}</table>'


def vector_text(values: Iterable[float]) -> str:
    """``[0.1, 0.2, 0.3]``."""
    return "[" + ", ".join(fmt(float(v), 4) for v in values) + "]"


def jacobian_html(section: FrameSection, reference: str) -> str:
    """The frame Jacobian at the reference configuration as a labelled heat map."""
    report = section.inspect.frame_report
    assert report is not None
    evaluation = next(iter(report.evaluations))  # a tuple here: the page never streams
    supporting = set(report.chain)
    dimmed = [label.split(":")[0] not in supporting for label in report.columns]
    placement = evaluation.placement
    title = f"Jacobian of {section.frame.name} ({reference}) at {evaluation.label}"
    return (
        f'<div class="block jacobian" data-part="jacobian"><h3>Jacobian at '
        f"{escape(evaluation.label)}</h3>"
        f"<p>Rows vx vy vz (m/s) and wx wy wz (rad/s) in <b>{escape(reference)}</b>; one column "
        "per velocity coordinate; grey labels: joints that do not move the frame.</p>"
        + (
            '<div class="scroll">'
            + heatmap_svg(
                evaluation.jacobian.tolist(), ROW_LABELS, report.columns, title, dimmed=dimmed
            )
            + "</div>"
            if report.columns
            else '<p class="empty">The model has no velocity coordinates (nv = 0): the Jacobian '
            "has no columns.</p>"
        )
        + key_values(
            [
                ("moved by", escape(", ".join(report.chain) or "nothing (fixed to the root)")),
                ("translation (m)", vector_text(placement.translation)),
                ("rpy (rad)", vector_text(placement.rpy)),
            ]
        )
        + "</div>"
    )


def _statistics(report: SvdReport) -> str:
    stats = report.statistics
    if stats is None:
        e = report.evaluations[0]
        return key_values(
            [
                ("min singular value", fmt(e.min_singular_value, 6)),
                ("manipulability", fmt(e.manipulability, 6)),
            ]
        )
    return key_values(
        [
            ("configurations", str(stats.configurations)),
            ("generic rank", str(report.generic_rank)),
            (
                "min singular value (min / median / max)",
                f"{fmt(stats.min_sigma_min, 4)} / {fmt(stats.median_sigma_min, 4)} / "
                f"{fmt(stats.max_sigma_min, 4)}",
            ),
            (
                "manipulability (min / median / max)",
                f"{fmt(stats.min_manipulability, 4)} / {fmt(stats.median_manipulability, 4)} / "
                f"{fmt(stats.max_manipulability, 4)}",
            ),
            (
                f"near-singular (sigma_min < {fmt(stats.near_singular_threshold)})",
                f'<b class="fraction">{100 * stats.near_singular_fraction:.1f} %</b>',
            ),
            ("worst configuration", escape(stats.worst_label)),
        ]
    )


def workspace_html(section: FrameSection) -> str:
    """Histograms of sigma_min and manipulability, and the worst configurations' sigmas."""
    report = section.svd
    stats = report.statistics
    task = ", ".join(report.task.labels)
    parts = [
        '<div class="block workspace" data-part="workspace"><h3>Workspace</h3>',
        f"<p>SVD of the task Jacobian (rows {escape(task)}) at {len(report.evaluations)} "
        "configurations: the reference one and the seeded samples (as <code>jacob svd</code>).",
    ]
    if report.task.mixed_units:
        parts.append(" Linear and angular rows are unweighted (pass <code>--length-scale</code>).")
    parts.append("</p>" + _statistics(report))
    if stats is not None:
        threshold = stats.near_singular_threshold
        sigma = histogram(e.min_singular_value for e in report.evaluations)
        manip = histogram(e.manipulability for e in report.evaluations)
        worst = worst_first(report.evaluations, WORST_ROWS)
        groups = [(e.label, e.singular_values.tolist()) for e in worst]
        parts.append(
            '<div class="plots">'
            + histogram_svg(sigma, "minimum singular value", "sigma_min", threshold=threshold)
            + histogram_svg(manip, "manipulability", "manipulability")
            + points_svg(
                groups,
                f"singular values of the {len(worst)} worst configurations",
                "singular value",
                threshold=threshold,
            )
            + "</div>"
        )
    parts.append("</div>")
    return "".join(parts)


def fd_html(section: FrameSection) -> str:
    """The step sweep (log-log), the worst error per column and the identity checks."""
    result = section.fd
    worst = result.worst
    verdict = "pass" if result.passed else "FAIL"
    parts = [
        '<div class="block fdcheck" data-part="fdcheck"><h3>Finite differences</h3>',
        f'<p>Verdict: <b class="verdict {verdict.lower()}">{verdict}</b> at '
        f"{worst.configurations} configurations: max |J - J_fd| = {fmt(worst.max_abs)} with step "
        f"{fmt(result.eps)} (tolerance atol {fmt(result.atol)} + rtol {fmt(result.rtol)} "
        'max |J|).</p><div class="plots">',
    ]
    sweep = result.eps_sweep
    if sweep is not None:
        points = [(p.eps, p.max_error) for p in sweep.points]
        parts.append(
            loglog_svg(
                points,
                "error against step (eps sweep)",
                "step eps",
                "max |J - J_fd|",
                mark=(sweep.best_eps, sweep.best_error),
            )
        )
    columns = list(result.support_columns)
    labels = [result.column_labels[c] for c in columns]
    values = [float(worst.column_max[c]) for c in columns]
    if columns:
        allowed = result.failing_allowed
        parts.append(
            log_bars_svg(
                labels, values, "worst FD error per column", "max |J - J_fd|", limit=allowed
            )
        )
    parts.append("</div>")
    rows = "".join(
        f"<tr><td>{escape(c.name)}</td><td>{'pass' if c.passed else 'FAIL'}</td>"
        f"<td>{escape(c.description)}</td></tr>"
        for c in result.checks
        if c.applicable
    )
    if rows:
        parts.append(
            '<table class="grid"><tr><th>check</th><th>verdict</th><th>what</th></tr>'
            f"{rows}</table>"
        )
    parts.append("</div>")
    return "".join(parts)


def frame_html(index: int, section: FrameSection, reference: str) -> str:
    """One frame's section."""
    frame = section.frame
    note = f'<p class="note">{escape(frame.note)}</p>' if frame.note else ""
    return (
        f'<section id="frame-{index}" class="frame" data-section="frame" '
        f'data-frame="{escape(frame.name)}"><h2>Frame {escape(frame.name)}</h2>'
        f"<p>{escape(frame.kind)}, parent joint {escape(frame.parent_joint)}</p>{note}"
        + jacobian_html(section, reference)
        + workspace_html(section)
        + fd_html(section)
        + "</section>"
    )
