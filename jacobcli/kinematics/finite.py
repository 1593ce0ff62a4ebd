"""The finiteness seam: kinematics that overflow double precision stop here, with a cause.

A URDF whose numbers are each finite can still overflow once they are composed (origins of
``1e308`` along a chain, a ``DBL_MAX`` origin moved by a joint): Pinocchio then returns
infinite or NaN placements and Jacobians, which LAPACK refuses ("SVD did not converge") and
which no verdict may compare. Every placement, Jacobian and gravity torque the facade
computes goes through :func:`require_finite`, which raises
:class:`~jacobcli.errors.NonFiniteKinematicsError` naming the frame, the configuration and
the first joint whose world placement overflows.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from jacobcli.errors import NonFiniteKinematicsError

if TYPE_CHECKING:
    from jacobcli.kinematics.robot import Robot


def is_finite(values: Any) -> bool:
    """Whether every number of ``values`` (an array, an SE3's matrix, a float) is finite."""
    array = np.asarray(getattr(values, "homogeneous", values), dtype=float)
    return bool(np.isfinite(array).all())


def require_finite(
    robot: Robot, values: Any, quantity: str, *, frame: str | None = None, q: Any = None
) -> None:
    """Raise :class:`NonFiniteKinematicsError` unless every number of ``values`` is finite.

    Args:
        robot: the robot the values were computed on (its file and joints name the cause).
        values: the result (an array or a ``pin.SE3``).
        quantity: what it is, e.g. ``"Jacobian"``, ``"placement"``, ``"gravity torque"``.
        frame: the frame the result is about.
        q: the configuration it was computed at.
    """
    if is_finite(values):
        return
    raise non_finite_error(robot, quantity, frame=frame, q=q)


def non_finite_error(
    robot: Robot, quantity: str, *, frame: str | None = None, q: Any = None
) -> NonFiniteKinematicsError:
    """The error for a non-finite ``quantity``, its cause found by :func:`overflowing_joint`."""
    configuration = _shown(q)
    joint, detail = overflowing_joint(robot, q)
    if quantity == "gravity torque" and not detail.startswith("the world placement"):
        joint, detail = heaviest_body(robot)
    return NonFiniteKinematicsError(
        quantity,
        frame=frame,
        joint=joint,
        configuration=configuration,
        detail=detail,
        file=robot.description.display_name,
    )


def overflowing_joint(robot: Robot, q: Any) -> tuple[str | None, str]:
    """The first joint (root first) whose world placement at ``q`` is not finite, and why.

    Without a configuration (or when every joint placement is finite: the overflow is in a
    product of finite values, such as a Jacobian column ``w x (p_frame - p_joint)``), the joint
    whose origin is farthest from its parent is named instead.
    """
    import pinocchio as pin

    model = robot.model
    if q is not None and np.shape(q) == (robot.nq,) and np.isfinite(np.asarray(q, float)).all():
        data = model.createData()
        pin.forwardKinematics(model, data, np.asarray(q, dtype=float))
        for joint_id in range(1, model.njoints):
            if not is_finite(data.oMi[joint_id]):
                name = str(model.names[joint_id])
                return name, (
                    f"the world placement of joint '{name}' overflows double precision (its "
                    f"origin xyz is {_xyz(model, joint_id)}); the model's numbers are too large "
                    "to compose"
                )
    extents = [
        (float(np.abs(model.jointPlacements[j].translation).max()), j)
        for j in range(1, model.njoints)
    ]
    if not extents:
        return None, "the model's numbers overflow double precision"
    _, joint_id = max(extents)
    name = str(model.names[joint_id])
    return name, (
        "the model's numbers overflow double precision once composed (the largest joint "
        f"origin is that of '{name}', xyz {_xyz(model, joint_id)})"
    )


def heaviest_body(robot: Robot) -> tuple[str | None, str]:
    """The joint carrying the largest mass moment ``m |c|`` (or mass), and what it is."""
    model = robot.model
    bodies = [
        (float(model.inertias[j].mass) * (1.0 + float(np.abs(model.inertias[j].lever).max())), j)
        for j in range(1, model.njoints)
    ]
    if not bodies:
        return None, "the model's masses overflow double precision"
    _, joint_id = max(bodies)
    inertia = model.inertias[joint_id]
    name = str(model.names[joint_id])
    lever = " ".join(f"{v:.6g}" for v in inertia.lever)
    return name, (
        f"the masses overflow double precision once multiplied by gravity and their lever arms "
        f"(the body moved by joint '{name}' has mass {float(inertia.mass):.6g} kg, centre of "
        f"mass at {lever} m)"
    )


def _xyz(model: Any, joint_id: int) -> str:
    return " ".join(f"{v:.6g}" for v in model.jointPlacements[joint_id].translation)


def _shown(q: Any) -> Sequence[float]:
    if q is None:
        return ()
    return [float(v) for v in np.asarray(q, dtype=float).reshape(-1)]
