"""The Typer application: global options and the list of subcommands.

Each subcommand lives in its own ``cmd_<name>`` module that imports only Typer at import time,
and is imported and built only when used: ``jacob inspect`` builds one command, not nine.
``jacob --help`` lists them all from what each module registers (name and help), without
building any (Typer's introspection of nine signatures is most of the cost of ``--help``).
"""

from __future__ import annotations

import importlib
from collections.abc import Iterator, Mapping, MutableMapping
from typing import Annotated, Any

import typer
from typer.core import TyperCommand, TyperGroup

from jacobcli import __version__
from jacobcli.cli import plain_params

COMMANDS = {
    "inspect": "cmd_inspect",
    "svd": "cmd_svd",
    "ik-step": "cmd_ik_step",
    "torque": "cmd_torque",
    "fd-check": "cmd_fd_check",
    "compare": "cmd_compare",
    "diff": "cmd_diff",
    "report": "cmd_report",
    "check": "cmd_check",
    "rule": "cmd_rule",
    "expand": "cmd_expand",
}
"""Subcommand name -> the ``jacobcli.cli`` module whose ``register(app)`` adds it."""
COMMAND_MODULES = tuple(COMMANDS.values())


def build_command(name: str) -> Any:
    """Import ``name``'s module and build its click command (simple options coerced plainly)."""
    single = typer.Typer(
        add_completion=False, pretty_exceptions_enable=False, rich_markup_mode=None
    )
    importlib.import_module(f"jacobcli.cli.{COMMANDS[name]}").register(single)
    command = typer.main.get_command(single)
    if command.name != name:
        raise RuntimeError(f"{COMMANDS[name]} registers '{command.name}', not '{name}'")
    plain_params.install([command])
    return command


class _Registration:
    """Stands in for the Typer app in ``register(app)``: records the command's name and help."""

    def __init__(self) -> None:
        self.name: str | None = None
        self.settings: dict[str, Any] = {}

    def command(self, name: str | None = None, **settings: Any) -> Any:
        self.name, self.settings = name, settings
        return lambda function: function


def command_summary(name: str) -> TyperCommand:
    """A parameterless stand-in for ``name`` carrying its help, to list it in ``--help``."""
    registration = _Registration()
    importlib.import_module(f"jacobcli.cli.{COMMANDS[name]}").register(registration)
    settings = registration.settings
    return TyperCommand(
        registration.name,
        help=settings.get("help"),
        short_help=settings.get("short_help"),
        hidden=bool(settings.get("hidden", False)),
        deprecated=bool(settings.get("deprecated", False)),
    )


class LazyCommands(MutableMapping[str, Any]):
    """The group's subcommands by name, each built on first access."""

    def __init__(self, names: Mapping[str, str], built: Mapping[str, Any]) -> None:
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
    ) -> None:
        """URDF Jacobian inspector and checker built on Pinocchio."""

    return app
