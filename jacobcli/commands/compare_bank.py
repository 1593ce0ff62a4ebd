"""jacob's own kinematics at the user's configurations, computed once and cached (``compare``).

Every Jacobian is stacked over the samples: ``S x 6 x nv``, rows ``[vx, vy, vz, wx, wy, wz]``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from jacobcli.kinematics.finite import require_finite
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import Robot

_DQ_DV_STEP = 1e-6
_FOLD_TOLERANCE = 1e-9
"""Max difference between Pinocchio's frame Jacobian and its extended columns folded together."""


@dataclass
class ReferenceBank:
    """Jacobians, placements and ``dq/dv`` of a robot at a fixed list of configurations.

    ``mimic_joints`` are the Pinocchio joint ids of the mimic joints whose contribution to their
    target's column :meth:`mimic_contributions` separates.
    """

    robot: Robot
    configurations: tuple[np.ndarray, ...]
    mimic_joints: tuple[int, ...] = ()
    _jacobians: dict[tuple[int, Reference], np.ndarray] = field(default_factory=dict)
    _placements: dict[int, tuple[np.ndarray, np.ndarray]] = field(default_factory=dict)
    _contributions: dict[tuple[int, Reference], np.ndarray] = field(default_factory=dict)
    _extended: np.ndarray | None = None
    _dq_dv: np.ndarray | None = None

    def subset(self, indices: Sequence[int]) -> ReferenceBank:
        """A bank over the configurations at ``indices`` (nothing computed yet)."""
        return ReferenceBank(
            self.robot, tuple(self.configurations[i] for i in indices), self.mimic_joints
        )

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

    def _extended_world(self) -> np.ndarray:
        """``S x 6 x nvExtended``: Pinocchio's joint Jacobians in WORLD, one column per joint
        including mimic joints (a mimic joint's column already carries its multiplier)."""
        if self._extended is None:
            model, data = self.robot.model, self.robot.data
            blocks = []
            for q in self.configurations:
                pin.computeJointJacobians(model, data, q)
                block = np.array(data.J, dtype=float).reshape(6, -1)
                require_finite(self.robot, block, "joint Jacobians", q=q)
                blocks.append(block)
            self._extended = np.stack(blocks)
        return self._extended

    def mimic_contributions(self, frame: int, reference: Reference) -> np.ndarray:
        """``S x 6 x M``: what each mimic joint adds to its target's column of ``frame``'s
        Jacobian in ``reference`` (multiplier times the mimic joint's own column; zero when the
        mimic joint does not move the frame, or when Pinocchio's columns cannot be separated)."""
        key = (frame, reference)
        if key in self._contributions:
            return self._contributions[key]
        model = self.robot.model
        count = len(self.configurations)
        out = np.zeros((count, 6, len(self.mimic_joints)))
        support = {int(j) for j in model.supports[int(model.frames[frame].parentJoint)]}
        moving = [k for k, j in enumerate(self.mimic_joints) if j in support]
        if moving and self._folds_back(frame, support):
            extended = self._extended_world()
            position, rotation = self.placements(frame)
            for k in moving:
                world = extended[:, :, int(model.joints[self.mimic_joints[k]].idx_vExtended)]
                out[:, :, k] = _twist_in(world, position, rotation, reference)
        self._contributions[key] = out
        return out

    def _folds_back(self, frame: int, support: set[int]) -> bool:
        """True when the extended WORLD columns of the joints moving ``frame``, summed onto
        their velocity indices, give Pinocchio's frame Jacobian (the separation is exact)."""
        model, extended = self.robot.model, self._extended_world()
        folded = np.zeros((len(self.configurations), 6, self.robot.nv))
        for joint_id in support - {0}:
            joint = model.joints[joint_id]
            width = max(int(joint.nv), int(getattr(joint, "nvExtended", 0)))
            start, ext = int(joint.idx_v), int(joint.idx_vExtended)
            for offset in range(width):
                folded[:, :, start + offset] += extended[:, :, ext + offset]
        expected = self.jacobians(frame, Reference.WORLD)
        return float(np.max(np.abs(folded - expected), initial=0.0)) <= _FOLD_TOLERANCE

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


def _twist_in(
    world: np.ndarray, position: np.ndarray, rotation: np.ndarray, reference: Reference
) -> np.ndarray:
    """``S x 6`` WORLD twists (at the world origin) expressed in ``reference`` for a frame at
    ``position`` (``S x 3``) with ``rotation`` (``S x 3 x 3``)."""
    if reference is Reference.WORLD:
        return world
    linear = world[:, 0:3] + np.cross(world[:, 3:6], position)
    angular = world[:, 3:6]
    if reference is Reference.LOCAL:
        linear = np.einsum("sji,sj->si", rotation, linear)
        angular = np.einsum("sji,sj->si", rotation, angular)
    return np.concatenate([linear, angular], axis=1)
