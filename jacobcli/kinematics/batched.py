"""One frame's Jacobian at many configurations at once, vectorized over the configurations.

Pinocchio computes one configuration per call, and from Python each call pays the binding's
overhead again. :class:`BatchedFrameJacobian` walks the frame's supporting chain once for a whole
block of configurations with numpy, using Pinocchio's own joint formulas, so the results equal
``computeFrameJacobian``'s to rounding (quaternions and (cos, sin) pairs are taken as given, not
normalised, as Pinocchio does):

- every quantity keeps the configurations along its last, contiguous axis (rotations by
  columns: ``[column, row, n]``), so each numpy operation is one long loop;
- each joint's world placement is ``oMi = oMi(parent) * jointPlacement * M_j(q)``: a constant
  placement is one small matrix product for all configurations (skipped when it is the
  identity), an axis-aligned rotation mixes two columns, an unaligned one uses Rodrigues
  (``R(q) = c I + s K + (1 - c) a a^T``);
- each velocity column is a linear direction ``d`` (prismatic joints, translations) or an axis
  ``w`` through the joint origin ``p``: in LOCAL_WORLD_ALIGNED the angular column is
  ``[w x (p_frame - p); w]``, in WORLD ``[p x w; w]``; LOCAL rotates the LWA one by
  ``R_frame^T``.

Supported joints: revolute, continuous and prismatic (aligned or not), free-flyer, spherical
and planar. A chain with any other joint (mimic, composite, ...) has ``supported = False``:
callers then make one Pinocchio call per configuration.
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from jacobcli.kinematics.reference import Reference

BLOCK = 2048
"""Configurations per vectorized block (bounds the temporaries to a few MB)."""

_ALIGNED = {"JointModelR": "revolute", "JointModelRUB": "continuous", "JointModelP": "prismatic"}
_UNALIGNED = {
    "JointModelRevoluteUnaligned": "revolute",
    "JointModelRevoluteUnboundedUnaligned": "continuous",
    "JointModelPrismaticUnaligned": "prismatic",
}
_FREE = {
    "JointModelFreeFlyer": "free-flyer",
    "JointModelSpherical": "spherical",
    "JointModelPlanar": "planar",
}
_ROTATING = ("revolute", "continuous")

Columns = np.ndarray
"""A stack of rotations by columns, ``[column j, row i, configuration]``."""


class _ChainJoint(NamedTuple):
    """One supporting joint: kind, indices, axis and its constant placement in the parent."""

    kind: str
    idx_q: int
    idx_v: int
    axis_index: int | None
    """0, 1 or 2 for a joint along x, y or z; None for an unaligned or multi-DoF joint."""
    axis: np.ndarray
    """The unit axis (zeros for a multi-DoF joint)."""
    rotation: np.ndarray | None
    """The placement rotation (None: the identity)."""
    translation: np.ndarray | None
    """The placement translation as a 3 x 1 column (None: zero)."""
    rodrigues: np.ndarray | None
    """3 x 7 ``[K | a a^T | a]`` of an unaligned revolute or prismatic joint."""
    placement: np.ndarray
    """3 x 4 ``[R | t]`` of the placement."""


def _chain_joint(joint: Any, placement: Any) -> _ChainJoint | None:
    """The vectorizable description of a Pinocchio joint, or None when it has no formula here."""
    name = str(joint.shortname())
    axis_index = None
    axis = np.zeros(3)
    if name in _FREE:
        kind = _FREE[name]
    elif name in _UNALIGNED:
        kind = _UNALIGNED[name]
        axis = np.asarray(joint.extract().axis, dtype=float).reshape(3)
    elif name[:-1] in _ALIGNED and name[-1:] in ("X", "Y", "Z"):
        kind = _ALIGNED[name[:-1]]
        axis_index = "XYZ".index(name[-1])
        axis[axis_index] = 1.0
    else:
        return None
    rotation = np.asarray(placement.rotation, dtype=float)
    translation = np.asarray(placement.translation, dtype=float).reshape(3, 1)
    rodrigues = None
    if axis_index is None and kind not in _FREE.values():
        cross = np.array(
            [[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]]
        )
        rodrigues = np.hstack([cross, np.outer(axis, axis), axis.reshape(3, 1)])
    return _ChainJoint(
        kind=kind,
        idx_q=int(joint.idx_q),
        idx_v=int(joint.idx_v),
        axis_index=axis_index,
        axis=axis,
        rotation=None if np.array_equal(rotation, np.eye(3)) else rotation,
        translation=None if not translation.any() else translation,
        rodrigues=rodrigues,
        placement=np.hstack([rotation, translation]),
    )


def _times(columns: Columns, matrix: np.ndarray) -> np.ndarray:
    """``R @ matrix`` for every configuration, by columns: ``[k, row, n]`` for a 3 x k matrix."""
    n = columns.shape[2]
    return (matrix.T @ columns.reshape(3, 3 * n)).reshape(matrix.shape[1], 3, n)


def _quaternion_matrices(quat: np.ndarray) -> np.ndarray:
    """Rotations ``[row, column, n]`` from quaternions ``[4, n]`` (x, y, z, w), by Eigen's
    formula, which Pinocchio uses (no normalisation)."""
    x, y, z, w = quat
    tx, ty, tz = 2.0 * x, 2.0 * y, 2.0 * z
    twx, twy, twz = tx * w, ty * w, tz * w
    txx, txy, txz = tx * x, ty * x, tz * x
    tyy, tyz, tzz = ty * y, tz * y, tz * z
    return np.array(
        [
            [1.0 - (tyy + tzz), txy - twz, txz + twy],
            [txy + twz, 1.0 - (txx + tzz), tyz - twx],
            [txz - twy, tyz + twx, 1.0 - (txx + tyy)],
        ]
    )


def _planar_motion(qs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rotations ``[row, column, n]`` and translations ``[3, n]`` from planar (x, y, c, s)."""
    x, y, c, s = qs
    zero, one = np.zeros_like(c), np.ones_like(c)
    rotation = np.array([[c, -s, zero], [s, c, zero], [zero, zero, one]])
    return rotation, np.array([x, y, zero])


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross products along the first axis (vectors stored ``[3, ...]``)."""
    return np.array(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    )


class _Columns(NamedTuple):
    """The velocity columns found along the chain, as lists of (index, [3, n] arrays)."""

    linear: list[tuple[int, np.ndarray]]
    angular: list[tuple[int, np.ndarray, np.ndarray]]


class BatchedFrameJacobian:
    """The Jacobian of one frame of a Pinocchio model at a stack of configurations.

    Args:
        model: the ``pinocchio.Model``.
        frame_id: the frame's index in ``model.frames``.
    """

    def __init__(self, model: Any, frame_id: int) -> None:
        self.nq, self.nv = int(model.nq), int(model.nv)
        frame = model.frames[frame_id]
        chain: list[_ChainJoint] = []
        supported = True
        for joint_id in model.supports[int(frame.parentJoint)]:
            if int(joint_id) == 0:
                continue
            found = _chain_joint(model.joints[int(joint_id)], model.jointPlacements[int(joint_id)])
            if found is None:
                supported = False
                break
            chain.append(found)
        self.supported = supported
        """False when a supporting joint is of a kind this module has no formula for."""
        self._chain = tuple(chain)
        widths = {"free-flyer": 6, "spherical": 3, "planar": 3}
        columns = sorted(c for j in chain for c in range(j.idx_v, j.idx_v + widths.get(j.kind, 1)))
        self._position = {column: k for k, column in enumerate(columns)}
        """Where each velocity column of the chain sits in the compact block."""
        contiguous = bool(columns) and columns == list(range(columns[0], columns[-1] + 1))
        self._columns: slice | list[int] = (
            slice(columns[0], columns[-1] + 1) if contiguous else columns
        )
        self._angles = np.array(
            [j.idx_q for j in chain if j.kind == "revolute"], dtype=int
        )  # joint angles, their cosines and sines computed in one call each
        self._frame = np.hstack(
            [
                np.asarray(frame.placement.rotation, dtype=float),
                np.asarray(frame.placement.translation, dtype=float).reshape(3, 1),
            ]
        )

    def __call__(self, configurations: np.ndarray, reference: Reference) -> np.ndarray:
        """Jacobians (n, 6, nv), rows [v; w] in ``reference``, of an (n, nq) array.

        Raises:
            ValueError: the chain is not supported (see ``supported``) or ``configurations``
                is not (n, nq).
        """
        if not self.supported:
            raise ValueError("a joint of this frame's chain has no vectorized formula")
        qs = np.asarray(configurations, dtype=float)
        if qs.ndim != 2 or qs.shape[1] != self.nq:
            raise ValueError(f"configurations must be (n, {self.nq}), got {qs.shape}")
        out = np.zeros((qs.shape[0], 6, self.nv))  # columns of joints that do not move the frame
        if not self._position:
            return out
        for start in range(0, qs.shape[0], BLOCK):
            block = np.ascontiguousarray(qs[start : start + BLOCK].T)
            out[start : start + BLOCK, :, self._columns] = self._block(block, reference).transpose(
                2, 0, 1
            )
        return out

    def _block(self, qs: np.ndarray, reference: Reference) -> np.ndarray:
        """The chain's Jacobian columns ``[6, k, n]`` at configurations ``qs[nq, n]``."""
        n = qs.shape[1]
        rotation: Columns = np.eye(3)[:, :, None]  # broadcast until the first rotating joint
        position = np.zeros((3, 1))
        found = _Columns([], [])
        angles = qs[self._angles]
        cosines, sines = np.cos(angles), np.sin(angles)
        revolute = 0
        for joint in self._chain:
            if joint.rotation is None:
                before = rotation
                if joint.translation is not None:
                    position = position + _times(rotation, joint.translation)[0]
            else:  # one product for the placement's rotation and translation
                terms = _times(rotation, joint.placement)
                before, position = terms[0:3], position + terms[3]
            if joint.kind in _ROTATING:
                if joint.kind == "revolute":
                    c, s = cosines[revolute], sines[revolute]
                    revolute += 1
                else:
                    c, s = qs[joint.idx_q], qs[joint.idx_q + 1]
                rotation, axis = self._rotated(joint, before, c, s)
                found.angular.append((joint.idx_v, axis, position))
            elif joint.kind == "prismatic":
                rotation = before
                direction = (
                    before[joint.axis_index]
                    if joint.axis_index is not None
                    else _times(before, joint.axis.reshape(3, 1))[0]
                )
                position = position + direction * qs[joint.idx_q]
                found.linear.append((joint.idx_v, direction))
            else:
                rotation, position = self._free_joint(joint, qs, before, position, found)
        return self._jacobian(n, reference, rotation, position, found)

    @staticmethod
    def _rotated(
        joint: _ChainJoint, before: Columns, c: np.ndarray, s: np.ndarray
    ) -> tuple[Columns, np.ndarray]:
        """``before @ R(q)`` for a rotation of cosine ``c``, sine ``s``; and the world axis."""
        if joint.axis_index is not None:  # R(q) turns e_u toward e_v in the plane normal to a
            a = joint.axis_index
            u, v = (a + 1) % 3, (a + 2) % 3
            rotation = np.empty((3, 3, c.shape[0]))
            rotation[a] = before[a]
            np.multiply(before[u], c, out=rotation[u])
            rotation[u] += s * before[v]
            np.multiply(before[v], c, out=rotation[v])
            rotation[v] -= s * before[u]
            return rotation, rotation[a]
        assert joint.rodrigues is not None
        terms = _times(before, joint.rodrigues)
        return c * before + s * terms[0:3] + (1.0 - c) * terms[3:6], terms[6]

    @staticmethod
    def _free_joint(
        joint: _ChainJoint, qs: np.ndarray, before: Columns, position: np.ndarray, found: _Columns
    ) -> tuple[Columns, np.ndarray]:
        """Free-flyer, spherical and planar joints: motion ``(R(q), t(q))`` and their columns."""
        i, v = joint.idx_q, joint.idx_v
        if joint.kind == "free-flyer":
            local, translation = _quaternion_matrices(qs[i + 3 : i + 7]), qs[i : i + 3]
        elif joint.kind == "spherical":
            local, translation = _quaternion_matrices(qs[i : i + 4]), None
        else:
            local, translation = _planar_motion(qs[i : i + 4])
        # column k of before @ R(q) = sum over j of (column j of before) * R(q)[j, k]
        rotation = (before[:, None, :, :] * local[:, :, None, :]).sum(axis=0)
        if translation is not None:
            position = position + (before * translation[:, None, :]).sum(axis=0)
        if joint.kind == "free-flyer":
            found.linear.extend((v + k, rotation[k]) for k in range(3))
            found.angular.extend((v + 3 + k, rotation[k], position) for k in range(3))
        elif joint.kind == "spherical":
            found.angular.extend((v + k, rotation[k], position) for k in range(3))
        else:
            found.linear.extend((v + k, rotation[k]) for k in range(2))
            found.angular.append((v + 2, rotation[2], position))
        return rotation, position

    def _jacobian(
        self, n: int, reference: Reference, rotation: Columns, position: np.ndarray, found: _Columns
    ) -> np.ndarray:
        """The chain's ``[6, k, n]`` columns from its joints and the frame placement."""
        jacobian = np.zeros((6, len(self._position), n))
        where = self._position
        frame = _times(rotation, self._frame)
        frame_columns, frame_position = frame[0:3], position + frame[3]
        for column, direction in found.linear:
            jacobian[0:3, where[column]] = direction
        if found.angular:
            columns = [where[column] for column, _, _ in found.angular]
            shape = (3, n)  # a column before the first moving joint is the same for every q
            axes = np.stack([np.broadcast_to(a, shape) for _, a, _ in found.angular], axis=1)
            points = np.stack([np.broadcast_to(p, shape) for _, _, p in found.angular], axis=1)
            if reference is Reference.WORLD:
                velocity = _cross(points, axes)
            else:
                velocity = _cross(axes, frame_position[:, None, :] - points)
            jacobian[0:3, columns] = velocity
            jacobian[3:6, columns] = axes
        if reference is Reference.LOCAL:  # R^T [v; w]: row r is column r of R dotted with v
            for half in (slice(0, 3), slice(3, 6)):
                part = jacobian[half].copy()
                jacobian[half] = (frame_columns[:, :, None, :] * part[None, :, :, :]).sum(axis=1)
        return jacobian
