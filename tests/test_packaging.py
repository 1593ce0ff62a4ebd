"""Packaging: the licence, the built sdist and wheel (metadata, contents, check-wheel-contents),
the tested dependency floors and their CI target, and shell completion."""

from __future__ import annotations

import email.parser
import importlib.metadata
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest
from conftest import REPO
from packaging.metadata import Metadata
from packaging.requirements import Requirement

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10: jacob depends on tomli there
    import tomli as tomllib  # type: ignore[no-redef]

PYPROJECT = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))
PROJECT = PYPROJECT["project"]
JACOB = Path(sys.executable).with_name("jacob")
SOURCE_IGNORED = shutil.ignore_patterns(
    ".git", ".venv*", "__pycache__", "*.egg-info", "build", "dist", ".*_cache", ".hypothesis"
)
PACKAGE_FILES = sorted(
    path.relative_to(REPO).as_posix()
    for path in (REPO / "jacobcli").rglob("*")
    if path.is_file() and "__pycache__" not in path.parts
)


def _timeout(seconds: float) -> float:
    return seconds * float(os.environ.get("JACOB_TEST_TIME_FACTOR", "1"))


@pytest.fixture(scope="module")
def dist(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """The sdist, and the wheel ``build`` makes from that sdist, of a copy of this checkout."""
    base = tmp_path_factory.mktemp("dist")
    source = base / "source"
    shutil.copytree(REPO, source, ignore=SOURCE_IGNORED)
    done = subprocess.run(
        [sys.executable, "-m", "build", "--no-isolation", "--outdir", str(base / "out"), "."],
        cwd=source,
        capture_output=True,
        text=True,
        timeout=_timeout(600),
    )
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    (sdist,) = (base / "out").glob("*.tar.gz")
    (wheel,) = (base / "out").glob("*.whl")
    return {"sdist": sdist, "wheel": wheel}


def test_license_is_the_declared_bsd_3_clause() -> None:
    text = (REPO / "LICENSE").read_text(encoding="utf-8")
    assert text.startswith("BSD 3-Clause License")
    assert re.search(r"Copyright \(c\) \d{4}, the jacob developers", text)
    assert "Neither the name of the copyright holder nor the names of its" in text
    assert PROJECT["license"] == "BSD-3-Clause" and PROJECT["license-files"] == ["LICENSE"]


def test_wheel_metadata(dist: dict[str, Path]) -> None:
    with zipfile.ZipFile(dist["wheel"]) as wheel:
        info = f"jacobcli-{importlib.metadata.version('jacobcli')}.dist-info"
        raw = wheel.read(f"{info}/METADATA")
        licence = wheel.read(f"{info}/licenses/LICENSE")
    assert licence == (REPO / "LICENSE").read_bytes()
    metadata = Metadata.from_email(raw, validate=True)  # raises on invalid core metadata
    headers = email.parser.BytesParser().parsebytes(raw)
    assert headers["License-Expression"] == "BSD-3-Clause"
    assert headers.get_all("License-File") == ["LICENSE"]
    assert metadata.requires_python is not None and str(metadata.requires_python) == ">=3.10"
    urls = dict(url.split(", ", 1) for url in headers.get_all("Project-URL"))
    assert set(urls) >= {"Homepage", "Source", "Issues"}
    classifiers = headers.get_all("Classifier")
    assert "Typing :: Typed" in classifiers and "Environment :: Console" in classifiers
    runtime = {str(r) for r in metadata.requires_dist or () if "extra" not in str(r.marker)}
    assert runtime == {str(Requirement(r)) for r in PROJECT["dependencies"]}
    assert headers["Description-Content-Type"] == "text/markdown"


def test_wheel_contents_pass_check_wheel_contents(dist: dict[str, Path]) -> None:
    done = subprocess.run(
        [sys.executable, "-m", "check_wheel_contents", str(dist["wheel"])],
        capture_output=True,
        text=True,
        timeout=_timeout(120),
    )
    assert done.returncode == 0, done.stdout + done.stderr
    with zipfile.ZipFile(dist["wheel"]) as wheel:
        names = wheel.namelist()
    package = sorted(n for n in names if n.startswith("jacobcli/"))
    assert package == PACKAGE_FILES  # every module, the JSON schemas and py.typed; nothing else
    assert all(n.startswith(("jacobcli/", "jacobcli-")) for n in names)


def test_sdist_is_the_package_without_tests(dist: dict[str, Path]) -> None:
    with tarfile.open(dist["sdist"]) as sdist:
        names = [name.split("/", 1)[1] for name in sdist.getnames() if "/" in name]
    assert not [n for n in names if n.startswith(("tests/", "bench/", "sample_urdfs/", ".ci/"))]
    assert {"LICENSE", "README.md", "pyproject.toml"} <= set(names)
    assert set(PACKAGE_FILES) <= set(names)


def _lowest_constraints():  # the CI script, loaded from its file
    spec = importlib.util.spec_from_file_location("lowest", REPO / ".ci" / "lowest_constraints.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_runtime_dependency_has_a_floor_pinned_by_test_lowest() -> None:
    lowest = _lowest_constraints()
    pins = lowest.constraints(REPO / "pyproject.toml")
    assert len(pins) == len(PROJECT["dependencies"])
    for pin, declared in zip(pins, PROJECT["dependencies"], strict=True):
        requirement, floor = Requirement(pin), Requirement(declared)
        assert requirement.name == floor.name and requirement.marker == floor.marker
        (spec,) = requirement.specifier
        assert spec.operator == "==" and floor.specifier.contains(spec.version), declared
    assert lowest.floor_constraint("tomli>=2.0; python_version < '3.11'") == (
        "tomli==2.0; python_version < '3.11'"
    )
    with pytest.raises(ValueError, match="no '>=' floor"):
        lowest.floor_constraint("rich")
    makefile = (REPO / "Makefile").read_text(encoding="utf-8")
    recipe = makefile.split("\ntest-lowest:\n", 1)[1].split("\n\n", 1)[0]
    assert ".ci/lowest_constraints.py" in recipe and "-c $(LOWEST_VENV)/constraints.txt" in recipe
    assert "-m pytest" in recipe
    ci = (REPO / ".ci" / "run").read_text(encoding="utf-8").splitlines()
    assert ci.index("make test-lowest") > ci.index("make test")


@pytest.mark.parametrize(
    ("name", "reason"),
    [("typer", "plain_params patches typer._coercion"), ("xacro", "xacro_worker patches")],
)
def test_private_api_dependencies_are_capped(name: str, reason: str) -> None:
    (declared,) = [Requirement(r) for r in PROJECT["dependencies"] if r.startswith(name)]
    assert any(spec.operator == "<" for spec in declared.specifier), reason


def test_this_environment_satisfies_the_declared_ranges() -> None:
    for declared in map(Requirement, PROJECT["dependencies"]):
        if declared.marker is not None and not declared.marker.evaluate():
            continue
        installed = importlib.metadata.version(declared.name)
        assert declared.specifier.contains(installed, prereleases=True), (declared, installed)


def test_shell_completion_installs_and_completes(tmp_path: Path) -> None:
    # Typer finds the shell from the parent process: "; exit $?" keeps bash from exec'ing jacob, so
    # bash is jacob's parent as in a terminal, whatever process runs the tests.
    env = {"PATH": f"{JACOB.parent}{os.pathsep}/usr/bin:/bin", "HOME": str(tmp_path)}
    env["SHELL"] = "/bin/bash"
    installed = subprocess.run(
        ["bash", "--norc", "-c", "jacob --install-completion; exit $?"],
        env=env,
        capture_output=True,
        text=True,
        timeout=_timeout(120),
    )
    assert installed.returncode == 0, installed.stderr
    script = tmp_path / ".bash_completions" / "jacob.sh"
    assert script.is_file() and str(script) in (tmp_path / ".bashrc").read_text()

    def complete(*words: str) -> list[str]:
        probe = (
            f"source {script}; COMP_WORDS=({' '.join(words)}); COMP_CWORD={len(words) - 1}; "
            '_jacob_completion jacob; printf "%s\\n" "${COMPREPLY[@]}"'
        )
        done = subprocess.run(
            ["bash", "--norc", "-c", probe],
            env=env,
            capture_output=True,
            text=True,
            timeout=_timeout(120),
        )
        assert done.returncode == 0, done.stderr
        return done.stdout.split()

    assert complete("jacob", "fd-") == ["fd-check"]
    assert set(complete("jacob", "check", "--out")) == {"--output", "--output-format"}
    shown = subprocess.run(
        ["bash", "--norc", "-c", "jacob --show-completion; exit $?"],
        env=env,
        capture_output=True,
        text=True,
        timeout=_timeout(120),
    )
    assert shown.returncode == 0 and "_JACOB_COMPLETE=complete_bash" in shown.stdout
