"""A second, independent kinematics implementation for tests: lxml and numpy only.

No Pinocchio and no yourdfpy: the URDF is read with lxml, each joint placement is
``origin(xyz, rpy) * motion(q)`` (rpy as ``Rz(yaw) Ry(pitch) Rx(roll)``, revolute motion by
Rodrigues' formula about the normalised axis), composed from the root down to the frame. The
geometric Jacobian of a frame in LOCAL_WORLD_ALIGNED has, per joint above it, the column
``[a × (p_frame - p_joint); a]`` (revolute, continuous) or ``[a; 0]`` (prismatic), ``a`` the
joint axis in world coordinates; a mimic joint adds ``multiplier ×`` its column to the
column of the joint that drives it (a mimic of a mimic is composed down the chain:
``q_c = m_c (m_b q_a + o_b) + o_c``). LOCAL and WORLD follow from the definitions:
``blockdiag(R, R)^T J_lwa`` and ``[v - w × p; w]``.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from lxml import etree

MOVING = ("revolute", "continuous", "prismatic")


def _numbers(text: str | None, default: tuple[float, ...]) -> np.ndarray:
    return np.array([float(v) for v in text.split()]) if text else np.array(default)


def rpy_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """URDF's fixed-axis roll-pitch-yaw: ``Rz(yaw) @ Ry(pitch) @ Rx(roll)``."""
    cr, sr, cp, sp, cy, sy = (f(a) for a in (roll, pitch, yaw) for f in (np.cos, np.sin))
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    """Rotation by ``angle`` about the unit vector ``axis`` (Rodrigues)."""
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * (k @ k)


@dataclass
class Joint:
    """One URDF joint as the second implementation needs it."""

    name: str
    type: str
    parent: str
    child: str
    xyz: np.ndarray
    rpy: np.ndarray
    axis: np.ndarray
    mimic: tuple[str, float, float] | None  # (target, multiplier, offset)


class IndependentKinematics:
    """Forward kinematics and frame Jacobians of one URDF, from its text alone."""

    def __init__(self, path: Path | str) -> None:
        """Read ``path`` (a URDF file), or URDF text when given a ``str`` starting with ``<``."""
        if isinstance(path, str) and path.lstrip().startswith("<"):
            root = etree.fromstring(path.encode("utf-8"))
        else:
            root = etree.parse(str(path)).getroot()
        self.joints: dict[str, Joint] = {}
        self.parent_joint: dict[str, Joint] = {}  # child link -> the joint above it
        for element in root.findall("joint"):
            origin, axis, mimic = (element.find(t) for t in ("origin", "axis", "mimic"))
            raw_axis = _numbers(axis.get("xyz") if axis is not None else None, (1.0, 0.0, 0.0))
            joint = Joint(
                name=element.get("name"),
                type=element.get("type"),
                parent=element.find("parent").get("link"),
                child=element.find("child").get("link"),
                xyz=_numbers(origin.get("xyz") if origin is not None else None, (0.0,) * 3),
                rpy=_numbers(origin.get("rpy") if origin is not None else None, (0.0,) * 3),
                axis=raw_axis / (np.linalg.norm(raw_axis) or 1.0),  # fixed joints: any
                mimic=None
                if mimic is None
                else (
                    mimic.get("joint"),
                    float(mimic.get("multiplier", "1")),
                    float(mimic.get("offset", "0")),
                ),
            )
            self.joints[joint.name] = joint
            self.parent_joint[joint.child] = joint

    def actuated(self) -> list[str]:
        """Joints that take a value of their own (moving, not mimic)."""
        return [n for n, j in self.joints.items() if j.type in MOVING and j.mimic is None]

    def driver(self, joint: Joint) -> tuple[str, float, float]:
        """(independent joint, multiplier, offset) with ``q_joint = m q_driver + o``."""
        if joint.mimic is None:
            return joint.name, 1.0, 0.0
        target, multiplier, offset = joint.mimic
        inner = self.joints.get(target)
        name, inner_m, inner_o = (target, 1.0, 0.0) if inner is None else self.driver(inner)
        return name, multiplier * inner_m, multiplier * inner_o + offset

    def _value(self, joint: Joint, q: dict[str, float]) -> float:
        name, multiplier, offset = self.driver(joint)
        return multiplier * q.get(name, 0.0) + offset

    def chain(self, link: str) -> list[Joint]:
        """The joints from the root down to ``link``."""
        joints = []
        while link in self.parent_joint:
            joint = self.parent_joint[link]
            joints.append(joint)
            link = joint.parent
        return joints[::-1]

    def placement_and_jacobian(
        self, link: str, q: dict[str, float], columns: list[str]
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """World rotation, position and LOCAL_WORLD_ALIGNED Jacobian (columns by name)."""
        rotation, position = np.eye(3), np.zeros(3)
        axes: list[tuple[Joint, np.ndarray, np.ndarray]] = []  # joint, world axis, joint origin
        for joint in self.chain(link):
            position = position + rotation @ joint.xyz
            rotation = rotation @ rpy_matrix(*joint.rpy)
            value = self._value(joint, q)
            if joint.type in MOVING:
                axes.append((joint, rotation @ joint.axis, position.copy()))
            if joint.type in ("revolute", "continuous"):
                rotation = rotation @ axis_angle(joint.axis, value)
            elif joint.type == "prismatic":
                position = position + rotation @ (joint.axis * value)
        jacobian = np.zeros((6, len(columns)))
        for joint, axis, origin in axes:
            if joint.type == "prismatic":
                column = np.concatenate([axis, np.zeros(3)])
            else:
                column = np.concatenate([np.cross(axis, position - origin), axis])
            name, scale, _ = self.driver(joint)
            jacobian[:, columns.index(name)] += scale * column
        return rotation, position, jacobian


def in_reference(
    jacobian_lwa: np.ndarray, rotation: np.ndarray, position: np.ndarray, reference: str
) -> np.ndarray:
    """The LOCAL_WORLD_ALIGNED Jacobian expressed in ``reference`` (jacob's spelling)."""
    linear, angular = jacobian_lwa[:3], jacobian_lwa[3:]
    if reference == "local":
        return np.vstack([rotation.T @ linear, rotation.T @ angular])
    if reference == "world":  # the velocity of the point at the world origin
        return np.vstack([linear - np.cross(angular.T, position).T, angular])
    return jacobian_lwa
