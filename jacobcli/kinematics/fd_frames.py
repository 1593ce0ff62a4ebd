"""Finite-difference Jacobians of many frames at once: one perturbation per velocity column.

Changing only joint ``j``'s configuration moves everything below ``j`` rigidly with it. So for
column ``c`` of joint ``j`` (at ``M_j``), with ``Y± = M_j⁻¹ M_j±`` the joint's relative motion
after the perturbations ``q± = integrate(q, ±eps e_c)``, a frame ``f`` below it (at ``M_f``,
offset ``O = M_j⁻¹ M_f``) moves by ``X± = M_f⁻¹ M_f± = O⁻¹ Y± O``, and its central differences,
in world axes, are

- ``v = R_j ((R_Y+ - R_Y-) R_jᵀ (p_f - p_j) + p_Y+ - p_Y-) / (2 eps)``,
- ``w = R_j (log3(R_Y+) - log3(R_Y-)) / (2 eps)``  (``log3`` commutes with the conjugation):

exactly the differences :class:`jacobcli.kinematics.fd_kernel.FrameFiniteDifference` takes of
the frame's placement, with each column perturbed once for every frame it moves (Tiago dual:
101 perturbations for 259 frames, instead of 930 for their 102 joints, or 2,000 frame by frame)
and the transport to each frame vectorised.

A mimic joint moves with its primary column, so the rigid-subtree argument fails where mimic
joints are honoured: there, the frames on one joint share that joint's perturbations of every
supporting column and each frame's offset is applied to them (the same formulas, per joint).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
import pinocchio as pin

from jacobcli.kinematics.fd_kernel import FrameFiniteDifference, express_twists
from jacobcli.kinematics.finite import require_finite
from jacobcli.kinematics.reference import Reference
from jacobcli.numerics.finite_difference import DEFAULT_EPS

if TYPE_CHECKING:
    from jacobcli.kinematics.robot import FrameRef, Robot


class _JointDifferences(FrameFiniteDifference):
    """Central differences of one joint's placement, kept per column."""

    def differences(
        self, q: np.ndarray, eps: float
    ) -> tuple[Any, np.ndarray, np.ndarray, np.ndarray]:
        """Base placement, and per column ``R_Y+ - R_Y-``, ``p_Y+ - p_Y-``, log3 difference."""
        model, data, fid, step = self.model, self.data, self.frame_id, self._step
        k = self.columns.size
        rotation, translation, angle = np.empty((k, 3, 3)), np.empty((k, 3)), np.empty((k, 3))
        q = q if self._q_index is None else q[self._q_index]
        pin.forwardKinematics(model, data, q)
        base = pin.updateFramePlacement(model, data, fid).copy()
        for i, column in enumerate(self._steps):
            step[column] = eps
            pin.forwardKinematics(model, data, pin.integrate(model, q, step))
            plus = base.actInv(pin.updateFramePlacement(model, data, fid))
            step[column] = -eps
            pin.forwardKinematics(model, data, pin.integrate(model, q, step))
            minus = base.actInv(pin.updateFramePlacement(model, data, fid))
            step[column] = 0.0
            rotation[i] = plus.rotation - minus.rotation
            translation[i] = plus.translation - minus.translation
            angle[i] = pin.log3(plus.rotation) - pin.log3(minus.rotation)
        return base, rotation, translation, angle


