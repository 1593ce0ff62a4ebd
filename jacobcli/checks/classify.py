"""What a file given to ``jacob check`` is: a robot, a macro library, an include fragment or SRDF.

A file is a robot when it expands to a ``<robot>`` with links; the decision is made on the
expansion, never on the file's top-level elements (a top level that only includes the file that
builds the robot is a robot). The kinds that are not robots:

- **SRDF** (``*.srdf``, ``*.srdf.xacro``, or a document of MoveIt's semantic elements such as
  ``<group>`` and ``<disable_collisions>`` and no ``<link>``): it describes a URDF, it is not one.
- **macro library**: xacro expands it to no ``<link>`` (only macro and property definitions).
- **include fragment**: a file that is not a robot on its own. xacro fails only because the
  file uses a macro or a property it does not define (``unknown macro name``, ``name 'x' is
  not defined``) while its ``<robot>`` has no ``name`` or it declares no ``<link>`` of its own,
  or an argument while it declares no ``<xacro:arg>`` at all (a top level declares its
  arguments): the file that includes it defines what it uses. Or it expands to links but its
  ``<robot>`` has no ``name``, which URDF requires of a robot (the includer names the robot).
  Or its ``<robot>`` has neither a name nor a link (a placeholder).

In a directory sweep these files are skipped and counted; a file named on the command line
that is not a robot is reported by J004 (``not-a-robot``).
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from enum import Enum
from pathlib import Path
from typing import Any, NamedTuple

from lxml import etree

from jacobcli.errors import JacobError, NotARobotError, UrdfStructureError, XacroError

SRDF_SUFFIXES = (".srdf", ".srdf.xacro")
SRDF_ELEMENTS = frozenset(
    {
        "group",
        "group_state",
        "virtual_joint",
        "end_effector",
        "disable_collisions",
        "passive_joint",
        "link_sphere_approximation",
        "disable_default_collisions",
        "enable_collisions",
    }
)
"""Elements of MoveIt's SRDF; a URDF has none of them."""
_XACRO_DEFINITIONS = frozenset({"macro", "property", "arg"})
"""xacro elements that only define things: a file of these alone cannot expand to a link."""
_UNDEFINED_SYMBOL = (
    re.compile(r"unknown macro name:?\s*(?:xacro:)?(?P<name>[\w.:-]+)"),
    re.compile(r"name '(?P<name>[^']+)' is not defined"),
)
"""xacro's messages for a macro or property used but not defined (xacro 2.x wording)."""
_UNDEFINED_ARGUMENT = re.compile(r"Undefined substitution argument (?P<name>[\w.-]+)")
_MAX_SNIFF_BYTES = 32 * 1024 * 1024


class FileKind(str, Enum):
    """What a checked file turned out to be."""

    ROBOT = "robot"
    MACRO_LIBRARY = "macro-library"
    FRAGMENT = "fragment"
    SRDF = "srdf"

    @property
    def noun(self) -> str:
        """The kind as a noun: ``macro library``, ``include fragment``, ``SRDF``, ``robot``."""
        return {
            FileKind.ROBOT: "robot",
            FileKind.MACRO_LIBRARY: "macro library",
            FileKind.FRAGMENT: "include fragment",
            FileKind.SRDF: "SRDF",
        }[self]

    def counted(self, count: int) -> str:
        """``1 macro library``, ``3 macro libraries``, ``2 SRDF``."""
        if count == 1 or self is FileKind.SRDF:
            return f"{count} {self.noun}"
        plural = self.noun[:-1] + "ies" if self.noun.endswith("y") else self.noun + "s"
        return f"{count} {plural}"


class Classification(NamedTuple):
    """A file that is not a robot: its kind and the reason, in one line."""

    kind: FileKind
    reason: str


