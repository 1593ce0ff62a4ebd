"""``jacobcli.load``: a URDF or xacro file to a :class:`~jacobcli.api.robot.Robot`."""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from jacobcli.errors import UsageError

if TYPE_CHECKING:
    from jacobcli.api.robot import Robot
    from jacobcli.loading.loader import LoadOptions

ROOT_JOINTS = ("fixed", "free-flyer", "planar")


def load_options(
    path: str | os.PathLike[str],
    *,
    xacro: bool | None = None,
    xacro_args: Mapping[str, str] | Sequence[str] | None = None,
    packages: Mapping[str, str | os.PathLike[str]] | Sequence[str] | None = None,
    package_paths: Sequence[str | os.PathLike[str]] = (),
    root_joint: str = "fixed",
    mimic: bool = True,
    untrusted: bool = False,
) -> LoadOptions:
    """The :class:`~jacobcli.loading.loader.LoadOptions` of :func:`load`'s arguments.

    Raises:
        UsageError: an unknown root joint or a malformed ``name:=value`` / ``NAME=DIR`` item.
    """
    from jacobcli.loading.loader import LoadOptions, parse_xacro_args

    if root_joint not in ROOT_JOINTS:
        raise UsageError(f"root_joint must be one of {', '.join(ROOT_JOINTS)}, got '{root_joint}'")
    if isinstance(xacro_args, Mapping):
        arguments = {str(k): str(v) for k, v in xacro_args.items()}
    else:
        arguments = parse_xacro_args(list(xacro_args or ()))
    if isinstance(packages, Mapping):
        package_items = tuple(f"{name}={os.fspath(where)}" for name, where in packages.items())
    else:
        package_items = tuple(packages or ())
    return LoadOptions(
        location=os.fspath(path),
        xacro=xacro,
        xacro_args=arguments,
        packages=package_items,
        package_paths=tuple(os.fspath(p) for p in package_paths),
        root_joint=root_joint,
        mimic=mimic,
        untrusted=untrusted or os.environ.get("JACOB_UNTRUSTED", "") not in ("", "0"),
    )


def load(
    path: str | os.PathLike[str],
    *,
    xacro: bool | None = None,
    xacro_args: Mapping[str, str] | Sequence[str] | None = None,
    packages: Mapping[str, str | os.PathLike[str]] | Sequence[str] | None = None,
    package_paths: Sequence[str | os.PathLike[str]] = (),
    root_joint: str = "fixed",
    mimic: bool = True,
    untrusted: bool = False,
) -> Robot:
    """Load a URDF or xacro file as ``jacob`` does: checked, expanded, built with Pinocchio.

    The same pipeline as every command: size limits, xacro in a sandboxed child, a strict XML
    parse and structural validation before Pinocchio sees the text.

    Args:
        path: the ``.urdf`` or ``.xacro`` file.
        xacro: force xacro expansion on or off (default: by the file's extension and content).
        xacro_args: xacro arguments, ``{"name": "value"}`` or ``["name:=value", ...]``.
        packages: where ``package://NAME`` and ``$(find NAME)`` point: ``{"NAME": dir}`` or
            ``["NAME=DIR", ...]``.
        package_paths: directories searched for ``package.xml`` files.
        root_joint: ``"fixed"``, ``"free-flyer"`` or ``"planar"`` (a mobile base).
        mimic: honour ``<mimic>`` joints (False: every joint independent).
        untrusted: refuse xacro (also ``JACOB_UNTRUSTED=1``), for files you did not write.

    Returns:
        The :class:`~jacobcli.api.robot.Robot`.

    Raises:
        InputError: the file cannot be read, expanded, parsed or built (a subclass says which:
            ``XmlSyntaxError``, ``UrdfStructureError``, ``XacroError``, ``PackageNotFoundError``,
            ``ResourceLimitError``, ``RefusedInputError``, ``ModelBuildError``).
        UsageError: an invalid option.
    """
    from jacobcli.api.robot import Robot
    from jacobcli.loading.loader import load_robot

    if not os.fspath(path) or os.fspath(path) == "-":
        raise UsageError("load() takes a file path (standard input is for the CLI)")
    options = load_options(
        Path(path),
        xacro=xacro,
        xacro_args=xacro_args,
        packages=packages,
        package_paths=package_paths,
        root_joint=root_joint,
        mimic=mimic,
        untrusted=untrusted,
    )
    return Robot(load_robot(options))
