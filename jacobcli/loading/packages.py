"""Resolving ROS package names to directories, for ``package://`` URIs and xacro's ``$(find)``.

One :class:`PackageResolver` answers both questions, with this precedence (first hit wins), so
that a check of a checkout reads the checkout and never an installed copy of the same package:

1. explicit mappings given as ``--package NAME=DIR``;
2. the package that contains the input: walking up from the input file to an ancestor
   directory that is the package;
3. the workspace: the directories being swept by ``jacob check DIR`` that hold the input, and
   the input's repository (:func:`repository_root`: the nearest ancestor of its package with
   ``.git``, else the directory holding its package), crawled for ``package.xml``, so sibling
   packages of one repository resolve without flags;
4. search roots given as ``--package-path DIR``, crawled the same way;
5. environment roots from ``ROS_PACKAGE_PATH`` (crawled) and ``AMENT_PREFIX_PATH``
   (``<prefix>/share/<pkg>``, i.e. the root ``<prefix>/share`` is crawled).

A package found in more than one place (other than by ``--package``) is recorded
(:meth:`PackageResolver.shadowed`) so the caller can warn, naming every place and the one used.
No ROS installation is needed. Manifests are read with a locked-down lxml parser (no entities,
no DTD, no network) and only their ``<name>`` is used.
"""

from __future__ import annotations

import os
import re
from collections import deque
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple
from urllib.parse import unquote, urlparse

from lxml import etree

from jacobcli.errors import InputError, PackageNotFoundError, RefusedInputError, UsageError

MANIFEST = "package.xml"
MAX_MANIFEST_BYTES = 1024 * 1024
MAX_CRAWL_DEPTH = 8
MAX_CRAWL_DIRS = 20_000
SKIPPED_DIR_NAMES = frozenset({".venv", "node_modules", "__pycache__"})
_PACKAGE_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.\-]*")


def _manifest_parser() -> etree.XMLParser:
    return etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False, huge_tree=False)


def read_package_name(manifest: Path) -> str | None:
    """Return the ``<name>`` of a ``package.xml``, or None if it is unreadable or has none."""
    try:
        with manifest.open("rb") as handle:
            data = handle.read(MAX_MANIFEST_BYTES + 1)
    except OSError:
        return None
    if len(data) > MAX_MANIFEST_BYTES:
        return None
    try:
        root = etree.fromstring(data, _manifest_parser())
    except etree.XMLSyntaxError:
        return None
    if root.tag != "package":
        return None
    name = root.findtext("name")
    return name.strip() if name and name.strip() else None


def check_package_name(package: str) -> str:
    """Return ``package`` if it is a plausible package name, else raise InputError."""
    if not _PACKAGE_NAME.fullmatch(package) or package in {".", ".."}:
        raise InputError(f"invalid package name {package!r}")
    return package


def _is_within(path: Path, root: Path) -> bool:
    return path == root or root in path.parents


def crawl_packages(root: Path) -> dict[str, Path]:
    """Map package names to directories found under ``root`` (the first of each name wins).

    See :func:`crawl_all_packages` for the order and what is skipped.
    """
    return {name: found[0] for name, found in crawl_all_packages(root).items()}


def crawl_all_packages(root: Path) -> dict[str, list[Path]]:
    """Map package names to every directory under ``root`` whose ``package.xml`` names them.

    Breadth-first and sorted, so the shallowest (then alphabetically first) package of a name
    comes first. A directory holding a ``package.xml`` is a package and is not descended into
    (ROS convention). Hidden directories, ``.venv``, ``node_modules`` and symlinks leading
    outside ``root`` are skipped; at most ``MAX_CRAWL_DEPTH`` levels and ``MAX_CRAWL_DIRS``
    directories are visited.
    """
    found: dict[str, list[Path]] = {}
    real_root = Path(os.path.realpath(root))
    queue: deque[tuple[Path, int]] = deque([(root, 0)])
    visited = 0
    while queue and visited < MAX_CRAWL_DIRS:
        directory, depth = queue.popleft()
        visited += 1
        manifest = directory / MANIFEST
        if _is_readable_file(manifest):
            name = read_package_name(manifest)
            if name:
                found.setdefault(name, []).append(directory)
            continue
        if depth >= MAX_CRAWL_DEPTH:
            continue
        try:
            entries = sorted(os.scandir(directory), key=lambda entry: entry.name)
        except OSError:
            continue
        for entry in entries:
            if entry.name.startswith(".") or entry.name in SKIPPED_DIR_NAMES:
                continue
            try:
                if not entry.is_dir():
                    continue
                if entry.is_symlink() and not _is_within(
                    Path(os.path.realpath(entry.path)), real_root
                ):
                    continue
            except OSError:
                continue
            queue.append((Path(entry.path), depth + 1))
    return found


