"""The one entry point from a path on the command line to a validated description or a Robot.

Pipeline: read bytes (size cap) -> expand xacro in a sandboxed child (if xacro) -> strict lxml
parse -> structural validation -> only then Pinocchio (and, on demand, yourdfpy).
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, NamedTuple

from jacobcli.errors import JacobError, ResourceLimitError, UrdfStructureError, UsageError
from jacobcli.loading import mjcf
from jacobcli.loading.confinement import refuse_outside_trees
from jacobcli.loading.description import Description, read_joints, read_links, tree_roots_and_leaves
from jacobcli.loading.limits import DEFAULT_LIMITS, InputLimits
from jacobcli.loading.source import SourceBytes, read_source

if TYPE_CHECKING:
    from jacobcli.kinematics.robot import Robot
    from jacobcli.loading.packages import PackageResolver
    from jacobcli.loading.source_map import SourceMap
    from jacobcli.loading.xacro_expand import XacroExpansion


NON_KINEMATIC_RULES = frozenset({"J121", "J122"})
"""Structural errors about inertia (negative mass, indefinite tensor): they leave the kinematic
model intact, so loading warns about them instead of refusing the file (``jacob check`` still
reports them as errors). Tiago's antennas, for one, have indefinite inertia tensors."""

MIMIC_RULES = frozenset({"J116", "J117", "J118", "J119"})
"""Mimic defects (missing or fixed target, self-mimic, mimic cycle): such a mimic cannot be
honoured, so loading keeps that joint independent and says so, instead of refusing the file
(``jacob check`` still reports them as errors)."""

LOAD_NOTE_RULES = frozenset({"J128", "J129"})
"""What loading learnt (a package found twice, environment xacro read): printed by every
command, reported by ``jacob check``."""

NON_BLOCKING_RULES = NON_KINEMATIC_RULES | MIMIC_RULES


class LoadOptions(NamedTuple):
    """Everything that decides how an input becomes a model."""

    location: str
    xacro: bool | None = None
    xacro_args: Mapping[str, str] = MappingProxyType({})
    packages: Sequence[str] = ()
    package_paths: Sequence[str] = ()
    root_joint: str = "fixed"
    mimic: bool = True
    untrusted: bool = False
    limits: InputLimits = DEFAULT_LIMITS
    xacro_env: Sequence[str] = ()
    """Environment variables passed through to xacro (``--xacro-env NAME``)."""
    workspace: Sequence[str] = ()
    """Directories being swept that hold the input, crawled for sibling packages."""
    overrides: tuple[Any, ...] = ()
    """What-if edits (:class:`jacobcli.loading.overrides.Override`), applied before validation."""
    trees: Sequence[str] = ()
    """The input's trees: with ``untrusted`` it must lie inside one of them (empty: its own
    directory), see :mod:`jacobcli.loading.confinement`."""


def parse_xacro_args(items: Sequence[str]) -> dict[str, str]:
    """Parse ``name:=value`` or ``name=value`` items into a mapping."""
    args: dict[str, str] = {}
    for item in items:
        separator = ":=" if ":=" in item else "="
        name, found, value = item.partition(separator)
        if not found or not name.strip():
            raise UsageError(f"--xacro-arg expects name:=value, got '{item}'")
        args[name.strip()] = value
    return args


_ENV_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_INTERPRETER_ENV = ("PYTHON", "LD_", "DYLD_")


def check_xacro_env(names: Sequence[str]) -> tuple[str, ...]:
    """The ``--xacro-env`` names, checked: variable names, none that steers the interpreter."""
    for name in names:
        if not _ENV_NAME.fullmatch(name):
            raise UsageError(f"--xacro-env expects an environment variable name, got {name!r}")
        if name.upper().startswith(_INTERPRETER_ENV):
            raise UsageError(
                f"--xacro-env {name}: variables that change how Python or the loader runs "
                "are not passed to xacro"
            )
    return tuple(names)


