"""Putting a diagnosed convention mistake into words (``jacob compare``)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from jacobcli.kinematics.reference import ROW_LABELS

if TYPE_CHECKING:
    from jacobcli.commands.compare_columns import MimicColumn
    from jacobcli.commands.compare_diagnosis import Scored
    from jacobcli.commands.compare_layouts import Declared, RobotFacts

_REFERENCE_NAMES = {
    "local": "LOCAL",
    "world": "WORLD",
    "local-world-aligned": "LOCAL_WORLD_ALIGNED",
}
_ORDER_NAMES = {"pinocchio": "Pinocchio's joint order", "urdf": "URDF declaration order"}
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
    expected = declared.declared_map(len(mapping)) or ()
    moved = [
        f"column {k} is {facts.labels[j]}"
        for k, j in enumerate(mapping)
        if k >= len(expected) or expected[k] != j
    ]
    return "columns are permuted: " + "; ".join(moved)


def _joints(indices: Sequence[int], facts: RobotFacts) -> list[str]:
    """The joints of velocity indices, each once, in order."""
    return list(dict.fromkeys(facts.joint_of[j] for j in indices))


def _listing(names: Sequence[str]) -> str:
    return ", ".join(names)


def _number(value: float) -> str:
    return f"{value:g}"


def _fold(target: str, mimics: Sequence[MimicColumn]) -> str:
    """``J[:, target] + 1 * J[:, a] - 0.5 * J[:, b]``: a target's column with mimics folded in."""
    terms = [f"J[:, {target}]"]
    for m in mimics:
        sign = "-" if m.multiplier < 0 else "+"
        terms.append(f"{sign} {_number(abs(m.multiplier))} * J[:, {m.joint}]")
    return " ".join(terms)


def _missing_message(scored: Scored, declared: Declared, facts: RobotFacts) -> str:
    joints = _joints(scored.reading.missing, facts)
    if declared.named is not None:
        verb = "is" if len(joints) == 1 else "are"
        moves = "it moves" if len(joints) == 1 else "they move"
        return (
            f"{_listing(joints)} {verb} missing from your columns, yet {moves} "
            f"{declared.frame_name}: a joint dropped?"
        )
    count = len(scored.reading.column_map or ())
    return (
        f"{_listing(joints)}'s column is missing (your {count} columns are jacob's without it): "
        "a joint dropped?"
    )


def _extra_message(scored: Scored, declared: Declared) -> str:
    reading = scored.reading
    if declared.named is not None:
        clauses = [
            f"column {k} names {name}, a joint with no velocity in jacob's model"
            for k, name in zip(reading.extra_columns, reading.extra_names, strict=True)
        ]
        return "; ".join(clauses) + " (a fixed joint counted as movable?)"
    candidates = reading.fixed_candidates
    if len(candidates) == 1:
        hint = f"fixed joint {candidates[0]} counted as movable?"
    elif candidates:
        hint = f"one of the fixed joints {_listing(candidates)} counted as movable?"
    else:
        hint = "a fixed joint counted as movable?"
    at = reading.extra_columns[0]
    return f"column {at} has no joint in jacob's Jacobian (the others match without it): {hint}"


def _mimic_columns_message(scored: Scored, facts: RobotFacts) -> str:
    clauses = []
    for column, number in scored.reading.folded:
        mimic = facts.mimics[number]
        m = _number(mimic.multiplier)
        clauses.append(
            f"column {column} is mimic joint {mimic.joint}'s own column: fold it into its target "
            f"{mimic.target}'s column with multiplier {m} ({_fold(mimic.target, [mimic])})"
        )
    text = "; ".join(clauses) + "; jacob has one column per independent joint"
    layout = scored.reading.layout
    if layout in _ORDER_NAMES:
        text = f"one column per joint, mimic joints included ({_ORDER_NAMES[layout]}): " + text
    return text


def _sign_message(scored: Scored, facts: RobotFacts) -> str:
    joints = _joints(scored.flipped, facts)
    if len(joints) == 1:
        return (
            f"the column of {joints[0]} has its sign flipped: a flipped joint axis or joint "
            "direction convention"
        )
    return (
        f"the columns of {_listing(joints)} have their signs flipped: flipped joint axes or "
        "joint direction conventions"
    )


