"""What-if overrides: ``--override JOINT.effort=50`` edits a value of the description in memory.

An override names a joint or link, a field and a value. Joint fields: ``effort``,
``velocity``, ``lower``, ``upper`` (the ``<limit>`` attributes) and ``axis`` (three numbers);
link fields: ``mass`` (the inertia tensor is scaled with it: the same body, denser or lighter)
and ``com`` (the ``<inertial><origin xyz>``). The file is never written: the strictly parsed
text is edited attribute by attribute, in place, so every line keeps its number, and the
edited text is parsed and validated again before any model is built.
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Sequence
from typing import Any, NamedTuple

from jacobcli.errors import UsageError

JOINT_FIELDS = ("effort", "velocity", "lower", "upper", "axis")
LINK_FIELDS = ("mass", "com")
_VECTOR_FIELDS = frozenset({"axis", "com"})
_INERTIA_KEYS = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")

_NAME = r"[A-Za-z_:][\w:.\-]*"
_TOKEN = re.compile(
    r"<!--.*?-->|<!\[CDATA\[.*?\]\]>|<\?.*?\?>|</[^>]*>"
    rf"|<(?P<tag>{_NAME})(?:\s+[^\s=/>]+\s*=\s*(?:\"[^\"]*\"|'[^']*'))*\s*(?P<close>/?)>",
    re.DOTALL,
)


class Override(NamedTuple):
    """One ``NAME.FIELD=VALUE`` as given (``spec``) and parsed."""

    name: str
    field: str
    values: tuple[float, ...]
    spec: str

    @property
    def kind(self) -> str:
        """``joint`` or ``link``: what the field belongs to."""
        return "joint" if self.field in JOINT_FIELDS else "link"


def parse_override(spec: str) -> Override:
    """Parse ``NAME.FIELD=VALUE`` (the name may contain dots: the field is after the last).

    Raises:
        UsageError: No ``=`` or field, an unknown field, or a value that is not the right
            count of finite numbers (or a mass not above zero, a negative effort/velocity,
            a zero axis).
    """
    target, equals, value = spec.partition("=")
    name, dot, field = target.strip().rpartition(".")
    if not equals or not dot or not name or not field:
        raise UsageError(f"--override expects NAME.FIELD=VALUE, got '{spec}'")
    field = field.lower()
    if field not in JOINT_FIELDS + LINK_FIELDS:
        raise UsageError(
            f"--override '{spec}': unknown field '{field}' (joints: {', '.join(JOINT_FIELDS)}; "
            f"links: {', '.join(LINK_FIELDS)})"
        )
    parts = [p for p in value.replace(",", " ").split() if p]
    try:
        values = tuple(float(p) for p in parts)
    except ValueError:
        values = ()
    count = 3 if field in _VECTOR_FIELDS else 1
    if len(values) != count or not all(math.isfinite(v) for v in values):
        shape = "three numbers x,y,z" if count == 3 else "a number"
        raise UsageError(f"--override '{spec}': {field} must be {shape}, got '{value.strip()}'")
    problem = _value_problem(field, values)
    if problem:
        raise UsageError(f"--override '{spec}': {problem}")
    return Override(name.strip(), field, values, spec.strip())


def _value_problem(field: str, values: tuple[float, ...]) -> str | None:
    if field == "mass" and values[0] <= 0:
        return "a mass must be above 0 kg"
    if field in ("effort", "velocity") and values[0] < 0:
        return f"{field} must be >= 0"
    if field == "axis" and not any(values):
        return "an axis must not be zero"
    return None


def parse_overrides(specs: Sequence[str]) -> tuple[Override, ...]:
    """Parse every ``--override``; the same field of the same element twice is an error."""
    overrides = tuple(parse_override(spec) for spec in specs)
    seen: dict[tuple[str, str], str] = {}
    for override in overrides:
        key = (override.name, override.field)
        if key in seen:
            raise UsageError(f"--override given twice for {key[0]}.{key[1]}: '{seen[key]}'")
        seen[key] = override.spec
    return overrides


def _number(value: float) -> str:
    return repr(float(value))


class _Edits:
    """Text edits keyed by start-tag index (document order): attribute values to set and
    children to insert; ``new_limits`` collects the attributes of ``<limit>`` elements to add."""

    def __init__(self, elements: list[Any], file: str) -> None:
        self.index = {id(e): i for i, e in enumerate(elements)}
        self.file = file
        self.attributes: dict[int, dict[str, str]] = {}
        self.children: dict[int, list[str]] = {}
        self.new_limits: dict[str, dict[str, str]] = {}

    def set(self, element: Any, attribute: str, value: str) -> None:
        self.attributes.setdefault(self.index[id(element)], {})[attribute] = value

    def insert(self, parent: Any, markup: str) -> None:
        self.children.setdefault(self.index[id(parent)], []).append(markup)


def _find(root: Any, kind: str, name: str, file: str) -> Any:
    matches = [e for e in root.iterchildren(kind) if e.get("name") == name]
    if matches:
        return matches[0]
    names = [str(e.get("name")) for e in root.iterchildren(kind)]
    close = difflib.get_close_matches(name, names, n=3, cutoff=0.6)
    hint = f"; did you mean {', '.join(repr(n) for n in close)}?" if close else ""
    raise UsageError(f"--override: the robot has no {kind} named '{name}'{hint}", file=file)


def _plan(root: Any, overrides: Sequence[Override], file: str) -> tuple[list[Any], _Edits]:
    elements = [e for e in root.iter() if isinstance(e.tag, str)]
    edits = _Edits(elements, file)
    for o in overrides:
        element = _find(root, o.kind, o.name, file)
        if o.kind == "joint":
            _plan_joint(element, o, edits)
        else:
            _plan_link(element, o, edits)
    for name, attributes in edits.new_limits.items():
        missing = [a for a in ("effort", "velocity") if a not in attributes]
        if missing:
            raise UsageError(
                f"--override: joint '{name}' has no <limit>; a new one needs effort and "
                f"velocity: add {' and '.join(f'{name}.{a}=...' for a in missing)}",
                file=file,
            )
        markup = " ".join(f'{key}="{value}"' for key, value in attributes.items())
        edits.insert(_find(root, "joint", name, file), f"<limit {markup}/>")
    return elements, edits


def _plan_joint(joint: Any, o: Override, edits: _Edits) -> None:
    kind, where, file = joint.get("type", ""), f"--override '{o.spec}'", edits.file
    if o.field == "axis":
        if kind in ("fixed", "floating"):
            raise UsageError(f"{where}: joint '{o.name}' is {kind}: it has no axis", file=file)
        value = " ".join(_number(v) for v in o.values)
        axis = joint.find("axis")
        if axis is not None:
            edits.set(axis, "xyz", value)
        else:
            edits.insert(joint, f'<axis xyz="{value}"/>')
        return
    if kind in ("fixed", "floating", "planar") or (
        o.field in ("lower", "upper") and kind == "continuous"
    ):
        what = "position limits" if o.field in ("lower", "upper") else f"an {o.field} limit"
        raise UsageError(f"{where}: joint '{o.name}' is {kind}: it has no {what}", file=file)
    limit = joint.find("limit")
    value = _number(o.values[0])
    if limit is not None:
        edits.set(limit, o.field, value)
    else:
        edits.new_limits.setdefault(o.name, {})[o.field] = value


def _plan_link(link: Any, o: Override, edits: _Edits) -> None:
    where, file = f"--override '{o.spec}'", edits.file
    inertial = link.find("inertial")
    mass = inertial.find("mass") if inertial is not None else None
    if mass is None:
        raise UsageError(
            f"{where}: link '{o.name}' has no <inertial> mass to change (add one to the file)",
            file=file,
        )
    if o.field == "com":
        value = " ".join(_number(v) for v in o.values)
        origin = inertial.find("origin")
        if origin is not None:
            edits.set(origin, "xyz", value)
        else:
            edits.insert(inertial, f'<origin xyz="{value}"/>')
        return
    edits.set(mass, "value", _number(o.values[0]))
    inertia = inertial.find("inertia")
    try:
        old = float(mass.get("value", ""))
    except ValueError:
        old = math.nan
    if inertia is None or not (math.isfinite(old) and old > 0):
        return  # nothing to scale (an invalid mass is reported by validation)
    scale = o.values[0] / old
    for key in _INERTIA_KEYS:
        try:
            moment = float(inertia.get(key, "0"))
        except ValueError:
            continue
        edits.set(inertia, key, _number(moment * scale))


def _local_name(tag: str) -> str:
    return tag.rpartition("}")[2]


def _set_attribute(start_tag: str, attribute: str, value: str) -> str:
    pattern = re.compile(rf"(\s{re.escape(attribute)}\s*=\s*)(\"[^\"]*\"|'[^']*')")
    if pattern.search(start_tag):
        return pattern.sub(lambda m: f'{m.group(1)}"{value}"', start_tag, count=1)
    end = len(start_tag) - (2 if start_tag.endswith("/>") else 1)
    return f'{start_tag[:end].rstrip()} {attribute}="{value}"{start_tag[end:]}'


def _edit_text(text: str, elements: list[Any], edits: _Edits) -> str | None:
    """Apply ``edits`` to ``text``; None when its start tags do not line up with ``elements``."""
    pieces, position, count = [], 0, 0
    for match in _TOKEN.finditer(text):
        tag = match.group("tag")
        if tag is None:
            continue
        if count >= len(elements) or _local_name(elements[count].tag) != tag.rpartition(":")[2]:
            return None
        start_tag = match.group(0)
        for attribute, value in edits.attributes.get(count, {}).items():
            start_tag = _set_attribute(start_tag, attribute, value)
        children = "".join(edits.children.get(count, ()))
        if children and match.group("close"):
            start_tag = f"{start_tag[:-2].rstrip()}>{children}</{tag}>"
        elif children:
            start_tag += children
        pieces += [text[position : match.start()], start_tag]
        position = match.end()
        count += 1
    if count != len(elements):
        return None
    pieces.append(text[position:])
    return "".join(pieces)


def apply_overrides(data: bytes, root: Any, overrides: Sequence[Override], file: str) -> bytes:
    """``data`` (strictly parsed into ``root``) with ``overrides`` applied, lines unchanged.

    Raises:
        UsageError: An override names a joint or link the robot does not have, or a field
            that element cannot have (the position limits of a continuous joint, a fixed
            joint's axis or effort, the mass of a link without ``<inertial>``).
    """
    elements, edits = _plan(root, overrides, file)
    text = data.decode("utf-8")
    edited = _edit_text(text, elements, edits)
    if edited is None:  # markup the tokenizer does not follow: rewrite the tree instead
        from lxml import etree

        tree = root.getroottree()
        for element_index, attributes in edits.attributes.items():
            for attribute, value in attributes.items():
                elements[element_index].set(attribute, value)
        for element_index, children in edits.children.items():
            for markup in children:
                elements[element_index].append(etree.fromstring(markup))
        return bytes(etree.tostring(tree, encoding="utf-8", xml_declaration=True))
    return edited.encode("utf-8")


def describe(overrides: Sequence[Override]) -> list[str]:
    """The overrides as given, for settings and report headers."""
    return [o.spec for o in overrides]
