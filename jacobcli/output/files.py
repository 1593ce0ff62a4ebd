"""Writing output files: atomically, never through a planted link, never over an input.

Every file jacob writes (``check -o``, ``report -o``, ``compare --export``) goes through
:func:`write_file`:

- The content goes to a temporary file in the target's directory, which is renamed over the
  target once complete: a full disk or a killed run leaves the previous file (or none), never
  a truncated report; the temporary file is removed on any failure.
- A target that is a symbolic link to a regular file (or to nothing) is not written through:
  the link itself is replaced by the report, and :class:`Written` says so. A link to a pipe,
  a socket, a terminal or ``/dev/null`` (``-o /dev/stdout``) is written into, as a stream; a
  link to any other device is refused.
- A target that is one of the command's input files is refused.
- A missing or read-only directory, and every other ``OSError``, is an
  :class:`~jacobcli.errors.OutputError` (exit 2) naming the path.
"""

from __future__ import annotations

import contextlib
import os
import stat
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import BinaryIO, NamedTuple

from jacobcli.errors import OutputError

Content = bytes | str | Callable[[BinaryIO], None]
"""What to write: bytes, text (UTF-8) or a function writing into a binary stream."""


class Written(NamedTuple):
    """Where the output went; ``replaced_link`` is the link's old target when one was replaced."""

    path: str
    replaced_link: str | None = None

    def note(self) -> str | None:
        """The warning to print when a symbolic link was replaced, else None."""
        if self.replaced_link is None:
            return None
        return (
            f"{self.path} was a symbolic link to {self.replaced_link}: replaced the link with "
            "the file (its target was not written)"
        )


def check_target(path: str | Path, inputs: Iterable[str | Path] = ()) -> None:
    """Refuse, before any work is done, an output path that :func:`write_file` would refuse."""
    _plan(Path(path), inputs)


def write_file(
    path: str | Path,
    content: Content,
    inputs: Iterable[str | Path] = (),
    *,
    what: str = "the file",
) -> Written:
    """Write ``content`` to ``path`` atomically (see the module doc); never over ``inputs``.
    ``what`` names the output in an error (``cannot write the report: ...``)."""
    target = Path(path)
    stream_target, replaced = _plan(target, inputs)
    try:
        if stream_target:
            with open(target, "wb") as stream:  # a pipe or terminal: nothing to rename
                _put(stream, content)
        else:
            _replace(target, content)
    except OSError as error:
        raise _error(target, error, what) from error
    return Written(str(target), replaced)


def _plan(target: Path, inputs: Iterable[str | Path]) -> tuple[bool, str | None]:
    """``(write as a stream, old link target)`` for ``target``, or raise OutputError."""
    directory = target.parent
    try:
        if not directory.is_dir():
            raise OutputError(f"no directory {directory} to write it in", file=str(target))
        for source in inputs:
            if str(source) != "-" and _same_file(target, Path(source)):
                raise OutputError("is an input file: refusing to overwrite it", file=str(target))
        if target.is_symlink():
            return _through_link(target)
        if not target.exists():
            return False, None
        mode = target.stat().st_mode
    except OSError as error:
        raise _error(target, error) from error
    if stat.S_ISREG(mode):
        return False, None
    if stat.S_ISDIR(mode):
        raise OutputError("is a directory", file=str(target))
    if stat.S_ISFIFO(mode) or stat.S_ISSOCK(mode) or stat.S_ISCHR(mode):
        return True, None  # named by the user: /dev/null, a FIFO, a terminal
    raise OutputError("is a device, not a file: refusing to write to it", file=str(target))


def _through_link(target: Path) -> tuple[bool, str | None]:
    """A symbolic link: write into a stream it points at, else replace the link itself."""
    pointed = os.readlink(target)
    try:
        mode = target.stat().st_mode  # follows the link
    except FileNotFoundError:
        return False, pointed  # dangling: replacing the link creates nothing outside
    if stat.S_ISREG(mode):
        return False, pointed
    if stat.S_ISFIFO(mode) or stat.S_ISSOCK(mode) or _is_null_or_terminal(target, mode):
        return True, None
    raise OutputError(
        f"is a symbolic link to {pointed}, which is not a regular file: refusing to write to it",
        file=str(target),
    )


def _is_null_or_terminal(target: Path, mode: int) -> bool:
    if not stat.S_ISCHR(mode):
        return False
    if target.stat().st_rdev == os.stat(os.devnull).st_rdev:
        return True
    fd = os.open(target, os.O_WRONLY | os.O_NOCTTY | os.O_NONBLOCK)
    try:
        return os.isatty(fd)
    finally:
        os.close(fd)


def _same_file(target: Path, source: Path) -> bool:
    try:
        return target.exists() and source.exists() and os.path.samefile(target, source)
    except OSError:
        return False


def _replace(target: Path, content: Content) -> None:
    """Write a temporary file beside ``target``, then rename it over ``target``."""
    import tempfile

    fd, name = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as stream:
            _put(stream, content)
            stream.flush()
            os.fsync(stream.fileno())
        os.chmod(name, 0o666 & ~_umask())
        os.replace(name, target)  # replaces a symbolic link itself, never its target
    except BaseException:  # also Terminated (SIGTERM) and KeyboardInterrupt
        with contextlib.suppress(OSError):
            os.unlink(name)
        raise


def _put(stream: BinaryIO, content: Content) -> None:
    if isinstance(content, str):
        stream.write(content.encode("utf-8"))
    elif isinstance(content, bytes):
        stream.write(content)
    else:
        content(stream)


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _error(target: Path, error: OSError, what: str = "the file") -> OutputError:
    reason = error.strerror or str(error)
    return OutputError(f"cannot write {what}: {reason}", file=str(target))
