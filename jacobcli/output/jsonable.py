"""Turning results into strict JSON: numpy arrays to lists, NaN/inf to null with a flag.

``json.dumps`` would otherwise write ``NaN`` and ``Infinity``, which are not JSON. Strings follow
the JSON text policy of :mod:`jacobcli.output.text`: control, format and bidi characters, line
separators and noncharacters are ``\\uXXXX`` escapes (``\\u009b``), so names from robot files
round-trip exactly; a byte that is not UTF-8 (a lone surrogate) becomes the text ``\\xff``, so
the document is always valid UTF-8. On a stream that cannot encode every character (an ASCII
terminal) every non-ASCII character is escaped.

Documents are written incrementally (:func:`write_json`): objects and arrays of records are
written piece by piece, each piece encoded by ``json`` and escaped on its own, and an array
given as a :class:`JsonStream` is consumed while it is written, so a command with 10,000
configurations never holds its whole document, as Python objects or as one string. The text is
the same as ``json.dumps(..., indent=2)`` of the converted document (:func:`dumps_strict`).
"""

from __future__ import annotations

import dataclasses
import io
import json
import math
import re
from collections.abc import Iterable, Iterator, Mapping, Sequence
from enum import Enum
from pathlib import Path
from typing import IO, Any

from jacobcli.output.text import UNSAFE_RANGES, char_class, is_unicode_stream, unicode_text


def to_jsonable(value: Any, non_finite: list[str] | None = None, path: str = "$") -> Any:
    """Convert ``value`` to JSON-safe Python; record the paths of NaN/inf in ``non_finite``."""
    if isinstance(value, str):
        return unicode_text(value)
    if isinstance(value, bool) or value is None:
        return value
    if isinstance(value, int):
        return int(value)
    if isinstance(value, float):
        if math.isfinite(value):
            return value
        if non_finite is not None:
            non_finite.append(path)
        return None
    if isinstance(value, Enum):
        return to_jsonable(value.value, non_finite, path)
    if isinstance(value, Path):
        return str(value)
    if hasattr(value, "tolist") and hasattr(value, "dtype"):  # numpy arrays and scalars
        return to_jsonable(value.tolist(), non_finite, path)
    if isinstance(value, tuple) and hasattr(value, "_fields"):  # a NamedTuple record
        return {
            name: to_jsonable(item, non_finite, f"{path}.{name}")
            for name, item in zip(value._fields, value, strict=True)
        }
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {
            f.name: to_jsonable(getattr(value, f.name), non_finite, f"{path}.{f.name}")
            for f in dataclasses.fields(value)
        }
    if isinstance(value, Mapping):
        return {
            unicode_text(str(k)): to_jsonable(v, non_finite, f"{path}.{k}")
            for k, v in value.items()
        }
    if isinstance(value, JsonStream | JsonObjectStream):
        raise TypeError(f"a {type(value).__name__} at {path} can only be written by write_json")
    if isinstance(value, Sequence | set | frozenset):
        return [to_jsonable(v, non_finite, f"{path}[{i}]") for i, v in enumerate(value)]
    raise TypeError(f"cannot serialise {type(value).__name__} at {path}")


class JsonStream:
    """A JSON array whose items are produced while the document is written (once only).

    Items may be anything :func:`to_jsonable` converts; a generator that computes each
    configuration's record when asked keeps only one record alive at a time.
    """

    def __init__(self, items: Iterable[Any]) -> None:
        self._items: Iterator[Any] | None = iter(items)

    def __iter__(self) -> Iterator[Any]:
        if self._items is None:
            raise RuntimeError(f"a {type(self).__name__} can be written only once")
        items, self._items = self._items, None
        return items


class JsonObjectStream(JsonStream):
    """A JSON object whose ``(key, value)`` members are produced while it is written.

    A member is asked for only once the ones before it are written, so a summary that comes
    after a streamed array is computed after every item of the array.
    """


_TERMINAL_UNSAFE = char_class(
    tuple((max(low, 0x20), high) for low, high in UNSAFE_RANGES if high >= 0x20 and low != 0xD800)
)
"""Characters ``json.dumps`` leaves raw that the text policy escapes (DEL, C1 controls such as
the 8-bit CSI, bidi and other format characters, U+2028, noncharacters). They can only occur
inside strings, so escaping them keeps the document valid and the strings exact (and can be
done piece by piece); C0 controls (ESC...) are always escaped by ``json``, lone surrogates are
gone before (:func:`~jacobcli.output.text.unicode_text`)."""

_INDENT = "  "
_ENCODERS = {
    ascii_only: json.JSONEncoder(allow_nan=False, ensure_ascii=ascii_only, indent=2)
    for ascii_only in (False, True)
}
_STRING_ENCODERS = {
    False: json.encoder.encode_basestring,  # what the encoders use for str
    True: json.encoder.encode_basestring_ascii,
}