class SourceSummary(NamedTuple):
    """What a file's own XML declares, before any expansion."""

    root: str
    """Local name of the root element ('' when the file does not parse)."""
    robot_name: str | None
    macros: tuple[str, ...]
    """Names of the macros defined in the file."""
    args: tuple[str, ...]
    """Names of the ``<xacro:arg>`` the file declares (complete only when read to the end)."""
    own_links: bool
    """A ``<link>`` outside macro definitions (the summary stops reading at the first)."""
    may_expand: bool
    """An include, a macro call or ``xacro:element``/``insert_block`` outside definitions: the
    expansion can contain more than the file shows."""
    srdf_elements: tuple[str, ...]


def srdf_by_name(path: str) -> Classification | None:
    """SRDF when the file name says so (``.srdf``, ``.srdf.xacro``, any case)."""
    if path.lower().endswith(SRDF_SUFFIXES):
        return Classification(FileKind.SRDF, _srdf_reason("its name"))
    return None


def _srdf_reason(evidence: str) -> str:
    return (
        f"an SRDF (MoveIt semantic robot description, by {evidence}), not a URDF: check the "
        "URDF it describes"
    )


def summarize(path: Path, *, stop_at_link: bool = True) -> SourceSummary | None:
    """Read ``path`` (no entities, no network) and summarize it; None when it does not parse.

    With ``stop_at_link`` the read stops at the first ``<link>`` outside macro definitions (a
    URDF's first lines), so a 50 000-link robot costs no more than a small one.
    """
    try:
        if path.stat().st_size > _MAX_SNIFF_BYTES:
            return None
        events = etree.iterparse(
            str(path),
            events=("start", "end"),
            resolve_entities=False,
            no_network=True,
            load_dtd=False,
            huge_tree=False,
        )
        return _summarize_events(events, stop_at_link)
    except (OSError, etree.XMLSyntaxError, ValueError):
        return None


def _summarize_events(
    events: Iterator[tuple[str, Any]], stop_at_link: bool
) -> SourceSummary | None:
    root = ""
    robot_name: str | None = None
    macros: list[str] = []
    args: list[str] = []
    srdf: set[str] = set()
    own_links = may_expand = False
    definitions = 0  # depth inside <xacro:macro>/<xacro:property>
    depth = 0
    for event, element in events:
        tag = element.tag
        if not isinstance(tag, str):
            continue
        namespace, _, local = tag[1:].partition("}") if tag.startswith("{") else ("", "", tag)
        in_xacro = "xacro" in namespace
        defining = in_xacro and local in ("macro", "property")
        if event == "end":
            depth -= 1
            if defining:
                definitions -= 1
            if depth > 0:
                element.clear()
            continue
        depth += 1
        if depth == 1:
            root, robot_name = local, element.get("name")
            continue
        if defining:
            if local == "macro":
                macros.append(element.get("name", ""))
            definitions += 1
            continue
        if definitions:
            continue  # nothing inside a definition is expanded unless it is called
        if in_xacro:
            if local == "arg":
                args.append(element.get("name", ""))
            elif local not in _XACRO_DEFINITIONS | {"if", "unless"}:
                may_expand = True  # include, element, attribute, insert_block or a macro call
        elif local == "link":
            own_links = True
            if stop_at_link:
                break
        elif local in SRDF_ELEMENTS:
            srdf.add(local)
    if not root:
        return None
    return SourceSummary(
        root=root,
        robot_name=robot_name,
        macros=tuple(sorted(set(macros))),
        args=tuple(sorted(set(args))),
        own_links=own_links,
        may_expand=may_expand,
        srdf_elements=tuple(sorted(srdf)),
    )


