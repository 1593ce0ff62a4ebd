"""``jacob diff OLD NEW``: what changed between two robot descriptions, and how far it moves things.

The same seeded configurations drive both models (shared joints, matched by name or likely
rename, take the same values; new joints sit at neutral). Per frame present in both, the max
change of its world placement (position in m, orientation angle in rad), of its Jacobian (max
absolute entry, columns matched by joint) and of its singular values and manipulability
(``jacobcli.numerics.linalg``) are reported.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from jacobcli.commands.diff_structure import StructureDiff, diff_structure
from jacobcli.errors import UsageError
from jacobcli.kinematics.configuration import neutral, random_configuration
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import Robot
from jacobcli.numerics.linalg import analyze, manipulability

DEFAULT_SAMPLES = 20
UNCHANGED = 1e-12
"""Changes at or below this (m, rad or Jacobian units) are reported as none."""


class FrameChange(NamedTuple):
    """How one frame present in both models moved over the configurations (max over them).

    Positions in m, rotations in rad (the angle of ``R_old^T R_new``), Jacobian entries in m/rad
    or 1, expressed in the diff's reference frame. ``worst`` is the configuration label where the
    position changed most.
    """

    frame: str
    old_frame: str
    max_position: float
    max_rotation: float
    max_jacobian: float
    max_singular_value: float
    manipulability_old: tuple[float, float]
    manipulability_new: tuple[float, float]
    worst: str

    @property
    def changed(self) -> bool:
        """Anything above ``UNCHANGED``."""
        return max(self.max_position, self.max_rotation, self.max_jacobian) > UNCHANGED


class DiffResult(NamedTuple):
    """The structural diff, the per-frame kinematic changes and the frames in only one model."""

    old_label: str
    new_label: str
    structure: StructureDiff
    reference: Reference
    labels: tuple[str, ...]
    frames: tuple[FrameChange, ...]
    frames_only_old: tuple[str, ...]
    frames_only_new: tuple[str, ...]
    seed: int
    samples: int

    def largest(self, attribute: str) -> FrameChange | None:
        """The frame with the largest value of ``attribute`` (e.g. ``max_position``)."""
        return max(self.frames, key=lambda f: getattr(f, attribute), default=None)

    @property
    def identical(self) -> bool:
        """No structural change and no frame moved."""
        return (
            self.structure.identical
            and not any(f.changed for f in self.frames)
            and not self.frames_only_old
            and not self.frames_only_new
        )


def matched_configuration(
    old: Robot, new: Robot, q_old: np.ndarray, joint_map: dict[str, str]
) -> np.ndarray:
    """``q`` for ``new``: shared joints (same name or renamed, same nq) copied, others neutral."""
    q_new = neutral(new)
    by_name = {j.name: j for j in new.joints}
    for joint in old.joints:
        target = by_name.get(joint_map.get(joint.name, joint.name))
        if target is None or target.nq != joint.nq or joint.nq == 0:
            continue
        q_new[target.idx_q : target.idx_q + target.nq] = q_old[joint.idx_q : joint.idx_q + joint.nq]
    return q_new


def _frame_names(robot: Robot) -> list[str]:
    return [name for name in robot.frame_names() if name != "universe"]


def _column_alignment(
    old: Robot, new: Robot, joint_map: dict[str, str]
) -> tuple[list[str], list[int | None], list[int | None]]:
    """Union of velocity labels (old names mapped to new) and each model's column for them."""

    def renamed(label: str) -> str:
        joint, sep, rest = label.partition(":")
        return joint_map.get(joint, joint) + sep + rest

    old_labels = [renamed(label) for label in old.velocity_labels()]
    new_labels = new.velocity_labels()
    union = list(dict.fromkeys(old_labels + new_labels))
    old_cols = [old_labels.index(lb) if lb in old_labels else None for lb in union]
    new_cols = [new_labels.index(lb) if lb in new_labels else None for lb in union]
    return union, old_cols, new_cols


def _aligned(jacobian: np.ndarray, columns: Sequence[int | None]) -> np.ndarray:
    out = np.zeros((6, len(columns)))
    for k, column in enumerate(columns):
        if column is not None:
            out[:, k] = jacobian[:, column]
    return out


def _singular_values(jacobian: np.ndarray) -> np.ndarray:
    """Singular values padded with zeros to min(6, columns) (jacobcli.numerics.linalg)."""
    return np.asarray(analyze(jacobian).singular_values, dtype=float)


