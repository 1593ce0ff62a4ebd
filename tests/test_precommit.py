"""The pre-commit hook manifest, run as pre-commit would (installed ``jacob``, a subprocess)."""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from conftest import hang_guard

ROOT = Path(__file__).resolve().parent.parent
JACOB = Path(sys.executable).parent / "jacob"
SAMPLES = ROOT / "sample_urdfs"


def hook() -> dict:
    (entry,) = yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())
    return entry


def run_hook(*files: Path) -> subprocess.CompletedProcess[str]:
    entry = hook()
    command = shlex.split(entry["entry"]) + list(entry.get("args", []))
    assert command[0] == "jacob"
    env = {k: v for k, v in os.environ.items() if not k.startswith("JACOB_")}
    return subprocess.run(
        [str(JACOB), *command[1:], *map(str, files)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
        timeout=hang_guard(120),
        check=False,
    )


def test_manifest() -> None:
    entry = hook()
    assert entry["id"] == "jacob-check" and entry["language"] == "python"
    pattern = re.compile(entry["files"])
    assert pattern.search("robot.urdf") and pattern.search("arm.urdf.xacro")
    assert not pattern.search("robot.urdf.bak")
    assert "--format" in entry["args"] and "concise" in entry["args"]


@pytest.mark.skipif(not JACOB.exists(), reason="jacob is not installed in this environment")
def test_good_samples_pass_and_macro_files_are_skipped() -> None:
    result = run_hook(SAMPLES / "arm7.urdf", SAMPLES / "xacro_arm" / "urdf" / "macros.xacro")
    assert result.returncode == 0, result.stdout + result.stderr
    assert "All checks passed (1 file checked)." in result.stdout


@pytest.mark.skipif(not JACOB.exists(), reason="jacob is not installed in this environment")
def test_bad_samples_fail_with_one_line_per_finding() -> None:
    bad = [SAMPLES / "broken" / "zero_axis.urdf", SAMPLES / "broken" / "malformed.urdf"]
    result = run_hook(SAMPLES / "arm7.urdf", *bad)
    assert result.returncode == 1, result.stdout + result.stderr
    findings = [line for line in result.stdout.splitlines() if " [error] " in line]
    assert any(line.startswith(f"{bad[0]}:") and " J111 " in line for line in findings)
    assert any(line.startswith(f"{bad[1]}:27:1: J001 ") for line in findings)