def repository_root(start: Path) -> Path | None:
    """The repository of the package holding ``start``: its nearest ancestor with ``.git``, or
    else the directory that holds the package (a repository of several packages, or a
    workspace's ``src``). None when ``start`` lies in no package."""
    ancestors = list(start.absolute().parents)
    package = next((d for d in ancestors if _is_package_dir(d)), None)
    if package is None:
        return None
    for directory in (package, *package.parents):
        try:
            if (directory / ".git").exists():
                return directory
        except OSError:
            break
    return package.parent


_CRAWL_CACHE: dict[Path, dict[str, list[Path]]] = {}
"""Workspace crawls of this process (a sweep checks many files of one repository)."""


def _is_readable_file(path: Path) -> bool:
    """``path.is_file()``, False where the directory cannot be searched (``/proc/1/fdinfo``)."""
    try:
        return path.is_file()
    except OSError:
        return False


def _is_package_dir(directory: Path) -> bool:
    return _is_readable_file(directory / MANIFEST)


class PackageShadow(NamedTuple):
    """A package name found in more than one place: the directory used and the others.

    Each place is ``(directory, where)``, ``where`` naming how it was found (``the input's
    package``, ``workspace``, ``--package-path``, ``environment``).
    """

    package: str
    used: tuple[str, str]
    others: tuple[tuple[str, str], ...]

    def message(self) -> str:
        """One line naming every place and the one used (paths relative to the cwd)."""
        places = [self.used, *self.others]
        listed = ", ".join(f"{display_path(path)} ({where})" for path, where in places)
        return (
            f"package '{self.package}' found in {len(places)} places: {listed}; "
            f"using {display_path(self.used[0])}"
        )


def display_path(path: str | Path) -> str:
    """``path`` relative to the working directory when it lies inside it, else as given."""
    text = os.fspath(path)
    try:
        cwd = os.getcwd()
    except OSError:
        return text
    absolute = os.path.normpath(os.path.join(cwd, text))
    if _is_within(Path(absolute), Path(cwd)):
        return os.path.relpath(absolute, cwd)
    return text


_ENCLOSING = "the input's package"


