"""Lost and weakest directions lie in the task's generic range, whatever basis LAPACK picks.

Issue 15 section 1: properties, never a LAPACK basis. A reported lost direction lies in the
generic range (the span of the Jacobian over the generic samples), is orthogonal to what the
current Jacobian reaches, and the outputs do not change with the BLAS thread count.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import erd
from rules_support import RULE_SAMPLES, make_context

from jacobcli.checks.rules_common import run_rule
from jacobcli.commands.svd import generic_range, svd_at
from jacobcli.kinematics.configuration import reference_configuration
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot
from jacobcli.numerics.linalg import lost_directions, range_basis, readable_basis

LWA = Reference.LOCAL_WORLD_ALIGNED
PLANAR_3R = RULE_SAMPLES / "J302_singular-at-neutral_fail.urdf"
JACOB = Path(sys.executable).with_name("jacob")
TIME_FACTOR = float(os.environ.get("JACOB_TEST_TIME_FACTOR", "1"))
VX = np.eye(6)[0]


def _in_range(vector: np.ndarray, basis: np.ndarray) -> float:
    """Distance of ``vector`` from the span of the orthonormal ``basis``."""
    return float(np.linalg.norm(vector - basis @ (basis.T @ vector)))


def _assert_lost(lost: np.ndarray, jacobian: np.ndarray, generic: np.ndarray) -> None:
    """Every lost direction: unit, in the generic range, orthogonal to the current range."""
    assert lost.shape[1] > 0
    np.testing.assert_allclose(lost.T @ lost, np.eye(lost.shape[1]), atol=1e-9)
    for k in range(lost.shape[1]):
        assert _in_range(lost[:, k], generic) < 1e-9
        assert np.linalg.norm(jacobian.T @ lost[:, k]) < 1e-9


def test_planar_3r_loses_exactly_vx_at_its_stretched_pose() -> None:
    """The J302 finding of the stretched planar 3R arm: +-vx, never vz (outside its range)."""
    context = make_context(PLANAR_3R)
    (finding,) = run_rule(context, "J302")
    assert (finding.data["rank"], finding.data["generic_rank"]) == (2, 3)
    assert finding.data["configuration"] == "reference" and not finding.data["lost_subspace"]
    robot, frame = context.robot, context.frames[0]
    assert robot is not None
    lost = np.array(finding.data["lost_directions"]).T
    q = np.array(finding.data["q"])
    generic = generic_range(robot, frame, LWA).basis
    assert generic.shape[1] == 3  # vx, vy, wz: the plane of the arm
    _assert_lost(lost, robot.frame_jacobian(q, frame, LWA), generic)
    assert abs(lost[:, 0] @ VX) == pytest.approx(1.0, abs=1e-12)
    assert "lost direction: [+1.00 vx]" in finding.message


def test_lost_subspace_of_a_doubly_singular_ur5_is_named_by_task_rows() -> None:
    """UR5 upright with its wrist folded loses three directions: each a task row here."""
    robot = load_robot(LoadOptions(location=str(erd("ur_description/urdf/ur5_robot.urdf"))))
    frame = robot.frame("tool0")
    q = np.array([0.0, -np.pi / 2, 0.0, -np.pi / 2, 0.0, 0.0])
    found = svd_at(robot, frame, LWA, q)
    assert (found.rank, found.generic_rank) == (3, 6)
    lost = found.lost_directions
    _assert_lost(lost, robot.frame_jacobian(q, frame, LWA), np.eye(6))
    assert lost.shape == (6, 3)
    # The lost subspace contains the rows vy, vz and wx: the readable basis is those rows.
    np.testing.assert_allclose(np.abs(lost), np.eye(6)[:, [1, 2, 3]], atol=1e-9)


def test_readable_basis_depends_on_the_subspace_only() -> None:
    rng = np.random.default_rng(3)
    subspace = np.linalg.qr(np.column_stack([np.eye(6)[0], rng.normal(size=6)]))[0]
    mixed = subspace @ np.linalg.qr(rng.normal(size=(2, 2)))[0]  # another basis, same span
    first = readable_basis(subspace @ subspace.T, 2)
    second = readable_basis(mixed @ mixed.T, 2)
    np.testing.assert_allclose(first, second, atol=1e-12)
    np.testing.assert_allclose(first[:, 0], np.eye(6)[0], atol=1e-12)  # contains vx: vx first
    assert abs(first[:, 0] @ first[:, 1]) < 1e-12


def test_lost_directions_ignore_what_the_task_never_reaches() -> None:
    """A planar arm's left null space holds vz, wx, wy too; only vx is in its range."""
    jacobian = np.zeros((6, 3))
    jacobian[1] = [1.0, 0.6, 0.2]  # vy
    jacobian[5] = [1.0, 1.0, 1.0]  # wz
    generic = range_basis(np.column_stack([np.eye(6)[:, [0, 1, 5]]]))
    lost = lost_directions(jacobian, generic)
    assert lost.shape == (6, 1)
    np.testing.assert_allclose(lost[:, 0], VX, atol=1e-12)
    assert lost_directions(np.eye(6)[:, [0, 1, 5]], generic).shape == (6, 0)


