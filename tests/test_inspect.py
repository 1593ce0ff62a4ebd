"""``jacob inspect``: closed-form Jacobians and placements of the planar 2R arm, reports, tree."""

from __future__ import annotations

import hashlib
import math

import numpy as np
import pytest
from conftest import SAMPLES, run_jacob
from lxml import etree

from jacobcli.commands.inspect import inspect_robot, kinematic_tree, supporting_chain
from jacobcli.kinematics.configuration import Configuration
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot

pytestmark = pytest.mark.usefixtures("clean_env")  # no NO_COLOR, JACOB_*, ROS paths

PLANAR = SAMPLES / "planar_2r.urdf"
L1, L2 = 1.0, 0.5
CONFIGS = [
    (0.0, 0.0),
    (0.3, -0.7),
    (1.2, 0.4),
    (-2.5, 2.9),
    (math.pi / 2, -math.pi / 2),
    (2.5, 1.5),
]


def rz(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def tip_position(q1: float, q2: float) -> np.ndarray:
    return np.array(
        [L1 * math.cos(q1) + L2 * math.cos(q1 + q2), L1 * math.sin(q1) + L2 * math.sin(q1 + q2), 0]
    )


def closed_form(q1: float, q2: float, reference: Reference) -> np.ndarray:
    """6 x 2 Jacobian of ``tip`` derived by hand (rows vx vy vz wx wy wz)."""
    s1, c1 = math.sin(q1), math.cos(q1)
    s12, c12 = math.sin(q1 + q2), math.cos(q1 + q2)
    # World axes at the tip origin: d(tip)/dq and the joint axes (both +z).
    lwa = np.array(
        [
            [-L1 * s1 - L2 * s12, -L2 * s12],
            [L1 * c1 + L2 * c12, L2 * c12],
            [0, 0],
            [0, 0],
            [0, 0],
            [1, 1],
        ]
    )
    if reference is Reference.LOCAL_WORLD_ALIGNED:
        return lwa
    if reference is Reference.LOCAL:
        rt = rz(q1 + q2).T
        return np.vstack([rt @ lwa[:3], rt @ lwa[3:]])
    # WORLD: velocity of the point at the world origin, v_o = v_p - w x p.
    p = tip_position(q1, q2)
    linear = np.column_stack(
        [lwa[:3, i] - np.cross(lwa[3:, i], p) for i in range(2)]
    )  # column 1: 0; column 2: (l1 s1, -l1 c1, 0)
    np.testing.assert_allclose(linear[:, 0], 0, atol=1e-12)
    np.testing.assert_allclose(linear[:, 1], [L1 * s1, -L1 * c1, 0], atol=1e-12)
    return np.vstack([linear, lwa[3:]])


@pytest.fixture(scope="module")
def planar():
    return load_robot(LoadOptions(str(PLANAR)))


@pytest.mark.parametrize("reference", list(Reference), ids=lambda r: r.value)
@pytest.mark.parametrize("q", CONFIGS, ids=str)
def test_planar_2r_jacobian_matches_closed_form(planar, q, reference) -> None:
    frame = planar.frame("tip")
    jac = planar.frame_jacobian(np.array(q), frame, reference)
    assert jac.shape == (6, 2)
    np.testing.assert_allclose(jac, closed_form(*q, reference), atol=1e-7)


@pytest.mark.parametrize("q", CONFIGS, ids=str)
def test_planar_2r_placement_matches_closed_form(planar, q) -> None:
    result = inspect_robot(
        planar,
        frame=planar.frame("tip"),
        configurations=(Configuration("c", np.array(q)),),
    )
    assert result.frame_report is not None
    placement = result.frame_report.evaluations[0].placement
    angle = q[0] + q[1]
    np.testing.assert_allclose(placement.translation, tip_position(*q), atol=1e-7)
    np.testing.assert_allclose(placement.rotation, rz(angle), atol=1e-7)
    wrapped = math.atan2(math.sin(angle), math.cos(angle))
    np.testing.assert_allclose(placement.rpy, [0, 0, wrapped], atol=1e-7)
    half = [0, 0, math.sin(angle / 2), math.cos(angle / 2)]
    half = half if half[3] >= 0 else [-x for x in half]
    np.testing.assert_allclose(placement.quaternion, half, atol=1e-7)
    assert placement.quaternion[3] >= 0


@pytest.mark.parametrize(
    ("flag", "reference"),
    [
        (None, Reference.LOCAL_WORLD_ALIGNED),
        ("local", Reference.LOCAL),
        ("world", Reference.WORLD),
        ("local-world-aligned", Reference.LOCAL_WORLD_ALIGNED),
        ("LOCAL_WORLD_ALIGNED", Reference.LOCAL_WORLD_ALIGNED),
    ],
)
def test_cli_json_jacobian_matches_closed_form(clean_env, flag, reference) -> None:
    q1, q2 = 0.8, -1.3
    args = ["inspect", PLANAR, "--frame", "tip", "--q", f"{q1},{q2}", "--json"]
    if flag is not None:
        args += ["--reference", flag]
    run = run_jacob(args)
    assert run.code == 0, run.stderr
    doc = run.json()
    assert doc["reference"] == reference.value
    assert doc["q"] == pytest.approx([q1, q2])
    (evaluation,) = doc["result"]["evaluations"]
    jac = evaluation["jacobian"]
    assert jac["rows"] == ["vx", "vy", "vz", "wx", "wy", "wz"]
    assert jac["cols"] == ["joint1", "joint2"]
    np.testing.assert_allclose(np.array(jac["data"]), closed_form(q1, q2, reference), atol=1e-7)
    np.testing.assert_allclose(evaluation["placement"]["translation"], tip_position(q1, q2))
    assert doc["result"]["chain"] == ["joint1", "joint2"]


def test_cli_joint_values_and_degrees_give_the_same_jacobian(clean_env) -> None:
    radians = run_jacob(
        ["inspect", PLANAR, "-f", "tip", "-j", "joint1=0.5", "-j", "joint2=0.25", "--json"]
    )
    degrees = run_jacob(
        [
            "inspect",
            PLANAR,
            "-f",
            "tip",
            "--joint",
            f"joint1={math.degrees(0.5)}",
            "--joint",
            f"joint2={math.degrees(0.25)}",
            "--degrees",
            "--json",
        ]
    )
    assert radians.code == degrees.code == 0
    for run in (radians, degrees):
        data = np.array(run.json()["result"]["evaluations"][0]["jacobian"]["data"])
        np.testing.assert_allclose(data, closed_form(0.5, 0.25, Reference.LOCAL_WORLD_ALIGNED))


def test_inspect_summary_counts_and_hash(clean_env) -> None:
    run = run_jacob(["inspect", PLANAR, "--json"])
    assert run.code == 0
    doc = run.json()
    model = doc["model"]
    assert model["name"] == "planar_2r"
    assert (model["nq"], model["nv"], model["njoints"], model["nlinks"]) == (2, 2, 2, 4)
    assert model["root_link"] == "base_link"
    assert model["floating_base"] is False
    assert model["mimic_joints"] == []
    assert doc["input"]["sha256"] == hashlib.sha256(PLANAR.read_bytes()).hexdigest()
    assert doc["frame"] is None and doc["reference"] is None and doc["q"] is None
    assert "evaluations" not in doc["result"]
    joints = {j["name"]: j for j in doc["result"]["joints"]}
    assert joints["joint2"]["parent_link"] == "link1"
    assert joints["joint2"]["lower"] == pytest.approx([-3.14159265])
    assert joints["joint1"]["effort"] == [50.0]
    assert joints["joint2"]["axis"] == [0.0, 0.0, 1.0]


def test_inspect_table_report_has_everything(clean_env) -> None:
    run = run_jacob(["inspect", PLANAR, "--frame", "tip", "--tree", "--frames", "--q", "0.3,0.2"])
    assert run.code == 0, run.stderr
    out = run.stdout
    for text in (
        "planar_2r",
        hashlib.sha256(PLANAR.read_bytes()).hexdigest(),
        "2 / 2",
        "base_link",
        "joint1",
        "link1 -> link2",
        "tip_joint (fixed) -> tip",
        "fixed-joint",
        "moved by: joint1, joint2",
        "Jacobian (local-world-aligned)",
        "quaternion",
        "rpy",
    ):
        assert text in out, text
    assert "\x1b" not in out  # not a terminal: no ANSI


def test_inspect_frames_lists_every_pinocchio_frame(planar) -> None:
    result = inspect_robot(planar, with_frames=True)
    assert result.frames is not None
    names = [f.name for f in result.frames]
    assert len(names) == planar.model.nframes
    assert {
        "universe",
        "base_link",
        "joint1",
        "link1",
        "joint2",
        "link2",
        "tip_joint",
        "tip",
    } == set(names)
    kinds = {f.name: f.kind for f in result.frames}
    assert kinds["tip"] == "link" and kinds["tip_joint"] == "fixed-joint"
    assert kinds["joint1"] == "joint"


def test_kinematic_tree_of_a_branching_robot() -> None:
    robot = load_robot(LoadOptions(str(SAMPLES / "floating_base.urdf")))
    tree = kinematic_tree(robot)

    def walk(node, depth=0):
        yield node, depth
        for child in node.children:
            yield from walk(child, depth + 1)

    links = [n.link for n, _ in walk(tree)]
    assert sorted(links) == sorted(link.name for link in robot.description.links)
    assert tree.joint is None
    kinds = {n.joint: n.joint_type for n, _ in walk(tree) if n.joint}
    assert kinds == {j.name: j.type for j in robot.description.joints}


def test_deep_chain_tree_is_iterative(tmp_path, clean_env) -> None:
    count = 1000  # 999 joints: as deep as the input limits allow, deeper than Python recursion
    links = "".join(f'<link name="l{i}"/>' for i in range(count))
    joints = "".join(
        f'<joint name="j{i}" type="fixed"><parent link="l{i}"/><child link="l{i + 1}"/></joint>'
        for i in range(count - 1)
    )
    path = tmp_path / "deep.urdf"
    path.write_text(f'<robot name="deep">{links}{joints}</robot>')
    robot = load_robot(LoadOptions(str(path)))
    node, depth = kinematic_tree(robot), 0
    while node.children:
        (node,) = node.children
        depth += 1
    assert (node.link, depth) == (f"l{count - 1}", count - 1)
    run = run_jacob(["inspect", path, "--tree", "--json"])
    assert run.code == 0, run.stderr
    rows = run.json()["result"]["tree"]
    assert [r["link"] for r in rows] == [f"l{i}" for i in range(count)]
    assert rows[-1] == {
        "link": f"l{count - 1}",
        "parent_link": f"l{count - 2}",
        "joint": f"j{count - 2}",
        "joint_type": "fixed",
        "depth": count - 1,
    }
    assert run_jacob(["inspect", path, "--tree"]).code == 0


def test_tree_json_is_depth_first_with_parents(clean_env) -> None:
    run = run_jacob(["inspect", SAMPLES / "floating_base.urdf", "--tree", "--json"])
    assert run.code == 0
    rows = run.json()["result"]["tree"]
    by_link = {r["link"]: r for r in rows}
    assert rows[0] == {
        "link": "world",
        "parent_link": None,
        "joint": None,
        "joint_type": None,
        "depth": 0,
    }
    assert by_link["base"]["joint_type"] == "floating"
    for row in rows[1:]:  # every parent comes before its children, one level up
        parent = by_link[row["parent_link"]]
        assert rows.index(parent) < rows.index(row)
        assert row["depth"] == parent["depth"] + 1
    links = etree.parse(str(SAMPLES / "floating_base.urdf")).getroot().findall("link")
    assert sorted(by_link) == sorted(link.get("name") for link in links)
    assert len(rows) == len(links)


def test_supporting_chain_of_a_leg() -> None:
    robot = load_robot(LoadOptions(str(SAMPLES / "floating_base.urdf")))
    chain = supporting_chain(robot, robot.frame("left_foot"))
    assert chain == ("root_joint", "left_hip_joint", "left_knee_joint")
    assert supporting_chain(robot, robot.frame("base")) == ("root_joint",)


def test_a_tree_too_deep_to_indent_is_listed_flat_not_cut(tmp_path, clean_env) -> None:
    """rich's guides fill the width at depth ~49 and drop the rest: every link must be shown."""
    count = 300
    links = "".join(f'<link name="l{i}"/>' for i in range(count))
    joints = "".join(
        f'<joint name="j{i}" type="fixed"><parent link="l{i}"/><child link="l{i + 1}"/></joint>'
        for i in range(count - 1)
    )
    path = tmp_path / "deep.urdf"
    path.write_text(f'<robot name="deep">{links}{joints}</robot>')
    run = run_jacob(["inspect", path, "--tree"])
    assert run.code == 0, run.stderr
    lines = run.stdout.splitlines()
    assert f"Kinematic tree: {count} links, {count - 1} levels deep, too deep to indent" in (
        run.stdout.replace("\n", " ")
    )
    listed = [line for line in lines if line[:5].strip().rstrip(":").isdigit() and "->" in line]
    assert len(listed) == count - 1
    assert listed[0] == "   1: l0 -> j0 (fixed) -> l1"
    assert listed[-1] == f" {count - 1}: l{count - 2} -> j{count - 2} (fixed) -> l{count - 1}"


def test_tree_fits_by_depth_and_width() -> None:
    from jacobcli.output.render_inspect import tree_fits

    rows = [{"depth": d} for d in range(11)]  # 10 levels: 40 columns of guides + 24 for a label
    assert tree_fits(rows, 64) and not tree_fits(rows, 63)
    assert tree_fits([{"depth": 0}], 24)


def test_a_shallow_tree_is_still_drawn_nested(clean_env) -> None:
    run = run_jacob(["inspect", SAMPLES / "floating_base.urdf", "--tree"])
    assert run.code == 0
    assert "└── root_joint (floating) -> base" in run.stdout
    assert "too deep to indent" not in run.stdout


@pytest.mark.parametrize("q", CONFIGS, ids=str)
def test_qdot_gives_the_planar_2r_twist_and_centripetal_bias_in_closed_form(clean_env, q) -> None:
    """LWA: twist = J qdot and dJ/dt qdot = -(l1 c1 w1^2 + l2 c12 w12^2, l1 s1 w1^2 + ...)."""
    qdot = np.array([0.7, -1.9])
    joints = ["--joint", f"joint1={q[0]!r}", "--joint", f"joint2={q[1]!r}"]
    velocity = ["--qdot", ",".join(str(v) for v in qdot)]
    run = run_jacob(["inspect", PLANAR, "-f", "tip", *joints, *velocity, "--json"])
    assert run.code == 0, run.stderr
    motion = run.json()["result"]["evaluations"][0]["motion"]
    (q1, q2), (w1, w2) = q, qdot
    w12 = w1 + w2
    bias = [
        -L1 * math.cos(q1) * w1**2 - L2 * math.cos(q1 + q2) * w12**2,
        -L1 * math.sin(q1) * w1**2 - L2 * math.sin(q1 + q2) * w12**2,
        0,
        0,
        0,
        0,
    ]
    np.testing.assert_allclose(motion["qdot"], qdot)
    np.testing.assert_allclose(
        motion["twist"], closed_form(q1, q2, Reference.LOCAL_WORLD_ALIGNED) @ qdot, atol=1e-12
    )
    np.testing.assert_allclose(motion["bias_acceleration"], bias, atol=1e-12)
    djac = np.array(motion["jacobian_time_variation"]["data"])
    np.testing.assert_allclose(djac @ qdot, bias, atol=1e-12)


@pytest.mark.parametrize("reference", ["local-world-aligned", "local", "world"])
def test_qdot_time_variation_is_the_derivative_of_an_independent_jacobian(
    clean_env, reference
) -> None:
    """dJ/dt against central differences of the second implementation's J along qdot (UR5)."""
    from conftest import erd
    from independent_kinematics import IndependentKinematics, in_reference

    path = erd("ur_description/urdf/ur5_robot.urdf")
    second = IndependentKinematics(path)
    names = second.actuated()
    q = dict(zip(names, [0.3, -1.1, 1.4, -0.5, 0.9, 0.2], strict=True))
    qdot = np.array([0.4, -0.8, 1.1, 0.6, -1.3, 0.9])
    joints = [a for name, v in q.items() for a in ("--joint", f"{name}={v!r}")]
    velocity = ["--qdot", ",".join(str(v) for v in qdot)]
    run = run_jacob(["inspect", path, "-f", "tool0", *joints, *velocity, "-r", reference, "--json"])
    assert run.code == 0, run.stderr
    evaluation = run.json()["result"]["evaluations"][0]
    columns = evaluation["jacobian"]["cols"]
    assert columns == names

    def jacobian(step: float) -> np.ndarray:
        moved = {name: q[name] + step * v for name, v in zip(names, qdot, strict=True)}
        rotation, position, lwa = second.placement_and_jacobian("tool0", moved, columns)
        return in_reference(lwa, rotation, position, reference)

    eps = 1e-6
    expected = (jacobian(eps) - jacobian(-eps)) / (2 * eps)
    motion = evaluation["motion"]
    np.testing.assert_allclose(motion["jacobian_time_variation"]["data"], expected, atol=1e-7)
    np.testing.assert_allclose(motion["twist"], jacobian(0.0) @ qdot, atol=1e-9)
    np.testing.assert_allclose(motion["bias_acceleration"], expected @ qdot, atol=1e-6)


def test_qdot_table_and_its_usage_errors(clean_env) -> None:
    table = run_jacob(["inspect", PLANAR, "-f", "tip", "--qdot", "1 2"])
    assert table.code == 0, table.stderr
    assert (
        "bias acceleration dJ/dt q̇" in table.stdout
        and "dJ/dt (local-world-aligned)" in table.stdout
    )
    no_frame = run_jacob(["inspect", SAMPLES / "arm7.urdf", "--qdot", "1"])
    assert no_frame.code == 2 and "--qdot needs a frame" in no_frame.stderr
    wrong = run_jacob(["inspect", PLANAR, "-f", "tip", "--qdot", "1,2,3"])
    assert wrong.code == 2
    assert "--qdot expects nv = 2 values, one per Jacobian column (joint1, joint2); got 3" in (
        wrong.stderr
    )


def test_qdot_on_a_model_with_honoured_mimic_joints_is_the_derivative_of_j(clean_env) -> None:
    """No warning: dJ/dt (folded through the mimic map) is the central difference of J."""
    gripper = SAMPLES / "gripper_mimic.urdf"
    robot = load_robot(LoadOptions(str(gripper)))
    joints = [
        "--joint",
        "yaw_joint=0.4",
        "--joint",
        "pitch_joint=-0.6",
        "--joint",
        "left_finger_joint=0.02",
    ]
    qdot = np.array([0.7, -1.1, 0.05])
    velocity = ["--qdot", "0.7,-1.1,0.05"]
    run = run_jacob(["inspect", gripper, "-f", "right_finger", *joints, *velocity, "--json"])
    assert run.code == 0 and run.json()["warnings"] == []
    motion = run.json()["result"]["evaluations"][0]["motion"]
    q, frame, eps = np.array([0.4, -0.6, 0.02]), robot.frame("right_finger"), 1e-6
    plus = robot.frame_jacobian(
        robot.integrate(q, eps * qdot), frame, Reference.LOCAL_WORLD_ALIGNED
    )
    minus = robot.frame_jacobian(
        robot.integrate(q, -eps * qdot), frame, Reference.LOCAL_WORLD_ALIGNED
    )
    expected = (plus - minus) / (2 * eps)
    assert np.abs(expected).max() > 0.1
    np.testing.assert_allclose(motion["jacobian_time_variation"]["data"], expected, atol=1e-8)
