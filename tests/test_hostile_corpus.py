"""Every hostile input of ``tests/hostile/corpus.py`` through the installed ``jacob`` executable.

Each case runs in a subprocess with an address-space limit (``prlimit``), a 10 s timeout, an
empty working directory that is also ``HOME`` and ``TMPDIR``, a canary file outside the corpus
and a canary environment variable, and a ``sitecustomize.py`` whose audit hook logs every
socket connection and name lookup. The cases run on a small thread pool once per session; each
test then checks one case's recorded outcome.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
import subprocess
import sys
import threading
import time
import uuid
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import IO

import pytest
from conftest import hang_guard

sys.path.insert(0, str(Path(__file__).resolve().parent))
from hostile.corpus import Case, all_cases

JACOB = Path(sys.executable).with_name("jacob")
TIMEOUT_SECONDS = hang_guard(60)
ADDRESS_SPACE_BYTES = 1536 * 1024 * 1024
PEAK_RSS_BYTES = 1024 * 1024 * 1024
"""Each run must stay within 1 GiB of resident memory (its own and its waited children's)."""
WORKERS = 3
CASES = all_cases()
SECRET_ENV = "JACOB_TEST_SECRET"
CPP_SOURCE = re.compile(r"\.(?:hpp|hxx|cpp|cc|h)\b|/include/pinocchio/")
INSPECT_ONLY = ("--tree",)
"""Case options only ``jacob inspect`` takes: the other commands run without them."""
DANGEROUS = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f\u202a-\u202e\u2066-\u2069]")
"""Terminal control characters (ESC, C1 controls such as CSI) and bidi overrides."""

SITECUSTOMIZE = """
import os, sys
_LOG = os.environ["JACOB_TEST_AUDIT_LOG"]
_EVENTS = {"socket.connect", "socket.getaddrinfo", "socket.gethostbyname", "socket.sendto",
           "socket.sendmsg", "urllib.Request", "http.client.connect"}
_OPENS = os.environ.get("JACOB_TEST_OPEN_LOG")
_OPENS_FD = os.open(_OPENS, os.O_WRONLY | os.O_APPEND | os.O_CREAT) if _OPENS else None
def _hook(event, args):
    if event in _EVENTS:
        with open(_LOG, "a", encoding="utf-8") as log:
            log.write(f"{event} {args!r}\\n")
    elif _OPENS_FD is not None and event in ("open", "os.listdir", "os.scandir"):
        if isinstance(args[0], str):  # os.write is not audited: no recursion
            os.write(_OPENS_FD, (os.path.abspath(args[0]) + "\\n").encode())
sys.addaudithook(_hook)
"""


@dataclass(frozen=True)
class Outcome:
    """What one jacob run did."""

    args: list[str]
    returncode: int | None
    stdout: str
    stderr: str
    seconds: float
    network: str
    created: list[str]
    timed_out: bool
    peak_rss_bytes: int


@dataclass(frozen=True)
class Sandbox:
    """The directories and canaries shared by every run."""

    root: Path
    secret_file: Path
    secret_text: str
    secret_env: str
    audit_log: Path
    site: Path
    corpus: Path


def _listing(path: Path) -> list[str]:
    return sorted(str(p.relative_to(path)) for p in path.rglob("*"))


def _substitute(content: bytes, sandbox: Sandbox, case_dir: Path) -> bytes:
    relative = os.path.relpath(sandbox.secret_file, case_dir)
    return content.replace(b"@SECRET_REL@", relative.encode()).replace(
        b"@SECRET@", str(sandbox.secret_file).encode()
    )


def write_case(case: Case, sandbox: Sandbox) -> Path:
    """Write the case's files under the corpus directory; return the entry path."""
    case_dir = sandbox.corpus / case.name
    for relative, content in case.files.items():
        data = content() if callable(content) else content
        raw = data.encode("utf-8") if isinstance(data, str) else data
        target = case_dir / relative
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(_substitute(raw, sandbox, case_dir))
    return case_dir / case.entry


