"""The ``--cross-parser`` part of ``jacob fd-check``: yourdfpy's placements and FD Jacobians.

At each configuration: the frame placement from yourdfpy against Pinocchio's (position error
in m, orientation error ``|log3(R_pinᵀ R_yourdfpy)|`` in rad, both judged against ``atol``),
and the finite-difference Jacobian built from yourdfpy's forward kinematics against the
analytic Jacobian (``atol + rtol max|J|``), on the columns yourdfpy models.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from jacobcli.kinematics.cross_parser import (
    CrossChain,
    CrossParserUnsupported,
    second_parser,
)
from jacobcli.kinematics.fd_kernel import fd_block_from_batch
from jacobcli.kinematics.finite import require_finite
from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import FrameRef, Robot
from jacobcli.numerics.finite_difference import (
    ScalarWorst,
    ScalarWorstTracker,
    WorstCase,
    WorstCaseAccumulator,
    allowed_error,
    error_stats,
)


class CrossParserSummary(NamedTuple):
    """What the second parser agreed with, over every configuration.

    ``compared_columns`` are velocity indices; ``skipped`` lists what yourdfpy cannot model.
    ``unsupported`` is set (and nothing compared) when the frame has no URDF link.
    """

    parser: str
    frame_link: str | None
    anchor_link: str | None
    mimic_followed: bool
    compared_columns: tuple[int, ...]
    skipped: tuple[str, ...]
    position: ScalarWorst | None
    orientation: ScalarWorst | None
    jacobian: WorstCase | None
    unsupported: str | None = None

    @property
    def passed(self) -> bool:
        """True when placements and FD Jacobians agreed everywhere (or nothing was compared)."""
        parts = [self.position, self.orientation]
        ok = all(p is None or p.passed for p in parts)
        return ok and (self.jacobian is None or self.jacobian.failures == 0)


class CrossParserTracker:
    """Accumulate the cross-check over configurations (worst cases only)."""

    def __init__(
        self,
        robot: Robot,
        frame: FrameRef,
        reference: Reference,
        eps: float,
        atol: float,
        rtol: float,
    ) -> None:
        self.robot = robot
        self.frame = frame
        self.reference = reference
        self.eps, self.atol, self.rtol = eps, atol, rtol
        self.second = second_parser(robot)  # one per robot, for all its frames
        self.unsupported: str | None = None
        self.chain: CrossChain | None
        try:
            self.chain = self.second.chain(frame)
        except CrossParserUnsupported as error:
            self.unsupported = error.message
            self.chain = None
        self.position = ScalarWorstTracker(atol, 0.0)
        self.orientation = ScalarWorstTracker(atol, 0.0)
        self.jacobian = WorstCaseAccumulator(robot.nv)

    def _pin_placements(
        self, q: np.ndarray, *frame_ids: int
    ) -> list[tuple[np.ndarray, np.ndarray]]:
        """Pinocchio's world (position, rotation) of each frame at q (one forward kinematics)."""
        model, data = self.robot.model, self.robot.data
        pin.forwardKinematics(model, data, q)
        placed = []
        for frame_id in frame_ids:
            placement = pin.updateFramePlacement(model, data, frame_id)
            require_finite(self.robot, placement, "placement", frame=self.frame.name, q=q)
            placed.append((placement.translation.copy(), placement.rotation.copy()))
        return placed

    def add(self, label: str, q: np.ndarray, jacobian: np.ndarray) -> None:
        """Compare at ``q``; ``jacobian`` is the 6 x nv analytic Jacobian under test."""
        chain = self.chain
        if chain is None:
            return
        anchor, (p_pin, r_pin) = self._pin_placements(q, chain.anchor_frame_id, self.frame.frame_id)
        placed: list[tuple[np.ndarray, np.ndarray]] = []

        def placements(configurations: Sequence[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
            placed.append(self.second.placements(chain, configurations, anchor))
            return placed[-1]  # the first configuration is q itself

        fd = None
        if chain.columns.size:
            model = self.robot.model
            fd = fd_block_from_batch(
                placements,
                lambda qq, v: pin.integrate(model, qq, v),
                q,
                chain.columns,
                self.robot.nv,
                self.reference,
                self.eps,
            )
        positions, rotations = placed[0] if placed else placements([q])
        p_second, r_second = positions[0], rotations[0]
        self.position.add(label, float(np.linalg.norm(p_second - p_pin)))
        self.orientation.add(label, float(np.linalg.norm(pin.log3(r_pin.T @ r_second))))
        if fd is None:
            return
        block = jacobian[:, chain.columns]
        stats = error_stats(block, fd)
        allowed = allowed_error(self.atol, self.rtol, float(np.abs(block).max(initial=0.0)))
        self.jacobian.add(label, stats, allowed, chain.columns)

    def result(self) -> CrossParserSummary:
        """Freeze the cross-check."""
        chain = self.chain
        if chain is None:
            return CrossParserSummary(
                parser="yourdfpy",
                frame_link=None,
                anchor_link=None,
                mimic_followed=self.second.mimic_followed,
                compared_columns=(),
                skipped=(),
                position=None,
                orientation=None,
                jacobian=None,
                unsupported=self.unsupported,
            )
        return CrossParserSummary(
            parser="yourdfpy",
            frame_link=chain.frame_link,
            anchor_link=chain.anchor_link,
            mimic_followed=self.second.mimic_followed,
            compared_columns=tuple(int(c) for c in chain.columns),
            skipped=chain.skipped,
            position=self.position.result(),
            orientation=self.orientation.result(),
            jacobian=self.jacobian.result() if chain.columns.size else None,
        )
