"""The kinematic tree as SVG: the graph of ``jacob inspect --format dot``, laid out here.

A tidy layered layout: leaves take consecutive slots, a parent sits midway between its first
and last child, depth grows left to right (``LR``) or top to bottom (``TB``) as
:func:`jacobcli.output.tree_graph.rank_direction` chooses. Edges carry ``data-joint`` and
nodes ``data-link``, so the page can highlight any frame's chain.
"""

from __future__ import annotations

from jacobcli.output.text import html_text as escape
from jacobcli.output.tree_graph import GraphEdge, TreeGraph, edge_label, mimic_label

CHAR = 6.6
"""Approximate width of one character at the node font size (px)."""
SMALL_CHAR = 5.8
NODE_H = 22
ROW = 40
"""Distance between sibling slots across the depth direction (px)."""


def _node_width(name: str) -> float:
    return 16 + CHAR * len(name)


def _slots(graph: TreeGraph) -> list[float]:
    """Each node's position across the depth direction (leaves 0, 1, 2...; parents between)."""
    children: dict[int, list[int]] = {}
    for edge in graph.edges:
        children.setdefault(edge.parent, []).append(edge.child)
    slot = [0.0] * len(graph.links)
    order: list[int] = []
    stack = [0] if graph.links else []
    while stack:  # depth-first, iteratively (a 1000-deep chain is fine)
        node = stack.pop()
        order.append(node)
        stack.extend(reversed(children.get(node, [])))
    next_leaf = 0.0
    for node in order:
        if node not in children:
            slot[node] = next_leaf
            next_leaf += 1
    for node in reversed(order):
        if node in children:
            kids = children[node]
            slot[node] = (slot[kids[0]] + slot[kids[-1]]) / 2
    return slot


def _depth_offsets(graph: TreeGraph) -> list[float]:
    """Start of each depth level along the depth direction (room for nodes and edge labels)."""
    levels = max(graph.depths, default=0) + 1
    if graph.direction == "TB":
        return [20 + level * 74.0 for level in range(levels)]
    node_w = [0.0] * levels
    label_w = [0.0] * levels
    for i, name in enumerate(graph.links):
        node_w[graph.depths[i]] = max(node_w[graph.depths[i]], _node_width(name))
    for edge in graph.edges:
        text = max(edge_label(edge), key=len)
        depth = graph.depths[edge.child]
        label_w[depth] = max(label_w[depth], 12 + SMALL_CHAR * len(text))
    offsets, position = [], 10.0
    for level in range(levels):
        position += label_w[level]
        offsets.append(position)
        position += node_w[level] + 10
    return offsets


def tree_svg(graph: TreeGraph) -> str:
    """The whole tree as one ``<svg class="tree">`` (scrolls in its container when large)."""
    slots, offsets = _slots(graph), _depth_offsets(graph)
    widest = max((_node_width(n) for n in graph.links), default=40)
    across = widest + 24 if graph.direction == "TB" else ROW
    centres = []
    for i, name in enumerate(graph.links):
        along = offsets[graph.depths[i]]
        side = 20 + slots[i] * across
        if graph.direction == "TB":
            centres.append((side + widest / 2, along + NODE_H / 2))
        else:
            centres.append((along + _node_width(name) / 2, side + NODE_H / 2))
    width = (
        max(
            (x + _node_width(n) / 2 for (x, _), n in zip(centres, graph.links, strict=True)),
            default=100,
        )
        + 20
    )
    height = max((y for _, y in centres), default=40) + NODE_H + 20
    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" class="tree" data-direction="{graph.direction}" '
        f'width="{width:.0f}" height="{height:.0f}" viewBox="0 0 {width:.0f} {height:.0f}" '
        'font-family="system-ui, sans-serif">',
        f"<title>kinematic tree of {escape(graph.name)}</title>",
    ]
    for edge in graph.edges:
        parts.append(_edge(graph, edge, centres))
    for mimic in graph.mimics:
        (x0, y0), (x1, y1) = centres[mimic.source], centres[mimic.target]
        bend = 60 if graph.direction == "LR" else 0
        lift = 0 if graph.direction == "LR" else 40
        parts.append(
            f'<path class="mimic" d="M{x0:.1f},{y0:.1f} C{x0 + bend:.1f},{y0 + lift:.1f} '
            f'{x1 + bend:.1f},{y1 + lift:.1f} {x1:.1f},{y1:.1f}" fill="none" stroke="#1f77b4" '
            f'stroke-dasharray="5 4" marker-end="url(#arrow)"><title>{escape(mimic_label(mimic))}'
            "</title></path>"
        )
    for i, name in enumerate(graph.links):
        x, y = centres[i]
        w = _node_width(name)
        parts.append(
            f'<g class="node" data-link="{escape(name)}"><rect x="{x - w / 2:.1f}" '
            f'y="{y - NODE_H / 2:.1f}" width="{w:.1f}" height="{NODE_H}" rx="6"/>'
            f'<text x="{x:.1f}" y="{y + 4:.1f}" text-anchor="middle" font-size="11">'
            f"{escape(name)}</text></g>"
        )
    parts.append(
        '<defs><marker id="arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" '
        'markerHeight="7" orient="auto"><path d="M0,0 L10,5 L0,10 z" fill="#1f77b4"/></marker>'
        "</defs></svg>"
    )
    return "".join(parts)


def _edge(graph: TreeGraph, edge: GraphEdge, centres: list[tuple[float, float]]) -> str:
    """A joint: a curve from parent to child, its name and type beside the child end."""
    (px, py), (cx, cy) = centres[edge.parent], centres[edge.child]
    name, kind = edge_label(edge)
    if graph.direction == "LR":
        x0 = px + _node_width(graph.links[edge.parent]) / 2
        x1 = cx - _node_width(graph.links[edge.child]) / 2
        mid = (x0 + x1) / 2
        path = f"M{x0:.1f},{py:.1f} C{mid:.1f},{py:.1f} {mid:.1f},{cy:.1f} {x1:.1f},{cy:.1f}"
        lx, anchor, ly = x1 - 4, "end", cy - 4
    else:
        y0, y1 = py + NODE_H / 2, cy - NODE_H / 2
        mid = (y0 + y1) / 2
        path = f"M{px:.1f},{y0:.1f} C{px:.1f},{mid:.1f} {cx:.1f},{mid:.1f} {cx:.1f},{y1:.1f}"
        lx, anchor, ly = cx + 4, "start", y1 - 18
    return (
        f'<g class="edge {escape(edge.joint_type)}" data-joint="{escape(edge.joint)}">'
        f'<path d="{path}" fill="none"/>'
        f'<text x="{lx:.1f}" y="{ly:.1f}" text-anchor="{anchor}" font-size="10">{escape(name)}'
        f'</text><text class="kind" x="{lx:.1f}" y="{ly + 14:.1f}" text-anchor="{anchor}" '
        f'font-size="9">{escape(kind)}</text></g>'
    )
