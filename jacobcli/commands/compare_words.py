"""Putting a diagnosed convention mistake into words (``jacob compare``)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from jacobcli.commands.compare_diagnosis import Declared, RobotFacts, Scored

_REFERENCE_NAMES = {
    "local": "LOCAL",
    "world": "WORLD",
    "local-world-aligned": "LOCAL_WORLD_ALIGNED",
}
_SCALE_WHERE = {
    "all": "the whole matrix is",
    "angular-rows": "the angular rows are",
    "angular-columns": "the revolute/continuous joint columns are",
}


def _factor(value: float) -> str:
    if math.isclose(value, math.pi / 180.0):
        return "pi/180"
    return "180/pi"


def _scale_message(part: str, factor: float) -> str:
    why = {
        ("all", "pi/180"): "derivatives per degree of joint motion (angles in degrees?)",
        ("all", "180/pi"): "degrees where radians are expected",
        ("angular-rows", "pi/180"): "angular velocity per rad/s expressed in rad, joints in deg?",
        ("angular-rows", "180/pi"): "angular velocity in deg/s",
        ("angular-columns", "pi/180"): "revolute joint rates in deg/s",
        ("angular-columns", "180/pi"): "revolute joint rates in rad per degree",
    }[(part, _factor(factor))]
    return f"{_SCALE_WHERE[part]} scaled by {_factor(factor)}: {why}"


def direction(offset: np.ndarray) -> str:
    """``0.107 m along -z`` for an axis-aligned offset, else the vector in metres."""
    norm = float(np.linalg.norm(offset))
    axis = int(np.argmax(np.abs(offset)))
    if abs(abs(float(offset[axis])) - norm) <= 1e-3 * norm:
        sign = "+" if offset[axis] > 0 else "-"
        return f"{norm:.4g} m along {sign}{'xyz'[axis]}"
    return f"{norm:.4g} m at ({', '.join(f'{v:.4g}' for v in offset)})"


def _columns_message(mapping: tuple[int, ...], declared: Declared, facts: RobotFacts) -> str:
    if list(mapping) == list(facts.urdf_order[: len(mapping)]):
        return (
            "columns are in URDF declaration order, not Pinocchio's (jacob's order is "
            + ", ".join(facts.labels)
            + ")"
        )
    expected = declared.columns_for(len(mapping)) or []
    moved = [
        f"column {k} is {facts.labels[j]}"
        for k, j in enumerate(mapping)
        if k >= len(expected) or expected[k] != j
    ]
    return "columns are permuted: " + "; ".join(moved)


def describe(
    scored: Scored,
    declared: Declared,
    facts: RobotFacts,
    frame_twins: tuple[str, ...],
    offset_frames: tuple[str, ...],
) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(messages, kinds) for each mistake a hypothesis undoes; empty for the declared one."""
    h = scored.hypothesis
    messages: list[str] = []
    kinds: list[str] = []
    if h.transposed:
        kinds.append("transposed")
        messages.append("the matrix is transposed (one row per joint): jacob expects 6 x nv")
    if h.swapped_rows:
        kinds.append("row-order")
        actual = "[v, w]" if declared.rows == "wv" else "[w, v] (angular first)"
        said = "[w, v]" if declared.rows == "wv" else "[v, w]"
        messages.append(f"rows are {actual}, you declared {said}")
    if h.scale is not None:
        kinds.append("scale")
        messages.append(_scale_message(*h.scale))
    if h.columns == "nq":
        kinds.append("nq-columns")
        messages.append(
            f"nq-sized columns: the matrix has one column per configuration coordinate "
            f"(nq = {facts.nq}; a continuous joint's cos/sin or a quaternion counted as columns), "
            f"jacob's one per velocity (nv = {len(facts.labels)}); J_user * dq/dv matches"
        )
    elif h.columns == "permuted" and scored.column_map is not None:
        kinds.append("columns")
        messages.append(_columns_message(scored.column_map, declared, facts))
    if h.reference is not None:
        kinds.append("reference")
        messages.append(
            f"matches {_REFERENCE_NAMES[h.reference.value]}, you declared "
            f"{_REFERENCE_NAMES[declared.reference.value]}"
        )
    if h.frame is not None:
        kinds.append("frame")
        names = " / ".join(frame_twins)
        messages.append(f"matches frame {names}, not the declared {declared.frame_name}")
    if h.offset and scored.offset is not None:
        kinds.append("offset")
        where = direction(scored.offset)
        text = f"linear rows match a point {where} of the declared frame {declared.frame_name}"
        if offset_frames:
            text += (
                f" (where {' / '.join(offset_frames)} sits): are you using "
                f"{offset_frames[0]} instead of {declared.frame_name}?"
            )
        messages.append(text)
    return tuple(messages), tuple(kinds)
