"""``jacob inspect --format dot|mermaid``: the kinematic tree as a graph other tools read.

Each output is read back by a strict parser of the subset jacob writes (any other statement,
an unterminated string or an edge to an undeclared node fails), and the graph read back must
be the tree: one node per link, one edge per joint, names exact, mimic edges dashed.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import NamedTuple

import pytest
from conftest import ERD_ROBOTS, SAMPLES, erd, run_jacob

from jacobcli.output.tree_graph import axis_label, rank_direction


class Graph(NamedTuple):
    """A parsed graph: node labels by id, edges (source, target, attributes), its direction."""

    direction: str
    nodes: dict[str, dict[str, str]]
    edges: list[tuple[str, str, dict[str, str]]]


# ----- a strict DOT reader ---------------------------------------------------------------------
_DOT_TOKEN = re.compile(
    r'\s*(?:("(?:[^"\\]|\\.)*")|(->|[{}\[\]=;,])|([A-Za-z_][A-Za-z0-9_]*|\d+(?:\.\d+)?))', re.S
)


def _dot_tokens(text: str) -> list[str]:
    tokens, position = [], 0
    while position < len(text):
        if not text[position:].strip():
            break
        match = _DOT_TOKEN.match(text, position)
        assert match, f"DOT: cannot read {text[position : position + 40]!r}"
        tokens.append(next(group for group in match.groups() if group is not None))
        position = match.end()
    return tokens


def _dot_value(token: str) -> str:
    if token.startswith('"'):
        body = token[1:-1]
        return re.sub(r"\\(.)", lambda m: {"n": "\n"}.get(m.group(1), m.group(1)), body)
    return token


def parse_dot(text: str) -> Graph:
    """Read ``digraph ID { ... }`` with node, edge and default-attribute statements only."""
    tokens = _dot_tokens(text)
    assert tokens[0] == "digraph" and tokens[2] == "{" and tokens[-1] == "}", tokens[:3]
    body, i = tokens[3:-1], 0
    nodes: dict[str, dict[str, str]] = {}
    edges: list[tuple[str, str, dict[str, str]]] = []
    defaults: dict[str, dict[str, str]] = {}

    def attributes() -> dict[str, str]:
        nonlocal i
        found: dict[str, str] = {}
        if i < len(body) and body[i] == "[":
            i += 1
            while body[i] != "]":
                key, equals, value = body[i], body[i + 1], body[i + 2]
                assert equals == "=" and re.fullmatch(r"[a-z]+", key), body[i : i + 3]
                found[key] = _dot_value(value)
                i += 3
                if body[i] == ",":
                    i += 1
            i += 1
        return found

    while i < len(body):
        head = body[i]
        i += 1
        if head in ("graph", "node", "edge"):
            defaults[head] = attributes()
        elif i < len(body) and body[i] == "->":
            target = body[i + 1]
            i += 2
            assert head in nodes and target in nodes, (
                f"edge {head} -> {target} to an undeclared node"
            )
            edges.append((head, target, attributes()))
        else:
            assert re.fullmatch(r"n\d+", head), head
            nodes[head] = attributes()
        assert body[i] == ";", f"DOT: expected ';' after {head}, got {body[i]!r}"
        i += 1
    return Graph(defaults["graph"]["rankdir"], nodes, edges)


# ----- a strict Mermaid reader -----------------------------------------------------------------
_ENTITY = re.compile(r"#(\d+|quot|lt|gt);")
_NAMED = {"quot": '"', "lt": "<", "gt": ">"}


def _mermaid_value(text: str) -> str:
    assert '"' not in text and "\n" not in text
    return _ENTITY.sub(lambda m: _NAMED.get(m.group(1)) or chr(int(m.group(1))), text)


def parse_mermaid(text: str) -> Graph:
    """Read ``flowchart LR|TB`` with node, edge (``-->``, ``-.->``) and style lines only."""
    lines = text.splitlines()
    direction = re.fullmatch(r"flowchart (LR|TB)", lines[0])
    assert direction, lines[0]
    nodes: dict[str, dict[str, str]] = {}
    edges: list[tuple[str, str, dict[str, str]]] = []
    for line in lines[1:]:
        if node := re.fullmatch(r'  (n\d+)\["([^"]*)"\]', line):
            nodes[node.group(1)] = {"label": _mermaid_value(node.group(2))}
        elif edge := re.fullmatch(r'  (n\d+) (-->|-\.->)\|"([^"]*)"\| (n\d+)', line):
            source, arrow, label, target = edge.groups()
            assert source in nodes and target in nodes, line
            style = "dashed" if arrow == "-.->" else "solid"
            label = "\n".join(_mermaid_value(part) for part in label.split("<br/>"))
            edges.append((source, target, {"label": label, "style": style}))
        elif style := re.fullmatch(
            r"  linkStyle ([\d,]+) stroke:#[0-9a-f]{6},stroke-width:3px", line
        ):
            for number in style.group(1).split(","):
                edges[int(number)][2]["color"] = "highlight"
        else:
            assert re.fullmatch(r"  style n\d+ fill:#[0-9a-f]{6},stroke:#[0-9a-f]{6}", line), line
    return Graph(direction.group(1), nodes, edges)


PARSERS = {"dot": parse_dot, "mermaid": parse_mermaid}
HIGHLIGHTED = ("#d62728", "highlight")
"""How each reader shows a highlighted edge: DOT's colour, the Mermaid reader's mark."""


def graph_of(path: Path | str, fmt: str, *args: str) -> Graph:
    done = run_jacob(["inspect", str(path), "--format", fmt, *args])
    assert done.code == 0, done.stderr
    return PARSERS[fmt](done.stdout)


def _tree(path: Path | str) -> list[dict]:
    done = run_jacob(["inspect", str(path), "--tree", "--json"])
    assert done.code == 0, done.stderr
    return done.json()["result"]["tree"]


def assert_is_the_tree(graph: Graph, rows: list[dict]) -> None:
    """One node per link (labels exact), one solid edge per joint, parent to child."""
    label_of = {node: attrs["label"] for node, attrs in graph.nodes.items()}
    assert sorted(label_of.values()) == sorted(row["link"] for row in rows)
    solid = [(label_of[a], label_of[b], attrs) for a, b, attrs in graph.edges]
    solid = [edge for edge in solid if edge[2].get("style") != "dashed"]
    expected = {(row["parent_link"], row["link"]) for row in rows if row["parent_link"]}
    assert {(a, b) for a, b, _ in solid} == expected and len(solid) == len(expected)
    joints = {row["link"]: row for row in rows}
    for _, child, attrs in solid:
        name, kind = attrs["label"].split("\n")
        assert name == joints[child]["joint"]
        assert kind.split()[0] == joints[child]["joint_type"]


@pytest.mark.parametrize("fmt", ["dot", "mermaid"])
def test_mimic_joint_is_a_dashed_edge_to_its_target_and_the_chain_is_highlighted(fmt: str) -> None:
    path = SAMPLES / "gripper_mimic.urdf"
    graph = graph_of(path, fmt, "-f", "tcp")
    assert_is_the_tree(graph, _tree(path))
    label_of = {node: attrs["label"] for node, attrs in graph.nodes.items()}
    dashed = [
        (label_of[a], label_of[b], e) for a, b, e in graph.edges if e.get("style") == "dashed"
    ]
    assert len(dashed) == 1
    source, target, attrs = dashed[0]
    assert (source, target) == ("right_finger", "left_finger")
    assert "right_finger_joint = 1 * left_finger_joint + 0" in attrs["label"]
    highlighted = sorted(
        e["label"].split("\n")[0] for _, _, e in graph.edges if e.get("color") in HIGHLIGHTED
    )
    assert highlighted == ["pitch_joint", "yaw_joint"]  # tcp_joint is fixed: no column
    lines = [e["label"].split("\n") for _, _, e in graph.edges if e.get("style") != "dashed"]
    kinds = dict(lines)
    assert kinds["yaw_joint"] == "revolute +z" and kinds["right_finger_joint"] == "prismatic -y"
    assert kinds["tcp_joint"] == "fixed"


def test_axis_labels() -> None:
    assert axis_label((0, 0, 1)) == "+z" and axis_label((0, -2, 0)) == "-y"
    assert axis_label((1, 0, 1)) == "(0.707, 0, 0.707)"
    assert axis_label((0, 0, 0)) == "(0, 0, 0)"


def test_rank_direction_follows_the_shape_of_the_tree() -> None:
    assert rank_direction(depth=7, leaves=1) == "TB"
    assert rank_direction(depth=3, leaves=12) == "LR"
    assert graph_of(SAMPLES / "arm7.urdf", "dot").direction == "TB"  # a chain
    tiago = erd("tiago_description/robots/tiago_dual.urdf")
    rows = _tree(tiago)
    depth = max(row["depth"] for row in rows)
    leaves = len({r["link"] for r in rows} - {r["parent_link"] for r in rows})
    assert leaves > depth  # 37 leaves, fewer levels: wide
    assert graph_of(tiago, "dot").direction == "LR"
    assert graph_of(tiago, "mermaid").direction == "LR"


HOSTILE = """<?xml version="1.0"?>
<robot name="quote&quot;robot">
  <link name="base &quot;b&quot; \\ &lt;x&gt; #1 | `t`"/>
  <link name="tip;end"/>
  <joint name="j&quot;1\\n{x}" type="revolute">
    <parent link="base &quot;b&quot; \\ &lt;x&gt; #1 | `t`"/><child link="tip;end"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
