"""Expanding xacro to URDF in a sandboxed child process. xacro files are code.

A xacro file can evaluate Python expressions (``${...}``, ``$(eval ...)``), read environment
variables (``$(env)``, ``$(optenv)``), include other files (also by glob) and load YAML. jacob
therefore never expands xacro in its own process: :func:`expand_xacro` runs PyPI xacro in a
child (``python -m jacobcli.loading.xacro_worker``) and only the expanded XML text comes back.
In ``--untrusted`` mode xacro is refused outright (:func:`refuse_untrusted_xacro`).

What is protected:

- Secrets in the environment: the child gets a scrubbed environment (only ``PATH``, ``LANG``,
  ``LC_ALL``, ``LC_CTYPE``, plus the ``PYTHONPATH`` it needs to import jacob and
  ``PYTHONNOUSERSITE``, and the variables the user named with ``--xacro-env NAME``), so
  ``$(env VAR)`` and ``$(optenv VAR)`` see none of the parent's other variables. The
  expansion reports which variables the file read (:attr:`XacroExpansion.environment`).
  stdin is a pipe carrying only the request; the working directory is ``/`` and is kept off
  ``sys.path``.
- File reads by xacro: includes (also globbed and ``$(find)``-based) and ``load_yaml`` may only
  read files inside the input file's directory tree, its nearest enclosing package, the
  ``--package`` directories, the ``--package-path`` roots, the ``ROS_PACKAGE_PATH`` and
  ``<AMENT_PREFIX_PATH>/share`` roots, and packages that ``$(find)`` resolved
  (:meth:`PackageResolver.allowed_roots`). Symlinks are resolved before checking; anything
  else raises :class:`~jacobcli.errors.RefusedInputError` naming the path.
- Resources: CPU time (``RLIMIT_CPU``), address space (``RLIMIT_AS``), wall-clock time (the
  child's process group is killed), output size, include nesting depth and Python's
  recursion limit, each reported as :class:`~jacobcli.errors.ResourceLimitError` with its
  ``limit`` name (``xacro_cpu_seconds``, ``xacro_memory``, ``xacro_wall_seconds``,
  ``xacro_output_bytes``, ``xacro_include_depth``, ``xacro_recursion_depth``).
  ``RLIMIT_FSIZE`` is 0 (the child cannot write a non-empty file) and core dumps are off.
- Expressions: ``${...}`` runs with xacro's restricted globals (no builtins; names starting
  with ``__`` rejected) and without ``python.vars``; ``$(eval ...)`` sees only pure builtins
  (``abs``, ``len``, ``str``, ``int``, ``float``, ``min``, ``max``, ``round``, ``sorted``,
  ...), not ``open``, ``exec``, ``eval``, ``compile``, ``__import__`` or ``getattr``.
- A Python audit hook in the child refuses opening files for writing, reading or listing
  outside the allowed roots and Python's own prefixes (``sys.prefix``, ``sys.base_prefix``,
  e.g. all of ``/usr``), starting processes, signals, sockets, ``ctypes``, and creating,
  renaming, removing or chmod-ing files.

What is not protected:

- xacro's expression evaluation is Python ``eval`` with restricted globals, which is not a
  security boundary. Code that escapes it runs as the user inside the child, still under the
  audit hook, the resource limits and the scrubbed environment; audit hooks can be bypassed
  by native code, and there is no seccomp filter, namespace or chroot.
- Anything inside the allowed roots (and, after an escape, Python's prefixes) can be read and
  copied into the expanded URDF; format-string tricks in ``${}`` can reveal reprs of objects
  in the child.
- The expanded URDF itself is untrusted input for the rest of jacob and goes through the same
  validation as any URDF.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import re
import resource
import selectors
import signal
import subprocess
import sys
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NamedTuple, NoReturn

import jacobcli
from jacobcli import bounds
from jacobcli.errors import (
    InputError,
    InternalError,
    JacobError,
    NotARobotError,
    PackageNotFoundError,
    RefusedInputError,
    ResourceLimitError,
    XacroError,
)
from jacobcli.loading.packages import PackageResolver, PackageShadow, display_path

MIB = 1024 * 1024
_PASSED_ENVIRONMENT = ("PATH", "LANG", "LC_ALL", "LC_CTYPE")
_STDERR_TAIL_BYTES = 64 * 1024
_CHUNK = 64 * 1024


class XacroLimits(NamedTuple):
    """Resource caps for one xacro expansion.

    Attributes:
        cpu_seconds: CPU time of the child (``RLIMIT_CPU``).
        memory_bytes: Address space of the child (``RLIMIT_AS``).
        wall_seconds: Wall-clock time before the child's process group is killed.
        output_bytes: Size of the expanded URDF (UTF-8 bytes).
        max_include_depth: Nesting depth of ``xacro:include``.
    """

    cpu_seconds: int = 3
    memory_bytes: int = 1024 * MIB
    wall_seconds: float = 5.0
    output_bytes: int = 32 * MIB
    max_include_depth: int = 32


DEFAULT_XACRO_LIMITS = XacroLimits()
"""Real robots expand in about a second; a hostile file is stopped within 10 s by default."""
XACRO_TIMEOUT_ENV = "JACOB_XACRO_TIMEOUT"


def xacro_limits_from_environment(environ: Mapping[str, str] | None = None) -> XacroLimits:
    """The default limits, with ``JACOB_XACRO_TIMEOUT=SECONDS`` setting the child's time.

    The value becomes both the wall-clock and the CPU limit of the child (so a slow but
    legitimate expansion can be given more time); unset or empty keeps the defaults.

    Raises:
        UsageError: The value is not a positive finite number.
    """
    text = (os.environ if environ is None else environ).get(XACRO_TIMEOUT_ENV, "").strip()
    if not text:
        return DEFAULT_XACRO_LIMITS
    seconds = float(bounds.SECONDS.check(text, XACRO_TIMEOUT_ENV))
    return DEFAULT_XACRO_LIMITS._replace(
        cpu_seconds=max(1, math.ceil(seconds)), wall_seconds=seconds
    )


def is_xacro_path(path: Path) -> bool:
    """Whether ``path`` names a xacro file (``.xacro``, including ``.urdf.xacro``)."""
    return path.name.lower().endswith(".xacro")


_COMMENT = re.compile(rb"<!--.*?-->", re.DOTALL)
_XACRO_MARKERS = (
    (re.compile(rb"<\s*xacro:"), "has <xacro:...> elements"),
    (re.compile(rb"\$\{"), "has ${...} expressions"),
    (re.compile(rb"\$\((?:arg|find|env|optenv|eval|dirname)\s"), "has $(...) substitutions"),
)


def xacro_marker(data: bytes) -> str | None:
    """Why ``data`` (a file not named ``.xacro``) is xacro, or None if it holds no xacro.

    xacro constructs count (``<xacro:...>`` elements, ``${...}``, ``$(arg ...)`` and the other
    substitutions); a bare ``xmlns:xacro`` declaration does not (xacro's own output keeps it).
    Comments are ignored: xacro leaves them alone, and URDFs often quote xacro in them.
    """
    text = _COMMENT.sub(b"", data)
    return next((why for pattern, why in _XACRO_MARKERS if pattern.search(text)), None)


def refuse_untrusted_xacro(path: Path, why: str | None = None) -> NoReturn:
    """Raise the ``--untrusted`` refusal for a xacro input (``why``: a ``.urdf`` holding xacro)."""
    what = "is xacro" if why is None else f"holds xacro (it {why})"
    raise RefusedInputError(
        f"{path.name} {what}, which is code; --untrusted refuses it; "
        "expand it yourself with xacro and pass the URDF",
        file=str(path),
    )


class EnvironmentRead(NamedTuple):
    """One variable the file read with ``$(env NAME)`` or ``$(optenv NAME default)``.

    ``passed`` says whether the user passed it through (``--xacro-env``); ``set`` whether the
    child saw a value; ``default`` is the optenv default used when it did not.
    """

    name: str
    how: str
    set: bool
    passed: bool
    default: str | None = None


class XacroExpansion(NamedTuple):
    """The expanded URDF text and what is known about where it came from.

    ``origins`` holds, per element of ``xml`` in document order, ``(index into files, line)``
    of the source element, or None. ``files`` are absolute paths (symlinks resolved).
    ``shadowed`` lists packages ``$(find)`` found in more than one place.
    """

    xml: str
    files: tuple[str, ...] = ()
    origins: tuple[tuple[int, int] | None, ...] = ()
    environment: tuple[EnvironmentRead, ...] = ()
    shadowed: tuple[PackageShadow, ...] = ()


def expand_xacro(
    path: Path,
    args: Mapping[str, str],
    resolver: PackageResolver,
    limits: XacroLimits = DEFAULT_XACRO_LIMITS,
    environment: Sequence[str] = (),
) -> XacroExpansion:
    """Expand ``path`` with xacro ``args`` in a sandboxed child (see the module docstring).

    ``environment`` names the variables of jacob's environment passed through to the child.

    Raises:
        XacroError: xacro failed (one line: file, xacro's message, line if xacro gives one).
        NotARobotError: The file expands to no ``<link>`` (a macro-only file).
        PackageNotFoundError: ``$(find pkg)`` could not be resolved (every such package named).
        RefusedInputError: An include or ``load_yaml`` left the allowed directories.
        ResourceLimitError: A limit was hit; ``limit`` names it.
        InternalError: The child died in an unexpected way.
    """
    shown = str(path)
    request = {
        "path": str(path.absolute()),
        "args": {str(key): str(value) for key, value in args.items()},
        "resolver": resolver.to_dict(),
        "limits": {
            "max_output_bytes": limits.output_bytes,
            "max_include_depth": limits.max_include_depth,
        },
    }
    passed = {name: os.environ[name] for name in environment if name in os.environ}
    outcome = _run_worker(json.dumps(request).encode(), limits, passed)
    if outcome.limit is not None:
        raise ResourceLimitError(outcome.limit, _LIMIT_MESSAGES[outcome.limit](limits), file=shown)
    try:
        response = json.loads(outcome.stdout)
    except ValueError:
        response = None
    if outcome.returncode != 0 or not isinstance(response, dict):
        raise _crash_error(outcome, limits, shown)
    reads = tuple(
        EnvironmentRead(
            name=str(read["name"]),
            how=str(read["how"]),
            set=bool(read["set"]),
            passed=str(read["name"]) in environment,
            default=read.get("default"),
        )
        for read in response.get("environment", ())
    )
    if response.get("ok"):
        return XacroExpansion(
            xml=str(response["xml"]),
            files=tuple(str(file) for file in response["files"]),
            origins=tuple(
                None if origin is None else (int(origin[0]), int(origin[1]))
                for origin in response["origins"]
            ),
            environment=reads,
            shadowed=tuple(
                PackageShadow(name, (used[0], used[1]), tuple((p, w) for p, w in others))
                for name, used, others in response["shadowed"]
            ),
        )
    raise _error_from_payload(response["error"], limits, shown, str(path.absolute()))


_LIMIT_MESSAGES = {
    "xacro_cpu_seconds": lambda lim: (
        f"xacro expansion used more than {lim.cpu_seconds} s of CPU; "
        f"raise it with {XACRO_TIMEOUT_ENV}=SECONDS"
    ),
    "xacro_wall_seconds": lambda lim: (
        f"xacro expansion took longer than {lim.wall_seconds:g} s; "
        f"raise it with {XACRO_TIMEOUT_ENV}=SECONDS"
    ),
    "xacro_output_bytes": lambda lim: f"xacro output is larger than {lim.output_bytes} bytes",
    "xacro_memory": lambda lim: f"xacro expansion needed more than {lim.memory_bytes} bytes",
}


def _error_from_payload(
    error: Mapping[str, Any], limits: XacroLimits, shown: str, absolute: str
) -> JacobError:
    file = error.get("file") or shown
    file = shown if file == absolute else display_path(file)  # included files: cwd-relative
    kind = error["kind"]
    message = str(error.get("message", ""))
    if kind == "package_not_found":
        return PackageNotFoundError(
            error["package"], error["searched"], file=file, also=error.get("also", ())
        )
    if kind == "refused":
        return RefusedInputError(message, file=file)
    if kind == "limit":
        limit = error["limit"]
        if limit in _LIMIT_MESSAGES:
            message = _LIMIT_MESSAGES[limit](limits)
        return ResourceLimitError(limit, message, file=file)
    if kind == "not_a_robot":
        return NotARobotError(message, file=file)
    if kind == "input":
        return InputError(message, file=file)
    return XacroError(f"xacro: {message}", file=file, line=error.get("line"))


@dataclass
class _Outcome:
    returncode: int
    stdout: bytes
    stderr_tail: bytes
    limit: str | None = None


def _crash_error(outcome: _Outcome, limits: XacroLimits, shown: str) -> JacobError:
    code = outcome.returncode
    if code in (-signal.SIGXCPU, -signal.SIGKILL):
        limit = "xacro_cpu_seconds"
        return ResourceLimitError(limit, _LIMIT_MESSAGES[limit](limits), file=shown)
    tail = outcome.stderr_tail.decode("utf-8", "replace").strip().splitlines()
    if any("MemoryError" in line for line in tail):
        limit = "xacro_memory"
        return ResourceLimitError(limit, _LIMIT_MESSAGES[limit](limits), file=shown)
    how = f"signal {_signal_name(-code)}" if code < 0 else f"exit status {code}"
    last = tail[-1] if tail else "no output"
    return InternalError(f"xacro worker failed ({how}): {last}", file=shown)


def _signal_name(number: int) -> str:
    try:
        return signal.Signals(number).name
    except ValueError:
        return str(number)


def _child_environment(passed: Mapping[str, str]) -> dict[str, str]:
    environment = {key: os.environ[key] for key in _PASSED_ENVIRONMENT if key in os.environ}
    environment.update(passed)
    environment["PYTHONPATH"] = str(Path(jacobcli.__file__).resolve().parent.parent)
    environment["PYTHONNOUSERSITE"] = "1"
    return environment


def _limit_child(limits: XacroLimits) -> None:
    cpu = max(1, int(limits.cpu_seconds))
    resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 1))
    resource.setrlimit(resource.RLIMIT_AS, (limits.memory_bytes, limits.memory_bytes))
    resource.setrlimit(resource.RLIMIT_FSIZE, (0, 0))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def _kill_group(process: subprocess.Popen[bytes]) -> None:
    with contextlib.suppress(ProcessLookupError):
        os.killpg(process.pid, signal.SIGKILL)
    process.wait()


def _run_worker(request: bytes, limits: XacroLimits, passed: Mapping[str, str]) -> _Outcome:
    command = [sys.executable, "-s"]
    if sys.version_info >= (3, 11):
        command.append("-P")  # keep the working directory off sys.path
    command += ["-m", "jacobcli.loading.xacro_worker"]
    from jacobcli.children import HELD_SIGNALS, parent_death_hook, signals_held

    die_with_parent = parent_death_hook()

    def prepare_child() -> None:  # the CLI is single-threaded
        die_with_parent()
        _limit_child(limits)
        signal.pthread_sigmask(signal.SIG_UNBLOCK, HELD_SIGNALS)  # held over the fork

    process = None
    try:
        with signals_held():  # a SIGTERM during the fork is raised here, not swallowed
            process = subprocess.Popen(
                command,
                stdin=subprocess.PIPE,
                stdout=subprocess.PIPE,
                stderr=subprocess.PIPE,
                env=_child_environment(passed),
                cwd="/",
                start_new_session=True,
                preexec_fn=prepare_child,
            )
        return _communicate(process, request, limits)
    finally:
        if process is not None:
            _end(process)


def _end(process: subprocess.Popen[bytes]) -> None:
    """Kill the worker's group if it still runs; close its pipes."""
    if process.poll() is None:
        _kill_group(process)
    for stream in (process.stdin, process.stdout, process.stderr):
        if stream is not None and not stream.closed:
            stream.close()


def _communicate(process: subprocess.Popen[bytes], request: bytes, limits: XacroLimits) -> _Outcome:
    assert process.stdin and process.stdout and process.stderr
    deadline = time.monotonic() + limits.wall_seconds
    max_stdout = 6 * limits.output_bytes + MIB  # JSON escaping can grow the text
    stdout, stderr = bytearray(), bytearray()
    pending = memoryview(request)
    selector = selectors.DefaultSelector()
    os.set_blocking(process.stdin.fileno(), False)
    selector.register(process.stdin, selectors.EVENT_WRITE)
    selector.register(process.stdout, selectors.EVENT_READ)
    selector.register(process.stderr, selectors.EVENT_READ)
    with selector:
        while selector.get_map():
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                _kill_group(process)
                return _Outcome(process.returncode, b"", bytes(stderr), "xacro_wall_seconds")
            for key, _events in selector.select(remaining):
                stream = key.fileobj
                if stream is process.stdin:
                    try:
                        pending = pending[os.write(process.stdin.fileno(), pending[:_CHUNK]) :]
                    except BrokenPipeError:
                        pending = pending[:0]
                    if not pending:
                        selector.unregister(stream)
                        process.stdin.close()
                    continue
                chunk = os.read(key.fd, _CHUNK)
                if not chunk:
                    selector.unregister(stream)
                elif stream is process.stdout:
                    stdout += chunk
                    if len(stdout) > max_stdout:
                        _kill_group(process)
                        return _Outcome(process.returncode, b"", b"", "xacro_output_bytes")
                else:
                    stderr += chunk
                    del stderr[:-_STDERR_TAIL_BYTES]
    try:
        process.wait(max(0.0, deadline - time.monotonic()))
    except subprocess.TimeoutExpired:
        _kill_group(process)
        return _Outcome(process.returncode, b"", bytes(stderr), "xacro_wall_seconds")
    return _Outcome(process.returncode, bytes(stdout), bytes(stderr))
