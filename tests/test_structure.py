"""Structural validation: every rule on small inline URDFs, real robots, huge generated trees."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest
from conftest import ERD_ROBOTS, erd, hang_guard

from jacobcli.errors import ResourceLimitError, UrdfStructureError
from jacobcli.loading.limits import DEFAULT_LIMITS, InputLimits
from jacobcli.loading.structure import RULES, StructureReport, validate_structure
from jacobcli.loading.xml_strict import parse_strict

HANG_GUARD_SECONDS = hang_guard()
"""A guard against hangs and quadratic blow-ups, not a speed target (see bench/)."""

EXAMPLE_URDFS = (
    sorted(p for p in (ERD_ROBOTS or Path()).rglob("*.urdf") if p.name != "ur3.urdf")
    if ERD_ROBOTS
    else []
)
"""example-robot-data's URDFs, found through the one fixture (none: the test below fails)."""
BIG = InputLimits(max_links=100_000, max_joints=100_000, max_tree_depth=100_000)


def check(body: str, limits: InputLimits = DEFAULT_LIMITS) -> StructureReport:
    """Validate ``<robot name="r">`` + body lines; the body starts on line 2."""
    text = '<robot name="r">\n' + body.strip("\n") + "\n</robot>\n"
    return validate_structure(parse_strict(text.encode(), "r.urdf", limits), "r.urdf", limits)


def found(report: StructureReport, severity: str | None = None) -> list[tuple[str, int | None]]:
    return [
        (p.rule_id, p.line) for p in report.problems if severity is None or p.severity == severity
    ]


def only(report: StructureReport, rule_id: str):
    """The single problem with ``rule_id``."""
    matches = [p for p in report.problems if p.rule_id == rule_id]
    assert len(matches) == 1, report.problems
    return matches[0]


def revolute(name: str, parent: str, child: str, extra: str = "", limit: str | None = None) -> str:
    limit = limit if limit is not None else 'lower="-1" upper="1" effort="1" velocity="1"'
    return (
        f'<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
        f'<axis xyz="0 0 1"/><limit {limit}/>{extra}</joint>'
    )


def fixed(name: str, parent: str, child: str) -> str:
    return (
        f'<joint name="{name}" type="fixed"><parent link="{parent}"/>'
        f'<child link="{child}"/></joint>'
    )


LINKS_AB = '<link name="a"/>\n<link name="b"/>'
TWO_PARENTS = (
    LINKS_AB + '\n<link name="c"/>\n' + fixed("j1", "a", "c") + "\n" + fixed("j2", "b", "c")
)
"""Lines 2-6: links a, b, c; joints j1 (a -> c) and j2 (b -> c)."""


# -- a clean robot and the tree summary -----------------------------------------------


def test_clean_tree_has_no_problems_and_a_summary() -> None:
    report = check(
        '<link name="base"/>\n<link name="arm"/>\n<link name="left"/>\n<link name="right"/>\n'
        + revolute("shoulder", "base", "arm")
        + "\n"
        + fixed("l", "arm", "left")
        + "\n"
        + fixed("r", "arm", "right")
    )
    assert report.problems == ()
    assert report.first_error() is None
    assert report.link_names == ("base", "arm", "left", "right")
    assert report.joint_names == ("shoulder", "l", "r")
    assert report.root_link == "base"
    assert dict(report.children) == {
        "base": ("arm",),
        "arm": ("left", "right"),
        "left": (),
        "right": (),
    }
    assert dict(report.joint_links) == {
        "shoulder": ("base", "arm"),
        "l": ("arm", "left"),
        "r": ("arm", "right"),
    }
    assert report.leaf_links() == ("left", "right")


def test_single_link_robot_is_its_own_root_and_leaf() -> None:
    report = check('<link name="only"/>')
    assert report.problems == ()
    assert report.root_link == "only"
    assert report.leaf_links() == ("only",)


def test_all_problems_are_accumulated_in_line_order() -> None:
    report = check(
        '<link name="a"/>\n'
        '<link name="a"/>\n'
        '<joint name="j" type="Revolute"><parent link="a"/><child link="ghost"/></joint>\n'
        '<link name=""/>'
    )
    assert found(report) == [("J102", 3), ("J104", 4), ("J109", 4), ("J101", 5)]
    first = report.first_error()
    assert first is not None and first.rule_id == "J102"
    error = first.to_error("r.urdf")
    assert isinstance(error, UrdfStructureError)
    assert (error.rule_id, error.line, error.file) == ("J102", 3, "r.urdf")


