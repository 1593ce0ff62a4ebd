"""``jacob diff OLD NEW``: what changed between two descriptions and how far it moves the robot."""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated

import typer

from jacobcli.cli import runtime
from jacobcli.cli.common_args import check_samples
from jacobcli.cli.options import CommonArgs

if TYPE_CHECKING:
    from jacobcli.kinematics.robot import Robot

INPUT = "Input"
DIFF = "Diff"
OUTPUT = "Output"
FORMATS = ("table", "json", "concise", "github")


def load_revision(location: str, common: CommonArgs) -> Robot:
    """Load a path, or a ``git:REV:path`` written to a temporary copy first (also ``report``)."""
    import tempfile
    from pathlib import Path

    from jacobcli.loading.revisions import is_revision, materialize

    if not is_revision(location):
        return runtime.load_robot(common._replace(location=location))
    with tempfile.TemporaryDirectory(prefix="jacob-diff-") as directory:
        path = materialize(location, Path(directory))
        return runtime.load_robot(common._replace(location=str(path)))


def diff_command(
    old: Annotated[str, typer.Argument(help="Old description: a path or git:REV:path.")],
    new: Annotated[str, typer.Argument(help="New description: a path or git:REV:path.")],
    xacro: Annotated[
        bool | None,
        typer.Option("--xacro/--no-xacro", help="Force xacro on or off.", rich_help_panel=INPUT),
    ] = None,
    xacro_arg: Annotated[
        list[str] | None,
        typer.Option(
            "--xacro-arg",
            metavar="NAME:=VALUE",
            help="xacro argument name:=value.",
            rich_help_panel=INPUT,
        ),
    ] = None,
    package: Annotated[
        list[str] | None,
        typer.Option(
            "--package",
            metavar="NAME=DIR",
            help="Package location NAME=DIR.",
            rich_help_panel=INPUT,
        ),
    ] = None,
    package_path: Annotated[
        list[str] | None,
        typer.Option(
            "--package-path",
            metavar="DIR",
            help="Directory with package.xml.",
            rich_help_panel=INPUT,
        ),
    ] = None,
    root_joint: Annotated[
        str,
        typer.Option("--root-joint", help="fixed, free-flyer or planar.", rich_help_panel=INPUT),
    ] = "fixed",
    mimic: Annotated[
        bool, typer.Option("--mimic/--no-mimic", help="Honour mimic joints.", rich_help_panel=INPUT)
    ] = True,
    untrusted: Annotated[
        bool, typer.Option("--untrusted", help="Refuse xacro.", rich_help_panel=INPUT)
    ] = False,
    override: Annotated[
        list[str] | None,
        typer.Option(
            "--override",
            metavar="NAME.FIELD=VALUE",
            help="What-if edit of NEW only (repeatable): diff a file with its edited self.",
            rich_help_panel=INPUT,
        ),
    ] = None,
    frame: Annotated[
        list[str] | None,
        typer.Option(
            "--frame",
            "-f",
            metavar="FRAME",
            help="Only these frames (repeatable).",
            rich_help_panel=DIFF,
        ),
    ] = None,
    reference: Annotated[
        str,
        typer.Option("--reference", "-r", help="Jacobian reference frame.", rich_help_panel=DIFF),
    ] = "local-world-aligned",
    samples: Annotated[
        int,
        typer.Option(
            "--samples", "-n", help="Random configurations (plus neutral).", rich_help_panel=DIFF
        ),
    ] = 20,
    seed: Annotated[int, typer.Option("--seed", help="Random seed.", rich_help_panel=DIFF)] = 0,
    max_pose_change: Annotated[
        float | None,
        typer.Option(
            "--max-pose-change", help="Fail above this frame move (m).", rich_help_panel=DIFF
        ),
    ] = None,
    max_rotation_change: Annotated[
        float | None,
        typer.Option(
            "--max-rotation-change",
            help="Fail above this frame rotation (rad).",
            rich_help_panel=DIFF,
        ),
    ] = None,
    max_jacobian_change: Annotated[
        float | None,
        typer.Option(
            "--max-jacobian-change",
            help="Fail above this Jacobian entry change.",
            rich_help_panel=DIFF,
        ),
    ] = None,
    output_format: Annotated[
        str,
        typer.Option(
            "--format", "-F", help="table, json, concise or github.", rich_help_panel=OUTPUT
        ),
    ] = "table",
    json_flag: Annotated[
        bool, typer.Option("--json", help="Shorthand for --format json.", rich_help_panel=OUTPUT)
    ] = False,
    color: Annotated[
        str, typer.Option("--color", help="auto, always or never.", rich_help_panel=OUTPUT)
    ] = "auto",
) -> int:
    """Report joints/links added, removed, renamed or changed, and how far every frame moves."""
    import sys

    from jacobcli.errors import UsageError
    from jacobcli.output.envelope import input_block, make_envelope
    from jacobcli.output.render_diff import diff_json, render_diff, write_findings

    fmt = "json" if json_flag else output_format
    if fmt not in FORMATS:
        raise UsageError(f"--format must be one of {', '.join(FORMATS)}, got '{fmt}'")
    if samples < 0:
        raise UsageError("--samples must be >= 0")
    check_samples("--samples", samples)
    if any(
        g is not None and g < 0 for g in (max_pose_change, max_rotation_change, max_jacobian_change)
    ):
        raise UsageError("gates must be non-negative")
    common = CommonArgs(
        xacro=xacro,
        xacro_args=tuple(xacro_arg or ()),
        packages=tuple(package or ()),
        package_paths=tuple(package_path or ()),
        root_joint=root_joint,
        mimic=mimic,
        untrusted=untrusted,
        reference=reference,
        format="json" if fmt == "json" else "table",
        color=color,
    )
    ref = common.reference_frame()
    if override:
        from jacobcli.loading.overrides import parse_overrides

        parse_overrides(override)  # refused before any loading (exit 2)
    old_robot = load_revision(old, common)
    new_robot = load_revision(new, common._replace(overrides=tuple(override or ())))
    from jacobcli.api.comparing import diff, diff_violations  # after loading: numpy
    from jacobcli.api.robot import Robot

    for label, robot in ((old, old_robot), (new, new_robot)):
        runtime.warn(common, robot.warnings, file=label)
    result = diff(
        Robot(old_robot),
        Robot(new_robot),
        old_label=old,
        new_label=new,
        samples=samples,
        seed=seed,
        reference=ref,
        frames=tuple(frame or ()),
    )
    violations = diff_violations(
        result,
        max_pose_change=max_pose_change,
        max_rotation_change=max_rotation_change,
        max_jacobian_change=max_jacobian_change,
    )
    if fmt == "json":
        runtime.emit_json(
            make_envelope(
                "diff",
                result=diff_json(result, violations),
                robot=new_robot,
                reference=ref,
                settings={
                    "old_input": input_block(old_robot.description),
                    "samples": samples,
                    "seed": seed,
                    "max_pose_change": max_pose_change,
                    "max_rotation_change": max_rotation_change,
                    "max_jacobian_change": max_jacobian_change,
                },
                warnings=list(old_robot.warnings) + list(new_robot.warnings),
            )
        )
    elif fmt in ("concise", "github"):
        write_findings(sys.stdout, fmt, result, violations)
    else:
        console = runtime.stdout_console(common._replace(overrides=tuple(override or ())))
        render_diff(console, result, violations)
    return 1 if violations else 0


def register(app: typer.Typer) -> None:
    """Add ``diff`` to the app."""
    app.command(
        "diff",
        help="Kinematic regression between two descriptions (files or git:REV:path).",
        short_help="Kinematic regression between two revisions of a robot.",
    )(diff_command)
