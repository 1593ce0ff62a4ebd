"""The Typer application: global options and the list of subcommands.

Each subcommand lives in its own ``cmd_<name>`` module that imports only Typer at import time.
"""

from __future__ import annotations

from typing import Annotated, Any

import typer
from typer.core import TyperGroup

from jacobcli import __version__
from jacobcli.cli import plain_params

COMMAND_MODULES = (
    "cmd_inspect",
    "cmd_svd",
    "cmd_ik_step",
    "cmd_torque",
    "cmd_fd_check",
    "cmd_compare",
    "cmd_diff",
    "cmd_check",
    "cmd_rule",
)


class JacobGroup(TyperGroup):
    """The root command group; its commands' simple options are coerced without pydantic.

    The help options are made per context, so they are converted when first asked for.
    """

    def __init__(self, **attrs: Any) -> None:
        super().__init__(**attrs)
        plain_params.install([self])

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
    """Create the app and register every subcommand."""
    import importlib

    app = typer.Typer(
        name="jacob",
        cls=JacobGroup,
        help="URDF Jacobian inspector and checker: frame Jacobians you can trust, and a CI gate.",
        context_settings={"help_option_names": ["-h", "--help"]},
        no_args_is_help=True,
        add_completion=False,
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

    for name in COMMAND_MODULES:
        module = importlib.import_module(f"jacobcli.cli.{name}")
        module.register(app)
    return app