def run_jacob(sandbox: Sandbox, case: Case, command: list[str], entry: Path) -> Outcome:
    """Run ``jacob <command> <entry> <case.args>`` in a fresh empty home; record everything."""
    home = sandbox.root / "homes" / f"{case.name}-{command[0]}-{uuid.uuid4().hex[:6]}"
    home.mkdir(parents=True)
    log = sandbox.audit_log.with_name(f"{home.name}.log")
    env = {
        **({"JACOB_TEST_OPEN_LOG": str(log.with_suffix(".opens"))} if case.log_opens else {}),
        "PATH": os.environ.get("PATH", "/usr/bin:/bin"),
        "HOME": str(home),
        "TMPDIR": str(home),
        "LANG": "C.UTF-8",
        "PYTHONPATH": str(sandbox.site),
        "JACOB_TEST_AUDIT_LOG": str(log),
        SECRET_ENV: sandbox.secret_env,
        "OPENBLAS_NUM_THREADS": "1",
        **case.env,
    }
    command = [part.replace("@CASE@", str(entry.parent)) for part in command]
    args = [
        "prlimit",
        f"--as={ADDRESS_SPACE_BYTES}",
        "--",
        str(JACOB),
        *command,
        str(entry),
        *(a for a in case.args if command[0] == "inspect" or a not in INSPECT_ONLY),
    ]
    corpus_before = _listing(sandbox.corpus / case.name)
    started = time.monotonic()
    process = subprocess.Popen(
        args,
        cwd=home,
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        start_new_session=True,
    )
    returncode, peak_rss, out, err, timed_out = _wait_with_usage(process)
    seconds = time.monotonic() - started
    created = [f"home/{p}" for p in _listing(home)]
    created += [
        f"corpus/{p}" for p in _listing(sandbox.corpus / case.name) if p not in corpus_before
    ]
    network = log.read_text(encoding="utf-8") if log.exists() else ""
    return Outcome(
        args=args[3:],
        returncode=returncode,
        stdout=out.decode("utf-8", "replace"),
        stderr=err.decode("utf-8", "replace"),
        seconds=seconds,
        network=network,
        created=created,
        timed_out=timed_out,
        peak_rss_bytes=peak_rss,
    )


def _wait_with_usage(process: subprocess.Popen[bytes]) -> tuple[int, int, bytes, bytes, bool]:
    """Collect output, kill the session after the timeout, and read the peak RSS (wait4)."""
    output: dict[str, bytes] = {}

    def drain(name: str, stream: IO[bytes]) -> None:
        output[name] = stream.read()

    readers = [
        threading.Thread(target=drain, args=(name, stream))
        for name, stream in (("out", process.stdout), ("err", process.stderr))
        if stream is not None
    ]
    for reader in readers:
        reader.start()
    fired = threading.Event()

    def kill() -> None:
        fired.set()
        with contextlib.suppress(ProcessLookupError):
            os.killpg(process.pid, 9)

    timer = threading.Timer(TIMEOUT_SECONDS, kill)
    timer.start()
    _, status, usage = os.wait4(process.pid, 0)
    timer.cancel()
    for reader in readers:
        reader.join()
    process.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
    peak = usage.ru_maxrss * 1024  # kilobytes on Linux
    return process.returncode, peak, output.get("out", b""), output.get("err", b""), fired.is_set()


@dataclass(frozen=True)
class CaseRuns:
    """The runs of one case: inspect (table), inspect --json for valid robots, check."""

    entry: Path
    table: Outcome
    json: Outcome | None
    check: Outcome | None


def _checkable(case: Case) -> bool:
    """Budget options are process-wide: under ``check`` they end the run (exit 2) by design.

    Cases that pass ``inspect``-only options (``--tree``, ``--frames``) are not run under
    ``check``, which rightly refuses them as usage errors.
    """
    not_for_check = ("--time-limit", "--memory-limit", "--tree", "--frames")
    return case.checkable and not any(arg in not_for_check for arg in case.args)