def make_resolver(options: LoadOptions, start: Path | None) -> PackageResolver:
    """The package resolver for this input (explicit, enclosing, workspace, search, env)."""
    from jacobcli.loading.packages import PackageResolver

    return PackageResolver.from_options(
        options.packages, options.package_paths, start, workspace=options.workspace
    )


def _xacro_reason(options: LoadOptions, source: SourceBytes) -> tuple[bool, str | None]:
    """Whether to expand the input as xacro, and why when not for its name (content sniffed)."""
    if options.xacro is not None:
        return options.xacro, None
    if source.path is not None and source.path.name.lower().endswith(".xacro"):
        return True, None
    from jacobcli.loading.xacro_expand import xacro_marker

    why = xacro_marker(source.data)
    return why is not None, why


def _expand(
    options: LoadOptions, source: SourceBytes, resolver: PackageResolver
) -> XacroExpansion | None:
    """The xacro expansion of the input, or None when it is plain URDF."""
    is_xacro, why = _xacro_reason(options, source)
    if not is_xacro:
        return None
    from jacobcli.loading import xacro_expand

    if source.path is None:
        holds = f" (the input {why})" if why else ""
        raise UsageError(f"xacro cannot be read from standard input{holds}; pass the file path")
    if options.untrusted:
        xacro_expand.refuse_untrusted_xacro(source.path, why)
    limits = xacro_expand.xacro_limits_from_environment()
    return xacro_expand.expand_xacro(
        source.path,
        dict(options.xacro_args),
        resolver,
        limits,
        environment=check_xacro_env(options.xacro_env),
    )


def load_description(options: LoadOptions, *, raise_on_error: bool = True) -> Description:
    """Read, expand, strictly parse and validate an input.

    With ``raise_on_error`` (the default) the first structural error raises
    :class:`UrdfStructureError`; without it the description is returned with every problem in
    ``problems`` (``jacob check`` reports them all) and must not be handed to Pinocchio. Lines
    of problems and errors are lines of the checked text; for xacro, ``source_map`` turns them
    into source files and lines (:func:`source_location`).
    """
    from jacobcli.loading.load_notes import load_notes
    from jacobcli.loading.source_map import SourceMap, build_source_map
    from jacobcli.loading.structure import validate_structure
    from jacobcli.loading.validated_tree import remember
    from jacobcli.loading.xml_strict import parse_strict

    if options.untrusted:
        refuse_outside_trees(options.location, options.trees)
    source = read_source(options.location, options.limits.max_bytes)
    if not options.xacro and mjcf.is_mjcf(source.data):
        return mjcf.load_mjcf_description(options, source)
    name = source.display_name  # as the user spelt it; included files: relative to the cwd
    resolver = make_resolver(options, source.path)
    expansion = _expand(options, source, resolver)
    data = source.data if expansion is None else expansion.xml.encode("utf-8")
    source_map = None if expansion is None else SourceMap(name)
    try:
        root = parse_strict(data, name, options.limits)
        if options.overrides:
            from jacobcli.loading.overrides import apply_overrides

            data = apply_overrides(data, root, options.overrides, name)
            root = parse_strict(data, name, options.limits)
    except JacobError as error:
        raise _located(error, source_map) from None
    if expansion is not None:
        source_map = build_source_map(root, expansion.files, expansion.origins, name, source.path)
    report = validate_structure(root, name, options.limits, source_map)
    problems = report.problems + load_notes(data, expansion, resolver)
    blocking = [p for p in report.errors if p.rule_id not in NON_BLOCKING_RULES]
    if blocking and raise_on_error:
        first = blocking[0]
        more = len(blocking) - 1
        suffix = f" (and {more} more error{'s' if more > 1 else ''})" if more > 0 else ""
        file, line = source_location(name, source_map, first.line)
        raise UrdfStructureError(
            f"{first.message} [{first.rule_id} {first.rule_name}]{suffix}",
            file=file,
            line=line,
            rule_id=first.rule_id,
        )
    links = read_links(root)
    joints = read_joints(root)
    roots, leaves = tree_roots_and_leaves(links, joints)
    description = Description(
        display_name=name,
        sha256=source.sha256,
        urdf_text=data.decode("utf-8"),
        robot_name=root.get("name", ""),
        links=links,
        joints=joints,
        root_link=roots[0] if roots else "",
        leaf_links=tuple(leaves),
        path=source.path,
        from_xacro=expansion is not None,
        xacro_args=dict(options.xacro_args),
        problems=problems,
        source_map=source_map,
        overrides=tuple(o.spec for o in options.overrides),
    )
    remember(description.urdf_text, name, root)  # the rules read this tree, never parse again
    return description