def test_every_rule_has_a_kebab_case_name() -> None:
    assert sorted(RULES) == [f"J{n}" for n in (*range(101, 130), 144, 145)]
    assert all(name == name.lower() and " " not in name for name in RULES.values())


# -- names and duplicates -------------------------------------------------------------


@pytest.mark.parametrize(
    ("element", "subject"),
    [
        ("<link/>", None),
        ('<link name=""/>', None),
        ('<link name="   "/>', None),
        ('<link name="a&#9;b"/>', "a\tb"),
        ('<link name="a&#x7f;"/>', "a\x7f"),
        ('<joint name="" type="fixed"><parent link="a"/><child link="b"/></joint>', None),
    ],
    ids=["link-missing", "link-empty", "link-blank", "tab", "del", "joint-empty"],
)
def test_empty_or_control_character_names(element: str, subject: str | None) -> None:
    report = check(LINKS_AB + "\n" + element)
    problem = only(report, "J101")
    assert (problem.severity, problem.line, problem.subject) == ("error", 4, subject)
    assert problem.element == element[1:].split()[0].rstrip("/>")


@pytest.mark.parametrize(
    ("element", "message"),
    [
        ("<link/>", "<link> has no name attribute"),
        ('<link name=""/>', '<link> has an empty name (name="")'),
        ('<link name="   "/>', "<link> has a name of only whitespace ('   ')"),
        (
            '<link name="a&#9;b"/>',
            "link name 'a\\tb' contains the control character U+0009 (names must be printable)",
        ),
        (
            '<joint name="j&#x7f;&#x85;&#x7f;" type="fixed"/>',
            "joint name 'j\\x7f\\x85\\x7f' contains the control characters U+007F, U+0085 "
            "(names must be printable)",
        ),
    ],
    ids=["missing", "empty", "blank", "tab", "several"],
)
def test_name_messages_say_what_is_wrong(element: str, message: str) -> None:
    assert only(check(LINKS_AB + "\n" + element), "J101").message == message


def test_duplicate_link_and_joint_names() -> None:
    report = check(
        LINKS_AB
        + '\n<link name="c"/>\n<link name="b"/>\n'
        + fixed("j", "a", "b")
        + "\n"
        + fixed("j", "a", "c")
    )
    duplicate_link = only(report, "J102")
    assert (duplicate_link.line, duplicate_link.subject) == (5, "b")
    assert "first at line 3" in duplicate_link.message
    assert (only(report, "J103").line, only(report, "J103").subject) == (7, "j")
    assert report.link_names == ("a", "b", "c")


# -- tree shape ------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("joint", "fragment"),
    [
        ('<joint name="j" type="fixed"><child link="b"/></joint>', "no <parent"),
        ('<joint name="j" type="fixed"><parent link="a"/><child/></joint>', "no <child"),
        (fixed("j", "x", "b"), "'x'"),
        (fixed("j", "a", "y"), "'y'"),
    ],
    ids=["no-parent", "child-without-link", "unknown-parent", "unknown-child"],
)
def test_missing_link(joint: str, fragment: str) -> None:
    problem = only(check(LINKS_AB + "\n" + joint), "J104")
    assert (problem.line, problem.subject, problem.element) == (4, "j", "joint")
    assert fragment in problem.message


def test_multiple_parents() -> None:
    report = check(TWO_PARENTS)
    problem = only(report, "J105")
    assert (problem.line, problem.subject) == (6, "c")
    assert "'j1', 'j2'" in problem.message


def test_cycle_below_a_root() -> None:
    report = check(
        '<link name="root"/>\n'
        + LINKS_AB
        + "\n"
        + fixed("j0", "root", "a")
        + "\n"
        + fixed("j1", "a", "b")
        + "\n"
        + fixed("j2", "b", "a")
    )
    cycle = only(report, "J106")
    assert cycle.message == "kinematic cycle: 'a' -> 'b' -> 'a'"
    assert (cycle.line, cycle.subject) == (7, "j2")
    assert only(report, "J105").subject == "a"
    assert report.root_link == "root"


def test_cycle_without_a_root() -> None:
    report = check(
        LINKS_AB
        + '\n<link name="c"/>\n'
        + fixed("j1", "a", "b")
        + "\n"
        + fixed("j2", "b", "c")
        + "\n"
        + fixed("j3", "c", "a")
    )
    assert only(report, "J106").message == "kinematic cycle: 'a' -> 'b' -> 'c' -> 'a'"
    assert "no root link" in only(report, "J107").message
    assert report.root_link is None


