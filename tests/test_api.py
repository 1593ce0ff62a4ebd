"""The Python API (``import jacobcli``): loading, configurations, Jacobians and every analysis.

Numbers are checked against the planar 2R arm's closed form (l1 = 1 m, l2 = 0.5 m), the
independent kinematics of ``tests/independent_kinematics.py`` and finite differences; the CLI
and the API are compared where they share an implementation.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest
from conftest import REPO, SAMPLES, erd
from independent_kinematics import IndependentKinematics, in_reference

import jacobcli
from jacobcli.errors import ConfigurationError, FrameNotFoundError, InputError, UsageError

PLANAR = str(SAMPLES / "planar_2r.urdf")
L1, L2 = 1.0, 0.5
README_SNIPPET = (
    "import jacobcli; "
    "print(jacobcli.load('sample_urdfs/planar_2r.urdf').jacobian('tip', [0.3, 0.2]))"
)


def planar_lwa(q1: float, q2: float) -> np.ndarray:
    """The planar 2R tip Jacobian in LOCAL_WORLD_ALIGNED, rows [vx vy vz wx wy wz]."""
    s1, c1, s12, c12 = math.sin(q1), math.cos(q1), math.sin(q1 + q2), math.cos(q1 + q2)
    return np.array(
        [
            [-L1 * s1 - L2 * s12, -L2 * s12],
            [L1 * c1 + L2 * c12, L2 * c12],
            [0.0, 0.0],
            [0.0, 0.0],
            [0.0, 0.0],
            [1.0, 1.0],
        ]
    )


@pytest.fixture(scope="module")
def planar() -> jacobcli.Robot:
    return jacobcli.load(PLANAR)


def test_the_readme_snippet_prints_the_closed_form() -> None:
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    assert f'python -c "{README_SNIPPET}"' in readme
    done = subprocess.run(
        [sys.executable, "-c", README_SNIPPET],
        cwd=REPO,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    numbers = [float(v) for v in done.stdout.replace("[", " ").replace("]", " ").split()]
    np.testing.assert_allclose(np.reshape(numbers, (6, 2)), planar_lwa(0.3, 0.2), atol=1e-8)


def test_jacobian_in_every_reference_matches_the_closed_form(planar: jacobcli.Robot) -> None:
    q1, q2 = 0.7, -1.1
    lwa = planar_lwa(q1, q2)
    np.testing.assert_allclose(planar.jacobian("tip", [q1, q2]), lwa, atol=1e-12)
    c, s = math.cos(q1 + q2), math.sin(q1 + q2)
    rotation = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    local = np.vstack([rotation.T @ lwa[:3], rotation.T @ lwa[3:]])
    np.testing.assert_allclose(planar.jacobian("tip", [q1, q2], "local"), local, atol=1e-12)
    # WORLD: the velocity of the point at the world origin, v = p_joint x w per column
    joint2 = np.array([L1 * math.cos(q1), L1 * math.sin(q1), 0.0])
    world = lwa.copy()
    world[:3, 0] = 0.0
    world[:3, 1] = np.cross(joint2, [0.0, 0.0, 1.0])
    reference = jacobcli.Reference.WORLD
    np.testing.assert_allclose(planar.jacobian("tip", [q1, q2], reference), world, atol=1e-12)


def test_every_form_of_a_configuration_gives_the_same_jacobian(planar: jacobcli.Robot) -> None:
    expected = planar_lwa(0.3, 0.2)
    forms = [
        np.array([0.3, 0.2]),
        [0.3, 0.2],
        (0.3, 0.2),
        {"joint1": 0.3, "joint2": 0.2},
        np.array([0.3, 0.2], dtype=np.float32).astype(float),
    ]
    for q in forms:
        np.testing.assert_allclose(planar.jacobian("tip", q), expected, atol=1e-12)
    degrees = planar.configuration([math.degrees(0.3), math.degrees(0.2)], degrees=True)
    np.testing.assert_allclose(degrees, [0.3, 0.2], atol=1e-12)
    np.testing.assert_allclose(planar.jacobian("tip"), planar_lwa(0.0, 0.0), atol=1e-12)
    np.testing.assert_allclose(planar.jacobian("tip", "neutral"), planar_lwa(0.0, 0.0))
    assert planar.configuration("mid").tolist() == [0.0, 0.0]  # limits [-pi, pi]
    first, again = planar.configuration("random", seed=4), planar.configuration("random", seed=4)
    assert first.tolist() == again.tolist() and not np.allclose(first, 0.0)
    assert np.all(np.abs(first) <= math.pi)
    np.testing.assert_allclose(planar.jacobian("tip", np.array([1, 0])), planar_lwa(1.0, 0.0))


def test_bad_input_raises_the_jacob_error_tree_naming_the_file(planar: jacobcli.Robot) -> None:
    with pytest.raises(ConfigurationError, match=r"q has 3 values but the model needs nq = 2") as e:
        planar.jacobian("tip", [0.1, 0.2, 0.3])
    assert e.value.file == PLANAR
    with pytest.raises(ConfigurationError, match="NaN or infinite"):
        planar.jacobian("tip", [float("nan"), 0.0])
    with pytest.raises(ConfigurationError, match="no joint named 'elbow'"):
        planar.jacobian("tip", {"elbow": 1.0})
    with pytest.raises(ConfigurationError, match="unknown configuration keyword 'home'"):
        planar.jacobian("tip", "home")
    with pytest.raises(FrameNotFoundError, match="no frame named 'tcp'") as found:
        planar.jacobian("tcp", [0.0, 0.0])
    assert found.value.leaves == ["tip"]
    with pytest.raises(UsageError, match="unknown reference frame 'body'"):
        planar.jacobian("tip", [0.0, 0.0], "body")
    with pytest.raises(ConfigurationError, match=r"\(n, nq = 2\) array"):
        planar.jacobians("tip", np.zeros((3, 5)))
    with pytest.raises(ConfigurationError, match="NaN"):
        planar.jacobians("tip", np.array([[0.0, np.inf]]))
    with pytest.raises(InputError, match=r"no such file|not found|cannot"):
        jacobcli.load(SAMPLES / "no_such_robot.urdf")
    with pytest.raises(UsageError, match="root_joint"):
        jacobcli.load(PLANAR, root_joint="floating")
    assert issubclass(FrameNotFoundError, jacobcli.JacobError)


def test_the_fast_path_reuses_data_yet_returns_independent_arrays(planar: jacobcli.Robot) -> None:
    q = np.array([0.3, 0.2])
    first = planar.jacobian("tip", q)
    second = planar.jacobian("tip", np.array([1.0, -0.5]))
    np.testing.assert_allclose(first, planar_lwa(0.3, 0.2), atol=1e-12)  # not overwritten
    np.testing.assert_allclose(second, planar_lwa(1.0, -0.5), atol=1e-12)
    assert q.tolist() == [0.3, 0.2]  # the caller's array is not touched


def test_placement_matches_the_closed_form(planar: jacobcli.Robot) -> None:
    placement = planar.placement("tip", {"joint1": 0.4, "joint2": 0.5})
    x = L1 * math.cos(0.4) + L2 * math.cos(0.9)
    y = L1 * math.sin(0.4) + L2 * math.sin(0.9)
    np.testing.assert_allclose(placement.translation, [x, y, 0.0], atol=1e-12)
    np.testing.assert_allclose(placement.rpy, [0.0, 0.0, 0.9], atol=1e-12)


def _independent_check(robot: jacobcli.Robot, path: str, frame: str, count: int) -> None:
    """jacobians() at random configurations against the second implementation."""
    independent = IndependentKinematics(path)
    names = independent.actuated()
    rng = np.random.default_rng(3)
    values = [
        dict(zip(names, rng.uniform(-1.0, 1.0, len(names)), strict=True)) for _ in range(count)
    ]
    qs = np.array([robot.configuration(v) for v in values])
    labels = robot.velocity_labels
    for reference in ("local-world-aligned", "local", "world"):
        batch = robot.jacobians(frame, qs, reference)
        assert batch.shape == (count, 6, robot.nv)
        for jacobian, value in zip(batch, values, strict=True):
            rotation, position, lwa = independent.placement_and_jacobian(frame, value, labels)
            expected = in_reference(lwa, rotation, position, reference)
            np.testing.assert_allclose(jacobian, expected, atol=1e-10)


@pytest.mark.parametrize(
    ("relative", "frame"),
    [
        ("panda_description/urdf/panda.urdf", "panda_hand"),
        ("ur_description/urdf/ur5_robot.urdf", "tool0"),
        ("kinova_description/robots/kinova.urdf", "j2s6s200_end_effector"),
    ],
)
def test_batched_jacobians_match_the_independent_kinematics(relative: str, frame: str) -> None:
    path = str(erd(relative))
    robot = jacobcli.load(path)
    _independent_check(robot, path, frame, 40)


@pytest.mark.parametrize(
    ("name", "root_joint"),
    [
        ("arm7.urdf", "fixed"),
        ("arm7.urdf", "free-flyer"),
        ("arm7.urdf", "planar"),
        ("floating_base.urdf", "fixed"),
        ("mobile_base_planar.urdf", "fixed"),
        ("continuous_wheel.urdf", "fixed"),
        ("gripper_mimic.urdf", "fixed"),
        ("planar_2r.urdf", "fixed"),
    ],
)
def test_batched_jacobians_equal_the_loop_on_every_frame(name: str, root_joint: str) -> None:
    robot = jacobcli.load(SAMPLES / name, root_joint=root_joint)
    qs = robot.random_configurations(25, seed=7)
    for frame in robot.frames:
        for reference in ("local-world-aligned", "local", "world"):
            batch = robot.jacobians(frame, qs, reference)
            loop = np.array([robot.jacobian(frame, q, reference) for q in qs])
            np.testing.assert_allclose(batch, loop, atol=1e-12, rtol=1e-12)
            internal = robot.kinematics.frame_jacobian(
                qs[0], robot.frame(frame), jacobcli.Reference.parse(reference)
            )
            np.testing.assert_array_equal(robot.jacobian(frame, qs[0], reference), internal)


def test_batched_jacobians_take_lists_and_empty_stacks(planar: jacobcli.Robot) -> None:
    listed = planar.jacobians("tip", [[0.3, 0.2], {"joint1": 1.0}, "neutral"])
    np.testing.assert_allclose(listed[0], planar_lwa(0.3, 0.2), atol=1e-12)
    np.testing.assert_allclose(listed[1], planar_lwa(1.0, 0.0), atol=1e-12)
    np.testing.assert_allclose(listed[2], planar_lwa(0.0, 0.0), atol=1e-12)
    assert planar.jacobians("tip", np.zeros((0, 2))).shape == (0, 6, 2)
    assert planar.jacobians("base_link", np.zeros((4, 2))).tolist() == np.zeros((4, 6, 2)).tolist()


def test_fd_check_passes_on_a_correct_arm_with_the_clis_numbers(planar: jacobcli.Robot) -> None:
    result = jacobcli.fd_check(planar, "tip", samples=5, seed=2)
    assert result.passed and result.fd_passed
    assert len(result.configurations) == 5
    assert result.worst.max_abs < 1e-7
    assert result.seed == 2
    method = planar.fd_check("tip", samples=5, seed=2)
    assert method.worst.max_abs == result.worst.max_abs
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "jacobcli",
            "fd-check",
            PLANAR,
            "-f",
            "tip",
            "-n",
            "5",
            "--seed",
            "2",
            "--json",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    document = json.loads(done.stdout)
    assert document["result"]["passed"] is True
    with pytest.raises(UsageError, match="eps"):
        planar.fd_check("tip", eps=2.0)


def test_svd_of_the_linear_rows_is_the_closed_form(planar: jacobcli.Robot) -> None:
    report = planar.svd("tip", [0.3, 1.2], task="vx,vy")
    evaluation = report.evaluations[0]
    sigma = evaluation.singular_values
    # det J_xy = l1 l2 sin(q2): the product of the two singular values
    assert math.isclose(sigma[0] * sigma[1], L1 * L2 * abs(math.sin(1.2)), rel_tol=1e-9)
    assert evaluation.rank == 2 and report.generic_rank == 2
    stretched = planar.svd("tip", [0.3, 0.0], task="vx,vy").evaluations[0]
    assert stretched.singular  # q2 = 0: the arm is straight
    assert len(planar.svd("tip", samples=4).evaluations) == 4


def test_ik_step_solves_the_twist_in_one_damped_step(planar: jacobcli.Robot) -> None:
    twist = [0.05, -0.02, 0.0, 0.0, 0.0, 0.0]
    run = planar.ik_step("tip", [0.3, 0.9], twist=twist, task="vx,vy", damping=0.0)
    expected = np.linalg.solve(planar_lwa(0.3, 0.9)[:2], twist[:2])
    np.testing.assert_allclose(run.step.qdot, expected, atol=1e-9)
    np.testing.assert_allclose(run.step.achieved, twist[:2], atol=1e-9)
    target = planar.placement("tip", [0.5, 0.7]).translation
    loop = jacobcli.ik_step(planar, "tip", [0.3, 0.9], target_xyz=target, iterations=200, gain=50.0)
    assert loop.converged
    np.testing.assert_allclose(planar.placement("tip", loop.q_final).translation, target, atol=1e-3)
    with pytest.raises(UsageError, match="exactly one target"):
        planar.ik_step("tip", twist=twist, target_xyz=[1.0, 0.0, 0.0])


def test_torque_is_the_transposed_jacobian_times_the_wrench(planar: jacobcli.Robot) -> None:
    wrench = [3.0, -1.0, 0.0, 0.0, 0.0, 0.5]
    report = planar.torque("tip", wrench, [0.3, 0.2])
    np.testing.assert_allclose(
        report.evaluations[0].total, planar_lwa(0.3, 0.2).T @ wrench, atol=1e-12
    )
    with pytest.raises(UsageError, match="6 finite numbers"):
        planar.torque("tip", [1.0, 2.0])


def test_compare_passes_jacobs_own_matrix_and_diagnoses_a_local_one(
    planar: jacobcli.Robot,
) -> None:
    q = [0.3, 0.2]
    passed = planar.compare(planar.jacobian("tip", q), q, frame="tip")
    assert passed.passed and passed.max_error < 1e-12
    local = planar.jacobian("tip", q, "local")
    failed = jacobcli.compare(planar, local, q, frame="tip")
    assert not failed.passed
    assert failed.diagnosis and failed.diagnosis[0].reference == "local"
    several = planar.compare(
        planar.jacobians("tip", [[0.1, 0.2], [0.4, -0.3]]), [[0.1, 0.2], [0.4, -0.3]]
    )
    assert several.passed and [s.label for s in several.samples] == ["q[0]", "q[1]"]
    with pytest.raises(UsageError, match="2 Jacobians but 1 configurations"):
        planar.compare(np.zeros((2, 6, 2)), [0.1, 0.2])


def test_diff_of_a_file_with_itself_and_with_a_longer_link(tmp_path) -> None:
    same = jacobcli.diff(PLANAR, PLANAR, samples=3)
    assert same.identical
    longer = tmp_path / "longer.urdf"
    longer.write_text(
        (SAMPLES / "planar_2r.urdf")
        .read_text()
        .replace(
            '<origin xyz="0.5 0 0" rpy="0 0 0"/>\n  </joint>',
            '<origin xyz="0.6 0 0" rpy="0 0 0"/>\n  </joint>',
        ),
        encoding="utf-8",
    )
    changed = jacobcli.diff(PLANAR, longer, samples=3, seed=1)
    tip = next(f for f in changed.frames if f.frame == "tip")
    assert math.isclose(tip.max_position, 0.1, rel_tol=1e-9)
    violations = jacobcli.diff_violations(changed, max_pose_change=0.05)
    assert {v.frame for v in violations} == {"tip", "tip_joint"}  # the link and its joint frame
    with pytest.raises(UsageError, match="non-negative"):
        jacobcli.diff_violations(changed, max_pose_change=-1.0)


def test_check_returns_the_report_with_findings() -> None:
    clean = jacobcli.check(PLANAR, frames="tip", no_config=True)
    assert clean.exit_code() == 0 and clean.findings() == []
    failing = SAMPLES / "rules" / "J111_zero-axis_fail.urdf"
    report = jacobcli.check([failing], no_config=True)
    assert report.exit_code() == 1
    assert "J111" in {f.rule_id for f in report.findings()}
    assert all(isinstance(f, jacobcli.Finding) for f in report.findings())
    ignored = jacobcli.check(failing, ignore="J111", no_config=True)
    assert "J111" not in {f.rule_id for f in ignored.findings()}
    only = jacobcli.check(failing, select=["J1"], no_config=True)
    assert {f.rule_id[:2] for f in only.findings()} == {"J1"}


def test_robot_methods_are_the_module_functions() -> None:
    for name in ("fd_check", "svd", "ik_step", "torque", "compare"):
        assert getattr(jacobcli.Robot, name) is getattr(jacobcli, name)


def test_the_api_is_listed_once_documented_and_typed() -> None:
    import inspect

    from jacobcli import api

    assert sorted(jacobcli._API) == api.__all__
    for name in api.__all__:
        value = getattr(jacobcli, name)
        assert value is getattr(api, name)
        assert inspect.getdoc(value), f"{name} has no docstring"
        if inspect.isfunction(value):
            signature = inspect.signature(value)
            assert signature.return_annotation is not inspect.Signature.empty, name
            if len(signature.parameters) > 1:
                assert "Args:" in (value.__doc__ or ""), f"{name}'s docstring has no Args"
    with pytest.raises(AttributeError):
        jacobcli.no_such_name  # noqa: B018
