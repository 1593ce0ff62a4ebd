"""Input rules (J001-J009): the error that stopped loading, as exactly one finding.

Each loading error maps to one rule (:func:`input_rule_id`); every input rule reports
``context.load_error`` only when the error is its own, so running all of them on a failed
load yields a single finding.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from typing import Any

from jacobcli.checks.model import CheckContext, Finding, Location, Severity, Stage
from jacobcli.checks.registry import rule
from jacobcli.checks.rules_common import registered
from jacobcli.errors import (
    InternalError,
    JacobError,
    ModelBuildError,
    NonFiniteResultError,
    NotARobotError,
    PackageNotFoundError,
    RefusedInputError,
    ResourceLimitError,
    XacroError,
    XmlSyntaxError,
)

_BY_TYPE: tuple[tuple[type[JacobError], str], ...] = (
    (XmlSyntaxError, "J001"),
    (NotARobotError, "J004"),  # before XacroError, its base class
    (XacroError, "J002"),
    (PackageNotFoundError, "J003"),
    (ResourceLimitError, "J005"),
    (RefusedInputError, "J006"),
    (ModelBuildError, "J007"),
    (InternalError, "J009"),
    (NonFiniteResultError, "J009"),
)


def input_rule_id(error: JacobError) -> str:
    """The id of the input rule that reports ``error`` (J008 for any other input error)."""
    for kind, rule_id in _BY_TYPE:
        if isinstance(error, kind):
            return rule_id
    return "J008"


def _report(rule_id: str, context: CheckContext) -> Iterator[Finding]:
    error = context.load_error
    if error is None or input_rule_id(error) != rule_id:
        return
    location = Location(file=error.file or context.file, line=error.line)
    message = " ".join(error.message.split())
    yield registered(rule_id).finding(
        message, location, error_type=type(error).__name__, **_error_data(error)
    )


def _error_data(error: JacobError) -> dict[str, Any]:
    if isinstance(error, PackageNotFoundError):
        return {"package": error.package, "searched": list(error.searched)}
    if isinstance(error, ResourceLimitError):
        return {"limit": error.limit}
    if isinstance(error, NotARobotError):
        return {"kind": getattr(error, "kind", "macro-library")}
    rule_id = getattr(error, "rule_id", None)
    return {"structure_rule": rule_id} if rule_id else {}


@rule("J001", "malformed-xml", severity=Severity.ERROR, stage=Stage.INPUT)
def malformed_xml(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """The file is not well-formed XML, or uses an XML feature jacob refuses.

    What: the strict XML parser stopped at the line shown: a tag closed by the wrong end tag, an
    unescaped ``&`` or ``<``, a DOCTYPE or entity declaration, a non-UTF-8 encoding, an empty
    file.

    Why: no robot description can be read from it; DOCTYPEs and entities are refused because
    they let a file read other files or the network (XXE) or blow up in memory.

    Failing::

        <robot name="arm"><link name="base"></joint></robot>

    Passing::

        <robot name="arm"><link name="base"/></robot>
    """
    return _report("J001", context)


@rule("J002", "xacro-error", severity=Severity.ERROR, stage=Stage.INPUT)
def xacro_error(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """xacro could not expand the file.

    What: the xacro expansion (run in a sandboxed child process) failed: an undefined property
    or macro, a bad expression, a missing include, a macro called with a wrong argument.

    Why: the URDF never came into existence, so nothing else can be checked.

    Failing::

        <robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
          <link name="${undefined_prefix}base"/>
        </robot>

    Passing::

        <robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
          <xacro:property name="prefix" value="left_"/>
          <link name="${prefix}base"/>
        </robot>
    """
    return _report("J002", context)


@rule("J003", "package-not-found", severity=Severity.ERROR, stage=Stage.INPUT)
def package_not_found(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """A ``$(find pkg)`` (or ``package://pkg``) names a package jacob cannot find.

    What: the package is not mapped with ``--package NAME=DIR``, not under any
    ``--package-path``, ``ROS_PACKAGE_PATH`` or ``AMENT_PREFIX_PATH`` root, and no ancestor of
    the input is that package. The finding lists every place that was searched (``data.searched``).

    Why: the expansion needs the package's files; without them the robot is incomplete.

    Failing::

        <xacro:include filename="$(find no_such_description)/urdf/arm.xacro"/>

    Passing (with ``--package my_description=path/to/my_description``)::

        <xacro:include filename="$(find my_description)/urdf/arm.xacro"/>
    """
    return _report("J003", context)


@rule("J004", "not-a-robot", severity=Severity.ERROR, stage=Stage.INPUT)
def not_a_robot(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """A file named on the command line is not a robot, so nothing in it was checked.

    What: the file expands to no ``<link>`` (a xacro macro library), fails to expand only
    because it uses macros or properties its includer defines (an include fragment), or is an
    SRDF (``*.srdf``, ``*.srdf.xacro``, MoveIt's ``<group>``/``<disable_collisions>``
    elements). The message says which and why; ``data.kind`` is ``macro-library``,
    ``fragment`` or ``srdf``. Whether a file is a robot is decided by what it expands to, not by
    its top-level elements: a top level that only includes the file building the robot is a
    robot. Directory sweeps and globs skip these files and count them instead.

    Why: an error by default, because the gate must never be green for a file it was asked to
    check and did not: check the top-level file that includes it instead. Batches that name
    every changed file (the pre-commit hook) pass ``--skip-non-robots``, which skips and
    counts such files as a directory sweep does.

    Failing::

        <robot xmlns:xacro="http://www.ros.org/wiki/xacro">
          <xacro:macro name="segment" params="name"><link name="${name}"/></xacro:macro>
        </robot>

    Passing::

        <robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
          <xacro:macro name="segment" params="name"><link name="${name}"/></xacro:macro>
          <xacro:segment name="base"/>
        </robot>
    """
    return _report("J004", context)


@rule("J005", "resource-limit", severity=Severity.ERROR, stage=Stage.INPUT)
def resource_limit(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """The input exceeds one of jacob's named resource limits.

    What: the file is too large, too deeply nested, has too many elements, links or joints, a
    kinematic tree too deep, or xacro used too much time or memory; ``data.limit`` names the
    limit (``max_bytes``, ``max_element_depth``, ``max_tree_depth``, ``xacro_cpu_seconds``...).

    Why: the caps keep a hostile or broken file from exhausting memory, the stack of a native
    parser or the CI job's time.

    Failing: an element nested 65 levels deep (``max_element_depth`` is 64)::

        <robot name="r"><link name="a"><visual><geometry><a><a><a>...</a></a></a>...

    Passing::

        <robot name="r"><link name="a"><visual><geometry><box size="1 1 1"/></geometry>
        </visual></link></robot>
    """
    return _report("J005", context)


@rule("J006", "refused-input", severity=Severity.ERROR, stage=Stage.INPUT)
def refused_input(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """The input was refused by the trust policy.

    What: ``--untrusted`` (or ``JACOB_UNTRUSTED=1``) refuses xacro, which is code; an include,
    ``load_yaml`` or ``package://`` path that leaves the allowed directories is refused too.

    Why: a robot description from an untrusted pull request must not run code or read files
    outside its own tree.

    Failing (with ``--untrusted``)::

        jacob check --untrusted --urdf robot.urdf.xacro

    Passing::

        xacro robot.urdf.xacro > robot.urdf && jacob check --untrusted --urdf robot.urdf
    """
    return _report("J006", context)


@rule("J007", "model-build-error", severity=Severity.ERROR, stage=Stage.INPUT)
def model_build_error(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """Pinocchio refused a description that passed jacob's structural validation.

    What: the native URDF parser rejected the text (its first diagnostic is quoted).

    Why: the model rules cannot run. This usually points at a construct jacob's validator does
    not know about; please report it with the file.

    Failing: any validated URDF that ``pinocchio.buildModelFromXML`` rejects.

    Passing: the same file once the construct the parser names is fixed.
    """
    return _report("J007", context)


@rule("J008", "input-error", severity=Severity.ERROR, stage=Stage.INPUT)
def input_error(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """The input cannot be read as a robot description (missing file, no robot name, ...).

    What: any other input error: the file does not exist or is a directory, the root element is
    not ``<robot>``, ``<robot>`` has no ``name``, an element uses an XML namespace.

    Why: URDF requires a named ``<robot>`` root; parsers disagree on everything else.

    Failing::

        <robot><link name="base"/></robot>

    Passing::

        <robot name="arm"><link name="base"/></robot>
    """
    return _report("J008", context)


@rule("J009", "internal-error", severity=Severity.ERROR, stage=Stage.INPUT)
def internal_error(context: CheckContext, options: Mapping[str, Any]) -> Iterator[Finding]:
    """jacob itself failed: a rule crashed, or a native library crashed and was caught.

    What: a bug in jacob (or in Pinocchio, yourdfpy or xacro), not in your robot. The message
    names what failed; ``jacob --debug check ...`` prints the traceback. No inline
    ``jacob: ignore`` comment suppresses it and no ``--baseline`` accepts it (J011 reports such
    a comment).

    Why: the file's checks are incomplete, so the check must not pass silently. Please report it
    with the file.

    Failing: a rule raising an unexpected exception, or the xacro worker dying on a signal.

    Passing: every rule ran to completion.
    """
    return _report("J009", context)
