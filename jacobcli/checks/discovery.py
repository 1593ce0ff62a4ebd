"""From files, globs and directories on the command line to the list of files to check.

Candidates are ``*.urdf`` and ``*.xacro`` files. Whether one is a robot, a macro library, an
include fragment or SRDF is decided later, on what it expands to
(:mod:`jacobcli.checks.classify`): a file named on the command line is always checked (J004
reports one that is not a robot), while one found by a directory walk or a glob is skipped and
counted when it is not a robot. Directories are walked recursively, skipping hidden directories
and ``build``/``install``/``log``/``node_modules``/virtualenvs. The order is the input order
(directory and glob contents sorted); duplicates are dropped.

``exclude`` globs (``[tool.jacob] exclude``, ``--exclude``) prune directory walks and glob
matches; a file named explicitly is checked unless ``force_exclude`` (``--force-exclude``, for
batches such as pre-commit that name every changed file) applies them to it too.
"""

from __future__ import annotations

import fnmatch
import glob
import os
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import NamedTuple, Protocol

from jacobcli.errors import UsageError

SKIPPED_DIRECTORIES = frozenset({"build", "install", "log", "node_modules", "venv", "__pycache__"})
CANDIDATE_SUFFIXES = (".urdf", ".xacro")


class Discovery(NamedTuple):
    """The files found in input order, which of them a sweep found, and notes about inputs.

    ``swept`` holds the files found only by a directory walk or a glob (not named): those that
    are not robots are skipped rather than reported.
    """

    files: tuple[str, ...]
    notes: tuple[str, ...] = ()
    swept: frozenset[str] = frozenset()


class Excluding(Protocol):
    """What discovery asks of ``exclude`` patterns (:class:`Exclusions`, or one per directory)."""

    def matches(self, path: str) -> bool:
        """True when this file or directory itself is excluded."""
        ...

    def below(self, root: str, path: str) -> bool:
        """True when ``path`` or a directory between ``root`` (not included) and it is excluded."""
        ...


def is_candidate(path: Path) -> bool:
    """True for the files a sweep considers: ``*.urdf`` and ``*.xacro`` (any case)."""
    return path.name.lower().endswith(CANDIDATE_SUFFIXES)


def discover(
    inputs: Sequence[str],
    exclude: Sequence[str] | Excluding = (),
    *,
    force_exclude: bool = False,
) -> Discovery:
    """Expand ``inputs`` (files, globs, directories, ``-``) into candidate files, in order.

    ``exclude`` holds globs (or an :class:`Excluding` that knows each directory's patterns): one
    without a ``/`` matches a file or directory name below a walked directory or a glob's fixed
    part (``legacy``, ``*_old.urdf``); one with a ``/`` matches a whole path, relative ones
    against the working directory (``robots/legacy/*``). With ``force_exclude`` a named file is
    dropped too when it or a directory above it (below the working directory) is excluded.

    A path that does not exist (and is no glob) is a :class:`UsageError`.
    """
    excluded = exclude if not isinstance(exclude, Sequence) else Exclusions(exclude)
    named: dict[str, None] = {}
    found: dict[str, None] = {}
    notes: list[str] = []
    for item in inputs:
        if item == "-":
            found.setdefault("-", None)
            named.setdefault("-", None)
            continue
        path = Path(item)
        if path.is_dir():
            matches = _walk(path, excluded)
            if not matches:
                notes.append(f"{item}: no URDF or xacro files in this directory")
        elif path.exists():
            if force_exclude and excluded_by_name(item, excluded):
                continue
            found.setdefault(item, None)
            named.setdefault(item, None)
            continue
        elif glob.has_magic(item):
            fixed = fixed_prefix(item)
            matches = [
                match
                for match in expand_glob(item)
                if not excluded.below(fixed, match) and _candidate(Path(match))
            ]
            if not matches:
                notes.append(f"{item}: the pattern matched no URDF or xacro files")
        else:
            raise UsageError(f"no such file or directory: {item}")
        for match in matches:
            found.setdefault(match, None)
    swept = frozenset(path for path in found if path not in named)
    return Discovery(files=tuple(found), notes=tuple(notes), swept=swept)


def excluded_by_name(path: str, excluded: Excluding) -> bool:
    """True when a named file, or a directory above it below the working directory, is excluded."""
    absolute = Path(os.path.abspath(path))
    try:
        relative = absolute.relative_to(Path.cwd())
    except ValueError:
        return excluded.matches(path)
    return excluded.below(str(Path.cwd()), str(Path.cwd() / relative))


