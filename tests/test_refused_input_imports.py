"""A refused robot file is refused by lxml alone: Pinocchio and yourdfpy are never imported."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import run_import_probe

SAMPLES = Path(__file__).resolve().parents[1] / "sample_urdfs"


@pytest.mark.parametrize(
    "command",
    [
        ["inspect"],
        ["svd"],
        ["torque", "--wrench", "1,0,0,0,0,0"],
        ["fd-check"],
        ["ik-step", "--twist", "0 0 0.01 0 0 0"],
        ["ik-step", "--target-xyz", "0.1,0,0.2", "--target-rpy", "0,0,1"],
        ["compare", "--jacobian", "not-read.json"],
    ],
    ids=lambda c: " ".join(c[:2]) if c[0] == "ik-step" else c[0],
)
def test_a_broken_tree_is_refused_without_importing_pinocchio(command: list[str]) -> None:
    code, modules = run_import_probe(*command, str(SAMPLES / "broken" / "cycle.urdf"))
    assert code == 2
    assert "lxml" in modules  # it was parsed and validated...
    # ...and no kinematics library was loaded (numpy may be: the inertia checks use it)
    assert not {"pinocchio", "yourdfpy", "trimesh"} & modules


def test_inspect_of_a_valid_file_still_builds_the_model() -> None:
    code, modules = run_import_probe("inspect", str(SAMPLES / "planar_2r.urdf"), "--json")
    assert code == 0 and "pinocchio" in modules
