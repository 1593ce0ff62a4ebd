"""``jacob diff OLD NEW``: what changed between two descriptions and how far it moves the robot."""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated

import typer

from jacobcli import bounds
from jacobcli.cli import options, runtime
from jacobcli.cli.options import CommonArgs, bounded

if TYPE_CHECKING:
    from jacobcli.kinematics.robot import Robot

INPUT = "Input"
DIFF = "Diff"
OUTPUT = "Output"
FORMATS = ("table", "json", "concise", "github")
DEFAULT_SAMPLES = 20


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
    old: Annotated[
        str, typer.Argument(metavar="OLD", help="Old description: a path or git:REV:path.")
    ],
    new: Annotated[
        str, typer.Argument(metavar="NEW", help="New description: a path or git:REV:path.")
    ],
    max_pose_change: Annotated[
        float | None,
        bounded(
            bounds.NON_NEGATIVE,
            "--max-pose-change",
            help="Fail above this frame move (m).",
            rich_help_panel=DIFF,
        ),
    ] = None,
    max_rotation_change: Annotated[
        float | None,
        bounded(
            bounds.NON_NEGATIVE,
            "--max-rotation-change",
            help="Fail above this frame rotation (rad).",
            rich_help_panel=DIFF,
        ),
    ] = None,
    max_jacobian_change: Annotated[
        float | None,
        bounded(
            bounds.NON_NEGATIVE,
            "--max-jacobian-change",
            help="Fail above this Jacobian entry change.",
            rich_help_panel=DIFF,
        ),
    ] = None,
    xacro: options.Xacro = None,
    xacro_arg: options.XacroArg = [],  # noqa: B006 - Typer needs a list default
    xacro_env: options.XacroEnv = [],  # noqa: B006
    package: options.Package = [],  # noqa: B006
    package_path: options.PackagePath = [],  # noqa: B006
    root_joint: options.RootJointOption = None,
    mimic: options.Mimic = None,
    untrusted: options.Untrusted = False,
    override: options.Override = [],  # noqa: B006
    frame: options.Frames = [],  # noqa: B006
    reference: options.ReferenceOption = None,
    samples: options.Samples = None,
    seed: options.Seed = None,
    output_format: options.format_option(FORMATS) = "table",  # type: ignore[valid-type]
    json_flag: options.JsonFlag = False,
    color: options.ColorOption = "auto",
) -> int:
    """Report joints/links added, removed, renamed or changed, and how far every frame moves.

    Frames are compared at the neutral configuration and 20 seeded random ones (--samples).
    """
    import sys

    from jacobcli.output.envelope import input_block, make_envelope
    from jacobcli.output.render_diff import diff_json, render_diff, write_findings

    fmt = "json" if json_flag else output_format
    samples = DEFAULT_SAMPLES if samples is None else samples
    seed = seed or 0
    common = CommonArgs(
        xacro=xacro,
        xacro_args=tuple(xacro_arg),
        xacro_env=tuple(xacro_env),
        packages=tuple(package),
        package_paths=tuple(package_path),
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
    new_robot = load_revision(new, common._replace(overrides=tuple(override)))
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
        frames=tuple(frame),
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
        console = runtime.stdout_console(common._replace(overrides=tuple(override)))
        render_diff(console, result, violations)
    return 1 if violations else 0