"""


@pytest.mark.parametrize("fmt", ["dot", "mermaid"])
def test_names_with_quotes_backslashes_and_markup_round_trip(fmt: str, tmp_path: Path) -> None:
    path = tmp_path / "hostile.urdf"
    path.write_text(HOSTILE, encoding="utf-8")
    graph = graph_of(path, fmt)
    labels = {attrs["label"] for attrs in graph.nodes.values()}
    assert labels == {'base "b" \\ <x> #1 | `t`', "tip;end"}
    (edge,) = graph.edges
    assert edge[2]["label"] == 'j"1\\n{x}\nrevolute +z'  # a backslash-n is not a new line


@pytest.mark.slow
@pytest.mark.parametrize("fmt", ["dot", "mermaid"])
def test_every_example_robot_data_robot_gives_a_valid_graph_of_its_tree(fmt: str) -> None:
    assert ERD_ROBOTS is not None, "example-robot-data is not installed"
    parsed = 0
    for path in sorted(ERD_ROBOTS.rglob("*.urdf")):
        done = run_jacob(["inspect", str(path), "--format", fmt])
        if done.code == 2:  # refused input (an unnamed robot): one error line, no graph
            assert done.stdout == "" and done.stderr.startswith("jacob: error:"), path
            continue
        assert done.code == 0, (path, done.stderr)
        assert_is_the_tree(PARSERS[fmt](done.stdout), _tree(path))
        parsed += 1
    assert parsed >= 60
