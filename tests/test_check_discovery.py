"""File discovery for ``jacob check``: walks, globs and ``exclude`` patterns."""

from __future__ import annotations

from pathlib import Path

import pytest

from jacobcli.checks.discovery import discover, fixed_prefix

TREE = (
    "robots/arm.urdf",
    "robots/legacy/old.urdf",
    "robots/legacy/deep/older.urdf",
    "robots/hand_old.urdf",
    "robots/sub/leg.urdf",
    "vendor/legacy/kept.urdf",
)


@pytest.fixture
def tree(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    for name in TREE:
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text('<robot name="r"><link name="a"/></robot>\n')
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_directory_walk_without_exclude_finds_every_robot(tree: Path) -> None:
    assert discover(["robots"]).files == (
        "robots/arm.urdf",
        "robots/hand_old.urdf",
        "robots/legacy/old.urdf",
        "robots/legacy/deep/older.urdf",
        "robots/sub/leg.urdf",
    )


@pytest.mark.parametrize(
    ("exclude", "files"),
    [
        (["legacy"], ("robots/arm.urdf", "robots/hand_old.urdf", "robots/sub/leg.urdf")),
        (
            ["*_old.urdf"],
            (
                "robots/arm.urdf",
                "robots/legacy/old.urdf",
                "robots/legacy/deep/older.urdf",
                "robots/sub/leg.urdf",
            ),
        ),
        (["robots/legacy/*", "sub"], ("robots/arm.urdf", "robots/hand_old.urdf")),
    ],
    ids=["directory-name", "file-name", "path-and-name"],
)
def test_exclude_prunes_directory_walks(
    tree: Path, exclude: list[str], files: tuple[str, ...]
) -> None:
    assert discover(["robots"], exclude).files == files


def test_exclude_filters_glob_matches_by_name_and_by_path(tree: Path) -> None:
    pattern = "**/*.urdf"
    assert len(discover([pattern]).files) == len(TREE)
    assert discover([pattern], ["legacy"]).files == (
        "robots/arm.urdf",
        "robots/hand_old.urdf",
        "robots/sub/leg.urdf",
    )
    kept = discover([pattern], ["robots/legacy"]).files  # a path: only that directory
    assert "vendor/legacy/kept.urdf" in kept and "robots/legacy/old.urdf" not in kept
    assert (
        str(tree / "robots/legacy/deep/older.urdf")
        not in discover([str(tree / "robots/**/*.urdf")], [str(tree / "robots/legacy")]).files
    )


def test_exclude_never_drops_a_file_named_explicitly(tree: Path) -> None:
    found = discover(["robots/legacy/old.urdf", "robots"], ["legacy", "*.urdf"])
    assert found.files == ("robots/legacy/old.urdf",)
    assert found.notes == ("robots: no URDF or xacro files in this directory",)


def test_excluding_every_glob_match_leaves_a_note(tree: Path) -> None:
    found = discover(["robots/legacy/*.urdf"], ["old*"])
    assert found.files == ()
    assert found.notes == ("robots/legacy/*.urdf: the pattern matched no URDF or xacro files",)


def test_fixed_prefix_of_a_glob() -> None:
    assert fixed_prefix("robots/legacy/*.urdf") == "robots/legacy"
    assert fixed_prefix("robots/**/x/*.urdf") == "robots"
    assert fixed_prefix("*.urdf") == "."
    assert fixed_prefix("/abs/dir/*.urdf") == "/abs/dir"


def test_a_recursive_glob_does_not_follow_a_symlink_loop(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """``sub/up -> ..`` made glob.glob walk sub/up/sub/up/... until memory ran out."""
    (tmp_path / "sub").mkdir()
    robot = '<robot name="r"><link name="a"/></robot>'
    (tmp_path / "sub" / "r.urdf").write_text(robot)
    (tmp_path / "sub" / "up").symlink_to("..")
    (tmp_path / ".hidden").mkdir()
    (tmp_path / ".hidden" / "h.urdf").write_text(robot)
    monkeypatch.chdir(tmp_path)
    assert discover(["**/*.urdf"]).files == ("sub/r.urdf",)
    assert discover([f"{tmp_path}/**/*.urdf"]).files == (f"{tmp_path}/sub/r.urdf",)
    assert discover([".hidden/*.urdf"]).files == (".hidden/h.urdf",)
