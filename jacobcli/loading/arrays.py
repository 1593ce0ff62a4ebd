"""Reading ``.npy`` arrays and ``.npz`` archives, checking headers before trusting them.

``np.load`` trusts the header: a 128-byte file claiming shape ``(1e11, 2)`` makes it try to
allocate 1.6 TB, which reads as "jacob ran out of memory" rather than "this file is broken".
An ``.npz`` is a zip archive: each member's declared (uncompressed) size is checked against a
cap before a byte is inflated, and inflating stops at the cap whatever the header said, so a
zip bomb is refused in milliseconds. Only numeric arrays (integers, floats) are numbers:
booleans, complex numbers, strings, structured and object arrays are refused by
:func:`numeric`.
"""

from __future__ import annotations

import io
import math
import zipfile
from pathlib import Path

import numpy as np

NUMERIC_KINDS = "iuf"
"""numpy dtype kinds that hold numbers jacob accepts (signed, unsigned integers, floats)."""


def load_npy(data: bytes) -> np.ndarray:
    """The array in ``data`` (a ``.npy`` file's bytes, pickles refused).

    Raises:
        ValueError: Not a ``.npy`` file, or its header describes more data than follows it.
    """
    stream = io.BytesIO(data)
    version = np.lib.format.read_magic(stream)
    if version == (1, 0):
        shape, _, dtype = np.lib.format.read_array_header_1_0(stream)
    elif version == (2, 0):
        shape, _, dtype = np.lib.format.read_array_header_2_0(stream)
    else:
        shape = None  # later versions: np.load checks them itself
    if shape is not None:
        needed = math.prod(shape) * dtype.itemsize
        held = len(data) - stream.tell()
        if needed > held:
            raise ValueError(
                f"its header describes a {'x'.join(map(str, shape)) or 'scalar'} {dtype} array "
                f"({needed} bytes) but only {held} bytes follow it"
            )
    return np.load(io.BytesIO(data), allow_pickle=False)


def load_npz(path: Path, max_bytes: int) -> dict[str, np.ndarray]:
    """The arrays of the ``.npz`` archive at ``path``, name -> array (pickles refused).

    Raises:
        ValueError: Not a zip archive, a member that is not a ``.npy`` array, or members that
            declare or inflate to more than ``max_bytes`` in all.
    """
    try:
        archive = zipfile.ZipFile(path)
    except zipfile.BadZipFile as error:
        raise ValueError("not a .npz file (it is not a zip archive)") from error
    with archive:
        members = archive.infolist()
        declared = sum(member.file_size for member in members)
        if declared > max_bytes:
            raise ValueError(
                f"its members declare {declared} bytes once inflated, more than the "
                f"{max_bytes} allowed"
            )
        arrays: dict[str, np.ndarray] = {}
        left = max_bytes
        for member in members:
            if not member.filename.endswith(".npy"):
                raise ValueError(f"member '{member.filename}' is not a .npy array")
            try:
                with archive.open(member) as stream:
                    data = stream.read(left + 1)
            except (zipfile.BadZipFile, zipfile.LargeZipFile, NotImplementedError) as error:
                raise ValueError(f"member '{member.filename}': {error}") from error
            if len(data) > left:
                raise ValueError(
                    f"member '{member.filename}' inflates to more than its declared size "
                    f"({member.file_size} bytes)"
                )
            left -= len(data)
            arrays[member.filename[: -len(".npy")]] = load_npy(data)
        return arrays


def numeric(array: np.ndarray, name: str) -> np.ndarray:
    """``array`` as floats, if it holds plain numbers.

    Raises:
        ValueError: ``name`` holds booleans, complex numbers, strings, records or objects.
    """
    if array.dtype.kind not in NUMERIC_KINDS:
        kinds = {"b": "booleans", "c": "complex numbers", "U": "strings", "S": "bytes"}
        what = kinds.get(array.dtype.kind, f"{array.dtype} values")
        if array.dtype.names:
            what = f"records ({', '.join(array.dtype.names)})"
        raise ValueError(f"'{name}' holds {what}, not real numbers")
    return np.asarray(array, dtype=float)
