"""Regenerate docs/images/report-*.png: one screenshot per section of a ``jacob report`` page.

Run from the repository with the virtualenv's Python (needs Chromium, as the browser tests):
``.venv/bin/python docs/make_screenshots.py``. The page is the Panda of example-robot-data
against a copy whose elbow joint sits 2 cm higher, so the diff section has something to show.
"""

from __future__ import annotations

import json
import re
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests"))

from chromium import open_page  # noqa: E402
from conftest import ERD_ROBOTS, run_jacob  # noqa: E402

IMAGES = REPO / "docs" / "images"
PARTS = {
    "summary": "#summary",
    "tree": "#tree",
    "figure": "#figure",
    "jacobian": "#frame-0 [data-part=jacobian]",
    "workspace": "#frame-0 [data-part=workspace]",
    "fdcheck": "#frame-0 [data-part=fdcheck]",
    "findings": "#findings",
    "diff": "#diff",
}
MAX_HEIGHT = 1000


def main() -> None:
    """Write the report, open it in Chromium and capture each part."""
    assert ERD_ROBOTS is not None, "example-robot-data is not installed"
    panda = ERD_ROBOTS / "panda_description" / "urdf" / "panda.urdf"
    with tempfile.TemporaryDirectory() as directory:
        work = Path(directory)
        old = work / "panda_before.urdf"
        text = panda.read_text(encoding="utf-8")
        pattern = r'(<joint name="panda_joint4".*?<origin [^>]*xyz="0\.0825 0 )0(")'
        before, count = re.subn(pattern, r"\g<1>0.02\2", text, count=1, flags=re.S)
        assert count == 1, "panda_joint4's origin not found"
        old.write_text(before, encoding="utf-8")
        page_path = work / "panda.html"
        done = run_jacob(
            [
                "report",
                str(panda),
                "-f",
                "panda_hand",
                "--length-scale",
                "0.5",
                "--against",
                str(old),
                "-o",
                str(page_path),
            ]
        )
        assert done.code == 0, done.stderr
        page = open_page(page_path, width=1200, height=900)
        try:
            assert not page.requests() and not page.errors()
            IMAGES.mkdir(parents=True, exist_ok=True)
            for name, selector in PARTS.items():
                box = json.loads(
                    page.evaluate(
                        f"JSON.stringify((r => [r.x, r.y + window.scrollY, r.width, r.height])"
                        f"(document.querySelector({json.dumps(selector)}).getBoundingClientRect()))"
                    )
                )
                clip = {
                    "x": box[0],
                    "y": box[1],
                    "width": box[2],
                    "height": min(box[3], MAX_HEIGHT),
                }
                (IMAGES / f"report-{name}.png").write_bytes(page.screenshot(clip))
                print(f"docs/images/report-{name}.png")
        finally:
            page.close()


if __name__ == "__main__":
    main()
