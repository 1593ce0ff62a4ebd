"""Signals of one run: SIGTERM unwinds it like Ctrl-C, and no child process outlives it.

The CLI turns SIGTERM and SIGHUP into :class:`Terminated`, raised in the main thread, so
``finally`` blocks run: the per-file check children and the xacro child are killed and reaped,
temporary files are removed. Each child also asks the kernel to kill it when its parent dies
(``PR_SET_PDEATHSIG``), which covers a parent killed by SIGKILL.
"""

from __future__ import annotations

import contextlib
import os
import signal
import threading
from collections.abc import Callable, Iterator

_PR_SET_PDEATHSIG = 1
ENDING_SIGNALS = (signal.SIGTERM, signal.SIGHUP)
"""Signals that end the run as :class:`Terminated` (SIGINT stays KeyboardInterrupt)."""


class Terminated(BaseException):
    """The run received SIGTERM or SIGHUP (a BaseException, like KeyboardInterrupt)."""

    def __init__(self, number: int) -> None:
        super().__init__(signal.Signals(number).name)
        self.number = number


def _raise(number: int, frame: object) -> None:
    raise Terminated(number)


@contextlib.contextmanager
def ending_signals_raise() -> Iterator[None]:
    """Within the block, SIGTERM and SIGHUP raise :class:`Terminated` (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {number: signal.signal(number, _raise) for number in ENDING_SIGNALS}
    try:
        yield
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)


HELD_SIGNALS = frozenset({signal.SIGINT, *ENDING_SIGNALS})


@contextlib.contextmanager
def signals_held() -> Iterator[None]:
    """Hold SIGINT, SIGTERM and SIGHUP back while forking; deliver them after the block.

    A signal handled in Python during a fork runs inside an at-fork hook (``logging``'s lock
    release), where the exception it raises is printed and swallowed: the run would go on as
    if Ctrl-C had not been pressed. The child starts with them held too: :func:`in_child`
    releases them once its own handlers are set.
    """
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, HELD_SIGNALS)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


def in_child(parent: int) -> None:
    """In a freshly forked child: die with ``parent``; leave SIGINT and SIGTERM to it.

    SIGINT (Ctrl-C reaches the whole process group) is ignored: the parent kills its children
    as it unwinds. SIGTERM regains its default action (a Python handler inherited over fork
    would raise inside the child's work). Signals held over the fork are then released.
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    for number in ENDING_SIGNALS:
        signal.signal(number, signal.SIG_DFL)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, HELD_SIGNALS)
    die_with_parent(parent)


def die_with_parent(parent: int | None = None) -> None:
    """Ask Linux to SIGKILL this process when its parent ends (no-op elsewhere).

    ``parent`` is the pid the caller forked from: if it already ended, exit now.
    """
    parent_death_hook()()
    if parent is not None and os.getppid() != parent:
        os._exit(1)


def parent_death_hook() -> Callable[[], None]:
    """A function that sets ``PR_SET_PDEATHSIG`` to SIGKILL, resolved now (call it in the
    child, e.g. as ``preexec_fn``, where importing is unsafe); a no-op off Linux."""
    try:
        import ctypes

        prctl = ctypes.CDLL(None, use_errno=True).prctl
    except (OSError, AttributeError):  # not Linux: the parent's unwinding still kills us
        return lambda: None
    return lambda: prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
