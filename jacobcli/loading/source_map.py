"""Where a line of the checked URDF was written: for xacro, the source file and line.

Findings and errors locate elements by their line in the text jacob checked. For a plain URDF
that is the input file's own line; for xacro it is a line of the expanded text, which exists in
no file. :class:`SourceMap` turns such a line into the file and line that define the element
(from the origins the xacro child recorded), or into the input file with no line when the
element's origin is unknown: never a line that is not there.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from types import MappingProxyType
from typing import Any, NamedTuple

from jacobcli.loading.packages import display_path


class SourceMap(NamedTuple):
    """Expanded-text line -> ``(file, line)`` in the sources; ``top`` is the input's name."""

    top: str
    lines: Mapping[int, tuple[str, int]] = MappingProxyType({})

    def locate(self, line: int | None) -> tuple[str, int | None]:
        """The source file and line of expanded line ``line`` (``(top, None)`` if unknown)."""
        if line is None:
            return self.top, None
        return self.lines.get(line, (self.top, None))


def build_source_map(
    root: Any,
    files: Sequence[str],
    origins: Sequence[tuple[int, int] | None],
    top: str,
    top_path: Path | None,
) -> SourceMap:
    """Pair the parsed expanded document's elements with their recorded origins.

    ``root`` is the strictly parsed ``<robot>`` of the expanded text; its elements, in document
    order, are the ones the xacro child recorded ``origins`` for. When the counts differ the
    pairing is unsafe and every line maps to ``top`` with no line. The first element starting
    on an expanded line decides that line.
    """
    elements = list(root.iter())
    if len(elements) != len(origins):
        return SourceMap(top)
    top_real = os.path.realpath(top_path) if top_path is not None else None
    shown = [top if os.path.realpath(f) == top_real else display_path(f) for f in files]
    lines: dict[int, tuple[str, int]] = {}
    decided: set[int] = set()
    for element, origin in zip(elements, origins, strict=True):
        line = element.sourceline
        if line is None or line in decided:
            continue
        decided.add(line)
        if origin is not None and 0 <= origin[0] < len(shown):
            lines[line] = (shown[origin[0]], origin[1])
    return SourceMap(top, MappingProxyType(lines))
