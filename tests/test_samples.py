"""Checks on the bundled sample robots in ``sample_urdfs/``.

Kinematic facts are checked with Pinocchio directly against closed forms; structural facts
(and every broken file's advertised defect) are checked with lxml, independently of Pinocchio.
"""

from __future__ import annotations

import importlib.util
from collections import Counter
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from lxml import etree

SAMPLES = Path(__file__).resolve().parents[1] / "sample_urdfs"
BROKEN = SAMPLES / "broken"
XACRO_PKG = SAMPLES / "xacro_arm"
EXPANDED = XACRO_PKG / "urdf" / "arm_expanded.urdf"

# file -> (nq, nv) as built by pin.buildModelFromUrdf (mimic=False)
EXPECTED_DIMS = {
    "planar_2r.urdf": (2, 2),
    "vertical_2r.urdf": (2, 2),
    "cartesian_gantry.urdf": (3, 3),
    "mjcf_arm_twin.urdf": (4, 4),
    "arm7.urdf": (7, 7),
    "gripper_mimic.urdf": (4, 4),
    "continuous_wheel.urdf": (7, 5),
    "floating_base.urdf": (11, 10),
    "mobile_base_planar.urdf": (7, 6),
}
GOOD_FILES = [SAMPLES / name for name in EXPECTED_DIMS] + [EXPANDED]

URDF_JOINT_TYPES = {"revolute", "continuous", "prismatic", "fixed", "floating", "planar"}
ACTUATED = {"revolute", "continuous", "prismatic"}
LIMITED = {"revolute", "prismatic"}

RNG_SEED = 20240611


# --------------------------------------------------------------------------- helpers


def parse(path: Path) -> etree._ElementTree:
    return etree.parse(str(path))


def header_comment(path: Path) -> str:
    """The first comment in the file (before <robot>), read as text."""
    text = path.read_text()
    start = text.index("<!--")
    assert start < text.index("<robot"), f"{path.name}: header comment must precede <robot>"
    return text[start : text.index("-->", start)]