def test_joint_connecting_a_link_to_itself() -> None:
    report = check(
        '<link name="a"/>\n<joint name="j" type="fixed"><parent link="a"/><child link="a"/></joint>'
    )
    assert only(report, "J106").message == "kinematic cycle: 'a' -> 'a'"


def test_long_cycle_message_is_shortened() -> None:
    count = 50
    links = "\n".join(f'<link name="l{i}"/>' for i in range(count))
    joints = "\n".join(
        f'<joint name="j{i}" type="fixed"><parent link="l{i}"/>'
        f'<child link="l{(i + 1) % count}"/></joint>'
        for i in range(count)
    )
    message = only(check(links + "\n" + joints), "J106").message
    assert "(50 in all)" in message
    assert len(message) < 200


def test_missing_child_link_is_reported_before_the_extra_root_it_causes() -> None:
    report = check(
        LINKS_AB + '\n<joint name="j" type="fixed"><parent link="a"/><child link="ghost"/></joint>'
    )
    assert found(report) == [("J104", 4), ("J107", 3)]
    first = report.first_error()
    assert first is not None and first.rule_id == "J104"
    assert "'ghost' is not declared" in first.message


def test_second_parent_is_reported_before_the_extra_root_it_causes() -> None:
    report = check(TWO_PARENTS)
    assert found(report) == [("J105", 6), ("J107", 3)]
    first = report.first_error()
    assert first is not None and first.rule_id == "J105"


def test_root_causes_keep_line_order_and_precede_every_symptom() -> None:
    report = check(
        '<link name="a"/>\n<link name="b"/>\n<link name="c"/>\n'
        + fixed("j1", "a", "gone")
        + "\n"
        + '<joint name="j2" type="Fixed"><parent link="a"/><child link="c"/></joint>'
    )
    assert found(report) == [("J104", 5), ("J109", 6), ("J107", 3)]


def test_multiple_roots() -> None:
    report = check(LINKS_AB + '\n<link name="c"/>')
    problem = only(report, "J107")
    assert (problem.line, problem.subject) == (3, "b")
    assert "3 root links" in problem.message
    assert report.root_link is None


def test_no_links() -> None:
    assert found(check("<material name='m'/>")) == [("J108", 1)]


# -- joint types and numbers ----------------------------------------------------------


@pytest.mark.parametrize(
    ("type_attribute", "fragment"),
    [
        ('type="Revolute"', "did you mean 'revolute'"),
        ('type="contiuous"', "did you mean 'continuous'"),
        ('type="ball"', "unknown type 'ball'"),
        ("", "has no type"),
    ],
)
def test_unknown_joint_type(type_attribute: str, fragment: str) -> None:
    joint = f'<joint name="j" {type_attribute}><parent link="a"/><child link="b"/></joint>'
    problem = only(check(LINKS_AB + "\n" + joint), "J109")
    assert problem.line == 4
    assert fragment in problem.message


@pytest.mark.parametrize(
    "kind", ["revolute", "continuous", "prismatic", "fixed", "floating", "planar"]
)
def test_every_urdf_joint_type_is_known(kind: str) -> None:
    limit = '<limit lower="0" upper="1" effort="1" velocity="1"/>'
    joint = f'<joint name="j" type="{kind}"><parent link="a"/><child link="b"/>{limit}</joint>'
    assert "J109" not in {p.rule_id for p in check(LINKS_AB + "\n" + joint).problems}


MALFORMED = [
    ('<origin xyz="1 0"/>', "xyz", "1 0"),
    ('<origin xyz="1 0 0 0"/>', "xyz", "1 0 0 0"),
    ('<origin rpy="nan 0 0"/>', "rpy", "nan 0 0"),
    ('<origin xyz=""/>', "xyz", ""),
    ('<axis xyz="inf 0 1"/>', "xyz", "inf 0 1"),
    ('<axis xyz="1,0,0"/>', "xyz", "1,0,0"),
    ('<limit lower="abc" upper="1" effort="1" velocity="1"/>', "lower", "abc"),
    ('<limit lower="0" upper="1e999" effort="1" velocity="1"/>', "upper", "1e999"),
    ('<limit lower="0" upper="1" effort="" velocity="1"/>', "effort", ""),
    ('<limit lower="0" upper="1" effort="1" velocity="1_0"/>', "velocity", "1_0"),
    ('<limit lower="0" upper="1" effort="0x10" velocity="1"/>', "effort", "0x10"),
    ('<limit lower="-Infinity" upper="1" effort="1" velocity="1"/>', "lower", "-Infinity"),
    ('<mimic joint="other" multiplier="two"/>', "multiplier", "two"),
    ('<mimic joint="other" offset="1 2"/>', "offset", "1 2"),
    ('<dynamics damping="NaN"/>', "damping", "NaN"),
    ('<dynamics friction="1.0.0"/>', "friction", "1.0.0"),
]


