"""Plain value coercion for jacob's simple option types, so running a command skips pydantic.

Numbers are parsed by :mod:`jacobcli.bounds` (``1_0`` and ``5.0`` are not integers) and, for
an option declared with a bound (:func:`jacobcli.cli.options.bounded`), checked against it in
the bound's words, so a number is refused the same way from every source.

Typer 0.29 coerces every option value through a pydantic ``TypeAdapter``: the first command
option parsed imports pydantic (~65 ms, a quarter of a Pinocchio command's start-up). jacob's
options are ``str``, ``int``, ``float``, ``bool``, ``Path`` and lists of them, with no parser,
bounds or path checks, so :func:`install` gives each such parameter a runtime coercer that
converts the common spellings itself (``"12"``, ``"-1e-6"``, a default) and hands anything else
to Typer's own pydantic coercer, so results and error messages are Typer's. Other Typer versions
(no ``typer._coercion``) are left as they are.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, get_args, get_origin

from jacobcli import bounds

try:
    from typer._click.exceptions import BadParameter
    from typer._coercion import RuntimeParam, TypeDescriptor, build_runtime_param
except ImportError:  # Typer < 0.29: Click's types, no pydantic
    RuntimeParam = None  # type: ignore[assignment,misc]

_UNHANDLED = object()

# Typer's defaults for the flags that change coercion: a parameter setting any other value
# (a parser, bounds, path checks) keeps Typer's coercer.
_DEFAULT_FLAGS = {
    "parser": None,
    "min": None,
    "max": None,
    "clamp": False,
    "formats": None,
    "mode": None,
    "path_type": None,
    "exists": False,
    "file_okay": True,
    "dir_okay": True,
    "readable": True,
    "writable": False,
    "resolve_path": False,
    "allow_dash": False,
}


def _to_str(value: Any) -> Any:
    return value if isinstance(value, str) else _UNHANDLED


def _to_int(value: Any) -> Any:
    return bounds.parse_int(value)  # a BadValue is worded by the option's bound


def _to_float(value: Any) -> Any:
    return bounds.parse_float(value)


def _to_bool(value: Any) -> Any:
    return value if isinstance(value, bool) else _UNHANDLED


def _to_path(value: Any) -> Any:
    """A path, unless it exists unreadable (Typer's ``readable`` check then reports it)."""
    if not isinstance(value, (str, Path)) or not str(value):
        return _UNHANDLED
    path = Path(value)
    return path if os.access(path, os.R_OK) or not path.exists() else _UNHANDLED


_CONVERTERS: dict[Any, Callable[[Any], Any]] = {
    str: _to_str,
    bool: _to_bool,
    int: _to_int,
    float: _to_float,
    Path: _to_path,
}


def _list_of(convert: Callable[[Any], Any]) -> Callable[[Any], Any]:
    def convert_all(values: Any) -> Any:
        if not isinstance(values, (list, tuple)):
            return _UNHANDLED
        converted = [convert(value) for value in values]
        return _UNHANDLED if any(item is _UNHANDLED for item in converted) else converted

    return convert_all


CHOICE_ALIASES = {"lwa": "local-world-aligned"}
"""Other spellings a choice accepts (besides any case and ``_`` for ``-``)."""


def _choice_of(choices: tuple[str, ...]) -> Callable[[Any], Any]:
    """A converter to one of ``choices`` (a ``Literal`` option), in jacob's words."""

    def convert(value: Any) -> Any:
        if value in choices:
            return value
        key = str(value).strip().lower().replace("_", "-")
        key = CHOICE_ALIASES.get(key, key)
        if key in choices:
            return key
        names = ", ".join(choices[:-1]) + " or " + choices[-1] if len(choices) > 1 else choices[0]
        raise bounds.BadValue(f"expected {names}, got {value!r}")

    return convert


def converter_for(annotation: Any, parameter_info: Any) -> Callable[[Any], Any] | None:
    """The plain converter for a parameter, or None when Typer's coercer must stay."""
    if any(getattr(parameter_info, flag, None) != value for flag, value in _DEFAULT_FLAGS.items()):
        return None
    if get_origin(annotation) is list:
        (item,) = get_args(annotation)
        if get_origin(item) is Literal:
            return _list_of(_choice_of(get_args(item)))
        return _list_of(_CONVERTERS[item]) if item in _CONVERTERS else None
    if get_origin(annotation) is Literal and all(isinstance(c, str) for c in get_args(annotation)):
        return _choice_of(get_args(annotation))
    return _CONVERTERS.get(annotation)


if RuntimeParam is not None:

    @dataclass(frozen=True)
    class PlainRuntimeParam(RuntimeParam):
        """Converts common values itself; anything else goes to Typer's pydantic coercer."""

        descriptor: TypeDescriptor
        convert: Callable[[Any], Any]

        def _coerce_value(self, value: Any, param: Any, ctx: Any) -> Any:
            bound = bound_of(param)
            try:  # a bounded number is converted and checked by its bound, in its words
                converted = self.convert(value) if bound is None else bound.convert(value)
            except bounds.BadValue as error:
                raise BadParameter(str(error), ctx=ctx, param=param) from None
            if converted is not _UNHANDLED:
                return converted
            return build_runtime_param(self.descriptor)._coerce_value(value, param=param, ctx=ctx)


def bound_of(param: Any) -> bounds.Bound | None:
    """The :class:`~jacobcli.bounds.Bound` a numeric option declares (see ``options.bounded``)."""
    info = getattr(getattr(param, "type_descriptor", None), "parameter_info", None)
    return getattr(getattr(info, "callback", None), "bound", None)


def install_parameter(param: Any) -> Any:
    """Give one Typer parameter plain coercion when its type allows; return it."""
    descriptor = getattr(param, "type_descriptor", None)
    if RuntimeParam is None or descriptor is None or descriptor.file_annotation is not None:
        return param
    convert = converter_for(descriptor.annotation, descriptor.parameter_info)
    if convert is not None:
        param._runtime_param = PlainRuntimeParam(
            parameter_info=descriptor.parameter_info,
            annotation=descriptor.annotation,
            descriptor=descriptor,
            convert=convert,
        )
    return param


def install(commands: Iterable[Any]) -> None:
    """Give the simple parameters of ``commands`` (and their subcommands) plain coercion."""
    for command in commands:
        install(getattr(command, "commands", {}).values())
        for param in command.params:
            install_parameter(param)
