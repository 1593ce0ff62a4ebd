"""What a xacro expansion asked of the outside world: environment variables and packages.

Runs in the xacro child. :func:`environment_hook` records every ``$(env NAME)`` and
``$(optenv NAME default)`` (also in ``$(eval ...)``): the child's environment is scrubbed, so
the user must be told which variables the file read and what it got instead.
:class:`MissingPackages` lets the expansion go on past an unresolved ``$(find)`` so that every
unresolved package of a file can be named in one error.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

from xacro import substitution_args

UNRESOLVED_PREFIX = "/nonexistent/jacob-unresolved-package/"
"""The directory ``$(find)`` returns for a package it cannot find: no file lies under it."""

_FIND = re.compile(r"\$\(\s*find\s+([A-Za-z0-9_][A-Za-z0-9_.\-]*)\s*\)")


class EnvironmentReads:
    """The environment variables read, in order: name, how, and whether it was set."""

    def __init__(self) -> None:
        self.reads: dict[str, dict[str, Any]] = {}

    def record(self, name: str, how: str, default: str | None = None) -> None:
        """Remember one read of ``name`` (``how`` is ``env`` or ``optenv``)."""
        entry = self.reads.setdefault(
            str(name), {"name": str(name), "how": how, "set": str(name) in os.environ}
        )
        if default is not None and "default" not in entry:
            entry["default"] = default

    def as_list(self) -> list[dict[str, Any]]:
        """JSON-ready records: ``name``, ``how``, ``set`` and (for optenv) ``default``."""
        return list(self.reads.values())


@contextmanager
def environment_hook(reads: EnvironmentReads) -> Iterator[None]:
    """Record ``$(env)``/``$(optenv)`` reads (values still come from the child's environment)."""
    saved_env = substitution_args._eval_env
    saved_optenv = substitution_args._eval_optenv
    saved_entries = (substitution_args._eval_dict["env"], substitution_args._eval_dict["optenv"])

    def env(name: str) -> Any:
        reads.record(name, "env")
        return saved_env(name)

    def optenv(name: str, default: str = "") -> Any:
        reads.record(name, "optenv", default)
        return saved_optenv(name, default)

    substitution_args._eval_env = env
    substitution_args._eval_optenv = optenv
    substitution_args._eval_dict["env"] = env
    substitution_args._eval_dict["optenv"] = optenv
    try:
        yield
    finally:
        substitution_args._eval_env = saved_env
        substitution_args._eval_optenv = saved_optenv
        substitution_args._eval_dict["env"], substitution_args._eval_dict["optenv"] = saved_entries


class MissingPackages:
    """Packages ``$(find)`` could not resolve, with the places searched for the first."""

    def __init__(self) -> None:
        self.names: list[str] = []
        self.searched: list[str] = []
        self.file: str | None = None

    def add(self, name: str, searched: list[str], file: str | None) -> str:
        """Record ``name`` and return the placeholder directory xacro goes on with."""
        if not self.names:
            self.searched, self.file = list(searched), file
        if name not in self.names:
            self.names.append(name)
        return UNRESOLVED_PREFIX + name

    def add_referenced(self, texts: Iterator[str], find: Callable[[str], object]) -> None:
        """Add the ``$(find NAME)`` names of ``texts`` that ``find`` cannot resolve.

        Used once the expansion has stopped on a missing package: the files it read may name
        more packages than the expansion reached.
        """
        for text in texts:
            for name in _FIND.findall(text):
                if name in self.names:
                    continue
                try:
                    find(name)
                except Exception:
                    self.names.append(name)

    def payload(self) -> dict[str, Any]:
        """The ``package_not_found`` error payload naming every missing package."""
        return {
            "kind": "package_not_found",
            "package": self.names[0],
            "also": self.names[1:],
            "searched": self.searched,
            "file": self.file,
        }