class Exclusions:
    """``exclude`` globs split into name patterns and (absolute) path patterns."""

    names: tuple[str, ...]
    paths: tuple[str, ...]

    def __init__(self, patterns: Sequence[str]) -> None:
        self.names = tuple(p for p in patterns if "/" not in p)
        self.paths = tuple(os.path.abspath(p) for p in patterns if "/" in p)

    def matches(self, path: str) -> bool:
        """True when this file or directory itself is excluded (not looking at its parents)."""
        name = os.path.basename(path)
        if any(fnmatch.fnmatchcase(name, pattern) for pattern in self.names):
            return True
        absolute = os.path.abspath(path)
        return any(fnmatch.fnmatchcase(absolute, pattern) for pattern in self.paths)

    def below(self, root: str, path: str) -> bool:
        """True when ``path`` or a directory between ``root`` (not included) and it is excluded."""
        if not (self.names or self.paths):
            return False
        relative = os.path.relpath(path, root)
        parts = Path(relative).parts
        return any(
            self.matches(os.path.join(root, *parts[: depth + 1])) for depth in range(len(parts))
        )


def expand_glob(pattern: str) -> list[str]:
    """The paths matching ``pattern``, sorted; ``**`` never enters a symlinked directory.

    ``glob.glob(recursive=True)`` follows directory symlinks, so a link to a parent directory
    (``sub/up -> ..``) made it walk ``sub/up/sub/up/...`` until memory ran out; pathlib's
    matching does not follow them, as the directory walk does not. Hidden names match only a
    pattern part that starts with a dot, as with the shell and ``glob``.
    """
    fixed = fixed_prefix(pattern)
    rest = pattern.removeprefix("./") if fixed == "." else os.path.relpath(pattern, fixed)
    wants_hidden = any(part.startswith(".") for part in Path(rest).parts)
    found = []
    for match in Path(fixed).glob(rest):
        if not wants_hidden and any(p.startswith(".") for p in match.relative_to(fixed).parts):
            continue
        found.append(str(match))
    return sorted(found)


def fixed_prefix(pattern: str) -> str:
    """The directory part of a glob before its first wildcard (``.`` when it starts with one)."""
    parts = Path(pattern).parts
    fixed: list[str] = []
    for part in parts[:-1]:
        if glob.has_magic(part):
            break
        fixed.append(part)
    return os.path.join(*fixed) if fixed else "."


def _candidate(path: Path) -> bool:
    return path.is_file() and is_candidate(path)


def _walk(directory: Path, excluded: Excluding) -> list[str]:
    matches = []
    for current, subdirectories, names in os.walk(directory):
        subdirectories[:] = sorted(
            d
            for d in subdirectories
            if not d.startswith(".")
            and d not in SKIPPED_DIRECTORIES
            and not d.endswith("venv")
            and not excluded.matches(os.path.join(current, d))
        )
        for name in sorted(names):
            candidate = Path(current) / name
            if (
                is_candidate(candidate)
                and not excluded.matches(str(candidate))
                and candidate.is_file()
            ):
                matches.append(str(candidate))
    return matches


class NearestExclusions:
    """The ``exclude`` patterns of the configuration nearest to each path (cached per directory).

    ``patterns_for(directory)`` returns that directory's patterns (names, and paths already
    made absolute against their configuration's directory).
    """

    def __init__(self, patterns_for: Callable[[Path], Sequence[str]]) -> None:
        self._patterns_for = patterns_for
        self._cache: dict[Path, Exclusions] = {}

    def _for(self, path: str) -> Exclusions:
        directory = Path(os.path.abspath(path)).parent
        if directory not in self._cache:
            self._cache[directory] = Exclusions(self._patterns_for(directory))
        return self._cache[directory]

    def matches(self, path: str) -> bool:
        """True when ``path`` is excluded by the patterns of the configuration nearest to it."""
        return self._for(path).matches(path)

    def below(self, root: str, path: str) -> bool:
        """True when ``path`` or a directory between ``root`` (not included) and it is excluded."""
        relative = os.path.relpath(path, root)
        parts = Path(relative).parts
        return any(
            self.matches(os.path.join(root, *parts[: depth + 1])) for depth in range(len(parts))
        )
