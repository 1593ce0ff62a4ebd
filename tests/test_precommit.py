"""The pre-commit hook manifest, run as pre-commit would (installed ``jacob``, a subprocess)."""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import yaml
from conftest import hang_guard

ROOT = Path(__file__).resolve().parent.parent
JACOB = Path(sys.executable).parent / "jacob"
SAMPLES = ROOT / "sample_urdfs"


def hook() -> dict:
    (entry,) = yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())
    return entry


def run_hook(*files: Path | str, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    """Run the hook as pre-commit does: ``entry + args + files``, the installed ``jacob``."""
    assert JACOB.exists(), f"the jacob console script is not installed at {JACOB}"
    entry = hook()
    command = shlex.split(entry["entry"]) + list(entry.get("args", []))
    assert command[0] == "jacob"
    env = {k: v for k, v in os.environ.items() if not k.startswith("JACOB_")}
    return subprocess.run(
        [str(JACOB), *command[1:], *map(str, files)],
        capture_output=True,
        text=True,
        cwd=cwd,
        env=env,
        timeout=hang_guard(120),
        check=False,
    )


def test_manifest() -> None:
    entry = hook()
    assert entry["id"] == "jacob-check" and entry["language"] == "python"
    pattern = re.compile(entry["files"])
    for name in ("robot.urdf", "arm.urdf.xacro", "ARM.URDF", "Robot.Urdf.Xacro", "m.XACRO"):
        assert pattern.search(name), name  # case-insensitive
    assert not pattern.search("robot.urdf.bak") and not pattern.search("notes.md")
    command = shlex.split(entry["entry"]) + entry["args"]
    assert "--force-exclude" in command and "--skip-non-robots" in command
    assert command[command.index("--format") + 1] == "concise"
    assert entry["args"][-1] == "--", "the file list must follow '--'"


def test_good_samples_pass_and_macro_files_are_skipped_and_counted() -> None:
    result = run_hook(SAMPLES / "arm7.urdf", SAMPLES / "xacro_arm" / "urdf" / "macros.xacro")
    assert result.returncode == 0, result.stdout + result.stderr
    assert "(1 file checked; 1 skipped: 1 macro library)" in result.stdout


def test_bad_samples_fail_with_one_line_per_finding() -> None:
    bad = [SAMPLES / "broken" / "zero_axis.urdf", SAMPLES / "broken" / "malformed.urdf"]
    result = run_hook(SAMPLES / "arm7.urdf", *bad)
    assert result.returncode == 1, result.stdout + result.stderr
    findings = [line for line in result.stdout.splitlines() if " [error] " in line]
    assert any(line.startswith(f"{bad[0]}:") and " J111 " in line for line in findings)
    assert any(line.startswith(f"{bad[1]}:27:1: J001 ") for line in findings)


def test_a_file_named_like_an_option_is_a_file(tmp_path: Path) -> None:
    shutil.copy(SAMPLES / "broken" / "zero_axis.urdf", tmp_path / "-x.urdf")
    shutil.copy(SAMPLES / "planar_2r.urdf", tmp_path / "Planar.URDF")
    result = run_hook("-x.urdf", "Planar.URDF", cwd=tmp_path)
    assert result.returncode == 1, result.stdout + result.stderr
    assert any(
        line.startswith("-x.urdf:") and " J111 " in line for line in result.stdout.splitlines()
    )
    assert "in 1 of 2 files checked" in result.stdout


def test_configured_exclude_applies_to_the_files_pre_commit_names(tmp_path: Path) -> None:
    (tmp_path / "legacy").mkdir()
    shutil.copy(SAMPLES / "broken" / "zero_axis.urdf", tmp_path / "legacy" / "old.urdf")
    shutil.copy(SAMPLES / "planar_2r.urdf", tmp_path / "arm.urdf")
    (tmp_path / "pyproject.toml").write_text('[tool.jacob]\nexclude = ["legacy"]\n')
    result = run_hook("legacy/old.urdf", "arm.urdf", cwd=tmp_path)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "legacy/old.urdf" not in result.stdout
    assert "(1 file checked)" in result.stdout
