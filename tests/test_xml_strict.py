"""Strict XML pre-parse: well-formedness, forbidden XML features and resource caps."""

from __future__ import annotations

import http.server
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any, TypeVar

import pytest
from conftest import ERD_ROBOTS, erd, hang_guard
from lxml import etree

from jacobcli.errors import JacobError, ResourceLimitError, UrdfStructureError, XmlSyntaxError
from jacobcli.loading import xml_strict
from jacobcli.loading.limits import DEFAULT_LIMITS, InputLimits
from jacobcli.loading.xml_strict import parse_strict

HANG_GUARD_SECONDS = hang_guard()
"""A guard against hangs and quadratic blow-ups, not a speed target (see bench/)."""

EXAMPLE_URDFS = sorted(p for p in (ERD_ROBOTS or Path()).rglob("*.urdf")) if ERD_ROBOTS else []
"""example-robot-data's URDFs, found through the one fixture (none: the test below fails)."""
SECRET = "TOP-SECRET-CONTENT-4711"
E = TypeVar("E", bound=JacobError)


def parse(text: str | bytes, limits: InputLimits = DEFAULT_LIMITS) -> etree._Element:
    data = text.encode() if isinstance(text, str) else text
    return parse_strict(data, "robot.urdf", limits)


def fails(error: type[E], text: str | bytes, limits: InputLimits = DEFAULT_LIMITS) -> E:
    """Parse, expect ``error`` (without hanging), return the exception."""
    start = time.perf_counter()
    with pytest.raises(error) as caught:
        parse(text, limits)
    assert time.perf_counter() - start < HANG_GUARD_SECONDS
    assert caught.value.file == "robot.urdf"
    assert "\n" not in caught.value.one_line()
    return caught.value


@pytest.fixture
def web_server() -> Iterator[tuple[str, list[str]]]:
    """A local HTTP server recording every request path it receives."""
    requests: list[str] = []

    class Recorder(http.server.BaseHTTPRequestHandler):
        def do_GET(self) -> None:
            requests.append(self.path)
            self.send_response(200)
            self.end_headers()
            self.wfile.write(SECRET.encode())

        def log_message(self, *args: object) -> None:
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Recorder)
    thread = threading.Thread(target=server.serve_forever, args=(0.05,), daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}", requests
    finally:
        server.shutdown()
        server.server_close()


@pytest.fixture
def secret_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    path = tmp_path / "secret.txt"
    path.write_text(SECRET)
    monkeypatch.chdir(tmp_path)
    return path


# -- accepted input -------------------------------------------------------------------


def test_the_example_robot_data_corpus_is_found() -> None:
    """A missing corpus fails (the parametrized test below would be empty, not red)."""
    assert erd(".").is_dir() and len(EXAMPLE_URDFS) >= 20


@pytest.mark.parametrize("path", EXAMPLE_URDFS, ids=lambda p: p.name)
def test_example_robot_data_parses_strictly(path: Path) -> None:
    data = path.read_bytes()
    if path.name == "ur3.urdf":
        with pytest.raises(UrdfStructureError, match="no name") as caught:
            parse_strict(data, str(path))
        assert caught.value.line == 6
        return
    root = parse_strict(data, str(path))
    assert root.tag == "robot"
    reference = etree.fromstring(data, etree.XMLParser(resolve_entities=False))
    assert len(root.findall("link")) == len(reference.findall("link")) > 0
    assert len(root.findall("joint")) == len(reference.findall("joint"))


def test_keeps_source_lines_and_drops_comments_and_pis() -> None:
    root = parse(
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        "<!-- header -->\n"
        '<robot name="r">\n'
        "  <?pi stuff?>\n"
        "  <!-- a comment -->\n"
        '  <link name="a"/>\n'
        "</robot>\n"
    )
    assert root.get("name") == "r"
    assert root.sourceline == 3
    assert [(child.tag, child.sourceline) for child in root] == [("link", 6)]


