"""The three Pinocchio reference frames, named as on the command line."""

from __future__ import annotations

from enum import Enum
from typing import Any

ROW_LABELS: tuple[str, ...] = ("vx", "vy", "vz", "wx", "wy", "wz")
"""Row order of every 6-D twist, wrench and Jacobian in jacob: linear first, then angular."""

ROW_ORDER = "linear-angular"


class Reference(str, Enum):
    """Frame in which a twist, wrench or Jacobian is expressed.

    LOCAL: the frame's own axes, at its origin. WORLD: world axes at the world origin (a spatial
    twist: its linear part is *not* the frame origin's velocity). LOCAL_WORLD_ALIGNED: world axes
    at the frame origin (the default; linear part is the origin's velocity in world axes).
    """

    LOCAL = "local"
    WORLD = "world"
    LOCAL_WORLD_ALIGNED = "local-world-aligned"

    @classmethod
    def parse(cls, text: str) -> Reference:
        """Accept ``local``, ``world``, ``local-world-aligned`` (or ``_``, any case, ``lwa``)."""
        key = text.strip().lower().replace("_", "-")
        if key == "lwa":
            return cls.LOCAL_WORLD_ALIGNED
        for member in cls:
            if member.value == key:
                return member
        raise ValueError(f"unknown reference frame '{text}' (local, world, local-world-aligned)")

    def to_pin(self) -> Any:
        """Return the matching ``pinocchio.ReferenceFrame`` value."""
        import pinocchio as pin

        return {
            Reference.LOCAL: pin.ReferenceFrame.LOCAL,
            Reference.WORLD: pin.ReferenceFrame.WORLD,
            Reference.LOCAL_WORLD_ALIGNED: pin.ReferenceFrame.LOCAL_WORLD_ALIGNED,
        }[self]
