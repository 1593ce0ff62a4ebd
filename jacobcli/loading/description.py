"""The text-level robot description: validated URDF text plus what jacob reads from it directly.

Built from the strictly parsed XML, before any native parser runs. Values are read leniently
here because :mod:`jacobcli.loading.structure` has already reported malformed ones.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from types import MappingProxyType
from typing import Any, NamedTuple

MOVING_TYPES = frozenset({"revolute", "continuous", "prismatic", "floating", "planar"})


class UrdfMimic(NamedTuple):
    """A ``<mimic>`` element: ``q = multiplier * q_target + offset``."""

    joint: str
    multiplier: float
    offset: float


class UrdfJoint(NamedTuple):
    """A ``<joint>`` as written in the URDF (no Pinocchio involved)."""

    name: str
    type: str
    parent: str
    child: str
    line: int | None
    axis: tuple[float, float, float] = (1.0, 0.0, 0.0)
    origin_xyz: tuple[float, float, float] = (0.0, 0.0, 0.0)
    origin_rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)
    lower: float | None = None
    upper: float | None = None
    effort: float | None = None
    velocity: float | None = None
    mimic: UrdfMimic | None = None


class UrdfLink(NamedTuple):
    """A ``<link>`` as written in the URDF, with its own (unmerged) inertial data."""

    name: str
    line: int | None
    mass: float | None = None
    inertia: tuple[float, float, float, float, float, float] | None = (
        None  # ixx ixy ixz iyy iyz izz
    )


class Description(NamedTuple):
    """A validated robot description, ready to hand to Pinocchio or yourdfpy."""

    display_name: str
    sha256: str
    urdf_text: str
    robot_name: str
    links: tuple[UrdfLink, ...]
    joints: tuple[UrdfJoint, ...]
    root_link: str
    leaf_links: tuple[str, ...]
    path: Path | None = None
    from_xacro: bool = False
    xacro_args: Mapping[str, str] = MappingProxyType({})
    problems: tuple[Any, ...] = ()
    source_map: Any = None
    """For xacro, a :class:`~jacobcli.loading.source_map.SourceMap` from lines of
    ``urdf_text`` to source files and lines; None for a plain URDF (its lines are its own)."""
    overrides: tuple[str, ...] = ()
    """The ``--override`` edits applied to ``urdf_text`` (the file itself is unchanged)."""
    source_format: str = "urdf"
    """``urdf`` (URDF or xacro), or ``mjcf``: ``urdf_text`` is then the MJCF document."""

    def locate(self, line: int | None) -> tuple[str, int | None]:
        """The file and line where line ``line`` of ``urdf_text`` was written."""
        if self.source_map is None:
            return self.display_name, line
        return self.source_map.locate(line)

    @property
    def base_dir(self) -> Path | None:
        """Directory of the input file (None for standard input)."""
        return self.path.parent if self.path is not None else None

    def urdf_joint(self, name: str) -> UrdfJoint | None:
        """The URDF joint called ``name``, if any."""
        for joint in self.joints:
            if joint.name == name:
                return joint
        return None


def _floats(text: str | None, count: int, default: tuple[float, ...]) -> tuple[float, ...]:
    if text is None:
        return default
    try:
        values = tuple(float(part) for part in text.split())
    except ValueError:
        return default
    if len(values) != count or not all(math.isfinite(v) for v in values):
        return default
    return values


def _float(text: str | None) -> float | None:
    if text is None:
        return None
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def read_links(root: Any) -> tuple[UrdfLink, ...]:
    """Read every top-level ``<link>`` with its raw inertial values."""
    links = []
    for element in root.findall("link"):
        inertial = element.find("inertial")
        mass = inertia = None
        if inertial is not None:
            mass_el = inertial.find("mass")
            mass = _float(mass_el.get("value")) if mass_el is not None else None
            inertia_el = inertial.find("inertia")
            if inertia_el is not None:
                keys = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
                values = [_float(inertia_el.get(k, "0")) for k in keys]
                if all(v is not None for v in values):
                    inertia = tuple(float(v) for v in values if v is not None)
        links.append(
            UrdfLink(
                name=element.get("name", ""),
                line=element.sourceline,
                mass=mass,
                inertia=inertia,  # type: ignore[arg-type]
            )
        )
    return tuple(links)


def read_joints(root: Any) -> tuple[UrdfJoint, ...]:
    """Read every top-level ``<joint>`` as written."""
    joints = []
    for element in root.findall("joint"):
        parent = element.find("parent")
        child = element.find("child")
        origin = element.find("origin")
        axis = element.find("axis")
        limit = element.find("limit")
        mimic = element.find("mimic")
        joints.append(
            UrdfJoint(
                name=element.get("name", ""),
                type=element.get("type", ""),
                parent=parent.get("link", "") if parent is not None else "",
                child=child.get("link", "") if child is not None else "",
                line=element.sourceline,
                axis=_floats(axis.get("xyz") if axis is not None else None, 3, (1.0, 0.0, 0.0)),  # type: ignore[arg-type]
                origin_xyz=_floats(  # type: ignore[arg-type]
                    origin.get("xyz") if origin is not None else None, 3, (0.0, 0.0, 0.0)
                ),
                origin_rpy=_floats(  # type: ignore[arg-type]
                    origin.get("rpy") if origin is not None else None, 3, (0.0, 0.0, 0.0)
                ),
                lower=_float(limit.get("lower")) if limit is not None else None,
                upper=_float(limit.get("upper")) if limit is not None else None,
                effort=_float(limit.get("effort")) if limit is not None else None,
                velocity=_float(limit.get("velocity")) if limit is not None else None,
                mimic=UrdfMimic(
                    joint=mimic.get("joint", ""),
                    multiplier=_float(mimic.get("multiplier", "1")) or 0.0,
                    offset=_float(mimic.get("offset", "0")) or 0.0,
                )
                if mimic is not None
                else None,
            )
        )
    return tuple(joints)


def tree_roots_and_leaves(
    links: tuple[UrdfLink, ...], joints: tuple[UrdfJoint, ...]
) -> tuple[list[str], list[str]]:
    """Root links (no parent joint) and leaf links (no child joint), in declaration order."""
    children = {joint.child for joint in joints}
    parents = {joint.parent for joint in joints}
    roots = [link.name for link in links if link.name not in children]
    leaves = [link.name for link in links if link.name not in parents and link.name in children]
    if not joints:
        leaves = [link.name for link in links]
    return roots, leaves
