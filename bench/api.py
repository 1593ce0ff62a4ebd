"""The Python API's Jacobian calls, per configuration, against Pinocchio's own call (issue 16).

Anchor: ``pin.computeFrameJacobian(model, data, q, frame_id, LOCAL_WORLD_ALIGNED)`` called from
Python on the same configurations. Targets: ``robot.jacobian(frame, q)`` in a loop at most 1.3x
the anchor; ``robot.jacobians(frame, Q)`` for an (n, nq) array at least 3x faster per
configuration than that loop. Rounds are interleaved (see ``common.per_call``).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from common import PANDA, PANDA_FRAME, TIAGO_DUAL, TIAGO_TOOL, Row, microseconds, per_call

import jacobcli

LOOP_TARGET = 1.3
BATCH_TARGET = 3.0


def run(repetitions: int, configurations: int) -> list[Row]:
    """Loop and batch rows for Panda's hand and Tiago dual's arm tool."""
    rows: list[Row] = []
    for label, path, frame in (
        ("Panda hand", PANDA, PANDA_FRAME),
        ("Tiago dual arm tool", TIAGO_DUAL, TIAGO_TOOL),
    ):
        rows.extend(_robot(label, path, frame, repetitions, configurations))
    return rows


def _robot(label: str, path: object, frame: str, repetitions: int, count: int) -> list[Row]:
    robot = jacobcli.load(str(path))
    qs = robot.random_configurations(count, seed=0)
    model, data, index = robot.model, robot.data, robot.frame(frame).frame_id
    lwa = pin.LOCAL_WORLD_ALIGNED
    batch = robot.jacobians(frame, qs)
    loop = np.array([robot.jacobian(frame, q) for q in qs])
    assert np.abs(batch - loop).max() <= 1e-10, "jacobians() disagrees with jacobian()"

    def anchor() -> None:
        for q in qs:
            pin.computeFrameJacobian(model, data, q, index, lwa)

    def api_loop() -> None:
        for q in qs:
            robot.jacobian(frame, q)

    def api_batch() -> None:
        robot.jacobians(frame, qs)

    medians = per_call(
        {"anchor": (anchor, 1), "loop": (api_loop, 1), "batch": (api_batch, 1)},
        max(repetitions, 5),
    )
    pinocchio, looped, batched = (medians[k] / count for k in ("anchor", "loop", "batch"))
    return [
        Row(f"{label}: pin.computeFrameJacobian per q (nv {robot.nv})", microseconds(pinocchio)),
        Row(
            f"{label}: robot.jacobian(frame, q) in a loop",
            microseconds(looped),
            anchor="computeFrameJacobian",
            ratio=looped / pinocchio,
            target=f"<= {LOOP_TARGET}x",
            ok=looped / pinocchio <= LOOP_TARGET,
        ),
        Row(
            f"{label}: robot.jacobians(frame, Q), {count} configurations, per q",
            microseconds(batched),
            anchor="the loop",
            ratio=batched / looped,
            target=f"<= {1 / BATCH_TARGET:.2f}x ({BATCH_TARGET:.0f}x faster)",
            ok=looped / batched >= BATCH_TARGET,
        ),
    ]
