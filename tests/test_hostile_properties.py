"""Mutated sample URDFs through ``jacob inspect`` in-process: exit 0, 1 or 2, never 3 or a crash.

Hypothesis takes a valid robot from ``sample_urdfs/`` and breaks it: deletes, duplicates or
renames an element, replaces an attribute value with garbage, NaN or a huge number, swaps a
joint's parent and child, truncates the bytes or inserts control characters. Whatever comes
out, jacob must answer with a documented exit code, a single error line naming the file on
failure, and strict JSON on success. Derandomized, so CI sees the same examples every run.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable
from pathlib import Path

from conftest import SAMPLES, JacobRun
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from lxml import etree

SOURCES = {path.name: path.read_bytes() for path in sorted(SAMPLES.glob("*.urdf"))}
GARBAGE = ["nan", "inf", "-inf", "1e999", "", "abc", "1 2", "0 0 0", "-1", "1e308 1e308 1e308"]
CONTROL = ["\x00", "\x01", "\x1b[31m", "\x7f", "\u202e", "\ufffe"]
SETTINGS = settings(
    max_examples=150,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)


def _elements(root: etree._Element) -> list[etree._Element]:
    return [e for e in root.iter() if isinstance(e.tag, str) and e is not root]


@st.composite
def mutated(draw: st.DrawFn) -> bytes:
    """One sample URDF with one to three mutations applied."""
    data = SOURCES[draw(st.sampled_from(sorted(SOURCES)))]
    for _ in range(draw(st.integers(1, 3))):
        data = draw(st.sampled_from(MUTATIONS))(draw, data)
    return data


def _tree_mutation(change: Callable[[st.DrawFn, etree._Element], None]) -> Callable:
    def mutate(draw: st.DrawFn, data: bytes) -> bytes:
        try:
            root = etree.fromstring(data, etree.XMLParser(resolve_entities=False))
        except etree.XMLSyntaxError:
            return data  # already broken by an earlier byte mutation
        change(draw, root)
        return etree.tostring(root)

    return mutate


def _delete(draw: st.DrawFn, root: etree._Element) -> None:
    element = draw(st.sampled_from(_elements(root)))
    element.getparent().remove(element)


def _duplicate(draw: st.DrawFn, root: etree._Element) -> None:
    from copy import deepcopy

    element = draw(st.sampled_from(_elements(root)))
    element.addnext(deepcopy(element))


def _rename(draw: st.DrawFn, root: etree._Element) -> None:
    named = [e for e in _elements(root) if "name" in e.attrib or "link" in e.attrib]
    if named:
        element = draw(st.sampled_from(named))
        key = "name" if "name" in element.attrib else "link"
        element.set(key, draw(st.sampled_from(["", "x", "[/]", "base_link", "j\u00e9", "a b"])))


def _garbage_value(draw: st.DrawFn, root: etree._Element) -> None:
    elements = [e for e in _elements(root) if e.attrib]
    element = draw(st.sampled_from(elements))
    key = draw(st.sampled_from(sorted(element.attrib)))
    element.set(key, draw(st.sampled_from(GARBAGE)))


def _swap_parent_child(draw: st.DrawFn, root: etree._Element) -> None:
    joints = root.findall("joint")
    if joints:
        joint = draw(st.sampled_from(joints))
        parent, child = joint.find("parent"), joint.find("child")
        if parent is not None and child is not None:
            parent_link, child_link = parent.get("link", ""), child.get("link", "")
            parent.set("link", child_link)
            child.set("link", parent_link)


def _truncate(draw: st.DrawFn, data: bytes) -> bytes:
    return data[: draw(st.integers(0, len(data)))]


def _insert_control(draw: st.DrawFn, data: bytes) -> bytes:
    at = draw(st.integers(0, len(data)))
    return data[:at] + draw(st.sampled_from(CONTROL)).encode("utf-8", "surrogatepass") + data[at:]


MUTATIONS = [
    _tree_mutation(_delete),
    _tree_mutation(_duplicate),
    _tree_mutation(_rename),
    _tree_mutation(_garbage_value),
    _tree_mutation(_swap_parent_child),
    _truncate,
    _insert_control,
]


def _strict_json(text: str) -> dict:
    def refuse(constant: str) -> None:
        raise ValueError(f"non-strict JSON constant {constant}")

    return json.loads(text, parse_constant=refuse)


@SETTINGS
@given(data=mutated(), as_json=st.booleans())
def test_mutated_samples_are_answered(
    data: bytes, as_json: bool, jacob: Callable[..., JacobRun], tmp_path: Path
) -> None:
    """Exit code in {0, 1, 2}; one error line naming the file; strict JSON on success."""
    path = tmp_path / "mutated.urdf"
    path.write_bytes(data)
    run = jacob(["inspect", str(path), "--tree", *(["--json"] if as_json else [])])
    assert run.code in (0, 1, 2), run.stderr
    assert "Traceback" not in run.stderr
    assert "\x1b" not in run.stdout + run.stderr
    if run.code == 0:
        if as_json:
            document = _strict_json(run.stdout)
            assert document["command"] == "inspect"
        return
    errors = [line for line in run.stderr.splitlines() if line.startswith("jacob: error: ")]
    assert len(errors) == 1, run.stderr
    assert run.stderr.splitlines()[-1] == errors[0]
    assert re.match(rf"jacob: error: {re.escape(str(path))}(:\d+)?: ", errors[0]), errors[0]
