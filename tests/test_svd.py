"""jacob svd: closed forms on the planar 2R arm, known UR5 singularities, CLI and JSON."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from conftest import SAMPLES, erd, validate_output

from jacobcli.commands.svd import (
    generic_rank,
    structural_rank,
    svd_at,
    svd_report,
    svd_statistics,
)
from jacobcli.kinematics.configuration import Configuration
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot
from jacobcli.numerics.tasks import make_task

L1, L2 = 1.0, 0.5
LWA = Reference.LOCAL_WORLD_ALIGNED


@pytest.fixture(scope="module")
def planar():
    return load_robot(LoadOptions(location=str(SAMPLES / "planar_2r.urdf")))


@pytest.fixture(scope="module")
def ur5():
    return load_robot(LoadOptions(location=str(erd("ur_description/urdf/ur5_robot.urdf"))))


def planar_jacobian(q1: float, q2: float) -> np.ndarray:
    """Closed-form [vx; vy] Jacobian of the 2R tip."""
    s1, c1, s12, c12 = math.sin(q1), math.cos(q1), math.sin(q1 + q2), math.cos(q1 + q2)
    return np.array([[-L1 * s1 - L2 * s12, -L2 * s12], [L1 * c1 + L2 * c12, L2 * c12]])


@pytest.mark.parametrize("q", [(0.3, 0.5), (-1.2, 2.0), (2.5, -0.7), (0.0, 1.5707963)])
def test_planar_manipulability_and_condition_match_closed_form(planar, q) -> None:
    e = svd_at(planar, planar.frame("tip"), LWA, np.array(q), make_task("vx,vy"))
    assert e.manipulability == pytest.approx(L1 * L2 * abs(math.sin(q[1])), rel=1e-9)
    closed = planar_jacobian(*q)
    assert e.condition_number == pytest.approx(np.linalg.cond(closed), rel=1e-9)
    np.testing.assert_allclose(e.singular_values, np.linalg.svd(closed, compute_uv=False))
    assert (e.rank, e.generic_rank, e.singular, e.nullspace_dim) == (2, 2, False, 0)


@pytest.mark.parametrize("q2", [0.0, math.pi])
def test_planar_is_singular_exactly_at_stretched_and_folded(planar, q2) -> None:
    e = svd_at(planar, planar.frame("tip"), LWA, np.array([0.0, q2]), make_task("vx,vy"))
    assert (e.rank, e.generic_rank, e.rank_deficiency, e.singular) == (1, 2, 1, True)
    assert e.nullspace_dim == 1
    assert e.min_singular_value < 1e-12
    # at q1 = 0 the arm lies along x: the lost tip direction is radial (vx)
    assert abs(e.left_vectors[0, 1]) == pytest.approx(1.0)
    # and the joint combination that does nothing moves the joints in ratio l2 : -(l1 + l2)
    right = e.right_vectors[:, 1]
    expected = np.array([L2, -(L1 + L2)]) if q2 == 0 else np.array([L2, -(L2 - L1)])
    assert abs(right @ expected / np.linalg.norm(expected)) == pytest.approx(1.0)
    near = svd_at(planar, planar.frame("tip"), LWA, np.array([0.0, q2 + 0.05]), make_task("vx,vy"))
    assert not near.singular


def test_planar_full_task_has_generic_rank_two_not_six(planar) -> None:
    frame = planar.frame("tip")
    assert generic_rank(planar, frame, LWA, make_task("all")) == 2
    e = svd_at(planar, frame, LWA, np.array([0.4, 0.9]), make_task("all"))
    assert (e.rank, e.generic_rank, e.singular) == (2, 2, False)
    assert e.singular_values.shape == (2,)
    assert generic_rank(planar, frame, LWA, make_task("vz")) == 0


def test_ur5_wrist_and_elbow_singularities_drop_rank_by_one(ur5) -> None:
    frame = ur5.frame("tool0")
    generic = np.array([0.1, -1.0, 1.2, -0.5, 1.0, 0.3])
    wrist = generic.copy()
    wrist[4] = 0.0
    elbow = generic.copy()
    elbow[2] = 0.0
    for reference in (LWA, Reference.LOCAL):
        report = svd_report(
            ur5,
            frame,
            reference,
            [
                Configuration("generic", generic),
                Configuration("wrist", wrist),
                Configuration("elbow", elbow),
            ],
        )
        ranks = {e.label: (e.rank, e.singular) for e in report.evaluations}
        assert report.generic_rank == 6
        assert ranks == {"generic": (6, False), "wrist": (5, True), "elbow": (5, True)}
    assert report.statistics is not None
    assert report.statistics.worst_label in ("wrist", "elbow")
    assert report.statistics.near_singular_fraction == pytest.approx(2 / 3)


def test_weights_scale_the_angular_rows(planar) -> None:
    frame = planar.frame("tip")
    q = np.array([0.2, 0.7])
    plain = svd_at(planar, frame, LWA, q, make_task("vx,vy,wz"))
    scaled = svd_at(planar, frame, LWA, q, make_task("vx,vy,wz", length_scale=0.5))
    jac = planar.frame_jacobian(q, frame, LWA)[[0, 1, 5]]
    jac[2] *= 0.5
    np.testing.assert_allclose(scaled.singular_values, np.linalg.svd(jac, compute_uv=False))
    assert not np.allclose(plain.singular_values, scaled.singular_values)


def test_statistics_are_order_statistics(planar) -> None:
    frame = planar.frame("tip")
    evaluations = [
        svd_at(planar, frame, LWA, np.array([0.0, q2]), make_task("vx,vy"), label=f"q2={q2}")
        for q2 in (0.3, 1.0, 2.0, 0.001)
    ]
    stats = svd_statistics(evaluations, near_singular=0.01)
    sigmas = sorted(e.min_singular_value for e in evaluations)
    assert stats.min_sigma_min == sigmas[0] and stats.max_sigma_min == sigmas[-1]
    assert stats.median_sigma_min == pytest.approx(np.median(sigmas))
    assert stats.worst_label == "q2=0.001" and stats.near_singular_fraction == 0.25


def test_cli_json_is_valid_and_flags_mixed_units(jacob, output_schema) -> None:
    run = jacob(
        [
            "svd",
            SAMPLES / "planar_2r.urdf",
            "-f",
            "tip",
            "--joint",
            "joint2=0.5",
            "--samples",
            "3",
            "--seed",
            "7",
            "--json",
        ]
    )
    assert run.code == 0, run.stderr
    document = run.json()
    validate_output(document, output_schema)
    result = document["result"]
    assert result["mixed_units"] is True
    assert "mixes linear" in run.stderr
    assert any("mixes linear" in w for w in document["warnings"])
    assert result["generic_rank"] == 2 and len(result["evaluations"]) == 4
    first = result["evaluations"][0]
    assert first["right_vectors"]["rows"] == ["joint1", "joint2"]
    assert first["left_vectors"]["rows"] == ["vx", "vy", "vz", "wx", "wy", "wz"]
    assert result["statistics"]["count"] == 4
    assert document["settings"]["seed"] == 7


def test_cli_min_sigma_gate(jacob, tmp_path) -> None:
    q_file = tmp_path / "q.json"
    q_file.write_text(json.dumps([[0.0, 0.8], [0.0, 0.0]]))
    args = ["svd", SAMPLES / "planar_2r.urdf", "-f", "tip", "--task", "vx,vy", "--q-file", q_file]
    failing = jacob([*args, "--min-sigma", "0.01", "--json"])
    assert failing.code == 1
    assert failing.json()["result"]["gate"]["failed"] is True
    assert [e["singular"] for e in failing.json()["result"]["evaluations"]] == [False, True]
    assert "mixes linear" not in failing.stderr
    passing = jacob([*args[:-2], "--joint", "joint2=0.8", "--min-sigma", "0.01"])
    assert passing.code == 0 and "not singular" in passing.stdout
    assert jacob([*args, "--weights", "1,2,3"]).code == 2


def test_structural_rank_names_coincident_joints_not_redundancy() -> None:
    broken = load_robot(LoadOptions(location=str(SAMPLES / "broken" / "coincident_axes.urdf")))
    found = structural_rank(broken, broken.default_frame())
    assert (found.generic_rank, found.expected_rank, found.deficient) == (5, 6, True)
    assert found.dependent_groups == (("joint2", "joint3"),)
    arm7 = load_robot(LoadOptions(location=str(SAMPLES / "arm7.urdf")))
    redundant = structural_rank(arm7, arm7.frame("tcp"))
    assert (redundant.generic_rank, redundant.expected_rank, redundant.deficient) == (6, 6, False)
    assert redundant.dependent_groups == () and len(redundant.supporting_joints) == 7
