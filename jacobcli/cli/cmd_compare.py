"""``jacob compare``: check a Jacobian computed elsewhere; ``--export`` writes jacob's own."""

from __future__ import annotations

from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Literal

import typer

from jacobcli.cli import runtime
from jacobcli.cli.options import Atol, CommonArgs, Rtol, shared_options
from jacobcli.errors import UsageError

if TYPE_CHECKING:
    from jacobcli.kinematics.robot import Robot

COMPARE = "Compare"
compare_option = partial(typer.Option, rich_help_panel=COMPARE)


def _configuration_given(common: CommonArgs) -> bool:
    return bool(
        common.q is not None
        or common.joints
        or common.q_file is not None
        or (common.samples or 0) > 0
        or common.config != "neutral"
    )


def _export(
    robot: Robot,
    common: CommonArgs,
    path: Path,
    frame_name: str | None,
    reference_text: str | None,
    rows: str | None,
    joint_order: str,
) -> int:
    from jacobcli.commands.compare import export_jacobians
    from jacobcli.loading.user_jacobians import file_format, write_user_jacobians
    from jacobcli.output.envelope import make_envelope
    from jacobcli.output.render_compare import render_export

    kind = file_format(path)
    frame = robot.frame(frame_name) if frame_name else robot.default_frame()
    reference = _reference(reference_text)
    resolved = runtime.configurations(robot, common)
    warnings = list(robot.warnings) + list(resolved.warnings)
    runtime.warn(common, warnings, file=robot.description.display_name)
    exported = export_jacobians(
        robot,
        frame,
        reference,
        resolved.configurations,
        rows=rows or "vw",
        joint_order=joint_order,
        joint_values=kind in ("json", "csv"),
    )
    note = write_user_jacobians(path, exported, [common.location or "-"]).note()
    runtime.warn(common, [note] if note else [])
    convention = f"{reference.value}, rows {exported.rows}, {joint_order} joint order"
    if common.json:
        runtime.emit_json(
            make_envelope(
                "compare",
                result={"exported": str(path), "samples": len(exported.samples), "format": kind},
                robot=robot,
                frame=frame,
                reference=reference,
                configurations=resolved.configurations,
                settings={"rows": exported.rows, "joint_order": joint_order},
                warnings=warnings,
            )
        )
    else:
        render_export(
            runtime.stdout_console(common), str(path), len(exported.samples), frame.name, convention
        )
    return 0


def _normal(text: str) -> str:
    key = text.strip().lower().replace("_", "-")
    return "local-world-aligned" if key == "lwa" else key


def _reference(text: str | None) -> Any:
    from jacobcli.kinematics.reference import Reference

    try:
        return Reference.parse(text) if text else Reference.LOCAL_WORLD_ALIGNED
    except ValueError as error:
        raise UsageError(str(error)) from error


@shared_options()
def compare_command(
    common: CommonArgs,
    jacobian: Annotated[
        Path | None,
        compare_option("--jacobian", help="Your Jacobians: .json, .csv, .npz or .npy."),
    ] = None,
    export: Annotated[
        Path | None,
        compare_option(
            "--export", help="Write jacob's Jacobians (at --q/--samples/...) to this file instead."
        ),
    ] = None,
    rows: Annotated[
        Literal["vw", "wv"] | None,
        compare_option(
            "--rows", help="Row order (default: the file's, else vw).", show_default=False
        ),
    ] = None,
    joint_order: Annotated[
        Literal["pinocchio", "urdf"],
        compare_option("--joint-order", help="Column order of --export."),
    ] = "pinocchio",
    atol: Atol = None,
    rtol: Rtol = None,
) -> int:
    """Compare your Jacobians with jacob's and diagnose convention mistakes.

    The frame and reference default to what the file declares, else the leaf link and
    local-world-aligned; --atol and --rtol default to 1e-6.
    """
    if (jacobian is None) == (export is None):
        raise UsageError("pass exactly one of --jacobian FILE (compare) and --export FILE")
    atol = 1e-6 if atol is None else atol
    rtol = 1e-6 if rtol is None else rtol
    frame_name = runtime.single_frame(common)
    reference_text = common.reference
    if export is not None:
        from jacobcli.output.files import check_target

        check_target(export, [common.location or "-"])
    robot = runtime.load_robot(common)
    if export is not None:
        return _export(robot, common, export, frame_name, reference_text, rows, joint_order)
    assert jacobian is not None
    return _compare(robot, common, jacobian, frame_name, reference_text, rows, atol, rtol)


def _compare(
    robot: Robot,
    common: CommonArgs,
    path: Path,
    frame_name: str | None,
    reference_text: str | None,
    rows: str | None,
    atol: float,
    rtol: float,
) -> int:
    from jacobcli.api.comparing import compare
    from jacobcli.api.robot import Robot
    from jacobcli.loading.user_jacobians import load_user_jacobians
    from jacobcli.output.envelope import make_envelope
    from jacobcli.output.render_compare import compare_json, render_compare

    jacobians = load_user_jacobians(path)
    warnings = list(robot.warnings)
    for option, given, in_file in (
        ("--frame", frame_name, jacobians.frame),
        ("--reference", reference_text, jacobians.reference),
        ("--rows", rows, jacobians.rows),
    ):
        if given and in_file and _normal(given) != _normal(in_file):
            warnings.append(f"using {option} {given} (the file declares {in_file})")
    if rows and any(s.rows is not None for s in jacobians.samples):
        warnings.append(f"the matrices label their rows: --rows {rows} is not used")
    name = frame_name or jacobians.frame
    frame = robot.frame(name) if name else robot.default_frame()
    if frame.note:
        warnings.append(frame.note)
    reference = _reference(reference_text or jacobians.reference)
    missing = any(s.q_vector is None and s.q_joints is None for s in jacobians.samples)
    configurations = None
    if missing or _configuration_given(common):  # the API refuses them for files that have q
        resolved = runtime.configurations(robot, common)
        configurations = resolved.configurations
        warnings += resolved.warnings
    runtime.warn(common, warnings, file=robot.description.display_name)
    result = compare(
        Robot(robot),
        jacobians,
        configurations,
        frame=frame,
        reference=reference,
        rows=rows,
        atol=atol,
        rtol=rtol,
        degrees=common.degrees,
    )
    if common.json:
        from jacobcli.kinematics.configuration import Configuration

        runtime.emit_json(
            make_envelope(
                "compare",
                result=compare_json(result),
                robot=robot,
                frame=frame,
                reference=reference,
                configurations=[Configuration(s.label, s.q) for s in result.samples],
                settings={"atol": atol, "rtol": rtol, "rows": result.rows, "jacobian": str(path)},
                warnings=warnings,
            )
        )
    else:
        render_compare(runtime.stdout_console(common), result)
    return 0 if result.passed else 1
