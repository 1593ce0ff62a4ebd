"""J140 inertia-implausible-for-geometry: solid inertias against Pinocchio's, rotations and
parallel axes, the direction-wise and trace comparisons, and the real robots it fires on."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin
import pytest
from conftest import SAMPLES, erd
from lxml import etree
from rules_support import make_context

from jacobcli.checks.rules_common import run_rule
from jacobcli.checks.rules_geometry import link_solid
from jacobcli.numerics import solid_inertia
from jacobcli.numerics.solid_inertia import Solid


@pytest.mark.parametrize(
    ("ours", "theirs"),
    [
        (solid_inertia.box((0.1, 0.3, 0.7)), pin.Inertia.FromBox(1.0, 0.1, 0.3, 0.7)),
        (solid_inertia.cylinder(0.05, 0.4), pin.Inertia.FromCylinder(1.0, 0.05, 0.4)),
        (solid_inertia.sphere(0.2), pin.Inertia.FromSphere(1.0, 0.2)),
        (solid_inertia.capsule(0.05, 0.3), pin.Inertia.FromCapsule(1.0, 0.05, 0.3)),
    ],
)
def test_unit_inertias_equal_pinocchios(ours, theirs) -> None:
    _, unit = ours
    np.testing.assert_allclose(unit, theirs.inertia, rtol=1e-12, atol=1e-15)


def test_volumes() -> None:
    assert solid_inertia.box((0.1, 0.2, 0.3))[0] == pytest.approx(0.006)
    assert solid_inertia.cylinder(0.1, 2.0)[0] == pytest.approx(math.pi * 0.02)
    assert solid_inertia.sphere(1.0)[0] == pytest.approx(4 / 3 * math.pi)
    assert solid_inertia.capsule(1.0, 1.0)[0] == pytest.approx(math.pi + 4 / 3 * math.pi)


def test_rpy_matrix_is_urdfs_fixed_axis_convention() -> None:
    rpy = (0.3, -0.7, 1.2)
    expected = pin.rpy.rpyToMatrix(*rpy)
    np.testing.assert_allclose(solid_inertia.rpy_matrix(*rpy), expected, atol=1e-12)


def test_combined_inertia_equals_pinocchios_sum_of_placed_bodies() -> None:
    rng = np.random.default_rng(4)
    shapes = [solid_inertia.box((0.1, 0.2, 0.05)), solid_inertia.cylinder(0.03, 0.3)]
    placements = [pin.SE3(pin.rpy.rpyToMatrix(*rng.normal(size=3)), rng.normal(size=3))
                  for _ in shapes]  # fmt: skip
    mass = 2.5
    solids = [
        Solid(volume, unit, placement.rotation, placement.translation)
        for (volume, unit), placement in zip(shapes, placements, strict=True)
    ]
    centre, tensor = solid_inertia.combined_inertia(solids, mass)
    total = pin.Inertia.Zero()
    volume = sum(v for v, _ in shapes)
    for (v, unit), placement in zip(shapes, placements, strict=True):
        body = pin.Inertia(mass * v / volume, np.zeros(3), mass * v / volume * unit)
        total += placement.act(body)
    np.testing.assert_allclose(centre, total.lever, atol=1e-12)
    np.testing.assert_allclose(tensor, total.inertia, atol=1e-12)


def test_relative_factors_are_frame_independent_and_directional() -> None:
    reference = np.diag([1.0, 2.0, 3.0])
    low, high, low_dir, high_dir = solid_inertia.relative_factors(
        np.diag([10.0, 2.0, 0.3]), reference
    )
    assert (low, high) == pytest.approx((0.1, 10.0))
    assert abs(high_dir[0]) == pytest.approx(1.0) and abs(low_dir[2]) == pytest.approx(1.0)
    rotation = pin.rpy.rpyToMatrix(0.4, 1.1, -0.2)
    turned = solid_inertia.relative_factors(
        rotation @ np.diag([10.0, 2.0, 0.3]) @ rotation.T, rotation @ reference @ rotation.T
    )
    assert (turned.low, turned.high) == pytest.approx((0.1, 10.0))
    np.testing.assert_allclose(abs(turned.high_direction), abs(rotation @ [1.0, 0, 0]), atol=1e-9)


LINK = """<link name="l">
  <inertial><origin xyz="{ixyz}" rpy="{irpy}"/><mass value="{mass}"/>
    <inertia ixx="{ixx}" ixy="0" ixz="0" iyy="{iyy}" iyz="0" izz="{izz}"/></inertial>
  <collision><origin xyz="0 0 0" rpy="{crpy}"/><geometry>{geometry}</geometry></collision>
