"""Streams, files and signals: the installed ``jacob`` on a hostile machine.

Closed or full standard streams, a full or read-only disk, planted symbolic links, an output
naming an input, SIGTERM and SIGINT during ``check --jobs`` and xacro expansion, a deleted
working directory. The full and read-only disks are tmpfs mounts (root only: elsewhere those
tests skip, saying why). Every wall-clock limit is a hang guard.
"""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from conftest import SAMPLES, hang_guard

JACOB = Path(sys.executable).with_name("jacob")
ROBOT = SAMPLES / "arm7.urdf"
GUARD = hang_guard(120)


def _run(args: list[str], **kwargs: object) -> subprocess.CompletedProcess[bytes]:
    """The installed jacob with ``args``; ``kwargs`` go to subprocess.run (streams, cwd)."""
    options: dict[str, object] = {"capture_output": True, "timeout": GUARD, **kwargs}
    if "stdout" in options or "stderr" in options:
        options.pop("capture_output")
        options.setdefault("stdout", subprocess.PIPE)
        options.setdefault("stderr", subprocess.PIPE)
    return subprocess.run([str(JACOB), *args], **options)  # type: ignore[call-overload,no-any-return]


def _closed(fd: int) -> dict[str, object]:
    """subprocess options that start jacob with descriptor ``fd`` closed."""

    def close() -> None:
        os.close(fd)

    return {"preexec_fn": close}


def _error(run: subprocess.CompletedProcess[bytes]) -> str:
    lines = run.stderr.decode("utf-8", "replace").splitlines()
    errors = [line for line in lines if line.startswith("jacob: error: ")]
    assert len(errors) == 1, lines
    return errors[0]


# ----- standard streams ---------------------------------------------------------------------


def test_closed_stdout_is_exit_2_said_on_stderr() -> None:
    run = _run(["inspect", str(ROBOT)], stdout=None, stderr=subprocess.PIPE, **_closed(1))
    assert run.returncode == 2, run.stderr
    assert "cannot write to standard output: it is closed" in _error(run)


@pytest.mark.parametrize("command", [["inspect"], ["inspect", "--json"], ["check"], ["svd"]])
def test_full_stdout_is_exit_2(command: list[str]) -> None:
    with open("/dev/full", "wb") as full:
        run = _run([*command, str(ROBOT)], stdout=full)
    assert run.returncode == 2, run.stderr
    assert "No space left on device" in _error(run)
    assert b"Traceback" not in run.stderr and b"Exception ignored" not in run.stderr


@pytest.mark.parametrize(("path", "code"), [(ROBOT, 0), (SAMPLES / "missing.urdf", 2)])
def test_closed_or_full_stderr_keeps_the_exit_code(path: Path, code: int) -> None:
    closed = _run(["inspect", str(path)], stdout=subprocess.DEVNULL, stderr=None, **_closed(2))
    assert closed.returncode == code
    with open("/dev/full", "wb") as full:
        run = _run(["inspect", str(path)], stdout=subprocess.DEVNULL, stderr=full)
    assert run.returncode == code


def test_closed_stdin_is_a_clear_error() -> None:
    run = _run(["inspect", "-"], stdin=None, **_closed(0))
    assert run.returncode == 2
    assert "<stdin>: standard input is closed" in _error(run)
    assert _run(["inspect", str(ROBOT)], stdin=None, **_closed(0)).returncode == 0


def test_a_closed_stdout_is_never_taken_by_an_output_file(tmp_path: Path) -> None:
    """With descriptor 1 closed, ``-o`` must not become "stdout" (descriptors 0-2 reserved)."""
    report = tmp_path / "report.txt"
    run = _run(
        ["check", str(ROBOT), "-o", str(report)], stdout=None, stderr=subprocess.PIPE, **_closed(1)
    )
    assert run.returncode == 0, run.stderr
    assert report.read_text(encoding="utf-8").startswith("All checks passed"), report.read_text()


def test_deleted_working_directory_is_a_clear_error(tmp_path: Path) -> None:
    gone = tmp_path / "gone"
    gone.mkdir()

    def enter_and_delete() -> None:
        os.chdir(gone)
        os.rmdir(gone)

    run = _run(["check", "."], preexec_fn=enter_and_delete)
    assert run.returncode == 2
    assert "working directory no longer exists" in _error(run)


# ----- output files -------------------------------------------------------------------------


def _temporary_files(directory: Path) -> list[str]:
    return sorted(p.name for p in directory.iterdir() if p.name.endswith(".tmp"))


