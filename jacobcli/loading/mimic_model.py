"""Build the Pinocchio model with honoured mimic joints from the model without them.

Pinocchio 4.1's URDF parser refuses many correct mimics: it adds joints depth first with
siblings sorted by joint name (urdfdom keeps joints in a name-ordered map, so reordering the
XML changes nothing) and needs a mimic's target added before the mimic; its ``JointModelMimic``
needs both joints to have the same configuration size (a continuous joint mimicking a revolute
one fails) and cannot mimic a mimic. jacob therefore parses the URDF without mimics (every
name, placement, inertia, limit and frame exactly as Pinocchio reads them) and copies that
model joint by joint, depth first, putting a branch holding a mimic's target before the branch
holding the mimic, making each honoured mimic follow the independent joint at the end of its
chain (:mod:`jacobcli.loading.mimic_plan`), built with its partner's angle parametrisation when
one of them is continuous. Frames keep their indices; only joint indices may change.
"""

from __future__ import annotations

import heapq
from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple

from jacobcli.loading.description import UrdfJoint
from jacobcli.loading.mimic_plan import MimicDecision, plan_mimics

_LIMIT_VECTORS_V = (
    "lowerEffortLimit",
    "upperEffortLimit",
    "lowerVelocityLimit",
    "upperVelocityLimit",
    "lowerDryFrictionLimit",
    "upperDryFrictionLimit",
    "damping",
)
_EXTRA_VECTORS_V = ("armature", "rotorInertia", "rotorGearRatio")


class MimicModel(NamedTuple):
    """The model with honoured mimics, and every mimic's final decision."""

    model: Any
    decisions: tuple[MimicDecision, ...]


def build_mimic_model(full: Any, joints: Sequence[UrdfJoint]) -> MimicModel:
    """The model ``full`` (built without mimics) with the mimics of ``joints`` honoured.

    A mimic the tree order cannot accommodate (it sits above the joint it follows, or two
    mimics need opposite orders of the same two branches) stays independent with its reason.
    """
    ids = {str(full.names[i]): i for i in range(1, full.njoints)}
    extra: dict[str, str] = {}
    while True:
        decisions = plan_mimics(joints, extra)
        honoured = [d for d in decisions if d.honoured]
        missing = {
            d.joint: "Pinocchio's model has no such joint"
            for d in honoured
            if d.joint not in ids or d.root not in ids
        }
        if missing:  # never expected: every moving URDF joint is a Pinocchio joint
            extra.update(missing)
            continue
        order, refused = _joint_order(full, [(ids[d.joint], ids[str(d.root)]) for d in honoured])
        if not refused:
            break
        for mimic_id, reason in refused.items():
            extra[str(full.names[mimic_id])] = reason
    if not honoured:
        return MimicModel(full, decisions)
    by_id = {ids[d.joint]: d for d in honoured}
    axes = {j.name: j.axis for j in joints}
    return MimicModel(_copy_model(full, order, by_id, axes), decisions)


def _joint_order(full: Any, pairs: Sequence[tuple[int, int]]) -> tuple[list[int], dict[int, str]]:
    """A depth-first joint order of ``full`` with every root before its mimic.

    ``pairs`` are (mimic id, root id). Returns the order (joint ids of ``full``, universe
    excluded) and the mimics it cannot honour, with the reason.
    """
    before: dict[int, dict[int, set[int]]] = {}  # parent -> sibling -> siblings that follow it
    refused: dict[int, str] = {}
    for mimic, root in pairs:
        mimic_path = list(full.supports[mimic])
        root_path = list(full.supports[root])
        if mimic in root_path:
            refused[mimic] = (
                f"it follows '{full.names[root]}', which is below it in the kinematic tree: "
                "Pinocchio needs a mimic joint after the joint it follows"
            )
            continue
        if mimic_path[: len(root_path)] == root_path:
            continue  # the root is an ancestor: depth-first order puts it first anyway
        split = 0
        while mimic_path[split + 1] == root_path[split + 1]:
            split += 1
        parent = mimic_path[split]
        first, second = root_path[split + 1], mimic_path[split + 1]
        graph = before.setdefault(parent, {})
        if _reaches(graph, second, first):
            refused[mimic] = (
                f"Pinocchio needs '{full.names[root]}' added before it, and another mimic "
                "needs the opposite order of their two branches"
            )
            continue
        graph.setdefault(first, set()).add(second)
    order: list[int] = []
    stack = [0]
    while stack:
        joint = stack.pop()
        if joint:
            order.append(joint)
        children = _sibling_order([int(c) for c in full.children[joint]], before.get(joint, {}))
        stack.extend(reversed(children))
    return order, refused


def _reaches(graph: Mapping[int, set[int]], start: int, goal: int) -> bool:
    seen, todo = {start}, [start]
    while todo:
        node = todo.pop()
        if node == goal:
            return True
        for successor in graph.get(node, ()):
            if successor not in seen:
                seen.add(successor)
                todo.append(successor)
    return False


