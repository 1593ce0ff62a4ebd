"""MJCF input: the sample arm against its URDF twin (placements, Jacobians in all three
references, gravity, effort limits), every frame command, check's model-stage rules, and
refusals."""

from __future__ import annotations

import time

import numpy as np
import pinocchio as pin
import pytest
from conftest import SAMPLES, erd, hang_guard, validate_output

from jacobcli.commands.torque import gravity_torques
from jacobcli.errors import JacobError, UsageError
from jacobcli.kinematics.configuration import random_configuration, sampling_plan
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot
from jacobcli.loading.mjcf import is_mjcf
from jacobcli.loading.overrides import parse_overrides

MJCF_ARM = SAMPLES / "mjcf_arm.xml"
TWIN = SAMPLES / "mjcf_arm_twin.urdf"
FRAMES = ("tool", "link4", "link3", "link2", "link1")


@pytest.fixture(scope="module")
def pair():
    return load_robot(LoadOptions(location=str(MJCF_ARM))), load_robot(
        LoadOptions(location=str(TWIN))
    )


def _samples(robot, count=12):
    rng = np.random.default_rng(5)
    plan = sampling_plan(robot)
    return [random_configuration(robot, rng, plan) for _ in range(count)]


def test_the_mjcf_arm_has_its_twins_joints_and_frames(pair) -> None:
    mjcf, urdf = pair
    assert mjcf.description.source_format == "mjcf" and mjcf.name == "mjcf_arm"
    assert mjcf.velocity_labels() == urdf.velocity_labels()
    assert [(j.name, j.kind) for j in mjcf.joints] == [(j.name, j.kind) for j in urdf.joints]
    for a, b in zip(mjcf.joints, urdf.joints, strict=True):
        assert a.lower + a.upper + a.effort == pytest.approx(b.lower + b.upper + b.effort)
        assert (a.parent_link, a.child_link) == (b.parent_link, b.child_link)
        np.testing.assert_allclose(a.axis, b.axis, atol=1e-12)
    assert mjcf.description.root_link == "base_link" and mjcf.leaf_links() == ["tool"]


@pytest.mark.parametrize("reference", list(Reference))
def test_jacobians_equal_the_urdf_twins_in_every_reference(pair, reference) -> None:
    mjcf, urdf = pair
    for q in _samples(urdf):
        for name in FRAMES:
            np.testing.assert_allclose(
                mjcf.frame_jacobian(q, mjcf.frame(name), reference),
                urdf.frame_jacobian(q, urdf.frame(name), reference),
                atol=1e-9,
                err_msg=f"{name} at {q}",
            )
            placed, twin = (
                mjcf.frame_placement(q, mjcf.frame(name)),
                urdf.frame_placement(q, urdf.frame(name)),
            )
            np.testing.assert_allclose(placed.homogeneous, twin.homogeneous, atol=1e-9)


def test_gravity_torques_equal_the_twins(pair) -> None:
    mjcf, urdf = pair
    for q in _samples(urdf, 5):
        np.testing.assert_allclose(gravity_torques(mjcf, q), gravity_torques(urdf, q), atol=1e-9)
    masses = {link.name: link.mass for link in mjcf.description.links}
    assert masses["link2"] == pytest.approx(1.4) and masses["tool"] is None


def test_geometry_inferred_masses_and_unlimited_hinges(tmp_path) -> None:
    path = tmp_path / "geoms.xml"
    path.write_text(
        '<mujoco model="g"><compiler angle="degree"/><worldbody><body name="a">'
        '<joint name="spin" type="hinge" axis="0 0 1"/>'
        '<geom type="box" size="0.1 0.1 0.1" mass="2"/>'
        '<body name="b" pos="0.5 0 0"><joint name="tilt" type="hinge" axis="0 1 0" '
        'range="-90 90"/><geom type="sphere" size="0.05"/></body></body></worldbody></mujoco>'
    )
    robot = load_robot(LoadOptions(location=str(path)))
    assert [j.urdf_type for j in robot.joints] == ["continuous", "revolute"]
    assert robot.joint("tilt").upper == pytest.approx((np.pi / 2,))
    masses = {link.name: link.mass for link in robot.description.links}
    assert masses["a"] == pytest.approx(2.0)
    assert masses["b"] == pytest.approx(1000 * 4 / 3 * np.pi * 0.05**3)  # water density
    rng = np.random.default_rng(0)
    q = random_configuration(robot, rng, sampling_plan(robot))
    assert robot.nq == 2 and abs(q[0]) <= np.pi


