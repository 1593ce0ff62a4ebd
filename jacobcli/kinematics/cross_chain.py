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
        return self.at_many(np.asarray(values, dtype=float)[None])[0]

    def at_many(self, rows: np.ndarray) -> np.ndarray:
        """(n, k, 4, 4): :meth:`at` for each row of moving-joint values."""
        matrices = np.repeat(self.origins[None], len(rows), axis=0)
        if self.moving.size and len(rows):
            ks = np.tile(self.moving, len(rows))
            moved = self.transforms(ks, np.asarray(rows, dtype=float).reshape(-1))
            matrices[:, self.moving] = moved.reshape(len(rows), self.moving.size, 4, 4)
        return matrices


class ChainComposer:
    """The product of a chain's joint transforms, for many rows of joint values at once.

    A row that differs from the last composed row (its *base*) at one joint ``k`` only is
    ``prefix[k] @ M_k @ suffix[k + 1]``; any other row is composed in full (the products of
    every such row of a call are formed together, joint by joint) and becomes the base of the
    rows after it. The last base is kept for the next call.
    """

    def __init__(self, joints: Sequence[Any]) -> None:
        self.joints = ChainJoints(joints)
        self.values: np.ndarray | None = None  # the last base
        self.prefix = np.empty((0, 4, 4))  # prefix[k]: its joints[:k] composed
        self.suffix = np.empty((0, 4, 4))  # suffix[k]: its joints[k:] composed

    def transforms(self, rows: np.ndarray) -> np.ndarray:
        """(n, 4, 4): the chain's transform at each row of moving-joint values."""
        rows = np.asarray(rows, dtype=float)
        base_of, moved = self._classify(rows)
        bases = np.flatnonzero(base_of == np.arange(len(rows)))
        prefixes, suffixes = self._products(rows[bases])
        if self.values is not None:  # rows before the first new base refer to the last one
            prefixes = np.concatenate([self.prefix[None], prefixes])
            suffixes = np.concatenate([self.suffix[None], suffixes])
        slot = np.searchsorted(bases, base_of, side="right") - (self.values is None)
        slot[base_of < 0] = 0
        out = prefixes[slot, -1].copy()
        single = np.flatnonzero(moved >= 0)
        if single.size:
            position = moved[single]
            ks = self.joints.moving[position]
            matrices = self.joints.transforms(ks, rows[single, position])
            left = prefixes[slot[single], ks]
            right = suffixes[slot[single], ks + 1]
            out[single] = np.matmul(np.matmul(left, matrices), right)
        if bases.size:
            self.values = rows[bases[-1]].copy()
            self.prefix, self.suffix = prefixes[-1], suffixes[-1]
        return out

    def _classify(self, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Each row's base (a row index; -1: the last call's base) and the position of the one
        moving joint it changes (-1: none, or the row is a base itself)."""
        count = len(rows)
        base_of = np.full(count, -1)
        moved = np.full(count, -1)
        base = self.values
        start = 0
        while start < count:
            if base is None:
                differing = np.full(count - start, 2)
                which = np.zeros(count - start, dtype=int)
            else:
                different = rows[start:] != base
                differing = np.count_nonzero(different, axis=1)
                which = np.argmax(different, axis=1) if different.shape[1] else differing
            recompose = np.flatnonzero(differing > 1)
            stop = start + int(recompose[0]) if recompose.size else count
            base_index = base_of[start - 1] if start > 0 else -1
            base_of[start:stop] = base_index
            ones = np.flatnonzero(differing[: stop - start] == 1)
            moved[start + ones] = which[ones]
            if stop == count:
                break
            base_of[stop] = stop
            base = rows[stop]
            start = stop + 1
        return base_of, moved

    def _products(self, bases: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(b, k + 1, 4, 4) prefixes and suffixes of the chain at each base row."""
        count = len(self.joints.origins)
        matrices = self.joints.at_many(bases)  # (b, k, 4, 4)
        prefix = np.empty((len(bases), count + 1, 4, 4))
        suffix = np.empty((len(bases), count + 1, 4, 4))
        prefix[:, 0] = suffix[:, count] = np.eye(4)
        for k in range(count):
            prefix[:, k + 1] = np.matmul(prefix[:, k], matrices[:, k])
        for k in range(count - 1, -1, -1):
            suffix[:, k] = np.matmul(matrices[:, k], suffix[:, k + 1])
        return prefix, suffix
