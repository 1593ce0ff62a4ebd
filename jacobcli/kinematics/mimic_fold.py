"""The map from a model with honoured mimic joints to the same robot with every joint free.

``q_full = F(q)`` (each mimic joint at ``multiplier * q_root + offset``) and
``v_full = G v`` (G is constant: identity rows for independent joints, ``multiplier`` in the
root's column for a mimic joint's row). With them, quantities Pinocchio gets wrong on mimic
models are computed on the full model and folded back: ``J = J_full G`` and
``dJ/dt = dJ_full/dt(F(q), G q̇) G``.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np


class _MimicCoordinate(NamedTuple):
    full_idx_q: int
    full_nq: int
    root_idx_q: int
    root_nq: int
    scaling: float
    offset: float


class MimicFold:
    """``F`` and ``G`` between ``model`` (mimics honoured) and ``full`` (built without them).

    Both models must hold the same joint names; frames keep their indices between them.
    """

    def __init__(self, model: Any, full: Any) -> None:
        self.full = full
        self._full_data: Any = None  # created on first use: Data costs ~nv³ to build
        self.velocity_map = np.zeros((int(full.nv), int(model.nv)))
        self._copies: list[tuple[slice, slice]] = []
        self._mimics: list[_MimicCoordinate] = []
        mimicked = dict(zip(model.mimicking_joints, model.mimicked_joints, strict=True))
        for full_id in range(1, full.njoints):
            target = full.joints[full_id]
            joint_id = int(model.getJointId(str(full.names[full_id])))
            source = model.joints[joint_id]
            if joint_id in mimicked:
                root = model.joints[int(mimicked[joint_id])]
                mimic = source.extract()
                self._mimics.append(
                    _MimicCoordinate(
                        target.idx_q, target.nq, root.idx_q, root.nq, mimic.scaling, mimic.offset
                    )
                )
                self.velocity_map[target.idx_v, root.idx_v] = mimic.scaling
                continue
            self._copies.append(
                (
                    slice(target.idx_q, target.idx_q + target.nq),
                    slice(source.idx_q, source.idx_q + source.nq),
                )
            )
            for k in range(int(source.nv)):
                self.velocity_map[target.idx_v + k, source.idx_v + k] = 1.0

    def configuration(self, q: np.ndarray) -> np.ndarray:
        """``F(q)``: the full model's configuration of the same pose."""
        q_full = np.zeros(int(self.full.nq))
        for into, source in self._copies:
            q_full[into] = q[source]
        for m in self._mimics:
            if m.root_nq == 2:
                root_value = math.atan2(q[m.root_idx_q + 1], q[m.root_idx_q])
            else:
                root_value = float(q[m.root_idx_q])
            value = m.scaling * root_value + m.offset
            if m.full_nq == 2:
                q_full[m.full_idx_q : m.full_idx_q + 2] = (math.cos(value), math.sin(value))
            else:
                q_full[m.full_idx_q] = value
        return q_full

    def velocity(self, v: np.ndarray) -> np.ndarray:
        """``G v``: the full model's joint velocity of the same motion."""
        return self.velocity_map @ np.asarray(v, dtype=float)

    def frame_jacobian_time_variation(
        self, q: np.ndarray, v: np.ndarray, frame_id: int, reference: Any
    ) -> np.ndarray:
        """``dJ_full/dt(F(q), G v) G`` for frame ``frame_id`` in Pinocchio ``reference``."""
        import pinocchio as pin

        full = self.full
        if self._full_data is None:
            self._full_data = full.createData()
        data = self._full_data
        pin.computeJointJacobiansTimeVariation(full, data, self.configuration(q), self.velocity(v))
        djac = pin.getFrameJacobianTimeVariation(full, data, frame_id, reference)
        return np.asarray(djac, dtype=float).reshape(6, int(full.nv)) @ self.velocity_map
