"""Options shared by the subcommands, declared once and injected into each command.

``@shared_options(...)`` adds the input, frame, configuration and output options to a command's
signature (Typer reads ``__signature__``) and hands the command one
:class:`~jacobcli.cli.common_args.CommonArgs` (re-exported here).
Nothing heavy is imported here: ``jacob --help`` must stay fast.
"""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any

import typer

from jacobcli.cli.common_args import CommonArgs, common_from, or_list
from jacobcli.errors import NonFiniteKinematicsError

__all__ = ["CommonArgs", "shared_options"]

INPUT = "Input"
FRAME = "Frame"
CONFIG = "Configuration"
OUTPUT = "Output"


def _p(name: str, annotation: Any, default: Any) -> inspect.Parameter:
    return inspect.Parameter(
        name, inspect.Parameter.KEYWORD_ONLY, default=default, annotation=annotation
    )


def _input_parameters() -> list[inspect.Parameter]:
    return [
        _p(
            "urdf",
            Annotated[
                str | None,
                typer.Option(
                    "--urdf",
                    metavar="FILE",
                    help="URDF or xacro file (or - for stdin).",
                    rich_help_panel=INPUT,
                ),
            ],
            None,
        ),
        _p(
            "xacro",
            Annotated[
                bool | None,
                typer.Option(
                    "--xacro/--no-xacro",
                    help="Force xacro expansion on or off (default: a .xacro name, or xacro "
                    "constructs in the file).",
                    rich_help_panel=INPUT,
                ),
            ],
            None,
        ),
        _p(
            "xacro_arg",
            Annotated[
                list[str],
                typer.Option(
                    "--xacro-arg",
                    metavar="NAME:=VALUE",
                    help="xacro argument name:=value (repeatable).",
                    rich_help_panel=INPUT,
                ),
            ],
            [],
        ),
        _p(
            "xacro_env",
            Annotated[
                list[str],
                typer.Option(
                    "--xacro-env",
                    metavar="NAME",
                    help="Pass environment variable NAME through to xacro ($(env)/$(optenv); "
                    "repeatable). xacro's environment is scrubbed otherwise.",
                    rich_help_panel=INPUT,
                ),
            ],
            [],
        ),
        _p(
            "package",
            Annotated[
                list[str],
                typer.Option(
                    "--package",
                    metavar="NAME=DIR",
                    help="Package location NAME=DIR for package:// and $(find) (repeatable).",
                    rich_help_panel=INPUT,
                ),
            ],
            [],
        ),
        _p(
            "package_path",
            Annotated[
                list[str],
                typer.Option(
                    "--package-path",
                    metavar="DIR",
                    help="Directory searched for package.xml files (repeatable).",
                    rich_help_panel=INPUT,
                ),
            ],
            [],
        ),
        _p(
            "root_joint",
            Annotated[
                str,
                typer.Option(
                    "--root-joint",
                    help="Root joint: fixed, free-flyer or planar.",
                    rich_help_panel=INPUT,
                ),
            ],
            "fixed",
        ),
        _p(
            "mimic",
            Annotated[
                bool,
                typer.Option(
                    "--mimic/--no-mimic",
                    help="Honour mimic joints (default) or treat them as independent.",
                    rich_help_panel=INPUT,
                ),
            ],
            True,
        ),
        _p(
            "override",
            Annotated[
                list[str],
                typer.Option(
                    "--override",
                    metavar="NAME.FIELD=VALUE",
                    help="What-if edit, the file unchanged (repeatable): JOINT.effort, "
                    "JOINT.velocity, JOINT.lower, JOINT.upper, JOINT.axis=X,Y,Z, LINK.mass, "
                    "LINK.com=X,Y,Z.",
                    rich_help_panel=INPUT,
                ),
            ],
            [],
        ),
        _p(
            "untrusted",
            Annotated[
                bool,
                typer.Option(
                    "--untrusted",
                    help="Treat the input as hostile: refuse xacro (also JACOB_UNTRUSTED=1).",
                    rich_help_panel=INPUT,
                ),
            ],
            False,
        ),
    ]


def _frame_parameters(multiple: bool) -> list[inspect.Parameter]:
    frame_help = "Frame name (link, fixed joint or joint)" + (" (repeatable)." if multiple else ".")
    return [
        _p(
            "frame",
            Annotated[
                list[str],
                typer.Option(
                    "--frame", "-f", metavar="FRAME", help=frame_help, rich_help_panel=FRAME
                ),
            ],
            [],
        ),
        _p(
            "reference",
            Annotated[
                str,
                typer.Option(
                    "--reference",
                    "-r",
                    help="local, world or local-world-aligned.",
                    rich_help_panel=FRAME,
                ),
            ],
            "local-world-aligned",
        ),
    ]


