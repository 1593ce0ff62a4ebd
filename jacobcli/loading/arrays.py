"""Reading ``.npy`` arrays from bytes, checking the header against what the file holds.

``np.load`` trusts the header: a 128-byte file claiming shape ``(1e11, 2)`` makes it try to
allocate 1.6 TB, which reads as "jacob ran out of memory" rather than "this file is broken".
"""

from __future__ import annotations

import io
import math

import numpy as np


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
