"""Every option two or more commands share, declared once, and the groups commands compose.

A flag means one thing in every command: it is declared here once (its names, type, choices
or range, help text and default) and commands take it from here, ``check`` and ``diff``
included; ``tests/test_cli_surface.py`` walks every command and fails when a flag has two
meanings, two defaults or two help texts. ``@shared_options(...)`` adds the input, frame,
configuration, sampling and output groups to a command's signature (Typer reads
``__signature__``) and hands the command one :class:`~jacobcli.cli.common_args.CommonArgs`.

Choices are ``Literal`` types and numbers carry a :class:`~jacobcli.bounds.Bound`, so
``--help`` shows them (``--reference <local|world|local-world-aligned>``) and
:mod:`jacobcli.cli.plain_params` refuses other values in one wording. Nothing heavy is imported
here: ``jacob --help`` must stay fast.
"""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Annotated, Any, Literal

import typer

from jacobcli import bounds
from jacobcli.bounds import BadValue, Bound
from jacobcli.cli.common_args import CommonArgs, common_from
from jacobcli.errors import NonFiniteKinematicsError

__all__ = ["CommonArgs", "bounded", "shared_options"]

INPUT = "Input"
FRAME = "Frame"
CONFIG = "Configuration"
OUTPUT = "Output"

RootJoint = Literal["fixed", "free-flyer", "planar"]
ReferenceName = Literal["local", "world", "local-world-aligned"]
Keyword = Literal["neutral", "mid", "random"]
Color = Literal["auto", "always", "never"]
ANALYSIS_FORMATS = ("table", "json")


def bound_check(bound: Bound) -> Callable[[Any, Any, Any], Any]:
    """An option callback checking a number against ``bound`` (kept as its ``bound``).

    With Typer 0.29 the value was already checked while it was converted
    (:mod:`jacobcli.cli.plain_params` reads the ``bound``); older Typers convert with Click
    and the check happens here.
    """

    def check(ctx: Any, param: Any, value: Any) -> Any:
        if value is None:
            return value
        try:
            return bound.convert(value)
        except BadValue as error:
            raise typer.BadParameter(str(error), ctx=ctx, param=param) from None

    check.bound = bound  # type: ignore[attr-defined]
    return check


def bounded(bound: Bound, *names: str, help: str, **settings: Any) -> Any:
    """A ``typer.Option`` for a number in ``bound``; ``--help`` shows the range."""
    return typer.Option(
        *names, help=f"{help} [{bound.describe()}]", callback=bound_check(bound), **settings
    )


# The options commands share, each declared once. A command's own options stay in its module.