def _encode_scalar(value: Any, encode_string: Any) -> str | None:
    """The text the encoder gives a plain str, int, finite float, bool or None; else None."""
    kind = type(value)
    if kind is str:
        return encode_string(unicode_text(value))
    if kind is float:
        return float.__repr__(value) if math.isfinite(value) else None
    if kind is int:
        return int.__repr__(value)
    if value is None:
        return "null"
    if kind is bool:
        return "true" if value else "false"
    return None


def _json_escape(match: re.Match[str]) -> str:
    code = ord(match.group())
    if code <= 0xFFFF:
        return f"\\u{code:04x}"
    code -= 0x10000  # a UTF-16 surrogate pair, as JSON spells characters beyond the BMP
    return f"\\u{0xD800 + (code >> 10):04x}\\u{0xDC00 + (code & 0x3FF):04x}"


def _escape(text: str) -> str:
    return _TERMINAL_UNSAFE.sub(_json_escape, text)


def _is_container(value: Any) -> bool:
    """Written piece by piece: objects, streams, and arrays of objects (records)."""
    if isinstance(value, Mapping | JsonStream):
        return True
    if isinstance(value, tuple) and hasattr(value, "_fields"):  # a record, not an array
        return False
    return isinstance(value, list | tuple) and bool(value) and isinstance(value[0], Mapping)


class _Writer:
    """Writes one document to ``stream``, recording the paths of non-finite numbers."""

    def __init__(self, stream: IO[str]) -> None:
        self.write = stream.write
        ascii_only = not is_unicode_stream(stream)
        self._encoder = _ENCODERS[ascii_only]
        self._encode_string = _STRING_ENCODERS[ascii_only]
        self.non_finite: list[str] = []
        self._names: dict[str, str] = {}  # key -> its escaped text and ": " (records repeat keys)

    def value(self, value: Any, path: str, level: int) -> None:
        if isinstance(value, Mapping):
            self.members(((str(k), v) for k, v in value.items()), path, level)
        elif isinstance(value, JsonObjectStream):
            self.members(((str(k), v) for k, v in value), path, level)
        elif _is_container(value):
            self.items(value, path, level)
        else:
            text = self._encoder.encode(to_jsonable(value, self.non_finite, path))
            if "\n" in text:
                text = text.replace("\n", "\n" + _INDENT * level)
            self.write(_escape(text))

    def members(self, pairs: Iterable[tuple[str, Any]], path: str, level: int) -> None:
        inner = "\n" + _INDENT * (level + 1)
        names = self._names
        opened = False
        for key, value in pairs:
            name = names.get(key)
            if name is None:
                name = names[key] = _escape(self._encode_string(unicode_text(key))) + ": "
            head = ("," if opened else "{") + inner + name
            opened = True
            # the common case, written with its key at once
            text = _encode_scalar(value, self._encode_string)
            if text is None:
                self.write(head)
                self.value(value, f"{path}.{key}", level + 1)
            else:
                self.write(head + (_escape(text) if type(value) is str else text))
        self.write("\n" + _INDENT * level + "}" if opened else "{}")

    def items(self, values: Iterable[Any], path: str, level: int) -> None:
        inner = "\n" + _INDENT * (level + 1)
        count = 0
        for value in values:
            self.write(("," if count else "[") + inner)
            self.value(value, f"{path}[{count}]", level + 1)
            count += 1
        self.write("\n" + _INDENT * level + "]" if count else "[]")


def write_json(document: Mapping[str, Any], stream: IO[str]) -> None:
    """Write one JSON document and a newline to ``stream``, piece by piece.

    Non-finite numbers become null and their paths are listed in a last ``non_finite`` key
    (only when there are any). A failure while a :class:`JsonStream` is being produced leaves
    an incomplete document on ``stream``: the exit code says so.
    """
    writer = _Writer(stream)

    def members() -> Iterator[tuple[str, Any]]:
        yield from ((str(k), v) for k, v in document.items())
        if writer.non_finite:
            yield "non_finite", list(writer.non_finite)

    writer.members(members(), "$", 0)
    stream.write("\n")
    stream.flush()


def write_json_array(items: Sequence[Any], stream: IO[str]) -> None:
    """Write a top-level JSON array and a newline to ``stream`` (strings as :func:`write_json`).

    A top-level array has no room for a ``non_finite`` member: a NaN or infinity is an error.
    """
    writer = _Writer(stream)
    writer.items(items, "$", 0)
    if writer.non_finite:
        raise ValueError(f"non-finite numbers at {', '.join(writer.non_finite)}")
    stream.write("\n")
    stream.flush()


def dumps_strict(document: Mapping[str, Any]) -> str:
    """Serialise a JSON document; non-finite numbers become null, listed in ``non_finite``."""
    buffer = io.StringIO()
    write_json(document, buffer)
    return buffer.getvalue()[:-1]


def labelled_matrix(matrix: Any, rows: Sequence[str], cols: Sequence[str]) -> dict[str, Any]:
    """A matrix as ``{"rows": [...], "cols": [...], "data": row-major nested lists}``."""
    return {"rows": list(rows), "cols": list(cols), "data": matrix}
