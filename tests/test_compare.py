"""jacob compare: each classic convention mistake is diagnosed on real robots; correct passes."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from conftest import SAMPLES, erd

from jacobcli.commands.compare import compare_jacobians, urdf_column_order
from jacobcli.commands.compare_bank import ReferenceBank
from jacobcli.kinematics.configuration import random_configuration
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot
from jacobcli.loading.user_jacobians import UserSample

LWA, WORLD, LOCAL = Reference.LOCAL_WORLD_ALIGNED, Reference.WORLD, Reference.LOCAL


def _setup(path: Path, count: int = 4, seed: int = 3):
    robot = load_robot(LoadOptions(str(path)))
    rng = np.random.default_rng(seed)
    return robot, [random_configuration(robot, rng) for _ in range(count)]


@pytest.fixture(scope="module")
def panda():
    return _setup(erd("panda_description/urdf/panda.urdf"))


@pytest.fixture(scope="module")
def ur5():
    return _setup(erd("ur_description/urdf/ur5_robot.urdf"))


@pytest.fixture(scope="module")
def arm7():
    return _setup(SAMPLES / "arm7.urdf")


def _samples(qs, make, joints=None):
    return [
        UserSample(f"s{i}", make(q), q_vector=tuple(q), joints=joints) for i, q in enumerate(qs)
    ]


def _run(setup, frame, make, declared=LWA, joints=None, rows=None):
    robot, qs = setup
    return compare_jacobians(
        robot, frame, declared, _samples(qs, make, joints), 1e-6, 1e-6, rows=rows
    )


def _only(result):
    assert not result.passed
    assert len(result.diagnosis) == 1, [e.messages for e in result.diagnosis]
    return result.diagnosis[0]


def _jac(setup, frame, reference=LWA):
    robot, _ = setup
    ref = robot.frame(frame)
    return lambda q: robot.frame_jacobian(q, ref, reference)


@pytest.mark.parametrize(
    ("name", "frame"), [("panda", "panda_hand"), ("ur5", "tool0"), ("arm7", "tcp")]
)
@pytest.mark.parametrize("reference", [LWA, WORLD, LOCAL])
def test_correct_jacobian_passes(request, name, frame, reference):
    setup = request.getfixturevalue(name)
    result = _run(setup, frame, _jac(setup, frame, reference), declared=reference)
    assert result.passed and result.max_error == 0.0
    assert result.diagnosis == () and len(result.samples) == 4


@pytest.mark.parametrize(("actual", "word"), [(WORLD, "WORLD"), (LOCAL, "LOCAL")])
def test_wrong_reference_is_named(panda, actual, word):
    found = _only(_run(panda, "panda_hand", _jac(panda, "panda_hand", actual)))
    assert found.kinds == ("reference",) and found.reference == actual.value
    assert found.messages[0] == f"matches {word}, you declared LOCAL_WORLD_ALIGNED"
    assert found.residual < 1e-12


def test_angular_first_rows(ur5):
    jac = _jac(ur5, "tool0")
    found = _only(_run(ur5, "tool0", lambda q: np.vstack([jac(q)[3:], jac(q)[:3]])))
    assert found.kinds == ("row-order",)
    assert "[w, v]" in found.messages[0]


def test_declared_wv_rows_are_honoured(ur5):
    jac = _jac(ur5, "tool0")
    assert _run(ur5, "tool0", lambda q: np.vstack([jac(q)[3:], jac(q)[:3]]), rows="wv").passed


def test_transposed_square_matrix(ur5):
    jac = _jac(ur5, "tool0")
    found = _only(_run(ur5, "tool0", lambda q: jac(q).T))
    assert found.kinds == ("transposed",)


def test_transposed_panda_shape(panda):
    jac = _jac(panda, "panda_hand")
    result = _run(panda, "panda_hand", lambda q: jac(q).T)
    assert result.shape_problem is not None and math.isinf(result.max_error)
    assert _only(result).kinds == ("transposed",)


def test_degrees(arm7):
    jac = _jac(arm7, "tcp")
    found = _only(_run(arm7, "tcp", lambda q: jac(q) * math.pi / 180))
    assert found.kinds == ("scale",) and "pi/180" in found.messages[0]


def test_angular_rows_in_degrees_per_second(panda):
    jac = _jac(panda, "panda_hand")
    scale = np.array([1, 1, 1, 180 / math.pi, 180 / math.pi, 180 / math.pi])[:, None]
    found = _only(_run(panda, "panda_hand", lambda q: jac(q) * scale))
    assert found.kinds == ("scale",) and "angular rows" in found.messages[0]
    assert "180/pi" in found.messages[0]


def test_flange_instead_of_tcp_solves_the_offset(arm7):
    found = _only(_run(arm7, "tcp", _jac(arm7, "flange")))
    assert found.kinds == ("offset",)
    np.testing.assert_allclose(found.offset, [0, 0, -0.107], atol=1e-9)
    assert found.offset_frames[0] == "flange"
    assert (
        "0.107 m along -z" in found.messages[0]
        and "using flange instead of tcp" in (found.messages[0])
    )


def test_tcp_instead_of_flange_linear_rows_only(arm7):
    jac = _jac(arm7, "tcp")
    found = _only(_run(arm7, "flange", lambda q: jac(q)[:3]))
    np.testing.assert_allclose(found.offset, [0, 0, 0.107], atol=1e-9)
    assert found.offset_frames == ("tcp", "tcp_joint")


def test_panda_hand_instead_of_tcp(panda):
    found = _only(_run(panda, "panda_hand_tcp", _jac(panda, "panda_hand")))
    np.testing.assert_allclose(found.offset, [0, 0, -0.1034], atol=1e-9)
    assert "panda_hand" in found.offset_frames


def test_another_frame_in_local(arm7):
    found = _only(_run(arm7, "tcp", _jac(arm7, "link5", LOCAL), declared=LOCAL))
    assert found.kinds == ("frame",) and "link5" in found.frame_twins


def test_permuted_columns_found(arm7):
    jac = _jac(arm7, "tcp")
    order = [1, 0, 2, 3, 4, 6, 5]
    found = _only(_run(arm7, "tcp", lambda q: jac(q)[:, order]))
    assert found.kinds == ("columns",) and found.column_map == tuple(order)
    assert "column 0 is joint2" in found.messages[0]


def test_urdf_declaration_order_is_named(tmp_path, arm7):
    text = (SAMPLES / "arm7.urdf").read_text()
    start, end = text.index('  <joint name="joint1"'), text.index('  <link name="link1">')
    block = text[start:end]
    text = text[:start] + text[end:]
    at = text.index('  <joint name="flange_joint"')
    shuffled = tmp_path / "shuffled.urdf"
    shuffled.write_text(text[:at] + block + text[at:])
    setup = _setup(shuffled)
    robot, _ = setup
    order = list(urdf_column_order(robot))
    assert order != sorted(order)
    jac = _jac(setup, "tcp")
    found = _only(_run(setup, "tcp", lambda q: jac(q)[:, order]))
    assert found.messages[0].startswith("columns are in URDF declaration order")
    named = [robot.velocity_labels()[i] for i in order]
    assert _run(setup, "tcp", lambda q: jac(q)[:, order], joints=tuple(named)).passed


def test_two_mistakes_together(panda):
    jac = _jac(panda, "panda_hand", WORLD)
    found = _only(_run(panda, "panda_hand", lambda q: np.vstack([jac(q)[3:], jac(q)[:3]])))
    assert set(found.kinds) == {"row-order", "reference"}


def test_nq_sized_columns(tmp_path):
    setup = _setup(SAMPLES / "continuous_wheel.urdf")
    robot, qs = setup
    dq_dv = ReferenceBank(robot, tuple(qs)).dq_dv()
    ref = robot.frame("tool")
    mats = {i: robot.frame_jacobian(q, ref, LWA) @ dq_dv[i].T for i, q in enumerate(qs)}
    samples = [UserSample(f"s{i}", mats[i], q_vector=tuple(q)) for i, q in enumerate(qs)]
    result = compare_jacobians(robot, "tool", LWA, samples)
    found = _only(result)
    assert found.kinds == ("nq-columns",) and "nq = 7" in found.messages[0]


def test_noise_is_not_explained(arm7):
    rng = np.random.default_rng(0)
    jac = _jac(arm7, "tcp")
    result = _run(arm7, "tcp", lambda q: jac(q) + 1e-4 * rng.standard_normal((6, 7)))
    assert not result.passed and result.diagnosis == ()
    assert result.closest[0].mistakes == 0 and result.closest[0].residual < 1e-3


def test_missing_column_that_moves_the_frame_fails(panda):
    robot, _ = panda
    jac = _jac(panda, "panda_hand")
    names = tuple(robot.velocity_labels()[1:])
    result = _run(panda, "panda_hand", lambda q: jac(q)[:, 1:], joints=names)
    assert not result.passed
    assert result.samples[0].worst[1] == "panda_joint1"
