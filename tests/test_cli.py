"""The CLI: version, help, option parsing, error lines and exit codes (in-process)."""

from __future__ import annotations

import re

import pytest
from conftest import SAMPLES, hang_guard
from typer.testing import CliRunner

import jacobcli
from jacobcli.cli.app import COMMAND_MODULES, build_app

pytestmark = pytest.mark.usefixtures("clean_env")  # no NO_COLOR, JACOB_*, ROS paths

PLANAR = SAMPLES / "planar_2r.urdf"


def registered_commands() -> list[tuple[str, str]]:
    """(name, help) of every subcommand, read from the click group Typer builds."""
    import typer

    group = typer.main.get_command(build_app())
    return [(name, command.help or "") for name, command in group.commands.items()]


def test_version(jacob) -> None:
    for flag in ("--version", "-V"):
        run = jacob([flag])
        assert run.code == 0
        assert run.stdout == f"jacob {jacobcli.__version__}\n"


@pytest.mark.parametrize("flag", ["--help", "-h"])
def test_help_lists_every_subcommand_with_a_summary(jacob, flag) -> None:
    run = jacob([flag])
    assert run.code == 0
    commands = registered_commands()
    assert len(commands) >= len(COMMAND_MODULES) >= 1
    for name, help_text in commands:
        summary = help_text.strip().splitlines()[0]
        assert summary, f"{name} has no help"
        match = re.search(rf"^\s+{re.escape(name)}\s+(\S.*)$", run.stdout, re.MULTILINE)
        assert match, f"{name} missing from --help"
        assert summary.startswith(match.group(1).rstrip(".…")[:20])


def test_bare_jacob_prints_help_and_exits_2(jacob) -> None:
    run = jacob([])
    assert run.code == 2
    assert "Usage: jacob" in run.stderr and "jacob: error" not in run.stderr
    assert "inspect" in run.stderr


def test_inspect_help_shows_the_shared_options(jacob) -> None:
    run = jacob(["inspect", "-h"])
    assert run.code == 0
    for option in (
        "--urdf",
        "--xacro-arg",
        "--package",
        "--package-path",
        "--root-joint",
        "--no-mimic",
        "--frame",
        "--reference",
        "--q",
        "--joint",
        "--q-file",
        "--at",
        "--seed",
        "--degrees",
        "--strict-limits",
        "--format",
        "--json",
        "--color",
        "--tree",
        "--frames",
    ):
        assert option in run.stdout, option


def test_positional_and_urdf_option_are_the_same(jacob) -> None:
    a = jacob(["inspect", PLANAR, "--json"])
    b = jacob(["inspect", "--urdf", PLANAR, "--json"])
    c = jacob(["inspect", PLANAR, "--format", "json"])
    assert a.code == b.code == c.code == 0
    assert a.json() == b.json() == c.json()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["inspect"], "no input: pass a URDF/xacro path, --urdf PATH, or - for stdin"),
        (["inspect", PLANAR, "--urdf", SAMPLES / "arm7.urdf"], "two inputs given"),
        (["svd", PLANAR, "--format", "xml"], "'-F': expected table or json, got 'xml'"),
        (["inspect", PLANAR, "--format", "xml"], "expected table, json, dot or mermaid, got 'xml'"),
        (["inspect", PLANAR, "--color", "rainbow"], "'--color': expected auto, always or never"),
        (
            ["inspect", PLANAR, "-f", "tip", "--reference", "body"],
            "expected local, world or local-world-aligned",
        ),
        # click words it "No such option: --x" (Typer >= 0.29) or "No such option '--x'."
        (["inspect", PLANAR, "--no-such-option"], "No such option"),
        (["no-such-command"], "No such command"),
        (["inspect", PLANAR, "--seed", "x"], "Invalid value for '--seed'"),
        (
            ["inspect", PLANAR, "-f", "tip", "--at", "random", "--seed", "-1"],
            "'--seed': expected an integer from 0 to 4294967295, got -1",
        ),
        (
            ["inspect", PLANAR, "-f", "tip", "--samples", "-2"],
            "expected an integer from 0 to 100000, got -2",
        ),
    ],
)
def test_usage_errors_are_one_line_exit_2(jacob, args, message) -> None:
    run = jacob(args)
    assert run.code == 2
    assert run.stdout == ""
    (line,) = run.stderr.splitlines()
    assert line.startswith("jacob: error: ")
    assert message in line


def test_internal_error_is_exit_3_and_debug_shows_the_traceback(jacob, monkeypatch) -> None:
    import jacobcli.commands.inspect as inspect_module

    def broken(*args, **kwargs):
        raise ZeroDivisionError("boom")

    monkeypatch.setattr(inspect_module, "inspect_robot", broken)
    run = jacob(["inspect", PLANAR])
    assert run.code == 3
    assert run.stderr == (
        "jacob: error: internal error: ZeroDivisionError: boom "
        "(run with --debug for the traceback)\n"
    )
    debug = jacob(["inspect", PLANAR, "--debug"])
    assert debug.code == 3 and "Traceback" in debug.stderr and "ZeroDivisionError" in debug.stderr
    monkeypatch.setenv("JACOB_DEBUG", "1")
    assert "Traceback" in jacob(["inspect", PLANAR]).stderr
    monkeypatch.setenv("JACOB_DEBUG", "0")
    assert "Traceback" not in jacob(["inspect", PLANAR]).stderr