CHECK_SAMPLE = (
    "empty",
    "mismatched-tags",
    "two-parents",
    "origin-xyz-nan",
    "billion-laughs",
    "chain-50k",
    "mesh-absolute",
    "xacro-include-outside",
    "xacro-untrusted",
    "name-rich-link",
    "overflow-origins-1e308-svd",
    "nested-robot",
)
"""The cases ``jacob check`` runs on in the fast suite (one per kind); ``-m slow`` runs all."""


@pytest.fixture(scope="session")
def sandbox(tmp_path_factory: pytest.TempPathFactory) -> Sandbox:
    """The canaries, the audit hook and the empty corpus directory."""
    if shutil.which("prlimit") is None:
        pytest.fail("prlimit (util-linux) is needed to bound the address space")
    root = tmp_path_factory.mktemp("hostile")
    secret_text = f"CANARY-FILE-{uuid.uuid4().hex}"
    made = Sandbox(
        root=root,
        secret_file=root / "secret" / "canary.txt",
        secret_text=secret_text,
        secret_env=f"CANARY-ENV-{uuid.uuid4().hex}",
        audit_log=root / "audit" / "network.log",
        site=root / "site",
        corpus=root / "corpus",
    )
    for directory in (made.secret_file.parent, made.audit_log.parent, made.site):
        directory.mkdir(parents=True)
    made.secret_file.write_text(secret_text + "\n", encoding="utf-8")
    (made.site / "sitecustomize.py").write_text(SITECUSTOMIZE, encoding="utf-8")
    return made


def _run_all(
    sandbox: Sandbox, cases: list[Case], check: bool, inspect: bool = True
) -> dict[str, CaseRuns]:
    def run_case(case: Case) -> tuple[str, CaseRuns]:
        entry = write_case(case, sandbox)
        command = list(case.command)
        table = run_jacob(sandbox, case, command, entry) if inspect else None
        as_json = run_jacob(sandbox, case, [*command, "--json"], entry) if case.valid else None
        checked = run_jacob(sandbox, case, ["check"], entry) if check else None
        return case.name, CaseRuns(entry, table, as_json, checked)  # type: ignore[arg-type]

    with ThreadPoolExecutor(max_workers=WORKERS) as pool:
        return dict(pool.map(run_case, cases))


@pytest.fixture(scope="session")
def corpus_runs(sandbox: Sandbox) -> dict[str, CaseRuns]:
    """Run inspect on every case (and check on the sample), in parallel; name -> runs."""
    runs = _run_all(sandbox, [c for c in CASES if c.name not in CHECK_SAMPLE], check=False)
    sample = [c for c in CASES if c.name in CHECK_SAMPLE]
    runs.update(_run_all(sandbox, sample, check=True))
    return runs


def _assert_contained(outcome: Outcome, sandbox: Sandbox) -> None:
    """The invariants of every run, whatever the input."""
    where = f"{' '.join(outcome.args)}\nstdout: {outcome.stdout[-2000:]}\nstderr: {outcome.stderr}"
    assert not outcome.timed_out, f"did not end within {TIMEOUT_SECONDS} s: {where}"
    peak_mib = outcome.peak_rss_bytes / 2**20
    assert outcome.peak_rss_bytes < PEAK_RSS_BYTES, f"peak RSS {peak_mib:.0f} MiB: {where}"
    assert outcome.returncode is not None and outcome.returncode >= 0, f"killed by signal: {where}"
    assert "Traceback" not in outcome.stderr, where
    for canary in (sandbox.secret_text, sandbox.secret_env):
        assert canary not in outcome.stdout and canary not in outcome.stderr, f"leak: {where}"
    assert not outcome.created, f"created files {outcome.created}: {where}"
    assert not outcome.network, f"network activity {outcome.network}: {where}"
    assert "\x1b" not in outcome.stdout and "\x1b" not in outcome.stderr, where
    assert not CPP_SOURCE.search(outcome.stderr), f"C++ source location leaked: {where}"


