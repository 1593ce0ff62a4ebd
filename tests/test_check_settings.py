"""``jacob check`` configuration: discovery, validation, precedence and configured robots."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import pytest
from check_fakes import install_fake_rules

from jacobcli.checks.model import Severity
from jacobcli.checks.settings import (
    Settings,
    environment_settings,
    find_config,
    load_config,
    parse_size,
    resolve,
)
from jacobcli.cli.main import main
from jacobcli.errors import SettingsError

ROOT = Path(__file__).resolve().parent.parent
SAMPLES = ROOT / "sample_urdfs"


@pytest.fixture
def repo(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A robot-description repository with a good and a bad robot, and fake rules."""
    install_fake_rules(monkeypatch)
    (tmp_path / "urdf").mkdir()
    (tmp_path / "legacy").mkdir()
    shutil.copy(SAMPLES / "planar_2r.urdf", tmp_path / "urdf" / "planar.urdf")
    shutil.copy(SAMPLES / "broken" / "zero_axis.urdf", tmp_path / "legacy" / "old.urdf")
    monkeypatch.chdir(tmp_path)
    return tmp_path


def check(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = main(["check", *args])
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_find_config_walks_up_and_prefers_jacob_toml(tmp_path: Path) -> None:
    deep = tmp_path / "a" / "b"
    deep.mkdir(parents=True)
    (tmp_path / "pyproject.toml").write_text('[tool.jacob]\nfail-on = "warning"\n')
    assert find_config(deep) == (tmp_path / "pyproject.toml").resolve()
    (tmp_path / "a" / "pyproject.toml").write_text('[project]\nname = "x"\n')  # no [tool.jacob]
    assert find_config(deep) == (tmp_path / "pyproject.toml").resolve()
    (tmp_path / "jacob.toml").write_text('fail-on = "info"\n')
    assert find_config(deep) == (tmp_path / "jacob.toml").resolve()
    assert load_config(tmp_path / "jacob.toml").fail_on is Severity.INFO
    assert load_config(tmp_path / "pyproject.toml").fail_on is Severity.WARNING


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("fail-on = [", "invalid TOML"),
        ('colour = "red"', "unknown key 'colour'"),
        ('fail-on = "fatal"', "fail-on: expected error, warning or info"),
        ("samples = -1", "samples: expected an integer from 0 to 100000, got -1"),
        ('[severity]\nJ112 = "loud"', "severity.J112: expected error"),
        ('[[robots]]\nframes = ["tool"]', "robots[0]: a robot needs a path"),
        (
            '[[robots]]\npath = "a.urdf"\nroot-joint = "hinge"',
            "robots[0].root-joint: expected fixed, free-flyer, planar, got 'hinge'",
        ),
        ('select = ["J777"]', "select: unknown rule id 'J777'"),
        ('exclude = "legacy"', "exclude: expected a list of globs"),
    ],
)
def test_invalid_configuration_is_exit_2_naming_file_and_key(
    repo: Path, capsys: pytest.CaptureFixture[str], text: str, message: str
) -> None:
    (repo / "jacob.toml").write_text(text + "\n")
    code, out, err = check(capsys, "urdf")
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1
    assert "jacob.toml" in err and message in err


def test_precedence_command_line_over_environment_over_file() -> None:
    file = Settings(fail_on=Severity.INFO, samples=3, seed=1, jobs=2, source="jacob.toml")
    env = environment_settings({"JACOB_FAIL_ON": "warning", "JACOB_SAMPLES": "5"})
    cli = Settings(fail_on=Severity.ERROR)
    merged = resolve(cli, env, file)
    assert (merged.fail_on, merged.samples, merged.seed, merged.jobs) == (Severity.ERROR, 5, 1, 2)
    assert resolve(Settings(), env, file).fail_on is Severity.WARNING
    with pytest.raises(SettingsError, match="JACOB_JOBS"):
        environment_settings({"JACOB_JOBS": "zero"})
    assert environment_settings({"JACOB_SELECT": "J1, J201"}).select == ("J1", "J201")


def test_parse_size() -> None:
    assert parse_size("4G") == parse_size("4GiB") == 4 * 1024**3
    assert parse_size("512M") == 512 * 1024**2 and parse_size(1000) == 1000
    with pytest.raises(ValueError):
        parse_size("lots")


