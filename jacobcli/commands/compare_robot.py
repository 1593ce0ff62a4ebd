"""The robot side of ``jacob compare``: its columns, mimic joints, chains and orders.

:func:`robot_facts` gathers what the diagnosis and its words need from a loaded robot;
:func:`declared_convention` turns what the user declares (frame, reference, rows, column names)
into a :class:`~jacobcli.commands.compare_layouts.Declared`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from jacobcli.commands.compare_columns import MimicColumn, Slot
from jacobcli.commands.compare_layouts import FIXED, OTHER, Declared, RobotFacts
from jacobcli.errors import InputError
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef, Robot


def urdf_column_order(robot: Robot) -> tuple[int, ...]:
    """Velocity indices ordered by URDF joint declaration (joints not in the URDF first)."""
    return tuple(s.number for s in _urdf_sorted(robot, _joint_slots(robot, robot.joints, ())))


def _urdf_sorted(robot: Robot, slots: list[tuple[str, list[Slot]]]) -> list[Slot]:
    declared = [j.name for j in robot.description.joints]
    position = {name: i for i, name in enumerate(declared)}
    ordered = sorted(slots, key=lambda js: (js[0] in position, position.get(js[0], -1)))
    return [slot for _, block in ordered for slot in block]


def _joint_slots(
    robot: Robot, joints: Sequence[Any], mimics: Sequence[MimicColumn]
) -> list[tuple[str, list[Slot]]]:
    """(joint, its column slots) in model order: velocity slots, or one mimic slot."""
    labels = robot.velocity_labels()
    number = {m.joint: k for k, m in enumerate(mimics)}
    found = []
    for joint in joints:
        if joint.nv > 0:
            found.append(
                (
                    joint.name,
                    [
                        Slot("velocity", joint.idx_v + k, labels[joint.idx_v + k])
                        for k in range(joint.nv)
                    ],
                )
            )
        elif joint.name in number:
            found.append((joint.name, [Slot("mimic", number[joint.name], joint.name)]))
    return found


def mimic_columns(robot: Robot) -> tuple[MimicColumn, ...]:
    """The mimic joints jacob's model folds into a scalar joint's column: the independent joint
    at the end of the mimic chain, with the composed multiplier and offset."""
    targets = {j.name: j for j in robot.joints if j.nv == 1}
    columns = []
    for joint in robot.joints:
        decision = joint.mimic_decision
        if joint.kind != "mimic" or decision is None or not decision.honoured:
            continue
        if decision.root in targets:
            root = targets[decision.root]
            columns.append(
                MimicColumn(
                    joint.name,
                    root.name,
                    root.idx_v,
                    decision.root_multiplier,
                    decision.root_offset,
                )
            )
    return tuple(columns)


def robot_facts(robot: Robot) -> RobotFacts:
    """Labels, URDF column order, revolute columns, frame names and mimic joints of ``robot``."""
    angular = [False] * robot.nv
    joint_of = [""] * robot.nv
    for joint in robot.joints:
        for k in range(joint.nv):
            angular[joint.idx_v + k] = joint.is_angular
            joint_of[joint.idx_v + k] = joint.name
    return RobotFacts(
        labels=tuple(robot.velocity_labels()),
        urdf_order=urdf_column_order(robot),
        angular_columns=tuple(angular),
        frame_names=tuple(str(f.name) for f in robot.model.frames),
        frame_kinds=tuple(robot.frame_at(i).kind for i in range(robot.model.nframes)),
        nq=robot.nq,
        mimics=mimic_columns(robot),
        joint_of=tuple(joint_of),
    )


def column_slots(robot: Robot, names: Sequence[str], facts: RobotFacts) -> list[Slot]:
    """What each named column holds: a velocity label, a joint name once per its nv, a mimic
    joint (its own column) or a URDF joint without a velocity (a fixed joint)."""
    labels = robot.velocity_labels()
    mimics = {m.joint: k for k, m in enumerate(facts.mimics)}
    used: dict[str, int] = {}
    slots: list[Slot] = []
    for name in names:
        joint = next((j for j in robot.joints if j.name == name and j.nv > 0), None)
        if name in labels and labels.count(name) == 1:
            slot = Slot("velocity", labels.index(name), name)
        elif joint is not None and used.get(name, 0) < joint.nv:
            slot = Slot("velocity", joint.idx_v + used.get(name, 0), name)
            used[name] = used.get(name, 0) + 1
        elif name in mimics:
            slot = Slot("mimic", mimics[name], name)
        elif joint is None and _without_velocity(robot, name):
            slot = Slot("extra", -1, name)
        else:
            raise InputError(
                f"column '{name}' names no velocity coordinate; columns: {', '.join(labels)}"
            )
        if slot.kind != "extra" and any(s[:2] == slot[:2] for s in slots):
            raise InputError(f"column '{name}' is listed twice")
        slots.append(slot)
    return slots


def _without_velocity(robot: Robot, name: str) -> bool:
    """A URDF joint that jacob's model gives no velocity of its own (fixed, or folded away)."""
    return robot.description.urdf_joint(name) is not None and all(
        j.nv == 0 for j in robot.joints if j.name == name
    )


