"""The kinematic tree as a graph: Graphviz DOT and Mermaid text (``jacob inspect --format``).

Links are nodes and joints are edges labelled with their type and axis; a mimic joint is a
dashed edge from its child link to its target joint's child link. The rank direction follows
the tree's shape (:func:`rank_direction`): a tree with more leaves than levels is laid out left
to right, so siblings stack as lines; a deep chain reads top to bottom. ``jacob report``
draws the same :class:`TreeGraph` as SVG.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping, Sequence
from typing import Any, NamedTuple

from jacobcli.output.text import one_line

HIGHLIGHT = "#d62728"
"""Colour of the joints that move the chosen frame."""
_AXES = {(1, 0, 0): "x", (0, 1, 0): "y", (0, 0, 1): "z"}
AXIS_TYPES = ("revolute", "continuous", "prismatic")


class GraphEdge(NamedTuple):
    """A joint: parent and child node indices, name, URDF type, axis label, highlighted."""

    parent: int
    child: int
    joint: str
    joint_type: str
    axis: str
    highlighted: bool


class MimicEdge(NamedTuple):
    """A mimic joint's child node linked to its target joint's child node."""

    source: int
    target: int
    joint: str
    target_joint: str
    multiplier: float
    offset: float


class TreeGraph(NamedTuple):
    """Nodes (link names, depth-first from the root), joint edges, mimic links, layout."""

    name: str
    links: tuple[str, ...]
    depths: tuple[int, ...]
    edges: tuple[GraphEdge, ...]
    mimics: tuple[MimicEdge, ...]
    direction: str
    frame_node: int | None = None
    """The node of the chosen frame's link (drawn filled), when the frame is a link."""

    @property
    def leaves(self) -> int:
        """Links with no child joint."""
        parents = {e.parent for e in self.edges}
        return sum(1 for i in range(len(self.links)) if i not in parents)


def axis_label(axis: Sequence[float]) -> str:
    """``+z``/``-x`` for a coordinate axis, else the rounded unit vector ``(0.707, 0, 0.707)``."""
    norm = math.sqrt(sum(float(a) * float(a) for a in axis))
    if norm == 0 or not math.isfinite(norm):
        return "(" + ", ".join(f"{float(a):.3g}" for a in axis) + ")"
    unit = [float(a) / norm for a in axis]
    for key, name in _AXES.items():
        for sign, mark in ((1.0, "+"), (-1.0, "-")):
            if all(abs(u - sign * k) < 1e-9 for u, k in zip(unit, key, strict=True)):
                return mark + name
    return "(" + ", ".join(f"{u:.3g}" for u in unit) + ")"


def rank_direction(depth: int, leaves: int) -> str:
    """``LR`` for a tree with more leaves than levels (wide), ``TB`` for a deep one."""
    return "LR" if leaves > depth else "TB"


def tree_graph(
    name: str,
    rows: Sequence[Mapping[str, Any]],
    joints: Iterable[Any],
    highlighted: Iterable[str] = (),
    frame_link: str | None = None,
) -> TreeGraph:
    """The graph of ``inspect``'s tree rows (see ``tree_rows``) and the URDF ``joints``.

    ``joints`` are :class:`~jacobcli.loading.description.UrdfJoint` records (type, axis,
    mimic); ``highlighted`` names the joints drawn in :data:`HIGHLIGHT` (a frame's chain) and
    ``frame_link`` the link drawn filled (the frame itself).
    """
    by_name = {j.name: j for j in joints}
    marked = set(highlighted)
    index: dict[str, int] = {}
    links: list[str] = []
    depths: list[int] = []
    edges: list[GraphEdge] = []
    child_of_joint: dict[str, int] = {}
    for row in rows:
        index[row["link"]] = len(links)
        links.append(str(row["link"]))
        depths.append(int(row["depth"]))
        if row["parent_link"] is None or row["joint"] is None:
            continue
        joint = by_name.get(row["joint"])
        kind = str(row["joint_type"] or (joint.type if joint else "?"))
        axis = axis_label(joint.axis) if joint is not None and kind in AXIS_TYPES else ""
        child = index[row["link"]]
        child_of_joint[row["joint"]] = child
        edges.append(
            GraphEdge(
                index[row["parent_link"]], child, row["joint"], kind, axis, row["joint"] in marked
            )
        )
    mimics = []
    for edge in edges:
        joint = by_name.get(edge.joint)
        mimic = getattr(joint, "mimic", None)
        if mimic is not None and mimic.joint in child_of_joint:
            mimics.append(
                MimicEdge(
                    edge.child,
                    child_of_joint[mimic.joint],
                    edge.joint,
                    mimic.joint,
                    float(mimic.multiplier),
                    float(mimic.offset),
                )
            )
    graph = TreeGraph(
        name,
        tuple(links),
        tuple(depths),
        tuple(edges),
        tuple(mimics),
        "TB",
        index.get(frame_link) if frame_link is not None else None,
    )
    return graph._replace(direction=rank_direction(max(depths, default=0), graph.leaves))


