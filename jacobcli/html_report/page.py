"""The report page: one HTML file with its styles, script and data inline (works offline).

A Content-Security-Policy allows nothing but the page's own inline script and styles (and
``data:`` images), so a page that tried to load anything would be refused by the browser.
Each section is a ``<section data-section=NAME>``; the script marks the ones it drew
(``data-rendered``) and records any error in ``<pre id="jacob-errors">`` for tests.
"""

from __future__ import annotations

from importlib.resources import files

from jacobcli import __version__
from jacobcli.html_report.collect import ReportData
from jacobcli.html_report.document import embedded_json, report_document
from jacobcli.html_report.frame_html import frame_html, key_values
from jacobcli.html_report.svg import fmt
from jacobcli.html_report.tree_svg import tree_svg
from jacobcli.output.render_diff import _structure_lines, headline
from jacobcli.output.render_inspect import tree_rows
from jacobcli.output.text import html_text as escape
from jacobcli.output.tree_graph import tree_graph

POLICY = (
    "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; "
    "img-src data:; base-uri 'none'; form-action 'none'"
)
ERROR_RECORDER = """
(function () {
  var errors = [];
  function record(text) {
    errors.push(String(text));
    var box = document.getElementById('jacob-errors');
    if (box) { box.textContent = errors.join('\\n'); }
    document.documentElement.setAttribute('data-errors', String(errors.length));
  }
  window.jacobErrors = errors;
  window.addEventListener('error', function (e) { record('error: ' + e.message); });
  window.addEventListener('unhandledrejection', function (e) { record('rejection: ' + e.reason); });
  document.addEventListener('securitypolicyviolation', function (e) {
    record('blocked: ' + e.blockedURI);
  });
  var original = console.error;
  console.error = function () {
    record('console.error: ' + Array.prototype.join.call(arguments, ' '));
    return original.apply(console, arguments);
  };
})();
"""


def _asset(name: str) -> str:
    return (files("jacobcli.html_report") / "assets" / name).read_text(encoding="utf-8")


def _header(data: ReportData) -> str:
    robot, description = data.robot, data.robot.description
    warnings = "".join(f"<li>{escape(w)}</li>" for w in data.warnings)
    warned = (
        f'<details class="warnings"><summary>{len(data.warnings)} warning(s)</summary>'
        f"<ul>{warnings}</ul></details>"
        if warnings
        else ""
    )
    return (
        f"<header><h1>{escape(robot.name)}</h1>"
        + key_values(
            [
                ("file", escape(description.display_name)),
                ("sha256", f"<code>{description.sha256}</code>"),
                *(
                    [("what-if (file unchanged)", escape(", ".join(description.overrides)))]
                    if description.overrides
                    else []
                ),
                ("frames", escape(", ".join(s.frame.name for s in data.frames))),
                ("reference frame", escape(data.reference.value)),
                (
                    "configurations",
                    f"{len(data.configurations)}: {escape(data.configurations[0].label)} and "
                    f"seeded samples (seed {data.seed})",
                ),
                ("made by", f"jacob {escape(__version__)}"),
            ]
        )
        + warned
        + "</header>"
    )


def _nav(data: ReportData) -> str:
    links = [("summary", "Model"), ("tree", "Tree"), ("figure", "3-D")]
    links += [(f"frame-{i}", f"Frame {s.frame.name}") for i, s in enumerate(data.frames)]
    links.append(("findings", "Check"))
    if data.diff is not None:
        links.append(("diff", "Diff"))
    return "<nav>" + " ".join(f'<a href="#{a}">{escape(t)}</a>' for a, t in links) + "</nav>"


def _summary(data: ReportData) -> str:
    m = data.model.model
    mimic = ", ".join(
        f"{j.joint} = {fmt(j.multiplier)} * {j.target} + {fmt(j.offset)}" for j in m.mimic_joints
    )
    rows = "".join(
        f"<tr><td>{escape(j.name)}</td><td>{escape(j.kind)}"
        f"{' of ' + escape(j.mimic_of) if j.mimic_of else ''}</td>"
        f"<td>{escape(', '.join(fmt(a) for a in j.axis)) if j.axis else '-'}</td>"
        f"<td>{escape(', '.join(fmt(v, 4) for v in j.lower)) or '-'}</td>"
        f"<td>{escape(', '.join(fmt(v, 4) for v in j.upper)) or '-'}</td>"
        f"<td>{j.idx_q}</td><td>{j.idx_v}</td></tr>"
        for j in data.model.joints
    )
    return (
        '<section id="summary" data-section="summary"><h2>Model</h2>'
        + key_values(
            [
                ("nq / nv", f"{m.nq} / {m.nv}"),
                ("joints / frames / links", f"{m.njoints} / {m.nframes} / {m.nlinks}"),
                ("root link", escape(m.root_link)),
                ("root joint", escape(m.root_joint)),
                ("mimic joints", escape(mimic) or "none"),
            ]
        )
        + f'<details><summary>{len(data.model.joints)} joints</summary><table class="grid">'
        "<tr><th>joint</th><th>type</th><th>axis</th><th>lower</th><th>upper</th>"
        f"<th>idx_q</th><th>idx_v</th></tr>{rows}</table></details></section>"
    )


