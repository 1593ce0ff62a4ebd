"""Rich and JSON rendering of ``jacob inspect``."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from jacobcli.commands.inspect import (
    FrameAtConfiguration,
    FrameMotion,
    FrameReport,
    InspectResult,
    TreeNode,
)
from jacobcli.kinematics.reference import ROW_LABELS
from jacobcli.output.jsonable import JsonStream, labelled_matrix, to_jsonable
from jacobcli.output.tables import key_value_table, matrix_table, number, vector
from jacobcli.output.text import safe

if TYPE_CHECKING:
    from rich.console import Console
    from rich.table import Table
    from rich.tree import Tree

    from jacobcli.commands.model_summary import MimicSummary
    from jacobcli.kinematics.joints import JointInfo
    from jacobcli.kinematics.robot import FrameRef


def _joint_json(joint: JointInfo) -> dict[str, Any]:
    """One joint's record; its Pinocchio joint id is ``index`` in the schema."""
    fields = to_jsonable(joint._asdict())
    return {"index": fields.pop("joint_id"), **fields}


def _frame_json(frame: FrameRef) -> dict[str, Any]:
    """One frame's record; its Pinocchio frame id is ``index`` in the schema."""
    fields = to_jsonable(frame._asdict())
    return {"index": fields.pop("frame_id"), **fields}


def _motion_json(motion: FrameMotion, report: FrameReport) -> dict[str, Any]:
    """The frame moving with ``qdot``: twist and bias acceleration rows [v; w], dJ/dt."""
    return {
        "qdot": motion.qdot,
        "twist": motion.twist,
        "jacobian_time_variation": labelled_matrix(
            motion.jacobian_time_variation, ROW_LABELS, report.columns
        ),
        "bias_acceleration": motion.bias_acceleration,
    }


def inspect_json(result: InspectResult) -> dict[str, Any]:
    """The ``result`` block of the JSON envelope."""
    document: dict[str, Any] = {"joints": [_joint_json(j) for j in result.joints]}
    if result.tree is not None:
        document["tree"] = tree_rows(result.tree)
    if result.frames is not None:
        document["frames"] = [_frame_json(f) for f in result.frames]
    report = result.frame_report
    if report is not None:
        document["chain"] = list(report.chain)
        document["evaluations"] = [_evaluation_json(e, report) for e in report.evaluations]
    return to_jsonable(document)


def inspect_json_stream(result: InspectResult) -> dict[str, Any]:
    """:func:`inspect_json`, its ``evaluations`` written as they are computed (a JsonStream)."""
    report = result.frame_report
    if report is None:
        return inspect_json(result)
    document = inspect_json(result._replace(frame_report=report._replace(evaluations=())))
    document["evaluations"] = JsonStream(_evaluation_json(e, report) for e in report.evaluations)
    return document


def _evaluation_json(e: FrameAtConfiguration, report: FrameReport) -> dict[str, Any]:
    return {
        "label": e.label,
        "q": e.q,
        "placement": to_jsonable(e.placement),
        "jacobian": labelled_matrix(e.jacobian, ROW_LABELS, report.columns),
        **({"motion": _motion_json(e.motion, report)} if e.motion is not None else {}),
    }


def tree_rows(node: TreeNode) -> list[dict[str, Any]]:
    """The tree as a flat depth-first list of ``{link, parent_link, joint, joint_type, depth}``.

    Flat, because a nested document as deep as a long chain overflows JSON encoders and parsers.
    """
    rows: list[dict[str, Any]] = []
    stack: list[tuple[TreeNode, str | None, int]] = [(node, None, 0)]
    while stack:
        current, parent, depth = stack.pop()
        rows.append(
            {
                "link": current.link,
                "parent_link": parent,
                "joint": current.joint,
                "joint_type": current.joint_type,
                "depth": depth,
            }
        )
        stack.extend((child, current.link, depth + 1) for child in reversed(current.children))
    return rows


def _mimic_entry(j: MimicSummary, *, per_entry: bool) -> str:
    """``a = m * b + o``, the composed chain when b is itself a mimic, the status if asked."""
    text = f"{safe(j.joint)} = {number(j.multiplier)} * {safe(j.target)} + {number(j.offset)}"
    if j.honoured and j.root is not None and j.root != j.target:
        text += f" = {number(j.root_multiplier or 0.0)} * {safe(j.root)} + "
        text += number(j.root_offset or 0.0)
    if per_entry:
        text += " (honoured)" if j.honoured else f" (independent: {safe(j.reason or '')})"
    return text