def _config_parameters(default_samples: int) -> list[inspect.Parameter]:
    return [
        _p(
            "q",
            Annotated[
                str | None,
                typer.Option(
                    "--q",
                    metavar="Q1,Q2,...",
                    help="Raw Pinocchio configuration v1,v2,... (length nq).",
                    rich_help_panel=CONFIG,
                ),
            ],
            None,
        ),
        _p(
            "joint",
            Annotated[
                list[str],
                typer.Option(
                    "--joint",
                    "-j",
                    metavar="NAME=VALUE",
                    help="Joint value NAME=VALUE in rad or m (repeatable; the rest neutral).",
                    rich_help_panel=CONFIG,
                ),
            ],
            [],
        ),
        _p(
            "q_file",
            Annotated[
                Path | None,
                typer.Option(
                    "--q-file",
                    help="JSON list of configurations / {joint: value} objects, or .npy.",
                    rich_help_panel=CONFIG,
                ),
            ],
            None,
        ),
        _p(
            "config",
            Annotated[
                str,
                typer.Option(
                    "--config", "-c", help="neutral, mid or random.", rich_help_panel=CONFIG
                ),
            ],
            "neutral",
        ),
        _p(
            "samples",
            Annotated[
                int | None,
                typer.Option(
                    "--samples",
                    "-n",
                    help="Add N seeded random configurations inside the limits"
                    + (
                        f" (default: {default_samples} when no --q, --joint or --q-file is given)."
                        if default_samples
                        else "."
                    ),
                    rich_help_panel=CONFIG,
                    show_default=False,
                ),
            ],
            None,
        ),
        _p(
            "seed",
            Annotated[
                int,
                typer.Option(
                    "--seed", help="Seed for random configurations.", rich_help_panel=CONFIG
                ),
            ],
            0,
        ),
        _p(
            "degrees",
            Annotated[
                bool,
                typer.Option(
                    "--degrees",
                    help="Angles given in --q/--joint/--q-file are in degrees.",
                    rich_help_panel=CONFIG,
                ),
            ],
            False,
        ),
        _p(
            "strict_limits",
            Annotated[
                bool,
                typer.Option(
                    "--strict-limits",
                    help="A configuration outside the joint limits is an error.",
                    rich_help_panel=CONFIG,
                ),
            ],
            False,
        ),
    ]


def _output_parameters(formats: tuple[str, ...]) -> list[inspect.Parameter]:
    return [
        _p(
            "format",
            Annotated[
                str,
                typer.Option("--format", "-F", help=or_list(formats) + ".", rich_help_panel=OUTPUT),
            ],
            "table",
        ),
        _p(
            "json_flag",
            Annotated[
                bool,
                typer.Option("--json", help="Shorthand for --format json.", rich_help_panel=OUTPUT),
            ],
            False,
        ),
        _p(
            "color",
            Annotated[
                str,
                typer.Option(
                    "--color",
                    help="auto, always or never (NO_COLOR is honoured).",
                    rich_help_panel=OUTPUT,
                ),
            ],
            "auto",
        ),
    ]


_SHARED_NAMES = {
    "urdf",
    "xacro",
    "xacro_arg",
    "xacro_env",
    "package",
    "package_path",
    "root_joint",
    "mimic",
    "untrusted",
    "override",
    "frame",
    "reference",
    "q",
    "joint",
    "q_file",
    "config",
    "samples",
    "seed",
    "degrees",
    "strict_limits",
    "format",
    "json_flag",
    "color",
}


def shared_options(
    *,
    frame: bool = True,
    multiple_frames: bool = False,
    configuration: bool = True,
    default_samples: int = 0,
    formats: tuple[str, ...] = ("table", "json"),
    output: bool = True,
) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Decorate a command ``f(common: CommonArgs, ...)`` with the shared options.

    The command keeps its own parameters; a positional ``PATH`` argument is added first.
    ``formats`` are the values ``--format`` accepts; without ``output``, a command that writes
    its own kind of file has no ``--format``, ``--json`` or ``--color``.
    """

    def decorate(func: Callable[..., Any]) -> Callable[..., Any]:
        own = [
            p
            for p in inspect.signature(func, eval_str=True).parameters.values()
            if p.name != "common"
        ]
        path_param = inspect.Parameter(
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
        shared = _input_parameters() + (_output_parameters(formats) if output else [])
        if frame:
            shared += _frame_parameters(multiple_frames)
        if configuration:
            shared += _config_parameters(default_samples)
        parameters = (
            [path_param] + [p.replace(kind=inspect.Parameter.KEYWORD_ONLY) for p in own] + shared
        )

        @functools.wraps(func)
        def wrapper(**kwargs: Any) -> Any:
            shared_values = {k: kwargs.pop(k) for k in list(kwargs) if k in _SHARED_NAMES}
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
