"""The yourdfpy cross-check: joint mapping on several robots, and a file the parsers disagree on."""

from __future__ import annotations

import math

import pytest
from conftest import SAMPLES, erd

from jacobcli.commands.fd_check import fd_check
from jacobcli.kinematics.configuration import ConfigurationRequest, resolve_configurations
from jacobcli.kinematics.cross_parser import SecondParserKinematics
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot

# Pinocchio normalises a prismatic axis; yourdfpy moves q * axis as written (twice as far here).
UNNORMALISED_PRISMATIC = """<?xml version="1.0"?>
<robot name="axis_test">
  <link name="base"/>
  <link name="l1"/>
  <link name="l2"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="prismatic">
    <parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/><axis xyz="0 0 2"/>
    <limit lower="-0.5" upper="0.5" effort="1" velocity="1"/>
  </joint>
</robot>
"""


def load(path, **options):
    return load_robot(LoadOptions(location=str(path), **options))


def configs(robot, count=3):
    return resolve_configurations(robot, ConfigurationRequest(samples=count, seed=2)).configurations


def test_cross_parser_catches_an_unnormalised_prismatic_axis(tmp_path) -> None:
    path = tmp_path / "axis.urdf"
    path.write_text(UNNORMALISED_PRISMATIC)
    robot = load(path)
    frame = robot.frame("l2")
    result = fd_check(
        robot, frame, Reference.LOCAL_WORLD_ALIGNED, configs(robot), cross_parser=True
    )
    assert result.fd_passed  # Pinocchio agrees with itself...
    cross = result.cross_parser
    assert cross is not None and not cross.passed and not result.passed  # ...not with yourdfpy
    assert cross.jacobian is not None
    assert cross.jacobian.worst_column == 1  # the prismatic column
    assert cross.jacobian.max_abs == pytest.approx(1.0, abs=1e-6)  # |2 z| - |z|
    # placement: yourdfpy's offset is 2 q instead of q along z
    worst_q = max(abs(c.q[1]) for c in configs(robot))
    assert cross.position.max_error == pytest.approx(worst_q, rel=1e-9)
    assert cross.orientation.max_error < 1e-12


CASES = [
    ("panda_description/urdf/panda.urdf", "panda_hand", {}, (), "panda_link0"),
    ("panda_description/urdf/panda.urdf", "panda_rightfinger", {}, (), "panda_link0"),
    ("panda_description/urdf/panda.urdf", "panda_rightfinger", {"mimic": False}, (), "panda_link0"),
    ("ur_description/urdf/ur5_robot.urdf", "tool0", {"root_joint": "free-flyer"}, (0, 6), "world"),
    (SAMPLES / "continuous_wheel.urdf", "tool", {}, (), "base_link"),
    (SAMPLES / "floating_base.urdf", "left_foot", {}, (0, 6), "base"),
    (SAMPLES / "mobile_base_planar.urdf", "tool", {}, (0, 3), "base"),
    (SAMPLES / "gripper_mimic.urdf", "tcp", {}, (), "base_link"),
]


@pytest.mark.parametrize(("path", "frame", "options", "skipped_columns", "anchor"), CASES)
def test_second_parser_agrees_on_real_robots(path, frame, options, skipped_columns, anchor) -> None:
    robot = load(erd(path) if isinstance(path, str) else path, **options)
    ref = robot.frame(frame)
    result = fd_check(robot, ref, Reference.WORLD, configs(robot), cross_parser=True)
    cross = result.cross_parser
    assert cross is not None and cross.passed, cross
    assert cross.anchor_link == anchor
    assert cross.position.max_error < 1e-9 and cross.orientation.max_error < 1e-9
    assert cross.jacobian is not None and cross.jacobian.max_abs < 1e-8
    support = robot.supporting_velocity_indices(ref)
    expected = [
        c
        for c in support
        if not skipped_columns or not skipped_columns[0] <= c < skipped_columns[1]
    ]
    assert list(cross.compared_columns) == expected
    assert bool(cross.skipped) == bool(skipped_columns)


def test_mapping_continuous_angles_and_mimic(tmp_path) -> None:
    robot = load(SAMPLES / "continuous_wheel.urdf")
    second = SecondParserKinematics(robot)
    chain = second.chain(robot.frame("tool"))
    q = configs(robot, 1)[1].q
    values = second.joint_values(chain, q)
    for joint in robot.joints:
        if joint.kind == "continuous":
            angle = math.atan2(q[joint.idx_q + 1], q[joint.idx_q])
            assert values[joint.name] == pytest.approx(angle)
    panda = load(erd("panda_description/urdf/panda.urdf"))
    finger = SecondParserKinematics(panda).chain(panda.frame("panda_rightfinger"))
    names = [m.name for m in finger.values]
    assert "panda_finger_joint1" in names and "panda_finger_joint2" not in names  # the target
    independent = load(erd("panda_description/urdf/panda.urdf"), mimic=False)
    second = SecondParserKinematics(independent)
    assert not second.mimic_followed
    assert "panda_finger_joint2" in [
        m.name for m in second.chain(independent.frame("panda_rightfinger")).values
    ]