</link>"""


def _link(**values):
    fields = {"ixyz": "0 0 0", "irpy": "0 0 0", "crpy": "0 0 0", "mass": "1.0"} | values
    return link_solid(etree.fromstring(LINK.format(**fields)))


def test_a_tensor_is_compared_in_the_collision_origins_rotated_frame() -> None:
    rod = '<cylinder radius="0.02" length="0.5"/>'  # along its z: axial 2e-4, across 0.0209
    along_z = _link(ixx=0.0209, iyy=0.0209, izz=0.0002, geometry=rod)
    np.testing.assert_allclose(along_z.declared, along_z.solid, rtol=3e-3)
    turned = _link(ixx=0.0209, iyy=0.0209, izz=0.0002, geometry=rod, crpy="0 1.5707963 0")
    assert solid_inertia.relative_factors(turned.declared, turned.solid).high > 100
    # the same tensor written in inertial axes turned like the cylinder is right again
    both = _link(ixx=0.0209, iyy=0.0209, izz=0.0002, geometry=rod, crpy="0 1.5707963 0",
                 irpy="0 1.5707963 0")  # fmt: skip
    np.testing.assert_allclose(both.declared, both.solid, rtol=3e-3, atol=1e-9)


def _findings(tmp_path, **values):
    body = LINK.format(**({"ixyz": "0 0 0", "irpy": "0 0 0", "crpy": "0 0 0", "mass": "1.0"}
                          | values))  # fmt: skip
    path = tmp_path / "link.urdf"
    path.write_text(f'<?xml version="1.0"?>\n<robot name="r">{body}</robot>\n')
    return run_rule(make_context(path), "J140")


def test_thresholds_and_what_is_left_out(tmp_path) -> None:
    cube = '<box size="0.1 0.1 0.1"/>'  # 1 kg: 1.667e-3 about every axis
    solid = 1.0 / 600
    assert not _findings(tmp_path, ixx=solid * 9, iyy=solid * 9, izz=solid * 9, geometry=cube)
    (high,) = _findings(tmp_path, ixx=solid * 11, iyy=solid, izz=solid, geometry=cube)
    assert high.data["high"] == pytest.approx(11) and high.severity.value == "warning"
    np.testing.assert_allclose(np.abs(high.data["direction"]), [1, 0, 0], atol=1e-9)
    # one small direction is fine (mass near an axis), a small trace is not
    assert not _findings(tmp_path, ixx=solid, iyy=solid, izz=solid / 20, geometry=cube)
    (low,) = _findings(tmp_path, ixx=solid / 11, iyy=solid / 11, izz=solid / 11, geometry=cube)
    assert low.data["trace_ratio"] == pytest.approx(1 / 11) and "below 1/10" in low.message
    (zero,) = _findings(tmp_path, ixx=solid, iyy=solid, izz=0, geometry=cube)
    assert "zero principal moment" in zero.message
    # left out: a mesh, stand-in shapes too small to hold the mass, a placeholder mass
    mesh = '<mesh filename="m.stl"/>'
    assert not _findings(tmp_path, ixx=1, iyy=1, izz=1, geometry=mesh)
    tiny = '<sphere radius="0.001"/>'  # 1 kg in 4e-9 m^3: denser than any material
    assert not _findings(tmp_path, ixx=0.002, iyy=0.002, izz=0.002, geometry=tiny)
    placeholder = {"mass": "1e-6", "geometry": cube}  # lighter than the air in the box
    assert not _findings(tmp_path, ixx=1e-8, iyy=1e-8, izz=0, **placeholder)


def test_fires_on_real_defects_only() -> None:
    def names(path):
        return {f.location.name for f in run_rule(make_context(path), "J140")}

    # a 100 g force-torque sensor modelled with a zero inertia tensor
    assert names(erd("talos_data/robots/talos_left_arm.urdf")) == {
        "wrist_left_ft_link",
        "wrist_left_ft_tool_link",
    }
    # PR2's double stereo camera: 0.01 kg m^2 on 100 g in a 2 x 12 x 5 cm box
    assert "double_stereo_link" in names(erd("pr2_description/urdf/pr2.urdf"))
    # the Allegro finger base inertia is given about the joint, not the centre of mass
    assert {"link_1.0", "link_5.0", "link_9.0", "link_14.0"} <= names(
        erd("allegro_hand_description/urdf/allegro_right_hand.urdf")
    )
    # Baxter's head (0.55 kg in a 1 mm collision sphere) is a stand-in: not reported; the
    # 20 g fingers with 0.01 kg m^2 are
    baxter = names(erd("baxter_description/urdf/baxter.urdf"))
    assert "head" not in baxter and "l_gripper_l_finger" in baxter
    tiago = names(erd("tiago_description/robots/tiago.urdf"))
    assert tiago == {"wrist_ft_link", "wrist_ft_tool_link"}  # 1e-4 kg placeholders left out
    for quiet in ("ur_description/urdf/ur5_robot.urdf", "panda_description/urdf/panda.urdf"):
        assert not names(erd(quiet))  # mesh collisions: nothing to compare
    for sample in ("planar_2r.urdf", "vertical_2r.urdf", "cartesian_gantry.urdf", "arm7.urdf"):
        assert not names(SAMPLES / sample)