def _summary(result: InspectResult, path: str, sha256: str) -> Table:
    m = result.model
    mimic = "none"
    if m.mimic_joints:
        statuses = {j.honoured for j in m.mimic_joints}
        mimic = ", ".join(_mimic_entry(j, per_entry=len(statuses) > 1) for j in m.mimic_joints)
        if len(statuses) == 1:
            mimic += (
                " (honoured)" if m.mimic_joints[0].honoured else " (treated as independent joints)"
            )
    return key_value_table(
        [
            ("robot", safe(m.name)),
            ("file", safe(path)),
            ("sha256", sha256),
            ("nq / nv", f"{m.nq} / {m.nv}"),
            ("joints / frames / links", f"{m.njoints} / {m.nframes} / {m.nlinks}"),
            ("root link", safe(m.root_link)),
            ("root joint", m.root_joint),
            ("floating base", "yes" if m.floating_base else "no"),
            ("mimic joints", mimic),
        ],
        title="Model",
    )


def _joint_table(result: InspectResult) -> Table:
    from rich.table import Table

    table = Table(title="Joints", header_style="bold")
    for column in (
        "joint",
        "type",
        "parent -> child",
        "axis",
        "lower",
        "upper",
        "effort",
        "velocity",
        "idx_q",
        "idx_v",
        "nq",
        "nv",
    ):
        table.add_column(
            column,
            justify="right"
            if column in ("lower", "upper", "effort", "velocity", "idx_q", "idx_v", "nq", "nv")
            else "left",
        )
    for j in result.joints:
        kind = j.kind if j.mimic_of is None else f"mimic of {safe(j.mimic_of)}"
        table.add_row(
            safe(j.name),
            kind,
            _ends(j, result.model.root_link),
            vector(j.axis, 3) if j.axis else "-",
            bounds(j.lower, j.configuration_labels),
            bounds(j.upper, j.configuration_labels),
            bounds(j.effort, j.velocity_labels),
            bounds(j.velocity, j.velocity_labels),
            str(j.idx_q),
            str(j.idx_v),
            str(j.nq),
            str(j.nv),
        )
    return table


UNBOUNDED = 1e300
"""Above this a bound is Pinocchio's "no limit" (it stores the largest double, 1.798e308)."""
_NORMALISED_COORDINATES = frozenset({"cos", "sin", "qx", "qy", "qz", "qw"})
"""Coordinates of a unit complex number or quaternion: their bounds (±1.01) are Pinocchio's
storage, not limits of the joint."""


def bounds(values: Sequence[float], labels: Sequence[str] = ()) -> str:
    """Limits for display: ``-`` for each unbounded or normalised coordinate, one ``-`` if all."""
    suffixes = [label.rsplit(":", 1)[-1] for label in labels]
    shown = [
        "-"
        if abs(value) >= UNBOUNDED
        or (index < len(suffixes) and suffixes[index] in _NORMALISED_COORDINATES)
        else number(value, 4)
        for index, value in enumerate(values)
    ]
    if all(item == "-" for item in shown):
        return "-"
    return ", ".join(shown)


def _ends(joint: JointInfo, root_link: str | None) -> str:
    """``parent -> child``; the root joint jacob adds (no URDF joint) holds the root link."""
    if joint.parent_link is None and joint.child_link is None and joint.joint_id == 1:
        return f"universe -> {safe(root_link or '-')}"
    return f"{safe(joint.parent_link or '-')} -> {safe(joint.child_link or '-')}"


def _tree(node: TreeNode) -> Tree:
    from rich.tree import Tree

    root = Tree(f"[bold]{safe(node.link)}[/bold]")
    stack: list[tuple[Tree, TreeNode]] = [(root, node)]
    while stack:
        branch, current = stack.pop()
        for child in current.children:
            label = (
                f"{safe(child.joint or '')} ({child.joint_type}) -> [bold]{safe(child.link)}[/bold]"
            )
            stack.append((branch.add(label), child))
    return root


