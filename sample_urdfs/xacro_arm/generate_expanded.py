"""Regenerate urdf/arm_expanded.urdf from urdf/arm.urdf.xacro (default args).

Run from anywhere:  .venv/bin/python sample_urdfs/xacro_arm/generate_expanded.py

PyPI xacro resolves ``$(find pkg)`` through ament_index_python, which is not installed
here, so ``$(find jacob_sample_arm)`` is patched to resolve to this package directory for
the duration of the expansion.
"""

from __future__ import annotations

from pathlib import Path

import xacro
from xacro import substitution_args

PKG_DIR = Path(__file__).resolve().parent
PKG_NAME = "jacob_sample_arm"
HEADER = (
    "<!--\n"
    "  GENERATED FILE, do not edit by hand.\n"
    "  The plain URDF that urdf/arm.urdf.xacro (package jacob_sample_arm) expands to with\n"
    "  default args (prefix='', upper_len=0.35, fore_len=0.30). Generated with PyPI xacro's\n"
    "  xacro.process_file, $(find jacob_sample_arm) resolved to the package directory, by\n"
    "  sample_urdfs/xacro_arm/generate_expanded.py.\n"
    "-->\n"
)


def expand(mappings: dict[str, str] | None = None) -> str:
    """Expand arm.urdf.xacro; ``mappings`` overrides xacro args (e.g. {"upper_len": "0.5"})."""
    original = substitution_args._eval_find

    def _find(pkg: str) -> str:
        if pkg == PKG_NAME:
            return str(PKG_DIR)
        return original(pkg)

    substitution_args._eval_find = _find
    try:
        doc = xacro.process_file(str(PKG_DIR / "urdf" / "arm.urdf.xacro"), mappings=mappings or {})
    finally:
        substitution_args._eval_find = original
    body = doc.documentElement.toprettyxml(indent="  ")
    return '<?xml version="1.0"?>\n' + HEADER + body


if __name__ == "__main__":
    out = PKG_DIR / "urdf" / "arm_expanded.urdf"
    out.write_text(expand())
    print(f"wrote {out}")
