"""Configurations: --q, --joint, --q-file, keywords, --degrees, limits and clean errors."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from conftest import SAMPLES

from jacobcli.errors import ConfigurationError
from jacobcli.kinematics.configuration import (
    UNBOUNDED_TRANSLATION_BOX,
    ConfigurationRequest,
    mid_range,
    parse_joint_assignments,
    parse_q_text,
    random_configuration,
    resolve_configurations,
)
from jacobcli.loading.loader import LoadOptions, load_robot

pytestmark = pytest.mark.usefixtures("clean_env")  # no NO_COLOR, JACOB_*, ROS paths

PLANAR = SAMPLES / "planar_2r.urdf"
WHEEL = SAMPLES / "continuous_wheel.urdf"


@pytest.fixture(scope="module")
def planar():
    return load_robot(LoadOptions(str(PLANAR)))


@pytest.fixture(scope="module")
def wheel():
    return load_robot(LoadOptions(str(WHEEL)))


def resolve(robot, **request):
    return resolve_configurations(robot, ConfigurationRequest(**request))


def only_q(robot, **request) -> np.ndarray:
    (configuration,) = resolve(robot, **request).configurations
    return configuration.q


# ----- parsing ------------------------------------------------------------------------------


def test_parse_q_text_accepts_commas_and_spaces() -> None:
    assert parse_q_text("0.1,-2, 3e-1  4") == [0.1, -2.0, 0.3, 4.0]
    with pytest.raises(ConfigurationError, match="numbers separated by commas"):
        parse_q_text("0.1,abc")


def test_parse_joint_assignments() -> None:
    assert parse_joint_assignments(["a=1", " b =-0.5"]) == {"a": 1.0, "b": -0.5}
    for bad in ("a", "=1", "a=x"):
        with pytest.raises(ConfigurationError):
            parse_joint_assignments([bad])


# ----- vectors and joint values ------------------------------------------------------------


def test_q_vector_of_length_nq(planar) -> None:
    np.testing.assert_array_equal(only_q(planar, q_values=[0.1, 0.2]), [0.1, 0.2])
    with pytest.raises(ConfigurationError, match=r"3 values but the model needs nq = 2"):
        resolve(planar, q_values=[0.1, 0.2, 0.3])
    with pytest.raises(ConfigurationError, match="NaN or infinite"):
        resolve(planar, q_values=[math.nan, 0.0])
    with pytest.raises(ConfigurationError, match="NaN or infinite"):
        resolve(planar, q_values=[0.0, math.inf])


def test_q_vector_in_degrees(planar) -> None:
    q = only_q(planar, q_values=[90, -45], degrees=True)
    np.testing.assert_allclose(q, [math.pi / 2, -math.pi / 4])


def test_q_vector_normalises_continuous_pairs(wheel) -> None:
    labels = wheel.configuration_labels()
    raw = [0.0] * wheel.nq
    raw[labels.index("turntable_joint:cos")] = 3.0
    raw[labels.index("turntable_joint:sin")] = 4.0
    raw[labels.index("spindle_joint:cos")] = 1.0
    q = only_q(wheel, q_values=raw)
    assert q[labels.index("turntable_joint:cos")] == pytest.approx(0.6)
    assert q[labels.index("turntable_joint:sin")] == pytest.approx(0.8)


def test_joint_values_set_continuous_cos_sin(wheel) -> None:
    q = only_q(wheel, joint_values={"turntable_joint": 2.0, "elbow_joint": 0.3})
    labels = wheel.configuration_labels()
    assert q[labels.index("turntable_joint:cos")] == pytest.approx(math.cos(2.0))
    assert q[labels.index("turntable_joint:sin")] == pytest.approx(math.sin(2.0))
    assert q[labels.index("elbow_joint")] == pytest.approx(0.3)
    assert q[labels.index("spindle_joint:cos")] == 1.0  # the rest stays neutral
    q_deg = only_q(wheel, joint_values={"turntable_joint": 90.0}, degrees=True)
    assert q_deg[labels.index("turntable_joint:sin")] == pytest.approx(1.0)


def test_joint_value_errors(planar) -> None:
    with pytest.raises(ConfigurationError, match=r"no joint named 'nope'.*joint1, joint2"):
        resolve(planar, joint_values={"nope": 1.0})
    with pytest.raises(ConfigurationError, match="not finite"):
        resolve(planar, joint_values={"joint1": math.nan})


def test_mimic_joint_cannot_be_set_directly() -> None:
    robot = load_robot(LoadOptions(str(SAMPLES / "gripper_mimic.urdf")))
    with pytest.raises(ConfigurationError, match="mimics 'left_finger_joint'"):
        resolve(robot, joint_values={"right_finger_joint": 0.01})


def test_multi_dof_joint_needs_q() -> None:
    robot = load_robot(LoadOptions(str(SAMPLES / "floating_base.urdf")))
    with pytest.raises(ConfigurationError, match="free-flyer joint with nq = 7: use --q"):
        resolve(robot, joint_values={"root_joint": 0.1})


# ----- q files --------------------------------------------------------------------------------


def test_q_file_json_forms(planar, tmp_path) -> None:
    single = tmp_path / "one.json"
    single.write_text("[0.1, 0.2]")
    many = tmp_path / "many.json"
    many.write_text(json.dumps([[0.1, 0.2], {"joint2": 0.5}, [0.0, -0.3]]))
    obj = tmp_path / "obj.json"
    obj.write_text(json.dumps({"joint1": 0.7}))
    assert [c.q.tolist() for c in resolve(planar, q_file=single).configurations] == [[0.1, 0.2]]
    configurations = resolve(planar, q_file=many).configurations
    assert [c.label for c in configurations] == ["many.json[0]", "many.json[1]", "many.json[2]"]
    assert [c.q.tolist() for c in configurations] == [[0.1, 0.2], [0.0, 0.5], [0.0, -0.3]]
    np.testing.assert_array_equal(only_q(planar, q_file=obj), [0.7, 0.0])


def test_q_file_npy(planar, tmp_path) -> None:
    path = tmp_path / "qs.npy"
    np.save(path, np.array([[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]]))
    qs = [c.q.tolist() for c in resolve(planar, q_file=path).configurations]
    assert qs == [[0.1, 0.2], [0.3, 0.4], [0.5, 0.6]]
    one = tmp_path / "one.npy"
    np.save(one, np.array([10.0, 20.0]))
    np.testing.assert_allclose(only_q(planar, q_file=one, degrees=True), np.radians([10, 20]))


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("[0.1, 0.2, 0.3]", "needs nq = 2"),
        ("{not json", "not valid JSON"),
        ('[[0.1, 0.2], "x"]', "neither a list of numbers"),
        ('{"joint1": "a"}', "not a number"),
        ('{"joint1": true}', "not a number"),
        ('{"ghost": 1}', "no joint named 'ghost'"),
        ("[NaN, 0]", "NaN or infinite"),
        ('["a", "b"]', "neither a list of numbers"),
        ("[true, false]", "neither a list of numbers"),
        ("[[0.1, [0.2]]]", "neither a list of numbers"),
        ("[]", "holds no configurations"),
        ("7", "neither a list of numbers"),
    ],
)
def test_q_file_errors(planar, tmp_path, content, message) -> None:
    path = tmp_path / "bad.json"
    path.write_text(content)
    with pytest.raises(ConfigurationError, match=message):
        resolve(planar, q_file=path)


def test_q_file_error_names_the_entry(planar, tmp_path) -> None:
    path = tmp_path / "qs.json"
    path.write_text("[[0.1, 0.2], [0.1]]")
    with pytest.raises(ConfigurationError, match=r"^qs.json\[1\] has 1 values"):
        resolve(planar, q_file=path)


@pytest.mark.parametrize(
    "array",
    [np.array(["a", "b"]), np.zeros((1, 1, 2)), np.array([True, False])],
    ids=["strings", "3-D", "booleans"],
)
def test_q_file_npy_must_be_numbers(planar, tmp_path, array) -> None:
    path = tmp_path / "bad.npy"
    np.save(path, array)
    with pytest.raises(ConfigurationError, match="1-D or 2-D array of numbers"):
        resolve(planar, q_file=path)


def test_zero_quaternion_and_zero_cos_sin_are_errors(wheel) -> None:
    floating = load_robot(LoadOptions(str(SAMPLES / "floating_base.urdf")))
    with pytest.raises(ConfigurationError, match="quaternion of joint 'root_joint' is zero"):
        resolve(floating, q_values=[0.0] * floating.nq)
    with pytest.raises(ConfigurationError, match=r"\(cos, sin\) pair of joint 'turntable_joint'"):
        resolve(wheel, q_values=[0.0] * wheel.nq)


def test_q_file_missing(planar, tmp_path) -> None:
    with pytest.raises(ConfigurationError, match="no such file"):
        resolve(planar, q_file=tmp_path / "absent.json")


# ----- keywords -------------------------------------------------------------------------------


def test_neutral_and_mid(planar) -> None:
    np.testing.assert_array_equal(only_q(planar), [0.0, 0.0])
    arm = load_robot(LoadOptions(str(SAMPLES / "arm7.urdf")))
    mid = only_q(arm, keyword="mid")
    for joint in arm.joints:
        assert mid[joint.idx_q] == pytest.approx(0.5 * (joint.lower[0] + joint.upper[0]))
    with pytest.raises(ConfigurationError, match="unknown configuration keyword"):
        resolve(planar, keyword="middle")


def test_mid_leaves_continuous_joints_neutral(wheel) -> None:
    q = mid_range(wheel)
    labels = wheel.configuration_labels()
    assert q[labels.index("turntable_joint:cos")] == 1.0
    assert q[labels.index("turntable_joint:sin")] == 0.0


def test_random_is_seeded_and_explicit_configurations_come_first(planar) -> None:
    a = resolve(planar, keyword="random", seed=5).configurations
    b = resolve(planar, keyword="random", seed=5).configurations
    c = resolve(planar, keyword="random", seed=6).configurations
    assert len(a) == 1 and a[0].label == "random[0]"
    np.testing.assert_array_equal(a[0].q, b[0].q)
    assert not np.array_equal(a[0].q, c[0].q)
    mixed = resolve(planar, q_values=[0.1, 0.2], samples=3, seed=1).configurations
    assert [m.label for m in mixed] == ["q", "random[0]", "random[1]", "random[2]"]


@pytest.mark.parametrize(
    ("file", "root"),
    [
        ("continuous_wheel.urdf", "free-flyer"),
        ("floating_base.urdf", "fixed"),
        ("mobile_base_planar.urdf", "fixed"),
        ("arm7.urdf", "planar"),
    ],
)
def test_random_configurations_are_valid(file, root) -> None:
    robot = load_robot(LoadOptions(str(SAMPLES / file), root_joint=root))
    rng = np.random.default_rng(2024)
    seen_cos: list[float] = []
    translations: list[float] = []
    for _ in range(200):
        q = random_configuration(robot, rng)
        assert q.shape == (robot.nq,) and np.all(np.isfinite(q))
        for joint in robot.joints:
            block = q[joint.idx_q : joint.idx_q + joint.nq]
            if joint.kind == "free-flyer":
                assert np.all(np.abs(block[:3]) <= UNBOUNDED_TRANSLATION_BOX)
                assert np.linalg.norm(block[3:]) == pytest.approx(1.0, abs=1e-12)
                translations.extend(block[:3])
            elif joint.kind == "planar":
                assert np.all(np.abs(block[:2]) <= UNBOUNDED_TRANSLATION_BOX)
                assert np.linalg.norm(block[2:]) == pytest.approx(1.0, abs=1e-12)
                translations.extend(block[:2])
            elif joint.kind == "continuous":
                assert np.linalg.norm(block) == pytest.approx(1.0, abs=1e-12)
                seen_cos.append(block[0])
            elif joint.nq == 1:
                assert joint.lower[0] <= block[0] <= joint.upper[0]
    if seen_cos:  # the angle covers [-pi, pi], so cos reaches both ends
        assert min(seen_cos) < -0.95 and max(seen_cos) > 0.95
    if translations:  # and the translations fill the box
        box = UNBOUNDED_TRANSLATION_BOX
        assert min(translations) < -0.9 * box and max(translations) > 0.9 * box


def test_random_never_uses_pinocchio_random_configuration(monkeypatch, wheel) -> None:
    import pinocchio as pin

    def forbidden(*args, **kwargs):
        raise AssertionError("pin.randomConfiguration called")

    monkeypatch.setattr(pin, "randomConfiguration", forbidden)
    assert len(resolve(wheel, keyword="random", samples=4).configurations) == 4


# ----- limits ---------------------------------------------------------------------------------


def test_outside_limits_warns_or_fails_when_strict(planar) -> None:
    resolved = resolve(planar, q_values=[4.0, 0.0])
    (warning,) = resolved.warnings
    assert "joint1 = 4 outside [-3.14159, 3.14159]" in warning
    with pytest.raises(ConfigurationError, match="outside the limits"):
        resolve(planar, q_values=[4.0, 0.0], strict_limits=True)
    assert resolve(planar, q_values=[3.0, -3.0], strict_limits=True).warnings == ()


# ----- through the CLI ------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--q", "1,2,3"], "--q has 3 values but the model needs nq = 2 (joint1, joint2)"),
        (["--q", "nan,1"], "--q expects numbers separated by commas: 'nan' is not finite"),
        (["--q", "1_0,1"], "--q expects numbers separated by commas: '1_0' is not a decimal"),
        (["--q", "1e400,1"], "'1e400' is not finite (too large"),
        (["--joint", "joint1=true"], "--joint joint1: 'true' is not a decimal number"),
        (["--q", "a,b"], "--q expects numbers"),
        (["--joint", "nope=1"], "no joint named 'nope'"),
        (["--joint", "joint1"], "--joint expects NAME=VALUE"),
        (["--joint", "joint1=inf"], "not finite"),
        (["--joint", "joint1=4", "--strict-limits"], "outside the limits"),
    ],
)
def test_cli_bad_configurations_exit_2(jacob, args, message) -> None:
    run = jacob(["inspect", PLANAR, "--frame", "tip", *args])
    assert run.code == 2
    assert run.stdout == ""
    (line,) = run.stderr.splitlines()
    assert line.startswith(f"jacob: error: {PLANAR}: ") and message in line
    assert "Traceback" not in run.stderr


def test_cli_outside_limits_is_a_warning(jacob) -> None:
    run = jacob(["inspect", PLANAR, "--frame", "tip", "--joint", "joint1=4", "--json"])
    assert run.code == 0
    assert run.stderr.startswith("jacob: warning: ") and "outside the limits" in run.stderr
    assert any("outside the limits" in w for w in run.json()["warnings"])


def test_cli_q_file_and_samples(jacob, tmp_path) -> None:
    path = tmp_path / "qs.json"
    path.write_text("[[0.1, 0.2], [0.3, 0.4]]")
    run = jacob(["inspect", PLANAR, "-f", "tip", "--q-file", path, "--samples", "2", "--json"])
    assert run.code == 0, run.stderr
    evaluations = run.json()["result"]["evaluations"]
    assert [e["label"] for e in evaluations] == [
        "qs.json[0]",
        "qs.json[1]",
        "random[0]",
        "random[1]",
    ]
    assert run.json()["q"] == [0.1, 0.2]


def test_random_samples_stay_within_a_turn_of_zero_for_huge_limits(tmp_path) -> None:
    """Limits of +-1e16 rad mean "unbounded": samples stay in [-pi, pi] (FD steps survive)."""
    urdf = tmp_path / "rotor.urdf"
    urdf.write_text(
        '<robot name="rotor"><link name="base"/><link name="rotor"/><link name="slider"/>'
        '<joint name="spin" type="revolute"><parent link="base"/><child link="rotor"/>'
        '<axis xyz="0 0 1"/><limit lower="-1e16" upper="1e16" effort="1" velocity="1"/></joint>'
        '<joint name="offset" type="revolute"><parent link="rotor"/><child link="slider"/>'
        '<axis xyz="0 1 0"/><limit lower="10" upper="30" effort="1" velocity="1"/></joint>'
        "</robot>"
    )
    robot = load_robot(LoadOptions(str(urdf)))
    rng = np.random.default_rng(3)
    draws = np.array([random_configuration(robot, rng) for _ in range(200)])
    assert np.all(np.abs(draws[:, 0]) <= math.pi)
    assert draws[:, 0].min() < -2.5 and draws[:, 0].max() > 2.5
    # A range beyond one turn that excludes zero: a one-turn window at its low end.
    assert np.all((draws[:, 1] >= 10) & (draws[:, 1] <= 10 + 2 * math.pi))


def test_q_file_size_cap_and_named_pipe(planar, tmp_path, monkeypatch) -> None:
    """--q-file is read under a size cap (/dev/zero cannot eat memory) and from a named pipe."""
    import os
    import threading

    from jacobcli.errors import ResourceLimitError
    from jacobcli.kinematics import configuration

    path = tmp_path / "q.json"
    path.write_text(json.dumps([[0.1, 0.2]] * 50))
    monkeypatch.setattr(configuration, "MAX_Q_FILE_BYTES", 100)
    with pytest.raises(ResourceLimitError, match="configuration file is larger than 100 bytes"):
        resolve(planar, q_file=path)
    monkeypatch.undo()
    pipe = tmp_path / "pipe.json"
    os.mkfifo(pipe)
    writer = threading.Thread(target=lambda: pipe.write_text("[[0.3, 0.4]]"), daemon=True)
    writer.start()
    assert [c.q.tolist() for c in resolve(planar, q_file=pipe).configurations] == [[0.3, 0.4]]
    writer.join(5)


def test_q_file_that_holds_nothing_or_nests_too_deeply(planar, tmp_path) -> None:
    empty = tmp_path / "empty.npy"
    np.save(empty, np.zeros((0, 2)))
    with pytest.raises(ConfigurationError, match="holds no configurations"):
        resolve(planar, q_file=empty)
    deep = tmp_path / "deep.json"
    deep.write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(ConfigurationError, match="nested too deeply"):
        resolve(planar, q_file=deep)


def test_q_file_npz_is_named_for_what_it_is(planar, tmp_path) -> None:
    archive = tmp_path / "q.npz"
    np.savez(archive, q=np.zeros((1, 2)))
    with pytest.raises(ConfigurationError, match=r"not a \.npz archive"):
        resolve(planar, q_file=archive)


def test_a_npy_whose_header_lies_about_its_size_is_refused(planar, tmp_path) -> None:
    """np.load would try to allocate the 1.6 TB the header claims and fail as 'out of memory'."""
    import io as _io

    header = _io.BytesIO()
    np.lib.format.write_array_header_1_0(
        header, {"descr": "<f8", "fortran_order": False, "shape": (100_000_000_000, 2)}
    )
    path = tmp_path / "huge.npy"
    path.write_bytes(header.getvalue())
    with pytest.raises(ConfigurationError, match="describes a 100000000000x2 float64 array"):
        resolve(planar, q_file=path)
    from jacobcli.errors import InputError
    from jacobcli.loading.user_jacobians import load_user_jacobians

    with pytest.raises(InputError, match="but only 0 bytes follow it"):
        load_user_jacobians(path)