@pytest.mark.parametrize(
    ("args", "name"),
    [
        (["check", "-o"], "robot.urdf"),
        (["check", "--output-format", "sarif:"], "robot.urdf"),
        (["report", "-o"], "robot.urdf"),
        (["compare", "--export"], "robot.json"),  # --export takes its format from the name
    ],
    ids=["check", "check-extra", "report", "compare-export"],
)
def test_an_output_never_overwrites_an_input(args: list[str], name: str, tmp_path: Path) -> None:
    robot = tmp_path / name
    robot.write_bytes(ROBOT.read_bytes())
    *head, last = args
    option = [last, str(robot)] if not last.endswith(":") else [last + str(robot)]
    run = _run([head[0], str(robot), *head[1:], *option])
    assert run.returncode == 2, run.stderr
    assert "is an input file: refusing to overwrite it" in _error(run)
    assert robot.read_bytes() == ROBOT.read_bytes()


@pytest.mark.parametrize("command", ["check", "report", "compare"])
def test_a_planted_symlink_is_replaced_not_written_through(command: str, tmp_path: Path) -> None:
    outside = tmp_path / "outside"
    outside.mkdir()
    secret = outside / "secret.txt"
    secret.write_text("do not touch\n", encoding="utf-8")
    repo = tmp_path / "repo"
    repo.mkdir()
    name = {"check": "report.txt", "report": "report.html", "compare": "mine.json"}[command]
    link = repo / name
    link.symlink_to(secret)
    option = {"check": "-o", "report": "-o", "compare": "--export"}[command]
    run = _run([command, str(ROBOT), option, str(link)])
    assert run.returncode == 0, run.stderr
    assert secret.read_text(encoding="utf-8") == "do not touch\n"
    assert not link.is_symlink() and link.stat().st_size > 0
    assert b"was a symbolic link to" in run.stderr
    assert _temporary_files(repo) == []


def test_links_to_streams_are_written_and_to_devices_refused(tmp_path: Path) -> None:
    to_null = tmp_path / "null.txt"
    to_null.symlink_to(os.devnull)
    assert _run(["check", str(ROBOT), "-o", str(to_null)]).returncode == 0
    assert to_null.is_symlink()  # a stream: written into, the link kept
    to_zero = tmp_path / "zero.txt"
    to_zero.symlink_to("/dev/zero")
    run = _run(["check", str(ROBOT), "-o", str(to_zero)])
    assert run.returncode == 2
    assert "not a regular file: refusing to write to it" in _error(run)


def test_missing_directory_is_exit_2_before_any_work(tmp_path: Path) -> None:
    for command, option in (("check", "-o"), ("report", "-o"), ("compare", "--export")):
        run = _run([command, str(ROBOT), option, str(tmp_path / "nowhere" / "out.json")])
        assert run.returncode == 2, run.stderr
        assert "no directory" in _error(run)


@contextlib.contextmanager
def _tmpfs(path: Path, options: str) -> Iterator[Path]:
    """A tmpfs mounted at ``path`` (root only: skips with the reason otherwise)."""
    path.mkdir()
    if os.geteuid() != 0:
        pytest.skip("a full or read-only disk needs a tmpfs mount, which needs root")
    mounted = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", options, "tmpfs", str(path)], capture_output=True
    )
    if mounted.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {mounted.stderr.decode().strip()}")
    try:
        yield path
    finally:
        subprocess.run(["umount", str(path)], check=True)


@pytest.mark.parametrize(
    "args",
    [
        ["check", "--format", "json", "-o"],
        ["report", "-o"],
        ["compare", "--samples", "500", "--export"],
    ],
    ids=["check", "report", "compare-export"],
)
def test_a_full_disk_leaves_the_previous_file_and_no_temporary(
    args: list[str], tmp_path: Path
) -> None:
    with _tmpfs(tmp_path / "disk", "size=64k") as disk:
        name = "out.json" if args[0] != "report" else "out.html"
        target = disk / name
        target.write_text("previous\n", encoding="utf-8")
        _fill(disk / "filler")
        run = _run([args[0], str(ROBOT), *args[1:], str(target)])
        assert run.returncode == 2, run.stderr
        assert "No space left on device" in _error(run)
        assert target.read_text(encoding="utf-8") == "previous\n"
        assert _temporary_files(disk) == []


def _fill(path: Path) -> None:
    """Write ``path`` until its disk is full (whatever the size of the report to come)."""
    with open(path, "wb", buffering=0) as filler:
        with contextlib.suppress(OSError):
            while True:
                filler.write(bytes(4096))
        with contextlib.suppress(OSError):
            while True:
                filler.write(b"x")


def test_a_read_only_directory_is_exit_2(tmp_path: Path) -> None:
    with _tmpfs(tmp_path / "disk", "size=1m,ro") as disk:
        run = _run(["check", str(ROBOT), "-o", str(disk / "report.txt")])
        assert run.returncode == 2
        assert "Read-only file system" in _error(run)


def test_an_interrupted_write_leaves_no_temporary_file(tmp_path: Path) -> None:
    """KeyboardInterrupt (or Terminated) while writing: the target is untouched, no .tmp left."""
    from jacobcli.output.files import write_file

    target = tmp_path / "report.txt"
    target.write_text("previous\n", encoding="utf-8")

    def interrupted(stream: object) -> None:
        stream.write(b"half a report")  # type: ignore[attr-defined]
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        write_file(target, interrupted)
    assert target.read_text(encoding="utf-8") == "previous\n"
    assert _temporary_files(tmp_path) == []


