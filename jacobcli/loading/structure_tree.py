"""Tree checks: multiple parents (J105), cycles (J106), roots (J107), no links (J108), depth.

Everything here is iterative, so chains and stars of tens of thousands of links are checked
in linear time.
"""

from __future__ import annotations

from collections.abc import Mapping

from lxml import etree

from jacobcli.errors import ResourceLimitError
from jacobcli.loading.structure_pass import ValidationPass, show_cycle
from jacobcli.severity import Severity


def check_tree(state: ValidationPass, link_elements: list[etree._Element]) -> dict[str, list[str]]:
    """Check the tree formed by ``state.edges``; return each link's child links.

    Sets ``state.root_link`` when there is exactly one root.

    Raises:
        ResourceLimitError: A link lies deeper than ``state.limits.max_tree_depth`` joints.
    """
    children: dict[str, list[str]] = {name: [] for name in state.links}
    adjacency: dict[str, list[tuple[str, etree._Element]]] = {name: [] for name in state.links}
    parents: dict[str, list[etree._Element]] = {}
    for parent, child, joint in state.edges:
        children[parent].append(child)
        adjacency[parent].append((child, joint))
        parents.setdefault(child, []).append(joint)
    if not link_elements:
        state.error("J108", state.root, f"robot '{state.root.get('name')}' has no <link>")
        return children
    for child, joints in parents.items():
        if len(joints) > 1:
            names = ", ".join(f"'{j.get('name')}'" for j in joints)
            message = f"link '{child}' is the child of several joints: {names}"
            state.add("J105", Severity.ERROR, joints[1], message, child)
    roots = [name for name in state.links if name not in state.named_children]
    if not roots:
        message = "no root link: every link is the child of a joint"
        state.error("J107", link_elements[0], message)
    elif len(roots) > 1:
        shown = ", ".join(f"'{r}'" for r in roots[:6]) + (", ..." if len(roots) > 6 else "")
        message = f"{len(roots)} root links (links that are no joint's child): {shown}"
        state.add("J107", Severity.ERROR, state.links[roots[1]], message, roots[1])
    else:
        state.root_link = roots[0]
    for cycle, joint in graph_cycles(state.links, adjacency):
        message = "kinematic cycle: " + show_cycle(cycle)
        state.add("J106", Severity.ERROR, joint, message, joint.get("name"))
    _check_depth(state, roots, children)
    return children


def _check_depth(state: ValidationPass, roots: list[str], children: dict[str, list[str]]) -> None:
    """Breadth-first from the roots; raise when a link lies too many joints deep."""
    limit = state.limits.max_tree_depth
    depth = dict.fromkeys(roots, 0)
    frontier = list(roots)
    while frontier:
        following = []
        for link in frontier:
            for child in children[link]:
                if child not in depth:
                    depth[child] = depth[link] + 1
                    following.append(child)
        frontier = following
        if frontier and depth[frontier[0]] > limit:
            deepest = frontier[0]
            message = f"kinematic tree deeper than {limit} joints (at link '{deepest}')"
            line = state.links[deepest].sourceline
            raise ResourceLimitError("max_tree_depth", message, file=state.file, line=line)


def graph_cycles(
    nodes: Mapping[str, object], adjacency: Mapping[str, list[tuple[str, etree._Element]]]
) -> list[tuple[list[str], etree._Element]]:
    """One cycle per back edge of an iterative depth-first search, each node set once.

    Returns ``(links in the cycle, joint closing it)`` pairs.
    """
    colour: dict[str, int] = {}  # 1: on the stack, 2: finished
    found: list[tuple[list[str], etree._Element]] = []
    reported: set[frozenset[str]] = set()
    for start in nodes:
        if start in colour:
            continue
        colour[start] = 1
        path, position = [start], {start: 0}
        pending = [iter(adjacency[start])]
        while pending:
            step = next(pending[-1], None)
            if step is None:
                pending.pop()
                finished = path.pop()
                del position[finished]
                colour[finished] = 2
                continue
            child, joint = step
            if colour.get(child) == 1:
                cycle = path[position[child] :]
                if frozenset(cycle) not in reported:
                    reported.add(frozenset(cycle))
                    found.append((cycle, joint))
            elif child not in colour:
                colour[child] = 1
                position[child] = len(path)
                path.append(child)
                pending.append(iter(adjacency[child]))
    return found
