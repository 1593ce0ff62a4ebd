"""jacob: a command-line URDF Jacobian inspector and checker built on Pinocchio.

The Python API (:mod:`jacobcli.api`) is available from here, lazily: ``import jacobcli`` loads
nothing heavy, and ``jacobcli.load(...)`` imports what loading needs on first use.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

if TYPE_CHECKING:
    from jacobcli.api import *  # noqa: F403

_API = (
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
)
"""The names of :mod:`jacobcli.api` (a test keeps the two lists equal)."""

__all__ = ["__version__", *_API]


def __getattr__(name: str) -> Any:
    """``jacobcli.load`` and the rest of :mod:`jacobcli.api`, imported on first use (PEP 562)."""
    if name in _API:
        import importlib

        return getattr(importlib.import_module("jacobcli.api"), name)
    raise AttributeError(f"module 'jacobcli' has no attribute '{name}'")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_API))
