"""The body of ``jacob report``: load, run the commands, check the file, diff, write the page.

Imported by :mod:`jacobcli.cli.cmd_report` inside the command, never by another command.
"""

from __future__ import annotations

import sys
from typing import TYPE_CHECKING, NamedTuple

from jacobcli.cli import runtime
from jacobcli.cli.options import CommonArgs
from jacobcli.output.text import one_line, plain

if TYPE_CHECKING:
    from jacobcli.html_report.collect import CheckSection, DiffSection, SvdSettings
    from jacobcli.kinematics.configuration import Configuration
    from jacobcli.kinematics.robot import FrameRef, Robot

DEFAULT_SAMPLES = 200
"""Seeded random configurations a report adds to the reference one unless ``--samples``."""


class ReportArgs(NamedTuple):
    """``jacob report``'s own options (the shared ones are in :class:`CommonArgs`)."""

    output: str
    against: str | None
    svd: SvdSettings
    check: bool


def _frames(robot: Robot, common: CommonArgs) -> list[FrameRef]:
    """Each ``--frame`` (or the unique leaf link), with the note of a frame no joint moves."""
    names = common.frames or (None,)
    frames = []
    for name in names:
        frame = runtime.resolve_frame(robot, common._replace(frames=(name,) if name else ()))
        assert frame is not None
        frames.append(frame)
    return frames


def check_section(common: CommonArgs, frames: list[FrameRef]) -> CheckSection:
    """``jacob check FILE --frame ...`` as the command runs it (its configuration file too)."""
    from jacobcli.checks.registry import all_rules
    from jacobcli.cli.check_run import CheckArgs, Targets, check_report, config_lookup
    from jacobcli.html_report.collect import CheckSection
    from jacobcli.output.reporters import summary_line

    location = common.location or ""
    if location == "-":
        return CheckSection((), "", None, "not run: the input came from stdin (run jacob check)")
    args = CheckArgs(
        inputs=(location,),
        frames=tuple(f.name for f in frames),
        xacro=common.xacro,
        xacro_args=common.xacro_args,
        xacro_env=common.xacro_env,
        packages=common.packages,
        package_paths=common.package_paths,
        root_joint=common.root_joint,
        mimic=common.mimic,
        untrusted=common.untrusted,
    )
    rules = all_rules()
    configs = config_lookup(args, rules)
    report = check_report(
        args, rules, configs, configs.for_run(), Targets([location], frozenset(), [])
    )
    (result,) = report.files
    return CheckSection(result.findings, summary_line(report), int(report.exit_code()))


def diff_section(
    common: CommonArgs, robot: Robot, against: str, first: Configuration, seed: int
) -> DiffSection:
    """``jacob diff AGAINST INPUT`` with the diff's defaults, and both robots drawn."""
    from jacobcli.cli.cmd_diff import load_revision
    from jacobcli.html_report.collect import diff_section as collect_diff

    old = load_revision(against, common)
    runtime.warn(common, old.warnings, file=against)
    return collect_diff(
        old,
        robot,
        old_label=against,
        new_label=robot.description.display_name,
        first=first,
        reference=common.reference_frame(),
        seed=seed,
    )


def report_inputs(common: CommonArgs, args: ReportArgs) -> list[str]:
    """The files the report reads (``-o`` must never name one of them)."""
    return [p for p in (common.location, args.against) if p]


def write_page(text: str, output: str, inputs: list[str]) -> None:
    """Write the page to ``output`` atomically (``-``: stdout); say so if a link was replaced."""
    if output == "-":
        sys.stdout.write(text)
        return
    from jacobcli.output.files import write_file

    note = write_file(output, text, inputs, what="the report").note()
    if note:
        sys.stderr.write(f"jacob: warning: {plain(note)}\n")


def run(common: CommonArgs, args: ReportArgs) -> int:
    """Build and write the report; 0 when written (the findings are in the page)."""
    inputs = report_inputs(common, args)
    if args.output != "-":
        from jacobcli.output.files import check_target

        check_target(args.output, inputs)
    samples = DEFAULT_SAMPLES if common.samples is None else common.samples
    common = common._replace(samples=samples)
    robot = runtime.load_robot(common)
    frames = _frames(robot, common)
    reference = common.reference_frame()
    resolved = runtime.configurations(robot, common)
    warnings = list(robot.warnings) + list(resolved.warnings)
    warnings += [f.note for f in frames if f.note]
    if args.svd.task.mixed_units:
        from jacobcli.numerics.tasks import MIXED_UNITS_WARNING

        warnings.append(MIXED_UNITS_WARNING)
    runtime.warn(common, warnings, file=robot.description.display_name)
    from jacobcli.html_report.collect import ReportData, figures, frame_section
    from jacobcli.html_report.page import report_html

    configurations = resolved.configurations
    sections = [
        frame_section(robot, f, reference, configurations, args.svd, resolved.seed) for f in frames
    ]
    data = ReportData(
        robot=robot,
        reference=reference,
        configurations=configurations,
        model=sections[0].inspect,
        frames=tuple(sections),
        figures=tuple(figures(robot, configurations[0], sections)),
        check=check_section(common, frames) if args.check else None,
        diff=diff_section(common, robot, args.against, configurations[0], resolved.seed)
        if args.against
        else None,
        svd_settings=args.svd,
        seed=resolved.seed,
        warnings=tuple(warnings),
    )
    text = report_html(data)
    write_page(text, args.output, inputs)
    if args.output != "-":
        size = len(text.encode("utf-8"))
        sys.stderr.write(
            f"jacob: report written to {one_line(args.output)} ({size / 1024:.0f} KiB)\n"
        )
    return 0