def _sibling_order(children: list[int], follows: Mapping[int, set[int]]) -> list[int]:
    """``children`` in their order, moved only where ``follows`` demands (stable Kahn)."""
    if not follows:
        return children
    position = {child: index for index, child in enumerate(children)}
    incoming = dict.fromkeys(children, 0)
    for first in follows:
        for second in follows[first]:
            incoming[second] += 1
    ready = [(position[c], c) for c in children if incoming[c] == 0]
    heapq.heapify(ready)
    order: list[int] = []
    while ready:
        _, node = heapq.heappop(ready)
        order.append(node)
        for second in follows.get(node, ()):
            incoming[second] -= 1
            if incoming[second] == 0:
                heapq.heappush(ready, (position[second], second))
    return order


def _copy_model(
    full: Any,
    order: Sequence[int],
    mimics: Mapping[int, MimicDecision],
    axes: Mapping[str, tuple[float, float, float]],
) -> Any:
    import pinocchio as pin

    model = pin.Model()
    model.name = full.name
    model.gravity = full.gravity
    new_id = {0: 0}
    # nbodies counts the parser's appendBodyToJoint calls (links with an inertial): as many.
    for _ in range(int(full.nbodies) - 1):
        model.appendBodyToJoint(0, pin.Inertia.Zero(), pin.SE3.Identity())
    model.inertias[0] = full.inertias[0]  # the root link's
    for joint in order:
        name = str(full.names[joint])
        parent = new_id[int(full.parents[joint])]
        placement = full.jointPlacements[joint]
        decision = mimics.get(joint)
        if decision is None:
            new_id[joint] = _add_independent(model, full, joint, parent, placement, name)
        else:
            root = model.joints[new_id[_joint_id(full, str(decision.root))]]
            own = _mimicking_model(full, joint, root, axes[name])
            own.setIndexes(root.id, root.idx_q, root.idx_v, root.idx_vExtended)
            mimic = pin.JointModelMimic(own, decision.root_multiplier, decision.root_offset)
            new_id[joint] = model.addJoint(parent, mimic, placement, name)
        model.inertias[new_id[joint]] = full.inertias[joint]  # bit-exact (no Zero + Y)
    for frame in list(full.frames)[1:]:
        copy = pin.Frame(
            frame.name,
            new_id[int(frame.parentJoint)],
            int(frame.parentFrame),
            frame.placement,
            frame.type,
            frame.inertia,
        )
        model.addFrame(copy, False)
    return model


def _joint_id(full: Any, name: str) -> int:
    return int(full.getJointId(name))


def _add_independent(
    model: Any, full: Any, joint: int, parent: int, placement: Any, name: str
) -> int:
    jmodel = full.joints[joint]
    q = slice(jmodel.idx_q, jmodel.idx_q + jmodel.nq)
    v = slice(jmodel.idx_v, jmodel.idx_v + jmodel.nv)
    new = model.addJoint(
        parent,
        jmodel,
        placement,
        name,
        full.lowerEffortLimit[v],
        full.upperEffortLimit[v],
        full.lowerVelocityLimit[v],
        full.upperVelocityLimit[v],
        full.lowerPositionLimit[q],
        full.upperPositionLimit[q],
        full.positionLimitMargin[q],
        full.lowerDryFrictionLimit[v],
        full.upperDryFrictionLimit[v],
        full.damping[v],
    )
    added = model.joints[new]
    target = slice(added.idx_v, added.idx_v + added.nv)
    for vector in _LIMIT_VECTORS_V + _EXTRA_VECTORS_V:
        values = getattr(model, vector)
        values[target] = getattr(full, vector)[v]
        setattr(model, vector, values)
    return int(new)


def _mimicking_model(full: Any, joint: int, root: Any, axis: tuple[float, float, float]) -> Any:
    """A new joint model for the mimic (its own axis and type, in its root's parametrisation:
    same nq); never the one inside ``full``, which the caller's ``setIndexes`` would change."""
    import pinocchio as pin

    jmodel = full.joints[joint]
    if jmodel.nq == root.nq:
        return pin.JointModel(jmodel)
    kind = "continuous" if root.nq == 2 else "revolute"
    return _one_joint_model(kind, axis)


def _one_joint_model(kind: str, axis: tuple[float, float, float]) -> Any:
    """The joint model Pinocchio's parser makes for a ``kind`` joint about ``axis``."""
    import pinocchio as pin

    xyz = " ".join(repr(float(a)) for a in axis)
    limit = '<limit lower="-1" upper="1" effort="1" velocity="1"/>'
    text = (
        '<robot name="axis"><link name="a"/><link name="b"><inertial><mass value="1"/>'
        '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>'
        f'<joint name="j" type="{kind}"><parent link="a"/><child link="b"/>'
        f'<axis xyz="{xyz}"/>{limit}</joint></robot>'
    )
    return pin.buildModelFromXML(text).joints[1]
