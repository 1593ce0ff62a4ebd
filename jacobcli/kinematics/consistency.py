"""Identities every correct frame Jacobian satisfies, checked against Pinocchio's other outputs.

(a) ``J q̇`` equals the frame velocity from ``forwardKinematics(q, v)`` + ``getFrameVelocity``;
(b) the three reference frames agree: ``J_world = Ad(oMf) J_local`` and
``J_lwa = blockdiag(R, R) J_local``;
(c) ``dJ/dt`` (``computeJointJacobiansTimeVariation``; on a model with honoured mimic joints
computed without them and folded, see :meth:`Robot.frame_jacobian_time_variation`) equals the
central difference
``(J(integrate(q, eps q̇)) - J(integrate(q, -eps q̇))) / (2 eps)``;
(d) with ``J`` restricted to the supporting columns and rank r < k (a redundant chain), the
null-space projector ``N = I - J⁺ J`` satisfies ``J N = 0`` and ``N N = N``.

The comparison functions take plain matrices, so a corrupted input can be fed to each one.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

import numpy as np
import pinocchio as pin

from jacobcli.kinematics.finite import require_finite
from jacobcli.kinematics.reference import Reference

if TYPE_CHECKING:
    from jacobcli.kinematics.robot import FrameRef, Robot

RANK_TOLERANCE = 1e-10
"""Singular values below ``RANK_TOLERANCE * max(1, s_max)`` count as zero."""


def skew(vector: np.ndarray) -> np.ndarray:
    """The 3 x 3 matrix ``[v]×`` with ``[v]× w = v × w``."""
    x, y, z = vector
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def reference_frame_error(
    j_local: np.ndarray,
    j_world: np.ndarray,
    j_lwa: np.ndarray,
    rotation: np.ndarray,
    translation: np.ndarray,
) -> float:
    """Largest violation of ``J_world = Ad(oMf) J_local`` and ``J_lwa = diag(R, R) J_local``.

    ``Ad(oMf) = [[R, [p]× R], [0, R]]`` with rows ``[v; w]``; ``R``, ``p`` are the frame's
    world rotation and position.
    """
    rotated_v = rotation @ j_local[:3]
    rotated_w = rotation @ j_local[3:]
    world_v = rotated_v + skew(translation) @ rotated_w
    errors = (
        np.abs(j_world[:3] - world_v),
        np.abs(j_world[3:] - rotated_w),
        np.abs(j_lwa[:3] - rotated_v),
        np.abs(j_lwa[3:] - rotated_w),
    )
    return float(max(float(e.max(initial=0.0)) for e in errors))


def velocity_error(jacobian: np.ndarray, velocity: np.ndarray, twist: np.ndarray) -> float:
    """Largest ``|J q̇ - twist|`` (twist rows ``[v; w]`` in the Jacobian's reference)."""
    return float(np.abs(jacobian @ velocity - twist).max(initial=0.0))


def time_variation_error(dj_analytic: np.ndarray, dj_reference: np.ndarray) -> float:
    """Largest element-wise difference of two ``dJ/dt`` matrices."""
    return float(np.abs(dj_analytic - dj_reference).max(initial=0.0))


class NullSpaceErrors(NamedTuple):
    """Projector identities for one Jacobian: ``rank`` of J, and the two residuals."""

    rank: int
    columns: int
    redundant: bool
    jn_error: float
    idempotence_error: float


def null_space_errors(jacobian: np.ndarray, projector: np.ndarray | None = None) -> NullSpaceErrors:
    """Check ``J N = 0`` and ``N N = N`` for ``N = I - J⁺ J`` (or a given ``projector``)."""
    columns = jacobian.shape[1]
    if jacobian.size == 0:
        return NullSpaceErrors(0, columns, columns > 0, 0.0, 0.0)
    u, singular, vt = np.linalg.svd(jacobian, full_matrices=False)
    rank = int(np.count_nonzero(singular > RANK_TOLERANCE * max(1.0, float(singular[0]))))
    if projector is None:
        # J⁺ = V_r S_r⁻¹ U_rᵀ, then N = I - J⁺ J as a product (not V_r V_rᵀ: that is the claim).
        pseudo_inverse = (vt[:rank].T / singular[:rank]) @ u[:, :rank].T
        projector = np.eye(columns) - pseudo_inverse @ jacobian
    return NullSpaceErrors(
        rank=rank,
        columns=columns,
        redundant=rank < columns,
        jn_error=float(np.abs(jacobian @ projector).max(initial=0.0)),
        idempotence_error=float(np.abs(projector @ projector - projector).max(initial=0.0)),
    )


class IdentityErrors(NamedTuple):
    """Residuals of (a)-(d) at one configuration, with the magnitudes they are relative to."""

    velocity: float
    velocity_scale: float
    reference_frames: float
    reference_frames_scale: float
    time_variation: float
    time_variation_scale: float
    null_space: NullSpaceErrors


class IdentityEvaluator:
    """Evaluate the identities for one frame, reusing the robot's ``Data``.

    Args:
        robot: the loaded robot.
        frame: the frame whose Jacobian is checked.
        reference: the expression frame of the Jacobian under test (checks a and c).
        columns: the supporting velocity indices (check d uses only these columns).
    """

    def __init__(
        self, robot: Robot, frame: FrameRef, reference: Reference, columns: np.ndarray
    ) -> None:
        self.robot = robot
        self.frame = frame
        self.model = robot.model
        self.data = robot.data
        self.nv = robot.nv
        self.frame_id = frame.frame_id
        self.reference = reference
        self.columns = columns
        self._pin_references = {ref: ref.to_pin() for ref in Reference}

    def _frame_jacobian(self, reference: Reference) -> np.ndarray:
        if self.nv == 0:
            return np.zeros((6, 0))
        jac = pin.getFrameJacobian(
            self.model, self.data, self.frame_id, self._pin_references[reference]
        )
        return np.asarray(jac).reshape(6, self.nv)

    def jacobian_at(self, q: np.ndarray) -> np.ndarray:
        """Analytic 6 x nv Jacobian in the evaluator's reference at ``q``."""
        if self.nv == 0:
            return np.zeros((6, 0))
        jac = pin.computeFrameJacobian(
            self.model, self.data, q, self.frame_id, self._pin_references[self.reference]
        )
        jacobian = np.asarray(jac).reshape(6, self.nv)
        require_finite(self.robot, jacobian, "Jacobian", frame=self.frame.name, q=q)
        return jacobian

    def evaluate(self, q: np.ndarray, velocity: np.ndarray, eps: float) -> IdentityErrors:
        """All four identities at ``q`` with joint velocity ``velocity`` (length nv).

        A model without degrees of freedom has 6 x 0 Jacobians: every identity holds trivially
        (all residuals 0) and Pinocchio, whose Jacobian routines crash at nv = 0, is not called.
        """
        if self.nv == 0:
            empty = np.zeros((6, 0))
            return IdentityErrors(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, null_space_errors(empty))
        model, data, fid = self.model, self.data, self.frame_id
        pin_reference = self._pin_references[self.reference]
        pin.computeJointJacobians(model, data, q)
        placement = pin.updateFramePlacement(model, data, fid)
        rotation, translation = placement.rotation.copy(), placement.translation.copy()
        jacobians = {ref: self._frame_jacobian(ref) for ref in Reference}
        require_finite(self.robot, list(jacobians.values()), "Jacobian", frame=self.frame.name, q=q)
        require_finite(self.robot, placement, "placement", frame=self.frame.name, q=q)
        frames_error = reference_frame_error(
            jacobians[Reference.LOCAL],
            jacobians[Reference.WORLD],
            jacobians[Reference.LOCAL_WORLD_ALIGNED],
            rotation,
            translation,
        )
        jacobian = jacobians[self.reference]
        pin.forwardKinematics(model, data, q, velocity)
        twist = pin.getFrameVelocity(model, data, fid, pin_reference).vector
        require_finite(self.robot, twist, "velocity", frame=self.frame.name, q=q)
        dj = self.robot.frame_jacobian_time_variation(q, velocity, self.frame, self.reference)
        dj_fd = (
            self.jacobian_at(pin.integrate(model, q, eps * velocity))
            - self.jacobian_at(pin.integrate(model, q, -eps * velocity))
        ) / (2.0 * eps)
        return IdentityErrors(
            velocity=velocity_error(jacobian, velocity, twist),
            velocity_scale=float(np.abs(twist).max(initial=0.0)),
            reference_frames=frames_error,
            reference_frames_scale=float(np.abs(jacobians[Reference.WORLD]).max(initial=0.0)),
            time_variation=time_variation_error(dj, dj_fd),
            time_variation_scale=float(np.abs(dj).max(initial=0.0)),
            null_space=null_space_errors(jacobian[:, self.columns]),
        )