@dataclass(frozen=True)
class PackageResolver:
    """Finds package directories; see the module docstring for the precedence.

    Attributes:
        explicit: ``--package NAME=DIR`` mappings (highest precedence).
        search_roots: ``--package-path`` directories, crawled for ``package.xml``.
        env_roots: Roots from ``ROS_PACKAGE_PATH`` and ``AMENT_PREFIX_PATH`` (as
            ``<prefix>/share``), crawled the same way.
        start_file: The input file; its ancestors are tried right after ``explicit``.
        workspace_roots: Swept directories holding the input and its repository, crawled
            after the ancestors and before ``search_roots``.
    """

    explicit: Mapping[str, Path]
    search_roots: Sequence[Path]
    env_roots: Sequence[Path]
    start_file: Path | None
    workspace_roots: Sequence[Path] = ()
    _crawls: dict[Path, dict[str, list[Path]]] = field(
        default_factory=dict, init=False, repr=False, compare=False, hash=False
    )
    _shadowed: dict[str, PackageShadow] = field(
        default_factory=dict, init=False, repr=False, compare=False, hash=False
    )
    _found: dict[str, Path] = field(
        default_factory=dict, init=False, repr=False, compare=False, hash=False
    )

    @classmethod
    def from_options(
        cls,
        packages: Sequence[str],
        package_paths: Sequence[str],
        start_file: Path | None,
        environ: Mapping[str, str] | None = None,
        workspace: Sequence[str] = (),
    ) -> PackageResolver:
        """Build a resolver from ``--package``/``--package-path`` values and the environment.

        Args:
            packages: ``NAME=DIR`` strings; a later mapping of the same name wins.
            package_paths: Directories to crawl for packages.
            start_file: The input file (None for stdin).
            environ: Environment to read ``ROS_PACKAGE_PATH``/``AMENT_PREFIX_PATH`` from
                (defaults to ``os.environ``). Missing directories there are ignored.
            workspace: Directories being swept that hold the input (``jacob check DIR``);
                the input's :func:`repository_root` is added to them.

        Raises:
            UsageError: Bad ``NAME=DIR`` syntax, invalid name, or a missing directory.
        """
        environ = os.environ if environ is None else environ
        explicit = dict(_parse_mapping(text) for text in packages)
        search_roots = [_existing_dir(text, "--package-path") for text in package_paths]
        roots = [Path(text).absolute() for text in workspace if Path(text).is_dir()]
        repository = repository_root(start_file) if start_file is not None else None
        if repository is not None:
            roots.append(repository)
        return cls(
            explicit=explicit,
            search_roots=search_roots,
            env_roots=env_roots_from(environ),
            start_file=start_file.absolute() if start_file is not None else None,
            workspace_roots=list(dict.fromkeys(roots)),
        )

    def find(self, package: str) -> Path:
        """Return the directory of ``package``.

        Tries explicit mappings, then the ancestors of the start file (an ancestor matches if
        its ``package.xml`` names the package, or if its directory name is the package and it
        is or lies inside a package, which covers example-robot-data's
        ``share/example-robot-data`` and ``robots/<pkg>_description``), then the workspace,
        search and environment roots. Other places holding the package are recorded (see
        :meth:`shadowed`).

        Raises:
            PackageNotFoundError: Listing every place that was searched.
            InputError: ``package`` is not a valid package name.
        """
        check_package_name(package)
        if package in self.explicit:
            return self.explicit[package]
        if package in self._found:
            return self._found[package]
        places = self._places(package)
        if not places:
            raise PackageNotFoundError(package, self.searched())
        used, *rest = places
        real = os.path.realpath(used[0])
        others = tuple((str(path), where) for path, where in rest if os.path.realpath(path) != real)
        if others:
            self._shadowed[package] = PackageShadow(package, (str(used[0]), used[1]), others)
        self._found[package] = used[0]
        return used[0]

    def searched(self) -> list[str]:
        """Every place :meth:`find` looks in, in order (for the not-found message)."""
        searched = [] if self.start_file is None else [f"ancestors of {self.start_file}"]
        searched += [
            f"{root} ({kind})" for kind, roots in self._crawled_sources() for root in roots
        ]
        return searched

    def shadowed(self) -> list[PackageShadow]:
        """The packages found so far in more than one place, in the order they were found."""
        return list(self._shadowed.values())

    def _crawled_sources(self) -> list[tuple[str, Sequence[Path]]]:
        return [
            ("workspace", self.workspace_roots),
            ("--package-path", self.search_roots),
            ("environment", self.env_roots),
        ]

    def _places(self, package: str) -> list[tuple[Path, str]]:
        """Every directory holding ``package``, in precedence order, with how it was found."""
        places: list[tuple[Path, str]] = []
        if self.start_file is not None:
            hit = self._find_upwards(package)
            if hit is not None:
                places.append((hit, _ENCLOSING))
        for kind, roots in self._crawled_sources():
            for root in roots:
                places.extend((hit, kind) for hit in self._find_under(root, package))
        unique: dict[str, tuple[Path, str]] = {}
        for path, where in places:
            unique.setdefault(os.path.realpath(path), (path, where))
        return list(unique.values())

    def resolve_uri(self, uri: str, base_dir: Path | None) -> Path:
        """Turn a mesh or include URI into a path (not checked for existence).

        Handles ``package://pkg/rel`` (``rel`` may not climb out of the package),
        ``file:///abs`` (and ``file://localhost/abs``), absolute paths, and relative paths
        (against ``base_dir``, else the start file's directory, else the working directory).

        Raises:
            PackageNotFoundError: The package cannot be found.
            RefusedInputError: A ``package://`` path climbs out of its package.
            InputError: Unsupported scheme or malformed URI.
        """
        parsed = urlparse(uri)
        if parsed.scheme == "package":
            package_dir = self.find(unquote(parsed.netloc))
            relative = unquote(parsed.path).lstrip("/")
            target = Path(os.path.normpath(package_dir / relative))
            if not _is_within(target, Path(os.path.normpath(package_dir))):
                raise RefusedInputError(f"{uri} points outside its package directory")
            return target
        if parsed.scheme == "file":
            if parsed.netloc not in {"", "localhost"}:
                raise InputError(f"unsupported file URI host in {uri!r}")
            return Path(unquote(parsed.path))
        if parsed.scheme and len(parsed.scheme) > 1:
            raise InputError(f"unsupported URI scheme '{parsed.scheme}' in {uri!r}")
        path = Path(uri)
        if path.is_absolute():
            return path
        if base_dir is None:
            base_dir = self.start_file.parent if self.start_file is not None else Path.cwd()
        return Path(os.path.normpath(base_dir / path))

    def allowed_roots(self) -> list[Path]:
        """Directories (symlinks resolved) that file access may be confined to.

        The start file's directory and nearest enclosing package (for both the path as given
        and its symlink-resolved target), every explicit package directory, every search root
        and every environment root. Workspace roots are not included (a repository may hold
        more than packages): only the packages found in them are, through ``$(find)``.
        """
        roots: list[Path] = []
        if self.start_file is not None:
            for start_dir in (
                self.start_file.parent,
                Path(os.path.realpath(self.start_file)).parent,
            ):
                roots.append(start_dir)
                enclosing = next(
                    (d for d in (start_dir, *start_dir.parents) if _is_package_dir(d)), None
                )
                if enclosing is not None:
                    roots.append(enclosing)
        roots.extend(self.explicit.values())
        roots.extend(self.search_roots)
        roots.extend(self.env_roots)
        unique: dict[Path, None] = {}
        for root in roots:
            unique.setdefault(Path(os.path.realpath(root)), None)
        return list(unique)

    def to_dict(self) -> dict[str, Any]:
        """Return a JSON-ready form (for handing the resolver to the xacro worker).

        The workspace roots are crawled here and their packages handed over: the xacro
        sandbox may not list directories outside its allowed roots.
        """
        workspace = {
            str(root): {
                name: [str(path) for path in paths] for name, paths in self._crawl(root).items()
            }
            for root in self.workspace_roots
        }
        return {
            "workspace_crawls": workspace,
            "explicit": {name: str(path) for name, path in self.explicit.items()},
            "search_roots": [str(path) for path in self.search_roots],
            "env_roots": [str(path) for path in self.env_roots],
            "workspace_roots": [str(path) for path in self.workspace_roots],
            "start_file": None if self.start_file is None else str(self.start_file),
        }

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> PackageResolver:
        """Rebuild a resolver from :meth:`to_dict` output."""
        start = data.get("start_file")
        resolver = cls(
            explicit={name: Path(path) for name, path in data["explicit"].items()},
            search_roots=[Path(path) for path in data["search_roots"]],
            env_roots=[Path(path) for path in data["env_roots"]],
            start_file=None if start is None else Path(start),
            workspace_roots=[Path(path) for path in data.get("workspace_roots", ())],
        )
        for root, crawl in data.get("workspace_crawls", {}).items():
            resolver._crawls[Path(root)] = {
                name: [Path(path) for path in paths] for name, paths in crawl.items()
            }
        return resolver

    def _find_under(self, root: Path, package: str) -> list[Path]:
        direct = root / package
        hits = []
        if _is_package_dir(direct) and read_package_name(direct / MANIFEST) == package:
            hits.append(direct)
        return hits + self._crawl(root).get(package, [])

    def _crawl(self, root: Path) -> dict[str, list[Path]]:
        if root not in self._crawls:
            if root in self.workspace_roots:
                if root not in _CRAWL_CACHE:
                    _CRAWL_CACHE[root] = crawl_all_packages(root)
                self._crawls[root] = _CRAWL_CACHE[root]
            else:
                self._crawls[root] = crawl_all_packages(root)
        return self._crawls[root]

    def _find_upwards(self, package: str) -> Path | None:
        assert self.start_file is not None
        ancestors = list(self.start_file.parents)
        for index, directory in enumerate(ancestors):
            if _is_package_dir(directory) and (
                directory.name == package or read_package_name(directory / MANIFEST) == package
            ):
                return directory
            if directory.name == package and any(map(_is_package_dir, ancestors[index + 1 :])):
                return directory
        return None


def env_roots_from(environ: Mapping[str, str]) -> list[Path]:
    """Return existing ``ROS_PACKAGE_PATH`` dirs and ``<prefix>/share`` of ``AMENT_PREFIX_PATH``."""
    candidates = [Path(p) for p in environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep) if p]
    candidates += [
        Path(p) / "share" for p in environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p
    ]
    unique: dict[Path, None] = {}
    for path in candidates:
        if path.is_dir():
            unique.setdefault(path.absolute(), None)
    return list(unique)


def _parse_mapping(text: str) -> tuple[str, Path]:
    name, sep, directory = text.partition("=")
    name = name.strip()
    if not sep or not name or not directory:
        raise UsageError(f"--package expects NAME=DIR, got {text!r}")
    if not _PACKAGE_NAME.fullmatch(name) or name in {".", ".."}:
        raise UsageError(f"--package {text!r}: {name!r} is not a valid package name")
    return name, _existing_dir(directory, f"--package {name}=DIR")


def _existing_dir(text: str, option: str) -> Path:
    path = Path(text).expanduser()
    if not path.is_dir():
        raise UsageError(f"{option}: {text} is not an existing directory")
    return path.absolute()
