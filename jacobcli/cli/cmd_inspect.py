"""``jacob inspect``: model summary, joint table, tree, frames, and a frame's Jacobian."""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated, Any

import typer

from jacobcli import bounds
from jacobcli.cli import runtime
from jacobcli.cli.options import CommonArgs, bounded, shared_options

if TYPE_CHECKING:
    import numpy as np

    from jacobcli.kinematics.robot import Robot


def _joint_velocity(robot: Robot, text: str, has_frame: bool) -> np.ndarray:
    """``--qdot`` as a vector of length nv, or a usage error naming what is expected."""
    import numpy as np

    from jacobcli.errors import UsageError
    from jacobcli.numerics.tasks import parse_numbers

    if not has_frame:
        raise UsageError("--qdot needs a frame (--frame)")
    values = parse_numbers(text, "--qdot")
    if len(values) != robot.nv:
        columns = ", ".join(robot.velocity_labels())
        raise UsageError(
            f"--qdot expects nv = {robot.nv} values, one per Jacobian column ({columns}); "
            f"got {len(values)}"
        )
    return np.asarray(values, dtype=float)


GRAPH_FORMATS = ("dot", "mermaid")
"""``--format`` values that print the kinematic tree as a graph (Graphviz DOT, Mermaid)."""


def _write_graph(robot: Robot, result: Any, fmt: str) -> None:
    """The tree as DOT or Mermaid on stdout; the frame's chain (``--frame``) highlighted."""
    import sys

    from jacobcli.output.render_inspect import tree_rows
    from jacobcli.output.tree_graph import to_dot, to_mermaid, tree_graph

    report = result.frame_report
    graph = tree_graph(
        robot.name,
        tree_rows(result.tree),
        robot.description.joints,
        report.chain if report is not None else (),
        report.frame.name if report is not None else None,
    )
    sys.stdout.write(to_dot(graph) if fmt == "dot" else to_mermaid(graph))


@shared_options(frame=True, configuration=True, formats=("table", "json", *GRAPH_FORMATS))
def inspect_command(
    common: CommonArgs,
    tree: Annotated[
        bool,
        typer.Option(
            "--tree", help="Show the kinematic tree (--format dot or mermaid: as a graph)."
        ),
    ] = False,
    frames: Annotated[
        bool, typer.Option("--frames", help="List every frame with its type and parent joint.")
    ] = False,
    qdot: Annotated[
        str | None,
        typer.Option(
            "--qdot",
            metavar="V1,V2,...",
            help="Joint velocities (nv values in rad/s or m/s, in Jacobian column order): also "
            "show the frame twist J q̇, dJ/dt and the bias acceleration dJ/dt q̇.",
        ),
    ] = None,
    reach: Annotated[
        bool,
        typer.Option(
            "--reach",
            help="The frame's reach from the root link over seeded random samples (--seed): "
            "max, percentiles of the distance, bounding box.",
        ),
    ] = False,
    reach_samples: Annotated[
        int,
        bounded(
            bounds.POSITIVE_SAMPLES,
            "--reach-samples",
            metavar="N",
            help="Random samples for --reach.",
        ),
    ] = 2000,
) -> int:
    """Show the model, its joints, and a frame's placement and Jacobian at q."""
    # Load first: a refused file is refused by lxml alone, before numpy and Pinocchio import.
    robot = runtime.load_robot(common)
    from jacobcli.commands.inspect import inspect_robot
    from jacobcli.output.envelope import make_envelope
    from jacobcli.output.render_inspect import inspect_json_stream, render_inspect

    frame = runtime.resolve_frame(robot, common, required=reach)
    reference = common.reference_frame()
    velocity = _joint_velocity(robot, qdot, frame is not None) if qdot is not None else None
    given = common.q is not None or bool(common.joints) or common.q_file is not None
    given = given or common.config != "neutral" or bool(common.samples)
    # Without a frame no configuration is evaluated; one given is still checked, never ignored.
    resolved = runtime.configurations(robot, common) if frame or given else None
    configs = resolved.configurations if resolved and frame else ()
    warnings = list(robot.warnings) + (list(resolved.warnings) if resolved else [])
    if frame is not None and frame.note:
        warnings.append(frame.note)
    if reach:
        from jacobcli.commands.reach import windowed_joints

        windowed = windowed_joints(robot)
        if windowed:
            warnings.append(
                "--reach: joints without finite translation limits are sampled in a window, "
                f"so the reach along them is the window's: {', '.join(windowed)}"
            )
    runtime.warn(common, warnings, file=robot.description.display_name)
    result = inspect_robot(
        robot,
        frame=frame,
        reference=reference,
        configurations=configs,
        with_tree=tree or common.format in GRAPH_FORMATS,
        with_frames=frames,
        qdot=velocity,
        stream=True,
    )
    reach_result = None
    if reach:
        from jacobcli.commands.reach import reach_report

        assert frame is not None  # required=True resolves or raises
        reach_result = reach_report(robot, frame, reach_samples, common.seed)
    if common.format in GRAPH_FORMATS:
        _write_graph(robot, result, common.format)
    elif common.json:
        from jacobcli.output.render_reach import reach_json

        document = inspect_json_stream(result)
        if reach_result is not None:
            document["reach"] = reach_json(reach_result)
        runtime.emit_json(
            make_envelope(
                "inspect",
                result=document,
                robot=robot,
                frame=frame,
                reference=reference if frame else None,
                configurations=configs,
                warnings=warnings,
                settings={"reach_samples": reach_samples, "seed": common.seed} if reach else None,
            )
        )
    else:
        console = runtime.stdout_console(common)
        render_inspect(console, result, robot.description.display_name, robot.description.sha256)
        if reach_result is not None:
            from jacobcli.output.render_reach import render_reach

            render_reach(console, reach_result)
    return 0
