"""Reading the input bytes: a file path or ``-`` for standard input, with a size cap."""

from __future__ import annotations

import hashlib
import sys
from pathlib import Path
from typing import NamedTuple

from jacobcli.errors import InputError, ResourceLimitError


class SourceBytes(NamedTuple):
    """Raw input: its bytes, the name to show in messages, and its path (None for stdin)."""

    data: bytes
    display_name: str
    path: Path | None

    @property
    def sha256(self) -> str:
        """Hex SHA-256 of the raw input bytes."""
        return hashlib.sha256(self.data).hexdigest()


def read_source(location: str, max_bytes: int) -> SourceBytes:
    """Read ``location`` (a path, or ``-`` for stdin) refusing more than ``max_bytes``."""
    if location == "-":
        data = sys.stdin.buffer.read(max_bytes + 1)
        return _checked(data, "<stdin>", None, max_bytes)
    path = Path(location)
    if not path.exists():
        raise InputError("no such file", file=location)
    if path.is_dir():
        raise InputError("is a directory, not a robot description", file=location)
    try:
        with path.open("rb") as handle:
            data = handle.read(max_bytes + 1)
    except OSError as error:
        raise InputError(f"cannot read: {error.strerror or error}", file=location) from error
    return _checked(data, location, path, max_bytes)


def _checked(data: bytes, display: str, path: Path | None, max_bytes: int) -> SourceBytes:
    if len(data) > max_bytes:
        raise ResourceLimitError(
            "max_bytes", f"input is larger than {max_bytes} bytes", file=display
        )
    return SourceBytes(data=data, display_name=display, path=path)
