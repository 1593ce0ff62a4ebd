"""``jacob check --untrusted``: the inputs' trees, and everything the run reads confined to them.

- Each input's tree (:func:`input_trees`): a directory given is its own tree, a glob's is its
  fixed part, a file's is its directory; standard input's, and the tree of a run without
  inputs (the robots a configuration lists), is the working directory.
- A file to check must resolve inside a tree it came from (:func:`trees_holding`; the loader
  refuses it otherwise, J006, without opening it): a symbolic link met by a directory walk
  that points outside is refused.
- A ``[[robots]]`` path outside the tree is refused before any glob lists a directory
  (:func:`refuse_robots_outside`, exit 2).
- Configuration is looked up only inside the trees (:class:`ConfigBoundary`): a ``jacob.toml``
  above them is refused (exit 2: pass it with ``--config-file``, or ``--no-config``); a
  ``pyproject.toml`` above them is not opened, and a warning says so (it may hold
  ``[tool.jacob]``). ``--config-file`` names a file on purpose: it is read.
"""

from __future__ import annotations

import glob
import os
from collections.abc import Sequence
from pathlib import Path

from jacobcli.checks.discovery import fixed_prefix
from jacobcli.checks.settings_model import RobotEntry
from jacobcli.errors import RefusedInputError
from jacobcli.loading.confinement import is_within


def input_trees(inputs: Sequence[str]) -> tuple[str, ...]:
    """The tree of each command-line input (absolute; links are resolved when compared)."""
    trees: dict[str, None] = {}
    for item in inputs or ("-",):
        if item == "-":
            tree = os.getcwd()
        elif os.path.isdir(item):
            tree = item
        elif glob.has_magic(item) and not os.path.exists(item):
            tree = fixed_prefix(item)
        else:
            tree = os.path.dirname(item) or "."
        trees.setdefault(os.path.abspath(tree), None)
    return tuple(trees)


def trees_holding(trees: Sequence[str], location: str) -> tuple[str, ...]:
    """The trees ``location`` was found in (by its path as written); all of them when none."""
    if location == "-":
        return (os.getcwd(),)
    absolute = os.path.abspath(location)
    holding = tuple(t for t in trees if absolute.startswith(t.rstrip(os.sep) + os.sep))
    return holding or tuple(trees)


def refuse_robots_outside(
    robots: Sequence[RobotEntry], trees: Sequence[str], source: str | None
) -> None:
    """Refuse (exit 2) the first ``[[robots]]`` path, or glob's fixed part, outside ``trees``."""
    for index, entry in enumerate(robots):
        fixed = fixed_prefix(entry.path) if glob.has_magic(entry.path) else entry.path
        if not any(is_within(fixed, tree) for tree in trees):
            raise RefusedInputError(
                f"robots[{index}].path {entry.path} lies outside the input's tree "
                f"({', '.join(trees)}): --untrusted refuses it",
                file=source,
            )


class ConfigBoundary:
    """Where an ``--untrusted`` configuration lookup stops: at the first directory outside the
    trees. What it finds there (stat only, nothing opened) is refused or noted."""

    def __init__(self, trees: Sequence[str]) -> None:
        self.trees = tuple(trees)
        self.skipped: dict[Path, None] = {}
        """``pyproject.toml`` files above the trees that were not opened."""

    def stops_at(self, directory: Path) -> bool:
        """True when ``directory`` is outside the trees: the lookup must not look in it.

        Raises:
            RefusedInputError: The nearest configuration there or above is a ``jacob.toml``.
        """
        if any(is_within(directory, tree) for tree in self.trees):
            return False
        for candidate in (directory, *directory.parents):
            jacob, pyproject = candidate / "jacob.toml", candidate / "pyproject.toml"
            if jacob.is_file():
                raise RefusedInputError(
                    f"--untrusted reads no configuration outside the input's tree "
                    f"({', '.join(self.trees)}): this one is refused; pass it with "
                    "--config-file to use it, or --no-config",
                    file=str(jacob),
                )
            if pyproject.is_file():
                self.skipped.setdefault(pyproject, None)
                break
        return True

    def notes(self) -> list[str]:
        """One warning per ``pyproject.toml`` not opened."""
        return [
            f"--untrusted: {path} lies outside the input's tree and was not read (if it holds "
            "[tool.jacob], pass it with --config-file)"
            for path in self.skipped
        ]
