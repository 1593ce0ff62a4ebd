"""``jacob inspect`` shows a bound only where the joint has one: ``-`` for unbounded values."""

from __future__ import annotations

from pathlib import Path

from conftest import run_jacob

from jacobcli.output.render_inspect import bounds

SAMPLES = Path(__file__).resolve().parents[1] / "sample_urdfs"


def test_bounds_show_numbers_and_dashes() -> None:
    assert bounds((-2.0,), ("elbow",)) == "-2"
    assert bounds((), ()) == "-"
    assert bounds((-1.01, -1.01), ("wheel:cos", "wheel:sin")) == "-"  # cos/sin storage
    assert bounds((-1.7976931348623157e308,) * 3, ("b:x", "b:y", "b:z")) == "-"
    assert bounds((-1.0, -1.8e308, -1.01), ("b:x", "b:y", "b:cos")) == "-1, -, -"
    assert bounds((80.0,), ("wheel",)) == "80"


def joint_rows(stdout: str) -> dict[str, list[str]]:
    rows = {}
    for line in stdout.splitlines():
        cells = [cell.strip() for cell in line.split("│")[1:-1]]
        if len(cells) == 12 and cells[0] not in ("", "joint"):
            rows[cells[0]] = cells
    return rows


def test_continuous_joints_show_no_cos_sin_bounds() -> None:
    run = run_jacob(["inspect", SAMPLES / "continuous_wheel.urdf", "--color", "never"])
    assert run.code == 0, run.stderr
    rows = joint_rows(run.stdout)
    turntable = rows["turntable_joint"]
    assert turntable[1] == "continuous" and turntable[4:6] == ["-", "-"]
    assert turntable[6:8] == ["80", "1.5"]  # effort and velocity are real limits
    assert rows["shoulder_joint"][4:6] == ["-2", "2"]
    assert "1.01" not in run.stdout


def test_the_free_flyer_row_has_no_huge_numbers_and_names_its_ends() -> None:
    run = run_jacob(
        ["inspect", SAMPLES / "arm7.urdf", "--root-joint", "free-flyer", "--color", "never"]
    )
    assert run.code == 0, run.stderr
    root = next(cells for name, cells in joint_rows(run.stdout).items() if cells[1] == "free-flyer")
    assert root[2].startswith("universe -> ")
    assert root[4:8] == ["-", "-", "-", "-"]
    assert "1.798e+308" not in run.stdout and "? -> ?" not in run.stdout
