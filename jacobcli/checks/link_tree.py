"""The description's link tree for rules that walk it: linear time, safe on any input.

Description-stage rules also run on files whose tree is broken (a cycle, two parents), which
other rules report: every walk here visits a link at most once and never recurses.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterator
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from jacobcli.loading.description import Description, UrdfJoint


class LinkTree:
    """Joints by parent link and by child link, with walks that visit each link once."""

    def __init__(self, description: Description) -> None:
        self.root = description.root_link
        self.below: dict[str, list[UrdfJoint]] = {}
        self.above: dict[str, UrdfJoint] = {}
        for joint in description.joints:
            self.below.setdefault(joint.parent, []).append(joint)
            self.above.setdefault(joint.child, joint)

    def top_down(self) -> list[UrdfJoint]:
        """Every joint reachable from the root, parents before children."""
        order: list[UrdfJoint] = []
        seen, pending = {self.root}, deque([self.root])
        while pending:
            for joint in self.below.get(pending.popleft(), ()):
                if joint.child not in seen:
                    seen.add(joint.child)
                    order.append(joint)
                    pending.append(joint.child)
        return order

    def subtree(self, link: str, *, fixed_only: bool = False) -> Iterator[str]:
        """``link`` and the links below it (only through fixed joints with ``fixed_only``)."""
        seen, pending = {link}, [link]
        while pending:
            name = pending.pop()
            yield name
            for joint in reversed(self.below.get(name, ())):
                if joint.child not in seen and (not fixed_only or joint.type == "fixed"):
                    seen.add(joint.child)
                    pending.append(joint.child)

    def body_head(self, link: str) -> str:
        """The first link above ``link`` (or itself) reached by a moving joint, or the root."""
        seen = {link}
        while link in self.above and self.above[link].type == "fixed":
            link = self.above[link].parent
            if link in seen:
                break
            seen.add(link)
        return link

    def rigid_body(self, link: str) -> list[str]:
        """The links fixed together with ``link`` (its head and every link fixed below it)."""
        return list(self.subtree(self.body_head(link), fixed_only=True))