def _frame_link(robot: Robot, frame: FrameRef) -> str | None:
    """The URDF link a frame sits on (its own name, a joint's child, or a parent frame's)."""
    links = {link.name for link in robot.description.links}
    index = frame.frame_id
    for _ in range(robot.model.nframes):
        name = str(robot.model.frames[index].name)
        if name in links:
            return name
        joint = robot.description.urdf_joint(name)
        if joint is not None:
            return joint.child
        parent = int(getattr(robot.model.frames[index], "parentFrame", index))
        if parent == index:
            return None
        index = parent
    return None


def joint_chain(robot: Robot, frame: FrameRef) -> tuple[tuple[str, int], ...]:
    """URDF joints from the root down to ``frame``: (name, velocity index (a mimic joint's: its
    target's), FIXED or OTHER)."""
    above = {j.child: j for j in robot.description.joints}
    velocity = {j.name: j.idx_v for j in robot.joints if j.nv > 0}
    velocity.update({m.joint: m.target_index for m in mimic_columns(robot)})
    link = _frame_link(robot, frame)
    chain: list[tuple[str, int]] = []
    seen: set[str] = set()
    while link is not None and link in above and link not in seen:
        seen.add(link)
        joint = above[link]
        index = velocity.get(joint.name, FIXED if joint.type == "fixed" else OTHER)
        chain.append((joint.name, index))
        link = joint.parent
    return tuple(reversed(chain))


def declared_convention(
    robot: Robot,
    frame: FrameRef,
    reference: Reference,
    rows: str,
    row_labels: tuple[str, ...] | None,
    joints: tuple[str, ...] | None,
    facts: RobotFacts,
) -> Declared:
    """The user's declared convention, with the column orders and layouts jacob may read."""
    supporting = tuple(int(i) for i in robot.supporting_velocity_indices(frame))
    orders = tuple(dict.fromkeys((tuple(range(robot.nv)), supporting)))
    support = {
        int(j) for j in robot.model.supports[int(robot.model.frames[frame.frame_id].parentJoint)]
    }
    moving = [j for j in robot.joints if j.joint_id in support]
    extended: dict[tuple[Slot, ...], str] = {}
    for chosen in (robot.joints, moving):
        slots = _joint_slots(robot, chosen, facts.mimics)
        for name, layout in (
            ("pinocchio", [s for _, block in slots for s in block]),
            ("urdf", _urdf_sorted(robot, slots)),
        ):
            if any(s.kind == "mimic" for s in layout):
                extended.setdefault(tuple(layout), name)
    return Declared(
        frame=frame.frame_id,
        frame_name=frame.name,
        reference=reference,
        rows=rows,
        row_labels=row_labels,
        named=tuple(column_slots(robot, joints, facts)) if joints is not None else None,
        orders=orders,
        extended=tuple((name, slots) for slots, name in extended.items()),
        chain=joint_chain(robot, frame),
    )
