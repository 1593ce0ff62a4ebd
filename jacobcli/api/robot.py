"""The robot of the Python API: frames, configurations, Jacobians, and every analysis as a method.

``jacobcli.load(path)`` returns a :class:`Robot`. Its methods are the module functions of
:mod:`jacobcli.api.analysis` and :mod:`jacobcli.api.comparing` (``robot.svd(frame)`` is
``jacobcli.svd(robot, frame)``): one implementation, two spellings.
"""

from __future__ import annotations

import functools
from typing import TYPE_CHECKING, Any

import numpy as np

from jacobcli.api import analysis, comparing
from jacobcli.api.inputs import (
    ConfigurationLike,
    ConfigurationsLike,
    ReferenceLike,
    configuration_of,
    reference_of,
)
from jacobcli.errors import ConfigurationError

if TYPE_CHECKING:
    from jacobcli.kinematics.batched import BatchedFrameJacobian
    from jacobcli.kinematics.joints import JointInfo
    from jacobcli.kinematics.placement import Placement
    from jacobcli.kinematics.robot import FrameRef
    from jacobcli.kinematics.robot import Robot as Kinematics

    FrameLike = str | FrameRef
    """A frame name or a :class:`~jacobcli.kinematics.robot.FrameRef`."""


_FLOAT = np.dtype(float)
LWA = "local-world-aligned"
"""The default reference, as a string: a ``str`` hashes in C, an ``Enum`` member in Python."""