def source_location(
    file: str, source_map: SourceMap | None, line: int | None
) -> tuple[str, int | None]:
    """Where line ``line`` of the checked text of ``file`` was written (identity for URDF)."""
    return (file, line) if source_map is None else source_map.locate(line)


def _located(error: JacobError, source_map: SourceMap | None) -> JacobError:
    """``error`` with its line moved to the source (or dropped) when the text was expanded."""
    if source_map is not None and error.file == source_map.top:
        error.file, error.line = source_map.locate(error.line)
    return error


def robot_from_description(description: Description, options: LoadOptions) -> Robot:
    """Build the Pinocchio-backed :class:`Robot` for a validated description."""
    if description.source_format == mjcf.MJCF:
        return mjcf.robot_from_mjcf(description, options)
    from jacobcli.kinematics.robot import Robot
    from jacobcli.loading.pinocchio_build import build_model

    built = build_model(
        description.urdf_text,
        root_joint=options.root_joint,
        mimic=options.mimic,
        file=description.display_name,
        taken_names=frozenset(j.name for j in description.joints)
        | frozenset(link.name for link in description.links),
        joints=description.joints,
    )
    _check_degrees_of_freedom(built.model, description, options.limits)
    inertial = [
        f"{_at(description, p.line)}{p.message} [{p.rule_id} {p.rule_name}]; "
        "kinematics are unaffected"
        for p in description.problems
        if p.severity == "error" and p.rule_id in NON_KINEMATIC_RULES
    ]
    notes = [
        f"{p.message} [{p.rule_id} {p.rule_name}]"
        for p in description.problems
        if p.rule_id in LOAD_NOTE_RULES
    ]
    return Robot(
        model=built.model,
        description=description,
        mimic_requested=options.mimic,
        mimic_applied=built.mimic_applied,
        root_joint=options.root_joint,
        warnings=notes + inertial + list(built.warnings),
        mimics=built.mimics,
        full_model=built.full_model,
    )


def _at(description: Description, line: int | None) -> str:
    """``line 12: `` or ``macro.xacro line 40: `` (nothing when the place is unknown)."""
    file, source_line = description.locate(line)
    if source_line is None:
        return ""
    if file == description.display_name:
        return f"line {source_line}: "
    return f"{file} line {source_line}: "


def _check_degrees_of_freedom(model: Any, description: Description, limits: InputLimits) -> None:
    """Refuse a model whose ``Data`` would not fit in memory (it grows with nv cubed)."""
    nv = max(int(model.nv), int(getattr(model, "nvExtended", 0)))
    if nv > limits.max_degrees_of_freedom:
        raise ResourceLimitError(
            "max_degrees_of_freedom",
            f"the model has {nv} degrees of freedom, more than {limits.max_degrees_of_freedom} "
            "(Pinocchio's workspace grows with their cube)",
            file=description.display_name,
        )


def load_robot(options: LoadOptions) -> Robot:
    """Load ``options.location`` all the way to a :class:`Robot`."""
    return robot_from_description(load_description(options), options)
