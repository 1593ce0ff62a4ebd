"""Bringing one file to the stages of ``jacob check``: classify, load, build the model, pick frames.

:func:`prepare` fills a :class:`~jacobcli.checks.model.CheckContext` and says which stages are
reached. The model is built whenever one can be: inertia and mass problems (J121, J122), broken
mimics (J116-J119) and any structural error the user ignored or downgraded below error never stop
it; only the tree errors no model can be built from (:data:`TREE_RULES`) and the structural
errors the user kept as errors do.
"""

from __future__ import annotations

import contextlib
import io
import sys
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import NamedTuple

from jacobcli.checks.classify import Classification, classify_load_error, classify_source
from jacobcli.checks.model import CheckContext, Rule, Severity
from jacobcli.checks.selection import RuleSelection
from jacobcli.errors import JacobError
from jacobcli.loading.confinement import refuse_outside_trees
from jacobcli.loading.description import Description, UrdfJoint
from jacobcli.loading.loader import NON_BLOCKING_RULES

TREE_RULES = frozenset(f"J{number}" for number in range(101, 112))
"""Structural errors no model can be built from, whatever the user ignores: names, duplicates,
missing links, several parents, cycles, roots, no links, unknown joint types, malformed numbers
and zero axes (J101-J111)."""
NOT_LOADED = "the file did not load"
Progress = Callable[[str], None]


class Prepared(NamedTuple):
    """What :func:`prepare` reached.

    Attributes:
        classification: Set when the file is not a robot (nothing else is then loaded).
        model_skipped: Why the model stage does not run (None: it runs).
        frames_note: Frames left out on purpose (leaf links no joint moves), one line.
        crashed: A bug while loading, as (what was running, the exception).
    """

    classification: Classification | None = None
    model_skipped: str | None = None
    frames_note: str | None = None
    crashed: tuple[str, Exception] | None = None


def prepare(
    context: CheckContext,
    frames: Sequence[str],
    rules: Sequence[Rule],
    selection: RuleSelection,
    tell: Progress,
) -> Prepared:
    """Classify and load ``context.file`` into ``context``: description, model and frames.

    Without ``frames`` the leaf links are checked, except those no joint moves (no moving
    joint between them and the root, and a fixed root joint), whose Jacobian is zero whatever
    the model; the note says how many were left out.
    """
    from jacobcli.loading.loader import load_description, robot_from_description

    options = context.load_options
    path = None if options.location == "-" else Path(options.location)
    if options.untrusted:  # before anything reads the file, classification included
        try:
            refuse_outside_trees(options.location, options.trees)
        except JacobError as error:
            context.load_error = error
            return Prepared(model_skipped=NOT_LOADED)
    if path is not None and path.is_file() and options.xacro is not False:
        known = classify_source(path)
        if known is not None:
            return Prepared(classification=known, model_skipped=known.reason)
    try:
        tell("reading and parsing the file")
        context.description = load_description(options, raise_on_error=False)
    except JacobError as error:
        found = classify_load_error(error, path)
        if found is not None:
            return Prepared(classification=found, model_skipped=found.reason)
        context.load_error = error
        return Prepared(model_skipped=NOT_LOADED)
    except MemoryError:
        raise  # the batch runner reports the memory budget by name
    except Exception as error:  # a bug in the loader: report it, check the other files
        return Prepared(model_skipped=NOT_LOADED, crashed=("loading the file", error))
    description = context.description
    blocking = blocking_problems(description, rules, selection)
    if blocking:
        return Prepared(model_skipped=_structural_reason(blocking))
    try:
        tell("building the Pinocchio model")
        context.robot = robot_from_description(description, options)
    except JacobError as error:
        context.load_error = error
        return Prepared(model_skipped="the Pinocchio model did not build")
    except MemoryError:
        raise
    except Exception as error:
        return Prepared(
            model_skipped="the Pinocchio model did not build",
            crashed=("building the model", error),
        )
    note = None
    names = tuple(frames)
    if not names:
        static = static_links(description, context.robot.root_joint)
        names = tuple(n for n in context.robot.leaf_links() if n not in static)
        left_out = len(context.robot.leaf_links()) - len(names)
        if left_out:
            note = f"{left_out} leaf link(s) moved by no joint not checked (zero Jacobian)"
    found_frames = []
    for name in names:
        try:
            found_frames.append(context.robot.frame(name))
        except JacobError as error:
            context.load_error = context.load_error or error
    context.frames = tuple(found_frames)
    return Prepared(frames_note=note)


def blocking_problems(
    description: Description, rules: Sequence[Rule], selection: RuleSelection
) -> list[object]:
    """The structural errors that stop the model from being built.

    A tree error (:data:`TREE_RULES`) always does; another error does only while its rule runs
    on this file at error severity (not ignored, not downgraded); the loader's non-blocking
    rules (inertia, broken mimics) never do.
    """
    running = {rule.id: rule for rule in rules}
    blocking = []
    for problem in description.problems:
        rule_id = getattr(problem, "rule_id", "")
        if getattr(problem, "severity", None) != "error" or rule_id in NON_BLOCKING_RULES:
            continue
        if rule_id in TREE_RULES:
            blocking.append(problem)
            continue
        rule = running.get(rule_id)
        if rule is None:
            continue
        override = selection.severity_of(rule.id, rule.name)
        if override is None or override is Severity.ERROR:
            blocking.append(problem)
    return blocking


def _structural_reason(problems: Sequence[object]) -> str:
    ids = sorted({str(getattr(p, "rule_id", "")) for p in problems})
    first = problems[0]
    line = getattr(first, "line", None)
    where = f" (first: line {line})" if line else ""
    return f"the description has structural errors: {', '.join(ids)}{where}"


def static_links(description: Description, root_joint: str) -> frozenset[str]:
    """Links with only fixed joints between them and the root, under a fixed root joint.

    No joint moves such a link: its Jacobian is zero in every configuration.
    """
    if root_joint != "fixed":
        return frozenset()
    below: dict[str, list[UrdfJoint]] = {}
    for joint in description.joints:
        below.setdefault(joint.parent, []).append(joint)
    static, todo = set(), [description.root_link]
    while todo:  # iterative: a 1000-deep chain must not recurse
        link = todo.pop()
        static.add(link)
        todo.extend(j.child for j in below.get(link, ()) if j.type == "fixed")
    return frozenset(static)


@contextlib.contextmanager
def standard_input(data: bytes | None) -> Iterator[None]:
    """Within the block, ``sys.stdin`` reads ``data`` (read by the parent before forking).

    A forked child's standard input is ``/dev/null`` (multiprocessing closes it), so ``-`` is
    read once in the parent and handed to the child with the request.
    """
    if data is None:
        yield
        return
    saved = sys.stdin
    sys.stdin = io.TextIOWrapper(io.BytesIO(data), encoding="utf-8")
    try:
        yield
    finally:
        sys.stdin = saved