class FramesFiniteDifference:
    """Finite-difference Jacobians of ``frames`` (6 x k blocks on each frame's support).

    The blocks equal the per-frame kernel's to rounding (``tests/test_fd_frames.py``); the
    columns of ``frames[i]`` are ``robot.supporting_velocity_indices(frames[i])``, as there.

    Args:
        robot: the loaded robot.
        frames: the frames.
    """

    def __init__(self, robot: Robot, frames: Sequence[FrameRef]) -> None:
        self.frames = tuple(frames)
        self.robot = robot
        self._columns = [robot.supporting_velocity_indices(frame) for frame in self.frames]
        mimic = any("Mimic" in joint.shortname() for joint in robot.model.joints)
        self._cache: dict[tuple[bytes, Reference, float], list[np.ndarray]] = {}
        self._blocks = (
            _PerJoint(robot, self.frames)
            if mimic
            else _PerColumn(robot, self.frames, self._columns)
        )

    def columns(self, index: int) -> np.ndarray:
        """Velocity indices of the block of ``frames[index]``."""
        return self._columns[index]

    def blocks(
        self, q: np.ndarray, reference: Reference, eps: float = DEFAULT_EPS
    ) -> list[np.ndarray]:
        """One 6 x k block per frame, in ``frames`` order."""
        blocks = self._blocks.blocks(q, reference, eps)
        for frame, block in zip(self.frames, blocks, strict=True):
            require_finite(self.robot, block, "finite-difference Jacobian", frame=frame.name, q=q)
        return blocks

    def kernel(self, index: int) -> FrameKernelView:
        """A one-frame kernel (``columns``, ``block(q, reference, eps)``) for ``frames[index]``.

        The views of one instance share their computations: the blocks of every frame are
        computed at once for the last configurations asked for (``jacob check`` checks its
        frames one after the other over the same few configurations).
        """
        return FrameKernelView(self, index)

    def cached_blocks(self, q: np.ndarray, reference: Reference, eps: float) -> list[np.ndarray]:
        """:meth:`blocks`, remembered for the last ``CACHED_CONFIGURATIONS`` arguments."""
        key = (q.tobytes(), reference, float(eps))
        cache = self._cache
        if key not in cache:
            if len(cache) >= CACHED_CONFIGURATIONS:
                cache.pop(next(iter(cache)))
            cache[key] = self.blocks(q, reference, eps)
        return cache[key]


CACHED_CONFIGURATIONS = 64
"""Configurations whose blocks :meth:`FramesFiniteDifference.cached_blocks` keeps (oldest out)."""


class FrameKernelView:
    """One frame of a :class:`FramesFiniteDifference`, shaped like a one-frame kernel."""

    def __init__(self, frames: FramesFiniteDifference, index: int) -> None:
        self._frames, self._index = frames, index
        self.columns = frames.columns(index)

    def block(self, q: np.ndarray, reference: Reference, eps: float = DEFAULT_EPS) -> np.ndarray:
        """6 x k finite-difference Jacobian of the frame's supporting columns at ``q``."""
        return self._frames.cached_blocks(q, reference, eps)[self._index]


