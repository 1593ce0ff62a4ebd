"""Finite-difference Jacobians of many frames at once: one set of perturbations per joint.

Frames on the same joint move rigidly with it: with the joint at ``M±`` after the perturbations
of column ``c`` and a frame at the fixed offset ``jMf = (R_l, p_l)``, the frame's relative motion
is ``jMf⁻¹ (M0⁻¹ M±) jMf``. So, with ``X± = M0⁻¹ M±`` the joint's relative motion,

- ``v_f = R_lᵀ ((R_X+ - R_X-) p_l + p_X+ - p_X-) / (2 eps)``,
- ``w_f = R_lᵀ (log3(R_X+) - log3(R_X-)) / (2 eps)``  (``log3`` commutes with the conjugation),

in the frame's axes: the same central differences as
:class:`jacobcli.kinematics.fd_kernel.FrameFiniteDifference`, with the joint's forward
kinematics run once for all its frames (Tiago dual: 102 joints carry 259 frames). The frame's
offset is applied here rather than by ``updateFramePlacement``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import pinocchio as pin

from jacobcli.kinematics.fd_kernel import FrameFiniteDifference, express_twists
from jacobcli.kinematics.reference import Reference
from jacobcli.numerics.finite_difference import DEFAULT_EPS

if TYPE_CHECKING:
    from jacobcli.kinematics.robot import FrameRef, Robot


class _JointDifferences(FrameFiniteDifference):
    """Central differences of one joint's placement, kept per column for its frames."""

    def differences(
        self, q: np.ndarray, eps: float
    ) -> tuple[pin.SE3, np.ndarray, np.ndarray, np.ndarray]:
        """Base placement, and per column ``R_X+ - R_X-``, ``p_X+ - p_X-``, log3 difference."""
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

    Args:
        robot: the loaded robot.
        frames: the frames; those on one joint share its perturbations.
    """

    def __init__(self, robot: Robot, frames: Sequence[FrameRef]) -> None:
        model = robot.model
        self.frames = tuple(frames)
        self._joints: dict[int, _JointDifferences] = {}
        self._offsets: list[tuple[int, np.ndarray, np.ndarray]] = []
        for frame in self.frames:
            joint = int(model.frames[frame.index].parentJoint)
            if joint not in self._joints:
                joint_frame = robot.frame_at(_joint_frame_index(model, joint))
                self._joints[joint] = _JointDifferences(robot, joint_frame)
            offset = model.frames[frame.index].placement
            self._offsets.append((joint, offset.rotation.copy(), offset.translation.copy()))

    def columns(self, index: int) -> np.ndarray:
        """Velocity indices of the block of ``frames[index]``."""
        return self._joints[self._offsets[index][0]].columns

    def blocks(
        self, q: np.ndarray, reference: Reference, eps: float = DEFAULT_EPS
    ) -> list[np.ndarray]:
        """One 6 x k block per frame, in ``frames`` order."""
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


def _joint_frame_index(model: object, joint: int) -> int:
    """The frame that sits on ``joint`` itself (the universe's for the root)."""
    for index, frame in enumerate(model.frames):
        if frame.parentJoint == joint and frame.type == pin.FrameType.JOINT:
            return index
    return 0
