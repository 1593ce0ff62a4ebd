"""The parsed tree of a description's validated text, parsed once and shared by its readers.

The loader parses every input strictly (:func:`~jacobcli.loading.xml_strict.parse_strict`) and
leaves the tree here; the rules that read elements the description does not record (meshes,
transmissions, visuals) and the second parser take it instead of parsing the same text again.
The tree is shared: read it, never change it (a reader that edits works on a copy).
"""

from __future__ import annotations

from collections import OrderedDict

from lxml import etree

from jacobcli.loading.limits import DEFAULT_LIMITS, InputLimits

KEPT = 2
"""Trees kept (the last texts parsed): a file's description and one rebuilt from it."""
_TREES: OrderedDict[tuple[str, str], etree._Element] = OrderedDict()


def remember(text: str, file: str, root: etree._Element) -> None:
    """Keep ``root``, the strict parse of ``text``, for the next readers of that text."""
    _TREES[(text, file)] = root
    _TREES.move_to_end((text, file))
    while len(_TREES) > KEPT:
        _TREES.popitem(last=False)


def validated_tree(text: str, file: str, limits: InputLimits = DEFAULT_LIMITS) -> etree._Element:
    """The ``<robot>`` root of ``text`` (already validated), parsed strictly at most once.

    Read-only: every caller gets the same tree.
    """
    key = (text, file)
    root = _TREES.get(key)
    if root is None:
        from jacobcli.loading.xml_strict import parse_strict

        root = parse_strict(text.encode("utf-8"), file, limits)
        remember(text, file, root)
    return root
