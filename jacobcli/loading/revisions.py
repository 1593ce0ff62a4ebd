"""``git:REV:path`` inputs: a robot description as it was at a git revision (``jacob diff``).

The blob is read with ``git show REV:path`` (an argv list, never a shell) in the repository
around the current directory and written to a temporary directory at the same relative path,
so the file keeps its name (and a ``.xacro`` extension) and relative references resolve inside
the temporary tree, never to the working copy. A xacro file brings the repository's other
description files at that revision with it (``.xacro``, ``.urdf``, ``package.xml``, YAML...:
:data:`TREE_SUFFIXES`, at most :data:`MAX_TREE_FILES` files and :data:`MAX_TREE_BYTES`), so
its includes, ``$(find pkg)`` and ``load_yaml`` see that revision; meshes are not fetched.
"""

from __future__ import annotations

import subprocess
from pathlib import Path, PurePosixPath
from typing import NamedTuple

from jacobcli.errors import InputError, UsageError

PREFIX = "git:"
GIT_TIMEOUT_S = 30.0
MAX_BLOB_BYTES = 64 * 1024 * 1024
TREE_SUFFIXES = (".xacro", ".urdf", ".xml", ".yaml", ".yml", ".macro", ".gazebo", ".trans")
"""What a xacro file can include, ``$(find)`` or load: brought along from its revision."""
MAX_TREE_FILES = 20_000
MAX_TREE_BYTES = 256 * 1024 * 1024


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
    if ".." in rev:
        raise UsageError(f"'{location}': '{rev}' is a range of revisions; name one revision")
    pure = PurePosixPath(path)
    if pure.is_absolute() or ".." in pure.parts:
        raise UsageError(f"'{location}': the path must be relative, inside the repository")
    return Revision(rev, str(pure))


def _git(args: list[str], cwd: Path, stdin: bytes | None = None) -> bytes:
    try:
        completed = subprocess.run(
            ["git", *args],
            cwd=cwd,
            input=stdin,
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


def _toplevel(cwd: Path | None) -> Path:
    return Path(_git(["rev-parse", "--show-toplevel"], cwd or Path.cwd()).decode().strip())


def read_revision(revision: Revision, cwd: Path | None = None) -> bytes:
    """The file's bytes at that revision (path relative to the repository's top level)."""
    return _read_blob(revision, _toplevel(cwd))


def _read_blob(revision: Revision, top: Path) -> bytes:
    data = _git(["show", "--no-textconv", f"{revision.rev}:{revision.path}"], top)
    if len(data) > MAX_BLOB_BYTES:
        raise InputError(f"{revision.spec} is larger than {MAX_BLOB_BYTES} bytes")
    return data


def _safe_parts(path: str) -> tuple[str, ...] | None:
    """The components of a tree path, or None for one that could leave the directory."""
    parts = PurePosixPath(path).parts
    if not parts or PurePosixPath(path).is_absolute() or any(p in ("", ".", "..") for p in parts):
        return None
    return parts


def description_files(rev: str, top: Path) -> list[tuple[str, str]]:
    """``(object id, path)`` of the description files in ``rev``'s tree (regular files only).

    Raises :class:`~jacobcli.errors.InputError` when they exceed :data:`MAX_TREE_FILES` or
    :data:`MAX_TREE_BYTES`.
    """
    listing = _git(["ls-tree", "-r", "-l", "-z", "--full-tree", rev], top)
    files: list[tuple[str, str]] = []
    total = 0
    for entry in listing.split(b"\0"):
        if not entry:
            continue
        meta, _, raw_path = entry.partition(b"\t")
        mode, kind, oid, size = meta.decode("ascii", "replace").split()
        path = raw_path.decode("utf-8", "surrogateescape")
        if kind != "blob" or mode not in ("100644", "100755"):
            continue  # symlinks, submodules
        if not path.lower().endswith(TREE_SUFFIXES) or _safe_parts(path) is None:
            continue
        total += int(size)
        files.append((oid, path))
        if len(files) > MAX_TREE_FILES or total > MAX_TREE_BYTES:
            raise InputError(
                f"git:{rev}: more than {MAX_TREE_FILES} description files or "
                f"{MAX_TREE_BYTES // (1024 * 1024)} MiB to bring along for xacro"
            )
    return files


def _write_tree(rev: str, top: Path, directory: Path) -> None:
    """Write ``rev``'s description files under ``directory`` at their repository paths."""
    files = description_files(rev, top)
    if not files:
        return
    batch = _git(["cat-file", "--batch"], top, stdin="".join(f"{o}\n" for o, _ in files).encode())
    offset = 0
    for oid, path in files:
        header_end = batch.index(b"\n", offset)
        header = batch[offset:header_end].split()
        if len(header) != 3 or header[0].decode() != oid or header[1] != b"blob":
            raise InputError(f"git cat-file gave an unexpected answer for {path}")
        size = int(header[2])
        start = header_end + 1
        parts = _safe_parts(path)
        assert parts is not None  # filtered by description_files
        target = directory.joinpath(*parts)
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(batch[start : start + size])
        offset = start + size + 1  # the content is followed by a newline


def materialize(location: str, directory: Path, cwd: Path | None = None) -> Path:
    """Write ``git:REV:path`` under ``directory`` at its repository path; return that file.

    A xacro file gets the revision's other description files beside it (see the module).
    """
    revision = parse_revision(location)
    top = _toplevel(cwd)
    data = _read_blob(revision, top)
    if revision.path.lower().endswith(".xacro"):
        _write_tree(revision.rev, top, directory)
    target = directory.joinpath(*PurePosixPath(revision.path).parts)
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_bytes(data)
    return target
