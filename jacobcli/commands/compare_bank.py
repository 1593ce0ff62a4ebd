"""jacob's own kinematics at the user's configurations, computed once and cached (``compare``).

Every Jacobian is stacked over the samples: ``S x 6 x nv``, rows ``[vx, vy, vz, wx, wy, wz]``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import Robot

_DQ_DV_STEP = 1e-6


@dataclass
class ReferenceBank:
    """Jacobians, placements and ``dq/dv`` of a robot at a fixed list of configurations."""

    robot: Robot
    configurations: tuple[np.ndarray, ...]
    _jacobians: dict[tuple[int, Reference], np.ndarray] = field(default_factory=dict)
    _placements: dict[int, tuple[np.ndarray, np.ndarray]] = field(default_factory=dict)
    _dq_dv: np.ndarray | None = None

    def jacobians(self, frame: int, reference: Reference) -> np.ndarray:
        """``S x 6 x nv`` Jacobians of frame index ``frame`` expressed in ``reference``."""
        key = (frame, reference)
        if key not in self._jacobians:
            ref = self.robot.frame_at(frame)
            self._jacobians[key] = np.stack(
                [self.robot.frame_jacobian(q, ref, reference) for q in self.configurations]
            )
        return self._jacobians[key]

    def placements(self, frame: int) -> tuple[np.ndarray, np.ndarray]:
        """World translations ``S x 3`` (m) and rotations ``S x 3 x 3`` of frame ``frame``."""
        if frame not in self._placements:
            ref = self.robot.frame_at(frame)
            placements = [self.robot.frame_placement(q, ref) for q in self.configurations]
            self._placements[frame] = (
                np.stack([np.array(p.translation, dtype=float) for p in placements]),
                np.stack([np.array(p.rotation, dtype=float) for p in placements]),
            )
        return self._placements[frame]

    def dq_dv(self) -> np.ndarray:
        """``S x nq x nv``: how each configuration coordinate moves per unit velocity at q.

        Central differences of ``pin.integrate`` (exact to ~1e-10): a continuous joint's column
        is ``(-sin, cos)``, a free-flyer's the quaternion derivative.
        """
        if self._dq_dv is None:
            nv, h = self.robot.nv, _DQ_DV_STEP
            blocks = []
            for q in self.configurations:
                block = np.zeros((self.robot.nq, nv))
                for j in range(nv):
                    step = np.zeros(nv)
                    step[j] = h
                    forward = self.robot.integrate(q, step)
                    backward = self.robot.integrate(q, -step)
                    block[:, j] = (forward - backward) / (2 * h)
                blocks.append(block)
            self._dq_dv = np.stack(blocks)
        return self._dq_dv

    def frames_at_offset(self, frame: int, offset: np.ndarray, tolerance: float) -> tuple[str, ...]:
        """Frames rigidly attached to ``frame`` with their origin at ``offset`` (its axes, m)."""
        origin, rotation = self.placements(frame)
        found: list[str] = []
        for index in range(self.robot.model.nframes):
            if index == frame:
                continue
            position, _ = self.placements(index)
            local = np.einsum("sji,sj->si", rotation, position - origin)
            rigid = float(np.max(np.abs(local - local[0]))) <= 1e-9 + 1e-9 * np.abs(local).max()
            if rigid and float(np.max(np.abs(local[0] - offset))) <= tolerance:
                name = str(self.robot.model.frames[index].name)
                if name not in found:
                    found.append(name)
        return tuple(found)
