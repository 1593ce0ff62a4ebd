"""``check --untrusted`` confines what it reads to the input's tree (issue 18).

The three ways out, each refused without opening what lies outside: a directory walk (or glob,
or a named path) meeting a symbolic link to a file outside (J006 for that file), ``[[robots]]``
in a configuration naming files outside the tree (exit 2) and a ``jacob.toml`` above the tree
(exit 2; a ``pyproject.toml`` there is not opened, with a warning). An audit hook records every
file opened and directory listed, so "not read" is observed, not assumed; each case is also run
without ``--untrusted`` to show the same files are read then (the test can fail).
"""

from __future__ import annotations

import json
import os
import shutil
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
from conftest import SAMPLES, JacobRun, run_jacob

ARM = SAMPLES / "planar_2r.urdf"
_LOG: int | None = None
"""The descriptor the audit hook appends to (inherited by the forked per-file children)."""


def _audit(event: str, args: tuple) -> None:
    if _LOG is None or event not in ("open", "os.listdir", "os.scandir"):
        return
    target = args[0] if args else None
    if isinstance(target, (str, bytes, os.PathLike)):
        path = os.path.realpath(os.fsdecode(target))  # through links
        os.write(_LOG, os.fsencode(path) + b"\n")


sys.addaudithook(_audit)


class Seen:
    """The paths opened or listed, by jacob and its children, while the fixture is active."""

    def __init__(self, log: Path) -> None:
        self.log = log

    def paths(self) -> list[str]:
        lines = self.log.read_bytes().decode("utf-8", "surrogateescape").splitlines()
        return [line for line in lines if line != str(self.log)]

    def __contains__(self, path: object) -> bool:
        return path in self.paths()

    def clear(self) -> None:
        """Forget what the test itself opened while setting up."""
        assert _LOG is not None
        os.ftruncate(_LOG, 0)


@pytest.fixture
def tree(tmp_path: Path, clean_env: pytest.MonkeyPatch) -> Path:
    """``tmp/outside/secret.urdf`` and ``tmp/repo/robots/ok.urdf`` (the working directory
    is ``tmp/repo``), with ``robots/link.urdf`` a symbolic link to the secret."""
    outside, robots = tmp_path / "outside", tmp_path / "repo" / "robots"
    outside.mkdir()
    robots.mkdir(parents=True)
    shutil.copy(ARM, outside / "secret.urdf")
    shutil.copy(ARM, robots / "ok.urdf")
    (robots / "link.urdf").symlink_to(Path("..", "..", "outside", "secret.urdf"))
    clean_env.chdir(tmp_path / "repo")
    return tmp_path


@pytest.fixture
def seen(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Seen]:
    """What is opened or listed while the test runs (the log lies outside the tree)."""
    global _LOG
    log = tmp_path_factory.mktemp("audit") / "opens.log"
    _LOG = os.open(log, os.O_WRONLY | os.O_APPEND | os.O_CREAT)
    try:
        yield Seen(log)
    finally:
        os.close(_LOG)
        _LOG = None


def outside_reads(seen: Seen, tmp_path: Path) -> list[str]:
    """What was opened or listed outside ``tmp/repo`` below ``tmp`` (the secret's side)."""
    repo = str(tmp_path / "repo")
    return [
        p
        for p in seen.paths()
        if p.startswith(str(tmp_path)) and not p.startswith(repo + os.sep) and p != repo
    ]


def check(*args: str) -> JacobRun:
    return run_jacob(["check", *args, "-F", "json"])


def findings(run: JacobRun) -> dict[str, list[str]]:
    """Rule ids per file of a JSON check report."""
    document = json.loads(run.stdout)
    return {
        entry["path"]: [f["id"] for f in entry["findings"]] for entry in document["result"]["files"]
    }


# --- a link met by a walk, a glob or a name --------------------------------------------------