Urdf = Annotated[
    str | None,
    typer.Option(
        "--urdf", metavar="FILE", help="URDF or xacro file (or - for stdin).", rich_help_panel=INPUT
    ),
]
Xacro = Annotated[
    bool | None,
    typer.Option(
        "--xacro/--no-xacro",
        help="Force xacro expansion on or off (default: a .xacro name, or xacro constructs in "
        "the file).",
        rich_help_panel=INPUT,
        show_default=False,
    ),
]
XacroArg = Annotated[
    list[str],
    typer.Option(
        "--xacro-arg",
        metavar="NAME:=VALUE",
        help="xacro argument name:=value (repeatable).",
        rich_help_panel=INPUT,
    ),
]
XacroEnv = Annotated[
    list[str],
    typer.Option(
        "--xacro-env",
        metavar="NAME",
        help="Pass environment variable NAME through to xacro ($(env)/$(optenv); repeatable). "
        "xacro's environment is scrubbed otherwise.",
        rich_help_panel=INPUT,
    ),
]
Package = Annotated[
    list[str],
    typer.Option(
        "--package",
        metavar="NAME=DIR",
        help="Package location NAME=DIR for package:// and $(find) (repeatable).",
        rich_help_panel=INPUT,
    ),
]
PackagePath = Annotated[
    list[str],
    typer.Option(
        "--package-path",
        metavar="DIR",
        help="Directory searched for package.xml files (repeatable).",
        rich_help_panel=INPUT,
    ),
]
RootJointOption = Annotated[
    RootJoint | None,
    typer.Option(
        "--root-joint",
        help="Root joint of the model (default: fixed, or the robot's entry in the "
        "configuration file for check).",
        rich_help_panel=INPUT,
        show_default=False,
    ),
]
Mimic = Annotated[
    bool | None,
    typer.Option(
        "--mimic/--no-mimic",
        help="Honour mimic joints (default) or treat them as independent.",
        rich_help_panel=INPUT,
        show_default=False,
    ),
]
Untrusted = Annotated[
    bool,
    typer.Option(
        "--untrusted",
        help="Treat the input as hostile: refuse xacro (also JACOB_UNTRUSTED=1).",
        rich_help_panel=INPUT,
    ),
]
Override = Annotated[
    list[str],
    typer.Option(
        "--override",
        metavar="NAME.FIELD=VALUE",
        help="What-if edit, the file unchanged (repeatable): JOINT.effort, JOINT.velocity, "
        "JOINT.lower, JOINT.upper, JOINT.axis=X,Y,Z, LINK.mass, LINK.com=X,Y,Z (diff: NEW only).",
        rich_help_panel=INPUT,
    ),
]
Frames = Annotated[
    list[str],
    typer.Option(
        "--frame",
        "-f",
        metavar="FRAME",
        help="Frame: a link, fixed joint or joint name (repeatable where a command takes "
        "several; default: the leaf link, or every leaf link).",
        rich_help_panel=FRAME,
    ),
]
ReferenceOption = Annotated[
    ReferenceName | None,
    typer.Option(
        "--reference",
        "-r",
        help="Frame that Jacobians, twists and wrenches are expressed in (default: "
        "local-world-aligned; compare: the file's, else local-world-aligned).",
        rich_help_panel=FRAME,
        show_default=False,
    ),
]
Q = Annotated[
    str | None,
    typer.Option(
        "--q",
        metavar="Q1,Q2,...",
        help="Raw Pinocchio configuration v1,v2,... (length nq).",
        rich_help_panel=CONFIG,
    ),
]
Joint = Annotated[
    list[str],
    typer.Option(
        "--joint",
        "-j",
        metavar="NAME=VALUE",
        help="Joint value NAME=VALUE in rad or m (repeatable; the rest neutral).",
        rich_help_panel=CONFIG,
    ),
]
QFile = Annotated[
    Path | None,
    typer.Option(
        "--q-file",
        help="JSON list of configurations / {joint: value} objects, or .npy.",
        rich_help_panel=CONFIG,
    ),
]
At = Annotated[
    Keyword | None,
    typer.Option(
        "--at",
        help="Named configuration (default: neutral).",
        rich_help_panel=CONFIG,
        show_default=False,
    ),
]
DeprecatedConfig = Annotated[
    Keyword | None,
    typer.Option(
        "--config",
        "-c",
        help="Deprecated spelling of --at (--config will name a configuration file).",
        hidden=True,
        show_default=False,
    ),
]
Samples = Annotated[
    int | None,
    bounded(
        bounds.SAMPLES,
        "--samples",
        "-n",
        help="Number of seeded random configurations inside the limits (default: the "
        "command's, see its description).",
        rich_help_panel=CONFIG,
        show_default=False,
    ),
]
Seed = Annotated[
    int | None,
    bounded(
        bounds.SEED,
        "--seed",
        help="Seed of the random configurations (default: 0).",
        rich_help_panel=CONFIG,
        show_default=False,
    ),
]
Degrees = Annotated[
    bool,
    typer.Option(
        "--degrees",
        help="Angles given in --q/--joint/--q-file are in degrees.",
        rich_help_panel=CONFIG,
    ),
]
StrictLimits = Annotated[
    bool,
    typer.Option(
        "--strict-limits",
        help="A configuration outside the joint limits is an error.",
        rich_help_panel=CONFIG,
    ),
]
JsonFlag = Annotated[
    bool, typer.Option("--json", help="Shorthand for --format json.", rich_help_panel=OUTPUT)
]
ColorOption = Annotated[
    Color,
    typer.Option(
        "--color", help="Colour the output (NO_COLOR is honoured).", rich_help_panel=OUTPUT
    ),
]
FORMAT_HELP = "Output format."
TASK_HELP = (
    "Task rows: all, linear, angular or a list such as vx,vy,wz (default: all; ik-step: linear "
    "for a position-only target)."
)
Task = Annotated[
    str | None, typer.Option("--task", "-t", metavar="ROWS", help=TASK_HELP, show_default=False)
]
LengthScale = Annotated[
    float | None,
    bounded(
        bounds.POSITIVE,
        "--length-scale",
        help="Metres L: angular task rows are multiplied by L.",
        show_default=False,
    ),
]
NearSingular = Annotated[
    float,
    bounded(
        bounds.NON_NEGATIVE, "--near-singular", help="Near-singular when sigma_min is below this."
    ),
]
RankTol = Annotated[
    float,
    bounded(
        bounds.FRACTION,
        "--rank-tol",
        help="Relative rank tolerance: sigma counts if > tol*sigma_max.",
    ),
]
Atol = Annotated[
    float | None,
    bounded(
        bounds.NON_NEGATIVE,
        "--atol",
        help="Absolute tolerance (default 1e-6).",
        show_default=False,
    ),
]
Rtol = Annotated[
    float | None,
    bounded(
        bounds.NON_NEGATIVE,
        "--rtol",
        help="Relative tolerance: an entry may differ by atol + rtol * |J| (fd-check: the "
        "largest |J|, default 1e-5; compare: each entry, default 1e-6).",
        show_default=False,
    ),
]
Output = Annotated[
    Path | None,
    typer.Option(
        "--output",
        "-o",
        metavar="FILE",
        help="Write the output to FILE (default: stdout; report: report.html; - for stdout).",
        show_default=False,
    ),
]
ShowAll = Annotated[
    bool,
    typer.Option("--all", help="Show everything: every rule (rule), every configuration (svd)."),
]


