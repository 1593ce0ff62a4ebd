"""Real robots from example-robot-data: dimensions derived from the URDF text with lxml."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from conftest import erd, run_jacob
from lxml import etree

from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot

pytestmark = [pytest.mark.usefixtures("clean_env")]

# URDF joint type -> (nq, nv) in Pinocchio's layout.
DIMS = {
    "revolute": (1, 1),
    "prismatic": (1, 1),
    "continuous": (2, 1),
    "floating": (7, 6),
    "planar": (4, 3),
    "fixed": (0, 0),
}


def expected_dims(path: Path, *, mimic: bool) -> tuple[int, int]:
    """(nq, nv) counted from the URDF: mimic joints add nothing when honoured."""
    nq = nv = 0
    for joint in etree.parse(str(path)).getroot().findall("joint"):
        if mimic and joint.find("mimic") is not None:
            continue
        dq, dv = DIMS[joint.get("type")]
        nq, nv = nq + dq, nv + dv
    return nq, nv


def count(path: Path, joint_type: str) -> int:
    root = etree.parse(str(path)).getroot()
    return sum(1 for j in root.findall("joint") if j.get("type") == joint_type)


@pytest.mark.parametrize(
    "relative",
    [
        "panda_description/urdf/panda.urdf",
        "ur_description/urdf/ur5_robot.urdf",
        "talos_data/robots/talos_reduced.urdf",
        "kinova_description/robots/kinova.urdf",
        "tiago_description/robots/tiago_dual.urdf",
    ],
)
@pytest.mark.parametrize("mimic", [True, False], ids=["mimic", "no-mimic"])
def test_dimensions_match_the_urdf(relative, mimic) -> None:
    path = erd(relative)
    robot = load_robot(LoadOptions(str(path), mimic=mimic))
    assert (robot.nq, robot.nv) == expected_dims(path, mimic=mimic)
    root = etree.parse(str(path)).getroot()
    assert robot.name == root.get("name")
    assert len(robot.description.links) == len(root.findall("link"))
    assert len(robot.velocity_labels()) == robot.nv


def test_panda_mimic_finger() -> None:
    path = erd("panda_description/urdf/panda.urdf")
    assert expected_dims(path, mimic=True) == (8, 8)
    assert expected_dims(path, mimic=False) == (9, 9)
    run = run_jacob(["inspect", path, "--json"])
    assert run.code == 0, run.stderr
    model = run.json()["model"]
    assert (model["nq"], model["nv"], model["mimic_applied"]) == (8, 8, True)
    assert [m["joint"] for m in model["mimic_joints"]] == ["panda_finger_joint2"]
    no_mimic = run_jacob(["inspect", path, "--json", "--no-mimic"]).json()["model"]
    assert (no_mimic["nq"], no_mimic["nv"], no_mimic["mimic_applied"]) == (9, 9, False)


def test_kinova_continuous_joints() -> None:
    path = erd("kinova_description/robots/kinova.urdf")
    continuous = count(path, "continuous")
    robot = load_robot(LoadOptions(str(path)))
    assert (robot.nq, robot.nv) == (9, 6)
    assert robot.nq - robot.nv == continuous == 3
    kinds = [j.kind for j in robot.joints]
    assert kinds.count("continuous") == continuous


def test_tiago_dual_loads_with_about_a_hundred_dofs() -> None:
    path = erd("tiago_description/robots/tiago_dual.urdf")
    robot = load_robot(LoadOptions(str(path)))
    assert robot.nv == expected_dims(path, mimic=True)[1]
    assert 90 <= robot.nv <= 110
    # Its antenna inertias are indefinite (J122): a warning, the kinematics still load.
    assert any("J122" in w for w in robot.warnings)


def test_ur5_tool0_jacobian() -> None:
    path = erd("ur_description/urdf/ur5_robot.urdf")
    robot = load_robot(LoadOptions(str(path)))
    frame = robot.frame("tool0")
    q = np.array([0.1, -1.2, 1.4, -0.6, 1.1, 0.3])
    jac = robot.frame_jacobian(q, frame, Reference.LOCAL_WORLD_ALIGNED)
    assert jac.shape == (6, 6)
    placement = robot.frame_placement(q, frame)
    # Every UR joint is revolute: each angular column is that joint's world axis (unit length),
    # and the linear column is axis x (tool0 - joint origin).
    for joint in robot.joints:
        oMi = robot.data.oMi[joint.joint_id]
        axis = oMi.rotation @ np.array(joint.axis)
        np.testing.assert_allclose(jac[3:, joint.idx_v], axis, atol=1e-9)
        lever = placement.translation - oMi.translation
        np.testing.assert_allclose(jac[:3, joint.idx_v], np.cross(axis, lever), atol=1e-9)
    assert np.linalg.matrix_rank(jac) == 6
    run = run_jacob(["inspect", path, "--frame", "tool0", "--q", ",".join(map(str, q)), "--json"])
    assert run.code == 0, run.stderr
    data = np.array(run.json()["result"]["evaluations"][0]["jacobian"]["data"])
    np.testing.assert_allclose(data, jac, atol=1e-12)


def test_talos_frames_and_free_flyer() -> None:
    import pinocchio as pin

    path = erd("talos_data/robots/talos_reduced.urdf")
    robot = load_robot(LoadOptions(str(path), root_joint="free-flyer"))
    fixed_nq, fixed_nv = expected_dims(path, mimic=True)
    assert (robot.nq, robot.nv) == (fixed_nq + 7, fixed_nv + 6)
    frame = robot.frame("left_sole_link")
    jac = robot.frame_jacobian(np.asarray(pin.neutral(robot.model)), frame, Reference.LOCAL)
    # The base columns of a LOCAL Jacobian at the neutral pose: linear block = R^T (world axes).
    assert np.linalg.norm(jac[:3, :3], axis=0) == pytest.approx([1, 1, 1])
    assert math.isclose(abs(np.linalg.det(jac[3:, 3:6])), 1.0, rel_tol=1e-9)


def test_ur3_without_robot_name_is_a_clean_input_error() -> None:
    path = erd("ur_description/urdf/ur3.urdf")
    assert etree.parse(str(path)).getroot().get("name") in (None, "")
    run = run_jacob(["inspect", path])
    assert run.code == 2
    assert run.stdout == ""
    (line,) = run.stderr.splitlines()
    assert line.startswith(f"jacob: error: {path}:")
    assert "name" in line and "Traceback" not in run.stderr
