"""Print pip constraints pinning each runtime dependency of pyproject.toml to its floor.

``make test-lowest`` installs jacob with these constraints (``pip install -c``), the
lowest-direct resolution: every declared floor exactly, the transitive dependencies as the
resolver picks them. A dependency without a ``>=`` floor is an error, so none goes untested.
Usage: ``python .ci/lowest_constraints.py [pyproject.toml]``.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib  # type: ignore[no-redef]

_REQUIREMENT = re.compile(
    r"^\s*(?P<name>[A-Za-z0-9][A-Za-z0-9._-]*)\s*(?:\[[^\]]*\])?\s*(?P<specs>[^;]*?)\s*"
    r"(?:;\s*(?P<marker>.*?))?\s*$"
)
_FLOOR = re.compile(r">=\s*(?P<version>[^,\s]+)")


def floor_constraint(requirement: str) -> str:
    """``name==floor`` (with the requirement's environment marker) for one requirement."""
    match = _REQUIREMENT.match(requirement)
    if match is None:
        raise ValueError(f"cannot parse requirement {requirement!r}")
    floor = _FLOOR.search(match["specs"])
    if floor is None:
        raise ValueError(f"{requirement!r} declares no '>=' floor")
    marker = f"; {match['marker']}" if match["marker"] else ""
    return f"{match['name']}=={floor['version']}{marker}"


def constraints(pyproject: Path) -> list[str]:
    """The floor constraints of ``pyproject``'s ``[project] dependencies``."""
    project = tomllib.loads(pyproject.read_text(encoding="utf-8"))["project"]
    return [floor_constraint(requirement) for requirement in project["dependencies"]]


if __name__ == "__main__":
    path = Path(sys.argv[1] if len(sys.argv) > 1 else "pyproject.toml")
    print("\n".join(constraints(path)))