def _unfolded_message(scored: Scored, facts: RobotFacts) -> str:
    clauses = []
    for column, numbers in scored.left_out:
        mimics = [facts.mimics[k] for k in numbers]
        target = facts.labels[column]
        named = _listing([f"{m.joint} (multiplier {_number(m.multiplier)})" for m in mimics])
        folded = _fold(target, mimics)
        if len(mimics) == 1:
            clauses.append(
                f"mimic joint {named} is not folded into its target {target}'s column: "
                f"jacob's column is {folded}"
            )
        else:
            clauses.append(
                f"mimic joints {named} are not folded into their target {target}'s column: "
                f"jacob's column is {folded}"
            )
    return "; ".join(clauses)


def _rows_message(scored: Scored, declared: Declared) -> str:
    said = declared.rows_for(len(scored.rows)) or ()
    if declared.row_labels is None and len(said) == 6:
        actual = "[v, w]" if declared.rows == "wv" else "[w, v] (angular first)"
        return f"rows are {actual}, you declared {'[w, v]' if declared.rows == 'wv' else '[v, w]'}"
    actual_labels = [ROW_LABELS[(r + 3) % 6] for r in said]
    said_labels = [ROW_LABELS[r] for r in said]
    verb = "labelled them" if declared.row_labels is not None else "declared"
    return f"rows are [{_listing(actual_labels)}], you {verb} [{_listing(said_labels)}]"


def _columns(scored: Scored, declared: Declared, facts: RobotFacts) -> tuple[str, str] | None:
    """(kind, message) of the column layout mistake, if any."""
    h = scored.hypothesis
    if h.columns == "nq":
        return "nq-columns", (
            f"nq-sized columns: the matrix has one column per configuration coordinate "
            f"(nq = {facts.nq}; a continuous joint's cos/sin or a quaternion counted as columns), "
            f"jacob's one per velocity (nv = {len(facts.labels)}); J_user * dq/dv matches"
        )
    if h.columns == "permuted" and scored.column_map is not None:
        return "columns", _columns_message(scored.column_map, declared, facts)
    if h.columns == "missing":
        return "missing-column", _missing_message(scored, declared, facts)
    if h.columns == "extra":
        return "extra-column", _extra_message(scored, declared)
    if h.columns == "mimic":
        return "mimic-columns", _mimic_columns_message(scored, facts)
    return None


def describe(
    scored: Scored,
    declared: Declared,
    facts: RobotFacts,
    frame_twins: tuple[str, ...],
    offset_frames: tuple[str, ...],
) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(messages, kinds) for each mistake a hypothesis undoes; empty for the declared one."""
    h = scored.hypothesis
    found: list[tuple[str, str]] = []
    if h.transposed:
        found.append(
            ("transposed", "the matrix is transposed (one row per joint): jacob expects 6 x nv")
        )
    if h.swapped_rows:
        found.append(("row-order", _rows_message(scored, declared)))
    if h.scale is not None:
        found.append(("scale", _scale_message(*h.scale)))
    columns = _columns(scored, declared, facts)
    if columns is not None:
        found.append(columns)
    if h.sign:
        found.append(("sign", _sign_message(scored, facts)))
    if h.unfold:
        found.append(("mimic-unfolded", _unfolded_message(scored, facts)))
    if h.reference is not None:
        found.append(
            (
                "reference",
                f"matches {_REFERENCE_NAMES[h.reference.value]}, you declared "
                f"{_REFERENCE_NAMES[declared.reference.value]}",
            )
        )
    if h.frame is not None:
        names = " / ".join(frame_twins)
        found.append(("frame", f"matches frame {names}, not the declared {declared.frame_name}"))
    if h.offset and scored.offset is not None:
        where = direction(scored.offset)
        text = f"linear rows match a point {where} of the declared frame {declared.frame_name}"
        if offset_frames:
            text += (
                f" (where {' / '.join(offset_frames)} sits): are you using "
                f"{offset_frames[0]} instead of {declared.frame_name}?"
            )
        found.append(("offset", text))
    return tuple(m for _, m in found), tuple(k for k, _ in found)