def test_line_numbers_beyond_65535_are_exact() -> None:
    root = parse('<robot name="r">' + "\n" * 100_000 + '<link name="far"/></robot>')
    assert root[0].sourceline == 100_001


def test_utf8_bom_cdata_and_predefined_entities_are_fine() -> None:
    root = parse(
        '\ufeff<robot name="r&amp;d"><link name="caf\u00e9 &#x41;"/><![CDATA[x < y]]></robot>'
    )
    assert root.get("name") == "r&d"
    assert root[0].get("name") == "caf\u00e9 A"


def test_namespaced_extension_elements_are_allowed() -> None:
    root = parse(
        '<robot name="r" xmlns:xacro="http://wiki.ros.org/xacro">'
        '<link name="a"/><xacro:property name="p" value="1"/></robot>'
    )
    assert [child.tag for child in root] == ["link", "{http://wiki.ros.org/xacro}property"]


# -- empty, binary and encodings ------------------------------------------------------


@pytest.mark.parametrize("data", [b"", b"   \n\t  \r\n"], ids=["empty", "whitespace"])
def test_empty_input(data: bytes) -> None:
    assert "empty file" in fails(XmlSyntaxError, data).message


def test_nul_byte_is_binary_with_its_line() -> None:
    error = fails(XmlSyntaxError, b'<robot name="r">\n<link name="a"/>\n\x00\x01\x02</robot>')
    assert "NUL byte" in error.message
    assert error.line == 3


def test_random_binary_is_rejected() -> None:
    fails(XmlSyntaxError, bytes(range(256)) * 4)


@pytest.mark.parametrize("codec", ["utf-16", "utf-16-be", "utf-32"])
def test_utf16_and_utf32_are_refused(codec: str) -> None:
    error = fails(XmlSyntaxError, '<robot name="r"><link name="a"/></robot>'.encode(codec))
    assert "UTF-8" in error.message


def test_invalid_utf8_names_byte_and_line() -> None:
    error = fails(XmlSyntaxError, b'<robot name="r">\n<link name="caf\xe9"/>\n</robot>')
    assert "0xe9" in error.message
    assert error.line == 2


def test_non_utf8_declared_encoding_with_non_ascii_text_is_refused() -> None:
    data = '<?xml version="1.0" encoding="ISO-8859-1"?>\n<robot name="caf\u00e9"/>'.encode()
    assert "ISO-8859-1" in fails(XmlSyntaxError, data).message


def test_ascii_text_may_declare_another_ascii_compatible_encoding() -> None:
    root = parse('<?xml version="1.0" encoding="ISO-8859-1"?>\n<robot name="r"/>')
    assert root.get("name") == "r"


# -- malformed XML --------------------------------------------------------------------


def test_tag_mismatch_message_and_line() -> None:
    error = fails(XmlSyntaxError, '<robot name="r">\n  <link name="a">\n</robot>\n')
    assert error.message == "malformed XML: Opening and ending tag mismatch: link line 2 and robot"
    assert error.line == 3
    assert error.one_line() == f"robot.urdf:3: {error.message}"


def test_trailing_garbage_after_robot() -> None:
    error = fails(XmlSyntaxError, '<robot name="r">\n<link name="a"/>\n</robot>\ngarbage\n')
    assert "Extra content at the end of the document" in error.message
    assert error.line == 4


def test_second_root_element_is_trailing_garbage() -> None:
    error = fails(XmlSyntaxError, '<robot name="r"/>\n<robot name="s"/>')
    assert error.message.startswith("malformed XML: Extra content")


def test_truncated_file() -> None:
    text = '<robot name="r">\n<link name="a"/>\n<joint name="j" type="fixed">\n<parent lin'
    error = fails(XmlSyntaxError, text)
    assert error.message.startswith("malformed XML: ")
    assert error.line == 4


