r"""The ``jacob`` entry point: run the Typer app and map every failure to an exit code.

Known errors print one line, ``jacob: error: <file>[:<line>]: <message>``, on stderr;
``--debug`` or ``JACOB_DEBUG=1`` adds the traceback and lets numpy's and the parsers'
``RuntimeWarning`` notes through (otherwise jacob's own reports of non-finite values stand
alone). Every command runs inside the time and memory budget of :mod:`jacobcli.cli.budget`
(``--time-limit``, ``--memory-limit``).
"""

from __future__ import annotations

import os
import signal
import sys
import traceback
import warnings
from collections.abc import Sequence
from typing import Any

from jacobcli.children import Terminated
from jacobcli.errors import ExitCode, JacobError


def _debug(argv: Sequence[str]) -> bool:
    return "--debug" in argv or os.environ.get("JACOB_DEBUG", "") not in ("", "0")


def _click_exceptions() -> Any:
    """Click's exception module: vendored inside Typer >= 0.29, the click package before."""
    try:
        from typer._click import exceptions
    except ImportError:  # Typer < 0.29 depends on click
        from click import exceptions  # type: ignore[no-redef]
    return exceptions


def _error_line(text: str) -> None:
    from jacobcli.output.text import one_line

    sys.stderr.write(f"jacob: error: {one_line(text)}\n")
    sys.stderr.flush()


def _silence_stdout() -> None:
    """Point descriptor 1 at /dev/null so the final flush cannot fail on a closed pipe."""
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):  # not a real file (tests capture it)
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, fd)
    os.close(devnull)


def _require_working_directory() -> None:
    """Refuse to run in a working directory that was deleted (relative paths mean nothing)."""
    from jacobcli.errors import UsageError

    try:
        os.getcwd()
    except FileNotFoundError:
        raise UsageError(
            "the working directory no longer exists (it was deleted): change to an existing "
            "directory and run jacob again"
        ) from None


def _escape_unencodable() -> None:
    """Standard streams that cannot encode a character (``PYTHONIOENCODING=ascii``) escape it
    rather than raise (:func:`jacobcli.output.text.escape_unencodable`)."""
    from jacobcli.output.text import escape_unencodable

    escape_unencodable(sys.stdout)
    escape_unencodable(sys.stderr)


def main(argv: Sequence[str] | None = None) -> int:
    """Run jacob with ``argv`` (default ``sys.argv[1:]``) and return the exit code.

    stdout and stderr are guarded (:mod:`jacobcli.cli.streams`): output that cannot be written
    is exit 2, diagnostics that cannot be written are dropped without changing the exit code.
    """
    from jacobcli.children import ending_signals_raise
    from jacobcli.cli import streams

    with streams.guarded(), ending_signals_raise():
        return _main(argv)


def _main(argv: Sequence[str] | None) -> int:
    import typer

    from jacobcli.cli import budget
    from jacobcli.cli.app import build_app

    click = _click_exceptions()
    _escape_unencodable()

    args = list(sys.argv[1:] if argv is None else argv)
    debug = _debug(args)
    args = [a for a in args if a != "--debug"]
    try:
        _require_working_directory()
        args, limits = budget.split_budget_arguments(args)
        with budget.enforced(limits), warnings.catch_warnings():
            if not debug:  # numpy's overflow notes: jacob reports non-finite results itself
                warnings.simplefilter("ignore", RuntimeWarning)
            result = build_app()(args=args, prog_name="jacob", standalone_mode=False)
            sys.stdout.flush()  # a full or closed stdout fails here, inside the handlers
    except getattr(click, "NoArgsIsHelpError", ()) as error:  # bare ``jacob``: the help text
        sys.stderr.write(f"{error.format_message()}\n")
        return int(ExitCode.INPUT_ERROR)
    except click.UsageError as error:
        if debug:
            traceback.print_exc()
        _error_line(error.format_message())
        return int(ExitCode.INPUT_ERROR)
    except (typer.Abort, KeyboardInterrupt):
        _error_line("interrupted (SIGINT)")
        return 128 + signal.SIGINT
    except Terminated as error:  # SIGTERM, SIGHUP: children killed and files removed on the way
        _error_line(f"terminated ({error})")
        return 128 + error.number
    except JacobError as error:
        if debug:
            traceback.print_exc()
        _error_line(error.one_line())
        return int(error.exit_code)
    except click.ClickException as error:
        _error_line(error.format_message())
        return int(error.exit_code)
    except SystemExit as error:
        # Typer (and rich) turn a closed pipe (``jacob ... | head``) into exit 1, which would
        # read as "a check found problems": the reader went away, so stop quietly instead.
        if isinstance(error.__context__, BrokenPipeError):
            _silence_stdout()
            return int(ExitCode.OK)
        raise
    except BrokenPipeError:
        _silence_stdout()
        return int(ExitCode.OK)
    except Exception as error:  # a bug: say so in one line, never a bare traceback
        if debug:
            traceback.print_exc()
        _error_line(
            f"internal error: {type(error).__name__}: {error} (run with --debug for the traceback)"
        )
        return int(ExitCode.INTERNAL_ERROR)
    return int(result) if isinstance(result, int) else int(ExitCode.OK)


def own_process() -> None:
    """Settings for a process jacob owns: one OpenBLAS thread (unless the user chose), and
    cyclic garbage collection paused until the robot is loaded (:mod:`jacobcli.cli.collector`).

    Set before numpy loads: jacob's matrices are 6 x nv, where BLAS threads only cost start-up
    and contend with ``jacob check --jobs``.
    """
    from jacobcli.cli import collector, streams

    streams.reserve_closed_descriptors()
    collector.pause()
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")


def run() -> None:
    """Console-script wrapper: exit the process with :func:`main`'s code."""
    own_process()
    sys.exit(main())
