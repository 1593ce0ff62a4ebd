"""A typed facade over a Pinocchio model: frames, joints, Jacobians and placements.

Every Jacobian returned here is 6 x nv with rows ``[vx, vy, vz, wx, wy, wz]``, whatever
Pinocchio's binding does for nv = 0 (it would crash) or nv = 1 (it returns a flat vector).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np
import pinocchio as pin

from jacobcli.errors import ConfigurationError, FrameNotFoundError, UsageError
from jacobcli.kinematics.finite import require_finite
from jacobcli.kinematics.joints import JointInfo, describe_joints
from jacobcli.kinematics.mimic_fold import MimicFold
from jacobcli.kinematics.reference import Reference

if TYPE_CHECKING:
    from jacobcli.loading.description import Description
    from jacobcli.loading.mimic_plan import MimicDecision

FRAME_TYPE_NAMES = {
    pin.FrameType.BODY: "link",
    pin.FrameType.JOINT: "joint",
    pin.FrameType.FIXED_JOINT: "fixed-joint",
    pin.FrameType.OP_FRAME: "op-frame",
    pin.FrameType.SENSOR: "sensor",
}
_LOOKUP_ORDER = (
    pin.FrameType.BODY,
    pin.FrameType.OP_FRAME,
    pin.FrameType.FIXED_JOINT,
    pin.FrameType.JOINT,
    pin.FrameType.SENSOR,
)


class FrameRef(NamedTuple):
    """A resolved frame: Pinocchio index, name, kind and a note on how it was chosen."""

    frame_id: int
    name: str
    kind: str
    parent_joint: str
    note: str | None = None


@dataclass
class Robot:
    """A loaded robot: the Pinocchio model, one reusable ``Data`` and where it came from.

    ``mimics`` has one decision per moving ``<mimic>`` joint (honoured, or independent and
    why); ``mimic_applied`` is True when at least one is honoured. ``full_model`` is the same
    robot with every joint independent, present when some mimic is honoured: ``dJ/dt`` is
    computed on it and folded back (:class:`~jacobcli.kinematics.mimic_fold.MimicFold`).
    """

    model: Any
    description: Description
    mimic_requested: bool
    mimic_applied: bool
    root_joint: str = "fixed"
    warnings: list[str] = field(default_factory=list)
    data: Any = None
    mimics: tuple[MimicDecision, ...] = ()
    full_model: Any = None

    def __post_init__(self) -> None:
        if self.data is None:
            self.data = self.model.createData()
        self.joints: tuple[JointInfo, ...] = describe_joints(
            self.model, self.description, self.mimics
        )
        self.mimic_fold = (
            MimicFold(self.model, self.full_model) if self.full_model is not None else None
        )

    # ----- dimensions and labels -------------------------------------------------------------
    @property
    def nq(self) -> int:
        """Size of the configuration vector."""
        return int(self.model.nq)

    @property
    def nv(self) -> int:
        """Size of the velocity (tangent) vector: the number of Jacobian columns."""
        return int(self.model.nv)

    @property
    def name(self) -> str:
        """The robot's name from the URDF."""
        return str(self.model.name)

    def velocity_labels(self) -> list[str]:
        """One label per velocity index (Jacobian column), in Pinocchio's order."""
        labels = [""] * self.nv
        for joint in self.joints:
            for offset, label in enumerate(joint.velocity_labels):
                labels[joint.idx_v + offset] = label
        return labels

    def configuration_labels(self) -> list[str]:
        """One label per configuration index, e.g. ``wheel:cos``, ``root_joint:qw``."""
        labels = [""] * self.nq
        for joint in self.joints:
            for offset, label in enumerate(joint.configuration_labels):
                labels[joint.idx_q + offset] = label
        return labels

    def joint(self, name: str) -> JointInfo:
        """Return the joint called ``name`` (mimic joints included)."""
        for joint in self.joints:
            if joint.name == name:
                return joint
        raise ConfigurationError(
            f"no joint named '{name}'; joints: {', '.join(j.name for j in self.joints)}",
            file=self.description.display_name,
        )

    # ----- frames -----------------------------------------------------------------------------
    def frame_names(self) -> list[str]:
        """Every frame name, in model order, without duplicates."""
        seen: dict[str, None] = {}
        for frame in self.model.frames:
            seen.setdefault(str(frame.name), None)
        return list(seen)

    def leaf_links(self) -> list[str]:
        """Links with no child joint, in declaration order (likely end effectors and feet)."""
        return list(self.description.leaf_links)

    def frame(self, name: str) -> FrameRef:
        """Look a frame up by name; links win over joints of the same name (with a note)."""
        matches = [t for t in _LOOKUP_ORDER if self.model.existFrame(name, t)]
        if not matches:
            raise FrameNotFoundError(
                name,
                suggest_names(name, self.frame_names()),
                self.leaf_links(),
                file=self.description.display_name,
            )
        index = int(self.model.getFrameId(name, matches[0]))
        note = None
        if len(matches) > 1:
            kinds = ", ".join(FRAME_TYPE_NAMES[t] for t in matches[1:])
            note = (
                f"'{name}' names a {FRAME_TYPE_NAMES[matches[0]]} and also a {kinds}; "
                f"using the {FRAME_TYPE_NAMES[matches[0]]}"
            )
        return self.frame_at(index, note)

    def frame_at(self, index: int, note: str | None = None) -> FrameRef:
        """Describe the frame with Pinocchio index ``index``."""
        if not 0 <= index < self.model.nframes:
            raise FrameNotFoundError(str(index), [], self.leaf_links())
        frame = self.model.frames[index]
        return FrameRef(
            frame_id=index,
            name=str(frame.name),
            kind=FRAME_TYPE_NAMES.get(frame.type, str(frame.type)),
            parent_joint=str(self.model.names[frame.parentJoint]),
            note=note,
        )

    def default_frame(self) -> FrameRef:
        """The unique leaf link, or an error listing the candidates."""
        leaves = self.leaf_links()
        if len(leaves) == 1:
            return self.frame(leaves[0])
        raise UsageError(
            f"--frame is required: the robot has {len(leaves)} leaf links"
            + (f" ({', '.join(leaves)})" if leaves else ""),
            file=self.description.display_name,
        )

    def supporting_velocity_indices(self, frame: FrameRef) -> np.ndarray:
        """Velocity indices of the joints that move ``frame`` (others give zero columns)."""
        joint_id = int(self.model.frames[frame.frame_id].parentJoint)
        indices: set[int] = set()
        for support in self.model.supports[joint_id]:
            if int(support) == 0:  # the universe: a dummy joint with idx_v = -1
                continue
            joint = self.model.joints[int(support)]
            width = max(int(joint.nv), _extended_nv(joint))
            indices.update(range(int(joint.idx_v), int(joint.idx_v) + width))
        return np.array(sorted(i for i in indices if 0 <= i < self.nv), dtype=int)

    # ----- kinematics -------------------------------------------------------------------------
    def check_configuration(self, q: np.ndarray) -> np.ndarray:
        """Return ``q`` as a float vector of length nq, or raise ConfigurationError."""
        q = np.asarray(q, dtype=float).reshape(-1)
        if q.shape[0] != self.nq:
            raise ConfigurationError(
                f"configuration has {q.shape[0]} values, the model needs nq = {self.nq}"
            )
        if not np.all(np.isfinite(q)):
            raise ConfigurationError("configuration contains NaN or infinite values")
        return q

    def frame_jacobian(self, q: np.ndarray, frame: FrameRef, reference: Reference) -> np.ndarray:
        """Frame Jacobian at ``q``: 6 x nv, rows [v; w], expressed in ``reference``."""
        if self.nv == 0:
            return np.zeros((6, 0))
        jac = pin.computeFrameJacobian(self.model, self.data, q, frame.frame_id, reference.to_pin())
        jacobian = np.array(jac, dtype=float).reshape(6, self.nv)
        require_finite(self, jacobian, "Jacobian", frame=frame.name, q=q)
        return jacobian

    def frame_jacobian_time_variation(
        self, q: np.ndarray, v: np.ndarray, frame: FrameRef, reference: Reference
    ) -> np.ndarray:
        """``dJ/dt`` of the frame Jacobian at ``q`` moving with joint velocity ``v`` (6 x nv,
        rows [v; w] in ``reference``), from ``computeJointJacobiansTimeVariation``.

        With honoured mimic joints it is computed on the model without them and folded
        (``dJ_full/dt(F(q), G v) G``): Pinocchio 4.1's time variation is wrong on mimic models.
        """
        if self.nv == 0:
            return np.zeros((6, 0))
        if self.mimic_fold is not None:
            djac = self.mimic_fold.frame_jacobian_time_variation(
                q, v, frame.frame_id, reference.to_pin()
            )
        else:
            pin.computeJointJacobiansTimeVariation(self.model, self.data, q, v)
            djac = pin.getFrameJacobianTimeVariation(
                self.model, self.data, frame.frame_id, reference.to_pin()
            )
        rate = np.array(djac, dtype=float).reshape(6, self.nv)
        require_finite(self, rate, "Jacobian time variation", frame=frame.name, q=q)
        return rate

    def frame_placement(self, q: np.ndarray, frame: FrameRef) -> Any:
        """World placement ``oMf`` of ``frame`` at ``q`` (a copy of a ``pin.SE3``)."""
        pin.forwardKinematics(self.model, self.data, q)
        placement = pin.updateFramePlacement(self.model, self.data, frame.frame_id).copy()
        require_finite(self, placement, "placement", frame=frame.name, q=q)
        return placement

    def integrate(self, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Move ``q`` along the tangent vector ``v`` on the configuration manifold."""
        return np.asarray(pin.integrate(self.model, q, v), dtype=float)

    def difference(self, q0: np.ndarray, q1: np.ndarray) -> np.ndarray:
        """Tangent vector from ``q0`` to ``q1`` (the manifold's ``q1 - q0``)."""
        return np.asarray(pin.difference(self.model, q0, q1), dtype=float)


def _extended_nv(joint: Any) -> int:
    """Mimic joints have nv = 0 but act on their target's velocity (nvExtended)."""
    try:
        return int(joint.nvExtended)
    except AttributeError:  # Pinocchio < 3.4 has no mimic joints
        return 0


def suggest_names(name: str, candidates: Sequence[str], limit: int = 5) -> list[str]:
    """Closest names to ``name`` (difflib ratio, plus substring matches)."""
    import difflib

    close = difflib.get_close_matches(name, candidates, n=limit, cutoff=0.5)
    lowered = name.lower()
    for candidate in candidates:
        if len(close) >= limit:
            break
        if lowered and lowered in candidate.lower() and candidate not in close:
            close.append(candidate)
    return close
