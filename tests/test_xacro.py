"""Tests for sandboxed xacro expansion (jacobcli.loading.xacro_expand and xacro_worker)."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
import time
from pathlib import Path

import pytest
from conftest import hang_guard
from lxml import etree

from jacobcli.errors import (
    NotARobotError,
    PackageNotFoundError,
    RefusedInputError,
    ResourceLimitError,
    UsageError,
    XacroError,
)
from jacobcli.loading.packages import PackageResolver
from jacobcli.loading.xacro_expand import (
    DEFAULT_XACRO_LIMITS,
    XacroLimits,
    expand_xacro,
    is_xacro_path,
    refuse_untrusted_xacro,
    xacro_limits_from_environment,
)

DATA = Path(__file__).parent / "data" / "xacro"
WS_SRC = DATA / "ws" / "src"
ARM_PKG = WS_SRC / "arm_pkg"
ARM_XACRO = ARM_PKG / "urdf" / "arm.urdf.xacro"
STANDALONE = DATA / "standalone" / "find_arm.urdf.xacro"
HOSTILE = DATA / "hostile" / "sub"
ERD = Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix" / "share" / "example-robot-data"
SECRET = "jacob-canary-7f3a91"
FAST = XacroLimits(cpu_seconds=1, memory_bytes=256 * 1024 * 1024, wall_seconds=10)
HANG_GUARD_SECONDS = hang_guard()
"""Limits must end an expansion without hanging; how fast is for bench/, not a unit test."""


def resolver_for(path: Path, packages: list[str] | None = None, **environ: str) -> PackageResolver:
    return PackageResolver.from_options(packages or [], [], path, environ=environ)


def expand(path: Path, args: dict[str, str] | None = None, **kwargs: object) -> str:
    limits = kwargs.pop("limits", FAST)
    resolver = kwargs.pop("resolver", None) or resolver_for(path)
    return expand_xacro(path, args or {}, resolver, limits).xml  # type: ignore[arg-type]


def links_of(xml: str) -> list[str]:
    return etree.fromstring(xml.encode()).xpath("/robot/link/@name")


def test_fixture_package_expands_with_args() -> None:
    xml = expand(ARM_XACRO, {"prefix": "r_", "upper_length": "0.7"})
    root = etree.fromstring(xml.encode())
    assert root.get("name") == "arm"
    assert links_of(xml) == ["r_base", "r_upper", "r_lower"]
    assert root.xpath("/robot/joint[@name='r_elbow']/origin/@xyz") == ["0 0 0.7"]
    assert root.xpath("/robot/joint[@name='r_shoulder']/limit/@upper") == ["1.5"]
    meshes = root.xpath("//mesh/@filename")
    assert meshes == ["package://arm_pkg/meshes/link.stl"] * 2
    assert resolver_for(ARM_XACRO).resolve_uri(meshes[0], None).is_file()


def test_defaults_apply_without_args() -> None:
    root = etree.fromstring(expand(ARM_XACRO).encode())
    assert root.get("name") == "arm"
    assert root.xpath("/robot/joint[@name='elbow']/origin/@xyz") == ["0 0 0.5"]


def test_find_via_explicit_mapping() -> None:
    resolver = resolver_for(STANDALONE, [f"arm_pkg={ARM_PKG}"])
    assert links_of(expand(STANDALONE, resolver=resolver)) == ["base", "tool"]


def test_find_via_ros_package_path() -> None:
    resolver = resolver_for(STANDALONE, ROS_PACKAGE_PATH=str(WS_SRC))
    assert links_of(expand(STANDALONE, resolver=resolver)) == ["base", "tool"]


def test_find_via_ament_prefix_path(tmp_path: Path) -> None:
    shutil.copytree(ARM_PKG, tmp_path / "prefix" / "share" / "arm_pkg")
    resolver = resolver_for(STANDALONE, AMENT_PREFIX_PATH=str(tmp_path / "prefix"))
    assert links_of(expand(STANDALONE, resolver=resolver)) == ["base", "tool"]


def test_unresolvable_package_lists_where_it_looked(tmp_path: Path) -> None:
    resolver = resolver_for(STANDALONE, ROS_PACKAGE_PATH=str(tmp_path))
    with pytest.raises(PackageNotFoundError) as caught:
        expand(STANDALONE, resolver=resolver)
    assert caught.value.package == "arm_pkg"
    searched = caught.value.searched
    assert searched[0] == f"ancestors of {STANDALONE.absolute()}"
    assert searched[-1] == f"{tmp_path} (environment)"


@pytest.mark.parametrize(
    ("name", "refused"),
    [
        ("include_passwd.xacro", "/etc/passwd"),
        ("include_parent.xacro", str(DATA.absolute() / "hostile" / "outside.xacro")),
        ("include_glob.xacro", str(DATA.absolute() / "hostile" / "outs*.xacro")),
        ("load_outside_yaml.xacro", str(DATA.absolute() / "hostile" / "outside.yaml")),
    ],
)
def test_reads_outside_the_allowed_roots_are_refused(name: str, refused: str) -> None:
    with pytest.raises(RefusedInputError) as caught:
        expand(HOSTILE / name)
    assert f"may not read {refused}:" in caught.value.message or (
        f"may not glob {refused}:" in caught.value.message
    )
    assert caught.value.file == str(HOSTILE / name)


def test_symlinks_are_resolved_before_checking(tmp_path: Path) -> None:
    (tmp_path / "robot").mkdir()
    secret = tmp_path / "secret.xacro"
    shutil.copy(DATA / "hostile" / "outside.xacro", secret)
    (tmp_path / "robot" / "innocent.xacro").symlink_to(secret)
    robot = tmp_path / "robot" / "robot.urdf.xacro"
    robot.write_text(
        '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="a"/>'
        '<xacro:include filename="innocent.xacro"/></robot>'
    )
    with pytest.raises(RefusedInputError, match=f"-> {secret.resolve()}"):
        expand(robot)


def test_includes_inside_a_declared_package_are_allowed(tmp_path: Path) -> None:
    robot = tmp_path / "robot.urdf.xacro"
    robot.write_text(
        '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">'
        '<xacro:include filename="$(find arm_pkg)/urdf/link_macro.xacro"/>'
        '<xacro:arm_link name="only" length="1"/></robot>'
    )
    assert links_of(expand(robot, resolver=resolver_for(robot, [f"arm_pkg={ARM_PKG}"]))) == ["only"]


def test_environment_secrets_do_not_reach_xacro(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("JACOB_TEST_SECRET", SECRET)
    xml = expand(HOSTILE / "optenv_secret.xacro")
    assert SECRET not in xml
    assert links_of(xml) == ["base", "leak_absent"]
    with pytest.raises(XacroError) as caught:
        expand(HOSTILE / "env_secret.xacro")
    assert "JACOB_TEST_SECRET" in caught.value.message
    assert SECRET not in caught.value.one_line()


def test_home_is_not_inherited(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("HOME", str(tmp_path))
    robot = tmp_path / "robot.urdf.xacro"
    robot.write_text('<robot name="r"><link name="home_$(optenv HOME unset)"/></robot>')
    assert links_of(expand(robot)) == ["home_unset"]


def _assert_limit(
    path: Path, limit: str, limits: XacroLimits, budget: float = HANG_GUARD_SECONDS
) -> None:
    started = time.monotonic()
    with pytest.raises(ResourceLimitError) as caught:
        expand(path, limits=limits)
    assert caught.value.limit == limit
    assert time.monotonic() - started < budget


def test_power_bomb_hits_the_cpu_limit() -> None:
    _assert_limit(HOSTILE / "power_bomb.xacro", "xacro_cpu_seconds", FAST)


def test_power_bomb_hits_the_wall_clock_limit() -> None:
    limits = XacroLimits(cpu_seconds=60, wall_seconds=1.0)
    _assert_limit(HOSTILE / "power_bomb.xacro", "xacro_wall_seconds", limits)


def test_self_doubling_macro_hits_the_memory_limit() -> None:
    limits = XacroLimits(cpu_seconds=8, memory_bytes=200 * 1024 * 1024, wall_seconds=10)
    _assert_limit(HOSTILE / "doubling_macro.xacro", "xacro_memory", limits)


def test_include_recursion_hits_the_include_depth_limit() -> None:
    limits = XacroLimits(cpu_seconds=5, max_include_depth=8)
    _assert_limit(HOSTILE / "include_self.xacro", "xacro_include_depth", limits)


def test_output_size_is_capped() -> None:
    _assert_limit(ARM_XACRO, "xacro_output_bytes", XacroLimits(output_bytes=200))


def test_eval_cannot_create_files(tmp_path: Path) -> None:
    canary = tmp_path / "canary"
    with pytest.raises(XacroError, match="'open' is not defined"):
        expand(HOSTILE / "eval_open.xacro", {"canary": str(canary)})
    code = f"open({str(canary)!r}, 'w').write('pwned')"
    with pytest.raises(XacroError, match="'exec' is not defined"):
        expand(HOSTILE / "eval_exec.xacro", {"code": code})
    assert not canary.exists()


def test_missing_arg_is_a_clean_xacro_error() -> None:
    path = ARM_PKG / "urdf" / "needs_arg.urdf.xacro"
    with pytest.raises(XacroError) as caught:
        expand(path)
    assert type(caught.value) is XacroError
    assert caught.value.one_line() == (
        f"{path}: xacro: Undefined substitution argument base_name; "
        "pass --xacro-arg base_name:=VALUE"
    )
    assert links_of(expand(path, {"base_name": "root"})) == ["root"]


def test_malformed_xml_reports_the_line(tmp_path: Path) -> None:
    broken = tmp_path / "broken.urdf.xacro"
    broken.write_text('<?xml version="1.0"?>\n<robot name="r">\n  <link name="a">\n</robot>\n')
    with pytest.raises(XacroError) as caught:
        expand(broken)
    assert caught.value.line == 4
    assert caught.value.file == str(broken)


def test_macro_only_file_is_not_a_robot() -> None:
    with pytest.raises(NotARobotError, match="not a robot"):
        expand(ARM_PKG / "urdf" / "link_macro.xacro")


@pytest.mark.skipif(not ERD.is_dir(), reason="example-robot-data not installed")
def test_example_robot_data_macro_file_is_not_a_robot() -> None:
    with pytest.raises(NotARobotError):
        expand(ERD / "robots" / "hector_description" / "robots" / "quadrotor_base.urdf.xacro")


def test_find_hook_is_installed_and_restored_in_process() -> None:
    from xacro import substitution_args

    from jacobcli.loading.xacro_worker import find_hook

    original = substitution_args._eval_find
    original_entry = substitution_args._eval_dict["find"]
    with find_hook(lambda package: f"/pkgs/{package}"):
        assert substitution_args.resolve_args("$(find demo)/urdf") == "/pkgs/demo/urdf"
    assert substitution_args._eval_find is original
    assert substitution_args._eval_dict["find"] is original_entry
    with pytest.raises(RuntimeError), find_hook(lambda package: package):
        raise RuntimeError("boom")
    assert substitution_args._eval_find is original


def test_all_xacro_hooks_are_restored_in_process(tmp_path: Path) -> None:
    import glob

    import xacro
    from xacro import substitution_args

    from jacobcli.loading.xacro_worker import Confinement, xacro_hooks

    resolver = resolver_for(ARM_XACRO)
    confinement = Confinement(resolver.allowed_roots(), max_include_depth=4)
    with xacro_hooks(resolver, confinement):
        assert xacro.open == confinement.open  # type: ignore[attr-defined]
        assert "vars" not in xacro._global_symbols["python"]
        assert substitution_args.resolve_args("$(find arm_pkg)") == str(ARM_PKG.absolute())
    assert not hasattr(xacro, "open")
    assert not hasattr(substitution_args, "eval")
    assert xacro.glob is glob
    assert "vars" in xacro._global_symbols["python"]


def test_audit_hook_blocks_writes_reads_and_processes(tmp_path: Path) -> None:
    canary = tmp_path / "canary"
    script = f"""
