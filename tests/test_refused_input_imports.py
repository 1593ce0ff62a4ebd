"""A refused robot file is refused by lxml alone: Pinocchio and yourdfpy are never imported."""

from __future__ import annotations

from pathlib import Path

from test_startup_imports import _run

BROKEN = Path(__file__).resolve().parents[1] / "sample_urdfs" / "broken"


def test_inspect_refuses_a_broken_tree_without_importing_pinocchio() -> None:
    code, modules = _run("inspect", str(BROKEN / "cycle.urdf"))
    assert code == 2
    assert "lxml" in modules  # it was parsed and validated...
    # ...and no kinematics library was loaded (numpy may be: the inertia checks use it)
    assert not {"pinocchio", "yourdfpy", "trimesh"} & modules


def test_inspect_of_a_valid_file_still_builds_the_model() -> None:
    code, modules = _run("inspect", str(BROKEN.parent / "planar_2r.urdf"), "--json")
    assert code == 0 and "pinocchio" in modules
