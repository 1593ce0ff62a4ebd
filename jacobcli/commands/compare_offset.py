"""A point offset from the declared frame (``jacob compare``): ``v_point = v_frame + w x r``.

``r`` is in the frame's axes (m); it is solved by least squares over every sample and column.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from jacobcli.commands.compare_columns import ColumnVariants
from jacobcli.kinematics.reference import Reference


def _arms(rotations: np.ndarray, reference: Reference, offset: np.ndarray) -> np.ndarray:
    """``S x 3``: the offset in the reference's axes (world axes in LWA, frame axes in LOCAL)."""
    if reference is Reference.LOCAL_WORLD_ALIGNED:
        return np.einsum("sij,j->si", rotations, offset)
    return np.broadcast_to(offset, (rotations.shape[0], 3))


def solve_offset(
    user: np.ndarray,
    base: np.ndarray,
    rotations: np.ndarray,
    reference: Reference,
    rows: Sequence[int],
) -> np.ndarray | None:
    """Least squares for r in ``v_user = v_frame + w x (axes r)`` over every sample and column.

    ``user`` is ``S x R x nv`` with jacob rows ``rows``; ``base`` ``S x 6 x nv``. None without
    linear rows.
    """
    linear = [k for k, r in enumerate(rows) if r < 3]
    if not linear:
        return None
    linear_rows = [rows[k] for k in linear]
    axes = (
        rotations
        if reference is Reference.LOCAL_WORLD_ALIGNED
        else np.broadcast_to(np.eye(3), rotations.shape)
    )
    angular = base[:, 3:6, :].transpose(0, 2, 1)  # S x nv x 3
    # blocks[s, j, :, i] = w_sj x (axes_s e_i): the linear velocity per unit of r_i
    blocks = np.cross(angular[:, :, None, :], axes.transpose(0, 2, 1)[:, None, :, :])
    blocks = blocks.transpose(0, 1, 3, 2)[:, :, linear_rows, :]
    rhs = (user[:, linear, :] - base[:, linear_rows, :]).transpose(0, 2, 1)
    solution, *_ = np.linalg.lstsq(blocks.reshape(-1, 3), rhs.reshape(-1), rcond=None)
    return np.asarray(solution, dtype=float)


def shifted_variants(
    variants: ColumnVariants, rotations: np.ndarray, reference: Reference, offset: np.ndarray
) -> ColumnVariants:
    """Every variant column moved to the point ``offset`` (frame axes, m) of the frame."""
    values = variants.values.copy()
    arms = _arms(rotations, reference, offset)
    angular = values[:, :, 3:6, :]
    values[:, :, 0:3, :] += np.cross(angular, arms[None, :, :, None], axisa=2, axisb=2, axisc=2)
    return variants._replace(values=values)