def inertia_matrix(inertia: etree._Element) -> np.ndarray:
    g = {k: float(inertia.get(k, "0")) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
    return np.array(
        [
            [g["ixx"], g["ixy"], g["ixz"]],
            [g["ixy"], g["iyy"], g["iyz"]],
            [g["ixz"], g["iyz"], g["izz"]],
        ]
    )


def axis_of(joint: etree._Element) -> np.ndarray:
    ax = joint.find("axis")
    return np.array([1.0, 0.0, 0.0] if ax is None else [float(v) for v in ax.get("xyz").split()])


def defects(tree: etree._ElementTree) -> set[str]:
    """Structural URDF defects found with lxml only (names match the broken/ file stems)."""
    root = tree.getroot()
    found: set[str] = set()
    if root.tag != "robot" or not root.get("name"):
        found.add("no_robot_name")
    links = [ln.get("name") for ln in root.findall("link")]
    joints = root.findall("joint")
    joint_names = {j.get("name") for j in joints}
    if any(c > 1 for c in Counter(links).values()):
        found.add("duplicate_link")
    parent_of: dict[str, str] = {}
    children = Counter()
    for j in joints:
        parent, child = j.find("parent").get("link"), j.find("child").get("link")
        if parent not in links or child not in links:
            found.add("missing_parent")
        children[child] += 1
        parent_of[child] = parent
        jtype = j.get("type")
        if jtype not in URDF_JOINT_TYPES:
            found.add("wrong_case_type")
        if jtype in ACTUATED:
            if np.linalg.norm(axis_of(j)) < 1e-12:
                found.add("zero_axis")
            lim = j.find("limit")
            if lim is None or lim.get("effort") is None or lim.get("velocity") is None:
                found.add("missing_limit")
            else:
                if float(lim.get("effort")) <= 0.0:
                    found.add("zero_effort")
                if float(lim.get("velocity")) <= 0.0:
                    found.add("zero_velocity")
                if jtype in LIMITED and float(lim.get("lower", 0)) > float(lim.get("upper", 0)):
                    found.add("inverted_limits")
        mimic = j.find("mimic")
        if mimic is not None and mimic.get("joint") not in joint_names:
            found.add("mimic_missing_target")
    if any(c > 1 for c in children.values()):
        found.add("two_parents")
    roots = [ln for ln in set(links) if ln not in children]
    if links and not roots:
        found.add("cycle")
    for start in parent_of:  # walking up from any link must terminate
        seen, cur = set(), start
        while cur in parent_of:
            if cur in seen:
                found.add("cycle")
                break
            seen.add(cur)
            cur = parent_of[cur]
    for inertial in root.iter("inertial"):
        mass = inertial.find("mass")
        if mass is not None and float(mass.get("value")) < 0.0:
            found.add("negative_mass")
        inertia = inertial.find("inertia")
        if inertia is not None and np.linalg.eigvalsh(inertia_matrix(inertia)).min() <= 0.0:
            found.add("inertia_not_pd")
    return found


def random_configurations(model: pin.Model, n: int, seed: int = RNG_SEED) -> list[np.ndarray]:
    """Random configurations within the position limits (free-flyer/planar via integrate)."""
    rng = np.random.default_rng(seed)
    qs = []
    lo, hi = model.lowerPositionLimit, model.upperPositionLimit
    for _ in range(n):
        q = pin.neutral(model)
        finite = np.isfinite(lo) & np.isfinite(hi) & (hi - lo < 1e3)
        q[finite] = rng.uniform(lo[finite], hi[finite])
        v = np.zeros(model.nv)
        for jid in range(1, model.njoints):
            joint = model.joints[jid]
            if joint.shortname() in ("JointModelFreeFlyer", "JointModelPlanar"):
                idx = slice(joint.idx_q, joint.idx_q + joint.nq)
                q[idx] = pin.neutral(model)[idx]
                v[joint.idx_v : joint.idx_v + joint.nv] = rng.uniform(-1.5, 1.5, joint.nv)
            elif joint.shortname() in ("JointModelRUBZ", "JointModelRUBY", "JointModelRUBX"):
                th = rng.uniform(-np.pi, np.pi)
                q[joint.idx_q : joint.idx_q + 2] = [np.cos(th), np.sin(th)]
        qs.append(pin.integrate(model, q, v))
    return qs


def frame_placement(model: pin.Model, data: pin.Data, q: np.ndarray, name: str) -> pin.SE3:
    pin.framesForwardKinematics(model, data, q)
    return data.oMf[model.getFrameId(name)]


def load_generator():
    spec = importlib.util.spec_from_file_location(
        "jacob_sample_arm_generate", XACRO_PKG / "generate_expanded.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


# --------------------------------------------------------------------------- all good samples


@pytest.mark.parametrize("path", GOOD_FILES, ids=lambda p: p.name)
def test_good_sample_loads_and_is_clean(path: Path) -> None:
    model = pin.buildModelFromUrdf(str(path))
    assert model.nq >= 2 and model.nv >= 2
    assert defects(parse(path)) == set()
    assert len(header_comment(path)) > 80


@pytest.mark.parametrize("name", sorted(EXPECTED_DIMS))
def test_expected_dimensions(name: str) -> None:
    model = pin.buildModelFromUrdf(str(SAMPLES / name))
    assert (model.nq, model.nv) == EXPECTED_DIMS[name]


@pytest.mark.parametrize("path", GOOD_FILES, ids=lambda p: p.name)
def test_good_sample_inertias_are_physical(path: Path) -> None:
    n_inertial = 0
    for inertial in parse(path).getroot().iter("inertial"):
        n_inertial += 1
        assert float(inertial.find("mass").get("value")) > 0.0
        moments = np.linalg.eigvalsh(inertia_matrix(inertial.find("inertia")))
        assert moments.min() > 0.0
        a, b, c = moments
        assert a + b >= c - 1e-12 and a + c >= b - 1e-12 and b + c >= a - 1e-12
    assert n_inertial >= 3


@pytest.mark.parametrize("path", GOOD_FILES, ids=lambda p: p.name)
def test_good_sample_limits_and_neutral(path: Path) -> None:
    root = parse(path).getroot()
    n_actuated = 0
    for j in root.findall("joint"):
        if j.get("type") not in ACTUATED:
            continue
        n_actuated += 1
        lim = j.find("limit")
        assert float(lim.get("effort")) > 0 and float(lim.get("velocity")) > 0
        if j.get("type") in LIMITED:
            assert float(lim.get("lower")) < float(lim.get("upper"))
            assert float(lim.get("lower")) <= 0.0 <= float(lim.get("upper")), j.get("name")
    assert n_actuated >= 2


# --------------------------------------------------------------------------- planar 2R


def test_planar_2r_tip_matches_closed_form() -> None:
    model = pin.buildModelFromUrdf(str(SAMPLES / "planar_2r.urdf"))
    data = model.createData()
    assert [model.names[i] for i in (1, 2)] == ["joint1", "joint2"]
    l1, l2 = 1.0, 0.5
    fid = model.getFrameId("tip")
    np.testing.assert_allclose(
        frame_placement(model, data, np.zeros(2), "tip").translation, [1.5, 0, 0], atol=1e-12
    )
    rng = np.random.default_rng(RNG_SEED)
    for q in [np.array([np.pi / 2, 0.0]), np.array([0.3, -1.2]), *rng.uniform(-3, 3, (5, 2))]:
        c1, s1 = np.cos(q[0]), np.sin(q[0])
        c12, s12 = np.cos(q.sum()), np.sin(q.sum())
        expected = [l1 * c1 + l2 * c12, l1 * s1 + l2 * s12, 0.0]
        np.testing.assert_allclose(
            frame_placement(model, data, q, "tip").translation, expected, atol=1e-9
        )
        J = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
        J_closed = np.array(
            [
                [-l1 * s1 - l2 * s12, -l2 * s12],
                [l1 * c1 + l2 * c12, l2 * c12],
                [0, 0],
                [0, 0],
                [0, 0],
                [1, 1],
            ]
        )
        np.testing.assert_allclose(J, J_closed, atol=1e-9)


# --------------------------------------------------------------------------- arm7


@pytest.fixture(scope="module")
def arm7() -> tuple[pin.Model, pin.Data]:
    model = pin.buildModelFromUrdf(str(SAMPLES / "arm7.urdf"))
    return model, model.createData()


def test_arm7_tcp_offset_from_flange(arm7) -> None:
    model, data = arm7
    for q in random_configurations(model, 10):
        rel = frame_placement(model, data, q, "flange").actInv(
            frame_placement(model, data, q, "tcp")
        )
        np.testing.assert_allclose(rel.translation, [0, 0, 0.107], atol=1e-12)
        np.testing.assert_allclose(rel.rotation, np.eye(3), atol=1e-12)
        flange = data.oMf[model.getFrameId("flange")]
        dist = data.oMf[model.getFrameId("tcp")].translation - flange.translation
        np.testing.assert_allclose(dist, 0.107 * flange.rotation[:, 2], atol=1e-12)


def test_arm7_neutral_is_full_rank_and_inside_limits(arm7) -> None:
    model, data = arm7
    q0 = pin.neutral(model)
    assert np.all(model.lowerPositionLimit < q0) and np.all(q0 < model.upperPositionLimit)
    J = pin.computeFrameJacobian(model, data, q0, model.getFrameId("tcp"), pin.LOCAL_WORLD_ALIGNED)
    assert J.shape == (6, 7)
    sv = np.linalg.svd(J, compute_uv=False)
    assert np.linalg.matrix_rank(J) == 6
    assert sv.min() > 0.1


def test_arm7_joint_axes_alternate_roll_pitch() -> None:
    joints = [j for j in parse(SAMPLES / "arm7.urdf").getroot().findall("joint")]
    revolute = [j for j in joints if j.get("type") == "revolute"]
    assert len(revolute) == 7
    for i, j in enumerate(revolute):
        assert j.find("dynamics") is not None
        expected = [0, 0, 1] if i % 2 == 0 else [0, 1, 0]
        np.testing.assert_allclose(axis_of(j), expected)


def test_arm7_efforts_hold_against_gravity(arm7) -> None:
    model, data = arm7
    worst = np.zeros(model.nv)
    for q in random_configurations(model, 400):
        worst = np.maximum(worst, np.abs(pin.computeGeneralizedGravity(model, data, q)))
    # outstretched horizontally is the worst case for the shoulder pitch
    q = pin.neutral(model)
    q[1], q[3] = np.pi / 2, -np.pi / 2
    worst = np.maximum(worst, np.abs(pin.computeGeneralizedGravity(model, data, q)))
    assert worst[1] > 20.0  # the check is not vacuous
    assert np.all(model.effortLimit >= 2.0 * worst)


# --------------------------------------------------------------------------- gripper


def test_gripper_mimic_dimensions_and_symmetry() -> None:
    path = SAMPLES / "gripper_mimic.urdf"
    xml = path.read_text()
    plain = pin.buildModelFromXML(xml, mimic=False)
    mimic = pin.buildModelFromXML(xml, mimic=True)
    assert (plain.nq, plain.nv) == (4, 4)
    assert (mimic.nq, mimic.nv) == (3, 3)

    m = parse(path).getroot().find("joint[@name='right_finger_joint']/mimic")
    assert m.get("joint") == "left_finger_joint"
    assert float(m.get("multiplier")) in (1.0, -1.0) and float(m.get("offset")) == 0.0

    # in the plain model, move both fingers as the mimic says; tcp stays midway between them
    data = plain.createData()
    for opening in (0.0, 0.013, 0.04):
        q = np.array([0.4, -0.7, opening, opening])
        pin.framesForwardKinematics(plain, data, q)
        palm = data.oMf[plain.getFrameId("palm")]
        left = palm.actInv(data.oMf[plain.getFrameId("left_finger")]).translation
        right = palm.actInv(data.oMf[plain.getFrameId("right_finger")]).translation
        tcp = palm.actInv(data.oMf[plain.getFrameId("tcp")]).translation
        np.testing.assert_allclose(left[1] - right[1], 0.02 + 2 * opening, atol=1e-12)
        np.testing.assert_allclose(tcp[:2], (left[:2] + right[:2]) / 2, atol=1e-12)
        assert left[2] < tcp[2] < left[2] + 0.08  # tcp is between the finger base and tips


# --------------------------------------------------------------------------- nq != nv samples


def test_continuous_joints_add_one_q_each() -> None:
    path = SAMPLES / "continuous_wheel.urdf"
    types = Counter(j.get("type") for j in parse(path).getroot().findall("joint"))
    model = pin.buildModelFromUrdf(str(path))
    assert types["continuous"] >= 1 and types["revolute"] >= 2
    assert model.nq == model.nv + types["continuous"]
    assert model.nv == types["continuous"] + types["revolute"]
    assert model.existFrame("tool")
    data = model.createData()
    # a full turn of the turntable returns the tool to the same place
    q = random_configurations(model, 1)[0]
    v = np.zeros(model.nv)
    v[0] = 2 * np.pi
    a = frame_placement(model, data, q, "tool").translation.copy()
    b = frame_placement(model, data, pin.integrate(model, q, v), "tool").translation
    np.testing.assert_allclose(a, b, atol=1e-9)


def _leaf_links(path: Path) -> set[str]:
    root = parse(path).getroot()
    parents = {j.find("parent").get("link") for j in root.findall("joint")}
    return {ln.get("name") for ln in root.findall("link")} - parents


def test_floating_base_from_urdf_floating_joint() -> None:
    path = SAMPLES / "floating_base.urdf"
    root = parse(path).getroot()
    fj = [j for j in root.findall("joint") if j.get("type") == "floating"]
    assert len(fj) == 1
    assert fj[0].find("parent").get("link") == "world" and fj[0].find("child").get("link") == "base"
    model = pin.buildModelFromUrdf(str(path))
    assert model.joints[1].shortname() == "JointModelFreeFlyer"
    n_rev = sum(j.get("type") == "revolute" for j in root.findall("joint"))
    assert (model.nq, model.nv) == (7 + n_rev, 6 + n_rev)
    assert model.nq == model.nv + 1
    assert {"left_foot", "right_foot"} <= _leaf_links(path)
    assert model.existFrame("left_foot") and model.existFrame("right_foot")


def test_planar_mobile_base() -> None:
    path = SAMPLES / "mobile_base_planar.urdf"
    model = pin.buildModelFromUrdf(str(path))
    assert model.joints[1].shortname() == "JointModelPlanar"
    assert (model.joints[1].nq, model.joints[1].nv) == (4, 3)
    assert model.nq == model.nv + 1
    assert "tool" in _leaf_links(path)
    # the planar base moves the tool in x-y only: base vz/wx/wy columns are absent
    data = model.createData()
    q = random_configurations(model, 1)[0]
    J = pin.computeFrameJacobian(model, data, q, model.getFrameId("tool"), pin.LOCAL_WORLD_ALIGNED)
    np.testing.assert_allclose(J[[2, 3, 4], :3], 0.0, atol=1e-12)
    np.testing.assert_allclose(J[5, :3], [0, 0, 1], atol=1e-12)


# --------------------------------------------------------------------------- xacro package


def test_xacro_package_layout() -> None:
    pkg = etree.parse(str(XACRO_PKG / "package.xml")).getroot()
    assert pkg.findtext("name") == "jacob_sample_arm"
    src = (XACRO_PKG / "urdf" / "arm.urdf.xacro").read_text()
    assert "$(find jacob_sample_arm)/urdf/macros.xacro" in src
    assert "xacro:arg" in src and "xacro:macro" in (XACRO_PKG / "urdf" / "macros.xacro").read_text()
    meshes = {
        m.get("filename") for m in parse(EXPANDED).getroot().iter("mesh") if m.get("filename")
    }
    assert meshes
    for url in meshes:
        assert url.startswith("package://jacob_sample_arm/")
        mesh = XACRO_PKG / url.removeprefix("package://jacob_sample_arm/")
        assert mesh.read_text().lstrip().startswith("solid ")
    assert "GENERATED" in header_comment(EXPANDED)


def _compare_models(xml_a: str, xml_b: str) -> None:
    ma, mb = pin.buildModelFromXML(xml_a), pin.buildModelFromXML(xml_b)
    assert list(ma.names) == list(mb.names)
    assert [j.shortname() for j in ma.joints] == [j.shortname() for j in mb.joints]
    ja = {j.get("name"): j for j in etree.fromstring(xml_a.encode()).findall("joint")}
    jb = {j.get("name"): j for j in etree.fromstring(xml_b.encode()).findall("joint")}
    assert ja.keys() == jb.keys()
    for name in ja:
        assert ja[name].get("type") == jb[name].get("type")
        np.testing.assert_allclose(axis_of(ja[name]), axis_of(jb[name]))
    assert [f.name for f in ma.frames] == [f.name for f in mb.frames]
    da, db = ma.createData(), mb.createData()
    for q in random_configurations(ma, 5):
        pin.framesForwardKinematics(ma, da, q)
        pin.framesForwardKinematics(mb, db, q)
        for fa, fb in zip(da.oMf, db.oMf, strict=True):
            np.testing.assert_allclose(fa.homogeneous, fb.homogeneous, atol=1e-12)


def test_xacro_expands_to_committed_urdf() -> None:
    expanded = load_generator().expand()
    _compare_models(expanded, EXPANDED.read_text())
    assert pin.buildModelFromXML(expanded).nq == 4


def test_xacro_args_change_the_model() -> None:
    gen = load_generator()
    xml = gen.expand(mappings={"upper_len": "0.5", "prefix": "r_"})
    model = pin.buildModelFromXML(xml)
    assert model.names[3] == "r_forearm_joint"
    np.testing.assert_allclose(model.jointPlacements[3].translation, [0, 0, 0.5])
    with pytest.raises(AssertionError):
        _compare_models(gen.expand(mappings={"upper_len": "0.5"}), EXPANDED.read_text())


# --------------------------------------------------------------------------- broken files

BROKEN_STEMS = [
    "duplicate_link",
    "missing_parent",
    "two_parents",
    "cycle",
    "zero_axis",
    "inverted_limits",
    "mimic_missing_target",
    "negative_mass",
    "inertia_not_pd",
    "no_robot_name",
    "wrong_case_type",
    "zero_effort",
]


def test_broken_directory_is_complete() -> None:
    present = {p.stem for p in BROKEN.glob("*.urdf")}
    assert present == set(BROKEN_STEMS) | {"malformed", "coincident_axes"}
    for path in BROKEN.glob("*.urdf"):
        assert "DEFECT" in header_comment(path), path.name


@pytest.mark.parametrize("stem", BROKEN_STEMS)
def test_broken_file_has_exactly_its_defect(stem: str) -> None:
    assert defects(parse(BROKEN / f"{stem}.urdf")) == {stem}


def test_malformed_fails_at_stated_line() -> None:
    path = BROKEN / "malformed.urdf"
    with pytest.raises(etree.XMLSyntaxError) as err:
        etree.parse(str(path))
    assert err.value.lineno == 27
    assert "line 27" in header_comment(path)
    assert path.read_text().splitlines()[26].strip() == "</joint>"


def test_inertia_not_pd_has_positive_diagonal() -> None:
    inertia = parse(BROKEN / "inertia_not_pd.urdf").getroot().find("link[@name='link2']//inertia")
    matrix = inertia_matrix(inertia)
    assert np.all(np.diag(matrix) > 0)
    assert np.linalg.eigvalsh(matrix).min() < 0


def test_wrong_case_type_is_only_a_case_error() -> None:
    types = {j.get("type") for j in parse(BROKEN / "wrong_case_type.urdf").getroot().iter("joint")}
    bad = types - URDF_JOINT_TYPES
    assert bad == {"Revolute"}
    assert {t.lower() for t in bad} <= URDF_JOINT_TYPES


def test_coincident_axes_columns_always_equal() -> None:
    path = BROKEN / "coincident_axes.urdf"
    assert defects(parse(path)) == set()  # structurally valid: the defect is geometric
    model = pin.buildModelFromUrdf(str(path))
    assert model.nv == 6
    data = model.createData()
    fid = model.getFrameId("link6")
    i2, i3 = (
        model.joints[model.getJointId("joint2")].idx_v,
        model.joints[model.getJointId("joint3")].idx_v,
    )
    for q in random_configurations(model, 10):
        J = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(J[:, i2], J[:, i3], atol=1e-12)
        assert np.linalg.norm(J[:, i2]) > 0.1
        assert np.linalg.matrix_rank(J, tol=1e-9) == 5
