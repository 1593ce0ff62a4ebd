"""What loading learnt that the user must hear: packages found twice, environment xacro read.

Both become problems of the description (rules J128 ``package-found-twice``, J129
``xacro-environment``), so ``jacob check`` reports them and the other commands print them.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from jacobcli.errors import JacobError
from jacobcli.loading.packages import PackageResolver, PackageShadow
from jacobcli.loading.structure_report import RULES, StructureProblem
from jacobcli.severity import Severity

if TYPE_CHECKING:
    from jacobcli.loading.xacro_expand import EnvironmentRead, XacroExpansion

_PACKAGE_URI = re.compile(r"package://([A-Za-z0-9_][A-Za-z0-9_.\-]*)/")


def load_notes(
    text: bytes, expansion: XacroExpansion | None, resolver: PackageResolver
) -> tuple[StructureProblem, ...]:
    """J128 for every package found in two places (by ``$(find)`` or a ``package://`` URI of
    the checked text), J129 for the environment variables xacro read."""
    shadows = {shadow.package: shadow for shadow in (expansion.shadowed if expansion else ())}
    for name in dict.fromkeys(_PACKAGE_URI.findall(text.decode("utf-8", "replace"))):
        if name in shadows:
            continue
        try:
            resolver.find(name)
        except JacobError:
            continue  # a mesh of a missing package is J130's finding
    for shadow in resolver.shadowed():
        shadows.setdefault(shadow.package, shadow)
    notes = [_shadow_problem(shadow) for shadow in shadows.values()]
    if expansion is not None and expansion.environment:
        notes.append(_environment_problem(expansion.environment))
    return tuple(notes)


def _shadow_problem(shadow: PackageShadow) -> StructureProblem:
    return StructureProblem(
        "J128", RULES["J128"], Severity.WARNING, shadow.message(), None, None, shadow.package
    )


def _environment_problem(reads: tuple[EnvironmentRead, ...]) -> StructureProblem:
    listed = ", ".join(f"{read.name} ({_state(read)})" for read in reads)
    message = f"xacro read the environment: {listed}"
    if any(not read.passed for read in reads):
        message += (
            "; jacob runs xacro with a scrubbed environment: pass a variable through with "
            "--xacro-env NAME, or set the file's arguments with --xacro-arg NAME:=VALUE"
        )
    return StructureProblem("J129", RULES["J129"], Severity.INFO, message, None, None, None)


def _state(read: EnvironmentRead) -> str:
    if read.passed:
        return "passed with --xacro-env" if read.set else "passed with --xacro-env, but unset"
    if read.set:
        return "kept in xacro's environment by jacob"
    if read.how == "optenv":
        return f"not passed: default {read.default!r} used"
    return "not passed: unset"
