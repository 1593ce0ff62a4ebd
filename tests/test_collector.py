"""Cyclic garbage collection is paused during start-up and back on once the work begins."""

from __future__ import annotations

import gc
import subprocess
import sys
from collections.abc import Iterator

import pytest
from conftest import SAMPLES, hang_guard

from jacobcli.cli import collector, runtime
from jacobcli.cli.main import main
from jacobcli.cli.options import CommonArgs


@pytest.fixture(autouse=True)
def _restore_collector() -> Iterator[None]:
    was_enabled = gc.isenabled()
    yield
    collector._paused = False
    gc.unfreeze()
    if was_enabled:
        gc.enable()
    else:
        gc.disable()


def test_pause_then_resume_turns_collection_back_on_and_freezes_start_up() -> None:
    gc.enable()
    collector.pause()
    assert not gc.isenabled()
    survivors = [object() for _ in range(10)] + [[] for _ in range(1000)]
    collector.resume()
    assert gc.isenabled()
    assert gc.get_freeze_count() >= len(survivors)
    collector.resume()  # a second call changes nothing
    assert gc.isenabled()


def test_a_collector_the_caller_turned_off_stays_off() -> None:
    gc.disable()
    collector.pause()
    collector.resume()
    assert not gc.isenabled()
    assert gc.get_freeze_count() == 0


def test_loading_the_robot_ends_start_up() -> None:
    gc.enable()
    collector.pause()
    robot = runtime.load_robot(CommonArgs(location=str(SAMPLES / "planar_2r.urdf")))
    assert robot.nv == 2
    assert gc.isenabled()


def test_check_resumes_collection_before_checking_files(capsys: pytest.CaptureFixture) -> None:
    gc.enable()
    collector.pause()
    code = main(["check", str(SAMPLES / "planar_2r.urdf"), "--format", "concise"])
    assert code == 0, capsys.readouterr().err
    assert gc.isenabled()


def test_the_console_script_pauses_collection_until_the_robot_is_loaded() -> None:
    """The real entry point: paused right after ``run()`` starts, on again after loading."""
    probe = """
import gc, sys
from jacobcli.cli import main as entry, runtime
seen = []
original = runtime.load_robot
def watched(common):
    seen.append(gc.isenabled())
    robot = original(common)
    seen.append(gc.isenabled())
    return robot
runtime.load_robot = watched
sys.argv = ["jacob", "inspect", sys.argv[1], "--json"]
try:
    entry.run()
except SystemExit as exit:
    print(seen, exit.code, file=sys.stderr)
"""
    done = subprocess.run(
        [sys.executable, "-c", probe, str(SAMPLES / "planar_2r.urdf")],
        capture_output=True,
        text=True,
        timeout=hang_guard(120),
        check=False,
    )
    assert done.stderr.strip().splitlines()[-1] == "[False, True] 0", done.stderr