class Robot:
    """A loaded robot description with its Pinocchio model.

    Build one with :func:`jacobcli.load`. Every Jacobian is 6 x nv, rows
    ``[vx, vy, vz, wx, wy, wz]`` (linear first), columns in Pinocchio's velocity order
    (:attr:`velocity_labels`), expressed in LOCAL_WORLD_ALIGNED unless ``reference`` says
    otherwise. One Pinocchio ``Data`` is reused by every call: a Robot is not thread-safe.

    Args:
        kinematics: the internal facade (:class:`jacobcli.kinematics.robot.Robot`) the CLI
            commands work on.
    """

    def __init__(self, kinematics: Kinematics) -> None:
        import pinocchio as pin

        self.kinematics = kinematics
        """The internal facade over the Pinocchio model that jacob's commands use."""
        self._q_shape = (kinematics.nq,)
        self._compute = functools.partial(
            pin.computeFrameJacobian, kinematics.model, kinematics.data
        )
        self._fast: dict[tuple[Any, Any], tuple[int, Any]] = {}
        self._batched: dict[int, BatchedFrameJacobian] = {}

    def __repr__(self) -> str:
        return f"<jacobcli.Robot {self.name!r} nq={self.nq} nv={self.nv} from {self.source!r}>"

    # ----- what the robot is -------------------------------------------------------------------
    @property
    def name(self) -> str:
        """The robot's name (the URDF ``<robot name>``)."""
        return self.kinematics.name

    @property
    def source(self) -> str:
        """The file it was loaded from, as jacob names it in messages."""
        return self.kinematics.description.display_name

    @property
    def nq(self) -> int:
        """Length of a configuration ``q`` (continuous joints take 2: cos, sin)."""
        return self.kinematics.nq

    @property
    def nv(self) -> int:
        """Number of velocity coordinates: the Jacobian's columns."""
        return self.kinematics.nv

    @property
    def model(self) -> Any:
        """The ``pinocchio.Model``."""
        return self.kinematics.model

    @property
    def data(self) -> Any:
        """The ``pinocchio.Data`` every computation reuses."""
        return self.kinematics.data

    @property
    def frames(self) -> list[str]:
        """Every frame name, in model order."""
        return self.kinematics.frame_names()

    @property
    def leaf_links(self) -> list[str]:
        """Links with no child joint (likely tools and feet), in declaration order."""
        return self.kinematics.leaf_links()

    @property
    def joints(self) -> tuple[JointInfo, ...]:
        """Every joint of the model: kind, limits, q and v indices, labels."""
        return self.kinematics.joints

    @property
    def velocity_labels(self) -> list[str]:
        """One label per Jacobian column, e.g. ``joint1`` or ``root_joint:vx``."""
        return self.kinematics.velocity_labels()

    @property
    def configuration_labels(self) -> list[str]:
        """One label per entry of ``q``, e.g. ``wheel:cos`` or ``root_joint:qw``."""
        return self.kinematics.configuration_labels()

    @property
    def warnings(self) -> list[str]:
        """What loading had to say (inertia problems, mimic joints not honoured, ...)."""
        return list(self.kinematics.warnings)

    def frame(self, frame: FrameLike) -> FrameRef:
        """The frame named ``frame`` (links win over joints of the same name).

        Raises:
            FrameNotFoundError: no such frame (the error suggests close names).
        """
        if isinstance(frame, str):
            return self.kinematics.frame(frame)
        return frame

    # ----- configurations ----------------------------------------------------------------------
    def configuration(
        self, q: ConfigurationLike = None, *, seed: int = 0, degrees: bool = False
    ) -> np.ndarray:
        """The Pinocchio ``q`` of a configuration given any way (see :mod:`jacobcli.api.inputs`).

        Args:
            q: nq numbers, a ``{joint: value}`` mapping (rad or m; other joints at neutral),
                ``"neutral"``, ``"mid"`` or ``"random"``; None is neutral.
            seed: seed of ``"random"``.
            degrees: angles in ``q`` are in degrees.

        Raises:
            ConfigurationError: wrong length, non-finite value, unknown joint or keyword.
        """
        return configuration_of(self.kinematics, q, seed=seed, degrees=degrees)

    def random_configurations(self, count: int, *, seed: int = 0) -> np.ndarray:
        """``count`` configurations (count, nq) drawn inside the limits from ``seed``.

        The draws are those of ``jacob ... --samples count --seed seed``.
        """
        from jacobcli.api.inputs import configurations_of

        resolved = configurations_of(self.kinematics, [], samples=count, seed=seed)
        return np.array([c.q for c in resolved.configurations], dtype=float).reshape(-1, self.nq)

    # ----- kinematics --------------------------------------------------------------------------
    def jacobian(
        self, frame: FrameLike, q: ConfigurationLike = None, reference: ReferenceLike = LWA
    ) -> np.ndarray:
        """The frame Jacobian at ``q``: a 6 x nv array, rows ``[vx vy vz wx wy wz]``.

        Pinocchio's ``computeFrameJacobian``. A float array of length nq goes to Pinocchio as
        it is (no copy, no check beyond its shape: loops stay at Pinocchio's speed; non-finite
        values give non-finite results, quaternions are used as given); anything else is read by
        :meth:`configuration`.

        Args:
            frame: frame name (or :class:`FrameRef`).
            q: the configuration (None: neutral).
            reference: ``"local-world-aligned"`` (default: world axes at the frame origin, the
                linear part is the origin's velocity), ``"local"`` or ``"world"``.

        Raises:
            FrameNotFoundError: no such frame.
            ConfigurationError: ``q`` is not a configuration of this robot.
            UsageError: unknown reference.
        """
        fast = self._fast.get((frame, reference))
        if fast is None:
            return self._jacobian(frame, q, reference)
        if q.__class__ is not np.ndarray or q.dtype is not _FLOAT or q.shape != self._q_shape:
            q = self.configuration(q)
        return self._compute(q, fast[0], fast[1])  # type: ignore[no-any-return]

    def _jacobian(self, frame: FrameLike, q: ConfigurationLike, reference: ReferenceLike) -> Any:
        """First call for a (frame, reference): resolve both, remember them for the next calls."""
        found, ref = self.frame(frame), reference_of(reference)
        if self.nv >= 2:  # Pinocchio's binding returns a flat vector for nv = 1 and fails for 0
            self._fast[(frame, reference)] = (found.frame_id, ref.to_pin())
        return self.kinematics.frame_jacobian(self.configuration(q), found, ref)

    def jacobians(
        self, frame: FrameLike, configurations: ConfigurationsLike, reference: ReferenceLike = LWA
    ) -> np.ndarray:
        """Frame Jacobians at many configurations: an (n, 6, nv) array.

        Equal to :meth:`jacobian` at each row of an (n, nq) array, computed for all rows at once
        (numpy over the configurations, :mod:`jacobcli.kinematics.batched`) where the frame's
        joints allow it, else one Pinocchio call per row into one preallocated array.

        Args:
            frame: frame name (or :class:`FrameRef`).
            configurations: an (n, nq) array, or a sequence of configurations in any form
                :meth:`configuration` reads.
            reference: as for :meth:`jacobian`.

        Raises:
            ConfigurationError: not (n, nq), or a non-finite value.
        """
        from jacobcli.kinematics.batched import BatchedFrameJacobian
        from jacobcli.kinematics.finite import is_finite, non_finite_error

        found, ref = self.frame(frame), reference_of(reference)
        qs = self._stack(configurations)
        batched = self._batched.get(found.frame_id)
        if batched is None:
            batched = self._batched[found.frame_id] = BatchedFrameJacobian(
                self.model, found.frame_id
            )
        if batched.supported:
            out = batched(qs, ref)
            if not is_finite(out):  # the first bad row, named by the facade's seam
                bad = int(np.flatnonzero(~np.isfinite(out).reshape(len(qs), -1).all(axis=1))[0])
                raise non_finite_error(self.kinematics, "Jacobian", frame=found.name, q=qs[bad])
            return out
        out = np.empty((qs.shape[0], 6, self.nv))
        for row, q in zip(out, qs, strict=True):
            row[...] = self.kinematics.frame_jacobian(q, found, ref)
        return out

    def _stack(self, configurations: ConfigurationsLike) -> np.ndarray:
        if isinstance(configurations, np.ndarray) and configurations.dtype.kind in "iuf":
            qs = np.asarray(configurations, dtype=float)
            if qs.ndim != 2 or qs.shape[1] != self.nq:
                raise ConfigurationError(
                    f"configurations must be an (n, nq = {self.nq}) array, got shape {qs.shape}",
                    file=self.source,
                )
            if not np.isfinite(qs).all():
                raise ConfigurationError(
                    "configurations contain NaN or infinite values", file=self.source
                )
            return qs
        from jacobcli.kinematics.configuration import Configuration

        rows = [
            c.q if isinstance(c, Configuration) else self.configuration(c)
            for c in (configurations or ())
        ]
        return np.array(rows, dtype=float).reshape(-1, self.nq)

    def placement(self, frame: FrameLike, q: ConfigurationLike = None) -> Placement:
        """The frame's world placement at ``q``: translation (m), rotation, RPY, quaternion.

        Raises:
            FrameNotFoundError: no such frame.
            ConfigurationError: ``q`` is not a configuration of this robot.
        """
        from jacobcli.kinematics.placement import describe_placement

        se3 = self.kinematics.frame_placement(self.configuration(q), self.frame(frame))
        return describe_placement(se3)

    # ----- analyses (the functions of jacobcli.api.analysis and .comparing, as methods) --------
    fd_check = analysis.fd_check
    svd = analysis.svd
    ik_step = analysis.ik_step
    torque = analysis.torque
    compare = comparing.compare
