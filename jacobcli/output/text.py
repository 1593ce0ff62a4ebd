r"""The text policy: how names, paths and messages from robot files reach every output.

File names and robot, link and joint names can hold anything: bytes that are not UTF-8 (Python
decodes them as lone surrogates, ``os.fsdecode``), newlines, control characters, bidi overrides,
U+FFFE. Every output is one of a few kinds, each with one rule:

- **Human text** (tables, ``concise``, ``github``, Markdown, JUnit, HTML, DOT, Mermaid, stderr):
  :func:`one_line` shows every *unsafe* character as a visible escape, so a record never splits
  and a terminal never acts on what it prints: ``\n``, ``\t``, ``\r``, ``\x1b`` (C0 and DEL),
  ``\u0085``, ``\u202e``, ``\U000e0001`` (C1 controls, format characters, line and paragraph
  separators, noncharacters), and a byte that is not UTF-8 as ``\xff``. :func:`plain` does the
  same but keeps newlines and tabs (multi-line help text).
- **JSON** (``jacobcli.output.jsonable``): strings stay exact, unsafe characters are JSON
  ``\uXXXX`` escapes; a byte that is not UTF-8 is written as the four characters ``\xff``
  (:func:`unicode_text`), so the document is valid UTF-8 and every string is Unicode.
- **XML** (JUnit): human text, then :func:`xml_text` drops whatever XML 1.0 still forbids.
- **URIs** (SARIF): the UTF-8 bytes of the path percent-encoded, a byte that is not UTF-8 as
  itself (``bad%FF.urdf``): :func:`name_bytes` and :func:`jacobcli.output.repository.uri_path`.
- **The stream**: a standard stream that cannot encode a character (``PYTHONIOENCODING=ascii``)
  gets the escape :func:`code_point_escape` instead of a ``UnicodeEncodeError``
  (:func:`escape_unencodable`); JSON and XML writers escape in their own syntax first
  (:func:`is_unicode_stream`).

A backslash in a name is printed as it is: an escape is for reading, not for parsing back.
"""

from __future__ import annotations

import codecs
import re
from typing import IO, Any

UNSAFE_RANGES = (
    (0x00, 0x1F),  # C0 controls
    (0x7F, 0x9F),  # DEL and C1 controls
    (0xAD, 0xAD),  # soft hyphen
    (0x600, 0x605),
    (0x61C, 0x61C),  # arabic letter mark (bidi)
    (0x6DD, 0x6DD),
    (0x70F, 0x70F),
    (0x890, 0x891),
    (0x8E2, 0x8E2),
    (0x180E, 0x180E),
    (0x200B, 0x200F),  # zero-width characters, LRM, RLM
    (0x2028, 0x202E),  # line and paragraph separators, bidi embeddings and overrides
    (0x2060, 0x2064),
    (0x2066, 0x206F),  # bidi isolates, deprecated format characters
    (0xD800, 0xDFFF),  # surrogates (a byte that is not UTF-8, from os.fsdecode)
    (0xFDD0, 0xFDEF),  # noncharacters
    (0xFEFF, 0xFEFF),  # byte order mark
    (0xFFF9, 0xFFFB),  # interlinear annotation
    (0x110BD, 0x110BD),
    (0x110CD, 0x110CD),
    (0x13430, 0x1343F),  # Egyptian hieroglyph format controls (Unicode 15 adds 13439-1343F)
    (0x1BCA0, 0x1BCA3),
    (0x1D173, 0x1D17A),
    (0xE0001, 0xE0001),
    (0xE0020, 0xE007F),  # tag characters
    *((plane + 0xFFFE, plane + 0xFFFF) for plane in range(0, 0x110000, 0x10000)),
)
"""Code points no output shows raw: Unicode's control (Cc), format (Cf), surrogate (Cs), line
and paragraph separator (Zl, Zp) characters and the noncharacters."""


def without(ranges: tuple[tuple[int, int], ...], kept: str) -> tuple[tuple[int, int], ...]:
    """``ranges`` less the code points of ``kept``."""
    result = []
    for low, high in ranges:
        for point in sorted(ord(c) for c in kept if low <= ord(c) <= high):
            if low < point:
                result.append((low, point - 1))
            low = point + 1
        if low <= high:
            result.append((low, high))
    return tuple(result)


def char_class(ranges: tuple[tuple[int, int], ...]) -> re.Pattern[str]:
    """A regular expression matching one character of the inclusive code point ``ranges``."""
    parts = (
        re.escape(chr(low)) + (f"-{re.escape(chr(high))}" if high > low else "")
        for low, high in ranges
    )
    return re.compile("[" + "".join(parts) + "]")