def _frame_change(
    old: Robot,
    new: Robot,
    names: tuple[str, str],
    pairs: Sequence[tuple[str, np.ndarray, np.ndarray]],
    reference: Reference,
    columns: tuple[list[int | None], list[int | None]],
) -> FrameChange:
    old_frame, new_frame = old.frame(names[0]), new.frame(names[1])
    position, rotation, jacobian, sigma = [], [], [], []
    m_old, m_new = [], []
    for _, q_old, q_new in pairs:
        a, b = old.frame_placement(q_old, old_frame), new.frame_placement(q_new, new_frame)
        position.append(float(np.linalg.norm(b.translation - a.translation)))
        rotation.append(float(np.linalg.norm(pin.log3(a.rotation.T @ b.rotation))))
        ja = _aligned(old.frame_jacobian(q_old, old_frame, reference), columns[0])
        jb = _aligned(new.frame_jacobian(q_new, new_frame, reference), columns[1])
        jacobian.append(float(np.max(np.abs(ja - jb), initial=0.0)))
        sa, sb = _singular_values(ja), _singular_values(jb)
        sigma.append(float(np.max(np.abs(sa - sb), initial=0.0)))
        count = min(6, ja.shape[1])
        m_old.append(manipulability(sa, count))
        m_new.append(manipulability(sb, count))
    worst = int(np.argmax(position)) if position else 0
    return FrameChange(
        frame=names[1],
        old_frame=names[0],
        max_position=max(position, default=0.0),
        max_rotation=max(rotation, default=0.0),
        max_jacobian=max(jacobian, default=0.0),
        max_singular_value=max(sigma, default=0.0),
        manipulability_old=(min(m_old, default=0.0), float(np.mean(m_old)) if m_old else 0.0),
        manipulability_new=(min(m_new, default=0.0), float(np.mean(m_new)) if m_new else 0.0),
        worst=pairs[worst][0] if pairs else "",
    )


def diff_robots(
    old: Robot,
    new: Robot,
    *,
    old_label: str,
    new_label: str,
    samples: int = DEFAULT_SAMPLES,
    seed: int = 0,
    reference: Reference = Reference.LOCAL_WORLD_ALIGNED,
    frames: Sequence[str] = (),
) -> DiffResult:
    """Structural and kinematic diff of two robots at neutral plus ``samples`` random ones.

    ``frames`` restricts the kinematic comparison to those frame names (new names); the
    configurations are drawn inside the old model's limits.
    """
    structure = diff_structure(old.description, new.description)
    joint_map = structure.joint_map()
    rename = {**structure.link_map(), **joint_map}
    rng = np.random.default_rng(seed)
    old_qs = [("neutral", neutral(old))] + [
        (f"random[{i}]", random_configuration(old, rng)) for i in range(samples)
    ]
    pairs = [(label, q, matched_configuration(old, new, q, joint_map)) for label, q in old_qs]
    new_names = _frame_names(new)
    old_names = _frame_names(old)
    shared = [(n, rename.get(n, n)) for n in old_names if rename.get(n, n) in new_names]
    if frames:
        unknown = [name for name in frames if name not in new_names and name not in old_names]
        if unknown:
            raise UsageError(
                f"--frame: no frame {', '.join(repr(n) for n in unknown)} in either model"
            )
        shared = [p for p in shared if p[1] in frames or p[0] in frames]
    labels, old_cols, new_cols = _column_alignment(old, new, joint_map)
    changes = tuple(
        _frame_change(old, new, names, pairs, reference, (old_cols, new_cols)) for names in shared
    )
    matched_new = {n for _, n in shared}
    matched_old = {o for o, _ in shared}
    return DiffResult(
        old_label=old_label,
        new_label=new_label,
        structure=structure,
        reference=reference,
        labels=tuple(labels),
        frames=changes,
        frames_only_old=tuple(n for n in old_names if n not in matched_old and not frames),
        frames_only_new=tuple(n for n in new_names if n not in matched_new and not frames),
        seed=seed,
        samples=len(pairs),
    )


class Gates(NamedTuple):
    """CI thresholds: None disables one. Metres, radians, Jacobian units (m/rad or 1)."""

    max_pose_change: float | None = None
    max_rotation_change: float | None = None
    max_jacobian_change: float | None = None


class GateViolation(NamedTuple):
    """A frame whose change exceeds a gate."""

    frame: str
    quantity: str
    value: float
    limit: float
    configuration: str


def gate_violations(result: DiffResult, gates: Gates) -> tuple[GateViolation, ...]:
    """Every (frame, quantity) above its gate, largest first."""
    checks = (
        ("position", "max_position", gates.max_pose_change),
        ("rotation", "max_rotation", gates.max_rotation_change),
        ("jacobian", "max_jacobian", gates.max_jacobian_change),
    )
    found = [
        GateViolation(f.frame, quantity, getattr(f, attribute), limit, f.worst)
        for quantity, attribute, limit in checks
        if limit is not None
        for f in result.frames
        if getattr(f, attribute) > limit
    ]
    return tuple(sorted(found, key=lambda v: -v.value / max(v.limit, 1e-300)))