def test_undefined_entity_reports_the_real_error() -> None:
    error = fails(XmlSyntaxError, '<robot name="r">\n<link name="&xxe;"/>\n</robot>')
    assert error.message == "malformed XML: Entity 'xxe' not defined"
    assert error.line == 2


@pytest.mark.parametrize(
    "attribute", ['"a\x01b"', '"&#1;"', '"&#0;"'], ids=["raw-control", "charref-1", "charref-0"]
)
def test_control_characters_that_xml_forbids(attribute: str) -> None:
    error = fails(XmlSyntaxError, f'<robot name="r">\n<link name={attribute}/>\n</robot>')
    assert error.line == 2


def test_duplicate_attribute() -> None:
    assert "redefined" in fails(XmlSyntaxError, '<robot name="r" name="s"/>').message


# -- DOCTYPE, entities, XInclude ------------------------------------------------------


def _doctype_cases(secret: Path, url: str) -> dict[str, str]:
    lol = '<!ENTITY lol0 "lol">' + "".join(
        f'<!ENTITY lol{i} "{f"&lol{i - 1};" * 10}">' for i in range(1, 12)
    )
    return {
        "file": f'<!ENTITY xxe SYSTEM "{secret.as_uri()}">',
        "relative": '<!ENTITY xxe SYSTEM "secret.txt">',
        "http": f'<!ENTITY xxe SYSTEM "{url}/entity">',
        "parameter": f'<!ENTITY % pe SYSTEM "{url}/evil.dtd"> %pe; <!ENTITY xxe "x">',
        "billion-laughs": lol + '<!ENTITY xxe "&lol11;">',
        "quadratic": f'<!ENTITY xxe "{"A" * 100_000}">',
    }


@pytest.mark.parametrize(
    "case", ["file", "relative", "http", "parameter", "billion-laughs", "quadratic"]
)
def test_doctype_is_refused_with_its_line(
    case: str, secret_file: Path, web_server: tuple[str, list[str]]
) -> None:
    url, requests = web_server
    subset = _doctype_cases(secret_file, url)[case]
    body = "&xxe;" * (1 if case != "quadratic" else 1000)
    text = (
        '<?xml version="1.0"?>\n<!-- prolog comment -->\n'
        f"<!DOCTYPE robot [{subset}]>\n"
        f'<robot name="r"><link name="a">{body}</link></robot>'
    )
    error = fails(XmlSyntaxError, text)
    assert "DOCTYPE" in error.message
    assert error.line == 3
    assert SECRET not in error.message
    assert requests == []


@pytest.mark.parametrize("doctype", ['<!DOCTYPE robot SYSTEM "{url}/robot.dtd">', "<!doctype r>"])
def test_external_and_lowercase_doctype(doctype: str, web_server: tuple[str, list[str]]) -> None:
    url, requests = web_server
    fails(XmlSyntaxError, doctype.format(url=url) + '\n<robot name="r"/>')
    assert requests == []


def test_entities_cannot_smuggle_files_even_if_doctype_detection_is_bypassed(
    secret_file: Path, web_server: tuple[str, list[str]], monkeypatch: pytest.MonkeyPatch
) -> None:
    url, requests = web_server
    text = (
        f'<!DOCTYPE robot [<!ENTITY a SYSTEM "{secret_file.as_uri()}">'
        f'<!ENTITY b SYSTEM "secret.txt"><!ENTITY c SYSTEM "{url}/c">]>\n'
        '<robot name="r"><link name="l">&a;&b;&c;</link></robot>'
    )
    parser = xml_strict._new_parser()
    parser.feed(text.encode())
    root = parser.close()
    assert SECRET not in etree.tostring(root, encoding="unicode")
    assert SECRET not in "".join(root.itertext())
    # With the prolog scan disabled, the parsed document's DTD still gets it refused.
    monkeypatch.setattr(xml_strict, "_prolog_doctype_line", lambda text: None)
    assert "DOCTYPE" in fails(XmlSyntaxError, text).message
    assert requests == []


