"""Reading the input: named pipes never hang jacob, a terminal on stdin is refused."""

from __future__ import annotations

import io
import os
import threading
import time
from pathlib import Path

import pytest
from conftest import SAMPLES, hang_guard

from jacobcli.errors import InputError, ResourceLimitError, UsageError
from jacobcli.loading import source
from jacobcli.loading.source import read_source

TEXT = (SAMPLES / "planar_2r.urdf").read_bytes()


def _writer(path: Path, data: bytes, delay: float) -> threading.Thread:
    def write() -> None:
        time.sleep(delay)
        with path.open("wb") as pipe:  # blocks until jacob has the pipe open for reading
            pipe.write(data)

    thread = threading.Thread(target=write, daemon=True)
    thread.start()
    return thread


def test_a_pipe_written_a_little_later_is_read_whole(tmp_path: Path) -> None:
    pipe = tmp_path / "robot.urdf"
    os.mkfifo(pipe)
    writer = _writer(pipe, TEXT, 0.3)
    read = read_source(str(pipe), 1 << 20)
    writer.join(5)
    assert read.data == TEXT and read.path == pipe


def test_a_pipe_nobody_writes_to_is_refused_after_the_wait(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    pipe = tmp_path / "silent.urdf"
    os.mkfifo(pipe)
    monkeypatch.setattr(source, "FIFO_WAIT_SECONDS", 0.2)
    started = time.monotonic()
    with pytest.raises(InputError, match=r"a named pipe nobody wrote to within 0\.2 s"):
        read_source(str(pipe), 1 << 20)
    assert time.monotonic() - started < hang_guard()


def test_a_pipe_closed_without_data_says_so(tmp_path: Path) -> None:
    pipe = tmp_path / "empty.urdf"
    os.mkfifo(pipe)
    writer = _writer(pipe, b"", 0.1)
    with pytest.raises(InputError, match="closed with nothing written"):
        read_source(str(pipe), 1 << 20)
    writer.join(5)


def test_a_terminal_on_standard_input_is_refused(monkeypatch: pytest.MonkeyPatch) -> None:
    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    monkeypatch.setattr("sys.stdin", Terminal())
    with pytest.raises(UsageError, match="standard input, which is a terminal"):
        read_source("-", 1 << 20)


def test_a_regular_file_and_the_size_cap() -> None:
    read = read_source(str(SAMPLES / "planar_2r.urdf"), 1 << 20)
    assert read.data == TEXT
    with pytest.raises(ResourceLimitError, match="larger than 10 bytes"):
        read_source(str(SAMPLES / "planar_2r.urdf"), 10)