@pytest.mark.parametrize(("element", "attribute", "value"), MALFORMED)
def test_malformed_joint_numbers(element: str, attribute: str, value: str) -> None:
    tag = element[1:].split()[0].rstrip("/>")
    body = (
        LINKS_AB
        + '\n<link name="c"/>\n'
        + revolute("other", "a", "c")
        + '\n<joint name="j" type="revolute"><parent link="a"/><child link="b"/>\n'
        + (
            element
            if tag == "limit"
            else element + '\n<limit lower="0" upper="1" effort="1" velocity="1"/>'
        )
        + "\n</joint>"
    )
    report = check(body)
    problem = only(report, "J110")
    assert (problem.line, problem.element, problem.subject) == (7, tag, "j")
    assert f"{attribute}={value!r}" in problem.message
    assert "joint 'j'" in problem.message


@pytest.mark.parametrize(
    ("inertial", "fragment"),
    [
        (
            '<mass value="1e400"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>',
            "value='1e400'",
        ),
        ('<mass/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>', "'value'"),
        ('<mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0"/>', "'izz'"),
        ('<mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="x"/>', "izz='x'"),
        ('<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>', "no <mass>"),
        ('<mass value="1"/>', "no <inertia>"),
        (
            '<origin xyz="0 0 a"/><mass value="1"/>'
            '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>',
            "xyz='0 0 a'",
        ),
    ],
    ids=["mass-overflow", "mass-no-value", "no-izz", "izz-text", "no-mass", "no-inertia", "origin"],
)
def test_malformed_inertial_numbers(inertial: str, fragment: str) -> None:
    problem = only(check(f'<link name="a">\n<inertial>\n{inertial}\n</inertial>\n</link>'), "J110")
    assert problem.line in (3, 4)
    assert problem.subject == "a"
    assert fragment in problem.message


def test_malformed_geometry_numbers() -> None:
    report = check(
        '<link name="a">\n<visual><geometry><box size="1 1"/></geometry></visual>\n'
        '<collision><origin rpy="0 0 x"/><geometry><mesh filename="m.stl" scale="1 1 1"/>'
        "</geometry></collision>\n</link>"
    )
    assert found(report) == [("J110", 3), ("J110", 4)]


# -- axes and limits ------------------------------------------------------------------


def test_zero_axis_on_a_moving_joint_only() -> None:
    body = LINKS_AB + '\n<link name="c"/>\n'
    moving = '<joint name="m" type="continuous"><parent link="a"/><child link="b"/>\n'
    still = '<joint name="f" type="fixed"><parent link="a"/><child link="c"/>'
    report = check(
        body + moving + '<axis xyz="0 0 0"/></joint>\n' + still + '<axis xyz="0 0 0"/></joint>'
    )
    assert found(report) == [("J111", 6)]
    assert only(report, "J111").subject == "m"


@pytest.mark.parametrize(
    ("xyz", "too"),
    [("1e-300 0 0", "short"), ("0 1e-10 0", "short"), ("1e300 1e300 0", "long")],
)
def test_an_axis_pinocchio_cannot_normalise_is_a_zero_axis(xyz: str, too: str) -> None:
    """Eigen leaves |axis| < 1.5e-154 as it is and turns |axis| > 1.3e154 into zero."""
    joint = (
        f'<joint name="j" type="revolute"><parent link="a"/><child link="b"/>\n'
        f'<axis xyz="{xyz}"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>'
    )
    report = check(LINKS_AB + "\n" + joint)
    assert found(report) == [("J111", 5)]
    problem = only(report, "J111")
    assert problem.severity == "error" and f"too {too} to be a direction" in problem.message


@pytest.mark.parametrize(
    ("xyz", "warned"),
    [("0 0 2", True), ("0.6 0.8 0.1", True), ("0 0 1.0000001", False), ("0.6 0.8 0", False)],
)
def test_non_unit_axis_is_a_warning(xyz: str, warned: bool) -> None:
    joint = (
        f'<joint name="j" type="prismatic"><parent link="a"/><child link="b"/>\n'
        f'<axis xyz="{xyz}"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>'
    )
    report = check(LINKS_AB + "\n" + joint)
    assert found(report) == ([("J112", 5)] if warned else [])
    if warned:
        problem = only(report, "J112")
        assert problem.severity == "warning"
        expected = float(np.linalg.norm([float(v) for v in xyz.split()]))
        assert f"{expected:.6g}" in problem.message