def test_no_arguments_checks_the_configured_robots(
    repo: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (repo / "pyproject.toml").write_text(
        '[tool.jacob]\nfail-on = "warning"\n\n'
        '[[tool.jacob.robots]]\npath = "urdf/*.urdf"\nframes = ["link2"]\n\n'
        '[[tool.jacob.robots]]\npath = "legacy/old.urdf"\n\n'
        '[tool.jacob.per-file-ignores]\n"legacy/*.urdf" = ["J112"]\n'
    )
    code, out, _ = check(capsys)
    assert code == 1
    lines = out.splitlines()
    assert lines[0] == "urdf/planar.urdf:52:1: J112 " + lines[0].split(" J112 ")[1]
    assert any(line.startswith("urdf/planar.urdf: J201 [error] frame link2") for line in lines)
    assert not any(line.startswith("legacy/old.urdf:") and " J112 " in line for line in lines)
    # no fake rule reports old.urdf's zero axis: its model rule did not run, which is J010
    assert any(line.startswith("legacy/old.urdf: J010 [error]") for line in lines)
    assert "in 2 of 2 files" in lines[-1]


def test_environment_and_command_line_override_the_file(
    repo: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    (repo / "jacob.toml").write_text('fail-on = "warning"\n')
    assert check(capsys, "urdf")[0] == 1  # the file: the J112 warning fails
    monkeypatch.setenv("JACOB_FAIL_ON", "error")
    assert check(capsys, "urdf")[0] == 0  # the environment wins over the file
    assert check(capsys, "urdf", "--fail-on", "warning")[0] == 1  # the command line wins
    monkeypatch.setenv("JACOB_IGNORE", "J112")
    assert check(capsys, "urdf", "--fail-on", "warning")[0] == 0
    assert check(capsys, "urdf", "--fail-on", "warning", "--no-config", "--ignore", "J2")[0] == 1


def test_exclude_from_the_file_and_the_command_line(
    repo: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (repo / "urdf" / "deep").mkdir()
    shutil.copy(SAMPLES / "planar_2r.urdf", repo / "urdf" / "deep" / "other.urdf")
    (repo / "jacob.toml").write_text('exclude = ["legacy", "urdf/deep"]\n')

    def checked(*args: str) -> list[str]:
        code, out, _ = check(capsys, *args, "--format", "json", "--exit-zero")
        assert code == 0
        return [entry["path"] for entry in json.loads(out)["result"]["files"]]

    assert checked(".") == ["urdf/planar.urdf"]
    assert checked("urdf/*.urdf", "urdf/**/*.urdf") == ["urdf/planar.urdf"]
    # --exclude replaces the file's list.
    assert checked(".", "--exclude", "planar.urdf") == ["legacy/old.urdf", "urdf/deep/other.urdf"]
    assert checked(".", "--no-config") == [
        "legacy/old.urdf",
        "urdf/planar.urdf",
        "urdf/deep/other.urdf",
    ]
    assert checked("legacy/old.urdf") == ["legacy/old.urdf"]  # named explicitly: checked


def test_exclude_applies_to_the_configured_robot_globs(
    repo: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (repo / "jacob.toml").write_text(
        'exclude = ["old*"]\n\n[[robots]]\npath = "**/*.urdf"\n\n'
        '[[robots]]\npath = "legacy/old.urdf"\n'
    )
    code, out, _ = check(capsys, "--format", "json", "--exit-zero")
    assert code == 0
    paths = [entry["path"] for entry in json.loads(out)["result"]["files"]]
    assert paths == ["urdf/planar.urdf", "legacy/old.urdf"]  # a path that is no glob is kept


def test_severity_override_from_the_file(repo: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (repo / "jacob.toml").write_text('[severity]\nfake-joint-two = "error"\n')
    code, out, _ = check(capsys, "urdf/planar.urdf")
    assert code == 1 and "J112 [error]" in out
    assert "J112 [warning]" in check(capsys, "urdf/planar.urdf", "--severity", "J1=warning")[1]


def test_nothing_to_check_is_a_usage_error(repo: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = check(capsys)
    assert code == 2 and "nothing to check" in err
    code, _, err = check(capsys, "no/such.urdf")
    assert code == 2 and "no such file or directory: no/such.urdf" in err


def test_the_documented_configuration_example_is_valid(tmp_path: Path) -> None:
    page = (ROOT / "docs" / "configuration.md").read_text(encoding="utf-8")
    example = re.search(r"```toml\n(\[tool\.jacob\].*?)```", page, re.S)
    assert example is not None
    (tmp_path / "pyproject.toml").write_text(example.group(1))
    settings = load_config(tmp_path / "pyproject.toml")
    assert settings.fail_on is Severity.WARNING and settings.file_memory == 4 * 1024**3
    (robot,) = settings.robots
    assert robot.frames == ("tool0",) and robot.xacro_args == {"prefix": "left_"}
    assert robot.packages == (f"my_description={tmp_path.resolve() / '.'}",)
