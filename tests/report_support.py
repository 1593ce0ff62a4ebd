"""Making ``jacob report`` pages in tests and reading their embedded data back."""

from __future__ import annotations

import json
import re
from pathlib import Path

from conftest import run_jacob

DATA = re.compile(r'<script type="application/json" id="jacob-data">(.*?)</script>', re.S)


def make_report(path: Path | str, out: Path, *args: str) -> tuple[str, dict]:
    """Run ``jacob report`` (exit 0 required) and return the page and its embedded data."""
    done = run_jacob(["report", str(path), "-o", str(out), *args])
    assert done.code == 0, done.stderr
    assert done.stdout == ""
    assert f"report written to {out}" in done.stderr
    page = out.read_text(encoding="utf-8")
    return page, embedded(page)


def embedded(page: str) -> dict:
    """The ``jacob-data`` JSON block of a page (exactly one)."""
    blocks = DATA.findall(page)
    assert len(blocks) == 1
    assert "<" not in blocks[0]  # nothing in the data can close the script element
    return json.loads(blocks[0])
