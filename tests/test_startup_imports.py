"""Start-up hygiene: which modules a jacob process imports (never how long it takes).

``--help``, ``--version`` and usage errors must not load Pinocchio, yourdfpy or numpy; a
Pinocchio-only command must not load yourdfpy, pydantic (Typer's coercion, see
:mod:`jacobcli.cli.plain_params`) or, with ``--json``, rich.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import IMPORT_PROBE, hang_guard, run_import_probe

from jacobcli.bounds import BadValue
from jacobcli.cli import plain_params

SAMPLES = Path(__file__).resolve().parents[1] / "sample_urdfs"
HEAVY = ("pinocchio", "yourdfpy", "numpy", "trimesh", "scipy", "pydantic", "rich", "lxml")


@pytest.mark.parametrize(
    "args",
    [
        ("--help",),
        ("--version",),
        ("inspect", "--help"),
        ("fd-check", "--help"),
        ("check", "--help"),
        ("report", "--help"),
        ("inspect", "--no-such-option"),
        ("no-such-command",),
    ],
)
def test_help_version_and_usage_errors_import_nothing_heavy(args: tuple[str, ...]) -> None:
    code, modules = run_import_probe(*args)
    assert code in (0, 2)
    assert "typer" in modules  # the probe did run jacob
    assert not modules & set(HEAVY), sorted(modules & set(HEAVY))


@pytest.mark.parametrize(
    "command",
    ["inspect", "svd", "ik-step --twist 0,0,0.05,0,0,0", "torque", "fd-check --no-extra-checks"],
)
def test_pinocchio_command_with_json_imports_neither_yourdfpy_nor_pydantic_nor_rich(
    command: str,
) -> None:
    code, modules = run_import_probe(
        *command.split(), str(SAMPLES / "arm7.urdf"), "-f", "tcp", "--samples", "2", "--json"
    )
    assert code in (0, 1)
    assert "pinocchio" in modules
    assert not modules & {"yourdfpy", "trimesh", "scipy", "pydantic", "rich"}


def test_table_output_still_uses_rich() -> None:
    code, modules = run_import_probe("inspect", str(SAMPLES / "arm7.urdf"))
    assert code == 0
    assert "rich" in modules
    assert "pydantic" not in modules


@pytest.mark.skipif(plain_params.RuntimeParam is None, reason="Typer without pydantic coercion")
@pytest.mark.parametrize(
    ("annotation", "texts"),
    [
        (int, ["0", "12", "-3", "+5", "007", "1_000", " 5", "5.0", "1e3", "0x10", "", "٣"]),
        (
            float,
            ["1", "1.5", "-1e-6", ".5", "5.", "+.5e-3", "1E5", "1e400", "inf", "nan", "1_0", "x"],
        ),
        (str, ["", "panda_hand", "a b", "-"]),
    ],
)
def test_plain_coercion_agrees_with_typers_pydantic_coercion(
    annotation: type, texts: list[str]
) -> None:
    from pydantic import TypeAdapter, ValidationError
    from typer.models import OptionInfo

    convert = plain_params.converter_for(annotation, OptionInfo())
    assert convert is not None
    adapter = TypeAdapter(annotation)
    handled = 0
    for text in texts:
        try:
            converted = convert(text)
        except BadValue:
            continue  # refused in jacob's words (stricter than pydantic: 1_0 and 5.0 are no ints)
        if converted is plain_params._UNHANDLED:
            continue  # Typer's own coercer decides (and words the error)
        handled += 1
        try:
            expected = adapter.validate_python(text)
        except ValidationError:
            pytest.fail(f"plain coercion accepted {text!r} as {converted!r}; pydantic refuses it")
        assert type(converted) is type(expected)
        assert converted == expected or (converted != converted and expected != expected)
    assert handled >= 3


def test_parameters_with_checks_keep_typers_coercer() -> None:
    from typer.models import OptionInfo

    assert plain_params.converter_for(int, OptionInfo(min=0)) is None
    assert plain_params.converter_for(Path, OptionInfo(exists=True)) is None
    assert plain_params.converter_for(tuple[int, int], OptionInfo()) is None
    assert plain_params.converter_for(list[int], OptionInfo()) is not None


def test_values_plain_coercion_refuses_get_the_bounds_wording() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "jacobcli", "inspect", str(SAMPLES / "arm7.urdf"), "-n", "abc"],
        capture_output=True,
        text=True,
        timeout=hang_guard(120),
    )
    assert done.returncode == 2
    assert "Invalid value for '--samples' / '-n'" in done.stderr
    assert "expected an integer from 0 to 100000, got 'abc'" in done.stderr  # one wording


def test_jacob_owns_its_process_with_one_openblas_thread_unless_told() -> None:
    probe = "import os, sys; sys.argv = ['jacob', '--version']; " + (
        "import jacobcli.cli.main as m; m.sys.exit = lambda code: None; m.run(); "
        "print(os.environ['OPENBLAS_NUM_THREADS'])"
    )
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, env=env)
    assert done.stdout.splitlines()[-1] == "1"
    env["OPENBLAS_NUM_THREADS"] = "2"
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, env=env)
    assert done.stdout.splitlines()[-1] == "2"


def test_fd_check_loads_neither_the_cross_check_nor_numpy_ma_unless_asked() -> None:
    probe = IMPORT_PROBE.replace("{m.split('.')[0] for m in sys.modules}", "set(sys.modules)")
    args = ["fd-check", str(SAMPLES / "arm7.urdf"), "-f", "tcp", "--samples", "0", "--json"]
    done = subprocess.run(
        [sys.executable, "-c", probe, *args],
        capture_output=True,
        text=True,
        timeout=hang_guard(120),
    )
    line = next(line for line in done.stderr.splitlines() if line.startswith("MODULES "))
    modules = set(json.loads(line.split(" ", 1)[1]))
    assert "jacobcli.commands.fd_check" in modules
    assert not modules & {"numpy.ma", "jacobcli.commands.fd_cross_check", "yourdfpy"}


def test_help_lists_the_commands_without_building_them_and_as_built() -> None:
    import typer

    from jacobcli.cli.app import COMMANDS, build_app

    group = typer.main.get_command(build_app())
    lazy = group.get_help(typer.Context(group, info_name="jacob"))
    assert not group.commands._built  # type: ignore[attr-defined]  # nothing was built
    for name in COMMANDS:
        group.commands[name]  # build every command, as before the lazy listing
    built = group.get_help(typer.Context(group, info_name="jacob"))
    assert lazy == built and all(name in lazy for name in COMMANDS)


REPORT_MODULES = ("jacobcli.html_report", "jacobcli.cli.html_report_run")
"""What ``report`` loads; ``cmd_report`` itself imports Typer only (``--help`` lists it)."""


@pytest.mark.parametrize(
    "args",
    [
        ("--help",),
        ("inspect", "ARM", "-f", "tcp", "--json"),
        ("inspect", "ARM", "--format", "dot"),
        ("svd", "ARM", "-f", "tcp", "--samples", "2"),
        ("fd-check", "ARM", "-f", "tcp", "--samples", "1", "--json"),
        ("check", "ARM", "--format", "json"),
        ("diff", "ARM", "ARM", "--samples", "1", "--json"),
    ],
)
def test_no_other_command_imports_the_report(args: tuple[str, ...]) -> None:
    """``jacob report``'s modules (page, SVG, viewer) load for ``report`` only."""
    probe = IMPORT_PROBE.replace("{m.split('.')[0] for m in sys.modules}", "set(sys.modules)")
    argv = [str(SAMPLES / "arm7.urdf") if a == "ARM" else a for a in args]
    done = subprocess.run(
        [sys.executable, "-c", probe, *argv],
        capture_output=True,
        text=True,
        timeout=hang_guard(120),
    )
    line = next(line for line in done.stderr.splitlines() if line.startswith("MODULES "))
    modules = set(json.loads(line.split(" ", 1)[1]))
    assert "jacobcli.cli.main" in modules
    assert not {m for m in modules if m.startswith(REPORT_MODULES)}, args


