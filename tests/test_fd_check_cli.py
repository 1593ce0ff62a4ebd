"""``jacob fd-check`` on the command line: exit codes, JSON envelope, table output."""

from __future__ import annotations

from conftest import SAMPLES, erd, validate_output
from test_cross_parser import UNNORMALISED_PRISMATIC


def test_json_passes_and_matches_the_schema(jacob, output_schema) -> None:
    run = jacob(
        [
            "fd-check",
            SAMPLES / "planar_2r.urdf",
            "--frame",
            "tip",
            "--json",
            "--samples",
            "5",
            "--seed",
            "9",
        ]
    )
    assert run.code == 0, run.stderr
    document = run.json()
    validate_output(document, output_schema)
    assert document["command"] == "fd-check"
    result = document["result"]
    assert result["passed"] and result["seed"] == 9 and result["eps"] == 1e-5
    assert document["settings"]["seed"] == 9 and document["settings"]["samples"] == 6
    assert len(result["configurations"]) == 6
    assert result["finite_difference"]["max_abs_error"] < 1e-9
    assert result["finite_difference"]["per_column_max_error"]["cols"] == ["joint1", "joint2"]
    assert {c["name"] for c in result["checks"]} >= {"time-variation", "reference-frames"}


def test_default_samples_and_world_note(jacob) -> None:
    run = jacob(
        [
            "fd-check",
            erd("panda_description/urdf/panda.urdf"),
            "-f",
            "panda_hand",
            "--reference",
            "world",
            "--json",
        ]
    )
    assert run.code == 0, run.stderr
    result = run.json()["result"]
    assert len(result["configurations"]) == 25  # neutral + 24 random
    assert "v_world = v_p + p × ω" in result["world_comparison"]


def test_genuine_failure_exits_1(jacob, tmp_path, output_schema) -> None:
    path = tmp_path / "axis.urdf"
    path.write_text(UNNORMALISED_PRISMATIC)
    run = jacob(["fd-check", path, "-f", "l2", "--cross-parser", "--json", "-n", "3"])
    assert run.code == 1, run.stderr
    document = run.json()
    validate_output(document, output_schema)
    cross = document["result"]["cross_parser"]
    assert not cross["passed"] and cross["jacobian"]["worst_column"] == "j2"
    table = jacob(["fd-check", path, "-f", "l2", "--cross-parser", "--color", "never", "-n", "3"])
    assert table.code == 1 and "FAIL" in table.stdout and "yourdfpy" in table.stdout


def test_table_with_sweep_and_usage_errors(jacob) -> None:
    run = jacob(
        [
            "fd-check",
            SAMPLES / "planar_2r.urdf",
            "-f",
            "tip",
            "--eps-sweep",
            "--color",
            "never",
            "-n",
            "2",
        ]
    )
    assert run.code == 0, run.stderr
    assert "best step 1e-05" in run.stdout and "U-shaped" in run.stdout
    assert jacob(["fd-check", SAMPLES / "planar_2r.urdf", "-f", "tip", "--eps", "0"]).code == 2
    assert jacob(["fd-check", SAMPLES / "planar_2r.urdf", "-f", "nope"]).code == 2


def test_explicit_configurations_get_no_default_random_samples(jacob, tmp_path) -> None:
    """The default samples are for "no configuration given"; --samples still adds them."""
    q_file = tmp_path / "qs.json"
    q_file.write_text("[[0.1, 0.2], [0.3, -0.4], [1.0, 2.0]]")
    base = ["fd-check", SAMPLES / "planar_2r.urdf", "--frame", "tip", "--json"]
    given = jacob([*base, "--q-file", q_file]).json()
    assert [c["label"] for c in given["result"]["configurations"]] == [
        "qs.json[0]",
        "qs.json[1]",
        "qs.json[2]",
    ]
    added = jacob([*base, "--q-file", q_file, "--samples", "2"]).json()
    assert len(added["result"]["configurations"]) == 5
    default = jacob(base).json()
    assert len(default["result"]["configurations"]) == 25  # neutral + 24 random