def test_svd_joint_combination_lists_only_joints_moving_the_frame() -> None:
    """PR2's left wrist frame at a singular pose: no right-arm or head joint in its combination."""
    robot = load_robot(LoadOptions(location=str(erd("pr2_description/urdf/pr2.urdf"))))
    frame = robot.frame("l_forearm_link")
    q = reference_configuration(robot)
    found = svd_at(robot, frame, LWA, q)
    assert found.weakest_joints is not None and found.weakest_direction is not None
    moving = set(robot.supporting_velocity_indices(frame).tolist())
    still = [i for i in range(robot.nv) if i not in moving]
    assert still and np.all(found.weakest_joints[still] == 0.0)
    assert found.singular  # upper-arm roll and forearm roll aligned by the straight elbow
    jacobian = robot.frame_jacobian(q, frame, LWA)
    assert np.linalg.norm(jacobian @ found.weakest_joints) < 1e-9
    _assert_lost(found.lost_directions, jacobian, generic_range(robot, frame, LWA).basis)


def _directions(threads: str) -> dict[str, list[list[float]]]:
    """J302's and svd's directions for the planar 3R and a doubly singular UR5, in a subprocess."""
    env = {**os.environ, "OPENBLAS_NUM_THREADS": threads, "OMP_NUM_THREADS": threads}
    timeout = 120 * TIME_FACTOR

    def run(*args: str) -> dict:
        done = subprocess.run(
            [str(JACOB), *args], capture_output=True, text=True, timeout=timeout, env=env
        )
        assert done.returncode in (0, 1), done.stderr
        return json.loads(done.stdout)

    check = run("check", "-F", "json", "--select", "J302", str(PLANAR_3R))
    (finding,) = check["result"]["files"][0]["findings"]
    ur5 = str(erd("ur_description/urdf/ur5_robot.urdf"))
    joints = ["-j", "shoulder_lift_joint=-1.5707963", "-j", "wrist_1_joint=-1.5707963"]
    svd = run("svd", "--json", ur5, "-f", "tool0", *joints)
    (evaluation,) = svd["result"]["evaluations"]
    planar = run("svd", "--json", str(PLANAR_3R), "-f", "tip")
    (stretched,) = planar["result"]["evaluations"]
    return {
        "J302": finding["data"]["lost_directions"],
        "ur5 lost": np.array(evaluation["lost_directions"]["data"]).T.tolist(),
        "ur5 weakest": [list(evaluation["weakest_direction"].values())],
        "ur5 joints": [list(evaluation["weakest_joint_combination"].values())],
        "planar weakest": [list(stretched["weakest_direction"].values())],
    }


def test_directions_do_not_depend_on_the_blas_thread_count() -> None:
    one, two = _directions("1"), _directions("2")
    assert one.keys() == two.keys()
    for key in one:
        for a, b in zip(one[key], two[key], strict=True):
            a_vec, b_vec = np.array(a), np.array(b)
            assert min(np.abs(a_vec - b_vec).max(), np.abs(a_vec + b_vec).max()) < 1e-9, key
    assert abs(one["planar weakest"][0][0]) == pytest.approx(1.0)  # vx
