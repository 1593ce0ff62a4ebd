"""The shared options of every subcommand as parsed, and the library requests they make.

:func:`common_from` turns the values Typer parsed (see :mod:`jacobcli.cli.options`) into one
:class:`CommonArgs`. Nothing heavy is imported here: ``jacob --help`` must stay fast.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Any, NamedTuple

from jacobcli.cli import budget
from jacobcli.errors import UsageError

DEPRECATED_CONFIG = (
    "--config (-c) NAME is deprecated: use --at NAME (--config will name a configuration file)"
)


class CommonArgs(NamedTuple):
    """The shared options as parsed; turned into library requests by the helpers below."""

    location: str | None = None
    xacro: bool | None = None
    xacro_args: tuple[str, ...] = ()
    xacro_env: tuple[str, ...] = ()
    packages: tuple[str, ...] = ()
    package_paths: tuple[str, ...] = ()
    root_joint: str | None = None
    """None: not given (``fixed``, or the configured robot's for ``check``)."""
    mimic: bool | None = None
    untrusted: bool = False
    overrides: tuple[str, ...] = ()
    frames: tuple[str, ...] = ()
    reference: str | None = None
    """None: not given (local-world-aligned, or what a compared file declares)."""
    q: str | None = None
    joints: tuple[str, ...] = ()
    q_file: Path | None = None
    config: str = "neutral"
    samples: int | None = None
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
        from jacobcli.loading.overrides import parse_overrides

        if not self.location:
            raise UsageError("no input: pass a URDF/xacro path, --urdf PATH, or - for stdin")
        budget.note_input("<stdin>" if self.location == "-" else self.location)
        untrusted = self.untrusted or os.environ.get("JACOB_UNTRUSTED", "") not in ("", "0")
        return LoadOptions(
            location=self.location,
            xacro=self.xacro,
            xacro_args=parse_xacro_args(self.xacro_args),
            xacro_env=self.xacro_env,
            packages=self.packages,
            package_paths=self.package_paths,
            root_joint=self.root_joint or "fixed",
            mimic=True if self.mimic is None else self.mimic,
            untrusted=untrusted,
            overrides=parse_overrides(self.overrides),
        )

    def _sample_count(self, default_samples: int) -> int:
        """``--samples`` if given; else the command's default, unless configurations were given."""
        if self.samples is not None:
            return self.samples
        explicit = self.q is not None or bool(self.joints) or self.q_file is not None
        return 0 if explicit else default_samples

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
            samples=self._sample_count(default_samples),
            seed=self.seed,
            degrees=self.degrees,
            strict_limits=self.strict_limits,
        )

    def reference_frame(self) -> Any:
        """The parsed :class:`jacobcli.kinematics.reference.Reference`."""
        from jacobcli.kinematics.reference import Reference

        try:
            return Reference.parse(self.reference or "local-world-aligned")
        except ValueError as error:
            raise UsageError(f"--reference: {error}") from error


def or_list(names: tuple[str, ...]) -> str:
    """``table or json``, ``table, json, dot or mermaid``."""
    return ", ".join(names[:-1]) + " or " + names[-1] if len(names) > 1 else names[0]


def common_from(
    values: dict[str, Any], path: str | None, formats: tuple[str, ...] = ("table", "json")
) -> CommonArgs:
    """The :class:`CommonArgs` of the shared options' values as Typer passed them.

    ``path`` is the positional input; ``--urdf`` may repeat it but not contradict it;
    ``formats`` are the ``--format`` values the command accepts (Typer checked choices and
    ranges already). The deprecated ``--config NAME`` is ``--at NAME``, with a note on stderr.

    Raises:
        UsageError: Two different inputs, or ``--at`` and ``--config`` disagreeing.
    """
    urdf = values.get("urdf")
    if urdf and path and urdf != path:
        raise UsageError(f"two inputs given: '{path}' and --urdf '{urdf}'")
    fmt = "json" if values.get("json_flag") else values.get("format") or formats[0]
    if fmt not in formats:
        raise UsageError(f"--format must be {or_list(formats)}, got '{fmt}'")
    overrides = tuple(values.get("override", ()))
    if overrides:  # refused before any loading (exit 2)
        from jacobcli.loading.overrides import parse_overrides

        parse_overrides(overrides)
    given = [
        option
        for option, value in (
            ("--q", values.get("q")),
            ("--joint", values.get("joint")),
            ("--q-file", values.get("q_file")),
            ("--at", values.get("at") or values.get("config")),
        )
        if value
    ]
    if len(given) > 1:
        raise UsageError(
            f"{' and '.join(given)} both give the configuration: pass one of --q, --joint "
            "(repeatable), --q-file or --at (--samples adds random ones to any of them)"
        )
    keyword, deprecated = values.get("at"), values.get("config")
    if deprecated is not None:
        sys.stderr.write(f"jacob: warning: {DEPRECATED_CONFIG}\n")
        if keyword is not None and keyword != deprecated:
            raise UsageError(f"--at {keyword} and --config {deprecated} disagree")
        keyword = deprecated
    return CommonArgs(
        location=urdf or path,
        xacro=values.get("xacro"),
        xacro_args=tuple(values.get("xacro_arg", ())),
        xacro_env=tuple(values.get("xacro_env", ())),
        packages=tuple(values.get("package", ())),
        package_paths=tuple(values.get("package_path", ())),
        root_joint=values.get("root_joint"),
        mimic=values.get("mimic"),
        untrusted=values.get("untrusted", False),
        overrides=overrides,
        frames=tuple(values.get("frame", ())),
        reference=values.get("reference"),
        q=values.get("q"),
        joints=tuple(values.get("joint", ())),
        q_file=values.get("q_file"),
        config=keyword or "neutral",
        samples=values.get("samples"),
        seed=values.get("seed") or 0,
        degrees=values.get("degrees", False),
        strict_limits=values.get("strict_limits", False),
        format=fmt,
        color=values.get("color", "auto"),
    )
