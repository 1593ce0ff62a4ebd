"""``--untrusted`` confinement: no file is read outside the input's tree.

The input's *tree* is the directory it came from: the directory ``jacob check DIR`` walked, the
fixed part of a glob, the directory of a file named on the command line (or listed by a
configuration), the working directory for standard input. Containment is decided on real
paths (symbolic links resolved), so a link planted in a repository that points at
``~/.ssh/id_rsa`` or ``/etc/passwd`` is refused without being opened, whoever names it.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path

from jacobcli.errors import RefusedInputError


def real_path(path: str | Path) -> Path:
    """``path`` absolute with every symbolic link resolved (it need not exist)."""
    return Path(os.path.realpath(path))


def is_within(path: str | Path, root: str | Path) -> bool:
    """Whether ``path`` is ``root`` or lies below it, symbolic links resolved in both."""
    target, top = real_path(path), real_path(root)
    return target == top or top in target.parents


def default_trees(location: str) -> tuple[str, ...]:
    """The tree of an input named on its own: its directory (the working directory for ``-``)."""
    if location == "-":
        return (os.getcwd(),)
    return (os.path.dirname(os.path.abspath(location)),)


def refuse_outside_trees(location: str, trees: Sequence[str] = ()) -> None:
    """Raise :class:`~jacobcli.errors.RefusedInputError` when ``location`` lies outside every
    one of ``trees`` (default: :func:`default_trees`); nothing is opened to decide."""
    if location == "-":
        return
    roots = tuple(trees) or default_trees(location)
    if any(is_within(location, root) for root in roots):
        return
    shown = ", ".join(roots)
    raise RefusedInputError(
        f"--untrusted reads nothing outside the input's tree ({shown}): this file resolves "
        f"to {real_path(location)}, outside it (a symbolic link?), and is refused",
        file=location,
    )