@pytest.mark.parametrize(
    ("joint", "expected"),
    [
        (revolute("j", "a", "b", limit="").replace("<limit />", ""), [("J113", "error")]),
        (
            '<joint name="j" type="prismatic"><parent link="a"/><child link="b"/></joint>',
            [("J113", "error")],
        ),
        (revolute("j", "a", "b", limit='lower="-1" upper="1" velocity="1"'), [("J113", "error")]),
        (revolute("j", "a", "b", limit='lower="-1" upper="1"'), [("J113", "error")]),
        (
            '<joint name="j" type="continuous"><parent link="a"/><child link="b"/>'
            '<limit effort="1"/></joint>',
            [("J113", "error")],
        ),
        (revolute("j", "a", "b", limit='upper="1" effort="1" velocity="1"'), [("J113", "warning")]),
        (revolute("j", "a", "b", limit='effort="1" velocity="1"'), [("J113", "warning")]),
        ('<joint name="j" type="continuous"><parent link="a"/><child link="b"/></joint>', []),
    ],
    ids=[
        "revolute-no-limit",
        "prismatic-no-limit",
        "no-effort",
        "no-effort-velocity",
        "continuous-no-velocity",
        "no-lower",
        "no-bounds",
        "continuous-unlimited",
    ],
)
def test_missing_limit(joint: str, expected: list[tuple[str, str]]) -> None:
    report = check(LINKS_AB + "\n" + joint)
    assert [(p.rule_id, p.severity) for p in report.problems] == expected
    assert all(p.line == 4 for p in report.problems)


def test_missing_limit_message_names_the_element() -> None:
    joint = '<joint name="j" type="revolute"><parent link="a"/><child link="b"/></joint>'
    assert "has no <limit>" in only(check(LINKS_AB + "\n" + joint), "J113").message


@pytest.mark.parametrize(
    ("limit", "inverted"),
    [
        ('lower="1" upper="-1" effort="1" velocity="1"', True),
        ('lower="0.5" effort="1" velocity="1"', True),  # upper defaults to 0
        ('lower="1" upper="1" effort="1" velocity="1"', False),
        ('upper="-0.5" effort="1" velocity="1"', True),  # lower defaults to 0
    ],
)
def test_inverted_limits(limit: str, inverted: bool) -> None:
    report = check(LINKS_AB + "\n" + revolute("j", "a", "b", limit=limit))
    assert ("J114" in {p.rule_id for p in report.errors}) is inverted


def test_zero_effort_or_velocity_warns_on_actuated_joints_only() -> None:
    report = check(
        LINKS_AB
        + '\n<link name="c"/>\n'
        + revolute("j", "a", "b", limit='lower="-1" upper="1" effort="0" velocity="-2"')
        + "\n"
        + revolute(
            "m",
            "a",
            "c",
            limit='lower="-1" upper="1" effort="0" velocity="0"',
            extra='<mimic joint="j"/>',
        )
    )
    assert [(p.rule_id, p.severity, p.subject) for p in report.problems] == [
        ("J115", "warning", "j"),
        ("J115", "warning", "j"),
    ]
    assert "velocity limit -2" in report.problems[1].message + report.problems[0].message


# -- mimics ---------------------------------------------------------------------------


def _mimic_robot(*joints: tuple[str, str, str | None]) -> str:
    """Joints (name, type, mimicked joint or None), each with its own child link."""
    links = ['<link name="base"/>'] + [f'<link name="l_{name}"/>' for name, _, _ in joints]
    lines = []
    for name, kind, target in joints:
        mimic = "" if target is None else f'<mimic joint="{target}"/>'
        lines.append(
            f'<joint name="{name}" type="{kind}"><parent link="base"/><child link="l_{name}"/>'
            f'<limit lower="-1" upper="1" effort="1" velocity="1"/>{mimic}</joint>'
        )
    return "\n".join(links + lines)


