"""--override: parsing and validation, in-place text edits that keep every line, the edited
values seen by the model (closed forms on the vertical 2R arm, independent kinematics), every
command, diff against the overridden self, and the file left untouched."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import SAMPLES, validate_output
from independent_kinematics import IndependentKinematics

from jacobcli.commands.torque import torque_at
from jacobcli.errors import UsageError
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_description, load_robot
from jacobcli.loading.overrides import parse_override, parse_overrides
from jacobcli.loading.xml_strict import parse_strict

G = 9.81
VERTICAL = SAMPLES / "vertical_2r.urdf"


def robot_with(path, *specs):
    return load_robot(LoadOptions(location=str(path), overrides=parse_overrides(specs)))


def test_parse_override_forms() -> None:
    assert parse_override("joint2.effort=50") == ("joint2", "effort", (50.0,), "joint2.effort=50")
    assert parse_override("arm.link.1.mass = 2.5").name == "arm.link.1"  # dots in names
    assert parse_override("j.axis=0,0,-1").values == (0.0, 0.0, -1.0)
    assert parse_override("l.com=0.1 0 0.2").values == (0.1, 0.0, 0.2)
    assert parse_override("j.LOWER=-1").field == "lower"
    for bad, words in [
        ("joint2effort=50", "NAME.FIELD=VALUE"),
        ("joint2.effort", "NAME.FIELD=VALUE"),
        ("joint2.torque=5", "unknown field 'torque'"),
        ("joint2.effort=abc", "must be a number"),
        ("joint2.effort=nan", "must be a number"),
        ("joint2.lower=inf", "must be a number"),
        ("joint2.axis=0,1", "three numbers"),
        ("joint2.axis=0,0,0", "must not be zero"),
        ("link1.mass=0", "above 0 kg"),
        ("joint2.velocity=-1", ">= 0"),
    ]:
        with pytest.raises(UsageError, match=words):
            parse_override(bad)
    with pytest.raises(UsageError, match="given twice"):
        parse_overrides(["a.effort=1", "a.effort=2"])


def _edited_text(path, *specs):
    return load_description(
        LoadOptions(location=str(path), overrides=parse_overrides(specs))
    ).urdf_text


def test_edits_keep_every_line_and_the_file(tmp_path) -> None:
    text = VERTICAL.read_text().replace(
        '<limit lower="-3.14159265" upper="3.14159265" effort="60" velocity="3.0"/>',
        '<!-- <limit effort="1"/> -->\n    <limit lower="-3.14159265"\n'
        '           upper="3.14159265" effort="60" velocity="3.0"/>',
    )
    path = tmp_path / "arm.urdf"
    path.write_text(text)
    before = path.read_bytes()
    edited = _edited_text(path, "joint1.effort=75", "link2.com=0.3,0,0.01", "joint2.axis=0,0,1")
    assert path.read_bytes() == before  # the file is never written
    old, new = text.splitlines(), edited.splitlines()
    assert len(old) == len(new)
    changed = [i for i, (a, b) in enumerate(zip(old, new, strict=True)) if a != b]
    assert len(changed) == 3, [new[i] for i in changed]
    assert any('effort="75.0"' in new[i] and "upper" in new[i] for i in changed)
    assert '<!-- <limit effort="1"/> -->' in edited  # comments untouched
    root = parse_strict(edited.encode(), "x")
    link2 = next(e for e in root.iter("link") if e.get("name") == "link2")
    assert link2.find("inertial/origin").get("xyz") == "0.3 0.0 0.01"


def test_limits_and_axis_reach_the_model() -> None:
    robot = robot_with(
        SAMPLES / "arm7.urdf", "joint2.effort=12.5", "joint2.lower=-0.5", "joint3.velocity=0.25"
    )
    joint2, joint3 = robot.joint("joint2"), robot.joint("joint3")
    assert joint2.effort == (12.5,) and joint2.lower == (-0.5,) and joint3.velocity == (0.25,)
    assert float(robot.model.lowerPositionLimit[joint2.idx_q]) == -0.5
    assert float(robot.model.effortLimit[joint2.idx_v]) == 12.5


def test_an_overridden_axis_gives_the_independent_jacobian(tmp_path) -> None:
    robot = robot_with(SAMPLES / "arm7.urdf", "joint3.axis=0.6,0,0.8")
    edited = tmp_path / "edited.urdf"
    edited.write_text(robot.description.urdf_text)
    independent = IndependentKinematics(edited)
    q = np.array([0.3, -0.7, 0.5, 1.1, -0.4, 0.8, 0.2])
    values = {j.name: float(q[j.idx_q]) for j in robot.joints}
    _, _, expected = independent.placement_and_jacobian("tcp", values, robot.velocity_labels())
    jacobian = robot.frame_jacobian(q, robot.frame("tcp"), Reference.LOCAL_WORLD_ALIGNED)
    np.testing.assert_allclose(jacobian, expected, atol=1e-12)
    assert not np.allclose(
        jacobian,
        load_robot(LoadOptions(location=str(SAMPLES / "arm7.urdf"))).frame_jacobian(
            q, robot.frame("tcp"), Reference.LOCAL_WORLD_ALIGNED
        ),
    )


def test_mass_and_centre_of_mass_give_the_closed_form_gravity_torque() -> None:
    robot = robot_with(VERTICAL, "link1.mass=4", "link2.com=0.4,0,0")
    q = np.array([0.3, 0.5])
    e = torque_at(robot, robot.frame("tip"), Reference.LOCAL, q, np.zeros(6), gravity=True)
    c1, c12 = math.cos(0.3), math.cos(0.8)
    expected = [G * (4 * 0.5 * c1 + 1.0 * (1.0 * c1 + 0.4 * c12)), G * 1.0 * 0.4 * c12]
    np.testing.assert_allclose(e.gravity, expected, atol=1e-9)
    link1 = next(link for link in robot.description.links if link.name == "link1")
    assert link1.mass == 4.0
    np.testing.assert_allclose(link1.inertia, np.array([0.0016, 0, 0, 0.167467, 0, 0.167467]) * 2)


def test_missing_elements_are_added_inline(tmp_path) -> None:
    text = (SAMPLES / "continuous_wheel.urdf").read_text()
    free = tmp_path / "no_limit.urdf"
    free.write_text(text.replace('<limit effort="80" velocity="1.5"/>', "", 1))
    assert load_robot(LoadOptions(location=str(free))).joint("turntable_joint").effort == (
        math.inf,
    )
    robot = robot_with(free, "turntable_joint.effort=33", "turntable_joint.velocity=2")
    assert robot.joint("turntable_joint").effort == (33.0,)
    assert robot.joint("turntable_joint").velocity == (2.0,)
    with pytest.raises(UsageError, match=r"add turntable_joint\.velocity=\.\.\."):
        robot_with(free, "turntable_joint.effort=33")
    path = tmp_path / "no_axis.urdf"
    path.write_text(VERTICAL.read_text().replace('<axis xyz="0 -1 0"/>', "", 1))
    moved = robot_with(path, "joint1.axis=0,0,1")
    assert moved.joint("joint1").axis == (0.0, 0.0, 1.0)
    assert len(moved.description.urdf_text.splitlines()) == len(path.read_text().splitlines())


@pytest.mark.parametrize(
    ("spec", "words"),
    [
        ("jiont1.effort=5", "no joint named 'jiont1'; did you mean 'joint1'"),
        ("linc2.mass=5", "no link named 'linc2'"),
        ("tip.mass=1", "link 'tip' has no <inertial>"),
        ("tip_joint.axis=0,0,1", "joint 'tip_joint' is fixed"),
        ("tip_joint.effort=3", "joint 'tip_joint' is fixed"),
    ],
)
def test_names_and_fields_the_robot_does_not_have(spec, words) -> None:
    with pytest.raises(UsageError, match=words) as raised:
        robot_with(VERTICAL, spec)
    assert raised.value.file == str(VERTICAL)


def test_position_limits_of_a_continuous_joint_are_refused() -> None:
    with pytest.raises(UsageError, match="is continuous: it has no position limits"):
        robot_with(SAMPLES / "continuous_wheel.urdf", "turntable_joint.lower=-1")


def test_an_override_is_validated_like_the_file(jacob) -> None:
    run = jacob(
        ["inspect", VERTICAL, "--override", "joint1.lower=2", "--override", "joint1.upper=1"]
    )
    assert run.code == 2 and "J114" in run.stderr and "Traceback" not in run.stderr


COMMANDS = [
    ["inspect"],
    ["svd", "-f", "tip"],
    ["ik-step", "-f", "tip", "--twist", "0.1,0,0,0,0,0"],
    ["torque", "-f", "tip", "--gravity"],
    ["fd-check", "-f", "tip", "-n", "2"],
]


@pytest.mark.parametrize("command", COMMANDS, ids=lambda c: c[0])
def test_every_command_reports_its_overrides(jacob, output_schema, command) -> None:
    args = [command[0], VERTICAL, *command[1:], "--override", "joint1.effort=7"]
    run = jacob([*args, "--json"])
    assert run.code in (0, 1), run.stderr
    document = run.json()
    validate_output(document, output_schema)
    assert document["settings"]["overrides"] == ["joint1.effort=7"]
    assert document["input"]["overrides"] == ["joint1.effort=7"]
    table = jacob(args)
    assert table.stdout.startswith("What-if (the file is unchanged): joint1.effort=7")
    bad = jacob([command[0], VERTICAL, *command[1:], "--override", "nosuch.effort=1"])
    assert bad.code == 2 and "no joint named 'nosuch'" in bad.stderr
    assert jacob([command[0], VERTICAL, *command[1:], "--override", "joint1.effort=x"]).code == 2


def test_torque_sees_the_overridden_effort(jacob) -> None:
    run = jacob(["torque", VERTICAL, "-f", "tip", "--gravity", "--override", "joint1.effort=7",
                 "--json"])  # fmt: skip
    joint1 = run.json()["result"]["evaluations"][0]["joints"][0]
    assert joint1["effort_limit"] == 7.0 and joint1["over_limit"] is True


def test_check_runs_on_the_overridden_robot(jacob) -> None:
    run = jacob(["check", "--no-config", VERTICAL, "--select", "J401", "--override",
                 "joint1.effort=1"])  # fmt: skip
    assert run.code == 0 and "J401" in run.stdout and "above its effort limit 1 N m" in run.stdout
    assert jacob(["check", "--no-config", VERTICAL, "--override", "joint1.effort=?"]).code == 2


def test_diff_compares_a_file_with_its_overridden_self(jacob) -> None:
    args = ["diff", SAMPLES / "arm7.urdf", SAMPLES / "arm7.urdf", "-n", "2"]
    assert jacob(args).code == 0
    run = jacob([*args, "--override", "joint2.axis=1,0,0", "--override", "link3.mass=9", "--json"])
    document = run.json()
    assert document["settings"]["overrides"] == ["joint2.axis=1,0,0", "link3.mass=9"]
    assert "old_input" in document["settings"]
    assert "overrides" not in document["settings"]["old_input"]
    table = jacob([*args, "--override", "joint2.axis=1,0,0"])
    assert "joint joint2: axis (0, 1, 0) -> (1, 0, 0)" in table.stdout
    assert jacob([*args, "--override", "joint2.axis=1,0"]).code == 2


def test_namespaced_elements_cdata_and_comments_do_not_confuse_the_edit(tmp_path) -> None:
    extra = (
        '  <gazebo xmlns:sensor="urn:s"><sensor:camera name="c"/>\n'
        '    <plugin><![CDATA[<joint name="joint1"><limit effort="1"/>]]></plugin></gazebo>\n'
        '  <!-- <joint name="joint1" type="fixed"> -->\n'
    )
    text = VERTICAL.read_text().replace("</robot>", extra + "</robot>")
    path = tmp_path / "gazebo.urdf"
    path.write_text(text)
    edited = _edited_text(path, "joint1.effort=42")
    assert len(edited.splitlines()) == len(text.splitlines())
    assert '<![CDATA[<joint name="joint1"><limit effort="1"/>]]>' in edited
    assert robot_with(path, "joint1.effort=42").joint("joint1").effort == (42.0,)
