"""Strict XML pre-parse of untrusted URDF bytes.

Runs before any native parser sees the text. The document must be UTF-8, must not use a
DOCTYPE (so no entities of any kind beyond the five predefined ones and character
references), must not use XInclude or default XML namespaces, and must stay within the
caps of :class:`jacobcli.loading.limits.InputLimits`. Nothing is fetched, expanded or
recovered: the first problem raises.
"""

from __future__ import annotations

import re

from lxml import etree

from jacobcli.errors import ResourceLimitError, UrdfStructureError, XmlSyntaxError
from jacobcli.loading.limits import DEFAULT_LIMITS, InputLimits

XINCLUDE_NAMESPACES = frozenset(
    {"http://www.w3.org/2001/XInclude", "http://www.w3.org/2003/XInclude"}
)
LIBXML2_MAX_DEPTH = 256

_FEED_CHUNK = 64 * 1024
_LXML_POSITION_SUFFIX = re.compile(r",\s*line \d+, column \d+\s*$")
_DECLARED_ENCODING = re.compile(rb"""^<\?xml[^>]*?\bencoding\s*=\s*["']([A-Za-z0-9._-]+)["']""")
_UTF8_NAMES = frozenset({"utf-8", "utf8"})
_UTF16_32_BOMS = (b"\xff\xfe", b"\xfe\xff", b"\x00\x00\xfe\xff")


def parse_strict(
    data: bytes, file: str, limits: InputLimits = DEFAULT_LIMITS, *, root_tag: str = "robot"
) -> etree._Element:
    """Parse URDF bytes strictly and return the ``<robot>`` root element.

    ``root_tag="mujoco"`` parses an MJCF document under the same rules (its root need not
    have a name).

    Elements keep their ``.sourceline``. Comments and processing instructions are dropped.

    Args:
        data: The raw file content.
        file: Name used in error messages.
        limits: Resource caps.

    Raises:
        ResourceLimitError: A cap was hit (``limit`` names it).
        XmlSyntaxError: Empty, binary or non-UTF-8 input, malformed XML, DOCTYPE or XInclude.
        UrdfStructureError: The root is not ``<robot>`` with a non-empty ``name``, or an
            element uses a default XML namespace.
    """
    if len(data) > limits.max_bytes:
        raise ResourceLimitError(
            "max_bytes",
            f"file is {len(data)} bytes, more than {limits.max_bytes}",
            file=file,
        )
    text = _decode_utf8(data, file)
    doctype_line = _prolog_doctype_line(text)
    if doctype_line is not None:
        raise XmlSyntaxError(_DOCTYPE_MESSAGE, file=file, line=doctype_line)
    root = _stream_parse(data, file, limits, root_tag)
    docinfo = root.getroottree().docinfo
    if docinfo.internalDTD is not None or docinfo.doctype:
        raise XmlSyntaxError(_DOCTYPE_MESSAGE, file=file, line=1)
    return root


_DOCTYPE_MESSAGE = (
    "DOCTYPE declarations are not allowed in a robot description "
    "(they enable entity expansion and external file access)"
)


def _wide_markup_start(head: bytes) -> bool:
    """A BOM-less UTF-16/32 XML text: its first character (``<`` or blank) next to a NUL byte."""
    return (
        len(head) == 2
        and head.count(0) == 1
        and head.replace(b"\0", b"")
        in (
            b"<",
            b" ",
            b"\t",
            b"\n",
            b"\r",
        )
    )


