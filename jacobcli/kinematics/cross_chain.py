"""yourdfpy's forward kinematics along one chain, for many configurations in a few numpy passes.

The second parser (:mod:`jacobcli.kinematics.cross_parser`) places a frame by composing, from
its anchor link down, the transform yourdfpy defines for each joint of the chain. Here:

* :class:`ChainValues`: the value yourdfpy gives each joint it moves, from a Pinocchio
  configuration (``q[idx_q]``; ``atan2(sin, cos)`` for a continuous joint; a mimic joint
  ``multiplier * target + offset``, a mimic of a mimic composed down its chain, a mimic of a
  joint yourdfpy does not actuate at ``0 + offset``, as ``URDF._forward_kinematics_joint``);
* :class:`ChainJoints`: each joint's parent -> child transform, element by element yourdfpy's
  formulas (its origin, then ``trimesh.transformations.rotation_matrix`` about the axis or
  ``translation_matrix`` along the axis as written);
* :class:`ChainComposer`: their product, composed once per configuration; a configuration that
  moves one joint of the last composed one (a finite-difference step) is ``prefix @ M_k @
  suffix``, all such configurations of a call in one stacked product.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple

import numpy as np

from jacobcli.kinematics.yourdfpy_parser import yourdfpy_urdf

SECOND_PARSER_MOVES = frozenset({"revolute", "continuous", "prismatic"})
"""URDF joint types yourdfpy moves; it treats ``floating`` and ``planar`` as fixed."""


class JointValueMap(NamedTuple):
    """How one yourdfpy actuated joint reads its value from a Pinocchio configuration."""

    name: str
    idx_q: int
    continuous: bool


class _Recipe(NamedTuple):
    """One moving joint's value: a source, then affine steps (``x * multiplier + offset``)."""

    source: JointValueMap | None  # None: a mimic of an unactuated joint (0)
    steps: tuple[tuple[float, float, bool], ...]  # innermost first: (multiplier, offset, nested)


class ChainValues:
    """The values yourdfpy gives the chain's moving joints, row by row of configurations."""

    def __init__(
        self,
        joints: Sequence[Any],
        maps: Mapping[str, JointValueMap],
        actuated: frozenset[str],
        by_name: Mapping[str, Any],
    ) -> None:
        self.recipes = [
            self._recipe(joint, maps, actuated, by_name)
            for joint in joints
            if joint.type in SECOND_PARSER_MOVES
        ]

    @staticmethod
    def _recipe(
        joint: Any,
        maps: Mapping[str, JointValueMap],
        actuated: frozenset[str],
        by_name: Mapping[str, Any],
    ) -> _Recipe:
        steps: list[tuple[float, float, bool]] = []  # outermost first
        while joint.mimic is not None:
            inner = by_name.get(joint.mimic.joint)
            nested = inner is not None and inner.mimic is not None  # a mimic of a mimic
            steps.append((float(joint.mimic.multiplier), float(joint.mimic.offset), nested))
            if not nested:
                target = joint.mimic.joint
                source = maps[target] if target in actuated else None
                return _Recipe(source, tuple(reversed(steps)))
            joint = inner
        return _Recipe(maps[joint.name], ())

    def rows(self, qs: Sequence[np.ndarray]) -> np.ndarray:
        """(n, moving joints): the values at each configuration of ``qs`` (rad or m)."""
        configurations = np.asarray(qs, dtype=float).reshape(len(qs), -1)
        out = np.empty((len(qs), len(self.recipes)))
        for column, recipe in enumerate(self.recipes):
            source = recipe.source
            if source is None:
                values = np.zeros(len(qs))
            elif source.continuous:
                values = np.array(
                    [math.atan2(q[source.idx_q + 1], q[source.idx_q]) for q in configurations]
                )
            else:
                values = configurations[:, source.idx_q].copy()
            for multiplier, offset, nested in recipe.steps:
                if nested:  # yourdfpy takes ``inner value or 0.0``
                    values = np.where(values == 0.0, 0.0, values)
                values = values * multiplier + offset
            out[:, column] = values
        return out


