"""Manifold central differences of a frame's placement: the finite-difference frame Jacobian.

Column ``c`` of the reference Jacobian comes from the two configurations
``q± = pin.integrate(q, ±eps e_c)`` (never ``q ± eps``). With the frame at ``(p0, R0)`` and at
``(p±, R±)``:

- ``v = R0ᵀ (p+ - p-) / (2 eps)`` is the frame origin's velocity in the frame's axes;
- ``w = (log3(R0ᵀ R+) - log3(R0ᵀ R-)) / (2 eps)`` is the angular velocity in the frame's axes.

Expressed in each reference frame (rows ``[v; w]``):

- LOCAL: ``[v; w]``;
- LOCAL_WORLD_ALIGNED: ``[R0 v; R0 w]`` (the origin's velocity in world axes);
- WORLD: ``[R0 v + p0 × (R0 w); R0 w]``: the spatial twist at the world origin, whose linear part
  is the velocity of the body point passing through the world origin,
  ``v_O = v_p + ω × (0 - p0) = v_p + p0 × ω``.

Only the frame's supporting columns are perturbed; the rest of the Jacobian is zero. The kernel
reuses one ``Data`` and recomputes only ``forwardKinematics`` and the one frame; when few joints
move the frame, over the model reduced to them (:func:`supporting_chain`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np
import pinocchio as pin

from jacobcli.kinematics.finite import require_finite
from jacobcli.kinematics.reference import Reference
from jacobcli.numerics.finite_difference import DEFAULT_EPS

if TYPE_CHECKING:
    from jacobcli.kinematics.robot import FrameRef, Robot

WORLD_COMPARISON = (
    "WORLD linear rows are compared after shifting the finite-difference origin velocity to "
    "the world origin: v_world = v_p + p × ω (p: frame origin in world, ω: world-axes angular "
    "velocity)"
)


def express_twists(
    v_local: np.ndarray,
    w_local: np.ndarray,
    p0: np.ndarray,
    r0: np.ndarray,
    reference: Reference,
) -> np.ndarray:
    """Stack finite-difference columns into a 6 x k Jacobian block in ``reference``.

    Args:
        v_local: 3 x k frame-origin velocities in the frame's own axes (m per unit step).
        w_local: 3 x k angular velocities in the frame's own axes (rad per unit step).
        p0: frame origin in the world at the base configuration (m).
        r0: frame rotation (world from frame) at the base configuration.
        reference: the frame the block is expressed in.
    """
    out = np.empty((6, v_local.shape[1]))
    if reference is Reference.LOCAL:
        out[:3] = v_local
        out[3:] = w_local
        return out
    np.matmul(r0, v_local, out=out[:3])
    np.matmul(r0, w_local, out=out[3:])
    if reference is Reference.WORLD:
        out[:3] += np.cross(p0, out[3:], axisb=0, axisc=0)
    return out


class SupportingChain(NamedTuple):
    """The model reduced to the joints that move one frame, for cheaper forward kinematics.

    ``q_index`` picks the reduced configuration out of the full one; ``columns`` are the
    reduced velocity indices of the full model's perturbed columns, in the same order.
    """

    model: Any
    frame_id: int
    q_index: np.ndarray
    columns: np.ndarray


def supporting_chain(
    model: Any, frame_id: int, columns: np.ndarray, data: Any = None
) -> SupportingChain | None:
    """The reduced model when it pays and is exact, else None (use the full model).

    Pays: the perturbed columns are at most half of ``nv`` (every perturbation then runs
    forward kinematics over the chain only: Tiago dual's arm, 8 of 101 joints). Exact: no
    mimic joint (Pinocchio's reduction does not keep their coupling) and the reduced frame
    placement equals the full one, to the bit, at two configurations (computed in ``data``,
    the full model's, when given: a new ``Data`` of Tiago dual costs 30 ms and 67 MiB).
    """
    if columns.size == 0 or 2 * columns.size > model.nv:
        return None
    if any("Mimic" in joint.shortname() for joint in model.joints):
        return None
    frame = model.frames[frame_id]
    kept = set(model.supports[frame.parentJoint]) - {0}
    locked = [j for j in range(1, model.njoints) if j not in kept]
    try:
        reduced = pin.buildReducedModel(model, locked, pin.neutral(model))
        reduced_frame = reduced.getFrameId(frame.name, frame.type)
    except (RuntimeError, ValueError, IndexError):
        return None
    q_index: list[int] = []
    v_of: dict[int, int] = {}
    for j in range(1, reduced.njoints):
        original = model.joints[model.getJointId(reduced.names[j])]
        q_index.extend(range(original.idx_q, original.idx_q + original.nq))
        for offset in range(original.nv):
            v_of[original.idx_v + offset] = reduced.joints[j].idx_v + offset
    if any(int(c) not in v_of for c in columns):
        return None
    chain = SupportingChain(
        reduced,
        reduced_frame,
        np.array(q_index, dtype=int),
        np.array([v_of[int(c)] for c in columns]),
    )
    return chain if _same_placements(model, frame_id, chain, data) else None


def _same_placements(model: Any, frame_id: int, chain: SupportingChain, data: Any) -> bool:
    full_data = model.createData() if data is None else data
    reduced_data = chain.model.createData()
    neutral = pin.neutral(model)
    for q in (neutral, pin.integrate(model, neutral, np.full(model.nv, 0.3))):
        pin.forwardKinematics(model, full_data, q)
        pin.forwardKinematics(chain.model, reduced_data, q[chain.q_index])
        full = pin.updateFramePlacement(model, full_data, frame_id)
        reduced = pin.updateFramePlacement(chain.model, reduced_data, chain.frame_id)
        if not np.allclose(full.homogeneous, reduced.homogeneous, rtol=0.0, atol=1e-12):
            return False
    return True


class FrameFiniteDifference:
    """Finite-difference Jacobian of one frame of one robot, with preallocated work space.

    Args:
        robot: the loaded robot (its ``model`` and reusable ``data``).
        frame: the frame whose placement is differentiated.
        columns: velocity indices to perturb (default: the frame's supporting joints).
    """

    def __init__(self, robot: Robot, frame: FrameRef, columns: Sequence[int] | None = None):
        chosen = robot.supporting_velocity_indices(frame) if columns is None else columns
        self.columns = np.asarray(chosen, dtype=int).reshape(-1)
        self.nv = robot.nv
        self.robot, self.frame_name = robot, frame.name
        chain = supporting_chain(robot.model, frame.frame_id, self.columns, robot.data)
        if chain is None:
            self.model, self.data, self.frame_id = robot.model, robot.data, frame.frame_id
            self._q_index: np.ndarray | None = None
            self._steps = self.columns
        else:
            self.model, self._q_index, self._steps = chain.model, chain.q_index, chain.columns
            self.data, self.frame_id = chain.model.createData(), chain.frame_id
        self._step = np.zeros(self.model.nv)
        # One row per column: each perturbation writes a contiguous 3-vector.
        self._dv = np.empty((self.columns.size, 3))
        self._dw = np.empty((self.columns.size, 3))

    def placement(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The frame's world position (m) and rotation at ``q`` (copies)."""
        reduced = q if self._q_index is None else q[self._q_index]
        pin.forwardKinematics(self.model, self.data, reduced)
        placement = pin.updateFramePlacement(self.model, self.data, self.frame_id)
        require_finite(self.robot, placement, "placement", frame=self.frame_name, q=q)
        return placement.translation.copy(), placement.rotation.copy()

    def block(self, q: np.ndarray, reference: Reference, eps: float = DEFAULT_EPS) -> np.ndarray:
        """6 x k finite-difference Jacobian of the perturbed columns only, in ``reference``."""
        model, data, fid, step = self.model, self.data, self.frame_id, self._step
        dv, dw = self._dv, self._dw
        full_q, q = q, q if self._q_index is None else q[self._q_index]
        pin.forwardKinematics(model, data, q)
        base = pin.updateFramePlacement(model, data, fid).copy()
        for i, column in enumerate(self._steps):
            # base.actInv(M) = (R0ᵀ R, R0ᵀ (p - p0)): relative rotation and local displacement.
            step[column] = eps
            pin.forwardKinematics(model, data, pin.integrate(model, q, step))
            relative = base.actInv(pin.updateFramePlacement(model, data, fid))
            dv[i] = relative.translation
            dw[i] = pin.log3(relative.rotation)
            step[column] = -eps
            pin.forwardKinematics(model, data, pin.integrate(model, q, step))
            relative = base.actInv(pin.updateFramePlacement(model, data, fid))
            dv[i] -= relative.translation
            dw[i] -= pin.log3(relative.rotation)
            step[column] = 0.0
        scale = 0.5 / eps
        block = express_twists(
            dv.T * scale, dw.T * scale, base.translation, base.rotation, reference
        )
        require_finite(
            self.robot, block, "finite-difference Jacobian", frame=self.frame_name, q=full_q
        )
        return block

    def jacobian(self, q: np.ndarray, reference: Reference, eps: float = DEFAULT_EPS) -> np.ndarray:
        """Full 6 x nv finite-difference Jacobian (zero outside the perturbed columns)."""
        full = np.zeros((6, self.nv))
        full[:, self.columns] = self.block(q, reference, eps)
        return full


def fd_block_from_placed(
    positions: np.ndarray, rotations: np.ndarray, reference: Reference, eps: float = DEFAULT_EPS
) -> np.ndarray:
    """Central differences from any forward kinematics (e.g. a second parser's placements).

    ``positions`` (1 + 2k, 3) and ``rotations`` (1 + 2k, 3, 3): the frame's world placement at
    ``q``, then at ``pin.integrate(q, +eps e_c)`` and ``pin.integrate(q, -eps e_c)`` for each of
    the k perturbed columns ``c``; the 6 x k block is expressed in ``reference``.
    """
    count = (len(positions) - 1) // 2
    p0, r0 = positions[0], rotations[0]
    dv = np.empty((3, count))
    dw = np.empty((3, count))
    for i in range(count):
        plus, minus = 2 * i + 1, 2 * i + 2
        dv[:, i] = r0.T @ (positions[plus] - positions[minus])
        dw[:, i] = pin.log3(r0.T @ rotations[plus]) - pin.log3(r0.T @ rotations[minus])
    return express_twists(dv * (0.5 / eps), dw * (0.5 / eps), p0, r0, reference)


def fd_jacobian(
    robot: Robot,
    frame: FrameRef,
    reference: Reference,
    q: np.ndarray,
    eps: float = DEFAULT_EPS,
    columns: Sequence[int] | None = None,
) -> np.ndarray:
    """Finite-difference 6 x nv Jacobian of ``frame`` at ``q`` in ``reference``.

    Only ``columns`` (default: the frame's supporting velocity indices) are perturbed; the
    other columns are zero. For many configurations build one :class:`FrameFiniteDifference`.
    """
    return FrameFiniteDifference(robot, frame, columns).jacobian(q, reference, eps)