_UNSAFE = char_class(UNSAFE_RANGES)
_UNSAFE_BUT_LINES = char_class(without(UNSAFE_RANGES, "\n\t"))
_SURROGATE = char_class(((0xD800, 0xDFFF),))
_OTHER_SURROGATE = char_class(((0xD800, 0xDC7F), (0xDD00, 0xDFFF)))
"""Surrogates that are no byte decoded by ``os.fsdecode`` (which makes U+DC80 to U+DCFF)."""
_XML_FORBIDDEN = char_class(
    ((0x00, 0x08), (0x0B, 0x0C), (0x0E, 0x1F), (0xD800, 0xDFFF), (0xFFFE, 0xFFFF))
)
"""What XML 1.0 forbids (its ``Char`` production), even as a character reference."""
_NAMED = {"\n": "\\n", "\t": "\\t", "\r": "\\r"}
ERROR_HANDLER = "jacob-escape"


def code_point_escape(char: str) -> str:
    r"""The visible escape of one character: ``\n``, ``\x1b``, ``\xff`` for the byte 0xFF that
    ``os.fsdecode`` turned into U+DCFF, ``\u202e``, ``\U000e0001``."""
    named = _NAMED.get(char)
    if named is not None:
        return named
    code = ord(char)
    if code < 0x80:
        return f"\\x{code:02x}"
    if 0xDC80 <= code <= 0xDCFF:  # surrogateescape of the raw byte code - 0xDC00
        return f"\\x{code - 0xDC00:02x}"
    if code <= 0xFFFF:
        return f"\\u{code:04x}"
    return f"\\U{code:08x}"


def _escaped(match: re.Match[str]) -> str:
    return code_point_escape(match.group())


def one_line(text: object) -> str:
    """``text`` on one line, every unsafe character a visible escape (human outputs)."""
    return _UNSAFE.sub(_escaped, str(text))


def plain(text: object) -> str:
    """Like :func:`one_line`, but newlines and tabs are kept (multi-line human text)."""
    return _UNSAFE_BUT_LINES.sub(_escaped, str(text))


def safe(text: object) -> str:
    """:func:`one_line` text escaped for rich markup (``[link=...]`` and ``[/]`` become literal)."""
    from rich.markup import escape

    return escape(one_line(text))


def unicode_text(text: str) -> str:
    r"""``text`` with every lone surrogate (a byte that is not UTF-8) as its visible escape
    (``\xff``): what JSON strings hold, so that they are Unicode and encode as UTF-8."""
    if text.isascii() or not _SURROGATE.search(text):
        return text
    return _SURROGATE.sub(_escaped, text)


def name_bytes(text: str) -> bytes:
    r"""The bytes a file name stands for: UTF-8, a byte that was not UTF-8 as itself (U+DCFF ->
    0xFF, as ``os.fsencode``), any other lone surrogate as its visible escape (``\ud800``)."""
    if not text.isascii() and _OTHER_SURROGATE.search(text):
        text = _OTHER_SURROGATE.sub(_escaped, text)
    return text.encode("utf-8", "surrogateescape")


def xml_text(text: object, *, lines: bool = False) -> str:
    """Human text for an XML attribute or element (``lines``: keep newlines and tabs), with
    what XML 1.0 forbids dropped (nothing is left to drop after the escaping; kept as a guard)."""
    shown = plain(text) if lines else one_line(text)
    return _XML_FORBIDDEN.sub("", shown)


def html_text(text: object) -> str:
    """:func:`one_line` text escaped for HTML content and quoted attribute values."""
    from html import escape

    return escape(one_line(text))


def is_unicode_stream(stream: IO[str] | Any) -> bool:
    """Whether ``stream`` encodes every character (UTF-8, -16, -32); True when it has no
    encoding (an in-memory buffer)."""
    encoding = getattr(stream, "encoding", None)
    if not encoding:
        return True
    try:
        return codecs.lookup(encoding).name.startswith("utf")
    except LookupError:
        return False


def _escape_handler(error: UnicodeError) -> tuple[str, int]:
    if not isinstance(error, UnicodeEncodeError):
        raise error
    bad = error.object[error.start : error.end]
    return "".join(code_point_escape(char) for char in bad), error.end


def register_error_handler() -> None:
    """Make :data:`ERROR_HANDLER` an encoding error handler (``codecs.register_error``)."""
    codecs.register_error(ERROR_HANDLER, _escape_handler)


def escape_unencodable(stream: IO[str] | Any) -> None:
    """Have ``stream`` escape (:func:`code_point_escape`) what its encoding cannot encode,
    instead of raising ``UnicodeEncodeError``; a no-op on streams that cannot be reconfigured."""
    reconfigure = getattr(stream, "reconfigure", None)
    if reconfigure is None or getattr(stream, "errors", None) == ERROR_HANDLER:
        return
    register_error_handler()
    try:
        reconfigure(errors=ERROR_HANDLER)
    except (ValueError, OSError):  # closed or detached: nothing will be written to it anyway
        return
