"""Glue used by every subcommand: load the robot, resolve frames and configurations, emit output."""

from __future__ import annotations

import sys
from collections.abc import Iterable, Mapping, Sequence
from typing import TYPE_CHECKING, Any, NamedTuple

from jacobcli.cli.options import CommonArgs
from jacobcli.errors import ConfigurationError, UsageError

NO_DEGREES_OF_FREEDOM = (
    "frame '{name}' is moved by no joint (no degrees of freedom): its Jacobian is zero in "
    "every configuration, so rank, singular values, manipulability and IK steps say nothing"
)

if TYPE_CHECKING:
    from rich.console import Console

    from jacobcli.kinematics.configuration import ResolvedConfigurations
    from jacobcli.kinematics.robot import FrameRef, Robot


def load_robot(common: CommonArgs) -> Robot:
    """Load the input named by the shared options into a :class:`Robot`.

    The description is read and validated with lxml alone; Pinocchio is imported only to build
    the model of a valid one, so refused input costs no Pinocchio import. Commands should call
    this before importing their numerical modules.
    """
    from jacobcli.cli import collector
    from jacobcli.loading.loader import load_description, robot_from_description

    options = common.load_options()
    description = load_description(options)
    robot = robot_from_description(description, options)
    collector.resume()
    return robot


def single_frame(common: CommonArgs) -> str | None:
    """The one ``--frame`` of a command about one frame (None: not given).

    Raises:
        UsageError: ``--frame`` was given more than once.
    """
    if len(common.frames) > 1:
        raise UsageError(f"this command takes one --frame, got {len(common.frames)}")
    return common.frame


def resolve_frame(robot: Robot, common: CommonArgs, *, required: bool = True) -> FrameRef | None:
    """The ``--frame`` (or the unique leaf link when omitted and ``required``).

    A frame no joint moves gets a note (every command prints it as a warning and puts it in
    the JSON ``warnings`` and ``frame.note``): its Jacobian is zero, so a rank of 0, a
    manipulability of 1.0 (the empty product) or a zero IK step say nothing about it.
    """
    name = single_frame(common)
    if name is not None:
        frame = robot.frame(name)
    elif required:
        frame = robot.default_frame()
    else:
        return None
    if robot.supporting_velocity_indices(frame).size:
        return frame
    unmoved = NO_DEGREES_OF_FREEDOM.format(name=frame.name)
    return frame._replace(note=f"{frame.note}; {unmoved}" if frame.note else unmoved)


def resolve_frames(robot: Robot, common: CommonArgs) -> list[FrameRef]:
    """Every ``--frame`` given, or every leaf link when none is."""
    if common.frames:
        return [robot.frame(name) for name in common.frames]
    return [robot.frame(name) for name in robot.leaf_links()]


def configurations(
    robot: Robot, common: CommonArgs, *, default_samples: int = 0
) -> ResolvedConfigurations:
    """The configurations the shared options ask for (errors name the robot file)."""
    from jacobcli.kinematics.configuration import resolve_configurations

    try:
        return resolve_configurations(
            robot, common.configuration_request(default_samples=default_samples)
        )
    except ConfigurationError as error:
        if error.file is None:
            error.file = robot.description.display_name
        raise


class FrameInputs(NamedTuple):
    """What a one-frame command works on: robot, frame, reference, configurations, warnings."""

    robot: Robot
    frame: FrameRef
    reference: Any
    resolved: ResolvedConfigurations
    warnings: list[str]


def frame_inputs(common: CommonArgs, *, default_samples: int = 0) -> FrameInputs:
    """Load the robot, resolve the frame, reference and configurations; gather the warnings."""
    robot = load_robot(common)
    frame = resolve_frame(robot, common)
    assert frame is not None  # required=True resolves or raises
    reference = common.reference_frame()
    resolved = configurations(robot, common, default_samples=default_samples)
    warnings = list(robot.warnings) + list(resolved.warnings)
    if frame.note:
        warnings.append(frame.note)
    return FrameInputs(robot, frame, reference, resolved, warnings)


def stdout_console(common: CommonArgs) -> Console:
    """Console for the human report on stdout; its first line names the ``--override`` edits."""
    from jacobcli.output.console import make_console

    console = make_console(common.color)
    if common.overrides:
        from jacobcli.output.text import safe

        console.print(
            "[bold]What-if[/bold] (the file is unchanged): "
            + ", ".join(safe(o) for o in common.overrides)
        )
    return console


def warn(common: CommonArgs, messages: Iterable[str], *, file: str | None = None) -> None:
    """Print warnings on stderr, one line each (never into machine output)."""
    from jacobcli.output.text import one_line

    for message in messages:
        prefix = f"{one_line(file)}: " if file else ""
        sys.stderr.write(f"jacob: warning: {prefix}{one_line(' '.join(message.split()))}\n")


def emit_json(document: Mapping[str, Any]) -> None:
    """Write a JSON document to stdout as it is produced (never through rich, which wraps).

    A reader that goes away (``jacob ... --json | head``) ends the command quietly, as for
    the tables.
    """
    from jacobcli.output.jsonable import write_json

    try:
        write_json(document, sys.stdout)
    except BrokenPipeError:
        raise SystemExit(0) from None  # main() silences stdout and exits 0


def emit_frame_json(
    command: str,
    common: CommonArgs,
    robot: Robot,
    frame: FrameRef,
    resolved: ResolvedConfigurations,
    result: Any,
    warnings: Sequence[str],
    settings: Mapping[str, Any],
) -> None:
    """Write the JSON envelope of a command about one frame (svd, ik-step, torque) to stdout.

    The envelope names the robot, the frame, the ``--reference`` frame and the configurations
    the command evaluated; ``settings`` are the command's own options as reported.
    """
    from jacobcli.output.envelope import make_envelope

    document = make_envelope(
        command,
        result=result,
        robot=robot,
        frame=frame,
        reference=common.reference_frame(),
        configurations=resolved.configurations,
        warnings=warnings,
        settings=settings,
    )
    emit_json(document)
