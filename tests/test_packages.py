"""Tests for jacobcli.loading.packages: package:// and $(find) resolution."""

from __future__ import annotations

import os
import sysconfig
from pathlib import Path

import pytest

from jacobcli.errors import InputError, PackageNotFoundError, RefusedInputError, UsageError
from jacobcli.loading import packages
from jacobcli.loading.packages import PackageResolver, crawl_packages, read_package_name

DATA = Path(__file__).parent / "data" / "xacro"
ARM_PKG = DATA / "ws" / "src" / "arm_pkg"
ARM_XACRO = ARM_PKG / "urdf" / "arm.urdf.xacro"
ERD = Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix" / "share" / "example-robot-data"
NO_ENV: dict[str, str] = {}


def make_package(directory: Path, name: str) -> Path:
    directory.mkdir(parents=True, exist_ok=True)
    (directory / "package.xml").write_text(
        f'<?xml version="1.0"?>\n<package format="3"><name>{name}</name></package>\n'
    )
    return directory


def resolver(**kwargs: object) -> PackageResolver:
    options: dict[str, object] = {"packages": [], "package_paths": [], "start_file": None}
    options.update(kwargs)
    options.setdefault("environ", NO_ENV)
    return PackageResolver.from_options(**options)  # type: ignore[arg-type]


def test_explicit_mapping_parses_and_resolves(tmp_path: Path) -> None:
    target = tmp_path / "anything"
    target.mkdir()
    found = resolver(packages=[f"my_pkg={target}"]).find("my_pkg")
    assert found == target.absolute()


@pytest.mark.parametrize("text", ["no_equals_sign", "=dir", "name=", "../x=/tmp"])
def test_bad_mapping_syntax_is_a_usage_error(text: str) -> None:
    with pytest.raises(UsageError, match="--package"):
        resolver(packages=[text])


def test_mapping_to_missing_directory_is_a_usage_error(tmp_path: Path) -> None:
    with pytest.raises(UsageError, match="not an existing directory"):
        resolver(packages=[f"pkg={tmp_path / 'missing'}"])
    with pytest.raises(UsageError, match="--package-path"):
        resolver(package_paths=[str(tmp_path / "missing")])


def test_crawl_finds_packages_and_stops_at_package_dirs(tmp_path: Path) -> None:
    make_package(tmp_path / "group" / "outer", "outer")
    make_package(tmp_path / "group" / "outer" / "nested", "nested")
    make_package(tmp_path / ".hidden" / "hidden_pkg", "hidden_pkg")
    make_package(tmp_path / "node_modules" / "npm_pkg", "npm_pkg")
    make_package(tmp_path / "a" / "b" / "c" / "d" / "e" / "f" / "g" / "h" / "i", "too_deep")
    found = crawl_packages(tmp_path)
    assert found == {"outer": tmp_path / "group" / "outer"}


def test_crawl_does_not_follow_symlinks_out_of_the_root(tmp_path: Path) -> None:
    root = tmp_path / "root"
    root.mkdir()
    make_package(tmp_path / "elsewhere" / "outside_pkg", "outside_pkg")
    make_package(root / "real" / "inside_pkg", "inside_pkg")
    (root / "escape").symlink_to(tmp_path / "elsewhere")
    (root / "alias").symlink_to(root / "real")
    found = crawl_packages(root)
    assert "outside_pkg" not in found
    assert found["inside_pkg"] in {root / "real" / "inside_pkg", root / "alias" / "inside_pkg"}


def test_package_name_comes_from_manifest_not_directory(tmp_path: Path) -> None:
    make_package(tmp_path / "dir_name", "real_name")
    search = resolver(package_paths=[str(tmp_path)])
    assert search.find("real_name") == tmp_path / "dir_name"
    with pytest.raises(PackageNotFoundError):
        search.find("dir_name")