class ChainJoints:
    """yourdfpy's parent -> child transforms of a chain's joints, many values in one pass.

    Element by element the formulas of yourdfpy's ``URDF._forward_kinematics_joint``: ``origin
    @ trimesh.transformations.rotation_matrix(value, axis)`` written out as trimesh computes it
    (Rodrigues on the unit axis) for revolute and continuous joints, ``origin @
    translation_matrix(value * axis)`` with the axis as written for prismatic joints, the
    origin alone for fixed, floating and planar joints (yourdfpy moves none of them).
    """

    def __init__(self, joints: Sequence[Any]) -> None:
        tra = yourdfpy_urdf().tra
        count = len(joints)
        self.origins = np.empty((count, 4, 4))
        self.axes = np.zeros((count, 3))  # unit axes (revolute), axes as written (prismatic)
        self.prismatic = np.zeros(count, dtype=bool)
        self.moves = np.zeros(count, dtype=bool)
        for k, joint in enumerate(joints):
            self.origins[k] = np.eye(4) if joint.origin is None else joint.origin
            self.moves[k] = joint.type in SECOND_PARSER_MOVES
            if joint.type == "prismatic":
                self.prismatic[k] = True
                self.axes[k] = np.asarray(joint.axis, dtype=float)
            elif joint.type in SECOND_PARSER_MOVES:
                self.axes[k] = tra.unit_vector(np.asarray(joint.axis, dtype=float)[:3])
        self.moving = np.flatnonzero(self.moves)

    def transforms(self, ks: np.ndarray, values: np.ndarray) -> np.ndarray:
        """(m, 4, 4): joint ``ks[i]`` (a moving joint) at ``values[i]``."""
        count = ks.size
        motion = np.zeros((count, 4, 4))
        axes = self.axes[ks]
        prismatic = self.prismatic[ks]
        sines, cosines = np.sin(values), np.cos(values)
        outer = axes[:, :, None] * axes[:, None, :]
        rotation = outer * (1.0 - cosines)[:, None, None]
        for i in range(3):
            rotation[:, i, i] += cosines
        scaled = axes * sines[:, None]
        rotation[:, 0, 1] += -scaled[:, 2]
        rotation[:, 0, 2] += scaled[:, 1]
        rotation[:, 1, 0] += scaled[:, 2]
        rotation[:, 1, 2] += -scaled[:, 0]
        rotation[:, 2, 0] += -scaled[:, 1]
        rotation[:, 2, 1] += scaled[:, 0]
        motion[:, :3, :3] = rotation
        motion[prismatic, :3, :3] = np.eye(3)
        motion[prismatic, :3, 3] = values[prismatic, None] * axes[prismatic]
        motion[:, 3, 3] = 1.0
        return np.matmul(self.origins[ks], motion)

    def at(self, values: np.ndarray) -> np.ndarray:
        """(k, 4, 4): every joint's transform, the moving ones at ``values`` (one each)."""
        matrices = self.origins.copy()
        if self.moving.size:
            matrices[self.moving] = self.transforms(self.moving, np.asarray(values, dtype=float))
        return matrices


class ChainComposer:
    """The product of a chain's joint transforms, reusing the last composed configuration.

    A configuration whose values differ from the last composed one at one joint ``k`` only
    is ``prefix[k] @ M_k @ suffix[k + 1]`` (for all such configurations of a call at once);
    any other is composed again, iteratively, and becomes the new base.
    """

    def __init__(self, joints: Sequence[Any]) -> None:
        self.joints = ChainJoints(joints)
        self.values: np.ndarray | None = None
        self.prefix = np.empty((0, 4, 4))  # prefix[k]: joints[:k] composed
        self.suffix = np.empty((0, 4, 4))  # suffix[k]: joints[k:] composed

    def transforms(self, rows: np.ndarray) -> np.ndarray:
        """(n, 4, 4): the chain's transform at each row of moving-joint values."""
        out = np.empty((len(rows), 4, 4))
        pending_rows: list[int] = []
        pending_joints: list[int] = []  # positions among the moving joints
        start = 0
        while start < len(rows):
            if self.values is None:
                differing = np.full(len(rows) - start, 2)
                which = np.zeros(len(rows) - start, dtype=int)
            else:
                different = rows[start:] != self.values
                differing = np.count_nonzero(different, axis=1)
                which = np.argmax(different, axis=1) if different.shape[1] else differing
            recompose = np.flatnonzero(differing > 1)
            stop = start + int(recompose[0]) if recompose.size else len(rows)
            for offset in range(stop - start):
                if differing[offset] == 0:
                    out[start + offset] = self.prefix[-1]
                else:
                    pending_rows.append(start + offset)
                    pending_joints.append(int(which[offset]))
            if stop == len(rows):
                break
            self._flush(out, rows, pending_rows, pending_joints)
            self._compose(rows[stop])
            out[stop] = self.prefix[-1]
            start = stop + 1
        self._flush(out, rows, pending_rows, pending_joints)
        return out

    def _flush(
        self, out: np.ndarray, rows: np.ndarray, pending: list[int], positions: list[int]
    ) -> None:
        """Fill the rows that moved one joint from the current base (then forget them)."""
        if not pending:
            return
        at = np.array(pending, dtype=int)
        position = np.array(positions, dtype=int)
        ks = self.joints.moving[position]
        moved = self.joints.transforms(ks, rows[at, position])
        out[at] = np.matmul(np.matmul(self.prefix[ks], moved), self.suffix[ks + 1])
        pending.clear()
        positions.clear()

    def _compose(self, values: np.ndarray) -> None:
        matrices = self.joints.at(values)
        count = len(matrices)
        prefix = np.empty((count + 1, 4, 4))
        suffix = np.empty((count + 1, 4, 4))
        prefix[0] = suffix[count] = np.eye(4)
        for k, matrix in enumerate(matrices):
            prefix[k + 1] = prefix[k] @ matrix
        for k in range(count - 1, -1, -1):
            suffix[k] = matrices[k] @ suffix[k + 1]
        self.values, self.prefix, self.suffix = np.array(values, dtype=float), prefix, suffix
