"""A refused robot file is refused by lxml alone: Pinocchio and yourdfpy are never imported."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

SAMPLES = Path(__file__).resolve().parents[1] / "sample_urdfs"
PROBE = """
import json, sys
from jacobcli.cli.main import main
code = main(sys.argv[1:])
sys.stdout.flush()
sys.stderr.write("\\nMODULES " + json.dumps(sorted({m.split('.')[0] for m in sys.modules})) + "\\n")
sys.stderr.write("CODE " + str(code) + "\\n")
"""


def run_probe(*args: str) -> tuple[int, set[str]]:
    """Run jacob in a fresh interpreter; its exit code and the top-level modules it imported."""
    done = subprocess.run(
        [sys.executable, "-c", PROBE, *args], capture_output=True, text=True, timeout=120
    )
    lines = done.stderr.splitlines()
    modules = next(line for line in lines if line.startswith("MODULES "))
    code = next(line for line in lines if line.startswith("CODE "))
    return int(code.split()[1]), set(json.loads(modules.split(" ", 1)[1]))


@pytest.mark.parametrize(
    "command", [["inspect"], ["svd"], ["torque", "--wrench", "1,0,0,0,0,0"]], ids=lambda c: c[0]
)
def test_a_broken_tree_is_refused_without_importing_pinocchio(command: list[str]) -> None:
    code, modules = run_probe(*command, str(SAMPLES / "broken" / "cycle.urdf"))
    assert code == 2
    assert "lxml" in modules  # it was parsed and validated...
    # ...and no kinematics library was loaded (numpy may be: the inertia checks use it)
    assert not {"pinocchio", "yourdfpy", "trimesh"} & modules


def test_inspect_of_a_valid_file_still_builds_the_model() -> None:
    code, modules = run_probe("inspect", str(SAMPLES / "planar_2r.urdf"), "--json")
    assert code == 0 and "pinocchio" in modules
