"""The Typer application: global options and the static table of subcommands.

Each subcommand lives in its own ``cmd_<name>`` module, imported and built only when used:
``jacob inspect`` builds one command, not twelve, and ``jacob --help`` lists them all from
:data:`COMMAND_TABLE` without importing any (Typer's introspection of twelve signatures is
most of the cost of ``--help``).
"""

from __future__ import annotations

import importlib
from collections.abc import Iterator, Mapping, MutableMapping
from typing import Annotated, Any, NamedTuple

import typer
from typer.core import TyperCommand, TyperGroup

from jacobcli import __version__, bounds
from jacobcli.cli import plain_params


class CommandEntry(NamedTuple):
    """One subcommand: its name, help, and where its function lives (imported when it runs)."""

    name: str
    module: str
    """The ``jacobcli.cli`` module holding the command function."""
    function: str
    help: str
    short_help: str | None = None


COMMAND_TABLE = (
    CommandEntry(
        "inspect",
        "cmd_inspect",
        "inspect_command",
        "Show the model, joints, tree, frames and a frame's Jacobian.",
    ),
    CommandEntry(
        "svd",
        "cmd_svd",
        "svd_command",
        "Where is the robot singular? SVD, rank, conditioning, directions.",
        "Where is the robot singular? SVD, rank and conditioning.",
    ),
    CommandEntry(
        "ik-step",
        "cmd_ik_step",
        "ik_step_command",
        "One damped least-squares velocity IK step toward a twist or pose.",
        "One damped least-squares IK step toward a twist or pose.",
    ),
    CommandEntry(
        "torque",
        "cmd_torque",
        "torque_command",
        "Joint torques of a wrench (and gravity) against effort limits.",
    ),
    CommandEntry(
        "fd-check",
        "cmd_fd_check",
        "fd_check_command",
        "Check a frame Jacobian against manifold finite differences.",
    ),
    CommandEntry(
        "compare",
        "cmd_compare",
        "compare_command",
        "Check a Jacobian computed elsewhere; diagnose its convention mistakes.",
        "Check a Jacobian computed elsewhere; diagnose its mistakes.",
    ),
    CommandEntry(
        "diff",
        "cmd_diff",
        "diff_command",
        "Kinematic regression between two descriptions (files or git:REV:path).",
        "Kinematic regression between two revisions of a robot.",
    ),
    CommandEntry(
        "report",
        "cmd_report",
        "report_command",
        "Write a self-contained HTML report of a robot's kinematics (tree, 3-D stick figure, "
        "Jacobian, SVD, FD, check findings) at the reference configuration and --samples "
        "seeded ones (default 200).",
        "Write a self-contained HTML report of a robot's kinematics.",
    ),
    CommandEntry(
        "check",
        "cmd_check",
        "check_command",
        "Check robot descriptions and their Jacobians (the CI gate): exit 1 on findings.",
        "Check robot descriptions and their Jacobians (the CI gate).",
    ),
    CommandEntry(
        "rule", "cmd_rule", "rule_command", "Explain a jacob check rule, or list them all (--all)."
    ),
    CommandEntry(
        "schema",
        "cmd_schema",
        "schema_command",
        "Print the JSON Schema of a command's JSON output or of the configuration.",
    ),
    CommandEntry(
        "expand",
        "cmd_expand",
        "expand_command",
        "Print the URDF jacob checks (xacro expanded), for debugging.",
    ),
)
"""Every subcommand, in ``--help`` order. ``jacob --help`` lists them from this table alone;
a command's module is imported only when that command is looked up (to run it or show its
own ``--help``)."""
COMMANDS = {entry.name: entry for entry in COMMAND_TABLE}
COMMAND_MODULES = tuple(entry.module for entry in COMMAND_TABLE)


def build_command(name: str) -> Any:
    """Import ``name``'s module and build its click command (simple options coerced plainly)."""
    entry = COMMANDS[name]
    single = typer.Typer(
        add_completion=False, pretty_exceptions_enable=False, rich_markup_mode=None
    )
    function = getattr(importlib.import_module(f"jacobcli.cli.{entry.module}"), entry.function)
    single.command(entry.name, help=entry.help, short_help=entry.short_help)(function)
    command = typer.main.get_command(single)
    plain_params.install([command])
    return command


def command_summary(name: str) -> TyperCommand:
    """A parameterless stand-in for ``name`` carrying its help, to list it in ``--help``."""
    entry = COMMANDS[name]
    return TyperCommand(entry.name, help=entry.help, short_help=entry.short_help)


