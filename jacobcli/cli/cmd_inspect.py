"""``jacob inspect``: model summary, joint table, tree, frames, and a frame's Jacobian."""

from __future__ import annotations

from typing import Annotated

import typer

from jacobcli.cli import runtime
from jacobcli.cli.options import CommonArgs, shared_options


@shared_options(frame=True, configuration=True)
def inspect_command(
    common: CommonArgs,
    tree: Annotated[bool, typer.Option("--tree", help="Show the kinematic tree.")] = False,
    frames: Annotated[
        bool, typer.Option("--frames", help="List every frame with its type and parent joint.")
    ] = False,
) -> int:
    """Show the model, its joints, and a frame's placement and Jacobian at q."""
    # Load first: a refused file is refused by lxml alone, before numpy and Pinocchio import.
    robot = runtime.load_robot(common)
    from jacobcli.commands.inspect import inspect_robot
    from jacobcli.output.envelope import make_envelope
    from jacobcli.output.render_inspect import inspect_json, render_inspect

    frame = runtime.resolve_frame(robot, common, required=False)
    reference = common.reference_frame()
    resolved = runtime.configurations(robot, common) if frame else None
    configs = resolved.configurations if resolved else ()
    warnings = list(robot.warnings) + (list(resolved.warnings) if resolved else [])
    if frame is not None and frame.note:
        warnings.append(frame.note)
    runtime.warn(common, warnings, file=robot.description.display_name)
    result = inspect_robot(
        robot,
        frame=frame,
        reference=reference,
        configurations=configs,
        with_tree=tree,
        with_frames=frames,
    )
    if common.json:
        runtime.emit_json(
            make_envelope(
                "inspect",
                result=inspect_json(result),
                robot=robot,
                frame=frame,
                reference=reference if frame else None,
                configurations=configs,
                warnings=warnings,
            )
        )
    else:
        render_inspect(
            runtime.stdout_console(common),
            result,
            robot.description.display_name,
            robot.description.sha256,
        )
    return 0


def register(app: typer.Typer) -> None:
    """Add ``inspect`` to the app."""
    app.command("inspect", help="Show the model, joints, tree, frames and a frame's Jacobian.")(
        inspect_command
    )
