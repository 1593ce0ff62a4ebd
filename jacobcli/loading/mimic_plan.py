"""Which ``<mimic>`` joints jacob honours, and the independent joint each one follows.

Pure bookkeeping on the URDF's joints (no Pinocchio): a mimic of a mimic is composed onto the
independent joint at the end of its chain (``q_c = m_c (m_b q_a + o_b) + o_c``), and a mimic
that cannot be honoured is kept as an independent joint with the reason. The model builder
(:mod:`jacobcli.loading.mimic_model`) may add reasons of its own (tree order) and plan again.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import NamedTuple

from jacobcli.loading.description import UrdfJoint
from jacobcli.loading.structure_mimic import functional_cycles

ONE_DOF = ("revolute", "continuous", "prismatic")


class MimicDecision(NamedTuple):
    """One ``<mimic>`` joint: as written, and how the model treats it.

    Honoured (``reason`` None): ``q_joint = root_multiplier * q_root + root_offset``, where
    ``root`` is the independent joint at the end of the mimic chain (the written target when
    that is not itself a mimic). Otherwise the joint is an independent degree of freedom and
    ``reason`` says why.
    """

    joint: str
    joint_type: str
    target: str
    multiplier: float
    offset: float
    root: str | None = None
    root_multiplier: float = 1.0
    root_offset: float = 0.0
    reason: str | None = None

    @property
    def honoured(self) -> bool:
        """True when the model makes the joint follow ``root``."""
        return self.reason is None


def _static_reason(joint: UrdfJoint, by_name: Mapping[str, UrdfJoint]) -> str | None:
    """Why a mimic can never be honoured, from the file alone (J116-J118 cases)."""
    assert joint.mimic is not None
    target = joint.mimic.joint
    if joint.type not in ONE_DOF:
        return f"a {joint.type} joint cannot follow one joint value"
    if not target:
        return "its <mimic> names no joint"
    if target == joint.name:
        return "it mimics itself"
    if target not in by_name:
        return f"it mimics '{target}', which is not a joint of this file"
    kind = by_name[target].type
    if kind not in ONE_DOF:
        return (
            f"it mimics '{target}', a {kind} joint: only revolute, continuous and prismatic "
            "joints can be followed"
        )
    return None


def plan_mimics(
    joints: Sequence[UrdfJoint], independent: Mapping[str, str] | None = None
) -> tuple[MimicDecision, ...]:
    """Decide every moving ``<mimic>`` joint of ``joints``, in declaration order.

    ``independent`` maps joint names the caller could not honour to the reason (they are kept
    independent, and chains through them end there). Mimics on fixed joints move nothing and
    are left out.
    """
    by_name = {j.name: j for j in joints}
    declared = [j for j in joints if j.mimic is not None and j.type != "fixed"]
    reasons: dict[str, str] = dict(independent or {})
    for joint in declared:
        reason = _static_reason(joint, by_name)
        if reason is not None and joint.name not in reasons:
            reasons[joint.name] = reason
    successor = {
        j.name: j.mimic.joint for j in declared if j.mimic is not None and j.name not in reasons
    }
    for cycle in functional_cycles(successor):
        loop = " -> ".join([*cycle, cycle[0]])
        for name in cycle:
            reasons.setdefault(name, f"it is part of the mimic cycle {loop}")
    while True:
        roots = _resolve_roots(declared, reasons)
        incompatible = {
            name: reason
            for name, (root, _, _) in roots.items()
            if (reason := _type_reason(by_name[name], by_name[root])) is not None
        }
        if not incompatible:
            break
        reasons.update(incompatible)
    decisions = []
    for joint in declared:
        assert joint.mimic is not None
        root, multiplier, offset = roots.get(joint.name, (None, 1.0, 0.0))
        decisions.append(
            MimicDecision(
                joint=joint.name,
                joint_type=joint.type,
                target=joint.mimic.joint,
                multiplier=joint.mimic.multiplier,
                offset=joint.mimic.offset,
                root=root,
                root_multiplier=multiplier,
                root_offset=offset,
                reason=reasons.get(joint.name),
            )
        )
    return tuple(decisions)


def _resolve_roots(
    declared: Sequence[UrdfJoint], reasons: Mapping[str, str]
) -> dict[str, tuple[str, float, float]]:
    """For each honourable mimic: (root joint, composed multiplier, composed offset)."""
    honourable = {j.name: j for j in declared if j.name not in reasons}
    resolved: dict[str, tuple[str, float, float]] = {}
    for start in honourable:
        chain = []  # mimics from start down to the first one whose target is independent
        name = start
        while name in honourable and name not in resolved:
            chain.append(name)
            mimic = honourable[name].mimic
            assert mimic is not None
            name = mimic.joint
        # ``name`` is independent (not a mimic jacob honours) or already resolved.
        root, multiplier, offset = resolved.get(name, (name, 1.0, 0.0))
        for link in reversed(chain):
            mimic = honourable[link].mimic
            assert mimic is not None
            multiplier, offset = mimic.multiplier * multiplier, mimic.multiplier * offset
            offset += mimic.offset
            resolved[link] = (root, multiplier, offset)
    return resolved


def _type_reason(joint: UrdfJoint, root: UrdfJoint) -> str | None:
    """Why Pinocchio cannot make ``joint`` follow ``root``, or None.

    A continuous joint is a revolute joint without limits: either follows the other (jacob
    builds the mimic with its partner's angle parametrisation). A prismatic joint cannot follow
    a continuous joint's (cos, sin) pair.
    """
    if joint.type == "prismatic" and root.type == "continuous":
        return (
            f"it follows continuous joint '{root.name}': Pinocchio cannot drive a prismatic "
            "joint from a continuous joint's angle"
        )
    return None