class LazyCommands(MutableMapping[str, Any]):
    """The group's subcommands by name, each built on first access."""

    def __init__(self, names: Mapping[str, Any], built: Mapping[str, Any]) -> None:
        self._names = list(names)
        self._built = dict(built)

    def __getitem__(self, name: str) -> Any:
        if name not in self._built:
            if name not in self._names:
                raise KeyError(name)
            self._built[name] = build_command(name)
        return self._built[name]

    def __setitem__(self, name: str, command: Any) -> None:
        if name not in self._names:
            self._names.append(name)
        self._built[name] = command

    def __delitem__(self, name: str) -> None:
        self._names.remove(name)
        self._built.pop(name, None)

    def __iter__(self) -> Iterator[str]:
        return iter(list(self._names))

    def summary(self, name: str) -> Any:
        """The built command, or a stand-in with its help (nothing is built)."""
        if name in self._built:
            return self._built[name]
        return command_summary(name) if name in self._names else None

    def __len__(self) -> int:
        return len(self._names)


class JacobGroup(TyperGroup):
    """The root command group; its commands' simple options are coerced without pydantic.

    The help options are made per context, so they are converted when first asked for.
    """

    def __init__(self, **attrs: Any) -> None:
        super().__init__(**attrs)
        self._listing = False
        plain_params.install([self])
        self.commands = LazyCommands(COMMANDS, self.commands)

    def list_commands(self, ctx: Any) -> list[str]:
        """The subcommand names, in registration order (none is built)."""
        return list(self.commands)

    def format_commands(self, ctx: Any, formatter: Any) -> None:
        """The command list of ``--help``, from each command's registered help."""
        self._listing = True
        try:
            super().format_commands(ctx, formatter)
        finally:
            self._listing = False

    def get_command(self, ctx: Any, cmd_name: str) -> Any:
        """The subcommand (while ``--help`` lists them: a summary, nothing built)."""
        commands = self.commands
        if self._listing and isinstance(commands, LazyCommands):
            return commands.summary(cmd_name)
        return super().get_command(ctx, cmd_name)

    def get_params(self, ctx: Any) -> Any:
        """The group's options with plain coercion, the completion options included (Typer
        appends ``--install-completion`` and ``--show-completion`` after construction)."""
        params = super().get_params(ctx)
        for param in params:
            plain_params.install_parameter(param)
        return params

    def get_help_option(self, ctx: Any) -> Any:
        """The group's ``--help``, with plain coercion."""
        return plain_params.install_parameter(super().get_help_option(ctx))

    def resolve_command(self, ctx: Any, args: list[str]) -> Any:
        """The subcommand, its ``--help`` given plain coercion."""
        name, command, rest = super().resolve_command(ctx, args)
        if command is not None:
            plain_params.install_parameter(command.get_help_option(ctx))
        return name, command, rest


def _version(value: bool) -> None:
    if value:
        typer.echo(f"jacob {__version__}")
        raise typer.Exit(0)


def build_app() -> typer.Typer:
    """Create the app; its group builds each subcommand when it is first looked up."""
    app = typer.Typer(
        name="jacob",
        cls=JacobGroup,
        help="URDF Jacobian inspector and checker: frame Jacobians you can trust, and a CI gate.",
        context_settings={"help_option_names": ["-h", "--help"]},
        no_args_is_help=True,
        add_completion=True,
        pretty_exceptions_enable=False,
        rich_markup_mode=None,
    )

    @app.callback()
    def _root(
        version: Annotated[
            bool | None,
            typer.Option(
                "--version",
                "-V",
                callback=_version,
                is_eager=True,
                help="Show the version and exit.",
            ),
        ] = None,
        debug: Annotated[
            bool,
            typer.Option("--debug", help="Print the traceback of an error (also JACOB_DEBUG=1)."),
        ] = False,
        time_limit: Annotated[
            float | None,
            typer.Option(
                "--time-limit",
                metavar="SECONDS",
                help="Wall-clock budget of the run (default 300; check: per file, "
                f"--file-timeout; 0: none; also JACOB_TIME_LIMIT) [{bounds.TIME_LIMIT.describe()}]",
                show_default=False,
            ),
        ] = None,
        memory_limit: Annotated[
            int | None,
            typer.Option(
                "--memory-limit",
                metavar="MiB",
                help="Address-space budget of the run (default 4096; 0: none; also "
                f"JACOB_MEMORY_LIMIT) [{bounds.MEMORY_LIMIT_MIB.describe()}]",
                show_default=False,
            ),
        ] = None,
    ) -> None:
        """URDF Jacobian inspector and checker built on Pinocchio.

        ``--debug``, ``--time-limit`` and ``--memory-limit`` work anywhere on the command line:
        :func:`jacobcli.cli.main.main` takes them out before Typer parses the rest, so they are
        declared here for ``jacob --help`` only.
        """

    return app
