"""Turning a failed xacro expansion into one line that names its cause (runs in the child)."""

from __future__ import annotations

import re
import xml.parsers.expat
from collections.abc import Iterator
from typing import Any

import xacro
from xacro import substitution_args

from jacobcli.loading.xacro_reads import EnvironmentReads

_CLASS_PREFIX = re.compile(r"<class '(?:[\w.]*\.)?(\w+)'>: ")


def _line_of(error: BaseException, message: str) -> int | None:
    if isinstance(error, xml.parsers.expat.ExpatError):
        return error.lineno
    match = re.search(r"\bline (\d+)", message)
    return int(match.group(1)) if match else None


def causes(error: BaseException) -> Iterator[BaseException]:
    """``error`` and everything it wraps (xacro's ``exc``, causes, contexts), once each."""
    seen: set[int] = set()
    pending: list[BaseException | None] = [error]
    while pending:
        current = pending.pop()
        if current is None or id(current) in seen:
            continue
        seen.add(id(current))
        yield current
        pending += [getattr(current, "exc", None), current.__cause__, current.__context__]


def error_payload(error: Exception, file: str, reads: EnvironmentReads) -> dict[str, Any]:
    """The ``xacro`` (or ``limit``) error payload of a failed expansion in ``file``."""
    found = list(causes(error))
    if any(isinstance(cause, RecursionError) for cause in found):
        return {
            "kind": "limit",
            "limit": "xacro_recursion_depth",
            "message": "macro or property recursion too deep",
            "file": file,
        }
    message = _xacro_message(error) + _hint(found, reads)
    macros = [m.body.getAttribute("name") for m in (xacro.macrostack or []) if m.body]
    if macros:
        message += f" (in macro {' < '.join(reversed(macros))})"
    line = next((n for n in (_line_of(c, message) for c in found) if n is not None), None)
    return {"kind": "xacro", "message": message, "file": file, "line": line}


def _hint(causes: list[BaseException], reads: EnvironmentReads) -> str:
    """What the user can pass to fix a missing ``$(arg)`` or ``$(env)``."""
    for cause in causes:
        if isinstance(cause, substitution_args.ArgException) and cause.args:
            name = str(cause.args[0])
            return f"; pass --xacro-arg {name}:=VALUE"
    unset = [r["name"] for r in reads.as_list() if r["how"] == "env" and not r["set"]]
    if unset and any(isinstance(c, substitution_args.SubstitutionException) for c in causes):
        name = unset[-1]
        return (
            f": jacob runs xacro with a scrubbed environment; pass --xacro-env {name} to pass "
            "the variable through (or replace $(env) by an argument and pass --xacro-arg)"
        )
    return ""


def _xacro_message(error: BaseException) -> str:
    """One line from a (possibly nested) XacroException, without repeats or ``<class ...>``."""
    parts: list[str] = []
    for part in (*error.args[:1], getattr(error, "exc", None), getattr(error, "suffix", None)):
        if part is None:
            continue
        text = " ".join(_CLASS_PREFIX.sub(r"\1: ", str(part)).split())
        if text and text != "None" and not any(text in earlier for earlier in parts):
            parts.append(text)
    return " ".join(parts) or type(error).__name__
