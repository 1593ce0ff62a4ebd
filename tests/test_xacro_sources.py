"""Where xacro findings point (source file and line), what xacro read, and .urdf files with xacro.

Covers :mod:`jacobcli.loading.source_map`, :mod:`jacobcli.loading.xacro_origins`,
:mod:`jacobcli.loading.xacro_reads`, the content sniffing of
:func:`jacobcli.loading.xacro_expand.xacro_marker` and ``jacob expand``.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import run_jacob
from lxml import etree

from jacobcli.errors import UsageError, XacroError
from jacobcli.loading.loader import LoadOptions, check_xacro_env, load_description
from jacobcli.loading.source_map import SourceMap, build_source_map
from jacobcli.loading.xacro_expand import xacro_marker

MACRO = """<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="arm" params="prefix axis">
    <link name="${prefix}base"/>
    <link name="${prefix}tip"/>
    <joint name="${prefix}j" type="revolute">
      <parent link="${prefix}base"/>
      <child link="${prefix}tip"/>
      <axis xyz="${axis}"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/>
    </joint>
  </xacro:macro>
</robot>
"""


def make_robot(tmp_path: Path, body: str) -> Path:
    """A package ``demo`` with ``urdf/macro.xacro`` and ``urdf/robot.urdf.xacro`` (``body``)."""
    package = tmp_path / "demo"
    (package / "urdf").mkdir(parents=True)
    (package / "package.xml").write_text("<package format='3'><name>demo</name></package>")
    (package / "urdf" / "macro.xacro").write_text(MACRO)
    robot = package / "urdf" / "robot.urdf.xacro"
    robot.write_text(
        '<?xml version="1.0"?>\n'
        '<robot name="demo" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <xacro:include filename="$(find demo)/urdf/macro.xacro"/>\n'
        f"{body}"
        "</robot>\n"
    )
    return robot


def line_of(path: Path, needle: str) -> int:
    return next(n for n, text in enumerate(path.read_text().splitlines(), 1) if needle in text)


def test_problems_in_a_macro_point_at_the_macro_file_and_its_line(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    robot = make_robot(tmp_path, '  <xacro:arm prefix="a_" axis="0 0 0"/>\n')
    monkeypatch.chdir(tmp_path)
    description = load_description(LoadOptions(str(robot)), raise_on_error=False)
    (zero,) = [p for p in description.problems if p.rule_id == "J111"]
    file, line = description.locate(zero.line)
    assert file == "demo/urdf/macro.xacro"
    macro_lines = (tmp_path / file).read_text().splitlines()
    assert f"<{zero.element}" in macro_lines[line - 1]
    assert line in (line_of(tmp_path / file, "<joint "), line_of(tmp_path / file, "<axis "))
    assert zero.line != line  # the expanded text's line is not the source's


def test_the_input_file_keeps_its_own_name_and_lines(tmp_path: Path) -> None:
    robot = make_robot(
        tmp_path,
        '  <xacro:arm prefix="a_" axis="0 0 1"/>\n'
        '  <link name="extra"/>\n'
        '  <joint name="fix" type="fixed"><parent link="a_tip"/><child link="extra"/></joint>\n'
        '  <joint name="fix" type="fixed"><parent link="a_tip"/><child link="extra"/></joint>\n',
    )
    description = load_description(LoadOptions(str(robot)), raise_on_error=False)
    (again,) = [p for p in description.problems if p.rule_id == "J103"]
    assert description.locate(again.line) == (str(robot), line_of(robot, "<joint") + 1)
    assert f"first at line {line_of(robot, '<joint')}" in again.message


def test_duplicates_from_two_macro_calls_name_the_macro_line(tmp_path: Path) -> None:
    robot = make_robot(
        tmp_path,
        '  <xacro:arm prefix="a_" axis="0 0 1"/>\n  <xacro:arm prefix="a_" axis="0 0 1"/>\n',
    )
    description = load_description(LoadOptions(str(robot)), raise_on_error=False)
    twice = [p for p in description.problems if p.rule_id == "J102"]
    assert twice
    macro = robot.parent / "macro.xacro"
    assert f"macro.xacro line {line_of(macro, 'base')}" in twice[0].message


def test_a_plain_urdf_has_no_source_map(tmp_path: Path) -> None:
    urdf = tmp_path / "r.urdf"
    urdf.write_text('<robot name="r">\n  <link name="a"/>\n</robot>\n')
    description = load_description(LoadOptions(str(urdf)))
    assert description.source_map is None
    assert description.locate(2) == (str(urdf), 2)


def test_an_unpaired_expansion_maps_every_line_to_the_file_without_a_line() -> None:
    root = etree.fromstring(b'<robot name="r">\n<link name="a"/>\n</robot>')
    assert build_source_map(root, ["/x.xacro"], [(0, 1)], "top.xacro", None) == SourceMap(
        "top.xacro"
    )
    unknown = build_source_map(root, ["/x.xacro"], [(0, 7), None], "top.xacro", None)
    assert unknown.locate(1) == ("/x.xacro", 7)
    assert unknown.locate(2) == ("top.xacro", None)
    assert unknown.locate(None) == ("top.xacro", None)


def test_the_annotation_never_reaches_the_urdf(tmp_path: Path) -> None:
    robot = make_robot(tmp_path, '  <xacro:arm prefix="a_" axis="0 0 1"/>\n')
    text = load_description(LoadOptions(str(robot))).urdf_text
    assert "jacob-origin" not in text
    root = etree.fromstring(text.encode())
    assert all(not k.startswith("jacob") for e in root.iter() for k in e.attrib)


@pytest.mark.parametrize(
    ("text", "why"),
    [
        (b'<robot name="r"><link name="${n}"/></robot>', "has ${...} expressions"),
        (b'<robot name="r"><xacro:property name="a" value="1"/></robot>', "has <xacro:"),
        (b'<robot name="r"><link name="$(arg n)"/></robot>', "has $(...) substitutions"),
        (b'<robot xmlns:xacro="http://wiki.ros.org/xacro" name="r"><link name="a"/></robot>', None),
        (b'<robot name="r"><!-- use ${prefix} in the xacro --><link name="a"/></robot>', None),
    ],
)
def test_xacro_is_recognised_by_its_constructs(text: bytes, why: str | None) -> None:
    found = xacro_marker(text)
    assert (found is None) if why is None else (found is not None and found.startswith(why))


def test_a_urdf_with_xacro_is_expanded_and_refused_untrusted(tmp_path: Path) -> None:
    urdf = tmp_path / "r.urdf"
    urdf.write_text(
        '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <xacro:property name="p" value="left_"/>\n'
        '  <link name="${p}base"/>\n'
        "</robot>\n"
    )
    description = load_description(LoadOptions(str(urdf)))
    assert description.from_xacro and [link.name for link in description.links] == ["left_base"]
    refused = run_jacob(["inspect", urdf, "--untrusted"])
    assert refused.code == 2 and "holds xacro (it has <xacro:...> elements)" in refused.stderr
    plain = run_jacob(["inspect", urdf, "--no-xacro"])
    assert plain.code == 0 and "${p}base" in plain.stdout


def test_environment_reads_are_reported_and_env_names_are_checked(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    robot = tmp_path / "r.urdf.xacro"
    robot.write_text(
        '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <link name="$(optenv JACOB_TEST_LINK base)"/>\n'
        "</robot>\n"
    )
    monkeypatch.setenv("JACOB_TEST_LINK", "from_env")
    scrubbed = load_description(LoadOptions(str(robot)))
    assert [link.name for link in scrubbed.links] == ["base"]
    (note,) = [p for p in scrubbed.problems if p.rule_id == "J129"]
    assert note.severity == "info"
    assert "JACOB_TEST_LINK (not passed: default 'base' used)" in note.message
    passed = load_description(LoadOptions(str(robot), xacro_env=("JACOB_TEST_LINK",)))
    assert [link.name for link in passed.links] == ["from_env"]
    for bad in ("PYTHONPATH", "LD_PRELOAD", "A-B", ""):
        with pytest.raises(UsageError):
            check_xacro_env([bad])


def test_a_missing_env_variable_says_how_to_pass_it(tmp_path: Path) -> None:
    robot = tmp_path / "r.urdf.xacro"
    robot.write_text(
        '<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
        '  <link name="$(env JACOB_TEST_UNSET_VARIABLE)"/>\n'
        "</robot>\n"
    )
    with pytest.raises(XacroError, match="pass --xacro-env JACOB_TEST_UNSET_VARIABLE"):
        load_description(LoadOptions(str(robot)))


def test_expand_prints_what_check_checks(tmp_path: Path) -> None:
    robot = make_robot(tmp_path, '  <xacro:arm prefix="a_" axis="0 0 0"/>\n')
    run = run_jacob(["expand", robot])
    assert run.code == 0
    assert run.stdout == load_description(LoadOptions(str(robot)), raise_on_error=False).urdf_text
    assert "J111" in run.stderr and "macro.xacro:" in run.stderr  # the broken robot is printed
    assert run_jacob(["expand", robot, "--json"]).code == 2
    assert run_jacob(["expand", robot, "--untrusted"]).code == 2
    assert run_jacob(["expand", tmp_path / "none.urdf"]).code == 2
