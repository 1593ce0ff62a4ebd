"""What changed in a robot description as written: joints and links matched by name (``diff``).

A removed and an added joint with the same type, origin, axis and parent/child links (links
matched through their own likely renames) are reported as "likely renamed old -> new"; a removed
and an added link are when a matched joint connects them in the same place.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

from jacobcli.loading.description import Description, UrdfJoint, UrdfLink

JOINT_FIELDS = (
    "type",
    "parent",
    "child",
    "axis",
    "origin_xyz",
    "origin_rpy",
    "lower",
    "upper",
    "effort",
    "velocity",
    "mimic",
)
LINK_FIELDS = ("mass", "inertia")
VALUE_TOLERANCE = 1e-12


class FieldChange(NamedTuple):
    """One changed value of a joint or link (``name`` is the new name), with the new line."""

    element: str
    name: str
    field: str
    old: Any
    new: Any
    line: int | None


class Rename(NamedTuple):
    """A removed + added pair that looks like a rename."""

    element: str
    old: str
    new: str
    line: int | None


class StructureDiff(NamedTuple):
    """Added, removed and likely renamed joints and links, and every changed value."""

    added_joints: tuple[str, ...]
    removed_joints: tuple[str, ...]
    added_links: tuple[str, ...]
    removed_links: tuple[str, ...]
    renamed_joints: tuple[Rename, ...]
    renamed_links: tuple[Rename, ...]
    changes: tuple[FieldChange, ...]

    @property
    def identical(self) -> bool:
        """Nothing added, removed, renamed or changed."""
        return not any(getattr(self, name) for name in self._fields)

    def joint_map(self) -> dict[str, str]:
        """Old joint name -> new name for kept and renamed joints."""
        return {r.old: r.new for r in self.renamed_joints}

    def link_map(self) -> dict[str, str]:
        """Old link name -> new name for renamed links."""
        return {r.old: r.new for r in self.renamed_links}


def same_value(a: Any, b: Any) -> bool:
    """Equal, with floats (also inside tuples) within ``VALUE_TOLERANCE``."""
    if isinstance(a, float) and isinstance(b, float):
        return math.isclose(a, b, rel_tol=VALUE_TOLERANCE, abs_tol=VALUE_TOLERANCE)
    if isinstance(a, tuple) and isinstance(b, tuple):
        return len(a) == len(b) and all(same_value(x, y) for x, y in zip(a, b, strict=True))
    return bool(a == b)


def _placed_alike(old: UrdfJoint, new: UrdfJoint) -> bool:
    return (
        old.type == new.type
        and same_value(old.origin_xyz, new.origin_xyz)
        and same_value(old.origin_rpy, new.origin_rpy)
        and same_value(old.axis, new.axis)
    )


def _link_renames(
    pairs: list[tuple[UrdfJoint, UrdfJoint]], removed: set[str], added: set[str]
) -> dict[str, str]:
    """Links a matched joint pair connects at the same end under different names."""
    found: dict[str, str] = {}
    for old, new in pairs:
        for a, b in ((old.parent, new.parent), (old.child, new.child)):
            if a != b and a in removed and b in added and a not in found:
                found[a] = b
    return found


def _joint_renames(
    removed: list[UrdfJoint],
    added: list[UrdfJoint],
    links: dict[str, str],
    gone: set[str],
    new_links: set[str],
) -> list[tuple[UrdfJoint, UrdfJoint]]:
    """Pairs placed alike whose ends are the same links, or a removed link and an added one."""
    pairs = []
    free = list(added)
    for old in removed:
        for new in free:
            ends = [
                (links.get(a, a), b) for a, b in ((old.parent, new.parent), (old.child, new.child))
            ]
            same = [a == b for a, b in ends]
            swapped = [a in gone and b in new_links for a, b in ends]
            matched = all(s or w for s, w in zip(same, swapped, strict=True)) and any(same)
            if _placed_alike(old, new) and matched:
                pairs.append((old, new))
                free.remove(new)
                break
    return pairs


def _changes(
    element: str, old: list[Any], new: list[Any], keys: tuple[str, ...], links: dict[str, str]
) -> list[FieldChange]:
    out = []
    for old_item, new_item in zip(old, new, strict=True):
        for key in keys:
            a, b = getattr(old_item, key), getattr(new_item, key)
            if key in ("parent", "child"):
                a = links.get(a, a)
            if not same_value(a, b):
                out.append(FieldChange(element, new_item.name, key, a, b, new_item.line))
    return out


def diff_structure(old: Description, new: Description) -> StructureDiff:
    """Compare two descriptions joint by joint and link by link (by name, then by shape)."""
    old_joints = {j.name: j for j in old.joints}
    new_joints = {j.name: j for j in new.joints}
    old_links = {link.name: link for link in old.links}
    new_links = {link.name: link for link in new.links}
    removed_links = set(old_links) - set(new_links)
    added_links = set(new_links) - set(old_links)
    kept = [(old_joints[n], new_joints[n]) for n in old_joints if n in new_joints]
    links = _link_renames(kept, removed_links, added_links)
    renamed = _joint_renames(
        [j for n, j in old_joints.items() if n not in new_joints],
        [j for n, j in new_joints.items() if n not in old_joints],
        links,
        removed_links,
        added_links,
    )
    links.update(
        _link_renames(renamed, removed_links - set(links), added_links - set(links.values()))
    )
    joint_pairs = kept + renamed
    link_pairs: list[tuple[UrdfLink, UrdfLink]] = [
        (old_links[n], new_links[links.get(n, n)])
        for n in old_links
        if links.get(n, n) in new_links
    ]
    renamed_old = {o.name for o, _ in renamed}
    renamed_new = {n.name for _, n in renamed}
    return StructureDiff(
        added_joints=tuple(n for n in new_joints if n not in old_joints and n not in renamed_new),
        removed_joints=tuple(n for n in old_joints if n not in new_joints and n not in renamed_old),
        added_links=tuple(n for n in new_links if n in added_links and n not in links.values()),
        removed_links=tuple(n for n in old_links if n in removed_links and n not in links),
        renamed_joints=tuple(Rename("joint", o.name, n.name, n.line) for o, n in renamed),
        renamed_links=tuple(Rename("link", o, n, new_links[n].line) for o, n in links.items()),
        changes=tuple(
            _changes(
                "joint",
                [o for o, _ in joint_pairs],
                [n for _, n in joint_pairs],
                JOINT_FIELDS,
                links,
            )
            + _changes(
                "link", [o for o, _ in link_pairs], [n for _, n in link_pairs], LINK_FIELDS, {}
            )
        ),
    )