def test_crawl_is_cached_per_resolver(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    make_package(tmp_path / "dir_one", "one")  # names differ from directories: lookups crawl
    make_package(tmp_path / "dir_two", "two")
    calls: list[Path] = []
    original = packages.crawl_all_packages

    def counting(root: Path) -> dict[str, list[Path]]:
        calls.append(root)
        return original(root)

    monkeypatch.setattr(packages, "crawl_all_packages", counting)
    search = resolver(package_paths=[str(tmp_path)])
    assert search.find("two") == tmp_path / "dir_two"
    assert search.find("one") == tmp_path / "dir_one"
    with pytest.raises(PackageNotFoundError):
        search.find("three")
    assert calls == [tmp_path]


def test_manifest_entities_are_not_expanded(tmp_path: Path) -> None:
    manifest = tmp_path / "package.xml"
    manifest.write_text(
        '<?xml version="1.0"?>\n<!DOCTYPE package [<!ENTITY x SYSTEM "file:///etc/passwd">]>\n'
        "<package><name>&x;</name></package>\n"
    )
    assert read_package_name(manifest) is None


def test_precedence_explicit_then_enclosing_then_search_then_env(tmp_path: Path) -> None:
    start = make_package(tmp_path / "walk" / "dup", "dup") / "urdf" / "robot.urdf"
    start.parent.mkdir()
    start.write_text("<robot/>")
    env_dir = make_package(tmp_path / "env" / "dup", "dup")
    search_dir = make_package(tmp_path / "search" / "dup", "dup")
    explicit_dir = tmp_path / "explicit"
    explicit_dir.mkdir()
    environ = {"ROS_PACKAGE_PATH": str(tmp_path / "env")}
    enclosing = tmp_path / "walk" / "dup"
    assert resolver(start_file=start, environ=environ).find("dup") == enclosing
    assert resolver(environ=environ).find("dup") == env_dir
    with_search = resolver(package_paths=[str(tmp_path / "search")], environ=environ)
    assert with_search.find("dup") == search_dir
    assert with_search.shadowed() == [
        packages.PackageShadow(
            "dup", (str(search_dir), "--package-path"), ((str(env_dir), "environment"),)
        )
    ]
    everything = resolver(
        packages=[f"dup={explicit_dir}"],
        package_paths=[str(tmp_path / "search")],
        start_file=start,
        environ=environ,
    )
    assert everything.find("dup") == explicit_dir
    assert everything.shadowed() == []


def test_the_checkout_wins_over_an_installed_copy_and_both_are_named(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    checkout = make_package(tmp_path / "repo" / "robot_description", "robot_description")
    installed = make_package(tmp_path / "opt" / "share" / "robot_description", "robot_description")
    start = checkout / "urdf" / "r.urdf.xacro"
    environ = {"AMENT_PREFIX_PATH": str(tmp_path / "opt")}
    found = resolver(start_file=start, environ=environ)
    assert found.find("robot_description") == checkout
    (shadow,) = found.shadowed()
    assert shadow.used == (str(checkout), "the input's package")
    assert shadow.others == ((str(installed), "environment"),)
    monkeypatch.chdir(tmp_path)
    assert shadow.message() == (
        "package 'robot_description' found in 2 places: repo/robot_description (the input's "
        "package), opt/share/robot_description (environment); using repo/robot_description"
    )


def test_sibling_packages_of_the_repository_win_over_the_environment(tmp_path: Path) -> None:
    repo = tmp_path / "repo"
    start = make_package(repo / "arm_description", "arm_description") / "urdf" / "a.xacro"
    gripper = make_package(repo / "gripper_description", "gripper_description")
    installed = make_package(tmp_path / "ros" / "gripper_description", "gripper_description")
    environ = {"ROS_PACKAGE_PATH": str(tmp_path / "ros")}
    in_repo = resolver(start_file=start, environ=environ)
    assert in_repo.workspace_roots == [repo]  # the directory holding the input's package
    assert in_repo.find("gripper_description") == gripper
    assert in_repo.shadowed()[0].others == ((str(installed), "environment"),)
    (repo / "arm_description" / ".git").mkdir()  # a repository of its own: siblings are not
    alone = resolver(start_file=start, environ=environ)
    assert alone.workspace_roots == [repo / "arm_description"]
    assert alone.find("gripper_description") == installed
    assert resolver(start_file=tmp_path / "loose.urdf").workspace_roots == []


def test_sibling_packages_of_a_swept_directory(tmp_path: Path) -> None:
    sweep = tmp_path / "sweep"
    start = make_package(sweep / "arms" / "a_description", "a_description") / "urdf" / "a.xacro"
    gripper = make_package(sweep / "grippers" / "g_description", "g_description")
    with pytest.raises(PackageNotFoundError):
        resolver(start_file=start).find("g_description")
    swept = resolver(start_file=start, workspace=[str(sweep)])
    assert swept.find("g_description") == gripper
    rebuilt = PackageResolver.from_dict(swept.to_dict())
    assert rebuilt._crawls[sweep] == {  # handed over: the xacro sandbox may not list sweep/
        "a_description": [sweep / "arms" / "a_description"],
        "g_description": [gripper],
    }


def test_two_packages_of_one_name_in_one_root_are_named(tmp_path: Path) -> None:
    first = make_package(tmp_path / "a" / "pkg", "pkg")
    second = make_package(tmp_path / "b" / "pkg", "pkg")
    search = resolver(package_paths=[str(tmp_path)])
    assert search.find("pkg") == first
    assert search.shadowed()[0].others == ((str(second), "--package-path"),)


def test_a_symlinked_copy_of_the_same_package_is_not_a_duplicate(tmp_path: Path) -> None:
    real = make_package(tmp_path / "src" / "pkg", "pkg")
    (tmp_path / "share").mkdir()
    (tmp_path / "share" / "pkg").symlink_to(real)
    search = resolver(
        package_paths=[str(tmp_path / "src")], environ={"ROS_PACKAGE_PATH": str(tmp_path / "share")}
    )
    assert search.find("pkg") == real
    assert search.shadowed() == []


def test_environment_roots_ros_package_path_and_ament(tmp_path: Path) -> None:
    ros_pkg = make_package(tmp_path / "catkin" / "src" / "ros_pkg", "ros_pkg")
    ament_pkg = make_package(tmp_path / "prefix" / "share" / "ament_pkg", "ament_pkg")
    environ = {
        "ROS_PACKAGE_PATH": os.pathsep.join([str(tmp_path / "catkin"), str(tmp_path / "nope")]),
        "AMENT_PREFIX_PATH": str(tmp_path / "prefix"),
    }
    env = resolver(environ=environ)
    assert env.env_roots == [tmp_path / "catkin", tmp_path / "prefix" / "share"]
    assert env.find("ros_pkg") == ros_pkg
    assert env.find("ament_pkg") == ament_pkg


def test_walk_up_from_the_input_file_finds_its_package() -> None:
    walk = resolver(start_file=ARM_XACRO)
    assert walk.find("arm_pkg") == ARM_PKG.absolute()


def test_not_found_lists_every_place_searched(tmp_path: Path) -> None:
    (tmp_path / "search").mkdir()
    (tmp_path / "ros").mkdir()
    lost = resolver(
        package_paths=[str(tmp_path / "search")],
        start_file=ARM_XACRO,
        environ={"ROS_PACKAGE_PATH": str(tmp_path / "ros")},
    )
    with pytest.raises(PackageNotFoundError) as caught:
        lost.find("ghost_pkg")
    assert caught.value.package == "ghost_pkg"
    searched = caught.value.searched
    assert searched[0] == f"ancestors of {ARM_XACRO.absolute()}"
    assert searched[-2:] == [
        f"{tmp_path / 'search'} (--package-path)",
        f"{tmp_path / 'ros'} (environment)",
    ]
    assert "--package ghost_pkg=DIR" in caught.value.one_line()


def test_invalid_package_names_are_rejected() -> None:
    with pytest.raises(InputError, match="invalid package name"):
        resolver(start_file=ARM_XACRO).find("..")


@pytest.mark.skipif(not ERD.is_dir(), reason="example-robot-data not installed")
def test_example_robot_data_layout_is_found_by_walking_up() -> None:
    urdf = ERD / "robots" / "b1_description" / "urdf" / "b1.urdf"
    walk = resolver(start_file=urdf)
    assert walk.find("example-robot-data") == ERD
    assert walk.find("b1_description") == ERD / "robots" / "b1_description"
    mesh = walk.resolve_uri("package://example-robot-data/robots/ur_description", None)
    assert mesh.is_dir()
    assert ERD.resolve() in walk.allowed_roots()


def test_resolve_uri_forms(tmp_path: Path) -> None:
    make_package(tmp_path / "pkg", "pkg")
    start = tmp_path / "robots" / "r.urdf"
    search = resolver(package_paths=[str(tmp_path)], start_file=start)
    assert search.resolve_uri("package://pkg/meshes/a.stl", None) == tmp_path / "pkg/meshes/a.stl"
    assert search.resolve_uri("file:///abs/m%20x.stl", None) == Path("/abs/m x.stl")
    assert search.resolve_uri("file://localhost/abs/m.stl", None) == Path("/abs/m.stl")
    assert search.resolve_uri("/abs/m.stl", None) == Path("/abs/m.stl")
    assert search.resolve_uri("../m.stl", None) == tmp_path / "m.stl"
    assert search.resolve_uri("m.stl", tmp_path / "base") == tmp_path / "base" / "m.stl"
    with pytest.raises(RefusedInputError, match="outside its package"):
        search.resolve_uri("package://pkg/../../etc/passwd", None)
    with pytest.raises(InputError, match="unsupported URI scheme"):
        search.resolve_uri("http://example.com/m.stl", None)


def test_allowed_roots(tmp_path: Path) -> None:
    package_dir = make_package(tmp_path / "pkg", "pkg")
    start = package_dir / "urdf" / "r.urdf.xacro"
    explicit = tmp_path / "explicit"
    explicit.mkdir()
    (tmp_path / "link").symlink_to(explicit)
    roots = resolver(
        packages=[f"other={tmp_path / 'link'}"], package_paths=[str(tmp_path)], start_file=start
    ).allowed_roots()
    real = tmp_path.resolve()
    assert roots == [real / "pkg" / "urdf", real / "pkg", real / "explicit", real]


def test_allowed_roots_cover_a_symlinked_input_file(tmp_path: Path) -> None:
    real_pkg = make_package(tmp_path / "src" / "pkg", "pkg")
    (real_pkg / "urdf").mkdir()
    (real_pkg / "urdf" / "r.urdf.xacro").write_text("<robot/>")
    (tmp_path / "devel").mkdir()
    link = tmp_path / "devel" / "r.urdf.xacro"
    link.symlink_to(real_pkg / "urdf" / "r.urdf.xacro")
    roots = resolver(start_file=link).allowed_roots()
    real = tmp_path.resolve()
    assert roots == [real / "devel", real / "src" / "pkg" / "urdf", real / "src" / "pkg"]


def test_to_dict_round_trip(tmp_path: Path) -> None:
    original = resolver(
        packages=[f"p={tmp_path}"], package_paths=[str(tmp_path)], start_file=ARM_XACRO
    )
    assert PackageResolver.from_dict(original.to_dict()) == original


def test_crawl_skips_directories_it_may_not_search(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A search root such as / holds directories whose entries cannot be stat'ed (/proc/1/...)."""
    (tmp_path / "locked").mkdir()
    (tmp_path / "pkg").mkdir()
    (tmp_path / "pkg" / "package.xml").write_text("<package><name>pkg</name></package>")
    is_file = Path.is_file

    def refusing(path: Path) -> bool:
        if path.parent.name == "locked":
            raise PermissionError(13, "Permission denied", str(path))
        return is_file(path)

    monkeypatch.setattr(Path, "is_file", refusing)
    assert crawl_packages(tmp_path) == {"pkg": tmp_path / "pkg"}