@pytest.mark.parametrize(
    ("joints", "rule_id", "subject", "fragment"),
    [
        ((("a", "revolute", "ghost"),), "J116", "a", "undeclared joint 'ghost'"),
        ((("a", "revolute", ""),), "J116", "a", "names no joint"),
        ((("a", "revolute", "a"),), "J117", "a", "mimics itself"),
        ((("a", "fixed", None), ("b", "revolute", "a")), "J118", "b", "'fixed'"),
        ((("a", "revolute", "b"), ("b", "revolute", "a")), "J119", "a", "'a' -> 'b' -> 'a'"),
        (
            (("a", "revolute", None), ("b", "revolute", "a"), ("c", "revolute", "b")),
            "J120",
            "c",
            "itself a mimic",
        ),
    ],
    ids=["missing-target", "empty-target", "self", "fixed-target", "cycle", "mimic-of-mimic"],
)
def test_mimic_rules(joints, rule_id: str, subject: str, fragment: str) -> None:
    report = check(_mimic_robot(*joints))
    problem = only(report, rule_id)
    assert problem.subject == subject
    assert fragment in problem.message
    assert problem.element == "mimic"
    assert problem.line == 3 + len(joints) + [j[0] for j in joints].index(subject)
    assert problem.severity == ("warning" if rule_id == "J120" else "error")


def test_mimic_cycle_is_not_also_mimic_of_mimic() -> None:
    joints = (("a", "revolute", "c"), ("b", "revolute", "a"), ("c", "revolute", "b"))
    report = check(_mimic_robot(*joints))
    assert [p.rule_id for p in report.problems] == ["J119"]


# -- inertia --------------------------------------------------------------------------


def _inertial_link(mass: str, tensor: np.ndarray) -> str:
    values = dict(
        zip(
            ["ixx", "ixy", "ixz", "iyy", "iyz", "izz"],
            tensor[np.triu_indices(3)].tolist(),
            strict=True,
        )
    )
    inertia = " ".join(f'{key}="{value!r}"' for key, value in values.items())
    return (
        f'<link name="a">\n<inertial>\n<mass value="{mass}"/>\n<inertia {inertia}/>\n'
        "</inertial>\n</link>"
    )