def deep_chain(depth: int, moving: int) -> str:
    """A chain of ``depth`` joints whose last ``moving`` joints are revolute (about tilted axes)."""
    parts = ['<robot name="deep"><link name="l0"/>']
    for i in range(1, depth + 1):
        kind = "revolute" if i > depth - moving else "fixed"
        extra = (
            '<axis xyz="0 1 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>'
            if kind == "revolute"
            else ""
        )
        parts.append(
            f'<link name="l{i}"/><joint name="j{i}" type="{kind}"><parent link="l{i - 1}"/>'
            f'<child link="l{i}"/><origin xyz="0 0.001 0.01" rpy="0.001 0 0.002"/>{extra}</joint>'
        )
    return "".join(parts) + "</robot>"


def test_cross_parser_composes_a_1000_deep_chain_without_recursion(tmp_path) -> None:
    """yourdfpy's recursive scene graph overflows Python's stack here; the composition does not."""
    path = tmp_path / "deep.urdf"
    path.write_text(deep_chain(1000, 3))
    robot = load(path)
    tip = robot.frame("l1000")
    result = fd_check(robot, tip, Reference.LOCAL_WORLD_ALIGNED, configs(robot), cross_parser=True)
    cross = result.cross_parser
    assert cross is not None and cross.passed and result.passed, cross
    assert cross.anchor_link == "l0" and cross.compared_columns == (0, 1, 2)
    assert cross.position.max_error < 1e-9 and cross.orientation.max_error < 1e-9
    assert cross.jacobian is not None and cross.jacobian.max_abs < 1e-8


def test_one_joint_shortcut_equals_the_full_composition() -> None:
    """Moving one joint reuses the cached prefix and suffix: same transform as composing anew."""
    robot = load(erd("panda_description/urdf/panda.urdf"))
    second = SecondParserKinematics(robot)
    chain = second.chain(robot.frame("panda_hand"))
    base, moved = configs(robot, 2)[1].q, configs(robot, 2)[2].q
    second.relative_placement(chain, base)
    for k in range(robot.nq - 2):  # the arm joints; the fingers do not move panda_hand
        q = base.copy()
        q[k] = moved[k]
        shortcut = second.relative_placement(chain, q)
        fresh = SecondParserKinematics(robot).relative_placement(chain, q)
        assert fresh is not shortcut
        assert shortcut == pytest.approx(fresh, abs=1e-14)


MESHLESS_PROBE = """
import json, sys
import numpy as np
from lxml import etree
from jacobcli.kinematics.yourdfpy_parser import yourdfpy_urdf
module = yourdfpy_urdf()
before = sorted({m.split('.')[0] for m in sys.modules})
root = etree.fromstring(open(sys.argv[1], 'rb').read())
ours = module.URDF._parse_robot(xml_element=root)
import yourdfpy  # the real package, trimesh and all
theirs = yourdfpy.URDF._parse_robot(xml_element=root)
same = all(
    a.name == b.name and np.array_equal(a.origin, b.origin) and np.array_equal(a.axis, b.axis)
    for a, b in zip(ours.joints, theirs.joints, strict=True)
)
print(json.dumps({
    "file": module.__file__, "real_file": yourdfpy.urdf.__file__,
    "transformations": module.tra.__file__, "before": before, "same": same,
    "joints": len(ours.joints),
    "scene_is_real": module.trimesh.Scene is sys.modules['trimesh'].Scene,
}))
"""


def test_second_parser_is_yourdfpys_own_module_without_trimeshs_meshes() -> None:
    """J202's yourdfpy is yourdfpy's ``urdf.py`` as installed (same parse as ``import yourdfpy``),
    loaded without importing trimesh's package (scipy, networkx); trimesh's other parts come
    from the real package if ever asked for."""
    import json
    import subprocess
    import sys

    from conftest import hang_guard

    done = subprocess.run(
        [sys.executable, "-c", MESHLESS_PROBE, str(erd("panda_description/urdf/panda.urdf"))],
        capture_output=True,
        text=True,
        timeout=hang_guard(120),
        check=True,
    )
    found = json.loads(done.stdout)
    assert found["file"] == found["real_file"] and found["file"].endswith("yourdfpy/urdf.py")
    assert found["transformations"].endswith("trimesh/transformations.py")
    assert not {"trimesh", "scipy", "networkx", "yourdfpy"} & set(found["before"])
    assert found["same"] and found["joints"] > 7
    assert found["scene_is_real"]