def edge_label(edge: GraphEdge) -> tuple[str, str]:
    """The two lines of a joint edge's label: its name, and type with axis."""
    return edge.joint, f"{edge.joint_type} {edge.axis}".strip()


def mimic_label(mimic: MimicEdge) -> str:
    """``mimic: right = 1 * left + 0``."""
    return f"mimic: {mimic.joint} = {mimic.multiplier:g} * {mimic.target_joint} + {mimic.offset:g}"


# ----- Graphviz DOT ----------------------------------------------------------------------------
def _dot_string(*lines: str) -> str:
    """A DOT double-quoted string showing each of ``lines`` literally on a line of its own
    (a newline inside a name is the visible ``\\n`` of :func:`~jacobcli.output.text.one_line`)."""
    cleaned = (one_line(line).replace("\\", "\\\\").replace('"', '\\"') for line in lines)
    return '"' + "\\n".join(cleaned) + '"'


def to_dot(graph: TreeGraph) -> str:
    """The graph as a Graphviz ``digraph`` (mimic edges dashed, not constraining the ranks)."""
    lines = [
        f"digraph {_dot_string(graph.name)} {{",
        f'  graph [rankdir={graph.direction}, fontname="Helvetica"];',
        '  node [shape=box, style=rounded, fontname="Helvetica"];',
        '  edge [fontname="Helvetica", fontsize=10];',
    ]
    on_chain = {e.child for e in graph.edges if e.highlighted}
    on_chain |= {e.parent for e in graph.edges if e.highlighted}
    for i, link in enumerate(graph.links):
        extra = f', color="{HIGHLIGHT}", penwidth=2' if i in on_chain else ""
        if i == graph.frame_node:
            extra += ', style="rounded,filled", fillcolor="#fde0e0"'
        lines.append(f"  n{i} [label={_dot_string(link)}{extra}];")
    for edge in graph.edges:
        name, kind = edge_label(edge)
        extra = f', color="{HIGHLIGHT}", penwidth=2.5' if edge.highlighted else ""
        label = _dot_string(name, kind)
        lines.append(f"  n{edge.parent} -> n{edge.child} [label={label}{extra}];")
    for mimic in graph.mimics:
        lines.append(
            f"  n{mimic.source} -> n{mimic.target} [style=dashed, constraint=false, "
            f'color="#1f77b4", label={_dot_string(mimic_label(mimic))}];'
        )
    lines.append("}")
    return "\n".join(lines) + "\n"


# ----- Mermaid ---------------------------------------------------------------------------------
_MERMAID_ENTITIES = {"#": "#35;", '"': "#quot;", "<": "#lt;", ">": "#gt;", "|": "#124;"}
_MERMAID_SPECIAL = re.compile(r'[#"<>|`]')


def _mermaid_text(text: str) -> str:
    """``text`` for a quoted Mermaid label on one line: entity codes for ``# " < > | ```."""
    cleaned = one_line(text)
    return _MERMAID_SPECIAL.sub(lambda m: _MERMAID_ENTITIES.get(m.group(), "#96;"), cleaned)


def to_mermaid(graph: TreeGraph) -> str:
    """The graph as a Mermaid ``flowchart`` (mimic edges dashed ``-.->``, the chain coloured)."""
    lines = [f"flowchart {graph.direction}"]
    for i, link in enumerate(graph.links):
        lines.append(f'  n{i}["{_mermaid_text(link)}"]')
    styled = []
    for number, edge in enumerate(graph.edges):
        name, kind = edge_label(edge)
        label = f"{_mermaid_text(name)}<br/>{_mermaid_text(kind)}"
        lines.append(f'  n{edge.parent} -->|"{label}"| n{edge.child}')
        if edge.highlighted:
            styled.append(str(number))
    for mimic in graph.mimics:
        lines.append(
            f'  n{mimic.source} -.->|"{_mermaid_text(mimic_label(mimic))}"| n{mimic.target}'
        )
    if graph.frame_node is not None:
        lines.append(f"  style n{graph.frame_node} fill:#fde0e0,stroke:{HIGHLIGHT}")
    if styled:
        lines.append(f"  linkStyle {','.join(styled)} stroke:{HIGHLIGHT},stroke-width:3px")
    return "\n".join(lines) + "\n"