def format_option(formats: Sequence[str], default: str | None = "table") -> Any:
    """The ``--format`` annotation of a command whose output formats are ``formats``."""
    choice = Literal[tuple(formats)]  # type: ignore[valid-type]
    annotation: Any = choice | None if default is None else choice
    return Annotated[
        annotation, typer.Option("--format", "-F", help=FORMAT_HELP, rich_help_panel=OUTPUT)
    ]


def _p(name: str, annotation: Any, default: Any) -> inspect.Parameter:
    return inspect.Parameter(
        name, inspect.Parameter.KEYWORD_ONLY, default=default, annotation=annotation
    )


def input_parameters(*, urdf: bool = True) -> list[inspect.Parameter]:
    """The input group: the file, xacro, packages, root joint, mimic, untrusted."""
    group = [
        _p("xacro", Xacro, None),
        _p("xacro_arg", XacroArg, []),
        _p("xacro_env", XacroEnv, []),
        _p("package", Package, []),
        _p("package_path", PackagePath, []),
        _p("root_joint", RootJointOption, None),
        _p("mimic", Mimic, None),
        _p("untrusted", Untrusted, False),
        _p("override", Override, []),
    ]
    return ([_p("urdf", Urdf, None)] if urdf else []) + group


def frame_parameters(*, reference: bool = True) -> list[inspect.Parameter]:
    """The frame group: ``--frame`` and ``--reference``."""
    group = [_p("frame", Frames, [])]
    return group + ([_p("reference", ReferenceOption, None)] if reference else [])


def sampling_parameters() -> list[inspect.Parameter]:
    """``--samples`` and ``--seed`` (commands that draw random configurations)."""
    return [_p("samples", Samples, None), _p("seed", Seed, None)]


def configuration_parameters() -> list[inspect.Parameter]:
    """The configuration group: ``--q``, ``--joint``, ``--q-file``, ``--at``, samples, units."""
    return [
        _p("q", Q, None),
        _p("joint", Joint, []),
        _p("q_file", QFile, None),
        _p("at", At, None),
        _p("config", DeprecatedConfig, None),
        *sampling_parameters(),
        _p("degrees", Degrees, False),
        _p("strict_limits", StrictLimits, False),
    ]


def output_parameters(
    formats: Sequence[str], default: str | None = "table"
) -> list[inspect.Parameter]:
    """The output group: ``--format`` (of ``formats``), ``--json`` and ``--color``."""
    return [
        _p("format", format_option(formats, default), default),
        _p("json_flag", JsonFlag, False),
        _p("color", ColorOption, "auto"),
    ]


SHARED_NAMES = frozenset(
    p.name
    for p in (
        *input_parameters(),
        *frame_parameters(),
        *configuration_parameters(),
        *output_parameters(ANALYSIS_FORMATS),
    )
)


def _path_parameter() -> inspect.Parameter:
    return inspect.Parameter(
        "path",
        inspect.Parameter.POSITIONAL_OR_KEYWORD,
        default=None,
        annotation=Annotated[
            str | None,
            typer.Argument(
                metavar="FILE", help="URDF or xacro file, or - for stdin.", show_default=False
            ),
        ],
    )


def shared_options(
    *,
    frame: bool = True,
    configuration: bool = True,
    formats: tuple[str, ...] = ANALYSIS_FORMATS,
    output: bool = True,
) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Decorate a command ``f(common: CommonArgs, ...)`` with the shared option groups.

    The command keeps its own parameters; a positional ``FILE`` argument is added first.
    ``formats`` are the values ``--format`` accepts; without ``output``, a command that writes
    its own kind of file has no ``--format``, ``--json`` or ``--color``.
    """

    def decorate(func: Callable[..., Any]) -> Callable[..., Any]:
        own = [
            p
            for p in inspect.signature(func, eval_str=True).parameters.values()
            if p.name != "common"
        ]
        shared = input_parameters() + (output_parameters(formats) if output else [])
        if frame:
            shared += frame_parameters()
        if configuration:
            shared += configuration_parameters()
        parameters = (
            [_path_parameter()]
            + [p.replace(kind=inspect.Parameter.KEYWORD_ONLY) for p in own]
            + shared
        )

        @functools.wraps(func)
        def wrapper(**kwargs: Any) -> Any:
            shared_values = {k: kwargs.pop(k) for k in list(kwargs) if k in SHARED_NAMES}
            path = kwargs.pop("path", None)
            common = common_from(shared_values, path, formats)
            try:
                return func(common=common, **kwargs)
            except NonFiniteKinematicsError as error:  # from numerics, which know no file
                if error.file is None and common.location:
                    error.file = "<stdin>" if common.location == "-" else common.location
                raise

        wrapper.__signature__ = inspect.Signature(parameters)  # type: ignore[attr-defined]
        wrapper.__annotations__ = {p.name: p.annotation for p in parameters}
        return wrapper

    return decorate