class _PerColumn:
    """Each column perturbed once (full forward kinematics), transported to every frame it moves.

    Forward kinematics runs over the whole model (Tiago dual: 4 us a run, with ``integrate``),
    so building this costs nothing: no reduced model per joint.
    """

    def __init__(self, robot: Robot, frames: Sequence[FrameRef], columns: list[np.ndarray]):
        model = robot.model
        self.model, self.data = model, robot.data
        self.frame_ids = [frame.frame_id for frame in frames]
        joint_of = np.zeros(robot.nv, dtype=int)
        for j in range(1, model.njoints):
            joint = model.joints[j]
            joint_of[joint.idx_v : joint.idx_v + joint.nv] = j
        self.perturbed = sorted({int(c) for block in columns for c in block})
        self.joint_ids = sorted({int(joint_of[c]) for c in self.perturbed})
        position = {j: i for i, j in enumerate(self.joint_ids)}
        slot = {c: i for i, c in enumerate(self.perturbed)}
        self.column_joint = [int(joint_of[c]) for c in self.perturbed]
        self.slot_joint = np.array([position[j] for j in self.column_joint], dtype=int)
        sizes = [block.size for block in columns]
        self.pair_frame = np.repeat(np.arange(len(columns), dtype=int), sizes)
        self.pair_slot = np.array([slot[int(c)] for block in columns for c in block], dtype=int)
        ends = np.cumsum(sizes, dtype=int)
        self.slices = list(zip((ends - sizes).tolist(), ends.tolist(), strict=True))
        self._step = np.zeros(robot.nv)

    def _differences(
        self, q: np.ndarray, eps: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, dict[int, Any]]:
        """Per perturbed column ``R_Y+ - R_Y-``, ``p_Y+ - p_Y-``, the log3 difference; bases."""
        model, data, step = self.model, self.data, self._step
        k = len(self.perturbed)
        rotation, translation, angle = np.empty((k, 3, 3)), np.empty((k, 3)), np.empty((k, 3))
        pin.forwardKinematics(model, data, q)
        bases = {j: data.oMi[j].copy() for j in self.joint_ids}
        for i, (column, joint) in enumerate(zip(self.perturbed, self.column_joint, strict=True)):
            base = bases[joint]
            step[column] = eps
            pin.forwardKinematics(model, data, pin.integrate(model, q, step))
            plus = base.actInv(data.oMi[joint])
            step[column] = -eps
            pin.forwardKinematics(model, data, pin.integrate(model, q, step))
            minus = base.actInv(data.oMi[joint])
            step[column] = 0.0
            rotation[i] = plus.rotation - minus.rotation
            translation[i] = plus.translation - minus.translation
            angle[i] = pin.log3(plus.rotation) - pin.log3(minus.rotation)
        return rotation, translation, angle, bases

    def _frame_placements(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        model, data = self.model, self.data
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        count = len(self.frame_ids)
        rotation, position = np.empty((count, 3, 3)), np.empty((count, 3))
        for i, f in enumerate(self.frame_ids):
            placement = data.oMf[f]
            rotation[i], position[i] = placement.rotation, placement.translation
        return rotation, position

    def blocks(self, q: np.ndarray, reference: Reference, eps: float) -> list[np.ndarray]:
        d_rotation, d_translation, d_angle, bases = self._differences(q, eps)
        r_frame, p_frame = self._frame_placements(q)
        r_joint = np.array([bases[j].rotation for j in self.joint_ids]).reshape(-1, 3, 3)
        p_joint = np.array([bases[j].translation for j in self.joint_ids]).reshape(-1, 3)
        r = r_joint[self.slot_joint]  # per perturbed column: its joint's world rotation
        scale = 0.5 / eps
        spin = r @ d_rotation @ r.transpose(0, 2, 1) * scale  # R_j (R_Y+ - R_Y-) R_jᵀ
        shift = np.einsum("cij,cj->ci", r, d_translation) * scale
        angular = np.einsum("cij,cj->ci", r, d_angle) * scale
        slot, frame = self.pair_slot, self.pair_frame
        offset = p_frame[frame] - p_joint[self.slot_joint[slot]]
        v = np.einsum("pij,pj->pi", spin[slot], offset) + shift[slot]
        w = angular[slot]
        if reference is Reference.LOCAL:
            rotation = r_frame[frame]
            v = np.einsum("pji,pj->pi", rotation, v)
            w = np.einsum("pji,pj->pi", rotation, w)
        elif reference is Reference.WORLD:
            v = v + np.cross(p_frame[frame], w)
        out = np.empty((6, slot.size))
        out[:3], out[3:] = v.T, w.T
        return [out[:, start:end] for start, end in self.slices]


class _PerJoint:
    """The frames on one joint share its perturbations (models with mimic joints)."""

    def __init__(self, robot: Robot, frames: Sequence[FrameRef]) -> None:
        model = robot.model
        self._joints: dict[int, _JointDifferences] = {}
        self._offsets: list[tuple[int, np.ndarray, np.ndarray]] = []
        for frame in frames:
            joint = int(model.frames[frame.frame_id].parentJoint)
            if joint not in self._joints:
                joint_frame = robot.frame_at(_joint_frame_index(model, joint))
                self._joints[joint] = _JointDifferences(robot, joint_frame)
            offset = model.frames[frame.frame_id].placement
            self._offsets.append((joint, offset.rotation.copy(), offset.translation.copy()))

    def blocks(self, q: np.ndarray, reference: Reference, eps: float) -> list[np.ndarray]:
        per_joint = {j: kernel.differences(q, eps) for j, kernel in self._joints.items()}
        scale = 0.5 / eps
        out = []
        for joint, r_local, p_local in self._offsets:
            base, rotation, translation, angle = per_joint[joint]
            v = (rotation @ p_local + translation) @ r_local * scale
            w = angle @ r_local * scale
            r0 = base.rotation @ r_local
            p0 = base.translation + base.rotation @ p_local
            out.append(express_twists(v.T, w.T, p0, r0, reference))
        return out


def _joint_frame_index(model: Any, joint: int) -> int:
    """The frame that sits on ``joint`` itself (the universe's for the root)."""
    for index, frame in enumerate(model.frames):
        if frame.parentJoint == joint and frame.type == pin.FrameType.JOINT:
            return index
    return 0
