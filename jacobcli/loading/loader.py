"""The one entry point from a path on the command line to a validated description or a Robot.

Pipeline: read bytes (size cap) -> expand xacro in a sandboxed child (if xacro) -> strict lxml
parse -> structural validation -> only then Pinocchio (and, on demand, yourdfpy).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, NamedTuple

from jacobcli.errors import ResourceLimitError, UrdfStructureError, UsageError
from jacobcli.loading.description import Description, read_joints, read_links, tree_roots_and_leaves
from jacobcli.loading.limits import DEFAULT_LIMITS, InputLimits
from jacobcli.loading.source import SourceBytes, read_source

if TYPE_CHECKING:
    from jacobcli.kinematics.robot import Robot
    from jacobcli.loading.packages import PackageResolver


NON_KINEMATIC_RULES = frozenset({"J121", "J122"})
"""Structural errors about inertia (negative mass, indefinite tensor): they leave the kinematic
model intact, so loading warns about them instead of refusing the file (``jacob check`` still
reports them as errors). Tiago's antennas, for one, have indefinite inertia tensors."""

MIMIC_RULES = frozenset({"J116", "J117", "J118", "J119"})
"""Mimic defects (missing or fixed target, self-mimic, mimic cycle): such a mimic cannot be
honoured, so loading keeps that joint independent and says so, instead of refusing the file
(``jacob check`` still reports them as errors)."""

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


def make_resolver(options: LoadOptions, start: Path | None) -> PackageResolver:
    """The package resolver for this input (explicit, search paths, environment, walk-up)."""
    from jacobcli.loading.packages import PackageResolver

    return PackageResolver.from_options(options.packages, options.package_paths, start)


def _is_xacro(options: LoadOptions, source: SourceBytes) -> bool:
    if options.xacro is not None:
        return options.xacro
    return source.path is not None and source.path.name.endswith(".xacro")


def _expanded_text(options: LoadOptions, source: SourceBytes) -> tuple[bytes, bool]:
    if not _is_xacro(options, source):
        return source.data, False
    from jacobcli.loading import xacro_expand

    if source.path is None:
        raise UsageError("xacro cannot be read from standard input; pass the file path")
    if options.untrusted:
        xacro_expand.refuse_untrusted_xacro(source.path)
    resolver = make_resolver(options, source.path)
    limits = xacro_expand.xacro_limits_from_environment()
    text = xacro_expand.expand_xacro(source.path, dict(options.xacro_args), resolver, limits)
    return text.encode("utf-8"), True


def load_description(options: LoadOptions, *, raise_on_error: bool = True) -> Description:
    """Read, expand, strictly parse and validate an input.

    With ``raise_on_error`` (the default) the first structural error raises
    :class:`UrdfStructureError`; without it the description is returned with every problem in
    ``problems`` (``jacob check`` reports them all) and must not be handed to Pinocchio.
    """
    from jacobcli.loading.structure import validate_structure
    from jacobcli.loading.xml_strict import parse_strict

    source = read_source(options.location, options.limits.max_bytes)
    data, from_xacro = _expanded_text(options, source)
    name = source.display_name
    root = parse_strict(data, name, options.limits)
    report = validate_structure(root, name, options.limits)
    blocking = [p for p in report.errors if p.rule_id not in NON_BLOCKING_RULES]
    if blocking and raise_on_error:
        first = blocking[0]
        more = len(blocking) - 1
        suffix = f" (and {more} more error{'s' if more > 1 else ''})" if more > 0 else ""
        raise UrdfStructureError(
            f"{first.message} [{first.rule_id} {first.rule_name}]{suffix}",
            file=name,
            line=first.line,
            rule_id=first.rule_id,
        )
    links = read_links(root)
    joints = read_joints(root)
    roots, leaves = tree_roots_and_leaves(links, joints)
    return Description(
        display_name=name,
        sha256=source.sha256,
        urdf_text=data.decode("utf-8"),
        robot_name=root.get("name", ""),
        links=links,
        joints=joints,
        root_link=roots[0] if roots else "",
        leaf_links=tuple(leaves),
        path=source.path,
        from_xacro=from_xacro,
        xacro_args=dict(options.xacro_args),
        problems=report.problems,
    )


def robot_from_description(description: Description, options: LoadOptions) -> Robot:
    """Build the Pinocchio-backed :class:`Robot` for a validated description."""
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
        f"line {p.line}: {p.message} [{p.rule_id} {p.rule_name}]; kinematics are unaffected"
        for p in description.problems
        if p.severity == "error" and p.rule_id in NON_KINEMATIC_RULES
    ]
    return Robot(
        model=built.model,
        description=description,
        mimic_requested=options.mimic,
        mimic_applied=built.mimic_applied,
        root_joint=options.root_joint,
        warnings=inertial + list(built.warnings),
        mimics=built.mimics,
        full_model=built.full_model,
    )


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
