"""jacob compare files and CLI: every format round-trips through --export, exit codes, JSON."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import SAMPLES, erd, validate_output

from jacobcli.loading.user_jacobians import load_user_jacobians

ARM7 = SAMPLES / "arm7.urdf"


@pytest.mark.parametrize("suffix", ["json", "csv", "npz"])
@pytest.mark.parametrize(
    ("rows", "reference", "order"),
    [("vw", "local-world-aligned", "pinocchio"), ("wv", "world", "urdf")],
)
def test_export_then_compare_passes(jacob, tmp_path, suffix, rows, reference, order):
    path = tmp_path / f"j.{suffix}"
    args = ["compare", ARM7, "--frame", "tcp", "--export", path, "--samples", "3", "--seed", "5"]
    exported = jacob([*args, "--rows", rows, "--reference", reference, "--joint-order", order])
    assert exported.code == 0, exported.stderr
    assert "wrote 4 Jacobians of tcp" in exported.stdout
    loaded = load_user_jacobians(path)
    assert (loaded.frame, loaded.reference, loaded.rows) == ("tcp", reference, rows)
    assert len(loaded.samples) == 4 and loaded.samples[0].jacobian.shape == (6, 7)
    checked = jacob(["compare", ARM7, "--jacobian", path])
    assert checked.code == 0, checked.stdout + checked.stderr
    assert "PASS: 4 of 4" in checked.stdout


def test_npy_takes_configurations_from_the_command_line(jacob, tmp_path):
    path = tmp_path / "j.npy"
    common = ["--frame", "flange", "--samples", "2", "--seed", "9"]
    assert jacob(["compare", ARM7, "--export", path, *common]).code == 0
    assert np.load(path).shape == (3, 6, 7)
    assert jacob(["compare", ARM7, "--jacobian", path, *common]).code == 0
    wrong = jacob(["compare", ARM7, "--jacobian", path, "--frame", "flange", "--samples", "1"])
    assert wrong.code == 2 and "3 Jacobians but 2 configurations" in wrong.stderr


def test_documented_json_form_and_failure_diagnosis(jacob, tmp_path, output_schema):
    """docs/commands/compare.md's JSON form, the flange's Jacobian handed in as the TCP's."""
    from jacobcli.kinematics.reference import Reference
    from jacobcli.loading.loader import LoadOptions, load_robot

    robot = load_robot(LoadOptions(str(ARM7)))
    q = {"joint1": 0.3, "joint2": -0.5, "joint4": 1.1, "joint6": 0.7}
    from jacobcli.kinematics.configuration import from_joint_values

    vector = from_joint_values(robot, q, False)
    flange = robot.frame_jacobian(vector, robot.frame("flange"), Reference.LOCAL_WORLD_ALIGNED)
    document = {
        "frame": "tcp",
        "reference": "local_world_aligned",
        "samples": [
            {"q": q, "jacobian": flange.tolist(), "joints": robot.velocity_labels()},
            {"q": list(vector), "jacobian": flange.tolist()},
        ],
    }
    path = tmp_path / "mine.json"
    path.write_text(json.dumps(document))
    run = jacob(["compare", ARM7, "--jacobian", path, "--json"])
    assert run.code == 1
    out = run.json()
    validate_output(out, output_schema)
    result = out["result"]
    assert result["passed"] is False and result["declared"]["frame"] == "tcp"
    assert [s["passed"] for s in result["samples"]] == [False, False]
    (diagnosis,) = result["diagnosis"]
    assert diagnosis["mistakes"] == ["offset"]
    np.testing.assert_allclose(diagnosis["offset"], [0, 0, -0.107], atol=1e-9)
    assert diagnosis["offset_frames"][0] == "flange"
    table = jacob(["compare", ARM7, "--jacobian", path])
    assert table.code == 1 and "using flange instead of tcp" in table.stdout


def test_documented_csv_layout(jacob, tmp_path):
    """3 x N linear rows, q as name=value fields, comments and blank lines."""
    from jacobcli.kinematics.reference import Reference
    from jacobcli.loading.loader import LoadOptions, load_robot

    robot = load_robot(LoadOptions(str(ARM7)))
    q = np.zeros(7)
    q[1] = 0.4
    linear = robot.frame_jacobian(q, robot.frame("tcp"), Reference.WORLD)[:3]
    lines = ["# my controller", "frame,tcp", "reference,local-world-aligned", "", "q,joint2=0.4"]
    lines += ["J," + ",".join(repr(float(v)) for v in row) for row in linear]
    path = tmp_path / "mine.csv"
    path.write_text("\n".join(lines) + "\n")
    run = jacob(["compare", ARM7, "--jacobian", path])
    assert run.code == 1
    assert "matches WORLD, you declared LOCAL_WORLD_ALIGNED" in run.stdout


def test_ur5_npz_written_by_hand(jacob, tmp_path):
    from jacobcli.kinematics.reference import Reference
    from jacobcli.loading.loader import LoadOptions, load_robot

    ur5 = erd("ur_description/urdf/ur5_robot.urdf")
    robot = load_robot(LoadOptions(str(ur5)))
    qs = np.array([[0.1, -1.0, 1.2, 0.3, 0.5, -0.2], [0.0, -0.5, 0.8, -0.3, 1.5, 0.9]])
    jacs = np.stack([robot.frame_jacobian(q, robot.frame("tool0"), Reference.LOCAL) for q in qs])
    path = tmp_path / "ur5.npz"
    np.savez(path, q=qs, jacobian=jacs, frame=np.array("tool0"), reference=np.array("local"))
    assert jacob(["compare", ur5, "--jacobian", path]).code == 0
    swapped = tmp_path / "ur5_wv.npz"
    np.savez(swapped, q=qs, jacobian=jacs[:, [3, 4, 5, 0, 1, 2]], frame=np.array("tool0"))
    run = jacob(["compare", ur5, "--jacobian", swapped, "--reference", "local"])
    assert run.code == 1 and "rows are [w, v]" in run.stdout


@pytest.mark.parametrize(
    ("content", "message"),
    [
        ("{}", "expected an object with 'q' and 'jacobian'"),
        ('{"samples": [{"q": [0,0,0,0,0,0,0], "jacobian": [["a"]]}]}', "not a matrix"),
        ('{"samples": [{"q": [0, 0], "jacobian": [[1]]}]}', "model needs nq = 7"),
        ('{"samples": [{"q": {"nope": 1}, "jacobian": [[1]]}]}', "no joint named 'nope'"),
    ],
)
def test_bad_files_are_input_errors(jacob, tmp_path, content, message):
    path = tmp_path / "bad.json"
    path.write_text(content)
    run = jacob(["compare", ARM7, "--frame", "tcp", "--jacobian", path])
    assert run.code == 2 and message in run.stderr


def test_usage_errors(jacob, tmp_path):
    assert jacob(["compare", ARM7]).code == 2
    assert jacob(["compare", ARM7, "--export", tmp_path / "x.txt"]).code == 2
    run = jacob(["compare", ARM7, "--frame", "tcp", "--export", tmp_path / "x.json", "--rows", "x"])
    assert run.code == 2 and "--rows" in run.stderr


def test_hostile_jacobian_files_are_input_errors(tmp_path):
    from jacobcli.errors import InputError

    deep = tmp_path / "deep.json"
    deep.write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(InputError, match="nested too deeply"):
        load_user_jacobians(deep)
    wide = tmp_path / "wide.csv"
    wide.write_text("q,0.3,0.4\nJ," + "1" * 200_000 + ",1\n")
    with pytest.raises(InputError, match="not valid CSV: field larger than field limit"):
        load_user_jacobians(wide)
