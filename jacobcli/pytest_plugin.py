"""jacob's pytest plugin (entry point ``pytest11``): robot descriptions checked in your tests.

Installed with jacob, it gives every test session two fixtures::

    def test_arm(jacob_check):
        jacob_check("urdf/arm.urdf.xacro", frame="tool0")  # fails the test on findings

    def test_my_jacobian(jacob_robot):
        robot = jacob_robot("urdf/arm.urdf.xacro")
        assert_jacobian_close(my_jacobian(q), robot, "tool0", q)

``jacob_check`` runs :func:`jacobcli.check` (every rule, the configuration file's settings) and
fails the test with the failing findings in the concise format; it returns the report.
:func:`jacobcli.assert_jacobian_close` fails with ``jacob compare``'s diagnosis. Importing this
module imports neither Pinocchio nor numpy: collection stays fast.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import pytest

if TYPE_CHECKING:
    from jacobcli.api.robot import Robot
    from jacobcli.checks.report import CheckReport

JacobCheck = Callable[..., "CheckReport"]


@pytest.fixture
def jacob_check() -> JacobCheck:
    """``jacob_check(paths, frame=None, **options)``: :func:`jacobcli.check`, failing the test
    (with the findings, one concise line each) when a finding is at or above ``fail_on``.

    ``frame`` is one frame or a list (``frames`` also works); every other keyword is an
    argument of :func:`jacobcli.check` (``select``, ``ignore``, ``fail_on``, ``xacro_args``,
    ``packages``, ``samples``, ``seed``, ...). Returns the report.
    """

    def run(
        paths: str | os.PathLike[str] | Sequence[str | os.PathLike[str]],
        frame: str | Sequence[str] | None = None,
        **options: Any,
    ) -> CheckReport:
        __tracebackhide__ = True
        from jacobcli.api.assertions import check_message
        from jacobcli.api.checking import check

        if frame is not None:
            options["frames"] = frame
        report = check(paths, **options)
        if report.exit_code():
            pytest.fail(check_message(report), pytrace=False)
        return report

    return run


@pytest.fixture
def jacob_robot() -> Callable[..., Robot]:
    """``jacob_robot(path, **options)``: :func:`jacobcli.load` (the options are its own)."""
    from jacobcli.api.loading import load

    return load