@pytest.mark.parametrize("given", ["robots", "robots/*.urdf", ".", "robots/link.urdf"])
def test_a_link_to_a_file_outside_the_tree_is_refused_unread(
    given: str, tree: Path, seen: Seen
) -> None:
    assert str(tree / "repo" / "robots") not in seen  # the log starts empty
    run = check("--untrusted", "--no-config", given)
    assert run.code == 1, run.stderr
    found = findings(run)
    link = next(path for path in found if path.endswith("link.urdf"))
    assert found[link][0] == "J006"
    document = json.loads(run.stdout)
    entry = next(e for e in document["result"]["files"] if e["path"] == link)
    assert "outside the input's tree" in entry["findings"][0]["message"]
    assert str(tree / "outside" / "secret.urdf") in entry["findings"][0]["message"]
    if given != "robots/link.urdf":
        assert found["robots/ok.urdf"] == []  # the rest of the tree is checked as usual
    assert outside_reads(seen, tree) == []


def test_without_untrusted_the_link_is_followed(tree: Path, seen: Seen) -> None:
    run = check("--no-config", "robots")
    assert run.code == 0, run.stdout
    assert str(tree / "outside" / "secret.urdf") in outside_reads(seen, tree)


def test_the_environment_variable_confines_too(
    tree: Path, seen: Seen, clean_env: pytest.MonkeyPatch
) -> None:
    clean_env.setenv("JACOB_UNTRUSTED", "1")
    run = check("--no-config", "robots")
    assert run.code == 1 and findings(run)["robots/link.urdf"][0] == "J006"
    assert outside_reads(seen, tree) == []


def test_a_link_that_stays_inside_the_tree_is_checked(tree: Path) -> None:
    (tree / "repo" / "robots" / "link.urdf").unlink()
    (tree / "repo" / "robots" / "link.urdf").symlink_to("ok.urdf")
    run = check("--untrusted", "--no-config", "robots")
    assert run.code == 0, run.stdout
    assert findings(run) == {"robots/link.urdf": [], "robots/ok.urdf": []}


def test_other_commands_refuse_a_link_leaving_its_directory(tree: Path, seen: Seen) -> None:
    run = run_jacob(["inspect", "--untrusted", "robots/link.urdf"])
    assert run.code == 2
    assert "outside the input's tree" in run.stderr and "link.urdf" in run.stderr
    assert outside_reads(seen, tree) == []


# --- [[robots]] outside the tree -------------------------------------------------------------


@pytest.mark.parametrize(
    "path", ["../outside/secret.urdf", "../outside/*.urdf", "{tmp}/outside/secret.urdf"]
)
def test_configured_robots_outside_the_tree_are_refused(path: str, tree: Path, seen: Seen) -> None:
    config = tree / "repo" / "jacob.toml"
    config.write_text(f'[[robots]]\npath = "{path.format(tmp=tree)}"\n', encoding="utf-8")
    run = check("--untrusted")
    assert run.code == 2, run.stdout
    assert run.stderr.count("\n") == 1 and "Traceback" not in run.stderr
    assert str(config) in run.stderr and "robots[0].path" in run.stderr
    assert "--untrusted refuses it" in run.stderr
    assert outside_reads(seen, tree) == []  # not even the glob's directory was listed


def test_configured_robots_outside_are_read_without_untrusted(tree: Path, seen: Seen) -> None:
    (tree / "repo" / "jacob.toml").write_text(
        '[[robots]]\npath = "../outside/*.urdf"\n', encoding="utf-8"
    )
    run = check()
    assert run.code == 0, run.stderr
    assert str(tree / "outside" / "secret.urdf") in outside_reads(seen, tree)


def test_configured_robots_inside_the_tree_are_checked(tree: Path) -> None:
    (tree / "repo" / "robots" / "link.urdf").unlink()
    (tree / "repo" / "jacob.toml").write_text(
        '[[robots]]\npath = "robots/*.urdf"\n', encoding="utf-8"
    )
    run = check("--untrusted")
    assert run.code == 0, run.stderr
    assert findings(run) == {"robots/ok.urdf": []}


# --- configuration above the tree ------------------------------------------------------------


def _above(tree: Path, name: str, text: str) -> Path:
    path = tree / name
    path.write_text(text, encoding="utf-8")
    return path


