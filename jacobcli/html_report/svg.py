"""Hand-written SVG plots: histogram, log-log line, log bars, points per group and heat map.

Each function returns one ``<svg>`` element as text (sizes in CSS pixels, text escaped), so a
page needs no plotting library and no network. Numbers are drawn as given: nothing here
computes a result, only axes and positions.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from jacobcli.numerics.histogram import Histogram
from jacobcli.output.text import html_text as escape

FONT = 'font-family="system-ui, sans-serif" font-size="11"'
MARGIN = (16, 20, 46, 64)
"""Top, right, bottom, left margins of a plot area."""
ACCENT = "#1f77b4"
WARN = "#d62728"


def fmt(value: float, digits: int = 3) -> str:
    """A number for an axis or a cell: ``0``, ``1.5e-07``, ``0.25``."""
    if value == 0:
        return "0"
    if not math.isfinite(value):
        return str(value)
    return f"{value:.{digits}g}"


def _open(width: int, height: int, title: str, kind: str) -> list[str]:
    return [
        f'<svg xmlns="http://www.w3.org/2000/svg" class="plot {kind}" role="img" '
        f'width="{width}" height="{height}" viewBox="0 0 {width} {height}" {FONT}>',
        f"<title>{escape(title)}</title>",
    ]


def nice_ticks(low: float, high: float, count: int = 5) -> list[float]:
    """About ``count`` round tick values covering ``[low, high]``."""
    if not (math.isfinite(low) and math.isfinite(high)) or high <= low:
        return [low]
    raw = (high - low) / max(count, 1)
    magnitude = 10 ** math.floor(math.log10(raw))
    step = next(m * magnitude for m in (1, 2, 2.5, 5, 10) if m * magnitude >= raw)
    first = math.ceil(low / step - 1e-9) * step
    ticks = []
    value = first
    while value <= high + step * 1e-9:
        ticks.append(0.0 if abs(value) < step * 1e-9 else value)
        value += step
    return ticks


def decades(low: float, high: float) -> list[float]:
    """Powers of ten from below ``low`` to above ``high`` (both positive)."""
    first, last = math.floor(math.log10(low)), math.ceil(math.log10(high))
    if first == last:
        last += 1
    return [10.0**k for k in range(first, last + 1)]


class _Axes:
    """Maps data to the plot area of a ``width`` x ``height`` SVG (linear or log axes)."""

    def __init__(
        self,
        width: int,
        height: int,
        x: tuple[float, float],
        y: tuple[float, float],
        *,
        log_x: bool = False,
        log_y: bool = False,
    ) -> None:
        top, right, bottom, left = MARGIN
        self.left: float = left
        self.right, self.top, self.bottom = width - right, top, height - bottom
        self.log_x, self.log_y = log_x, log_y
        self.x0, self.x1 = (math.log10(v) for v in x) if log_x else x
        self.y0, self.y1 = (math.log10(v) for v in y) if log_y else y
        if self.x1 == self.x0:
            self.x1 = self.x0 + 1
        if self.y1 == self.y0:
            self.y1 = self.y0 + 1

    def px(self, value: float) -> float:
        v = math.log10(value) if self.log_x else value
        return self.left + (v - self.x0) / (self.x1 - self.x0) * (self.right - self.left)

    def py(self, value: float) -> float:
        v = math.log10(value) if self.log_y else value
        return self.bottom - (v - self.y0) / (self.y1 - self.y0) * (self.bottom - self.top)

    def frame(
        self, x_ticks: Sequence[float], y_ticks: Sequence[float], x_label: str, y_label: str
    ) -> list[str]:
        parts = [
            f'<rect x="{self.left}" y="{self.top}" width="{self.right - self.left}" '
            f'height="{self.bottom - self.top}" fill="#fff" stroke="#999"/>'
        ]
        for t in x_ticks:
            x = self.px(t)
            parts.append(
                f'<line x1="{x:.1f}" y1="{self.bottom}" x2="{x:.1f}" '
                f'y2="{self.bottom + 4}" stroke="#666"/>'
            )
            parts.append(
                f'<text x="{x:.1f}" y="{self.bottom + 15}" text-anchor="middle">{fmt(t)}</text>'
            )
        for t in y_ticks:
            y = self.py(t)
            parts.append(
                f'<line x1="{self.left}" y1="{y:.1f}" x2="{self.right}" y2="{y:.1f}" '
                'stroke="#eee"/>'
            )
            parts.append(
                f'<text x="{self.left - 5}" y="{y + 4:.1f}" text-anchor="end">{fmt(t)}</text>'
            )
        middle = (self.left + self.right) / 2
        parts.append(
            f'<text x="{middle:.1f}" y="{self.bottom + 34}" text-anchor="middle">'
            f"{escape(x_label)}</text>"
        )
        centre = (self.top + self.bottom) / 2
        parts.append(
            f'<text transform="translate(14 {centre:.1f}) rotate(-90)" '
            f'text-anchor="middle">{escape(y_label)}</text>'
        )
        return parts


def histogram_svg(
    bins: Histogram,
    title: str,
    x_label: str,
    *,
    threshold: float | None = None,
    width: int = 440,
    height: int = 250,
) -> str:
    """Bars of ``bins`` (counts), with a dashed line at ``threshold`` when it is in range."""
    parts = _open(width, height, title, "histogram")
    if not bins.counts:
        parts.append(
            f'<text x="{width / 2}" y="{height / 2}" text-anchor="middle">'
            "no finite values</text></svg>"
        )
        return "".join(parts)
    low, high = bins.edges[0], bins.edges[-1]
    if high <= low:
        low, high = low - 0.5 * (abs(low) or 1), high + 0.5 * (abs(high) or 1)
    peak = max(bins.counts)
    axes = _Axes(width, height, (low, high), (0, peak * 1.08))
    parts += axes.frame(nice_ticks(low, high), nice_ticks(0, peak, 4), x_label, "configurations")
    edges = bins.edges if len(bins.edges) > 1 else (low, high)
    for i, count in enumerate(bins.counts):
        x0, x1 = axes.px(edges[i]), axes.px(edges[i + 1])
        y = axes.py(count)
        colour = WARN if threshold is not None and edges[i + 1] <= threshold else ACCENT
        parts.append(
            f'<rect class="bar" x="{x0 + 0.5:.1f}" y="{y:.1f}" width="{max(x1 - x0 - 1, 1):.1f}" '
            f'height="{axes.bottom - y:.1f}" fill="{colour}" data-count="{count}">'
            f"<title>{fmt(edges[i])} .. {fmt(edges[i + 1])}: {count}</title></rect>"
        )
    if threshold is not None and low <= threshold <= high:
        x = axes.px(threshold)
        parts.append(
            f'<line x1="{x:.1f}" y1="{axes.top}" x2="{x:.1f}" y2="{axes.bottom}" '
            f'stroke="{WARN}" stroke-dasharray="4 3"/>'
        )
        parts.append(
            f'<text x="{x + 3:.1f}" y="{axes.top + 11}" fill="{WARN}">'
            f"near-singular &lt; {fmt(threshold)}</text>"
        )
    parts.append("</svg>")
    return "".join(parts)


def loglog_svg(
    points: Sequence[tuple[float, float]],
    title: str,
    x_label: str,
    y_label: str,
    *,
    mark: tuple[float, float] | None = None,
    floor: float = 1e-17,
    width: int = 440,
    height: int = 250,
) -> str:
    """A log-log polyline of positive ``points`` (values below ``floor`` drawn at it)."""
    parts = _open(width, height, title, "loglog")
    shown = [(x, max(y, floor)) for x, y in points if x > 0 and math.isfinite(y)]
    if not shown:
        parts.append("</svg>")
        return "".join(parts)
    xs, ys = [p[0] for p in shown], [p[1] for p in shown]
    x_ticks, y_ticks = decades(min(xs), max(xs)), decades(min(ys), max(ys))
    axes = _Axes(
        width, height, (x_ticks[0], x_ticks[-1]), (y_ticks[0], y_ticks[-1]), log_x=True, log_y=True
    )
    parts += axes.frame(x_ticks, y_ticks[:: max(1, len(y_ticks) // 8)], x_label, y_label)
    path = " ".join(f"{axes.px(x):.1f},{axes.py(y):.1f}" for x, y in shown)
    parts.append(
        f'<polyline class="series" points="{path}" fill="none" stroke="{ACCENT}" stroke-width="2"/>'
    )
    for x, y in shown:
        parts.append(
            f'<circle class="point" cx="{axes.px(x):.1f}" cy="{axes.py(y):.1f}" r="3" '
            f'fill="{ACCENT}"><title>eps {fmt(x)}: {fmt(y)}</title></circle>'
        )
    if mark is not None and mark[0] > 0:
        x, y = axes.px(mark[0]), axes.py(max(mark[1], floor))
        parts.append(
            f'<circle cx="{x:.1f}" cy="{y:.1f}" r="6" fill="none" stroke="{WARN}" '
            'stroke-width="2"/>'
        )
        parts.append(
            f'<text x="{x + 8:.1f}" y="{y - 8:.1f}" fill="{WARN}">best {fmt(mark[0])}</text>'
        )
    parts.append("</svg>")
    return "".join(parts)


def log_bars_svg(
    labels: Sequence[str],
    values: Sequence[float],
    title: str,
    value_label: str,
    *,
    limit: float | None = None,
    floor: float = 1e-17,
    width: int = 440,
) -> str:
    """Horizontal bars on a log axis, one per label; a dashed line at ``limit``."""
    row = 18
    height = MARGIN[0] + MARGIN[2] + row * max(len(labels), 1)
    longest = max((len(label) for label in labels), default=4)
    left = min(12 + 6.2 * longest, width * 0.5)
    parts = _open(width, height, title, "bars")
    candidates = [v for v in values if math.isfinite(v) and v > 0]
    candidates += [limit] if limit is not None and limit > 0 else []
    low = min(candidates) / 10 if candidates else floor  # zeros sit on the axis
    high = max(candidates) if candidates else low * 10
    shown = [v if math.isfinite(v) and v > low else low for v in values]
    ticks = decades(low, max(high, low * 10))
    axes = _Axes(width, height, (ticks[0], ticks[-1]), (0, len(labels) or 1), log_x=True)
    axes.left = left
    parts += axes.frame(ticks[:: max(1, len(ticks) // 6)], [], value_label, "")
    for i, (label, value) in enumerate(zip(labels, shown, strict=True)):
        y = axes.top + i * row + 3
        x = axes.px(value)
        parts.append(
            f'<text x="{left - 5:.1f}" y="{y + 11}" text-anchor="end">{escape(label)}</text>'
        )
        parts.append(
            f'<rect class="bar" x="{left:.1f}" y="{y}" width="{max(x - left, 1):.1f}" '
            f'height="{row - 6}" fill="{ACCENT}"><title>{escape(label)}: '
            f"{fmt(values[i])}</title></rect>"
        )
    if limit is not None and limit > 0:
        x = axes.px(limit)
        parts.append(
            f'<line x1="{x:.1f}" y1="{axes.top}" x2="{x:.1f}" y2="{axes.bottom}" '
            f'stroke="{WARN}" stroke-dasharray="4 3"/>'
        )
        parts.append(
            f'<text x="{x - 3:.1f}" y="{axes.top - 4}" fill="{WARN}" '
            f'text-anchor="end">allowed {fmt(limit)}</text>'
        )
    parts.append("</svg>")
    return "".join(parts)


def points_svg(
    groups: Sequence[tuple[str, Sequence[float]]],
    title: str,
    y_label: str,
    *,
    threshold: float | None = None,
    floor: float = 1e-17,
    width: int = 440,
    height: int = 250,
) -> str:
    """Each group's values as points on a log axis (the singular values of a configuration)."""
    parts = _open(width, height, title, "points")
    values = [max(v, floor) for _, vs in groups for v in vs if math.isfinite(v)]
    if not values:
        parts.append("</svg>")
        return "".join(parts)
    ticks = decades(min([*values, threshold or values[0]]), max(values))
    axes = _Axes(width, height, (-0.5, len(groups) - 0.5), (ticks[0], ticks[-1]), log_y=True)
    parts += axes.frame([], ticks[:: max(1, len(ticks) // 7)], "", y_label)
    for i, (label, group) in enumerate(groups):
        x = axes.px(i)
        parts.append(
            f'<text transform="translate({x:.1f} {axes.bottom + 8}) rotate(30)" '
            f'font-size="9">{escape(label)}</text>'
        )
        for value in group:
            y = axes.py(max(value, floor))
            parts.append(
                f'<circle class="point" cx="{x:.1f}" cy="{y:.1f}" r="3.5" '
                f'fill="{ACCENT}" fill-opacity="0.7"><title>{escape(label)}: '
                f"{fmt(value)}</title></circle>"
            )
    if threshold is not None:
        y = axes.py(threshold)
        parts.append(
            f'<line x1="{axes.left}" y1="{y:.1f}" x2="{axes.right}" y2="{y:.1f}" '
            f'stroke="{WARN}" stroke-dasharray="4 3"/>'
        )
    parts.append("</svg>")
    return "".join(parts)


def _cell_colour(value: float, scale: float) -> str:
    """Blue (negative) through white to red (positive), by ``|value| / scale``."""
    if scale <= 0 or not math.isfinite(value):
        return "#ffffff"
    t = max(-1.0, min(1.0, value / scale))
    strength = abs(t) ** 0.5
    if t >= 0:
        return f"rgb(255,{round(255 - 180 * strength)},{round(255 - 200 * strength)})"
    return f"rgb({round(255 - 200 * strength)},{round(255 - 140 * strength)},255)"


def heatmap_svg(
    matrix: Sequence[Sequence[float]],
    rows: Sequence[str],
    cols: Sequence[str],
    title: str,
    *,
    dimmed: Sequence[bool] = (),
) -> str:
    """A labelled matrix as coloured cells (symmetric scale, value in each cell when wide)."""
    cell_w = 58 if len(cols) <= 16 else 24
    cell_h = 26
    longest = max((len(c) for c in cols), default=1)
    top = 12 + min(6.0 * longest, 200) * 0.75
    left = 36
    width = int(left + cell_w * len(cols) + 20)
    height = int(top + cell_h * len(rows) + 34)
    parts = _open(width, height, title, "heatmap")
    finite = [abs(v) for r in matrix for v in r if math.isfinite(v)]
    scale = max(finite, default=0.0)
    for j, name in enumerate(cols):
        x = left + (j + 0.5) * cell_w
        colour = ' fill="#aaa"' if dimmed and dimmed[j] else ""
        parts.append(
            f'<text transform="translate({x:.1f} {top - 6:.1f}) rotate(-45)"{colour}>'
            f"{escape(name)}</text>"
        )
    for i, name in enumerate(rows):
        y = top + i * cell_h
        parts.append(
            f'<text x="{left - 6}" y="{y + cell_h / 2 + 4:.1f}" text-anchor="end">'
            f"{escape(name)}</text>"
        )
        for j, value in enumerate(matrix[i]):
            x = left + j * cell_w
            parts.append(
                f'<rect class="cell" x="{x}" y="{y:.1f}" width="{cell_w}" '
                f'height="{cell_h}" fill="{_cell_colour(value, scale)}" stroke="#fff">'
                f"<title>{escape(name)}, {escape(cols[j])}: {fmt(value, 6)}</title>"
                "</rect>"
            )
            if cell_w >= 50:
                parts.append(
                    f'<text x="{x + cell_w / 2}" y="{y + cell_h / 2 + 4:.1f}" '
                    f'text-anchor="middle" font-size="10">{fmt(value)}</text>'
                )
    legend_y = top + cell_h * len(rows) + 20
    parts.append(
        f'<text x="{left}" y="{legend_y}">colour: blue -{fmt(scale)} .. white 0 .. red '
        f"+{fmt(scale)} (m/s or rad/s per unit joint velocity)</text>"
    )
    parts.append("</svg>")
    return "".join(parts)