TREE_GUIDE_COLUMNS = 4
"""Columns rich's tree guides take per level."""
TREE_LABEL_COLUMNS = 24
"""Columns left for a label at the deepest level; a deeper tree is printed as a flat list."""


def tree_fits(rows: list[dict[str, Any]], width: int) -> bool:
    """Whether a tree of these rows can be drawn nested in ``width`` columns.

    rich's guides take 4 columns per level and it drops what no longer fits (a 1000-deep chain
    stopped at depth ~49 of 200 columns), so a deeper tree is listed flat instead.
    """
    depth = max((row["depth"] for row in rows), default=0)
    return depth * TREE_GUIDE_COLUMNS + TREE_LABEL_COLUMNS <= width


def _flat_tree(console: Console, rows: list[dict[str, Any]]) -> None:
    """The tree depth-first, one line per link with its depth and parent (no indentation)."""
    depth = max(row["depth"] for row in rows)
    console.print(
        f"[bold]Kinematic tree[/bold]: {len(rows)} links, {depth} levels deep, too deep to "
        f"indent in {console.width} columns: listed depth-first as depth: parent -> joint "
        "(type) -> link"
    )
    console.print(f"{0:>4}: [bold]{safe(rows[0]['link'])}[/bold] (root)")
    for row in rows[1:]:
        console.print(
            f"{row['depth']:>4}: {safe(row['parent_link'])} -> {safe(row['joint'] or '')} "
            f"({row['joint_type']}) -> [bold]{safe(row['link'])}[/bold]"
        )


def _frames_table(result: InspectResult) -> Table:
    from rich.table import Table

    table = Table(title="Frames", header_style="bold")
    for column in ("index", "frame", "type", "parent joint"):
        table.add_column(column)
    for f in result.frames or ():
        table.add_row(str(f.frame_id), safe(f.name), f.kind, safe(f.parent_joint))
    return table


def _frame_report(console: Console, report: FrameReport) -> None:
    movers = safe(", ".join(report.chain)) or "nothing (fixed to the root)"
    console.print(
        f"[bold]Frame[/bold] {safe(report.frame.name)} ({report.frame.kind}, parent joint "
        f"{safe(report.frame.parent_joint)}); moved by: {movers}"
    )
    if report.frame.note:
        console.print(f"note: {safe(report.frame.note)}")
    for e in report.evaluations:
        p = e.placement
        console.print(f"\n[bold]Configuration[/bold] {safe(e.label)}: q = {vector(e.q)}")
        console.print(
            key_value_table(
                [
                    ("translation (m)", vector(p.translation)),
                    ("rpy (rad)", vector(p.rpy)),
                    ("quaternion (x, y, z, w)", vector(p.quaternion)),
                ]
            )
        )
        console.print(
            matrix_table(
                p.rotation, ("x", "y", "z"), ("x", "y", "z"), title="Rotation (world from frame)"
            )
        )
        console.print(
            matrix_table(
                e.jacobian,
                ROW_LABELS,
                report.columns,
                title=f"Jacobian ({report.reference.value})",
            )
        )
        if e.motion is not None:
            _motion(console, e.motion, report)


def _motion(console: Console, motion: FrameMotion, report: FrameReport) -> None:
    reference = report.reference.value
    console.print(
        key_value_table(
            [
                ("q̇", vector(motion.qdot)),
                (f"twist J q̇ ({reference})", vector(motion.twist)),
                (f"bias acceleration dJ/dt q̇ ({reference})", vector(motion.bias_acceleration)),
            ],
            title="Frame motion (rows vx vy vz wx wy wz)",
        )
    )
    console.print(
        matrix_table(
            motion.jacobian_time_variation,
            ROW_LABELS,
            report.columns,
            title=f"dJ/dt ({reference})",
        )
    )


def render_inspect(console: Console, result: InspectResult, path: str, sha256: str) -> None:
    """Print the inspect report as rich tables."""
    console.print(_summary(result, path, sha256))
    console.print(_joint_table(result))
    if result.tree is not None:
        rows = tree_rows(result.tree)
        if tree_fits(rows, console.width):
            console.print(_tree(result.tree))
        else:
            _flat_tree(console, rows)
    if result.frames is not None:
        console.print(_frames_table(result))
    if result.frame_report is not None:
        _frame_report(console, result.frame_report)