import json, os
from pathlib import Path
from jacobcli.loading.xacro_worker import Confinement, install_audit_hook
install_audit_hook(Confinement([Path({str(tmp_path)!r})], 4))
results = {{}}
for name, action in [
    ("write", lambda: open({str(canary)!r}, "w")),
    ("os_open", lambda: os.open({str(canary)!r}, os.O_CREAT | os.O_WRONLY)),
    ("read_outside", lambda: open("/etc/passwd")),
    ("system", lambda: os.system("true")),
    ("remove", lambda: os.remove({str(tmp_path / "x")!r})),
]:
    try:
        action()
        results[name] = "allowed"
    except PermissionError:
        results[name] = "refused"
results["read_inside"] = open({str(tmp_path / "x")!r}).read() == "keep" and "allowed"
print(json.dumps(results))
"""
    (tmp_path / "x").write_text("keep")
    env = {"PATH": os.environ.get("PATH", ""), "PYTHONPATH": str(Path(__file__).parents[1])}
    done = subprocess.run(
        [sys.executable, "-c", script],
        capture_output=True,
        text=True,
        env=env,
        timeout=hang_guard(),
    )
    assert done.returncode == 0, done.stderr
    results = json.loads(done.stdout)
    assert results == {
        "write": "refused",
        "os_open": "refused",
        "read_outside": "refused",
        "system": "refused",
        "remove": "refused",
        "read_inside": "allowed",
    }
    assert not canary.exists()
    assert (tmp_path / "x").read_text() == "keep"


def test_is_xacro_path() -> None:
    assert is_xacro_path(Path("robot.urdf.xacro"))
    assert is_xacro_path(Path("macros.XACRO"))
    assert not is_xacro_path(Path("robot.urdf"))
    assert not is_xacro_path(Path("xacro.urdf"))


def test_untrusted_mode_refuses_xacro() -> None:
    with pytest.raises(RefusedInputError) as caught:
        refuse_untrusted_xacro(ARM_XACRO)
    assert "is xacro, which is code; --untrusted refuses it" in caught.value.message
    assert caught.value.file == str(ARM_XACRO)


def test_default_xacro_limits_stop_a_hostile_file_within_10_seconds() -> None:
    assert (DEFAULT_XACRO_LIMITS.cpu_seconds, DEFAULT_XACRO_LIMITS.wall_seconds) == (3, 5.0)
    assert xacro_limits_from_environment({}) == DEFAULT_XACRO_LIMITS
    assert xacro_limits_from_environment({"JACOB_XACRO_TIMEOUT": " "}) == DEFAULT_XACRO_LIMITS


def test_xacro_timeout_from_the_environment() -> None:
    limits = xacro_limits_from_environment({"JACOB_XACRO_TIMEOUT": "42.5"})
    assert (limits.cpu_seconds, limits.wall_seconds) == (43, 42.5)
    assert limits.memory_bytes == DEFAULT_XACRO_LIMITS.memory_bytes
    assert xacro_limits_from_environment({"JACOB_XACRO_TIMEOUT": "0.2"}).cpu_seconds == 1
    for bad in ("0", "-3", "nan", "inf", "soon"):
        with pytest.raises(UsageError, match="JACOB_XACRO_TIMEOUT: expected a finite number > 0"):
            xacro_limits_from_environment({"JACOB_XACRO_TIMEOUT": bad})


def test_the_loader_honours_the_xacro_timeout(monkeypatch: pytest.MonkeyPatch) -> None:
    from jacobcli.loading.loader import LoadOptions, load_description

    monkeypatch.setenv("JACOB_XACRO_TIMEOUT", "1")
    with pytest.raises(ResourceLimitError) as caught:
        load_description(LoadOptions(location=str(HOSTILE / "power_bomb.xacro"), xacro=True))
    assert caught.value.limit in ("xacro_cpu_seconds", "xacro_wall_seconds")
    assert " than 1 s" in caught.value.message  # not the default 3 s / 5 s
    assert "raise it with JACOB_XACRO_TIMEOUT=SECONDS" in caught.value.message
