"""The command-line reference, read from the click commands jacob's CLI builds.

:func:`command_tree` walks the application exactly as ``jacob`` does (``build_app()``, then the
root group's ``list_commands`` and ``get_command``), so the pages list what the program accepts:
names, value kinds, choices, defaults and help, grouped by help panel.
"""

from __future__ import annotations

import functools
import html
import re
from collections.abc import Iterator
from typing import Any, NamedTuple


class CommandTree(NamedTuple):
    """The root group with its context, and every subcommand by name (in ``--help`` order)."""

    group: Any
    context: Any
    commands: dict[str, Any]


class Parameter(NamedTuple):
    """One option or argument as the reference shows it."""

    names: tuple[str, ...]
    """Every spelling: ``("--frame", "-f")``, ``("--mimic", "--no-mimic")`` or ``("PATH",)``."""
    kind: str
    """``option`` or ``argument``."""
    value: str
    """What it takes: ``TEXT``, ``INTEGER``, a choice list, or empty for a flag."""
    default: str
    help: str
    panel: str
    repeatable: bool


@functools.cache
def command_tree() -> CommandTree:
    """Build ``jacob``'s root group and each subcommand the way the CLI resolves them."""
    import typer

    from jacobcli.cli.app import build_app

    group: Any = typer.main.get_command(build_app())
    context = group.context_class(group, info_name="jacob", **group.context_settings)
    names = group.list_commands(context)
    return CommandTree(group, context, {name: group.get_command(context, name) for name in names})


def command_context(command: Any, name: str, root: Any) -> Any:
    """The context ``jacob NAME`` runs in (it inherits the root's ``-h`` / ``--help``)."""
    return command.context_class(command, info_name=name, parent=root, **command.context_settings)


def parameters(command: Any, context: Any) -> list[Parameter]:
    """The command's options and arguments (help option included), as ``--help`` lists them."""
    params = list(command.params)
    help_option = command.get_help_option(context)
    if help_option is not None:
        params.append(help_option)
    return [_parameter(param, context) for param in params if not param.hidden]


_DEFAULT = re.compile(r"\s*\[default: (?P<default>[^\]]*)\]\s*$")


def _parameter(param: Any, context: Any) -> Parameter:
    is_argument = getattr(param, "param_type_name", "") == "argument"
    spelled, help_text = param.get_help_record(context) or (param.name or "", "")
    help_text = " ".join(help_text.split())
    default = _DEFAULT.search(help_text)
    if default:
        help_text = help_text[: default.start()]
    if is_argument:
        names: tuple[str, ...] = (spelled.split()[0].strip("[]."),)
        value = " ".join(spelled.split()[1:])
    else:
        names = (*_long_first(param.opts), *param.secondary_opts)
        last = spelled.split(" / ")[-1].split(", ")[-1]
        value = " ".join(last.split()[1:])
    panel = getattr(param, "rich_help_panel", None) or ("Arguments" if is_argument else "Options")
    return Parameter(
        names=names,
        kind="argument" if is_argument else "option",
        value=value,
        default=default["default"] if default else "",
        help=help_text,
        panel=panel,
        repeatable=bool(getattr(param, "multiple", False) or getattr(param, "nargs", 1) == -1),
    )


def _long_first(opts: list[str]) -> list[str]:
    return sorted(opts, key=lambda name: (not name.startswith("--"), opts.index(name)))


def usage(command: Any, name: str, root: Any) -> str:
    """``jacob NAME [OPTIONS] ...`` as ``--help`` prints it."""
    pieces = command.collect_usage_pieces(command_context(command, name, root))
    return " ".join(["jacob", name, *pieces])


def panels(params: list[Parameter]) -> Iterator[tuple[str, list[Parameter]]]:
    """Parameters grouped by help panel: arguments, the command's own options, then shared ones."""
    order: dict[str, list[Parameter]] = {}
    for param in params:
        order.setdefault(param.panel, []).append(param)
    ranked = sorted(order, key=lambda panel: (panel != "Arguments", panel in SHARED_PANELS))
    for panel in ranked:
        yield panel, order[panel]


SHARED_PANELS = ("Input", "Output", "Frame", "Configuration")
"""Help panels that several commands share (explained once, on the commands' index page)."""


def cell(text: str) -> str:
    """Text safe inside a Markdown table cell (no HTML, no emphasis, no column breaks)."""
    escaped = html.escape(text, quote=False)
    for character in "|*_[]`":
        escaped = escaped.replace(character, "\\" + character)
    return escaped


def anchor(name: str, param: Parameter) -> str:
    """The id of an option's row: ``check--select``, ``inspect-PATH``."""
    return f"{name}-{param.names[0].lstrip('-') if param.kind == 'option' else param.names[0]}"


def table(name: str, params: list[Parameter]) -> str:
    """One Markdown table of parameters."""
    lines = ["| option | value | default | description |", "|---|---|---|---|"]
    for param in params:
        spelled = " ".join(f"`{spelling}`" for spelling in param.names)
        value = _code(param.value) + (" (repeatable)" if param.repeatable else "")
        lines.append(
            f'| <span id="{anchor(name, param)}"></span>{spelled} | {value} '
            f"| {_code(param.default)} | {cell(param.help) or '&nbsp;'} |"
        )
    return "\n".join(lines)


def _code(text: str) -> str:
    return f"`{text}`" if text else ""


def command_reference(name: str) -> str:
    """The generated reference section of command ``name``: usage, help and option tables."""
    tree = command_tree()
    if name not in tree.commands:
        raise KeyError(f"jacob has no command '{name}' (commands: {', '.join(tree.commands)})")
    command = tree.commands[name]
    parts = [
        "```text",
        usage(command, name, tree.context),
        "```",
        "",
        cell(" ".join((command.help or "").split())),
        "",
    ]
    context = command_context(command, name, tree.context)
    for panel, params in panels(parameters(command, context)):
        shared = " (shared: see [common options](index.md#common-options))"
        shared = shared if panel in SHARED_PANELS else ""
        parts += [f"**{panel}**{shared}", "", table(name, params), ""]
    return "\n".join(parts)


def global_reference() -> str:
    """The options of the root command (``jacob --version``, ``jacob --help``)."""
    tree = command_tree()
    return table("jacob", parameters(tree.group, tree.context))


def commands_table(prefix: str = "") -> str:
    """Every subcommand with its one-line help, linked to its page (``prefix`` + name + .md)."""
    tree = command_tree()
    lines = ["| command | what it does |", "|---|---|"]
    for name, command in tree.commands.items():
        summary = cell(" ".join((command.help or "").split()))
        lines.append(f"| [`jacob {name}`]({prefix}{name}.md) | {summary} |")
    return "\n".join(lines)
