"""Per-file-ignore globs: the same answers as ``fnmatch``, in time linear in the patterns."""

from __future__ import annotations

import fnmatch
import time

import pytest
from conftest import hang_guard

from jacobcli.checks.selection import Glob, RuleSelection

PATTERNS = [
    "*",
    "",
    "a",
    "*.urdf",
    "robots/*",
    "robots/*.urdf",
    "*/arm/*",
    "a*b*c",
    "*a*a*",
    "ab*ba",
    "x?z",
    "[ab]*",
    "[!a]*",
    "*[",
    "a[b",
    "**",
    "*.xacro*",
    "urdf/*/*.urdf",
]
TEXTS = [
    "",
    "a",
    "b",
    "aa",
    "aba",
    "abba",
    "abcba",
    "abc",
    "xyz",
    "x/z",
    "robots/r.urdf",
    "robots/sub/r.urdf",
    "r.urdf",
    "r.urdfx",
    "a/arm/b",
    "arm/b",
    "m.xacro",
    "m.xacro.bak",
    "urdf/a/b.urdf",
    "urdf/b.urdf",
    "a[b",
    "*[",
    "ab[",
]


@pytest.mark.parametrize("pattern", PATTERNS)
def test_a_prepared_glob_matches_what_fnmatch_matches(pattern: str) -> None:
    glob = Glob(pattern)
    for text in TEXTS:
        assert glob.matches(text) == fnmatch.fnmatchcase(text, pattern), (pattern, text)


def test_thousands_of_per_file_ignores_stay_linear() -> None:
    pairs = tuple((f"robots/generated_{i}/*.urdf", ("J201",)) for i in range(30_000))
    pairs += (("robots/keep/*.urdf", ("J301",)),)
    selection = RuleSelection(per_file_ignores=pairs)
    started = time.monotonic()
    for index in range(10):
        assert selection.ignored_for(f"robots/keep/r{index}.urdf") == ("J301",)
        assert selection.ignored_for(f"robots/generated_{index}/r.urdf") == ("J201",)
    assert time.monotonic() - started < hang_guard()  # a hang guard: 30,000 x 20 ran for 30 s+