def classify_source(path: Path) -> Classification | None:
    """A non-robot kind proven from the file alone, without expanding it; None: expand to know.

    SRDF by name or by its elements; a xacro macro library when the file has no link, include
    or macro call outside definitions, so that no expansion of it can contain a link.
    """
    by_name = srdf_by_name(str(path))
    if by_name is not None:
        return by_name
    summary = summarize(path)
    if summary is None or summary.root != "robot" or summary.own_links:
        return None
    if summary.srdf_elements:
        return Classification(FileKind.SRDF, _srdf_reason(_elements(summary.srdf_elements)))
    if is_xacro_name(path.name) and not summary.may_expand:
        return Classification(FileKind.MACRO_LIBRARY, _library_reason(summary))
    if not summary.may_expand and not (summary.robot_name or "").strip():
        return Classification(
            FileKind.FRAGMENT,
            "an include fragment, not a robot: its <robot> has neither a name nor a link "
            "(a placeholder for a file that includes it)",
        )
    return None


def classify_load_error(error: JacobError, path: Path | None) -> Classification | None:
    """The non-robot kind a loading error reveals, or None when the error is a real one.

    ``NotARobotError`` (the expansion has no link) is a macro library, or SRDF when the file
    holds SRDF elements; an undefined macro or property in a file that is not a robot on its
    own (see the module docstring) is an include fragment.
    """
    if path is None or not isinstance(error, NotARobotError | UrdfStructureError | XacroError):
        return None  # cheap first: a 50 000-link file refused by a limit is not read again
    if isinstance(error, UrdfStructureError) and not is_xacro_name(path.name):
        return None
    summary = summarize(path, stop_at_link=isinstance(error, UrdfStructureError))
    if isinstance(error, NotARobotError):
        if summary is not None and summary.srdf_elements:
            return Classification(FileKind.SRDF, _srdf_reason(_elements(summary.srdf_elements)))
        return Classification(FileKind.MACRO_LIBRARY, _library_reason(summary))
    if summary is None or summary.root != "robot":
        return None
    nameless = not (summary.robot_name or "").strip()
    if isinstance(error, UrdfStructureError) and nameless:
        return Classification(
            FileKind.FRAGMENT,
            "an include fragment, not a robot: it expands, but its <robot> has no name, which "
            "a robot must have; the file that includes it names the robot",
        )
    if not isinstance(error, XacroError):
        return None
    argument = _UNDEFINED_ARGUMENT.search(error.message)
    if argument is not None:
        name = argument.group("name")
        if summary.args:
            return None  # a top level (it declares arguments): the user must pass it (J002)
        return Classification(
            FileKind.FRAGMENT,
            f"an include fragment, not a robot: it uses the argument '{name}' and declares no "
            f"<xacro:arg>, so the file that includes it does; if it is a robot of its own, "
            f"pass --xacro-arg {name}:=VALUE ({' '.join(error.message.split())})",
        )
    symbol = undefined_symbol(error.message)
    if symbol is None:
        return None
    if not nameless and summary.own_links:
        return None  # a robot of its own: the undefined name is its own mistake
    why = "its <robot> has no name" if nameless else "it has no link of its own"
    return Classification(
        FileKind.FRAGMENT,
        f"an include fragment, not a robot: it uses '{symbol}', which it does not define, and "
        f"{why}; the file that includes it defines it ({' '.join(error.message.split())})",
    )


def is_xacro_name(name: str) -> bool:
    """True for ``*.xacro`` (any case)."""
    return name.lower().endswith(".xacro")


def undefined_symbol(message: str) -> str | None:
    """The macro or property name in xacro's "not defined" message, or None."""
    for pattern in _UNDEFINED_SYMBOL:
        found = pattern.search(message)
        if found:
            return found.group("name")
    return None


def _library_reason(summary: SourceSummary | None) -> str:
    defines = ""
    if summary is not None and summary.macros:
        shown = ", ".join(summary.macros[:5]) + (", ..." if len(summary.macros) > 5 else "")
        word = "macro" if len(summary.macros) == 1 else "macros"
        defines = f" (it defines the {word} {shown})"
    return (
        f"a xacro macro library: it expands to no <link>{defines}; check the file that includes it"
    )


def _elements(names: tuple[str, ...]) -> str:
    return "its " + ", ".join(f"<{name}>" for name in names[:3]) + " elements"
