"""Shared test fixtures: sample paths, example-robot-data, a clean environment, running jacob."""

from __future__ import annotations

import contextlib
import importlib.metadata
import io
import os
import sys
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SAMPLES = REPO / "sample_urdfs"
SCHEMA_PATH = REPO / "jacobcli" / "schema" / "jacob-output.schema.json"

_ENV_EXACT = ("NO_COLOR", "FORCE_COLOR", "ROS_PACKAGE_PATH", "AMENT_PREFIX_PATH")

# One BLAS thread and OpenBLAS's own core detection, for jacob processes the tests start (the
# Makefile sets them for this process too; `make test-blas` re-runs numerics with two threads).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.pop("OPENBLAS_CORETYPE", None)


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Benchmarks (``@pytest.mark.bench``) run only when ``-m`` selects them (make bench-smoke)."""
    if "bench" in (config.getoption("markexpr") or ""):
        return
    skip = pytest.mark.skip(reason="a benchmark: run with -m bench (make bench-smoke)")
    for item in items:
        if item.get_closest_marker("bench") is not None:
            item.add_marker(skip)


def _find_erd_robots() -> Path | None:
    """example-robot-data's ``robots`` directory, located from the installed distribution."""
    try:
        dist = importlib.metadata.distribution("example-robot-data")
    except importlib.metadata.PackageNotFoundError:
        return None
    for file in dist.files or ():
        parts = file.parts
        if "example-robot-data" in parts and "robots" in parts:
            index = parts.index("robots")
            if index > 0 and parts[index - 1] == "example-robot-data":
                robots = Path(str(dist.locate_file(Path(*parts[: index + 1]))))
                if robots.is_dir():
                    return robots
    return None


ERD_ROBOTS: Path | None = _find_erd_robots()
"""``.../cmeel.prefix/share/example-robot-data/robots`` or None when not installed."""


def erd(relative: str) -> Path:
    """A file under example-robot-data's robots directory.

    example-robot-data is a declared test dependency: when it (or the file) is missing the test
    fails, so a broken test environment never passes green by skipping the real robots.
    """
    if ERD_ROBOTS is None:
        pytest.fail("example-robot-data is not installed (pip install -e '.[test]')")
    path = ERD_ROBOTS / relative
    if not path.exists():
        pytest.fail(f"{relative} is not in this example-robot-data")
    return path


TIME_FACTOR = float(os.environ.get("JACOB_TEST_TIME_FACTOR") or 1)
"""Multiplies every wall-clock limit of the suite (CI on a loaded machine may set 3 or more)."""


def hang_guard(seconds: float = 60.0) -> float:
    """A wall-clock limit that catches hangs, never a speed target: at least 60 s, scaled by
    ``JACOB_TEST_TIME_FACTOR``. Speed is measured by ``make bench``."""
    return max(seconds, 60.0) * TIME_FACTOR


def _find_realworld() -> Path | None:
    """The real-world corpus: ``$JACOB_REALWORLD``, else ``shared/realworld`` beside the checkout
    or beside one of its parent directories (``../shared/realworld`` from the repository)."""
    configured = os.environ.get("JACOB_REALWORLD")
    if configured:
        return Path(configured)
    for parent in REPO.parents:
        candidate = parent / "shared" / "realworld"
        if candidate.is_dir():
            return candidate
    return None


REALWORLD: Path | None = _find_realworld()
"""The verbatim upstream robot descriptions of ``../shared/realworld`` (see its README.md)."""


def realworld(relative: str = "") -> Path:
    """A file or folder of the real-world corpus; a missing corpus fails the test, never skips."""
    if REALWORLD is None or not REALWORLD.is_dir():
        pytest.fail("the real-world corpus ../shared/realworld is missing (or set JACOB_REALWORLD)")
    path = REALWORLD / relative
    if not path.exists():
        pytest.fail(f"{relative} is not in the real-world corpus {REALWORLD}")
    return path


IMPORT_PROBE = """
import json, sys
from jacobcli.cli.main import main
code = main(sys.argv[1:])
sys.stdout.flush()
sys.stderr.write("\\nMODULES " + json.dumps(sorted({m.split('.')[0] for m in sys.modules})) + "\\n")
sys.stderr.write("CODE " + str(code) + "\\n")
"""


def run_import_probe(*args: str) -> tuple[int, set[str]]:
    """Run jacob in a fresh interpreter; its exit code and the top-level modules it imported."""
    import json
    import subprocess

    done = subprocess.run(
        [sys.executable, "-c", IMPORT_PROBE, *args],
        capture_output=True,
        text=True,
        timeout=hang_guard(120),
    )
    lines = done.stderr.splitlines()
    modules = next(line for line in lines if line.startswith("MODULES "))
    code = next(line for line in lines if line.startswith("CODE "))
    return int(code.split()[1]), set(json.loads(modules.split(" ", 1)[1]))


@pytest.fixture
def clean_env(monkeypatch: pytest.MonkeyPatch) -> pytest.MonkeyPatch:
    """Remove the variables that change jacob's behaviour (colour, JACOB_*, ROS paths)."""
    for name in list(os.environ):
        if name in _ENV_EXACT or name.startswith("JACOB_"):
            monkeypatch.delenv(name, raising=False)
    return monkeypatch


@dataclass(frozen=True)
class JacobRun:
    """The outcome of one in-process ``jacob`` invocation."""

    code: int
    stdout: str
    stderr: str

    def json(self) -> dict:
        """Parse stdout as the one JSON document it must be."""
        import json

        return json.loads(self.stdout)


@contextlib.contextmanager
def _stdin(data: bytes | str | None) -> Iterator[None]:
    if data is None:
        yield
        return
    raw = data.encode("utf-8") if isinstance(data, str) else data
    saved = sys.stdin
    sys.stdin = io.TextIOWrapper(io.BytesIO(raw), encoding="utf-8")  # .buffer holds the bytes
    try:
        yield
    finally:
        sys.stdin = saved


def run_jacob(args: Sequence[str | Path], input: bytes | str | None = None) -> JacobRun:
    """Call ``jacobcli.cli.main.main`` in-process, capturing stdout, stderr and the exit code."""
    from jacobcli.cli.main import main

    out, err = io.StringIO(), io.StringIO()
    with _stdin(input), contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main([str(a) for a in args])
    return JacobRun(code=code, stdout=out.getvalue(), stderr=err.getvalue())


@pytest.fixture
def jacob(clean_env: pytest.MonkeyPatch) -> Callable[..., JacobRun]:
    """``run_jacob`` in a clean environment."""
    return run_jacob


@pytest.fixture(scope="session")
def output_schema() -> dict:
    """The JSON schema every ``--format json`` document must satisfy."""
    import json

    return json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))


def validate_output(document: dict, schema: dict) -> None:
    """Validate a jacob JSON document against the output schema (raises on failure)."""
    import jsonschema

    jsonschema.Draft202012Validator(schema).validate(document)
