"""The real-world cases of ``shared/realworld/README.md`` about classification and silent passes.

Each test runs ``jacob check --format json`` on verbatim upstream descriptions and asserts the
outcome the README reads from the files: which files are robots and are checked, which are macro
libraries, include fragments or SRDF, that the Jacobian (J2xx) and rank (J3xx) rules really ran
on named frames, and the exit code. ``J130 mesh-not-found`` is ignored: the copies have no meshes.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import hang_guard, realworld

SAMPLES = "2"  # the rules' random configurations: the outcomes here do not depend on them
COMMON = ("--format", "json", "--no-config", "--samples", SAMPLES, "--ignore", "J130")
TALOS_ARGS = [
    f"--xacro-arg={arg}"
    for arg in (
        "foot_collision:=default",
        "enable_crane:=false",
        "disable_gazebo_camera:=false",
        "head_type:=default",
        "test:=false",
        "flexibility:=false",
    )
]
TIAGO_PACKAGES = (
    "tiago_robot",
    "pmb2_robot",
    "pal_hey5",
    "pal_gripper",
    "pal_urdf_utils",
    "pal_robotiq_gripper",
)
FRAME_RULES = ("J201", "J203", "J204", "J205", "J301", "J302")


@pytest.fixture(autouse=True)
def _patient_xacro(clean_env: pytest.MonkeyPatch) -> None:
    """TIAGo and TALOS expand in seconds; on a loaded machine xacro's 5 s default is too short.

    A hang guard only (60 s, times ``JACOB_TEST_TIME_FACTOR``), so a J005 time-out never stands in
    for the outcome under test.
    """
    clean_env.setenv("JACOB_XACRO_TIMEOUT", str(hang_guard(60)))


def check(jacob, *args: object) -> tuple[int, dict]:
    run = jacob(["check", *map(str, args), *COMMON, "--jobs", "2"])
    assert run.stdout, run.stderr
    return run.code, run.json()["result"]


def ran_on(file: dict, rule_ids: tuple[str, ...]) -> set[str]:
    """The rules of ``rule_ids`` that ran on ``file`` (with at least one frame checked)."""
    assert file["frames"], f"{file['path']}: no frame was checked"
    return {r["id"] for r in file["rules"] if r["status"] == "ran" and r["id"] in rule_ids}


def ids(file: dict) -> list[str]:
    return [finding["id"] for finding in file["findings"]]


def test_talos_top_level_that_only_includes_is_checked_as_a_robot(jacob) -> None:
    talos = realworld("talos_robot")
    top = talos / "talos_description/robots/talos_full_v2.urdf.xacro"
    code, result = check(jacob, top, *TALOS_ARGS, "--package-path", talos)
    (file,) = result["files"]
    assert file["kind"] == "robot" and result["summary"]["robots"] == 1
    assert not {"J002", "J004", "J010"} & set(ids(file))
    assert ran_on(file, FRAME_RULES) == set(FRAME_RULES)
    for frame in (
        "left_foot_upper_left",
        "right_foot_lower_right",
        "gripper_left_fingertip_1_link",
    ):
        assert frame in file["frames"]
    assert result["not_run"] == [] and result["summary"]["complete"] is True
    assert code == 0 and result["summary"]["errors"] == 0


def test_talos_robots_directory_sweep_checks_seven_robots(jacob) -> None:
    talos = realworld("talos_robot")
    code, result = check(
        jacob, talos / "talos_description/robots", *TALOS_ARGS, "--package-path", talos
    )
    names = sorted(Path(f["path"]).name for f in result["files"])
    assert len(names) == 7 and result["summary"]["robots"] == 7, names
    assert "talos_full_v2.urdf.xacro" in names and result["skipped"] == []
    assert all(ran_on(f, ("J201",)) == {"J201"} for f in result["files"])
    assert code == 0 and result["summary"]["errors"] == 0


def test_pmb2_courier_is_an_include_fragment_not_a_xacro_error(jacob) -> None:
    sensors = realworld("pmb2_robot/pmb2_description/urdf/sensors")
    code, result = check(jacob, sensors / "courier.urdf.xacro")
    (file,) = result["files"]
    assert ids(file) == ["J004"] and file["kind"] == "fragment" and code == 1
    assert "deg_to_rad" in file["findings"][0]["message"]
    # a sweep of its directory skips it and counts it, with no error
    code, result = check(jacob, sensors)
    skipped = {Path(s["path"]).name: s["kind"] for s in result["skipped"]}
    assert skipped["courier.urdf.xacro"] == "fragment"
    assert result["summary"]["errors"] == 0 and code == 0


def test_moveit_resources_sweep_names_srdf_and_has_no_errors(jacob) -> None:
    moveit = realworld("moveit_resources")
    code, result = check(jacob, moveit, "--package-path", moveit)
    assert code == 0 and result["summary"]["errors"] == 0, [
        (f["path"], ids(f)) for f in result["files"] if "J0" in "".join(ids(f))
    ]
    srdf = [s for s in result["skipped"] if s["kind"] == "srdf"]
    assert sorted(Path(s["path"]).name for s in srdf) == [
        "panda_arm.srdf.xacro",
        "panda_arm_hand.srdf.xacro",
    ]
    assert all("SRDF" in s["reason"] for s in srdf)
    assert result["summary"]["robots"] >= 4 and result["summary"]["skipped"]["srdf"] == 2
    named = moveit / "panda_moveit_config/config/panda_arm.srdf.xacro"
    code, result = check(jacob, named)
    (finding,) = result["files"][0]["findings"]
    assert code == 1 and finding["id"] == "J004" and "an SRDF" in finding["message"]


def test_fetch_piped_on_standard_input_is_checked(jacob) -> None:
    urdf = realworld("fetch_ros/fetch_description/robots/fetch.urdf")
    run = jacob(["check", "-", *COMMON], input=urdf.read_bytes())
    (file,) = run.json()["result"]["files"]
    assert file["path"] == "<stdin>" and file["kind"] == "robot"
    j123 = {f["location"]["name"] for f in file["findings"] if f["id"] == "J123"}
    assert {"l_gripper_finger_link", "r_gripper_finger_link"} <= j123
    assert ran_on(file, FRAME_RULES) == set(FRAME_RULES)
    assert {"l_gripper_finger_link", "r_gripper_finger_link"} <= set(file["frames"])


def tiago(jacob, *extra: str) -> tuple[int, dict]:
    paths = [arg for name in TIAGO_PACKAGES for arg in ("--package-path", realworld(name))]
    top = realworld("tiago_robot/tiago_description/robots/tiago.urdf.xacro")
    code, result = check(jacob, top, *paths, *extra)
    (file,) = result["files"]
    return code, file


def test_tiago_inertia_errors_and_the_jacobian_rules_run_on_the_arm(jacob) -> None:
    code, file = tiago(jacob)
    j122 = sorted(f["location"]["name"] for f in file["findings"] if f["id"] == "J122")
    assert j122 == ["base_antenna_left_link", "base_antenna_right_link"] and code == 1
    assert all(f["severity"] == "error" for f in file["findings"] if f["id"] == "J122")
    assert "arm_1_link" in {f["location"]["name"] for f in file["findings"] if f["id"] == "J123"}
    assert "hand_tool_link" in file["frames"]  # the arm's end, through all seven arm joints
    assert ran_on(file, FRAME_RULES) == set(FRAME_RULES)
    assert not [r for r in file["rules"] if r["status"] == "skipped"]


@pytest.mark.parametrize(
    "extra",
    [("--ignore", "J122"), ("--severity", "J122=warning"), ("--select", "J2,J3")],
    ids=["ignore", "downgrade", "select"],
)
def test_tiago_silenced_inertia_still_runs_the_jacobian_rules(
    jacob, extra: tuple[str, ...]
) -> None:
    code, file = tiago(jacob, *extra)
    assert "hand_tool_link" in file["frames"]
    assert ran_on(file, FRAME_RULES) == set(FRAME_RULES)
    severities = {f["severity"] for f in file["findings"] if f["id"] == "J122"}
    assert severities == ({"warning"} if extra[0] == "--severity" else set())
    assert not any(f["severity"] == "error" for f in file["findings"]) and code == 0
