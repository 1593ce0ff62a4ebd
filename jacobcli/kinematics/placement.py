"""Describing an SE(3) placement: translation, rotation matrix, RPY and quaternion."""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np


class Placement(NamedTuple):
    """A frame placement in the world: metres and radians.

    ``rpy`` is roll-pitch-yaw (URDF convention, R = Rz(yaw) Ry(pitch) Rx(roll));
    ``quaternion`` is (x, y, z, w) with w >= 0.
    """

    translation: np.ndarray
    rotation: np.ndarray
    rpy: np.ndarray
    quaternion: np.ndarray


def describe_placement(se3: Any) -> Placement:
    """Translation, rotation, RPY and unit quaternion of a ``pin.SE3``."""
    import pinocchio as pin

    rotation = np.array(se3.rotation, dtype=float)
    quat = pin.Quaternion(rotation).coeffs()  # x, y, z, w
    quat = np.array(quat, dtype=float)
    if quat[3] < 0:
        quat = -quat
    return Placement(
        translation=np.array(se3.translation, dtype=float),
        rotation=rotation,
        rpy=np.array(pin.rpy.matrixToRpy(rotation), dtype=float),
        quaternion=quat,
    )
