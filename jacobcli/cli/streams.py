"""The standard streams of one run: closed, full or gone, they give an exit code, not a crash.

- **stdout** that cannot be written (closed, ``/dev/full``, an I/O error) raises
  :class:`~jacobcli.errors.OutputError` (exit 2, said on stderr). A reader that went away
  (``jacob ... | head``, ``EPIPE``) stays what it was: the run stops quietly.
- **stderr** that cannot be written is ignored: diagnostics are lost, the exit code is not
  changed by it.
- **stdin** that is closed is ``None``: reading ``-`` then says so (exit 2).

:func:`reserve_closed_descriptors` keeps descriptors 0-2 taken (by ``/dev/null``) when the
process starts with one closed, so no file jacob opens later becomes its "stdout".
"""

from __future__ import annotations

import contextlib
import os
import sys
from collections.abc import Iterator
from typing import Any, TextIO

from jacobcli.errors import OutputError

CLOSED: set[int] = set()
"""Standard descriptors that were closed when the process started."""


def reserve_closed_descriptors() -> None:
    """Open ``/dev/null`` on every standard descriptor the process was started without."""
    for fd in (0, 1, 2):
        try:
            os.fstat(fd)
        except OSError:
            CLOSED.add(fd)
            opened = os.open(os.devnull, os.O_RDWR)  # the lowest free descriptor: this one
            if opened != fd:
                os.dup2(opened, fd)
                os.close(opened)


class _Output:
    """``sys.stdout`` whose write errors (other than a closed pipe) are an OutputError."""

    def __init__(self, stream: TextIO | None) -> None:
        self._stream = stream
        self._failure = "it is closed"

    def write(self, text: str) -> int:
        return self._call("write", text)  # type: ignore[no-any-return]

    def writelines(self, lines: Any) -> None:
        self._call("writelines", lines)

    def flush(self) -> None:
        if self._stream is not None or self._failure != "it is closed":
            self._call("flush")  # a closed stdout nothing was written to needs no flush

    def isatty(self) -> bool:
        return self._stream is not None and self._stream.isatty()

    def _call(self, name: str, *args: Any) -> Any:
        if self._stream is None:
            raise OutputError(f"cannot write to standard output: {self._failure}")
        try:
            return getattr(self._stream, name)(*args)
        except BrokenPipeError:
            raise
        except OSError as error:
            silence(self._stream)
            self._stream, self._failure = None, error.strerror or str(error)
            raise OutputError(f"cannot write to standard output: {self._failure}") from error

    def __getattr__(self, name: str) -> Any:
        if self._stream is None:
            raise AttributeError(name)
        return getattr(self._stream, name)


class _Diagnostics:
    """``sys.stderr`` that drops what it cannot write: a lost message never changes the exit."""

    def __init__(self, stream: TextIO | None) -> None:
        self._stream = stream

    def write(self, text: str) -> int:
        self._call("write", text)
        return len(text)

    def writelines(self, lines: Any) -> None:
        self._call("writelines", lines)

    def flush(self) -> None:
        self._call("flush")

    def isatty(self) -> bool:
        return self._stream is not None and self._stream.isatty()

    def _call(self, name: str, *args: Any) -> None:
        if self._stream is None:
            return
        try:
            getattr(self._stream, name)(*args)
        except (OSError, ValueError):
            silence(self._stream)
            self._stream = None

    def __getattr__(self, name: str) -> Any:
        if self._stream is None:
            raise AttributeError(name)
        return getattr(self._stream, name)


def silence(stream: TextIO | None) -> None:
    """Point ``stream``'s descriptor at /dev/null, so the flush at exit cannot fail again."""
    try:
        fd = stream.fileno() if stream is not None else -1
    except (AttributeError, OSError, ValueError):  # not a real file (tests capture it)
        return
    if fd < 0:
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, fd)
    os.close(devnull)


@contextlib.contextmanager
def guarded() -> Iterator[None]:
    """Run with guarded ``sys.stdout`` and ``sys.stderr`` (restored after)."""
    saved = sys.stdout, sys.stderr
    closed_out = sys.stdout is None or 1 in CLOSED
    closed_err = sys.stderr is None or 2 in CLOSED
    sys.stdout = _Output(None if closed_out else sys.stdout)  # type: ignore[assignment]
    sys.stderr = _Diagnostics(None if closed_err else sys.stderr)  # type: ignore[assignment]
    try:
        yield
    finally:
        sys.stdout, sys.stderr = saved
