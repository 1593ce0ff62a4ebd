"""Per-configuration cost of the finite-difference check, in process, against its anchors.

Anchors: Pinocchio's ``computeFrameJacobian`` called from Python (C++ speed plus the binding)
and a naive Python loop (every column, ``pin.integrate``, full forward kinematics, ``log3``).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from common import PANDA, PANDA_FRAME, TIAGO_DUAL, TIAGO_TOOL, Row, microseconds, per_call

from jacobcli.kinematics.configuration import random_configuration, sampling_plan
from jacobcli.kinematics.fd_frames import FramesFiniteDifference
from jacobcli.kinematics.fd_kernel import FrameFiniteDifference
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot

LWA = Reference.LOCAL_WORLD_ALIGNED
LWA_PIN = pin.LOCAL_WORLD_ALIGNED
EPS = 1e-5
TARGET_PANDA = 90e-6
TARGET_TIAGO_TOOL = 300e-6
TARGET_TIAGO_ALL = 10e-3


def naive_fd_jacobian(model: object, data: object, frame_id: int, q: np.ndarray) -> np.ndarray:
    """The straightforward loop: every column, two full forward kinematics each."""
    jacobian = np.zeros((6, model.nv))
    pin.forwardKinematics(model, data, q)
    base = pin.updateFramePlacement(model, data, frame_id).copy()
    r0 = base.rotation
    for column in range(model.nv):
        step = np.zeros(model.nv)
        step[column] = EPS
        pin.forwardKinematics(model, data, pin.integrate(model, q, step))
        plus = pin.updateFramePlacement(model, data, frame_id).copy()
        pin.forwardKinematics(model, data, pin.integrate(model, q, -step))
        minus = pin.updateFramePlacement(model, data, frame_id).copy()
        v = r0.T @ (plus.translation - minus.translation)
        w = pin.log3(r0.T @ plus.rotation) - pin.log3(r0.T @ minus.rotation)
        jacobian[:3, column] = r0 @ v / (2 * EPS)
        jacobian[3:, column] = r0 @ w / (2 * EPS)
    return jacobian


def _configurations(robot: object, count: int) -> list[np.ndarray]:
    rng = np.random.default_rng(0)
    plan = sampling_plan(robot)
    return [random_configuration(robot, rng, plan) for _ in range(count)]


class _Cycle:
    """Call ``function(q)`` on the next configuration each time (one configuration per call)."""

    def __init__(self, function, configurations):
        self.function, self.configurations, self.index = function, configurations, 0

    def __call__(self) -> object:
        self.index = (self.index + 1) % len(self.configurations)
        return self.function(self.configurations[self.index])


def _assert_outside_support_zero(robot, frame, kernel, configurations) -> None:
    outside = np.setdiff1d(np.arange(robot.nv), kernel.columns)
    for q in configurations[:20]:
        analytic = robot.frame_jacobian(q, frame, LWA)
        assert not analytic[:, outside].any(), "a column outside the support is not exactly zero"
        error = np.abs(analytic[:, kernel.columns] - kernel.block(q, LWA, EPS)).max()
        assert error < 1e-6, f"finite differences disagree with the Jacobian by {error}"


def run(repetitions: int, calls: int) -> list[Row]:
    """Per-configuration medians for Panda's hand, Tiago dual's tool and all Tiago's frames."""
    return [
        *_one_frame("Panda hand", PANDA, PANDA_FRAME, TARGET_PANDA, repetitions, calls),
        *_one_frame(
            "Tiago dual arm tool", TIAGO_DUAL, TIAGO_TOOL, TARGET_TIAGO_TOOL, repetitions, calls
        ),
        *_every_frame(repetitions, max(calls // 50, 1)),
    ]


def _one_frame(
    label: str, path: object, frame_name: str, target: float, repetitions: int, calls: int
) -> list[Row]:
    robot = load_robot(LoadOptions(location=str(path)))
    frame = robot.frame(frame_name)
    model, data, index = robot.model, robot.data, frame.frame_id
    configurations = _configurations(robot, max(calls, 2))
    kernel = FrameFiniteDifference(robot, frame)
    _assert_outside_support_zero(robot, frame, kernel, configurations)

    def jacobian(q: np.ndarray) -> object:
        return pin.computeFrameJacobian(model, data, q, index, LWA_PIN)

    def naive(q: np.ndarray) -> object:
        return naive_fd_jacobian(model, data, index, q)

    def jacob(q: np.ndarray) -> object:
        return kernel.block(q, LWA, EPS)

    medians = per_call(
        {
            "jacobian": (_Cycle(jacobian, configurations), calls * 10),
            "naive": (_Cycle(naive, configurations), max(calls // 4, 1)),
            "jacob": (_Cycle(jacob, configurations), calls),
        },
        repetitions,
    )
    slow, fast = medians["naive"], medians["jacob"]
    shape = f"nv {robot.nv}, {kernel.columns.size} support columns, others exactly 0"
    return [
        Row(f"{label}: computeFrameJacobian (Python call)", microseconds(medians["jacobian"])),
        Row(f"{label}: naive Python FD loop, all {robot.nv} columns", microseconds(slow)),
        Row(
            f"{label}: jacob FD ({shape})",
            microseconds(fast),
            anchor="naive loop",
            ratio=fast / slow,
            target=f"<= {microseconds(target)}",
            ok=fast <= target,
        ),
    ]


def _every_frame(repetitions: int, calls: int) -> list[Row]:
    robot = load_robot(LoadOptions(location=str(TIAGO_DUAL)))
    frames = [robot.frame_at(i) for i in range(1, robot.model.nframes)]
    kernels = [FrameFiniteDifference(robot, frame) for frame in frames]
    together = FramesFiniteDifference(robot, frames)
    configurations = _configurations(robot, max(calls, 2))

    def frame_by_frame(q: np.ndarray) -> None:
        for kernel in kernels:
            kernel.block(q, LWA, EPS)

    medians = per_call(
        {
            "frame by frame": (_Cycle(frame_by_frame, configurations), calls),
            "together": (_Cycle(lambda q: together.blocks(q, LWA, EPS), configurations), calls),
        },
        repetitions,
    )
    slow, fast = medians["frame by frame"], medians["together"]
    return [
        Row(
            f"Tiago dual: every frame ({len(frames)}), one kernel per frame",
            f"{slow * 1e3:.2f} ms",
        ),
        Row(
            "Tiago dual: every frame, one perturbation per column for all (FramesFiniteDifference)",
            f"{fast * 1e3:.2f} ms",
            anchor="per frame",
            ratio=fast / slow,
            target=f"<= {TARGET_TIAGO_ALL * 1e3:.0f} ms",
            ok=fast <= TARGET_TIAGO_ALL,
        ),
    ]
