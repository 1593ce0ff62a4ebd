"""Reading the input bytes: a file path or ``-`` for standard input, with a size cap."""

from __future__ import annotations

import fcntl
import hashlib
import os
import select
import stat
import sys
from pathlib import Path
from typing import BinaryIO, NamedTuple

from jacobcli.errors import InputError, ResourceLimitError, UsageError

FIFO_WAIT_SECONDS = 30.0
"""How long a named pipe given as the input may stay silent before jacob gives up on it."""


class SourceBytes(NamedTuple):
    """Raw input: its bytes, the name to show in messages, and its path (None for stdin)."""

    data: bytes
    display_name: str
    path: Path | None

    @property
    def sha256(self) -> str:
        """Hex SHA-256 of the raw input bytes."""
        return hashlib.sha256(self.data).hexdigest()


def read_source(location: str, max_bytes: int) -> SourceBytes:
    """Read ``location`` (a path, or ``-`` for stdin) refusing more than ``max_bytes``."""
    if location == "-":
        if sys.stdin is None:  # the process started with descriptor 0 closed
            raise InputError("standard input is closed: nothing to read", file="<stdin>")
        if sys.stdin.isatty():
            raise UsageError(
                "'-' reads the robot from standard input, which is a terminal: pipe or redirect "
                "a file into jacob (jacob inspect - < robot.urdf), or give its path"
            )
        try:
            data = sys.stdin.buffer.read(max_bytes + 1)
        except OSError as error:
            raise InputError(
                f"cannot read standard input: {error.strerror or error}", file="<stdin>"
            ) from error
        return _checked(data, "<stdin>", None, max_bytes)
    path = Path(location)
    if path.is_dir():
        raise InputError("is a directory, not a robot description", file=location)
    return _checked(read_file(path, max_bytes), location, path, max_bytes)


def read_file(path: Path, max_bytes: int) -> bytes:
    """The bytes of ``path``, at most ``max_bytes + 1`` of them (the caller judges the size).

    A named pipe is waited on for at most :data:`FIFO_WAIT_SECONDS`; errors are
    :class:`~jacobcli.errors.InputError` naming the file.
    """
    location = str(path)
    if not path.exists():
        raise InputError("no such file", file=location)
    try:
        with _open_without_waiting(path) as handle:
            data = handle.read(max_bytes + 1)
    except OSError as error:
        raise InputError(f"cannot read: {error.strerror or error}", file=location) from error
    if not data and stat.S_ISFIFO(path.stat().st_mode):
        raise InputError("a named pipe closed with nothing written to it", file=location)
    return data


def read_capped(path: Path, max_bytes: int, what: str) -> bytes:
    """The bytes of ``path``; :class:`~jacobcli.errors.ResourceLimitError` above ``max_bytes``.

    ``what`` names the input in the message (``configuration file``, ``Jacobian file``).
    """
    data = read_file(path, max_bytes)
    if len(data) > max_bytes:
        raise ResourceLimitError(
            "max_bytes", f"{what} is larger than {max_bytes} bytes", file=str(path)
        )
    return data


def _open_without_waiting(path: Path) -> BinaryIO:
    """Open ``path`` for reading, waiting at most :data:`FIFO_WAIT_SECONDS` on a named pipe.

    Opening a FIFO for reading blocks until some writer opens it, possibly forever. Opened
    non-blocking, a pipe being written (``<(xacro robot.xacro)``, a generator started before or
    just after jacob) reads as usual once its first bytes arrive; one that stays silent is
    refused after the wait instead of hanging.
    """
    descriptor = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
    try:
        if stat.S_ISFIFO(os.fstat(descriptor).st_mode):
            waiting = select.poll()
            waiting.register(descriptor, select.POLLIN)
            if not waiting.poll(int(FIFO_WAIT_SECONDS * 1000)):
                raise InputError(
                    f"a named pipe nobody wrote to within {FIFO_WAIT_SECONDS:g} s", file=str(path)
                )
        flags = fcntl.fcntl(descriptor, fcntl.F_GETFL)
        fcntl.fcntl(descriptor, fcntl.F_SETFL, flags & ~os.O_NONBLOCK)
        return os.fdopen(descriptor, "rb")
    except BaseException:
        os.close(descriptor)
        raise


def _checked(data: bytes, display: str, path: Path | None, max_bytes: int) -> SourceBytes:
    if len(data) > max_bytes:
        raise ResourceLimitError(
            "max_bytes", f"input is larger than {max_bytes} bytes", file=display
        )
    return SourceBytes(data=data, display_name=display, path=path)