def _tree(data: ReportData) -> str:
    first = data.frames[0]
    chain = first.inspect.frame_report.chain if first.inspect.frame_report else ()
    assert data.model.tree is not None
    graph = tree_graph(
        data.robot.name,
        tree_rows(data.model.tree),
        data.robot.description.joints,
        chain,
        first.frame.name,
    )
    options = "".join(
        f'<option value="{i}">{escape(s.frame.name)}</option>' for i, s in enumerate(data.frames)
    )
    return (
        '<section id="tree" data-section="tree"><h2>Kinematic tree</h2>'
        f"<p>{len(graph.links)} links, {len(graph.edges)} joints; joints labelled by type and "
        "axis, mimic joints dashed to their targets; the joints that move "
        f'<select id="tree-frame">{options}</select> are highlighted. Also: '
        "<code>jacob inspect --format dot</code> or <code>mermaid</code>.</p>"
        f'<div class="scroll tree-box">{tree_svg(graph)}</div></section>'
    )


def _figure(data: ReportData) -> str:
    canvases = "".join(
        f'<figure><canvas class="viewer" width="520" height="420" data-figure="{i}"></canvas>'
        f"<figcaption>{escape(f.label)}</figcaption></figure>"
        for i, f in enumerate(data.figures)
    )
    return (
        '<section id="figure" data-section="figure"><h2>Stick figure</h2>'
        "<p>Link origins joined by their joints (revolute orange, prismatic green, fixed grey; "
        "short lines: joint axes) and each frame's linear velocity manipulability ellipsoid "
        "(SVD of the linear rows, local-world-aligned, one scale for all). Drag to rotate, "
        'wheel to zoom, double-click to reset. <span class="scale"></span></p>'
        f'<div class="figures">{canvases}</div></section>'
    )


def _snippet(lines: list, line: int | None) -> str:
    body = "".join(
        f'<span class="{"hit" if n == line else "ctx"}">{n:>5}  {escape(text)}</span>\n'
        for n, text in lines
    )
    return f"<pre class='snippet'>{body}</pre>" if body else ""


def _findings(data: ReportData, document: dict) -> str:
    check = document["check"]
    if check is None:
        return ""
    if check["skipped"]:
        body = f"<p>{escape(check['skipped'])}</p>"
    else:
        items = []
        for f in check["findings"]:
            where = f["location"]
            line = f" line {where['line']}" if where["line"] else ""
            items.append(
                f'<li class="finding {escape(f["severity"])}"><b>{escape(f["id"])}</b> '
                f"{escape(f['name'])} [{escape(f['severity'])}]{escape(line)}: "
                f"{escape(f['message'])}{_snippet(f['snippet'], where['line'])}</li>"
            )
        body = f"<p>{escape(check['summary'])}</p><ol class='findings'>{''.join(items)}</ol>"
    return f'<section id="findings" data-section="findings"><h2>Check</h2>{body}</section>'


def _diff(data: ReportData) -> str:
    diff = data.diff
    if diff is None:
        return ""
    result = diff.result
    changes = "".join(
        f"<li>{text}{' (line ' + str(line) + ')' if line else ''}</li>"
        for text, line in _structure_lines(result, lambda value: escape(str(value)))
    )
    moved = sorted(
        result.frames, key=lambda f: -max(f.max_position, f.max_rotation, f.max_jacobian)
    )
    rows = "".join(
        f"<tr><td>{escape(f.frame)}</td><td>{fmt(f.max_position)}</td>"
        f"<td>{fmt(f.max_rotation)}</td>"
        f"<td>{fmt(f.max_jacobian)}</td><td>{fmt(f.max_singular_value)}</td>"
        f"<td>{escape(f.worst)}</td></tr>"
        for f in moved[:40]
        if f.changed
    )
    return (
        '<section id="diff" data-section="diff"><h2>Diff</h2>'
        f"<p>{escape(result.old_label)} &rarr; {escape(result.new_label)}: "
        f"{escape(headline(result))}</p>"
        f"<ul class='changes'>{changes or '<li>no structural change</li>'}</ul>"
        '<figure><canvas class="viewer" width="620" height="460" data-figure="diff"></canvas>'
        "<figcaption>old (grey, dashed) and new (coloured) at the reference configuration"
        "</figcaption></figure>"
        f"<h3>Per-frame change over {result.samples} configurations "
        f"({escape(result.reference.value)})</h3>"
        '<table class="grid"><tr><th>frame</th><th>position (m)</th><th>rotation (rad)</th>'
        "<th>Jacobian</th><th>singular values</th><th>at</th></tr>"
        f"{rows or '<tr><td colspan=6>no frame changed</td></tr>'}</table></section>"
    )


def report_html(data: ReportData) -> str:
    """The whole page."""
    document = report_document(data)
    sections = (
        _summary(data)
        + _tree(data)
        + _figure(data)
        + "".join(frame_html(i, s, data.reference.value) for i, s in enumerate(data.frames))
        + _findings(data, document)
        + _diff(data)
    )
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f'<meta http-equiv="Content-Security-Policy" content="{POLICY}">'
        '<meta name="viewport" content="width=device-width, initial-scale=1">'
        f"<title>jacob report: {escape(data.robot.name)}</title>"
        f"<script>{ERROR_RECORDER}</script><style>{_asset('report.css')}</style></head><body>"
        + _header(data)
        + _nav(data)
        + f"<main>{sections}</main>"
        + '<pre id="jacob-errors" hidden></pre>'
        + f'<script type="application/json" id="jacob-data">{embedded_json(document)}</script>'
        + f"<script>{_asset('report.js')}</script></body></html>\n"
    )
