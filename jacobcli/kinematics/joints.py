"""Joint records: Pinocchio's indices joined with what the URDF says about each joint."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

if TYPE_CHECKING:
    from collections.abc import Sequence

    from jacobcli.loading.description import Description
    from jacobcli.loading.mimic_plan import MimicDecision

# Pinocchio joint model short names -> (kind, configuration suffixes, velocity suffixes).
_FREE_FLYER = (
    "free-flyer",
    ("x", "y", "z", "qx", "qy", "qz", "qw"),
    ("vx", "vy", "vz", "wx", "wy", "wz"),
)
_PLANAR = ("planar", ("x", "y", "cos", "sin"), ("vx", "vy", "wz"))
_SPHERICAL = ("spherical", ("qx", "qy", "qz", "qw"), ("wx", "wy", "wz"))
_TRANSLATION = ("translation", ("x", "y", "z"), ("vx", "vy", "vz"))
_AXIS_TYPES = ("revolute", "continuous", "prismatic")


class JointInfo(NamedTuple):
    """One Pinocchio joint (the universe excluded) with its URDF limits.

    ``lower``/``upper`` are per configuration coordinate and ``effort``/``velocity`` per
    velocity coordinate, in SI units (rad, m, N m, N, rad/s, m/s); ``None`` where not set.
    ``mimic_of``/``mimic_multiplier``/``mimic_offset`` are the URDF's ``<mimic>`` of an
    honoured mimic joint (kind ``mimic``); ``mimic_decision`` is the decision for every joint
    with a ``<mimic>``, honoured (``.root``: the independent joint it follows, composed down a
    mimic chain) or kept independent (``.reason``).
    """

    joint_id: int
    name: str
    kind: str
    urdf_type: str | None
    idx_q: int
    idx_v: int
    nq: int
    nv: int
    parent_link: str | None
    child_link: str | None
    axis: tuple[float, float, float] | None
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    effort: tuple[float, ...]
    velocity: tuple[float, ...]
    mimic_of: str | None = None
    mimic_multiplier: float | None = None
    mimic_offset: float | None = None
    configuration_labels: tuple[str, ...] = ()
    velocity_labels: tuple[str, ...] = ()
    mimic_decision: MimicDecision | None = None

    @property
    def is_angular(self) -> bool:
        """True for scalar rotational joints (values in rad, torques in N m)."""
        return self.kind in ("revolute", "continuous")

    @property
    def velocity_unit(self) -> str:
        """Unit of this joint's velocity coordinates (scalar joints)."""
        return "m/s" if self.kind == "prismatic" else "rad/s"

    @property
    def effort_unit(self) -> str:
        """Unit of this joint's generalized force (scalar joints)."""
        return "N" if self.kind == "prismatic" else "N m"


def _kind(shortname: str) -> tuple[str, tuple[str, ...], tuple[str, ...]] | None:
    if shortname == "JointModelFreeFlyer":
        return _FREE_FLYER
    if shortname == "JointModelPlanar":
        return _PLANAR
    if shortname.startswith("JointModelSpherical"):
        return _SPHERICAL
    if shortname == "JointModelTranslation":
        return _TRANSLATION
    return None


def _scalar_kind(shortname: str) -> str:
    if shortname.startswith(("JointModelRUB", "JointModelRevoluteUnbounded")):
        return "continuous"
    if shortname.startswith("JointModelR"):
        return "revolute"
    if shortname.startswith("JointModelP"):
        return "prismatic"
    if shortname == "JointModelMimic":
        return "mimic"
    return shortname.removeprefix("JointModel").lower()


def _limits(values: Any, start: int, count: int) -> tuple[float, ...]:
    return tuple(float(v) for v in np.asarray(values)[start : start + count])


def describe_joints(
    model: Any, description: Description, mimics: Sequence[MimicDecision] = ()
) -> tuple[JointInfo, ...]:
    """Describe every joint of ``model`` (index 1 onwards) using the URDF for the rest."""
    decisions = {decision.joint: decision for decision in mimics}
    records = []
    for index in range(1, model.njoints):
        joint = model.joints[index]
        name = str(model.names[index])
        shortname = joint.shortname()
        urdf = description.urdf_joint(name)
        multi = _kind(shortname)
        nq, nv = int(joint.nq), int(joint.nv)
        if multi is not None:
            kind, q_suffixes, v_suffixes = multi
            q_labels = tuple(f"{name}:{s}" for s in q_suffixes)
            v_labels = tuple(f"{name}:{s}" for s in v_suffixes)
        else:
            kind = _scalar_kind(shortname)
            q_labels = (f"{name}:cos", f"{name}:sin") if nq == 2 else (name,) * nq
            v_labels = (name,) * nv
        mimic = urdf.mimic if urdf is not None and kind == "mimic" else None
        records.append(
            JointInfo(
                joint_id=index,
                name=name,
                kind=kind,
                urdf_type=urdf.type if urdf is not None else None,
                idx_q=int(joint.idx_q),
                idx_v=int(joint.idx_v),
                nq=nq,
                nv=nv,
                parent_link=urdf.parent if urdf is not None else None,
                child_link=urdf.child if urdf is not None else None,
                axis=urdf.axis if urdf is not None and urdf.type in _AXIS_TYPES else None,
                lower=_limits(model.lowerPositionLimit, int(joint.idx_q), nq),
                upper=_limits(model.upperPositionLimit, int(joint.idx_q), nq),
                effort=_limits(model.effortLimit, int(joint.idx_v), nv),
                velocity=_limits(model.velocityLimit, int(joint.idx_v), nv),
                mimic_of=mimic.joint if mimic else None,
                mimic_multiplier=mimic.multiplier if mimic else None,
                mimic_offset=mimic.offset if mimic else None,
                configuration_labels=q_labels,
                velocity_labels=v_labels,
                mimic_decision=decisions.get(name),
            )
        )
    return tuple(records)