# ----- signals ------------------------------------------------------------------------------


def _slow_chains(directory: Path, count: int, dofs: int = 150) -> None:
    moving = '<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>'
    parts = ['<robot name="chain">\n<link name="l0"/>\n']
    for i in range(1, dofs + 1):
        parts.append(
            f'<link name="l{i}"/><joint name="j{i}" type="revolute"><parent link="l{i - 1}"/>'
            f'<child link="l{i}"/><origin xyz="0 0 0.01"/>{moving}</joint>\n'
        )
    parts.append("</robot>\n")
    for k in range(count):
        (directory / f"chain{k}.urdf").write_text("".join(parts), encoding="utf-8")


def _children(pid: int) -> set[int]:
    found: set[int] = set()
    for task in Path(f"/proc/{pid}/task").iterdir():
        with contextlib.suppress(OSError):
            found |= {int(c) for c in (task / "children").read_text().split()}
    return found


def _alive(pid: int) -> bool:
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return False
    return "\nState:\tZ" not in status and "\nState:\tX" not in status


def _wait_for(condition: object, what: str) -> None:
    deadline = time.monotonic() + GUARD
    while not condition():  # type: ignore[operator]
        assert time.monotonic() < deadline, f"timed out waiting for {what}"
        time.sleep(0.05)


def _interruptible() -> None:
    """SIGINT as a terminal gives it: a runner started in the background ignores it, and a
    program started with SIGINT ignored keeps it ignored (as jacob does, like every program)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.mark.parametrize(("number", "code"), [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_a_signal_ends_check_jobs_and_every_worker(number: int, code: int, tmp_path: Path) -> None:
    _slow_chains(tmp_path, 8)
    process = subprocess.Popen(
        [str(JACOB), "check", "--jobs", "4", str(tmp_path)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        start_new_session=True,
        restore_signals=True,
        preexec_fn=_interruptible,
    )
    try:
        _wait_for(
            lambda: process.poll() is not None or len(_children(process.pid)) == 4, "four workers"
        )
        assert process.poll() is None, "jacob ended before it started its four workers"
        workers = _children(process.pid)
        process.send_signal(number)
        _, stderr = process.communicate(timeout=GUARD)
        assert process.returncode == code, stderr
        assert b"Traceback" not in stderr
        _wait_for(lambda: not any(_alive(w) for w in workers), "the workers to end")
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGKILL)


def test_workers_die_with_a_killed_parent(tmp_path: Path) -> None:
    """SIGKILL cannot be handled: the kernel ends the workers (PR_SET_PDEATHSIG)."""
    _slow_chains(tmp_path, 8)
    process = subprocess.Popen(
        [str(JACOB), "check", "--jobs", "4", str(tmp_path)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    try:
        _wait_for(
            lambda: process.poll() is not None or len(_children(process.pid)) == 4, "four workers"
        )
        assert process.poll() is None, "jacob ended before it started its four workers"
        workers = _children(process.pid)
        process.kill()
        process.wait(timeout=GUARD)
        _wait_for(lambda: not any(_alive(w) for w in workers), "the workers to end")
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGKILL)


XACRO_BOMB = """<?xml version="1.0"?>
<robot name="x" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="base"/>
  <link name="${9**9**9}"/>
</robot>
"""


def test_sigterm_during_xacro_ends_the_xacro_child(tmp_path: Path) -> None:
    source = tmp_path / "bomb.urdf.xacro"
    source.write_text(XACRO_BOMB, encoding="utf-8")
    process = subprocess.Popen(
        [str(JACOB), "inspect", str(source)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        start_new_session=True,
    )
    try:
        _wait_for(lambda: bool(_children(process.pid)), "the xacro child")
        children = _children(process.pid)
        process.terminate()
        _, stderr = process.communicate(timeout=GUARD)
        assert process.returncode == 143, stderr
        assert b"terminated (SIGTERM)" in stderr
        _wait_for(lambda: not any(_alive(c) for c in children), "the xacro child to end")
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, signal.SIGKILL)


def test_a_signal_during_a_fork_is_raised_after_it_not_swallowed() -> None:
    """Held over the fork (where an at-fork hook would print and drop the exception), then
    raised in the caller once the fork is done."""
    from jacobcli.children import signals_held

    reached_the_end_of_the_block = False
    # a runner started in the background inherits SIGINT ignored: use Python's own handler here
    saved = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        with pytest.raises(KeyboardInterrupt), signals_held():
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)  # the handler would have run by now, were SIGINT not held
            reached_the_end_of_the_block = True
    finally:
        signal.signal(signal.SIGINT, saved)
    assert reached_the_end_of_the_block
    assert signal.SIGINT not in signal.pthread_sigmask(signal.SIG_BLOCK, [])
