"""Turning results into strict JSON: numpy arrays to lists, NaN/inf to null with a flag.

``json.dumps`` would otherwise write ``NaN`` and ``Infinity``, which are not JSON. Characters a
terminal would act on are escaped (``\\u009b``), so names from robot files round-trip exactly.
"""

from __future__ import annotations

import dataclasses
import json
import math
import re
from collections.abc import Mapping, Sequence
from enum import Enum
from pathlib import Path
from typing import IO, Any


def to_jsonable(value: Any, non_finite: list[str] | None = None, path: str = "$") -> Any:
    """Convert ``value`` to JSON-safe Python; record the paths of NaN/inf in ``non_finite``."""
    if isinstance(value, bool) or value is None or isinstance(value, str):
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
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {
            f.name: to_jsonable(getattr(value, f.name), non_finite, f"{path}.{f.name}")
            for f in dataclasses.fields(value)
        }
    if isinstance(value, Mapping):
        return {str(k): to_jsonable(v, non_finite, f"{path}.{k}") for k, v in value.items()}
    if isinstance(value, Sequence | set | frozenset):
        return [to_jsonable(v, non_finite, f"{path}[{i}]") for i, v in enumerate(value)]
    raise TypeError(f"cannot serialise {type(value).__name__} at {path}")


def dumps_strict(document: Mapping[str, Any]) -> str:
    """Serialise a JSON document; non-finite numbers become null, listed in ``non_finite``."""
    non_finite: list[str] = []
    safe = to_jsonable(document, non_finite)
    if non_finite:
        safe["non_finite"] = non_finite
    text = json.dumps(safe, allow_nan=False, ensure_ascii=False, indent=2)
    return _TERMINAL_UNSAFE.sub(lambda match: f"\\u{ord(match.group()):04x}", text)


_TERMINAL_UNSAFE = re.compile(r"[\x7f-\x9f\u200b-\u200f\u202a-\u202e\u2066-\u2069]")
"""Characters ``json.dumps`` leaves raw that a terminal acts on (DEL, C1 controls such as the
8-bit CSI, bidi overrides). They can only occur inside strings, so escaping them keeps the
document valid and the strings exact; C0 controls (ESC...) are always escaped by ``json``."""


def write_json(document: Mapping[str, Any], stream: IO[str]) -> None:
    """Write one JSON document and a newline to ``stream``."""
    stream.write(dumps_strict(document))
    stream.write("\n")
    stream.flush()


def labelled_matrix(matrix: Any, rows: Sequence[str], cols: Sequence[str]) -> dict[str, Any]:
    """A matrix as ``{"rows": [...], "cols": [...], "data": row-major nested lists}``."""
    return {"rows": list(rows), "cols": list(cols), "data": matrix}
