"""``jacob report``: the page's numbers are the commands' own, and the figures are right.

The embedded JSON is compared with ``jacob inspect``, ``svd``, ``fd-check`` and ``diff --json``
for the same inputs; the stick figure and the velocity ellipsoid with a second, independent
kinematics implementation and with the planar 2R arm's closed form.
"""

from __future__ import annotations

import math
import subprocess
from pathlib import Path

import numpy as np
import pytest
from conftest import SAMPLES, erd, run_jacob
from independent_kinematics import IndependentKinematics
from report_support import embedded, make_report

PLANAR = SAMPLES / "planar_2r.urdf"
SAMPLES_N = "60"


def _json(*args: str | Path) -> dict:
    done = run_jacob([str(a) for a in args])
    assert done.code in (0, 1), done.stderr
    return done.json()["result"]


@pytest.fixture(scope="module")
def panda(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    path = erd("panda_description/urdf/panda.urdf")
    out = tmp_path_factory.mktemp("report") / "panda.html"
    args = ("-f", "panda_hand", "-f", "panda_link4", "-n", SAMPLES_N, "--length-scale", "0.5")
    return path, make_report(path, out, *args)[1]


@pytest.mark.parametrize("frame_index", [0, 1])
def test_embedded_numbers_equal_the_json_of_inspect_svd_and_fd_check(panda, frame_index) -> None:
    path, data = panda
    frame = data["frames"][frame_index]
    name = frame["frame"]["name"]
    inspected = _json("inspect", path, "-f", name, "--tree", "--json")
    assert data["inspect"] == {"joints": inspected["joints"], "tree": inspected["tree"]}
    assert frame["inspect"] == {
        "chain": inspected["chain"],
        "evaluations": inspected["evaluations"],
    }
    svd = _json("svd", path, "-f", name, "-n", SAMPLES_N, "--length-scale", "0.5", "--json")
    for key in ("task", "mixed_units", "generic_rank", "statistics"):
        assert frame["svd"][key] == svd[key], key
    assert len(frame["svd"]["evaluations"]) == len(svd["evaluations"]) == int(SAMPLES_N) + 1
    ranked = sorted(svd["evaluations"], key=lambda e: e["min_singular_value"])
    whole = {svd["evaluations"][0]["label"]} | {e["label"] for e in ranked[:10]}
    for mine, theirs in zip(frame["svd"]["evaluations"], svd["evaluations"], strict=True):
        if theirs["label"] in whole:  # the reference and the ten worst keep q and the vectors
            assert mine == theirs
        else:
            assert mine == {k: v for k, v in theirs.items() if k != "q" and "vectors" not in k}
    fd = _json("fd-check", path, "-f", name, "-n", SAMPLES_N, "--eps-sweep", "--json")
    assert frame["fd_check"] == fd
    assert frame["fd_check"]["eps_sweep"]["points"]  # the sweep is there to be drawn


def test_worst_configuration_is_svds_and_its_figure_matches_independent_kinematics(panda) -> None:
    path, data = panda
    frame = data["frames"][0]
    stats = frame["svd"]["statistics"]
    assert frame["worst_configuration"] == stats["worst_label"]
    worst = next(e for e in frame["svd"]["evaluations"] if e["label"] == stats["worst_label"])
    assert worst["min_singular_value"] == stats["min_sigma_min"]
    figure = next(f for f in data["figures"] if f["label"].startswith(stats["worst_label"] + " "))
    second = IndependentKinematics(path)
    labels = data["configurations"]["labels"]
    q = {label: value for label, value in zip(labels, worst["q"], strict=True)}
    columns = second.actuated()
    for link, position in zip(figure["links"], figure["positions"], strict=True):
        _, expected, _ = second.placement_and_jacobian(link, q, columns)
        np.testing.assert_allclose(position, expected, atol=1e-9, err_msg=link)
    # the linear velocity ellipsoid: A A^T = J_v J_v^T whatever basis the SVD chose
    (shape,) = figure["ellipsoids"]
    _, position, jacobian = second.placement_and_jacobian("panda_hand", q, columns)
    axes = np.array(shape["axes"]).T
    np.testing.assert_allclose(axes @ axes.T, jacobian[:3] @ jacobian[:3].T, atol=1e-9)
    np.testing.assert_allclose(shape["center"], position, atol=1e-9)


def test_planar_arm_closed_form_jacobian_ellipsoid_and_figure(tmp_path: Path) -> None:
    _, data = make_report(PLANAR, tmp_path / "planar.html", "-n", "8", "--task", "vx,vy")
    frame = data["frames"][0]
    assert frame["frame"]["name"] == "tip"
    jacobian = np.array(frame["inspect"]["evaluations"][0]["jacobian"]["data"])
    expected = np.zeros((6, 2))
    expected[1] = [1.5, 0.5]  # vy = (l1 + l2) dq1 + l2 dq2 at q = 0
    expected[5] = [1.0, 1.0]
    np.testing.assert_allclose(jacobian, expected, atol=1e-12)
    reference = data["figures"][0]
    tip = reference["positions"][reference["links"].index("tip")]
    np.testing.assert_allclose(tip, [1.5, 0.0, 0.0], atol=1e-12)
    (shape,) = reference["ellipsoids"]
    lengths = sorted(np.linalg.norm(shape["axes"], axis=1), reverse=True)
    assert lengths[0] == pytest.approx(math.hypot(1.5, 0.5), rel=1e-12)
    assert lengths[1] == pytest.approx(0.0, abs=1e-12) and lengths[2] == 0.0
    longest = np.array(shape["axes"][0]) / lengths[0]
    assert abs(longest[1]) == pytest.approx(1.0, abs=1e-12)  # the tip moves along y only
    joints = {j["name"]: j for j in reference["joints"]}
    assert joints["joint1"]["type"] == "revolute" and joints["joint1"]["axis"] == [0, 0, 1]
    assert frame["svd"]["task"]["rows"] == ["vx", "vy"]


def test_check_findings_carry_their_source_lines(tmp_path: Path) -> None:
    path = erd("tiago_description/robots/tiago_dual.urdf")
    page, data = make_report(path, tmp_path / "tiago.html", "-f", "arm_left_7_link", "-n", "4")
    check = data["check"]
    done = run_jacob(["check", str(path), "-f", "arm_left_7_link", "--format", "json"])
    findings = done.json()["result"]["files"][0]["findings"]
    assert [{k: v for k, v in f.items() if k != "snippet"} for f in check["findings"]] == findings
    inertia = next(f for f in check["findings"] if f["id"] == "J122")
    lines = path.read_text(encoding="utf-8").splitlines()
    line = inertia["location"]["line"]
    assert [line - 3, lines[line - 4]] in inertia["snippet"]
    assert [line, lines[line - 1]] in inertia["snippet"]
    assert check["exit_code"] == done.code == 1
    assert 'class="hit"' in page


def test_against_shows_the_diff_of_the_two_files(tmp_path: Path) -> None:
    old = SAMPLES / "arm7.urdf"
    new = tmp_path / "arm7.urdf"
    text = old.read_text(encoding="utf-8")
    assert text.count('<origin xyz="0 0 0.333"') <= 1
    new.write_text(text.replace('name="joint4"', 'name="elbow"'), encoding="utf-8")
    page, data = make_report(
        new, tmp_path / "diff.html", "-f", "tcp", "-n", "4", "--against", str(old)
    )
    expected = _json("diff", old, new, "--json")
    figures = data["diff"].pop("figures")
    assert data["diff"] == expected
    assert expected["structure"]["renamed_joints"] == [{"old": "joint4", "new": "elbow"}]
    old_figure, new_figure = figures
    np.testing.assert_allclose(old_figure["positions"], new_figure["positions"], atol=1e-12)
    assert 'data-section="diff"' in page


def test_against_takes_a_git_revision(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    repo = tmp_path / "repo"
    repo.mkdir()
    robot = repo / "arm.urdf"
    robot.write_text(PLANAR.read_text(encoding="utf-8"), encoding="utf-8")
    git = ["git", "-C", str(repo), "-c", "user.name=t", "-c", "user.email=t@t"]
    subprocess.run([*git, "init", "-q"], check=True)
    subprocess.run([*git, "add", "arm.urdf"], check=True)
    subprocess.run([*git, "commit", "-q", "-m", "one"], check=True)
    robot.write_text(
        PLANAR.read_text(encoding="utf-8").replace('xyz="1.0 0 0"', 'xyz="1.2 0 0"'),
        encoding="utf-8",
    )
    monkeypatch.chdir(repo)
    _, data = make_report(robot, tmp_path / "r.html", "-n", "2", "--against", "git:HEAD:arm.urdf")
    tip = next(f for f in data["diff"]["frames"] if f["frame"] == "tip")
    assert tip["max_position"] == pytest.approx(0.2, abs=1e-9)


def test_frames_default_to_the_unique_leaf_and_bad_input_is_one_line(tmp_path: Path) -> None:
    done = run_jacob(
        ["report", str(SAMPLES / "gripper_mimic.urdf"), "-o", str(tmp_path / "x.html")]
    )
    assert done.code == 2 and "--frame is required" in done.stderr
    missing = run_jacob(["report", str(PLANAR), "-o", str(tmp_path / "no" / "x.html")])
    assert missing.code == 2 and missing.stderr.count("\n") == 1
    assert "no directory" in missing.stderr
    unknown = run_jacob(["report", str(PLANAR), "-f", "nope", "-o", str(tmp_path / "y.html")])
    assert unknown.code == 2 and "nope" in unknown.stderr
    assert not (tmp_path / "x.html").exists() and not (tmp_path / "y.html").exists()


def test_stdout_and_stdin(tmp_path: Path) -> None:
    text = PLANAR.read_text(encoding="utf-8")
    done = run_jacob(["report", "-", "-n", "2", "-o", "-"], input=text)
    assert done.code == 0, done.stderr
    data = embedded(done.stdout)
    assert data["check"]["skipped"].startswith("not run: the input came from stdin")
    assert data["frames"][0]["frame"]["name"] == "tip"


def _chain_urdf(joints: int) -> str:
    links = "".join(f'<link name="l{i}"/>' for i in range(joints + 1))
    body = "".join(
        f'<joint name="j{i}" type="revolute"><parent link="l{i}"/><child link="l{i + 1}"/>'
        f'<origin xyz="0 0 0.1" rpy="{0.3 * (i % 3)} 0 0"/><axis xyz="0 {i % 2} {1 - i % 2}"/>'
        '<limit lower="-2" upper="2" effort="1" velocity="1"/></joint>'
        for i in range(joints)
    )
    return f'<?xml version="1.0"?><robot name="chain50">{links}{body}</robot>'


def test_a_50_dof_robot_with_three_frames_stays_under_5_mb(tmp_path: Path) -> None:
    path = tmp_path / "chain50.urdf"
    path.write_text(_chain_urdf(50), encoding="utf-8")
    page, data = make_report(path, tmp_path / "chain.html", "-f", "l50", "-f", "l25", "-f", "l40")
    assert data["model"]["nv"] == 50 and len(data["frames"]) == 3
    assert data["configurations"]["count"] == 201  # the default: reference + 200 samples
    size = len(page.encode("utf-8"))
    assert size < 5 * 1024 * 1024, size
    assert "<link " not in page and "src=" not in page  # nothing to fetch


def test_names_from_the_file_are_escaped(tmp_path: Path) -> None:
    path = tmp_path / "hostile.urdf"
    path.write_text(
        '<?xml version="1.0"?><robot name="&lt;/script&gt;&lt;script&gt;x()&lt;/script&gt;">'
        '<link name="base&lt;img src=x&gt;"/><link name="tip&amp;&quot;"/>'
        '<joint name="j&lt;b&gt;" type="revolute"><parent link="base&lt;img src=x&gt;"/>'
        '<child link="tip&amp;&quot;"/><axis xyz="0 0 1"/>'
        '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>',
        encoding="utf-8",
    )
    page, data = make_report(path, tmp_path / "h.html", "-n", "3")
    assert page.count("<script") == 3  # the error recorder, the data, the viewer
    assert "<img" not in page and "j<b>" not in page
    assert data["model"]["name"] == "</script><script>x()</script>"
    assert data["figures"][0]["links"] == ["base<img src=x>", 'tip&"']
