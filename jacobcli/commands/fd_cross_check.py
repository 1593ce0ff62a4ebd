"""The ``--cross-parser`` part of ``jacob fd-check``: yourdfpy's placements and FD Jacobians.

At each configuration: the frame placement from yourdfpy against Pinocchio's (position error
in m, orientation error ``|log3(R_pinᵀ R_yourdfpy)|`` in rad, both judged against ``atol``),
and the finite-difference Jacobian built from yourdfpy's forward kinematics against the
analytic Jacobian (``atol + rtol max|J|``), on the columns yourdfpy models.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, NamedTuple, cast

import numpy as np
import pinocchio as pin

from jacobcli.kinematics.cross_parser import (
    CrossChain,
    CrossParserUnsupported,
    second_parser,
)
from jacobcli.kinematics.fd_kernel import fd_block_from_placed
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


_IN_PLACE: list[tuple[Robot, float, frozenset[int], dict[int, int]]] = []


def in_place_steps(robot: Robot, eps: float) -> tuple[frozenset[int], dict[int, int]]:
    """The one-coordinate joints ``pin.integrate`` steps in place, once per robot and step.

    Returns the q indices compared (every joint with one coordinate) and ``column -> q index``
    of each one-coordinate joint (revolute, prismatic) whose ``pin.integrate(q, ±eps e_c)`` is
    ``q[idx] ± eps`` there and ``q`` at every other compared index, checked against
    ``pin.integrate`` at the neutral configuration and at one away from it. The last two
    robots are kept (``jacob check`` asks for every frame of a file).
    """
    for known, step, checked, found in _IN_PLACE:
        if known is robot and step == eps:
            return checked, found
    read = np.array(sorted(joint.idx_q for joint in robot.joints if joint.nq == 1), dtype=int)
    model, nv = robot.model, robot.nv
    neutral = pin.neutral(model)
    tests = (neutral, pin.integrate(model, neutral, np.full(nv, 0.3)))
    found = {}
    for joint in robot.joints:
        if not (joint.nq == 1 and joint.nv == 1):
            continue
        exact = True
        for q in tests:
            for sign in (1.0, -1.0):
                delta = np.zeros(nv)
                delta[joint.idx_v] = sign * eps
                expected = q.copy()
                expected[joint.idx_q] = q[joint.idx_q] + sign * eps
                stepped = np.asarray(pin.integrate(model, q, delta))
                exact = exact and np.array_equal(stepped[read], expected[read])
        if exact:
            found[joint.idx_v] = joint.idx_q
    checked = frozenset(int(index) for index in read)
    _IN_PLACE.insert(0, (robot, eps, checked, found))
    del _IN_PLACE[2:]
    return checked, found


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
        self._euclidean = self._euclidean_columns()
        self.position = ScalarWorstTracker(atol, 0.0)
        self.orientation = ScalarWorstTracker(atol, 0.0)
        self.jacobian = WorstCaseAccumulator(robot.nv)

    def _euclidean_columns(self) -> dict[int, int]:
        """``column -> q index`` of the compared columns that can be stepped in place.

        The second parser reads only its chain's joint values; when none is a continuous
        joint's (cos, sin) pair (``pin.integrate`` renormalises those) and each is one that
        :func:`in_place_steps` checked, a column it lists reads ``q[idx] ± eps`` there.
        """
        chain = self.chain
        if chain is None or any(value.continuous for value in chain.values):
            return {}
        checked, found = in_place_steps(self.robot, self.eps)
        if not all(value.idx_q in checked for value in chain.values):
            return {}
        return {column: index for column, index in found.items() if column in chain.columns}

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
        self.add_all([(label, q, jacobian)])

    def add_all(self, checks: Sequence[tuple[str, np.ndarray, np.ndarray]]) -> None:
        """:meth:`add` each ``(label, q, jacobian)`` in order, yourdfpy's placements (and the
        configurations of their finite differences) computed together."""
        chain = self.chain
        if chain is None or not checks:
            return
        pinned = [
            self._pin_placements(q, chain.anchor_frame_id, self.frame.frame_id)
            for _, q, _ in checks
        ]
        per_check = 1 + 2 * chain.columns.size
        configurations = np.concatenate([self._perturbed(q) for _, q, _ in checks])
        anchors_p = np.repeat([anchor[0] for anchor, _ in pinned], per_check, axis=0)
        anchors_r = np.repeat([anchor[1] for anchor, _ in pinned], per_check, axis=0)
        # an (n, nq) array is the sequence of its rows
        transforms = self.second.relative_placements(chain, cast(Any, configurations))
        positions = anchors_p + np.matmul(anchors_r, transforms[:, :3, 3:])[:, :, 0]
        rotations = np.matmul(anchors_r, transforms[:, :3, :3])
        for index, ((label, _, jacobian), (_, (p_pin, r_pin))) in enumerate(
            zip(checks, pinned, strict=True)
        ):
            rows = slice(index * per_check, (index + 1) * per_check)
            self._judge(label, jacobian, p_pin, r_pin, positions[rows], rotations[rows])

    def _perturbed(self, q: np.ndarray) -> np.ndarray:
        """``q``, then ``pin.integrate(q, +eps e_c)`` and ``pin.integrate(q, -eps e_c)`` for each
        compared column ``c`` (as :func:`fd_block_from_placed` takes them), as the second parser
        reads them: stepped in place where :meth:`_euclidean_columns` allows it."""
        columns = self.chain.columns if self.chain is not None else np.zeros(0, dtype=int)
        rows = np.repeat(np.asarray(q, dtype=float)[None], 1 + 2 * columns.size, axis=0)
        model, step = self.robot.model, np.zeros(self.robot.nv)
        for i, column in enumerate(columns):
            index = self._euclidean.get(int(column))
            for row, sign in ((1 + 2 * i, 1.0), (2 + 2 * i, -1.0)):
                if index is not None:
                    rows[row, index] = q[index] + sign * self.eps
                else:
                    step[column] = sign * self.eps
                    rows[row] = pin.integrate(model, q, step)
                    step[column] = 0.0
        return rows

    def _judge(
        self,
        label: str,
        jacobian: np.ndarray,
        p_pin: np.ndarray,
        r_pin: np.ndarray,
        positions: np.ndarray,
        rotations: np.ndarray,
    ) -> None:
        """Record one configuration: placements, then the finite-difference block."""
        chain = self.chain
        assert chain is not None
        self.position.add(label, float(np.linalg.norm(positions[0] - p_pin)))
        self.orientation.add(label, float(np.linalg.norm(pin.log3(r_pin.T @ rotations[0]))))
        if not chain.columns.size:
            return
        fd = fd_block_from_placed(positions, rotations, self.reference, self.eps)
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
