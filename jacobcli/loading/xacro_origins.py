"""Where each element of a xacro expansion was written: source file and line (runs in the child).

xacro (2.x) builds a ``xml.dom.minidom`` tree per file, then clones and moves elements while it
expands macros and includes; the expanded text's line numbers say nothing about the sources.
So, while xacro parses each file (the top file and every include), :class:`OriginTagger` gives
every element that survives expansion (all but ``xacro:`` elements, except ``xacro:element``,
which becomes a real element) an attribute holding ``file index:line``. Clones made for macro
calls and blocks keep it, so an element instantiated from a macro points at the line of the macro
body that defines it. :func:`collect_origins` reads the attributes back in document order and
removes them before the text is serialized: nothing of the annotation reaches the URDF.

The attribute name carries a random token, so a file cannot forge origins by writing it.
"""

from __future__ import annotations

import secrets
import xml.dom.expatbuilder
import xml.dom.minidom
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

Origin = tuple[int, int] | None
"""``(index into the file list, 1-based line)`` of an element, None when unknown."""


class OriginTagger:
    """Tags elements with their origin while xacro parses files; owns the list of files."""

    def __init__(self) -> None:
        self.attribute = f"jacob-origin-{secrets.token_hex(8)}"
        self.files: list[str] = []

    def index_of(self, path: str) -> int:
        """The index of ``path`` in :attr:`files` (added if new)."""
        if path not in self.files:
            self.files.append(path)
        return self.files.index(path)

    def parse_file(self, handle: Any) -> xml.dom.minidom.Document:
        """``minidom.parse`` of an open file, every element tagged with its origin."""
        name = getattr(handle, "name", None)
        index = self.index_of(str(name)) if isinstance(name, str) else None
        builder = _TaggingBuilder(self.attribute, index)
        return builder.parseFile(handle)


class _TaggingBuilder(xml.dom.expatbuilder.ExpatBuilderNS):
    """minidom's namespace-aware builder, adding the origin attribute at each start tag."""

    def __init__(self, attribute: str, file_index: int | None) -> None:
        super().__init__()
        self._attribute = attribute
        self._file_index = file_index

    def start_element_handler(self, name: Any, attributes: Any) -> None:
        super().start_element_handler(name, attributes)
        node = self.curNode
        if not isinstance(node, xml.dom.minidom.Element):
            return
        tag = node.tagName
        if self._file_index is not None and (
            not tag.startswith("xacro:") or tag == "xacro:element"
        ):
            line = self.getParser().CurrentLineNumber
            node.setAttribute(self._attribute, f"{self._file_index}:{line}")


@contextmanager
def tagging_parse(tagger: OriginTagger) -> Iterator[None]:
    """Make ``minidom.parse`` (used by xacro for files) tag origins; restore it afterwards."""
    saved: Callable[..., Any] = xml.dom.minidom.parse

    def parse(file: Any, parser: Any = None, bufsize: Any = None) -> Any:
        if isinstance(file, str) or parser is not None or bufsize is not None:
            return saved(file, parser, bufsize)
        return tagger.parse_file(file)

    xml.dom.minidom.parse = parse  # type: ignore[assignment]
    try:
        yield
    finally:
        xml.dom.minidom.parse = saved  # type: ignore[assignment]


def collect_origins(document: xml.dom.minidom.Document, attribute: str) -> list[Origin]:
    """Every element's origin in document order, removing the attribute from each."""
    origins: list[Origin] = []
    for element in _elements(document.documentElement):
        value = element.getAttribute(attribute)
        if element.hasAttribute(attribute):
            element.removeAttribute(attribute)
        index, _, line = value.partition(":")
        origins.append((int(index), int(line)) if index.isdigit() and line.isdigit() else None)
    return origins


def _elements(root: Any) -> Iterator[Any]:
    """Elements under ``root`` (included) in document order, without recursion."""
    stack = [root]
    while stack:
        node = stack.pop()
        yield node
        children = [c for c in node.childNodes if c.nodeType == c.ELEMENT_NODE]
        stack.extend(reversed(children))
