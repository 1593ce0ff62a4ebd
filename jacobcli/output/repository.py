"""Where a report's files live for CI: the repository root, paths relative to it, URIs, links.

The CI formats (SARIF, GitLab Code Quality, Markdown) name files relative to the repository
root, so that results from two checkouts or two runs compare equal. The root is
``GITHUB_WORKSPACE`` or ``CI_PROJECT_DIR`` when set, else the nearest directory at or above
the working directory that holds ``.git``, else the working directory. Links to lines need a
web address of the commit: GitHub's ``GITHUB_SERVER_URL``/``GITHUB_REPOSITORY``/``GITHUB_SHA``
or GitLab's ``CI_PROJECT_URL``/``CI_COMMIT_SHA``; without one there are no links.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path, PurePosixPath
from typing import NamedTuple
from urllib.parse import quote_from_bytes

from jacobcli.output.text import name_bytes

ROOT_VARIABLES = ("GITHUB_WORKSPACE", "CI_PROJECT_DIR")


def uri_path(path: str) -> str:
    """A posix path as an RFC 3986 URI path: the UTF-8 bytes of everything but the unreserved
    characters and ``/`` percent-encoded (``a€b.urdf`` -> ``a%E2%82%ACb.urdf``); a byte of the
    file name that is not UTF-8 (a lone surrogate from ``os.fsdecode``) as itself
    (``bad\xff.urdf`` -> ``bad%FF.urdf``)."""
    return quote_from_bytes(name_bytes(path), safe="/")


def file_uri(absolute: str) -> str:
    """The ``file://`` URI of an absolute posix path (``file:///tmp/a%20b.urdf``)."""
    return "file://" + uri_path(absolute if absolute.startswith("/") else "/" + absolute)


def is_file_path(path: str) -> bool:
    """False for the names of standard input (``-``, ``<stdin>``), which are no files."""
    return bool(path) and path != "-" and not path.startswith("<")


class Repository(NamedTuple):
    """The repository root, the directory the report's relative paths start from (both
    absolute) and, when known, the web address of the commit."""

    root: Path
    cwd: Path
    blob_url: str | None = None
    """``https://github.com/OWNER/NAME/blob/SHA`` (no trailing slash), or None."""

    def relative(self, path: str) -> str | None:
        """``path`` relative to the root in posix form, or None when it lies outside it."""
        if not is_file_path(path):
            return None
        absolute = os.path.abspath(os.path.join(self.cwd, path))
        for root, target in ((str(self.root), absolute), _real(str(self.root), absolute)):
            inside = os.path.relpath(target, root)
            if inside != ".." and not inside.startswith(".." + os.sep):
                return PurePosixPath(*Path(inside).parts).as_posix()
        return None

    def shown(self, path: str) -> str:
        """``path`` relative to the root when inside it, else as the report gave it."""
        return self.relative(path) or path

    def link(self, path: str, line: int | None = None) -> str | None:
        """The web address of ``path`` (at ``line``) in the commit, or None when unknown."""
        relative = self.relative(path)
        if self.blob_url is None or relative is None:
            return None
        anchor = f"#L{line}" if line else ""
        return f"{self.blob_url}/{uri_path(relative)}{anchor}"


def _real(*paths: str) -> tuple[str, ...]:
    """``paths`` with symbolic links resolved (a workspace reached through a link)."""
    return tuple(os.path.realpath(path) for path in paths)


def _git_root(start: Path) -> Path | None:
    for directory in (start, *start.parents):
        if (directory / ".git").exists():
            return directory
    return None


def _blob_url(environ: Mapping[str, str]) -> str | None:
    server, name, sha = (
        environ.get(key, "") for key in ("GITHUB_SERVER_URL", "GITHUB_REPOSITORY", "GITHUB_SHA")
    )
    if server and name and sha:
        return f"{server.rstrip('/')}/{name}/blob/{sha}"
    project, commit = environ.get("CI_PROJECT_URL", ""), environ.get("CI_COMMIT_SHA", "")
    if project and commit:
        return f"{project.rstrip('/')}/-/blob/{commit}"
    return None


def current_repository(
    environ: Mapping[str, str] | None = None, cwd: Path | None = None
) -> Repository:
    """The repository of this run, from the CI environment or the working directory."""
    environ = os.environ if environ is None else environ
    here = Path(os.path.abspath(cwd or Path.cwd()))
    declared = next((environ[key] for key in ROOT_VARIABLES if environ.get(key)), None)
    root = Path(os.path.abspath(Path(here, declared))) if declared else _git_root(here) or here
    return Repository(root=root, cwd=here, blob_url=_blob_url(environ))