def test_report_imports_its_modules_but_not_yourdfpy(tmp_path: Path) -> None:
    probe = IMPORT_PROBE.replace("{m.split('.')[0] for m in sys.modules}", "set(sys.modules)")
    argv = ["report", str(SAMPLES / "planar_2r.urdf"), "-n", "2", "--no-check"]
    done = subprocess.run(
        [sys.executable, "-c", probe, *argv, "-o", str(tmp_path / "r.html")],
        capture_output=True,
        text=True,
        timeout=hang_guard(120),
    )
    line = next(line for line in done.stderr.splitlines() if line.startswith("MODULES "))
    modules = set(json.loads(line.split(" ", 1)[1]))
    assert "jacobcli.html_report.page" in modules and (tmp_path / "r.html").is_file()
    assert not modules & {"yourdfpy", "trimesh", "scipy", "pydantic"}


@pytest.mark.parametrize(
    "statement",
    [
        "import jacobcli",
        "import jacobcli.api",
        "import jacobcli; jacobcli.load; jacobcli.check; jacobcli.JacobError",
        "import jacobcli.pytest_plugin",
    ],
)
def test_the_python_api_and_the_pytest_plugin_import_nothing_heavy(statement: str) -> None:
    probe = f"{statement}; import sys, json; print(json.dumps(sorted(sys.modules)))"
    done = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, timeout=120, cwd=SAMPLES
    )
    assert done.returncode == 0, done.stderr
    modules = {name.split(".")[0] for name in json.loads(done.stdout.splitlines()[-1])}
    assert "jacobcli" in modules
    assert not modules & {"pinocchio", "numpy", "typer", "rich", "yourdfpy", "lxml"}, sorted(
        modules & {"pinocchio", "numpy", "typer", "rich", "yourdfpy", "lxml"}
    )