SELECT_FEW = 'select = ["J001", "J006"]\n'
"""A configuration whose effect shows: only J001 and J006 are run."""


def test_a_jacob_toml_above_the_tree_is_refused_unread(tree: Path, seen: Seen) -> None:
    config = _above(tree, "jacob.toml", SELECT_FEW)
    seen.clear()
    run = check("--untrusted", "robots/ok.urdf")
    assert run.code == 2, run.stdout
    assert run.stderr.count("\n") == 1 and str(config) in run.stderr
    assert "--config-file" in run.stderr  # says how to use it on purpose
    assert outside_reads(seen, tree) == []


def test_a_jacob_toml_above_the_tree_is_read_without_untrusted(tree: Path, seen: Seen) -> None:
    config = _above(tree, "jacob.toml", SELECT_FEW)
    seen.clear()
    run = check("robots/ok.urdf")
    assert run.code == 0, run.stderr
    assert str(config) in seen
    rules = json.loads(run.stdout)["result"]["files"][0]["rules"]
    assert {r["id"] for r in rules} == {"J001", "J006"}


@pytest.mark.parametrize("how", [["--no-config"], ["--config-file", "../jacob.toml"]])
def test_a_jacob_toml_above_is_passed_over_on_purpose(how: list[str], tree: Path) -> None:
    _above(tree, "jacob.toml", SELECT_FEW)
    run = check("--untrusted", *how, "robots/ok.urdf")
    assert run.code == 0, run.stderr


def test_a_pyproject_above_the_tree_is_not_opened(tree: Path, seen: Seen) -> None:
    pyproject = _above(tree, "pyproject.toml", "[tool.jacob]\n" + SELECT_FEW)
    seen.clear()
    run = check("--untrusted", "robots/ok.urdf")
    assert run.code == 0, run.stderr
    assert str(pyproject) in run.stderr and "not read" in run.stderr
    assert str(pyproject) not in seen
    rules = json.loads(run.stdout)["result"]["files"][0]["rules"]
    assert len(rules) > 1  # its select did not apply


def test_a_configuration_inside_the_tree_is_used(tree: Path) -> None:
    (tree / "repo" / "robots" / "jacob.toml").write_text(SELECT_FEW, encoding="utf-8")
    run = check("--untrusted", "robots/ok.urdf")
    assert run.code == 0, run.stderr
    rules = json.loads(run.stdout)["result"]["files"][0]["rules"]
    assert {r["id"] for r in rules} == {"J001", "J006"}


def test_the_working_directory_above_a_named_file_is_outside_its_tree(tree: Path) -> None:
    """``robots/ok.urdf``'s tree is ``robots``: the working directory's ``jacob.toml`` lies
    above it and is refused; ``--config-file`` (or giving the directory) uses it."""
    config = tree / "repo" / "jacob.toml"
    config.write_text(SELECT_FEW, encoding="utf-8")
    refused = check("--untrusted", "robots/ok.urdf")
    assert refused.code == 2 and str(config) in refused.stderr
    for how, code in ((["--config-file", "jacob.toml", "robots/ok.urdf"], 0), (["."], 1)):
        run = check("--untrusted", *how)
        assert run.code == code, run.stderr  # "." also meets the link: J006
        rules = json.loads(run.stdout)["result"]["files"][0]["rules"]
        assert {r["id"] for r in rules} == {"J001", "J006"}


@pytest.mark.parametrize("given", ["robots", "robots/**/*.urdf", "."])
def test_a_link_to_a_directory_outside_is_not_entered(given: str, tree: Path, seen: Seen) -> None:
    (tree / "repo" / "robots" / "link.urdf").unlink()
    (tree / "repo" / "robots" / "elsewhere").symlink_to(Path("..", "..", "outside"))
    seen.clear()
    run = check("--untrusted", "--no-config", given)
    assert run.code == 0, run.stdout
    assert list(findings(run)) == ["robots/ok.urdf"]
    assert outside_reads(seen, tree) == []