def _decode_utf8(data: bytes, file: str) -> str:
    """Return ``data`` as text, rejecting empty, binary, UTF-16/32 and non-UTF-8 input."""
    if not data.strip():
        raise XmlSyntaxError("empty file: no XML content", file=file, line=None)
    if data.startswith(_UTF16_32_BOMS) or _wide_markup_start(data[:2]):
        raise XmlSyntaxError(
            "file is UTF-16 or UTF-32 encoded; save it as UTF-8", file=file, line=1
        )
    nul = data.find(0)
    if nul >= 0:
        line = data.count(b"\n", 0, nul) + 1
        raise XmlSyntaxError(
            f"binary data: NUL byte at offset {nul}; not an XML text file", file=file, line=line
        )
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise XmlSyntaxError(
            f"not UTF-8 text: invalid byte 0x{data[exc.start]:02x} at offset {exc.start}",
            file=file,
            line=line,
        ) from None
    declared = _DECLARED_ENCODING.match(data.removeprefix(b"\xef\xbb\xbf"))
    if declared and declared.group(1).decode().lower() not in _UTF8_NAMES and not text.isascii():
        raise XmlSyntaxError(
            f"file declares encoding '{declared.group(1).decode()}' but contains non-ASCII "
            "characters; robot descriptions must be UTF-8 (the native parser reads UTF-8)",
            file=file,
            line=1,
        )
    if not text.strip():
        raise XmlSyntaxError("empty file: only whitespace", file=file, line=None)
    return text


def _prolog_doctype_line(text: str) -> int | None:
    """Return the line of a DOCTYPE in the prolog (before the root element), if any."""
    pos = 1 if text.startswith("\ufeff") else 0
    size = len(text)
    while True:
        while pos < size and text[pos] in " \t\r\n":
            pos += 1
        if text.startswith("<?", pos):
            end, skip = text.find("?>", pos + 2), 2
        elif text.startswith("<!--", pos):
            end, skip = text.find("-->", pos + 4), 3
        elif text[pos : pos + 9].upper() == "<!DOCTYPE":
            return text.count("\n", 0, pos) + 1
        else:
            return None
        if end < 0:
            return None
        pos = end + skip


def _new_parser() -> etree.XMLPullParser:
    """Return a push parser that never resolves entities, loads DTDs, touches the network,
    recovers from errors or lifts libxml2's size and depth limits."""
    return etree.XMLPullParser(
        events=("start", "end"),
        resolve_entities=False,
        no_network=True,
        load_dtd=False,
        dtd_validation=False,
        attribute_defaults=False,
        huge_tree=False,
        recover=False,
        remove_comments=True,
        remove_pis=True,
        collect_ids=False,
        strip_cdata=True,
    )


class _Budget:
    """Running counts checked against the caps while the document streams in."""

    def __init__(self, file: str, limits: InputLimits, root_tag: str = "robot") -> None:
        self.file = file
        self.limits = limits
        self.root_tag = root_tag
        self.depth = 0
        self.elements = 0
        self.links = 0
        self.joints = 0

    def on_start(self, element: etree._Element) -> None:
        """Check one newly opened element against every cap and rule."""
        limits, line = self.limits, element.sourceline
        self.depth += 1
        self.elements += 1
        if self.depth > limits.max_element_depth:
            self._fail(
                "max_element_depth",
                f"elements nested more than {limits.max_element_depth} levels deep",
                line,
            )
        if self.elements > limits.max_elements:
            self._fail("max_elements", f"more than {limits.max_elements} XML elements", line)
        attributes = element.attrib
        if len(attributes) > limits.max_attributes_per_element:
            self._fail(
                "max_attributes_per_element",
                f"<{_display_tag(element)}> has {len(attributes)} attributes, more than "
                f"{limits.max_attributes_per_element}",
                line,
            )
        for key, value in attributes.items():
            if len(value) > limits.max_attribute_length:
                self._fail(
                    "max_attribute_length",
                    f"attribute '{key}' of <{_display_tag(element)}> is {len(value)} characters "
                    f"long, more than {limits.max_attribute_length}",
                    line,
                )
        _check_namespace(element, self.file)
        if self.depth == 1:
            _check_root(element, self.file, self.root_tag)
        elif self.depth == 2:
            self._count_link_or_joint(element.tag, line)

    def on_end(self) -> None:
        """Close the innermost open element."""
        self.depth -= 1

    def _count_link_or_joint(self, tag: object, line: int | None) -> None:
        if tag == "link":
            self.links += 1
            if self.links > self.limits.max_links:
                self._fail("max_links", f"more than {self.limits.max_links} links", line)
        elif tag == "joint":
            self.joints += 1
            if self.joints > self.limits.max_joints:
                self._fail("max_joints", f"more than {self.limits.max_joints} joints", line)

    def _fail(self, limit: str, message: str, line: int | None) -> None:
        raise ResourceLimitError(limit, message, file=self.file, line=line)


