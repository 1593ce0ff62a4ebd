"""``git:REV:path`` inputs: a robot description as it was at a git revision (``jacob diff``).

The blob is read with ``git show REV:path`` (an argv list, never a shell) in the repository
around the current directory and written to a temporary directory at the same relative path,
so the file keeps its name (and a ``.xacro`` extension) and relative references next to it in
the temporary tree resolve to nothing rather than to the working copy. Only the one file is
materialised: xacro includes and meshes of that revision are not.
"""

from __future__ import annotations

import subprocess
from pathlib import Path, PurePosixPath
from typing import NamedTuple

from jacobcli.errors import InputError, UsageError

PREFIX = "git:"
GIT_TIMEOUT_S = 30.0
MAX_BLOB_BYTES = 64 * 1024 * 1024


class Revision(NamedTuple):
    """A parsed ``git:REV:path``: the revision and the path inside the repository."""

    rev: str
    path: str

    @property
    def spec(self) -> str:
        """The spelling on the command line."""
        return f"{PREFIX}{self.rev}:{self.path}"


def is_revision(location: str) -> bool:
    """True when ``location`` is a ``git:REV:path`` spec."""
    return location.startswith(PREFIX)


def parse_revision(location: str) -> Revision:
    """Split ``git:REV:path``; REV may not start with ``-`` and path must be relative."""
    rev, found, path = location[len(PREFIX) :].partition(":")
    if not found or not rev or not path:
        raise UsageError(f"expected git:REV:path, got '{location}'")
    if rev.startswith("-") or path.startswith("-"):
        raise UsageError(f"'{location}': revision and path may not start with '-'")
    pure = PurePosixPath(path)
    if pure.is_absolute() or ".." in pure.parts:
        raise UsageError(f"'{location}': the path must be relative, inside the repository")
    return Revision(rev, str(pure))


def _git(args: list[str], cwd: Path) -> bytes:
    try:
        completed = subprocess.run(
            ["git", *args],
            cwd=cwd,
            capture_output=True,
            timeout=GIT_TIMEOUT_S,
            check=False,
        )
    except FileNotFoundError as error:
        raise InputError("git is not installed (needed for git:REV:path)") from error
    except subprocess.TimeoutExpired as error:
        raise InputError(f"git {args[0]} took longer than {GIT_TIMEOUT_S:g} s") from error
    if completed.returncode != 0:
        message = completed.stderr.decode("utf-8", "replace").strip().splitlines()
        raise InputError(f"git {args[0]} failed: {message[-1] if message else 'no output'}")
    return completed.stdout


def read_revision(revision: Revision, cwd: Path | None = None) -> bytes:
    """The file's bytes at that revision (path relative to the repository's top level)."""
    where = cwd or Path.cwd()
    top = Path(_git(["rev-parse", "--show-toplevel"], where).decode().strip())
    data = _git(["show", "--no-textconv", f"{revision.rev}:{revision.path}"], top)
    if len(data) > MAX_BLOB_BYTES:
        raise InputError(f"{revision.spec} is larger than {MAX_BLOB_BYTES} bytes")
    return data


def materialize(location: str, directory: Path, cwd: Path | None = None) -> Path:
    """Write ``git:REV:path`` under ``directory`` at its repository path; return that file."""
    revision = parse_revision(location)
    data = read_revision(revision, cwd)
    target = directory.joinpath(*PurePosixPath(revision.path).parts)
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_bytes(data)
    return target