def test_entity_in_attribute_cannot_read_a_file_even_if_doctype_detection_is_bypassed(
    secret_file: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(xml_strict, "_prolog_doctype_line", lambda text: None)
    text = (
        f'<!DOCTYPE robot [<!ENTITY a SYSTEM "{secret_file.as_uri()}">]>\n'
        '<robot name="r"><link name="&a;"/></robot>'
    )
    error = fails(XmlSyntaxError, text)
    assert SECRET not in error.message


def test_billion_laughs_is_stopped_even_if_doctype_detection_is_bypassed(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setattr(xml_strict, "_prolog_doctype_line", lambda text: None)
    lol = '<!ENTITY l0 "lol">' + "".join(
        f'<!ENTITY l{i} "{f"&l{i - 1};" * 10}">' for i in range(1, 10)
    )
    fails(XmlSyntaxError, f'<!DOCTYPE robot [{lol}]>\n<robot name="r"><link name="&l9;"/></robot>')


@pytest.mark.parametrize(
    "namespace", ["http://www.w3.org/2001/XInclude", "http://www.w3.org/2003/XInclude"]
)
def test_xinclude_is_refused_and_never_processed(
    namespace: str, secret_file: Path, web_server: tuple[str, list[str]]
) -> None:
    url, requests = web_server
    text = (
        f'<robot name="r" xmlns:xi="{namespace}">\n<link name="a"/>\n'
        f'<xi:include href="{secret_file.as_uri()}" parse="text"/>\n'
        f'<xi:include href="{url}/x.xml"/>\n</robot>'
    )
    error = fails(XmlSyntaxError, text)
    assert "XInclude" in error.message
    assert error.line == 3
    assert requests == []


# -- root and namespaces --------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ('<robt name="r"/>', "<robt>"),
        ('<r:robot xmlns:r="urn:x" name="r"/>', "<r:robot>"),
        ('<robot xmlns="urn:x" name="r"/>', "default XML namespace"),
        ("<robot/>", "no name"),
        ('<robot name="  "/>', "no name"),
    ],
    ids=["misspelt", "prefixed", "default-namespace", "no-name", "blank-name"],
)
def test_root_must_be_robot_with_a_name(text: str, fragment: str) -> None:
    error = fails(UrdfStructureError, "\n" + text)
    assert fragment in error.message
    assert error.line == 2


def test_unbound_prefix_is_malformed() -> None:
    error = fails(XmlSyntaxError, '<robot name="r">\n<x:link name="a"/>\n</robot>')
    assert "Namespace prefix x on link is not defined" in error.message
    assert error.line == 2
    assert "<x:robot>" in fails(UrdfStructureError, '<x:robot name="r"/>').message


def test_default_namespace_below_the_root_is_refused() -> None:
    # A native (namespace-unaware) parser would see a <link> here that lxml files elsewhere.
    error = fails(UrdfStructureError, '<robot name="r">\n<link xmlns="urn:x" name="a"/>\n</robot>')
    assert "<link>" in error.message
    assert error.line == 2


# -- resource caps --------------------------------------------------------------------


def _limit(error: ResourceLimitError) -> str:
    assert f"(limit: {error.limit})" in error.message
    return error.limit


def test_max_bytes() -> None:
    text = '<robot name="r">' + " " * 100 + "</robot>"
    assert _limit(fails(ResourceLimitError, text, InputLimits(max_bytes=100))) == "max_bytes"
    assert parse(text, InputLimits(max_bytes=len(text))).tag == "robot"


def test_element_depth_cap_is_checked_at_the_offending_line() -> None:
    text = '<robot name="r">\n' + "<a>\n" * 70 + "</a>" * 70 + "</robot>"
    error = fails(ResourceLimitError, text)
    assert _limit(error) == "max_element_depth"
    assert error.line == 65  # depth 65 opens on line 65 (<robot> is depth 1 on line 1)
    assert parse(text, InputLimits(max_element_depth=71)).tag == "robot"


