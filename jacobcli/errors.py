"""Exception tree and exit codes.

Library code raises these; only ``jacobcli.cli.main`` turns them into a one-line message
and an exit code. Every error can name the file (and line) it is about.
"""

from __future__ import annotations

from collections.abc import Sequence
from enum import IntEnum


class ExitCode(IntEnum):
    """Process exit codes, documented in docs/exit-codes.md."""

    OK = 0
    FINDINGS = 1
    INPUT_ERROR = 2
    INTERNAL_ERROR = 3


class JacobError(Exception):
    """Base class: a known failure with a one-line message."""

    exit_code: ExitCode = ExitCode.INPUT_ERROR

    def __init__(self, message: str, *, file: str | None = None, line: int | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.file = file
        self.line = line

    def location(self) -> str:
        """Return ``file[:line]`` or an empty string."""
        if not self.file:
            return ""
        return f"{self.file}:{self.line}" if self.line else self.file

    def one_line(self) -> str:
        """Return ``<file>[:<line>]: <message>`` on a single line."""
        text = " ".join(self.message.split())
        where = self.location()
        return f"{where}: {text}" if where else text


class UsageError(JacobError):
    """Bad command-line usage or option value."""


class InputError(JacobError):
    """The input file cannot be read, parsed or turned into a model."""


class XmlSyntaxError(InputError):
    """The file is not well-formed XML (or uses forbidden XML features)."""


class UrdfStructureError(InputError):
    """The XML is well formed but is not a valid robot description."""

    def __init__(
        self,
        message: str,
        *,
        file: str | None = None,
        line: int | None = None,
        rule_id: str | None = None,
    ) -> None:
        super().__init__(message, file=file, line=line)
        self.rule_id = rule_id


class XacroError(InputError):
    """xacro expansion failed or was refused."""


class NotARobotError(XacroError):
    """The xacro file expands to no robot links (a macro-only file meant for inclusion)."""


class PackageNotFoundError(InputError):
    """``package://`` URIs or ``$(find pkg)`` could not be resolved (every such package named).

    ``package`` is the first unresolved package, ``packages`` all of them.
    """

    def __init__(
        self,
        package: str,
        searched: Sequence[str],
        *,
        file: str | None = None,
        also: Sequence[str] = (),
    ) -> None:
        where = ", ".join(searched) if searched else "nowhere (no search roots configured)"
        names = list(dict.fromkeys([package, *also]))
        shown = ", ".join(f"'{name}'" for name in names)
        what = f"package {shown}" if len(names) == 1 else f"packages {shown}"
        fix = " ".join(f"--package {name}=DIR" for name in names)
        super().__init__(
            f"{what} not found; looked in: {where}. Pass {fix} or --package-path DIR",
            file=file,
        )
        self.package = package
        self.packages = names
        self.searched = list(searched)


class ResourceLimitError(InputError):
    """A named resource limit (size, depth, count, time, memory) was hit."""

    def __init__(
        self, limit: str, message: str, *, file: str | None = None, line: int | None = None
    ) -> None:
        super().__init__(f"{message} (limit: {limit})", file=file, line=line)
        self.limit = limit


class RefusedInputError(InputError):
    """Input refused by the trust policy (e.g. xacro in --untrusted mode)."""


class ModelBuildError(InputError):
    """Pinocchio could not build a model from validated text."""


class FrameNotFoundError(JacobError):
    """No frame of that name in the model."""

    def __init__(
        self,
        name: str,
        suggestions: Sequence[str],
        leaves: Sequence[str],
        *,
        file: str | None = None,
    ) -> None:
        parts = [f"no frame named '{name}'"]
        if suggestions:
            parts.append("did you mean: " + ", ".join(suggestions))
        if leaves:
            parts.append("leaf links: " + ", ".join(leaves))
        super().__init__("; ".join(parts), file=file)
        self.name = name
        self.suggestions = list(suggestions)
        self.leaves = list(leaves)


class OutputError(JacobError):
    """An output (a report file, standard output) cannot be written: exit 2, naming it."""


class ConfigurationError(JacobError):
    """A joint configuration (q, qdot, joint values) is invalid."""


class SettingsError(JacobError):
    """A jacob configuration file ([tool.jacob], jacob.toml) is invalid."""


class NonFiniteResultError(JacobError):
    """A computation produced NaN or infinity where a number must be reported."""

    exit_code = ExitCode.INTERNAL_ERROR


class NonFiniteKinematicsError(InputError):
    """The model's kinematics (a placement, Jacobian or gravity torque) is NaN or infinite.

    Finite URDF numbers can still overflow double precision once composed (two origins of
    ``1e308``): the model cannot be evaluated, so it is an input error (exit 2), never a
    number handed to LAPACK or a verdict. ``quantity`` names what was computed, ``frame`` the
    frame it was about (None for the whole model), ``joint`` the first joint whose placement
    overflows (None when none does), ``configuration`` where it was evaluated.
    """

    def __init__(
        self,
        quantity: str,
        *,
        frame: str | None = None,
        joint: str | None = None,
        configuration: Sequence[float] = (),
        detail: str = "",
        file: str | None = None,
    ) -> None:
        subject = f"{quantity} of frame '{frame}'" if frame else quantity
        shown = [f"{v:.6g}" for v in list(configuration)[:12]] + (
            ["..."] if len(configuration) > 12 else []
        )
        where = f" at q = [{', '.join(shown)}]" if configuration else ""
        cause = f": {detail}" if detail else ""
        super().__init__(f"the {subject}{where} is not finite{cause}", file=file)
        self.quantity = quantity
        self.frame = frame
        self.joint = joint
        self.configuration = [float(v) for v in configuration]


class InternalError(JacobError):
    """A bug in jacob or a caught native crash."""

    exit_code = ExitCode.INTERNAL_ERROR