@pytest.mark.parametrize(
    ("path", "frame"),
    [
        ("panda_description/urdf/panda.urdf", "panda_hand"),
        (SAMPLES / "continuous_wheel.urdf", "tool"),
        ("axis", "l2"),
    ],
)
def test_batched_joint_transforms_are_yourdfpys_own(tmp_path, path, frame) -> None:
    """The chain's transforms, computed for many values at once, are what yourdfpy's
    ``URDF._forward_kinematics_joint`` gives joint by joint (revolute, continuous, an
    unnormalised prismatic axis, fixed joints)."""
    import numpy as np

    from jacobcli.kinematics.cross_chain import ChainJoints

    if path == "axis":
        path = tmp_path / "axis.urdf"
        path.write_text(UNNORMALISED_PRISMATIC)
    robot = load(erd(path) if isinstance(path, str) else path)
    second = SecondParserKinematics(robot)
    joints = second.chain(robot.frame(frame)).joints
    batched = ChainJoints(joints)
    rng = np.random.default_rng(3)
    values = [
        float(v) if j.type != "fixed" else None
        for j, v in zip(joints, rng.uniform(-3, 3, len(joints)), strict=True)
    ]
    expected = np.array(
        [
            second.urdf._forward_kinematics_joint(j, q=v)[0]
            for j, v in zip(joints, values, strict=True)
        ]
    )
    assert {j.type for j in joints} - {"fixed"}  # something moves
    moving_values = [v for v in values if v is not None]
    np.testing.assert_allclose(batched.at(moving_values), expected, rtol=0, atol=1e-15)
    moving = np.array([k for k, v in enumerate(values) if v is not None])
    many = rng.uniform(-3, 3, moving.size)
    one_by_one = [
        second.urdf._forward_kinematics_joint(joints[k], q=float(v))[0]
        for k, v in zip(moving, many, strict=True)
    ]
    np.testing.assert_allclose(batched.transforms(moving, many), one_by_one, rtol=0, atol=1e-15)


def test_a_frame_no_yourdfpy_joint_moves_is_placed_and_skipped_by_columns() -> None:
    """The URDF root under a free-flyer: nothing between the anchor and the frame moves."""
    robot = load(erd("ur_description/urdf/ur5_robot.urdf"), root_joint="free-flyer")
    frame = robot.frame(robot.description.root_link)
    result = fd_check(
        robot, frame, Reference.LOCAL_WORLD_ALIGNED, configs(robot), cross_parser=True
    )
    cross = result.cross_parser
    assert cross is not None and cross.passed and cross.compared_columns == ()
    assert cross.position.max_error < 1e-12 and cross.orientation.max_error < 1e-12


def test_a_batch_of_several_bases_composes_each_row_as_alone() -> None:
    """Rows that change several joints (new bases), one joint, or none, in one call: each is
    the transform composed for that row by a fresh composer."""
    import numpy as np

    from jacobcli.kinematics.cross_chain import ChainComposer

    robot = load(erd("panda_description/urdf/panda.urdf"))
    second = SecondParserKinematics(robot)
    joints = second.chain(robot.frame("panda_hand")).joints
    moving = sum(j.type != "fixed" for j in joints)
    rng = np.random.default_rng(5)
    first, second_base = rng.uniform(-2, 2, (2, moving))
    rows = [first, first.copy(), second_base, second_base.copy(), first.copy()]
    rows[1][2] += 0.3  # one joint from the first base
    rows[3][0] -= 0.2  # one joint from the second base
    composer = ChainComposer(joints)
    composer.transforms(rng.uniform(-2, 2, (1, moving)))  # a base left from an earlier call
    batched = composer.transforms(np.array(rows))
    for row, transform in zip(rows, batched, strict=True):
        alone = ChainComposer(joints).transforms(np.array([row]))[0]
        np.testing.assert_allclose(transform, alone, rtol=0, atol=1e-14)


@pytest.mark.parametrize("path", ["axis", SAMPLES / "continuous_wheel.urdf"])
def test_perturbed_configurations_are_pinocchios_where_the_second_parser_reads(
    tmp_path, path
) -> None:
    """The cross-check steps one-coordinate joints in place; the values yourdfpy reads are the
    ones ``pin.integrate(q, ±eps e_c)`` gives, to the bit (continuous joints: integrated)."""
    import numpy as np
    import pinocchio as pin

    from jacobcli.commands.fd_cross_check import CrossParserTracker

    if path == "axis":
        path = tmp_path / "axis.urdf"
        path.write_text(UNNORMALISED_PRISMATIC)
    robot = load(path, root_joint="free-flyer")
    frame = robot.frame("l2" if "axis" in str(path) else "tool")
    tracker = CrossParserTracker(robot, frame, Reference.WORLD, 1e-6, 1e-6, 1e-6)
    chain = tracker.chain
    assert chain is not None and chain.columns.size
    continuous = any(value.continuous for value in chain.values)
    assert bool(tracker._euclidean) != continuous  # the shortcut is taken where it may be
    read = [value.idx_q for value in chain.values]
    read += [value.idx_q + 1 for value in chain.values if value.continuous]
    for configuration in configs(robot):
        q = configuration.q
        expected = [q]
        for column in chain.columns:
            for sign in (1.0, -1.0):
                step = np.zeros(robot.nv)
                step[column] = sign * 1e-6
                expected.append(pin.integrate(robot.model, q, step))
        rows = tracker._perturbed(q)
        assert np.array_equal(rows[:, read], np.array(expected)[:, read])