def test_hundred_thousand_deep_nesting_maps_libxml2_limit_to_the_named_cap() -> None:
    text = '<robot name="r">' + "<a>" * 100_000 + "</a>" * 100_000 + "</robot>"
    for limits in (DEFAULT_LIMITS, InputLimits(max_element_depth=1_000_000)):
        assert _limit(fails(ResourceLimitError, text, limits)) == "max_element_depth"


def test_max_elements() -> None:
    text = '<robot name="r">' + '<link name="a"/>' * 10 + "</robot>"
    assert _limit(fails(ResourceLimitError, text, InputLimits(max_elements=10))) == "max_elements"
    assert len(parse(text, InputLimits(max_elements=11))) == 10


def test_two_hundred_thousand_attributes() -> None:
    attributes = " ".join(f'a{i}="1"' for i in range(200_000))
    text = f'<robot name="r">\n<link name="l" {attributes}/>\n</robot>'
    error = fails(ResourceLimitError, text)
    assert _limit(error) == "max_attributes_per_element"
    assert error.line == 2


def test_attribute_count_at_the_cap_is_accepted() -> None:
    cap = DEFAULT_LIMITS.max_attributes_per_element
    attributes = " ".join(f'a{i}="1"' for i in range(cap - 1))
    assert len(parse(f'<robot name="r" {attributes}/>').attrib) == cap


@pytest.mark.parametrize("size", [2_000_000, 20_000_000], ids=["2MB", "20MB"])
def test_huge_attribute_value(size: int) -> None:
    text = '<robot name="r">\n<link name="' + "x" * size + '"/>\n</robot>'
    error = fails(ResourceLimitError, text)
    assert _limit(error) == "max_attribute_length"
    # Past 10 MB libxml2 itself stops first and reports the line where it gave up.
    assert error.line == 2 if size < 10_000_000 else error.line in (2, 3)


def test_links_and_joints_are_counted_directly_under_robot() -> None:
    links = '<link name="a"/><link name="b"/><link name="c"/>'
    nested = '<gazebo><link name="x"/><joint name="y"/></gazebo>'
    joints = '<joint name="j1"/><joint name="j2"/>'
    text = f'<robot name="r">{links}{nested}{joints}</robot>'
    limits = InputLimits(max_links=3, max_joints=2)
    assert len(parse(text, limits)) == 6
    error = fails(ResourceLimitError, text, InputLimits(max_links=2))
    assert _limit(error) == "max_links"
    assert _limit(fails(ResourceLimitError, text, InputLimits(max_joints=1))) == "max_joints"


def test_fifty_thousand_links_hit_the_link_cap_early() -> None:
    text = '<robot name="r">\n' + '<link name="l"/>\n' * 50_000 + "</robot>"
    start = time.perf_counter()
    error = fails(ResourceLimitError, text)
    assert _limit(error) == "max_links"
    assert error.line == DEFAULT_LIMITS.max_links + 2
    assert time.perf_counter() - start < HANG_GUARD_SECONDS


@pytest.mark.parametrize("field", ["max_bytes", "max_links", "max_tree_depth"])
@pytest.mark.parametrize("value", [0, -1, 1.5, True])
def test_limits_must_be_positive_integers(field: str, value: Any) -> None:
    with pytest.raises(ValueError, match=field):
        InputLimits(**{field: value})


def test_binary_bytes_are_not_mistaken_for_utf16() -> None:
    """UTF-16 without a BOM starts with '<' (or a blank) beside a NUL; other NULs are binary."""
    assert "binary data" in fails(XmlSyntaxError, b"\x00\x01\x02").message
    assert "UTF-16 or UTF-32" in fails(XmlSyntaxError, "<robot/>".encode("utf-16-le")).message
