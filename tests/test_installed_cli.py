"""The installed ``jacob`` executable and ``python -m jacobcli``, run as real subprocesses."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import SAMPLES, hang_guard

import jacobcli

PLANAR = SAMPLES / "planar_2r.urdf"


def jacob_executable() -> Path:
    found = shutil.which("jacob")
    beside = Path(sys.executable).with_name("jacob")
    for candidate in (beside, Path(found) if found else None):
        if candidate is not None and candidate.exists():
            return candidate
    pytest.fail("the jacob console script is not installed next to this Python (make install)")


def clean_environ() -> dict[str, str]:
    drop = ("NO_COLOR", "FORCE_COLOR", "ROS_PACKAGE_PATH", "AMENT_PREFIX_PATH")
    return {k: v for k, v in os.environ.items() if k not in drop and not k.startswith("JACOB_")}


def run(command: list[str], stdin: bytes | None = None) -> subprocess.CompletedProcess[bytes]:
    return subprocess.run(
        command,
        input=stdin,
        capture_output=True,
        env=clean_environ(),
        timeout=hang_guard(60),
        check=False,
    )


def test_console_script_version_and_inspect() -> None:
    exe = str(jacob_executable())
    version = run([exe, "--version"])
    assert version.returncode == 0
    assert version.stdout.decode() == f"jacob {jacobcli.__version__}\n"
    result = run([exe, "inspect", str(PLANAR), "--frame", "tip", "--q", "0.3,0.4", "--json"])
    assert result.returncode == 0, result.stderr
    assert result.stderr == b""
    doc = json.loads(result.stdout)
    assert doc["model"]["nv"] == 2 and doc["frame"]["name"] == "tip"


def test_console_script_table_is_plain_when_piped_and_reads_stdin() -> None:
    exe = str(jacob_executable())
    result = run([exe, "inspect", "-", "--frame", "tip", "--tree"], stdin=PLANAR.read_bytes())
    assert result.returncode == 0, result.stderr
    assert b"\x1b" not in result.stdout
    assert b"<stdin>" in result.stdout and b"Jacobian (local-world-aligned)" in result.stdout


def test_console_script_error_exit_codes() -> None:
    exe = str(jacob_executable())
    malformed = run([exe, "inspect", str(SAMPLES / "broken" / "malformed.urdf")])
    assert malformed.returncode == 2
    lines = malformed.stderr.decode().splitlines()
    assert len(lines) == 1 and lines[0].startswith("jacob: error: ") and ":27: " in lines[0]
    assert malformed.stdout == b""
    usage = run([exe, "inspect", str(PLANAR), "--bogus"])
    assert usage.returncode == 2 and b"Traceback" not in usage.stderr


def test_python_dash_m() -> None:
    version = run([sys.executable, "-m", "jacobcli", "--version"])
    assert version.returncode == 0
    assert version.stdout.decode().strip() == f"jacob {jacobcli.__version__}"
    missing = run([sys.executable, "-m", "jacobcli", "inspect", "absent.urdf"])
    assert missing.returncode == 2
    assert missing.stderr.decode() == "jacob: error: absent.urdf: no such file\n"


@pytest.mark.parametrize("fmt", ["table", "json"])
def test_closed_pipe_ends_quietly_with_exit_0(tmp_path, fmt) -> None:
    """``jacob ... | head``: rich and Typer would turn EPIPE into exit 1 ("problems found")."""
    links = "".join(f'<link name="leaf_{i}"/>' for i in range(3000))
    joints = "".join(
        f'<joint name="j{i}" type="fixed"><parent link="base"/><child link="leaf_{i}"/></joint>'
        for i in range(3000)
    )
    path = tmp_path / "star.urdf"
    path.write_text(f'<robot name="star"><link name="base"/>{links}{joints}</robot>')
    command = [str(jacob_executable()), "inspect", str(path), "--frames", "--format", fmt]
    with subprocess.Popen(
        command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=clean_environ()
    ) as process:
        assert process.stdout is not None and process.stderr is not None
        assert process.stdout.read(64)
        process.stdout.close()
        stderr = process.stderr.read()
        code = process.wait(timeout=hang_guard(60))
    assert code == 0, stderr
    assert b"Traceback" not in stderr and b"Exception ignored" not in stderr


def test_numpy_runtime_warnings_stay_off_stderr(tmp_path) -> None:
    """Overflow notes from numpy or the parsers are noise next to jacob's own non-finite report."""
    import subprocess
    import sys
    from pathlib import Path

    samples = Path(__file__).resolve().parents[1] / "sample_urdfs"
    text = (samples / "planar_2r.urdf").read_text()
    far = tmp_path / "far.urdf"
    far.write_text(
        text.replace('<origin xyz="1.0 0 0" rpy="0 0 0"/>', '<origin xyz="1e308 1e308 0"/>')
    )
    jacob = Path(sys.executable).with_name("jacob")
    for args in (["inspect", str(far), "-f", "tip", "--json"], ["check", str(far)]):
        done = subprocess.run(
            [str(jacob), *args],
            capture_output=True,
            text=True,
            timeout=hang_guard(120),
            check=False,
        )
        assert done.returncode in (0, 1), done.stderr
        assert "RuntimeWarning" not in done.stderr and "Traceback" not in done.stderr
