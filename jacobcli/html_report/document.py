"""The report's data as JSON, embedded in the page (``<script id="jacob-data">``).

Blocks are the ``result`` JSON of the commands, made by their own renderers: ``inspect``
(:func:`~jacobcli.output.render_inspect.inspect_json`), ``svd``
(:func:`~jacobcli.output.render_svd.svd_json`: ``q`` and the singular vectors are kept only
for the reference and the ten worst configurations, so a 100-DoF robot's page stays small),
``fd_check`` (:func:`~jacobcli.output.render_fd_check.fd_check_json`), ``check`` findings
(:func:`~jacobcli.output.report_json.finding_json`) and ``diff``
(:func:`~jacobcli.output.render_diff.diff_json`). A test compares them with the commands' JSON.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from jacobcli import __version__
from jacobcli.html_report.collect import FrameSection, ReportData
from jacobcli.html_report.figure import Ellipsoid, StickFigure
from jacobcli.output.envelope import frame_block, input_block
from jacobcli.output.jsonable import to_jsonable
from jacobcli.output.render_diff import diff_json
from jacobcli.output.render_fd_check import fd_check_json
from jacobcli.output.render_inspect import inspect_json
from jacobcli.output.render_svd import WORST_ROWS, svd_json, worst_first
from jacobcli.output.report_json import finding_json

FORMAT = "jacob-report"
VERSION = 1
SNIPPET_CONTEXT = 3
"""Source lines shown before and after a finding's line."""


def _svd_block(section: FrameSection) -> dict[str, Any]:
    """``svd_json`` with ``q`` and the singular vectors of every other configuration left out."""
    report = section.svd
    keep = {report.evaluations[0].label} | {
        e.label for e in worst_first(report.evaluations, WORST_ROWS)
    }
    block = svd_json(report)
    evaluations = []
    for record in block.pop("evaluations"):
        if record["label"] not in keep:
            record = {k: v for k, v in record.items() if k != "q" and not k.endswith("_vectors")}
        evaluations.append(record)
    return {**block, "evaluations": evaluations}


def _ellipsoid(shape: Ellipsoid) -> dict[str, Any]:
    return shape._asdict()


def figure_json(figure: StickFigure) -> dict[str, Any]:
    """A stick figure for the page's viewer: link positions, joints, ellipsoids."""
    return {
        "label": figure.label,
        "links": list(figure.links),
        "positions": figure.positions,
        "joints": [
            {
                "name": j.name,
                "type": j.joint_type,
                "parent": j.parent,
                "child": j.child,
                "axis": j.axis,
            }
            for j in figure.joints
        ],
        "ellipsoids": [_ellipsoid(e) for e in figure.ellipsoids],
    }


def _frame_json(section: FrameSection) -> dict[str, Any]:
    inspected = inspect_json(section.inspect)
    return {
        "frame": frame_block(section.frame),
        "inspect": {"chain": inspected["chain"], "evaluations": inspected["evaluations"]},
        "svd": _svd_block(section),
        "fd_check": fd_check_json(section.fd),
        "worst_configuration": section.worst.label,
        "ellipsoids": [_ellipsoid(e) for e in section.ellipsoids],
    }


def source_snippet(file: str, line: int | None, context: int = SNIPPET_CONTEXT) -> list[Any]:
    """``[[number, text], ...]`` around ``line`` of ``file`` (empty when it cannot be read)."""
    if line is None:
        return []
    try:
        lines = Path(file).read_text(encoding="utf-8", errors="replace").splitlines()
    except (OSError, ValueError):
        return []
    first, last = max(1, line - context), min(len(lines), line + context)
    return [[n, lines[n - 1]] for n in range(first, last + 1)]


def _check_json(data: ReportData) -> dict[str, Any] | None:
    check = data.check
    if check is None:
        return None
    findings = []
    for finding in check.findings:
        record = finding_json(finding)
        record["snippet"] = source_snippet(finding.location.file, finding.location.line)
        findings.append(record)
    return {
        "summary": check.summary,
        "exit_code": check.exit_code,
        "skipped": check.skipped,
        "findings": findings,
    }


def report_document(data: ReportData) -> dict[str, Any]:
    """The whole embedded document (JSON-safe: NaN and inf become null)."""
    robot = data.robot
    model = inspect_json(data.model)
    settings = data.svd_settings
    document: dict[str, Any] = {
        "format": FORMAT,
        "version": VERSION,
        "tool": {"name": "jacob", "version": __version__},
        "input": input_block(robot.description),
        "model": data.model.model,
        "reference": data.reference.value,
        "seed": data.seed,
        "configurations": {
            "count": len(data.configurations),
            "reference": {"label": data.configurations[0].label, "q": data.configurations[0].q},
            "labels": robot.configuration_labels(),
        },
        "svd_settings": {
            "task": list(settings.task.labels),
            "weights": list(settings.task.weights),
            "length_scale": settings.task.length_scale,
            "rank_tol": settings.rank_tol,
            "rank_atol": settings.rank_atol,
            "near_singular": settings.near_singular,
            "generic_samples": settings.generic_samples,
        },
        "warnings": list(data.warnings),
        "inspect": {"joints": model["joints"], "tree": model["tree"]},
        "frames": [_frame_json(section) for section in data.frames],
        "figures": [figure_json(f) for f in data.figures],
        "check": _check_json(data),
        "diff": None,
    }
    if data.diff is not None:
        document["diff"] = {
            **diff_json(data.diff.result, ()),
            "figures": [figure_json(data.diff.old_figure), figure_json(data.diff.new_figure)],
        }
    return to_jsonable(document)


def embedded_json(document: dict[str, Any]) -> str:
    """Compact JSON safe inside ``<script type="application/json">`` (ASCII, no ``<``)."""
    text = json.dumps(document, separators=(",", ":"), allow_nan=False, ensure_ascii=True)
    return text.replace("<", "\\u003c")