def _rotation_x(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def test_negative_mass() -> None:
    problem = only(check(_inertial_link("-1", np.eye(3))), "J121")
    assert (problem.severity, problem.line, problem.element) == ("error", 4, "mass")


def test_zero_mass_is_not_a_structure_problem() -> None:
    """J134 judges a zero mass with the tree in view (tests/test_rules_mass.py)."""
    assert not [p for p in check(_inertial_link("0", np.eye(3))).problems if p.rule_id == "J121"]


def test_indefinite_inertia() -> None:
    # [[1, 2, 0], [2, 1, 0], [0, 0, 1]] has eigenvalues 1 - 2, 1 + 2 and 1.
    tensor = np.array([[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    problem = only(check(_inertial_link("1", tensor)), "J122")
    assert (problem.severity, problem.line, problem.subject) == ("error", 5, "a")
    assert "-1, 1, 3" in problem.message


@pytest.mark.parametrize(
    ("moments", "violates"),
    [
        ((1.0, 1.0, 3.0), True),
        ((1.0, 1.0, 2.0), False),
        ((1.0, 1.0, 2.0 + 1e-9), False),
        ((1.0, 1.0, 2.001), True),
        ((0.0, 0.0, 0.0), False),
        ((0.0, 1.0, 1.0), False),
    ],
)
def test_triangle_inequality_on_principal_moments(moments, violates: bool) -> None:
    # Rotating about x mixes y and z: diag(1, 1, 3) becomes diagonal (1, 2, 2), which would
    # pass a naive check on the diagonal; the principal moments still violate it.
    rotation = _rotation_x(np.pi / 4)
    tensor = rotation @ np.diag(moments) @ rotation.T
    report = check(_inertial_link("1", tensor))
    assert [(p.rule_id, p.severity) for p in report.problems] == (
        [("J123", "warning")] if violates else []
    )


def test_numerical_noise_around_zero_inertia_is_not_flagged() -> None:
    tensor = np.array([[1e-20, 2e-20, 0.0], [2e-20, 1e-20, 0.0], [0.0, 0.0, 0.0]])
    assert check(_inertial_link("0.001", tensor)).problems == ()


# -- suspicious values ----------------------------------------------------------------


@pytest.mark.parametrize(("xyz", "warned"), [("6 8 0.5", True), ("6 7.9 0", False)])
def test_suspicious_origin(xyz: str, warned: bool) -> None:
    joint = (
        f'<joint name="j" type="fixed"><parent link="a"/><child link="b"/>'
        f'<origin xyz="{xyz}"/></joint>'
    )
    report = check(LINKS_AB + "\n" + joint)
    assert found(report, "warning") == ([("J124", 4)] if warned else [])


@pytest.mark.parametrize(
    ("lower", "upper", "kind", "warned"),
    [
        ("-180", "180", "revolute", True),
        ("-12", "12", "revolute", False),
        ("-180", "180", "prismatic", False),
    ],
)
def test_suspicious_angle_limits(lower: str, upper: str, kind: str, warned: bool) -> None:
    joint = (
        f'<joint name="j" type="{kind}"><parent link="a"/><child link="b"/>'
        f'<limit lower="{lower}" upper="{upper}" effort="1" velocity="1"/></joint>'
    )
    assert found(check(LINKS_AB + "\n" + joint), "warning") == ([("J125", 4)] if warned else [])


# -- huge generated trees -------------------------------------------------------------


def _generated(count: int, star: bool) -> bytes:
    lines = ['<robot name="big">'] + [f'<link name="l{i}"/>' for i in range(count + 1)]
    for i in range(count):
        parent = 0 if star else i
        lines.append(
            f'<joint name="j{i}" type="revolute"><parent link="l{parent}"/>'
            f'<child link="l{i + 1}"/><axis xyz="0 0 1"/>'
            '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
        )
    return "\n".join([*lines, "</robot>"]).encode()


@pytest.fixture(scope="module")
def chain_50k() -> bytes:
    return _generated(50_000, star=False)


@pytest.fixture(scope="module")
def star_50k() -> bytes:
    return _generated(50_000, star=True)


@pytest.mark.parametrize("shape", ["chain_50k", "star_50k"])
def test_fifty_thousand_links_are_capped_by_default(shape: str, request) -> None:
    start = time.perf_counter()
    with pytest.raises(ResourceLimitError) as caught:
        parse_strict(request.getfixturevalue(shape), "big.urdf")
    assert caught.value.limit == "max_links"
    assert time.perf_counter() - start < HANG_GUARD_SECONDS


def test_fifty_thousand_link_chain_with_raised_caps(chain_50k: bytes) -> None:
    root = parse_strict(chain_50k, "big.urdf", BIG)
    start = time.perf_counter()
    report = validate_structure(root, "big.urdf", BIG)
    assert time.perf_counter() - start < HANG_GUARD_SECONDS
    assert report.problems == ()
    assert report.root_link == "l0"
    assert report.leaf_links() == ("l50000",)
    assert report.children["l49999"] == ("l50000",)
    assert len(report.joint_names) == 50_000


def test_fifty_thousand_link_chain_exceeds_tree_depth(chain_50k: bytes) -> None:
    limits = InputLimits(max_links=100_000, max_joints=100_000)
    root = parse_strict(chain_50k, "big.urdf", limits)
    start = time.perf_counter()
    with pytest.raises(ResourceLimitError) as caught:
        validate_structure(root, "big.urdf", limits)
    assert caught.value.limit == "max_tree_depth"
    assert "'l1001'" in caught.value.message
    assert caught.value.line == 1002 + 1  # <link name="l1001"> is on line 1003
    assert time.perf_counter() - start < HANG_GUARD_SECONDS


def test_tree_depth_at_the_cap_is_accepted() -> None:
    body = _generated(20, star=False).decode().split("\n", 1)[1].rsplit("\n", 1)[0]
    assert check(body, InputLimits(max_tree_depth=20)).problems == ()
    with pytest.raises(ResourceLimitError):
        check(body, InputLimits(max_tree_depth=19))


def test_fifty_thousand_link_star_with_raised_caps(star_50k: bytes) -> None:
    root = parse_strict(star_50k, "big.urdf", BIG)
    start = time.perf_counter()
    report = validate_structure(root, "big.urdf", BIG)
    assert time.perf_counter() - start < HANG_GUARD_SECONDS
    assert report.problems == ()
    assert len(report.children["l0"]) == 50_000
    assert len(report.leaf_links()) == 50_000


def test_fifty_thousand_link_cycle_is_found_iteratively() -> None:
    count = 50_000
    links = "\n".join(f'<link name="l{i}"/>' for i in range(count))
    joints = "\n".join(
        f'<joint name="j{i}" type="fixed"><parent link="l{i}"/>'
        f'<child link="l{(i + 1) % count}"/></joint>'
        for i in range(count)
    )
    start = time.perf_counter()
    report = check(links + "\n" + joints, BIG)
    assert time.perf_counter() - start < HANG_GUARD_SECONDS
    assert [p.rule_id for p in report.problems] == ["J106", "J107"]
    assert "(50000 in all)" in only(report, "J106").message


# -- example-robot-data ---------------------------------------------------------------

KNOWN_DEFECTS = {
    # Mimic targets lack the Left_/Right_ prefix their joints carry.
    "alex_psyonic_hands.urdf": {
        ("J116", f"{side}_{finger}_q2")
        for side in ("Left", "Right")
        for finger in ("index", "middle", "ring", "pinky")
    },
    # Off-diagonal ixz larger than the diagonal allows: indefinite tensors.
    "romeo_laas_small.urdf": {
        ("J122", "body"),
        ("J122", "LHipPitch_link"),
        ("J122", "RHipPitch_link"),
    },
    # Antenna inertia with ixy = 6.1e-8 > ixx, iyy: indefinite.
    **{
        name: {("J122", "base_antenna_left_link"), ("J122", "base_antenna_right_link")}
        for name in ("tiago.urdf", "tiago_dual.urdf", "tiago_no_hand.urdf")
    },
}


def test_the_example_robot_data_corpus_is_found() -> None:
    """A missing corpus fails (the parametrized tests below would be empty, not red)."""
    assert erd(".").is_dir() and len(EXAMPLE_URDFS) >= 20


@pytest.mark.parametrize("path", EXAMPLE_URDFS, ids=lambda p: p.name)
def test_example_robot_data_has_only_known_errors(path: Path) -> None:
    report = validate_structure(parse_strict(path.read_bytes(), str(path)), str(path))
    assert {(p.rule_id, p.subject) for p in report.errors} == KNOWN_DEFECTS.get(path.name, set())
    assert report.root_link is not None
    assert len(report.link_names) == len(set(report.link_names)) > 0
    assert all(p.line for p in report.problems)


@pytest.mark.parametrize("name", ["panda.urdf", "talos_reduced.urdf", "solo12.urdf", "pr2.urdf"])
def test_tree_summary_agrees_with_pinocchio(name: str) -> None:
    pin = pytest.importorskip("pinocchio")
    path = next(erd(".").rglob(name))
    root = parse_strict(path.read_bytes(), str(path))
    report = validate_structure(root, str(path))
    model = pin.buildModelFromXML(path.read_text())
    bodies = [frame.name for frame in model.frames if frame.type == pin.FrameType.BODY]
    assert set(bodies) == set(report.link_names)
    assert bodies[0] == report.root_link
    types = {joint.get("name"): joint.get("type") for joint in root.iterfind("joint")}
    moving = [joint for joint in report.joint_names if types[joint] != "fixed"]
    assert sorted(moving) == sorted(model.names[1:])
    for joint in moving:
        parent_link, child_link = report.joint_links[joint]
        body = model.frames[model.getFrameId(child_link)]
        assert model.names[body.parentJoint] == joint
        assert child_link in report.children[parent_link]


NATIVE_PARSER_REFUSES = {
    "J104": '<link name="a"/>\n<joint name="j" type="fixed"><parent link="a"/>'
    '<child link="ghost"/></joint>',
    "J109": LINKS_AB + '\n<joint name="j" type="Revolute"><parent link="a"/>'
    '<child link="b"/></joint>',
    "J110": LINKS_AB + '\n<joint name="j" type="fixed"><origin xyz="1 0"/><parent link="a"/>'
    '<child link="b"/></joint>',
    "J113": LINKS_AB + '\n<joint name="j" type="continuous"><parent link="a"/>'
    '<child link="b"/><limit effort="1"/></joint>',
    "J102": LINKS_AB + '\n<link name="a"/>\n<joint name="j" type="fixed"><parent link="a"/>'
    '<child link="b"/></joint>',
}


@pytest.mark.parametrize("rule_id", sorted(NATIVE_PARSER_REFUSES))
def test_errors_that_the_native_urdf_parser_also_refuses(rule_id: str) -> None:
    pin = pytest.importorskip("pinocchio")
    body = NATIVE_PARSER_REFUSES[rule_id]
    assert [p.rule_id for p in check(body).errors] == [rule_id]
    with pytest.raises(ValueError):
        pin.buildModelFromXML('<robot name="r">\n' + body + "\n</robot>")


def test_a_second_copy_of_a_joint_element_is_a_warning() -> None:
    joint = (
        '<joint name="j" type="revolute"><parent link="a"/><child link="b"/>\n'
        '<origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>\n'
        '<origin xyz="0 0 0.35"/><limit lower="0" upper="1" effort="1" velocity="1"/>\n'
        '<limit lower="0" upper="2" effort="1" velocity="1"/><dynamics damping="1"/>'
        '<dynamics damping="2"/></joint>'
    )
    report = check(LINKS_AB + "\n" + joint)
    assert found(report) == [("J126", 6), ("J126", 7)]
    origin = report.problems[0]
    assert origin.severity == "warning"
    assert "second <origin> (the first is at line 5)" in origin.message
