"""``jacob report`` pages in a real browser: headless Chromium with the network disabled.

Each page must load with no request but itself, no exception, console error or log error,
every section drawn (DOM checks), and a screenshot that is not blank. The detectors are shown
to work on pages that do request something, throw, or show nothing. Chromium missing fails.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from chromium import luminance_variance, open_page, png_pixels
from conftest import SAMPLES, erd
from report_support import make_report

ROBOTS = {
    "planar_2r": (SAMPLES / "planar_2r.urdf", ()),
    "arm7": (SAMPLES / "arm7.urdf", ("--length-scale", "0.5")),
    "continuous_wheel": (SAMPLES / "continuous_wheel.urdf", ()),
    "floating_base": (SAMPLES / "floating_base.urdf", ("-f", "left_foot", "-f", "right_foot")),
    "gripper_mimic": (SAMPLES / "gripper_mimic.urdf", ("-f", "tcp", "-f", "left_finger")),
    "mobile_base_planar": (SAMPLES / "mobile_base_planar.urdf", ()),
    "xacro_arm": (SAMPLES / "xacro_arm" / "urdf" / "arm.urdf.xacro", ()),
    "panda": ("panda_description/urdf/panda.urdf", ("-f", "panda_hand")),
    "tiago_dual": (
        "tiago_description/robots/tiago_dual.urdf",
        ("-f", "hand_left_tool_link", "-f", "hand_right_tool_link", "--length-scale", "0.5"),
    ),
}
DOM_STATE = """JSON.stringify({
  sections: Array.from(document.querySelectorAll('section[data-section]')).map(
    s => [s.id, s.getAttribute('data-section'), s.getAttribute('data-rendered')]),
  nodes: document.querySelectorAll('svg.tree .node').length,
  chain: document.querySelectorAll('svg.tree .edge.on-chain').length,
  cells: Array.from(document.querySelectorAll('section.frame')).map(
    s => s.querySelectorAll('svg.heatmap rect.cell').length),
  bars: document.querySelectorAll('svg.histogram rect.bar').length,
  sweep: document.querySelectorAll('svg.loglog circle.point').length,
  canvases: Array.from(document.querySelectorAll('canvas.viewer')).map(
    c => [c.getAttribute('data-drawn'), (() => {
      const pixels = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let inked = 0;
      for (let i = 3; i < pixels.length; i += 4) { if (pixels[i] > 0) inked++; }
      return inked;
    })()]),
  errors: document.getElementById('jacob-errors').textContent,
  ready: document.body.getAttribute('data-ready'),
})"""


def _path(spec: Path | str) -> Path:
    return spec if isinstance(spec, Path) else erd(spec)


@pytest.mark.parametrize("name", list(ROBOTS))
def test_report_renders_offline_with_no_error_and_no_request(name: str, tmp_path: Path) -> None:
    import json

    spec, args = ROBOTS[name]
    _, data = make_report(_path(spec), tmp_path / f"{name}.html", "-n", "40", *args)
    page = open_page(tmp_path / f"{name}.html")
    try:
        state = json.loads(page.evaluate(DOM_STATE))
        assert page.requests() == []
        assert page.errors() == []
        assert state["errors"] == "" and state["ready"] == "1"
        kinds = [kind for _, kind, _ in state["sections"]]
        assert kinds[:3] == ["summary", "tree", "figure"] and kinds[-1] == "findings"
        assert kinds.count("frame") == len(data["frames"])
        assert all(rendered == "1" for _, _, rendered in state["sections"]), state["sections"]
        assert state["nodes"] == len(data["inspect"]["tree"])
        first_chain = data["frames"][0]["inspect"]["chain"]
        assert state["chain"] == len(first_chain)
        assert state["cells"] == [6 * data["model"]["nv"]] * len(data["frames"])
        assert state["bars"] >= 2 * len(data["frames"])  # two histograms per frame
        assert state["sweep"] == 10 * len(data["frames"])  # steps 1e-1 .. 1e-10
        assert len(state["canvases"]) == len(data["figures"]) == 1 + len(data["frames"])
        assert all(drawn and inked > 500 for drawn, inked in state["canvases"]), state["canvases"]
        shot = page.screenshot({"x": 0, "y": 0, "width": 1400, "height": 2400, "scale": 0.25})
        (tmp_path / f"{name}.png").write_bytes(shot)
        width, height, _ = png_pixels(shot)
        assert (width, height) == (350, 600)
        assert luminance_variance(shot) > 100
    finally:
        page.close()


def test_the_diff_section_renders_both_robots(tmp_path: Path) -> None:
    import json

    new = tmp_path / "arm7.urdf"
    text = (SAMPLES / "arm7.urdf").read_text(encoding="utf-8")
    new.write_text(text.replace('name="joint4"', 'name="elbow"'), encoding="utf-8")
    make_report(new, tmp_path / "d.html", "-n", "4", "--against", str(SAMPLES / "arm7.urdf"))
    page = open_page(tmp_path / "d.html")
    try:
        state = json.loads(page.evaluate(DOM_STATE))
        assert page.requests() == [] and page.errors() == []
        assert ["diff", "diff", "1"] in state["sections"]
        assert len(state["canvases"]) == 3  # reference, worst, the overlay
    finally:
        page.close()


def test_the_detectors_catch_requests_errors_and_blank_pages(tmp_path: Path) -> None:
    noisy = tmp_path / "noisy.html"
    noisy.write_text(
        "<!DOCTYPE html><html><body><p>x</p><img src='http://127.0.0.1:9/pixel.png'>"
        "<script>console.error('boom'); undefinedFunction();</script>"
        "<script>document.body.setAttribute('data-ready', '1')</script></body></html>",
        encoding="utf-8",
    )
    page = open_page(noisy)
    try:
        assert page.requests() == ["http://127.0.0.1:9/pixel.png"]
        errors = page.errors()
        assert any("boom" in e for e in errors) and any("undefinedFunction" in e for e in errors)
    finally:
        page.close()
    blank = tmp_path / "blank.html"
    blank.write_text(
        "<!DOCTYPE html><html><body style='background:#fff'>"
        "<script>document.body.setAttribute('data-ready', '1')</script></body></html>",
        encoding="utf-8",
    )
    page = open_page(blank)
    try:
        shot = page.screenshot({"x": 0, "y": 0, "width": 400, "height": 300, "scale": 0.5})
        assert luminance_variance(shot, step=1) == 0.0
    finally:
        page.close()


def test_a_robot_no_joint_moves_renders_every_section(tmp_path: Path) -> None:
    import json

    path = tmp_path / "fixed.urdf"
    path.write_text(
        '<?xml version="1.0"?><robot name="fixed"><link name="a"/><link name="b"/>'
        '<joint name="j" type="fixed"><parent link="a"/><child link="b"/>'
        '<origin xyz="0 0 1"/></joint></robot>',
        encoding="utf-8",
    )
    _, data = make_report(path, tmp_path / "fixed.html", "-n", "5")
    assert data["model"]["nv"] == 0
    assert "moved by no joint" in data["frames"][0]["frame"]["note"]
    page = open_page(tmp_path / "fixed.html")
    try:
        state = json.loads(page.evaluate(DOM_STATE))
        assert page.requests() == [] and page.errors() == [] and state["errors"] == ""
        assert all(rendered == "1" for _, _, rendered in state["sections"]), state["sections"]
    finally:
        page.close()