def _error_line(outcome: Outcome) -> str:
    lines = outcome.stderr.splitlines()
    errors = [line for line in lines if line.startswith("jacob: error: ")]
    assert len(errors) == 1, f"expected one error line, got: {outcome.stderr!r}"
    assert lines[-1] == errors[0], f"the error must be the last line: {outcome.stderr!r}"
    return errors[0]


def _expected_line(case: Case, entry: Path) -> int:
    text = entry.read_bytes()
    offset = text.find(case.line_of.encode()) if case.line_of else 0
    assert offset >= 0, f"line marker {case.line_of!r} not in {entry}"
    return text.count(b"\n", 0, offset) + 1


def _strict_json(text: str) -> dict:
    def refuse(constant: str) -> None:
        raise ValueError(f"non-strict JSON constant {constant}")

    return json.loads(text, parse_constant=refuse)


def _shown(name: str) -> str:
    """How a name must appear in the human report: controls and bidi as visible escapes
    (``\\x1b``, ``\\u202e``: the text policy of ``jacobcli.output.text``), nothing else."""

    def escape(match: re.Match[str]) -> str:
        code = ord(match.group())
        return f"\\x{code:02x}" if code < 0x80 else f"\\u{code:04x}"

    return DANGEROUS.sub(escape, name)


def _strings(value: object) -> Iterator[str]:
    if isinstance(value, str):
        yield value
    elif isinstance(value, dict):
        for key, item in value.items():
            yield key
            yield from _strings(item)
    elif isinstance(value, list):
        for item in value:
            yield from _strings(item)


@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_inspect(case: Case, corpus_runs: dict[str, CaseRuns], sandbox: Sandbox) -> None:
    """``jacob inspect`` (or the case's command): contained, the documented exit code and
    message."""
    runs = corpus_runs[case.name]
    outcome = runs.table
    _assert_contained(outcome, sandbox)
    assert outcome.returncode == case.exit_code, f"{outcome.args}: {outcome.stderr}"
    assert not DANGEROUS.search(outcome.stdout + outcome.stderr), repr(outcome.stdout[-500:])
    if not case.valid:
        line = _error_line(outcome)
        if case.names_file:
            named = runs.entry.parent / case.error_file if case.error_file else runs.entry
            assert str(named) in line, f"error does not name the file: {line}"
        assert case.message.lower().replace("@secret@", str(sandbox.secret_file).lower()) in (
            line.lower()
        ), line
        if case.line_of is not None:
            expected = _expected_line(case, runs.entry)
            assert f"{runs.entry}:{expected}: " in line, f"expected line {expected}: {line}"
        return
    assert case.message in outcome.stderr.lower(), outcome.stderr
    for name in case.names:
        assert _shown(name) in outcome.stdout, f"{name!r} not shown literally"
    assert runs.json is not None
    _assert_contained(runs.json, sandbox)
    assert runs.json.returncode == 0, runs.json.stderr
    assert not DANGEROUS.search(runs.json.stdout), "JSON must escape control characters"
    document = _strict_json(runs.json.stdout)
    strings = set(_strings(document))
    for name in case.names:
        assert name in strings, f"{name!r} does not round-trip through JSON"


def _assert_check(case: Case, outcome: Outcome | None, sandbox: Sandbox) -> None:
    assert outcome is not None
    _assert_contained(outcome, sandbox)
    if case.valid:
        assert outcome.returncode in (0, 1), outcome.stderr
    else:
        assert outcome.returncode == 1, f"{outcome.args}: {outcome.stderr}"
        assert outcome.stdout.strip(), "a finding must be reported on stdout"


SAMPLED = [c for c in CASES if c.name in CHECK_SAMPLE]


@pytest.mark.parametrize("case", SAMPLED, ids=[c.name for c in SAMPLED])
def test_check(case: Case, corpus_runs: dict[str, CaseRuns], sandbox: Sandbox) -> None:
    """``jacob check``: contained, and refused input is a finding (exit 1), not exit 2."""
    _assert_check(case, corpus_runs[case.name].check, sandbox)


