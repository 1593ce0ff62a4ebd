"""J130 mesh-not-found: resolution, network URLs, allowed roots and symlinks (never opened)."""

from __future__ import annotations

from pathlib import Path

from rules_support import make_context

from jacobcli.checks.model import Severity
from jacobcli.checks.rules_common import run_rule

ROBOT = """<robot name="r">
  <link name="base_link">
    <visual><geometry><mesh filename="{uri}"/></geometry></visual>
  </link>
</robot>
"""


def _findings(tmp_path: Path, uri: str, **load: object) -> list:
    path = tmp_path / "robot" / "r.urdf"
    path.parent.mkdir(exist_ok=True)
    path.write_text(ROBOT.format(uri=uri))
    return run_rule(make_context(path, **load), "J130")


def test_relative_and_file_uris(tmp_path: Path) -> None:
    (tmp_path / "robot" / "meshes").mkdir(parents=True)
    (tmp_path / "robot" / "meshes" / "base.stl").write_text("solid\n")
    assert _findings(tmp_path, "meshes/base.stl") == []
    assert _findings(tmp_path, f"file://{tmp_path}/robot/meshes/base.stl") == []
    (missing,) = _findings(tmp_path, "meshes/arm.stl")
    assert missing.severity is Severity.WARNING
    assert (missing.location.line, missing.location.name) == (3, "base_link")
    assert "does not exist" in missing.message


def test_network_url_is_never_fetched(tmp_path: Path) -> None:
    (finding,) = _findings(tmp_path, "http://127.0.0.1:9/mesh.stl")
    assert finding.severity is Severity.WARNING and "network URL" in finding.message


def test_unknown_and_empty_package(tmp_path: Path) -> None:
    (unknown,) = _findings(tmp_path, "package://no_such_pkg/meshes/a.stl")
    assert unknown.data["package"] == "no_such_pkg" and "looked in" in unknown.message
    (empty,) = _findings(tmp_path, "package:///robots/a.stl")
    assert "names no package" in empty.message


def test_symlink_out_of_the_tree_is_not_followed(tmp_path: Path) -> None:
    outside = tmp_path / "secret.stl"
    outside.write_text("solid\n")
    (tmp_path / "robot").mkdir()
    (tmp_path / "robot" / "link.stl").symlink_to(outside)
    (finding,) = _findings(tmp_path, "link.stl")
    assert finding.severity is Severity.INFO and "outside the allowed" in finding.message
    (climb,) = _findings(tmp_path, "../secret.stl")
    assert climb.severity is Severity.INFO


def test_untrusted_does_not_look_up_packages(tmp_path: Path) -> None:
    (finding,) = _findings(tmp_path, "package://some_pkg/a.stl", untrusted=True)
    assert finding.severity is Severity.INFO and "--untrusted" in finding.message