def _stream_parse(
    data: bytes, file: str, limits: InputLimits, root_tag: str = "robot"
) -> etree._Element:
    """Feed ``data`` in chunks, checking every element as soon as it opens."""
    parser = _new_parser()
    budget = _Budget(file, limits, root_tag)
    try:
        for offset in range(0, len(data), _FEED_CHUNK):
            parser.feed(data[offset : offset + _FEED_CHUNK])
            _drain(parser, budget)
        root = parser.close()
        _drain(parser, budget)
    except etree.XMLSyntaxError as exc:
        raise _translate_syntax_error(exc, parser, file) from None
    return root


def _drain(parser: etree.XMLPullParser, budget: _Budget) -> None:
    for event, element in parser.read_events():
        if event == "start":
            budget.on_start(element)
        else:
            budget.on_end()


def _translate_syntax_error(
    exc: etree.XMLSyntaxError, parser: etree.XMLPullParser, file: str
) -> XmlSyntaxError | ResourceLimitError:
    """Turn an lxml error into a one-line :class:`XmlSyntaxError` (or a named cap)."""
    # The push parser sometimes reports a generic "no element found" at close(); the real
    # first error is in its own error log.
    entries = [e for e in parser.feed_error_log if e.level >= etree.ErrorLevels.ERROR]
    if entries:
        message, line = entries[0].message, entries[0].line
    else:
        message, line = _LXML_POSITION_SUFFIX.sub("", exc.msg or str(exc)), exc.lineno
    message = " ".join(message.split())
    line = line or None
    if message.startswith("Excessive depth"):
        return ResourceLimitError(
            "max_element_depth",
            f"elements nested more than {LIBXML2_MAX_DEPTH} levels deep (XML parser hard limit)",
            file=file,
            line=line,
        )
    if "Buffer size limit exceeded" in message:
        return ResourceLimitError(
            "max_attribute_length",
            "an attribute value exceeds the XML parser's hard limit of 10,000,000 characters",
            file=file,
            line=line,
        )
    return XmlSyntaxError(f"malformed XML: {message}", file=file, line=line)


def _check_root(element: etree._Element, file: str, root_tag: str = "robot") -> None:
    if element.tag != root_tag:
        raise UrdfStructureError(
            f"root element is <{_display_tag(element)}>, expected <{root_tag}> (without namespace)",
            file=file,
            line=element.sourceline,
        )
    if root_tag == "robot" and not (element.get("name") or "").strip():
        raise UrdfStructureError(
            "<robot> has no name attribute (or it is empty)", file=file, line=element.sourceline
        )


def _check_namespace(element: etree._Element, file: str) -> None:
    """Reject XInclude and default namespaces (a native parser ignores namespaces, so
    ``<link xmlns="...">`` would be a link to it but not to an lxml-based check)."""
    tag = element.tag
    if not isinstance(tag, str) or not tag.startswith("{"):
        return
    namespace = etree.QName(tag).namespace
    if namespace in XINCLUDE_NAMESPACES:
        raise XmlSyntaxError(
            f"XInclude is not allowed (<{_display_tag(element)}> from namespace {namespace})",
            file=file,
            line=element.sourceline,
        )
    if element.prefix is None:
        raise UrdfStructureError(
            f"<{etree.QName(tag).localname}> declares the default XML namespace '{namespace}'; "
            "robot description elements must not be namespaced",
            file=file,
            line=element.sourceline,
        )


def _display_tag(element: etree._Element) -> str:
    """Return the tag as written (``prefix:name``), for messages."""
    tag = element.tag
    if not isinstance(tag, str) or not tag.startswith("{"):
        return str(tag)
    local = etree.QName(tag).localname
    return f"{element.prefix}:{local}" if element.prefix else local