def test_detection() -> None:
    assert is_mjcf(b'<?xml version="1.0"?>\n<!-- arm -->\n<?pi x?>\n<mujoco model="x"/>')
    assert is_mjcf(b"<mujoco>")
    assert not is_mjcf(b'<robot name="mujoco"/>') and not is_mjcf(b"<mujocox/>")
    assert not is_mjcf(b"<!-- <mujoco> -->\n<robot/>") and not is_mjcf(b"<!-- unterminated")
    # a URDF opening with many comments is told apart in one pass (a backtracking pattern
    # once took minutes on PR2's header)
    started = time.monotonic()
    assert not is_mjcf(b"<!-- a -- b -->\n" * 20000 + b"<robot/>")
    assert not is_mjcf(erd("pr2_description/urdf/pr2.urdf").read_bytes())
    assert time.monotonic() - started < hang_guard()


@pytest.mark.parametrize(
    "command",
    [
        ["inspect", "-f", "tool"],
        ["fd-check", "-f", "tool", "-n", "4"],
        ["svd", "-f", "tool", "-n", "3"],
        ["ik-step", "-f", "tool", "--twist", "0.05,0,0,0,0,0"],
        ["torque", "-f", "tool", "--gravity", "--capacity", "-n", "5"],
    ],
    ids=lambda c: c[0],
)
def test_frame_commands_read_mjcf(jacob, output_schema, command) -> None:
    run = jacob([command[0], MJCF_ARM, *command[1:], "--json"])
    assert run.code == 0, run.stderr
    document = run.json()
    validate_output(document, output_schema)
    twin = jacob([command[0], TWIN, *command[1:], "--json"]).json()
    if command[0] in ("inspect", "torque"):  # placements, Jacobians, torques, capacities
        ours, theirs = (d["result"]["evaluations"] for d in (document, twin))
        assert _numbers(ours) == pytest.approx(_numbers(theirs), abs=1e-9)


def _numbers(value):
    """Every number of a JSON value, in order (names and labels dropped)."""
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return []
    if isinstance(value, int | float):
        return [float(value)]
    items = value.values() if isinstance(value, dict) else value
    return [n for item in items for n in _numbers(item)]


def test_check_runs_the_model_rules_and_says_the_urdf_rules_do_not_apply(jacob) -> None:
    run = jacob(["check", "--no-config", MJCF_ARM, "--format", "json"])
    assert run.code == 0, run.stdout + run.stderr
    rules = {r["id"]: r for r in run.json()["result"]["files"][0]["rules"]}
    assert (
        rules["J101"]["status"] == "skipped" and "does not apply to MJCF" in rules["J101"]["reason"]
    )
    assert rules["J202"]["status"] == "skipped" and rules["J140"]["status"] == "skipped"
    for ran in ("J201", "J203", "J204", "J301", "J302", "J401"):
        assert rules[ran]["status"] == "ran", ran
    assert jacob(["check", "--no-config", MJCF_ARM, "--select", "J401"]).code == 0


def test_refusals(jacob, tmp_path) -> None:
    malformed = tmp_path / "bad.xml"
    malformed.write_text('<mujoco model="m">\n<worldbody>\n<body name="a">\n</worldbody></mujoco>')
    run = jacob(["inspect", malformed])
    assert run.code == 2 and "bad.xml" in run.stderr and "Traceback" not in run.stderr
    unbuildable = tmp_path / "unbuildable.xml"
    unbuildable.write_text(
        '<mujoco model="m"><worldbody><body name="a"><joint name="j" type="screw" '
        'axis="0 0 1"/><geom type="box" size="1 1 1" mass="1"/></body></worldbody></mujoco>'
    )
    failed = jacob(["inspect", unbuildable])
    assert failed.code == 2 and "Traceback" not in failed.stderr
    assert "unbuildable.xml: Pinocchio could not build the MJCF model: Unknown joint type" in (
        failed.stderr
    )
    assert jacob(["inspect", "-"], input=MJCF_ARM.read_text()).code == 2
    with pytest.raises(UsageError, match="URDF input only"):
        load_robot(
            LoadOptions(location=str(MJCF_ARM), overrides=parse_overrides(["joint1.effort=1"]))
        )
    included = tmp_path / "inc.xml"
    included.write_text('<mujoco model="i"><include file="other.xml"/></mujoco>')
    with pytest.raises(JacobError, match="refused with --untrusted"):
        load_robot(LoadOptions(location=str(included), untrusted=True))
    free = load_robot(LoadOptions(location=str(MJCF_ARM), root_joint="free-flyer"))
    assert free.nq == 4 + 7 and free.joints[0].kind == "free-flyer"
    with pytest.raises(UsageError, match="fixed or free-flyer"):
        load_robot(LoadOptions(location=str(MJCF_ARM), root_joint="planar"))
    assert pin.buildModelFromMJCF(str(MJCF_ARM)).nq == 4
