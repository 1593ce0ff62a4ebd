"""From files, globs and directories on the command line to the list of robot files to check.

Robot files are ``*.urdf`` and the ``*.xacro`` files that are robots: a ``<robot>`` root with a
``<link>`` or a macro call outside macro definitions (a macro library meant for inclusion is
skipped, also when named explicitly, as pre-commit does). Directories are walked recursively,
skipping hidden directories and ``build``/``install``/``log``/``node_modules``/virtualenvs.
The order is the input order (directory and glob contents sorted); duplicates are dropped.
``exclude`` globs (``[tool.jacob] exclude``, ``--exclude``) prune directory walks and glob
matches; a file named explicitly is always checked.
"""

from __future__ import annotations

import fnmatch
import glob
import os
from collections.abc import Sequence
from pathlib import Path
from typing import NamedTuple

from lxml import etree

from jacobcli.errors import UsageError

SKIPPED_DIRECTORIES = frozenset({"build", "install", "log", "node_modules", "venv", "__pycache__"})
_XACRO_DIRECTIVES = frozenset(
    {"macro", "property", "arg", "include", "if", "unless", "element", "attribute"}
)
_MAX_SNIFF_BYTES = 32 * 1024 * 1024


class Discovery(NamedTuple):
    """The robot files found, and the notes about what was skipped or matched nothing."""

    files: tuple[str, ...]
    notes: tuple[str, ...] = ()


def is_robot_file(path: Path) -> bool:
    """True for ``.urdf`` files and xacro files that describe a robot (not macro libraries).

    A xacro file that does not parse counts as a robot, so its error gets reported.
    """
    name = path.name
    if name.endswith(".urdf"):
        return True
    if not name.endswith(".xacro"):
        return False
    try:
        if path.stat().st_size > _MAX_SNIFF_BYTES:
            return True
        parser = etree.XMLParser(
            resolve_entities=False, no_network=True, load_dtd=False, huge_tree=False
        )
        root = etree.parse(str(path), parser).getroot()
    except (OSError, etree.XMLSyntaxError):
        return True
    return _declares_robot(root)


def _declares_robot(root: etree._Element) -> bool:
    if not isinstance(root.tag, str) or etree.QName(root).localname != "robot":
        return False
    stack = list(root)
    while stack:
        element = stack.pop()
        if not isinstance(element.tag, str):
            continue
        qname = etree.QName(element)
        if "xacro" in (qname.namespace or ""):
            if qname.localname == "macro":
                continue  # definitions are not the robot
            if qname.localname not in _XACRO_DIRECTIVES:
                return True  # a macro call
        elif qname.localname == "link":
            return True
        stack.extend(element)
    return False


def discover(inputs: Sequence[str], exclude: Sequence[str] = ()) -> Discovery:
    """Expand ``inputs`` (files, globs, directories, ``-``) into robot files, in order.

    ``exclude`` holds globs: one without a ``/`` matches a file or directory name below a
    walked directory or a glob's fixed part (``legacy``, ``*_old.urdf``); one with a ``/``
    matches a whole path, relative ones against the working directory (``robots/legacy/*``).

    A path that does not exist (and is no glob) is a :class:`UsageError`.
    """
    excluded = Exclusions(exclude)
    found: dict[str, None] = {}
    notes: list[str] = []
    for item in inputs:
        if item == "-":
            found.setdefault("-", None)
            continue
        path = Path(item)
        if path.is_dir():
            matches = _walk(path, excluded)
            if not matches:
                notes.append(f"{item}: no URDF or robot xacro files in this directory")
        elif path.exists():
            matches = [item] if is_robot_file(path) or not _is_xacro(path) else []
            if not matches:
                notes.append(f"{item}: skipped (a xacro macro file, not a robot)")
        elif glob.has_magic(item):
            fixed = fixed_prefix(item)
            matches = [
                match
                for match in expand_glob(item)
                if not excluded.below(fixed, match) and _candidate(Path(match))
            ]
            if not matches:
                notes.append(f"{item}: the pattern matched no robot files")
        else:
            raise UsageError(f"no such file or directory: {item}")
        for match in matches:
            found.setdefault(match, None)
    return Discovery(files=tuple(found), notes=tuple(notes))


class Exclusions:
    """``exclude`` globs split into name patterns and (absolute) path patterns."""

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


def _is_xacro(path: Path) -> bool:
    return path.name.endswith(".xacro")


def _candidate(path: Path) -> bool:
    return path.is_file() and is_robot_file(path)


def _walk(directory: Path, excluded: Exclusions) -> list[str]:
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
                name.endswith((".urdf", ".xacro"))
                and not excluded.matches(str(candidate))
                and _candidate(candidate)
            ):
                matches.append(str(candidate))
    return matches
