"""Asset rules: files the description refers to (J130 mesh-not-found).

Meshes are only checked for existence (``os.stat``), never opened or fetched, and only inside
the allowed directories: the input's directory tree, its enclosing package, ``--package`` /
``--package-path`` directories and the ROS environment roots (only the input's tree, and no
``package://`` lookup at all, with ``--untrusted``). Paths are compared after resolving
symlinks, so a link pointing out of the allowed directories is not followed.
"""

from __future__ import annotations

import os
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any
from urllib.parse import urlparse

from jacobcli.checks.model import CheckContext, Finding, Location, Severity, Stage
from jacobcli.checks.registry import rule
from jacobcli.checks.rules_common import registered
from jacobcli.errors import InputError, PackageNotFoundError, RefusedInputError
from jacobcli.loading.loader import make_resolver
from jacobcli.loading.packages import PackageResolver
from jacobcli.loading.validated_tree import validated_tree

NETWORK_SCHEMES = frozenset({"http", "https", "ftp"})


@rule("J130", "mesh-not-found", severity=Severity.WARNING, stage=Stage.DESCRIPTION)
def mesh_not_found(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """A ``<mesh filename=...>`` does not resolve to an existing file.

    What: every visual and collision mesh URI is resolved the way ROS tools do:
    ``package://pkg/path`` through the package resolver (``--package``, ``--package-path``,
    ``ROS_PACKAGE_PATH``, ``AMENT_PREFIX_PATH``, walking up from the input), ``file:///abs``,
    absolute and relative paths (relative to the input file). A warning is given when the
    package is unknown, the file is missing, or the URI is a network URL (``http://``: jacob
    never fetches it, and neither will most simulators). A path that leaves the allowed
    directories (through ``..`` or a symlink) is reported as information and not checked.
    The mesh is never opened: only its existence is checked.

    Why: a missing mesh breaks visualisation and collision checking, and the robot's
    collision model silently loses the link; a ``package://`` name that only resolves on the
    author's machine is the usual cause.

    Failing::

        <mesh filename="package://my_robot/meshes/forearm.stl"/>   <!-- no such file -->

    Passing::

        <mesh filename="package://my_robot/meshes/upper_arm.stl"/>  <!-- exists -->
    """
    description = context.description
    if description is None:
        return
    limits = context.load_options.limits
    root = validated_tree(description.urdf_text, description.display_name, limits)
    meshes = [(m.get("filename") or "", m.sourceline, _owner(m)) for m in root.iter("mesh")]
    if not meshes:
        return
    checker = _MeshChecker(context)
    found = registered("J130")
    for uri, line, link in meshes:
        outcome = checker.problem(uri)
        if outcome is None:
            continue
        severity, message, data = outcome
        location = Location(description.display_name, line, "mesh", link)
        yield found.finding(
            f"link '{link}': mesh {uri!r} {message}", location, severity=severity, uri=uri, **data
        )


def _owner(mesh: Any) -> str | None:
    """The name of the ``<link>`` a ``<mesh>`` element belongs to."""
    for ancestor in mesh.iterancestors():
        if ancestor.tag == "link":
            return str(ancestor.get("name"))
    return None


class _MeshChecker:
    """Resolves mesh URIs once each and says what (if anything) is wrong with them."""

    def __init__(self, context: CheckContext) -> None:
        description = context.description
        assert description is not None
        self.base_dir = description.base_dir
        self.resolver: PackageResolver = make_resolver(context.load_options, description.path)
        self.untrusted = context.load_options.untrusted
        roots = [self.base_dir] if self.base_dir is not None else []
        if not self.untrusted:
            roots += self.resolver.allowed_roots()
        self.roots = [Path(os.path.realpath(r)) for r in roots]
        self.memo: dict[str, tuple[Severity, str, dict[str, Any]] | None] = {}

    def problem(self, uri: str) -> tuple[Severity, str, dict[str, Any]] | None:
        if uri not in self.memo:
            self.memo[uri] = self._problem(uri)
        return self.memo[uri]

    def _problem(self, uri: str) -> tuple[Severity, str, dict[str, Any]] | None:
        if not uri.strip():
            return Severity.WARNING, "is empty", {}
        scheme = urlparse(uri).scheme.lower()
        if scheme in NETWORK_SCHEMES:
            return Severity.WARNING, "is a network URL; jacob never fetches it", {}
        if scheme not in {"", "package", "file"} and len(scheme) > 1:
            return Severity.WARNING, f"uses the unsupported scheme '{scheme}'", {}
        if scheme == "package" and not urlparse(uri).netloc:
            return Severity.WARNING, "names no package (package:/// has an empty name)", {}
        if scheme == "package" and self.untrusted:
            return Severity.INFO, "is not resolved with --untrusted (packages lie outside)", {}
        if scheme == "" and not Path(uri).is_absolute() and self.base_dir is None:
            return Severity.INFO, "is relative to standard input: not checked", {}
        try:
            path = self.resolver.resolve_uri(uri, self.base_dir)
        except PackageNotFoundError as error:
            message = f"is in package '{error.package}', which was not found; looked in: " + (
                ", ".join(error.searched) or "nowhere"
            )
            return Severity.WARNING, message, {"package": error.package, "searched": error.searched}
        except RefusedInputError:
            return Severity.INFO, "climbs out of its package directory: not checked", {}
        except InputError as error:
            return Severity.WARNING, f"cannot be resolved: {error.message}", {}
        real = Path(os.path.realpath(path))
        if not any(real == root or root in real.parents for root in self.roots):
            return Severity.INFO, f"resolves to {path}, outside the allowed directories", {}
        if not real.is_file():
            return (
                Severity.WARNING,
                f"resolves to {path}, which does not exist",
                {"path": str(path)},
            )
        return None