def test_known_errors_have_no_traceback_unless_debug(jacob) -> None:
    plain = jacob(["inspect", SAMPLES / "absent.urdf"])
    assert plain.code == 2 and "Traceback" not in plain.stderr
    debug = jacob(["--debug", "inspect", SAMPLES / "absent.urdf"])
    assert debug.code == 2 and "Traceback" in debug.stderr
    assert debug.stderr.rstrip().endswith("no such file")


def test_error_lines_strip_control_characters(jacob, tmp_path) -> None:
    run = jacob(["inspect", PLANAR, "--frame", "ti\x1b[31mp"])
    assert run.code == 2
    assert "\x1b" not in run.stderr
    assert "did you mean: tip" in run.stderr


def test_cli_runner_on_build_app() -> None:
    runner = CliRunner()
    app = build_app()
    result = runner.invoke(app, ["inspect", str(PLANAR), "--frame", "tip", "--json"])
    assert result.exit_code == 0, result.output
    assert '"nv": 2' in result.stdout
    helped = runner.invoke(app, ["--help"])
    assert helped.exit_code == 0 and "inspect" in helped.stdout


@pytest.mark.parametrize("command", ["inspect", "svd", "ik-step", "torque", "fd-check", "check"])
def test_help_names_what_each_value_option_takes(jacob, command: str) -> None:
    """Repeatable and vector options show what to type (NAME=DIR, X,Y,Z), not a Python type."""
    run = jacob([command, "--help"])
    assert run.code == 0
    text = " ".join(run.stdout.split())
    assert not re.search(r"--[a-z-]+ <list\[", text)
    assert "--package NAME=DIR" in text and "--xacro-arg NAME:=VALUE" in text
    assert re.search(r"-f, --frame\s+FRAME", text)


@pytest.mark.parametrize(
    "args",
    [
        ["inspect", "--tree", "--frames", "-f", "tcp", "--qdot", "1,1,1,1,1,1,1"],
        ["svd", "-f", "tcp", "--samples", "2"],
        ["ik-step", "-f", "tcp", "--twist", "0.01,0,0,0,0,0"],
        ["torque", "-f", "tcp", "--wrench", "0,0,-10,0,0,0"],
        ["fd-check", "-f", "tcp", "--samples", "2", "--cross-parser"],
        ["check", "--format", "table", "--verbose"],
    ],
    ids=lambda a: a[0],
)
def test_table_output_prints_values_never_python_objects(jacob, args: list[str]) -> None:
    """A record's method or a bare object repr must never reach a table (e.g. 'f.index')."""
    run = jacob([args[0], SAMPLES / "arm7.urdf", *args[1:], "--color", "never"])
    assert run.code in (0, 1), run.stderr
    for leak in ("object at 0x", "<built-in method", "<bound method", "NamedTuple"):
        assert leak not in run.stdout, leak
    if args[0] == "inspect":
        assert re.search(r"│\s+0\s+│ universe", run.stdout) or re.search(
            r"\b0\s+universe", run.stdout
        )


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["inspect", "-f", "tip", "-n", "100000001"],
            "'--samples' / '-n': expected an integer from 0 to 100000",
        ),
        (
            ["svd", "-f", "tip", "--generic-samples", "100001"],
            "expected an integer from 1 to 100000",
        ),
        (["check", "-n", "100001"], "'--samples' / '-n': expected an integer from 0 to 100000"),
        (
            ["ik-step", "-f", "tip", "--target-xyz", "1,0,0", "--iterations", "100001"],
            "'--iterations': expected an integer from 1 to 100000",
        ),
        (["check", "--file-timeout", "-1"], "'--file-timeout': expected a finite number > 0"),
        (["check", "--file-timeout", "nan"], "> 0 and <= 604800 seconds, got nan"),
        (["check", "-o", "/nonexistent/dir/report.json"], "no directory /nonexistent/dir"),
    ],
    ids=lambda v: v[0] if isinstance(v, list) else "",
)
def test_counts_and_budgets_that_would_run_for_ever_are_usage_errors(
    jacob, args: list[str], message: str
) -> None:
    run = jacob([args[0], SAMPLES / "planar_2r.urdf", *args[1:]])
    assert run.code == 2, run.stderr
    assert message in run.stderr


def test_a_report_that_cannot_be_written_is_an_input_error(jacob) -> None:
    run = jacob(["check", SAMPLES / "planar_2r.urdf", "-o", "/dev/full", "--format", "json"])
    assert run.code == 2 and "cannot write the report: No space left on device" in run.stderr


def test_diff_of_a_frame_neither_model_has_is_refused(jacob) -> None:
    arm = SAMPLES / "arm7.urdf"
    run = jacob(["diff", arm, arm, "-f", "no_such_frame", "--samples", "0"])
    assert run.code == 2 and "no frame 'no_such_frame' in either model" in run.stderr


def test_a_file_memory_budget_too_small_to_load_names_the_budget() -> None:
    """A fresh process (a test process's spare heap could serve the child without new memory)."""
    import subprocess
    import sys
    from pathlib import Path

    jacob = Path(sys.executable).with_name("jacob")
    args = ["check", str(SAMPLES / "planar_2r.urdf"), "--file-memory", "1K", "--format", "concise"]
    done = subprocess.run(
        [str(jacob), *args], capture_output=True, text=True, timeout=hang_guard(120)
    )
    assert done.returncode == 1, done.stderr
    assert "the per-file memory budget (1024 bytes, --file-memory) ran out while" in done.stdout
    assert "MemoryError" not in done.stdout
