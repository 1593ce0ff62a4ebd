"""J127 urdf-schema: unknown elements and attributes, with their line and the default in force."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import erd, realworld, run_jacob

from jacobcli.loading.loader import LoadOptions, load_description
from jacobcli.loading.structure_schema import ROBOT

SAMPLES = Path(__file__).resolve().parents[1] / "sample_urdfs"
ARM = """<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="tip"/>
  <joint name="j" type="revolute">
    <parent link="base"/>
    <child link="tip"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
"""


def schema_problems(tmp_path: Path, text: str) -> list:
    path = tmp_path / "arm.urdf"
    path.write_text(text)
    description = load_description(LoadOptions(str(path)), raise_on_error=False)
    return [p for p in description.problems if p.rule_id == "J127"]


def test_a_correct_description_is_quiet(tmp_path: Path) -> None:
    assert schema_problems(tmp_path, ARM) == []


@pytest.mark.parametrize(
    ("old", "new", "expected"),
    [
        (
            '<axis xyz="0 0 1"/>',
            '<axis xzy="0 0 1"/>',
            "did you mean 'xyz'? It is missing, so the default xyz=\"1 0 0\" is used",
        ),
        ('<axis xyz="0 0 1"/>', '<axis value="0 0 1"/>', "did you mean 'xyz'?"),
        (
            '<origin xyz="0 0 0.5"',
            '<orgin xyz="0 0 0.5"',
            "did you mean <origin>? It is "
            'missing, so the default the identity (xyz="0 0 0" rpy="0 0 0") is used',
        ),
        ('type="revolute"', 'typ="revolute"', "did you mean 'type'? It is missing"),
        ('lower="-1"', 'lowr="-1"', "did you mean 'lower'?"),
    ],
)
def test_a_near_miss_is_an_error_naming_the_default(
    tmp_path: Path, old: str, new: str, expected: str
) -> None:
    (problem,) = schema_problems(tmp_path, ARM.replace(old, new))
    assert problem.severity == "error"
    assert expected in problem.message
    line = next(n for n, text in enumerate(ARM.replace(old, new).splitlines(), 1) if new in text)
    assert problem.line == line


def test_a_misspelt_axis_is_the_only_error_check_reports(tmp_path: Path) -> None:
    path = tmp_path / "arm.urdf"
    path.write_text(ARM.replace('<axis xyz="0 0 1"/>', '<axis xzy="0 0 1"/>'))
    run = run_jacob(["check", path, "--format", "json"])
    assert run.code == 1
    (result,) = run.json()["result"]["files"]
    errors = [f for f in result["findings"] if f["severity"] == "error"]
    assert [(f["id"], f["location"]["line"]) for f in errors] == [("J127", 9)]
    assert "axis" in errors[0]["message"] and "1 0 0" in errors[0]["message"]
    inspect = run_jacob(["inspect", path])
    assert inspect.code == 2 and "J127" in inspect.stderr and ":9:" in inspect.stderr


def test_urdf_elements_out_of_place_warn_and_extensions_are_info_once(tmp_path: Path) -> None:
    text = ARM.replace(
        '<link name="tip"/>',
        '<link name="tip"><origin xyz="0 0 1"/><contact><lateral_friction value="1"/></contact>'
        '<contact/></link>\n  <link name="tip2"><contact/></link>',
    ).replace(
        "<joint ",
        '<joint name="j2" type="fixed"><parent link="tip"/><child link="tip2"/></joint>\n  <joint ',
        1,
    )
    problems = schema_problems(tmp_path, text)
    by_severity = {p.severity: p for p in problems}
    assert sorted(p.severity for p in problems) == ["info", "warning"]
    assert "<origin> element, which URDF does not read there" in by_severity["warning"].message
    assert "<contact>" in by_severity["info"].message


def test_extension_elements_are_not_looked_into(tmp_path: Path) -> None:
    text = ARM.replace(
        "</robot>",
        '  <gazebo reference="tip"><mu1>0.2</mu1><anything at="all"/></gazebo>\n'
        '  <transmission name="t"><type>x</type><joint name="j"><hardwareInterface>h'
        "</hardwareInterface></joint></transmission>\n"
        '  <ros2_control name="r" type="system"><hardware><plugin>p</plugin></hardware>'
        "</ros2_control>\n</robot>",
    )
    assert schema_problems(tmp_path, text) == []


def test_the_specification_covers_the_urdf_elements() -> None:
    link, joint = ROBOT.children["link"], ROBOT.children["joint"]
    assert set(link.children) == {"inertial", "visual", "collision"}
    assert set(joint.children) == {
        "origin", "parent", "child", "axis", "calibration", "dynamics", "limit",
        "safety_controller", "mimic",
    }  # fmt: skip
    geometry = link.children["visual"].children["geometry"]
    assert set(geometry.children) == {"box", "cylinder", "sphere", "capsule", "mesh"}


ERD_FILES = [p for p in sorted(erd("").glob("*/**/*.urdf")) if "<link" in p.read_text()]
TRUE_WARNINGS = {("so101.urdf", "gripper_frame_link")}
"""Inspected: so101's gripper_frame_link has an <origin> directly in <link>, which no parser
reads (the author meant to offset the frame; it has no effect)."""


@pytest.mark.parametrize("path", ERD_FILES, ids=lambda p: p.name)
def test_example_robot_data_has_no_schema_errors(path: Path) -> None:
    description = load_description(LoadOptions(str(path)), raise_on_error=False)
    loud = [
        (path.name, p.subject)
        for p in description.problems
        if p.rule_id == "J127" and p.severity != "info"
    ]
    assert set(loud) <= TRUE_WARNINGS, loud


REALWORLD = [
    ("universal_robot/ur_description/urdf/ur5e.xacro", {}, ()),
    ("Universal_Robots_ROS2_Description/urdf/ur.urdf.xacro", {"ur_type": "ur5e", "name": "ur"}, ()),
    ("pr2_common/pr2_description/robots/pr2.urdf.xacro", {}, ()),
    ("fetch_ros/fetch_description/robots/fetch.urdf", {}, ()),
    ("ros2_robotiq_gripper/robotiq_description/urdf/robotiq_2f_85_gripper.urdf.xacro", {}, ()),
    ("abb/abb_irb2400_support/urdf/irb2400_12_155.xacro", {}, ("abb",)),
    ("interbotix_ros_manipulators/interbotix_ros_xsarms/interbotix_xsarm_descriptions/urdf/"
     "px150.urdf.xacro", {}, ()),
    ("turtlebot3/turtlebot3_description/urdf/turtlebot3_burger.urdf", {}, ()),
    (
        "tiago_robot/tiago_description/robots/tiago.urdf.xacro",
        {},
        ("tiago_robot", "pmb2_robot", "pal_hey5", "pal_gripper", "pal_urdf_utils",
         "pal_robotiq_gripper"),
    ),
    (
        "talos_robot/talos_description/robots/talos_full_v2.urdf.xacro",
        {"foot_collision": "default", "enable_crane": "false", "disable_gazebo_camera": "false",
         "head_type": "default", "test": "false", "flexibility": "false"},
        (),
    ),
    (
        "husky/husky_description/urdf/husky.urdf.xacro",
        {},
        ("husky", "fath_pivot_mount_description", "LMS1xx", "flir_camera_driver",
         "velodyne_simulator", "realsense-ros"),
    ),
]  # fmt: skip


@pytest.mark.parametrize(("path", "args", "packages"), REALWORLD, ids=lambda v: str(v)[-30:])
def test_real_descriptions_have_no_schema_errors(
    path: str, args: dict[str, str], packages: tuple[str, ...], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("JACOB_XACRO_TIMEOUT", "60")  # a hang guard: TIAGo takes seconds
    options = LoadOptions(
        str(realworld(path)),
        xacro_args=args,
        package_paths=tuple(str(realworld(p)) for p in packages),
    )
    description = load_description(options, raise_on_error=False)
    assert description.links
    loud = [p.message for p in description.problems if p.rule_id == "J127" and p.severity != "info"]
    assert loud == []
