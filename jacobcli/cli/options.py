"""Options shared by the subcommands, declared once and injected into each command.

``@shared_options(...)`` adds the input, frame, configuration and output options to a command's
signature (Typer reads ``__signature__``) and hands the command one :class:`CommonArgs`.
Nothing heavy is imported here: ``jacob --help`` must stay fast.
"""

from __future__ import annotations

import functools
import inspect
import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any

import typer

from jacobcli.cli import budget
from jacobcli.errors import UsageError

INPUT = "Input"
FRAME = "Frame"
CONFIG = "Configuration"
OUTPUT = "Output"


@dataclass(frozen=True)
class CommonArgs:
    """The shared options as parsed; turned into library requests by the helpers below."""

    location: str | None = None
    xacro: bool | None = None
    xacro_args: tuple[str, ...] = ()
    packages: tuple[str, ...] = ()
    package_paths: tuple[str, ...] = ()
    root_joint: str = "fixed"
    mimic: bool = True
    untrusted: bool = False
    frames: tuple[str, ...] = ()
    reference: str = "local-world-aligned"
    q: str | None = None
    joints: tuple[str, ...] = ()
    q_file: Path | None = None
    config: str = "neutral"
    samples: int = 0
    seed: int = 0
    degrees: bool = False
    strict_limits: bool = False
    format: str = "table"
    color: str = "auto"

    @property
    def frame(self) -> str | None:
        """The single --frame given (commands that take one frame)."""
        return self.frames[0] if self.frames else None

    @property
    def json(self) -> bool:
        """True when machine output was asked for."""
        return self.format == "json"

    def load_options(self) -> Any:
        """A :class:`jacobcli.loading.loader.LoadOptions` for the input."""
        from jacobcli.loading.loader import LoadOptions, parse_xacro_args

        if not self.location:
            raise UsageError("no input: pass a URDF/xacro path, --urdf PATH, or - for stdin")
        budget.note_input("<stdin>" if self.location == "-" else self.location)
        untrusted = self.untrusted or os.environ.get("JACOB_UNTRUSTED", "") not in ("", "0")
        return LoadOptions(
            location=self.location,
            xacro=self.xacro,
            xacro_args=parse_xacro_args(self.xacro_args),
            packages=self.packages,
            package_paths=self.package_paths,
            root_joint=self.root_joint,
            mimic=self.mimic,
            untrusted=untrusted,
        )

    def configuration_request(self, *, default_samples: int = 0) -> Any:
        """A :class:`jacobcli.kinematics.configuration.ConfigurationRequest`."""
        from jacobcli.kinematics.configuration import (
            ConfigurationRequest,
            parse_joint_assignments,
            parse_q_text,
        )

        return ConfigurationRequest(
            keyword=self.config,
            q_values=parse_q_text(self.q) if self.q is not None else None,
            joint_values=parse_joint_assignments(self.joints) if self.joints else None,
            q_file=self.q_file,
            samples=self.samples if self.samples >= 0 else default_samples,
            seed=self.seed,
            degrees=self.degrees,
            strict_limits=self.strict_limits,
        )

    def reference_frame(self) -> Any:
        """The parsed :class:`jacobcli.kinematics.reference.Reference`."""
        from jacobcli.kinematics.reference import Reference

        try:
            return Reference.parse(self.reference)
        except ValueError as error:
            raise UsageError(str(error)) from error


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
                    "--urdf", help="URDF or xacro file (or - for stdin).", rich_help_panel=INPUT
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
                    help="Force xacro expansion on or off (default: by extension).",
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
                    help="xacro argument name:=value (repeatable).",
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
                list[str], typer.Option("--frame", "-f", help=frame_help, rich_help_panel=FRAME)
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
                int,
                typer.Option(
                    "--samples",
                    "-n",
                    help="Add N seeded random configurations inside the limits.",
                    rich_help_panel=CONFIG,
                ),
            ],
            default_samples,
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


def _output_parameters() -> list[inspect.Parameter]:
    return [
        _p(
            "format",
            Annotated[
                str, typer.Option("--format", "-F", help="table or json.", rich_help_panel=OUTPUT)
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
    "package",
    "package_path",
    "root_joint",
    "mimic",
    "untrusted",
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


def _common_from(values: dict[str, Any], path: str | None) -> CommonArgs:
    urdf = values.get("urdf")
    if urdf and path and urdf != path:
        raise UsageError(f"two inputs given: '{path}' and --urdf '{urdf}'")
    fmt = "json" if values.get("json_flag") else values.get("format", "table")
    if fmt not in ("table", "json"):
        raise UsageError(f"--format must be table or json, got '{fmt}'")
    for name in ("samples", "seed"):  # checked here: bounds on the option would cost pydantic
        if values.get(name, 0) < 0:
            raise UsageError(f"--{name} must be >= 0, got {values[name]}")
    color = values.get("color", "auto")
    if color not in ("auto", "always", "never"):
        raise UsageError(f"--color must be auto, always or never, got '{color}'")
    return CommonArgs(
        location=urdf or path,
        xacro=values.get("xacro"),
        xacro_args=tuple(values.get("xacro_arg", ())),
        packages=tuple(values.get("package", ())),
        package_paths=tuple(values.get("package_path", ())),
        root_joint=values.get("root_joint", "fixed"),
        mimic=values.get("mimic", True),
        untrusted=values.get("untrusted", False),
        frames=tuple(values.get("frame", ())),
        reference=values.get("reference", "local-world-aligned"),
        q=values.get("q"),
        joints=tuple(values.get("joint", ())),
        q_file=values.get("q_file"),
        config=values.get("config", "neutral"),
        samples=values.get("samples", 0),
        seed=values.get("seed", 0),
        degrees=values.get("degrees", False),
        strict_limits=values.get("strict_limits", False),
        format=fmt,
        color=color,
    )


def shared_options(
    *,
    frame: bool = True,
    multiple_frames: bool = False,
    configuration: bool = True,
    default_samples: int = 0,
) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Decorate a command ``f(common: CommonArgs, ...)`` with the shared options.

    The command keeps its own parameters; a positional ``PATH`` argument is added first.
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
                typer.Argument(help="URDF or xacro file, or - for stdin.", show_default=False),
            ],
        )
        shared = _input_parameters() + _output_parameters()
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
            return func(common=_common_from(shared_values, path), **kwargs)

        wrapper.__signature__ = inspect.Signature(parameters)  # type: ignore[attr-defined]
        wrapper.__annotations__ = {p.name: p.annotation for p in parameters}
        return wrapper

    return decorate