CHECK_BIG = ("chain-200-dof", "star-9000-fixed", "chain-1000-fixed")
"""Valid but big robots: ``jacob check`` must end on them within the 10 s a case may take."""


@pytest.mark.slow
def test_check_big_valid_models(sandbox: Sandbox) -> None:
    """``jacob check`` on the big valid robots within the corpus's 10 s per run."""
    cases = [c for c in CASES if c.name in CHECK_BIG]
    runs = _run_all(sandbox, cases, check=True, inspect=False)
    for case in cases:
        _assert_check(case, runs[case.name].check, sandbox)
        assert runs[case.name].check.returncode == 0, runs[case.name].check.stdout


@pytest.mark.parametrize(
    ("name", "frame"), [("chain-1000-fixed", "l1000"), ("chain-200-dof", "l200")]
)
def test_fd_check_cross_parser_on_big_chains(name: str, frame: str, sandbox: Sandbox) -> None:
    """The yourdfpy cross-check composes a 1000-deep chain without recursing, within 10 s."""
    case = next(c for c in CASES if c.name == name)
    entry = write_case(case, sandbox)
    outcome = run_jacob(sandbox, case, ["fd-check", "-f", frame, "--cross-parser"], entry)
    _assert_contained(outcome, sandbox)
    assert outcome.returncode == 0, outcome.stderr
    assert "Result: pass" in outcome.stdout, outcome.stdout[-2000:]


@pytest.mark.slow
def test_check_everything(sandbox: Sandbox) -> None:
    """``jacob check`` on every other checkable case of the corpus."""
    rest = [
        c for c in CASES if c.name not in CHECK_SAMPLE and c.name not in CHECK_BIG and _checkable(c)
    ]
    runs = _run_all(sandbox, rest, check=True, inspect=False)
    failures = []
    for case in rest:
        try:
            _assert_check(case, runs[case.name].check, sandbox)
        except AssertionError as error:
            failures.append(f"{case.name}: {error}")
    assert not failures, "\n".join(failures)


UNTRUSTED_MESHES = "".join(
    f'<link name="m{i}"><visual><geometry><mesh filename="{uri}"/></geometry></visual></link>'
    f'<joint name="f{i}" type="fixed"><parent link="base"/><child link="m{i}"/></joint>'
    for i, uri in enumerate(
        ["@SECRET@", "file://@SECRET@", "@SECRET_REL@", "package://pkg/meshes/a.stl"]
    )
)


@pytest.mark.parametrize("command", ["inspect", "check"])
def test_untrusted_opens_nothing_outside_the_input_tree(command: str, sandbox: Sandbox) -> None:
    """With ``--untrusted`` jacob opens (or lists) only the input's tree and Python's own files."""
    case = Case(
        name=f"untrusted-{command}",
        files={
            "robot.urdf": f'<robot name="u"><link name="base"/>{UNTRUSTED_MESHES}</robot>',
            "pkg/package.xml": "<package><name>pkg</name></package>",
        },
        args=("--untrusted",),
        log_opens=True,
    )
    entry = write_case(case, sandbox)
    outcome = run_jacob(sandbox, case, [command], entry)
    _assert_contained(outcome, sandbox)
    assert outcome.returncode in (0, 1), outcome.stderr
    import jacobcli

    home = sandbox.root / "homes"  # the empty working directory: Python's import system lists it
    package = Path(jacobcli.__file__).parent
    python = [Path(sys.prefix), Path(sys.base_prefix), sandbox.site, Path("/proc"), Path("/dev")]
    allowed = [entry.parent, package, home, *python]
    logs = list(sandbox.audit_log.parent.glob(f"{case.name}-*.opens"))
    assert logs, "the audit hook logged no open at all: the test would be vacuous"
    opened = {Path(line) for log in logs for line in log.read_text().splitlines()}
    outside = sorted(str(p) for p in opened if not any(p.is_relative_to(root) for root in allowed))
    assert not outside, outside
