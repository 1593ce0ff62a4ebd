"""jacob's Python API: load a robot description, compute and check its Jacobians.

>>> import jacobcli
>>> robot = jacobcli.load("sample_urdfs/planar_2r.urdf")
>>> robot.jacobian("tip", [0.3, 0.2]).shape
(6, 2)

Everything here is lazy: ``import jacobcli`` (and ``import jacobcli.api``) loads neither
Pinocchio nor numpy; the first use of a name imports what it needs. Results are the typed
records the CLI prints (they never print themselves); errors are
:class:`~jacobcli.errors.JacobError` subclasses carrying the file (and line) they are about.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

_EXPORTS = {
    # loading and the robot
    "load": "jacobcli.api.loading",
    "Robot": "jacobcli.api.robot",
    # analyses (also methods of Robot)
    "fd_check": "jacobcli.api.analysis",
    "svd": "jacobcli.api.analysis",
    "ik_step": "jacobcli.api.analysis",
    "torque": "jacobcli.api.analysis",
    "compare": "jacobcli.api.comparing",
    "diff": "jacobcli.api.comparing",
    "diff_violations": "jacobcli.api.comparing",
    "check": "jacobcli.api.checking",
    "assert_jacobian_close": "jacobcli.api.assertions",
    # the records they return
    "Report": "jacobcli.api.checking",
    "Finding": "jacobcli.checks.model",
    "Severity": "jacobcli.checks.model",
    "FdCheckResult": "jacobcli.commands.fd_check",
    "SvdReport": "jacobcli.commands.svd",
    "IkRun": "jacobcli.commands.ik_step",
    "TorqueReport": "jacobcli.commands.torque",
    "CompareResult": "jacobcli.commands.compare",
    "DiffResult": "jacobcli.commands.diff",
    "Placement": "jacobcli.kinematics.placement",
    "FrameRef": "jacobcli.kinematics.robot",
    "Reference": "jacobcli.kinematics.reference",
    # errors
    "JacobError": "jacobcli.errors",
    "InputError": "jacobcli.errors",
    "UsageError": "jacobcli.errors",
    "ConfigurationError": "jacobcli.errors",
    "FrameNotFoundError": "jacobcli.errors",
}

__all__ = [
    "CompareResult",
    "ConfigurationError",
    "DiffResult",
    "FdCheckResult",
    "Finding",
    "FrameNotFoundError",
    "FrameRef",
    "IkRun",
    "InputError",
    "JacobError",
    "Placement",
    "Reference",
    "Report",
    "Robot",
    "Severity",
    "SvdReport",
    "TorqueReport",
    "UsageError",
    "assert_jacobian_close",
    "check",
    "compare",
    "diff",
    "diff_violations",
    "fd_check",
    "ik_step",
    "load",
    "svd",
    "torque",
]

if TYPE_CHECKING:
    from jacobcli.api.analysis import fd_check, ik_step, svd, torque
    from jacobcli.api.assertions import assert_jacobian_close
    from jacobcli.api.checking import Report, check
    from jacobcli.api.comparing import compare, diff, diff_violations
    from jacobcli.api.loading import load
    from jacobcli.api.robot import Robot
    from jacobcli.checks.model import Finding, Severity
    from jacobcli.commands.compare import CompareResult
    from jacobcli.commands.diff import DiffResult
    from jacobcli.commands.fd_check import FdCheckResult
    from jacobcli.commands.ik_step import IkRun
    from jacobcli.commands.svd import SvdReport
    from jacobcli.commands.torque import TorqueReport
    from jacobcli.errors import (
        ConfigurationError,
        FrameNotFoundError,
        InputError,
        JacobError,
        UsageError,
    )
    from jacobcli.kinematics.placement import Placement
    from jacobcli.kinematics.reference import Reference
    from jacobcli.kinematics.robot import FrameRef


def __getattr__(name: str) -> Any:
    """Import a public name on first use (PEP 562)."""
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'jacobcli.api' has no attribute '{name}'")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
