"""Child process that expands one xacro file: ``python -m jacobcli.loading.xacro_worker``.

Reads one JSON request on stdin (``path``, ``args``, ``resolver``, ``limits``) and writes one
JSON response on stdout: ``{"ok": true, "xml": ...}`` or ``{"ok": false, "error": {...}}`` with
``kind`` one of ``xacro``, ``not_a_robot``, ``package_not_found``, ``refused``, ``limit``,
``input``. The parent (:mod:`jacobcli.loading.xacro_expand`) starts it with a scrubbed
environment and resource limits and turns the response into a :class:`~jacobcli.errors.JacobError`.

Inside the child, :func:`xacro_hooks` patches PyPI xacro 2.1.1 where it touches the outside
world: ``$(find)`` (``substitution_args._eval_find`` and the ``find`` of ``$(eval)``), the
module-level ``open`` used for includes and ``load_yaml``, ``glob`` used for include patterns,
the builtins seen by ``$(eval)``, and ``python.vars`` in ``${}``. :func:`install_audit_hook`
then adds an irremovable audit hook as a second line of defence.
"""

from __future__ import annotations

import builtins
import contextlib
import gc
import json
import os
import re
import sys
import types
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from glob import glob as _glob
from pathlib import Path
from typing import Any

import xacro
from xacro import substitution_args

from jacobcli.errors import InputError, PackageNotFoundError
from jacobcli.loading.packages import PackageResolver
from jacobcli.loading.xacro_failures import causes, error_payload
from jacobcli.loading.xacro_origins import OriginTagger, collect_origins, tagging_parse
from jacobcli.loading.xacro_reads import EnvironmentReads, MissingPackages, environment_hook

_MEMORY_RESPONSE = (
    json.dumps(
        {
            "ok": False,
            "error": {"kind": "limit", "limit": "xacro_memory", "message": "out of memory"},
        }
    ).encode()
    + b"\n"
)

_EVAL_BUILTIN_NAMES = (
    "abs", "all", "any", "bool", "dict", "divmod", "enumerate", "filter", "float", "int", "len",
    "list", "map", "max", "min", "range", "reversed", "round", "set", "sorted", "str", "sum",
    "tuple", "zip",
)  # fmt: skip
EVAL_BUILTINS: dict[str, Any] = {name: getattr(builtins, name) for name in _EVAL_BUILTIN_NAMES}
"""The only builtins ``$(eval ...)`` can reach (no ``open``, ``exec``, ``eval``, ``__import__``)."""

_WRITE_FLAGS = os.O_WRONLY | os.O_RDWR | os.O_CREAT | os.O_APPEND | os.O_TRUNC
_BLOCKED_EVENT_PREFIXES = (
    "os.system", "os.exec", "os.posix_spawn", "os.spawn", "os.fork", "os.forkpty", "os.kill",
    "os.killpg", "os.remove", "os.rename", "os.rmdir", "os.mkdir", "os.chmod", "os.chown",
    "os.chflags", "os.truncate", "os.symlink", "os.link", "os.utime", "os.putenv",
    "os.unsetenv", "os.setxattr", "os.removexattr", "os.startfile", "subprocess.", "pty.",
    "socket.", "ctypes.", "shutil.", "urllib.", "http.", "ftplib.", "smtplib.", "poplib.",
    "imaplib.", "nntplib.", "telnetlib.", "webbrowser.", "code.__new__", "marshal.loads",
    "pickle.", "sqlite3.", "winreg.",
)  # fmt: skip


class WorkerAbort(BaseException):
    """Stops the expansion with a response payload; a BaseException so xacro cannot wrap it."""

    def __init__(self, payload: dict[str, Any]) -> None:
        super().__init__(payload.get("message", payload["kind"]))
        self.payload = payload


def _is_within(path: str, root: str) -> bool:
    return path == root or path.startswith(root.rstrip(os.sep) + os.sep)


class Confinement:
    """The directories xacro may read from, and the guarded ``open``/``glob`` it gets."""

    def __init__(self, roots: list[Path], max_include_depth: int) -> None:
        self.roots = [os.path.realpath(root) for root in roots]
        self.max_include_depth = max_include_depth

    def allow(self, directory: Path) -> None:
        """Add a directory (e.g. a package found by ``$(find)``) to the allowed roots."""
        real = os.path.realpath(directory)
        if real not in self.roots:
            self.roots.append(real)

    def allows(self, path: str) -> bool:
        """Whether ``path`` (symlinks resolved) lies inside an allowed root."""
        real = os.path.realpath(path)
        return any(_is_within(real, root) for root in self.roots)

    def checked(self, path: str, action: str = "read") -> str:
        """Return the resolved ``path`` or abort with a ``refused`` payload."""
        real = os.path.realpath(path)
        if not any(_is_within(real, root) for root in self.roots):
            shown = os.path.normpath(path)
            if real != shown:
                shown += f" (-> {real})"
            raise WorkerAbort(
                {
                    "kind": "refused",
                    "message": f"xacro may not {action} {shown}: outside the input file's"
                    " directory and the declared package directories",
                    "file": _current_file(skip=path),
                }
            )
        return real

    def open(self, file: Any, mode: str = "r", *args: Any, **kwargs: Any) -> Any:
        """``open`` for xacro's includes and ``load_yaml``: read-only, confined, depth-capped."""
        path = os.fspath(file)
        if any(flag in mode for flag in "wax+"):
            raise WorkerAbort({"kind": "refused", "message": f"xacro may not write {path}"})
        depth = len(xacro.filestack or []) - 1
        if depth > self.max_include_depth:
            raise WorkerAbort(
                {
                    "kind": "limit",
                    "limit": "xacro_include_depth",
                    "message": f"includes nested deeper than {self.max_include_depth}",
                    "file": _current_file(skip=path),
                }
            )
        return builtins.open(self.checked(path), mode, *args, **kwargs)

    def glob(self, pattern: str, *args: Any, **kwargs: Any) -> list[str]:
        """``glob.glob`` for include patterns: the pattern and every match must be allowed."""
        literal = os.path.dirname(re.split(r"[*?[]", pattern, maxsplit=1)[0]) or "."
        if not self.allows(literal):
            self.checked(pattern, "glob")
        matches = _glob(pattern, *args, **kwargs)
        for match in matches:
            self.checked(match)
        return matches


def _current_file(skip: str | None = None) -> str | None:
    stack = [entry for entry in (xacro.filestack or []) if entry]
    if skip is not None and stack and stack[-1] == skip and len(stack) > 1:
        stack.pop()
    return stack[-1] if stack else None


def _restricted_eval(source: Any, _globals: Any = None, local_vars: Any = None) -> Any:
    return builtins.eval(source, {"__builtins__": EVAL_BUILTINS}, local_vars)


@contextmanager
def find_hook(find: Callable[[str], str]) -> Iterator[None]:
    """Make xacro's ``$(find pkg)`` (and ``find()`` in ``$(eval)``) call ``find``; restore after.

    PyPI xacro resolves ``$(find)`` through ``substitution_args._eval_find``, which imports
    ``ament_index_python``; ``_eval_dict['find']`` holds a second reference for ``$(eval)``.
    """
    saved_function = substitution_args._eval_find
    saved_entry = substitution_args._eval_dict["find"]
    substitution_args._eval_find = find
    substitution_args._eval_dict["find"] = find
    try:
        yield
    finally:
        substitution_args._eval_find = saved_function
        substitution_args._eval_dict["find"] = saved_entry


@contextmanager
def xacro_hooks(
    resolver: PackageResolver, confinement: Confinement, missing: MissingPackages | None = None
) -> Iterator[None]:
    """Install every xacro patch (find, open, glob, eval builtins, no ``python.vars``); restore.

    An unresolved ``$(find)`` is recorded in ``missing`` and expands to a directory holding
    nothing, so the expansion goes on and every missing package can be named; without
    ``missing`` it stops the expansion.
    """
    python_namespace = xacro._global_symbols["python"]
    saved_vars = python_namespace.pop("vars", None)

    def find(package: str) -> str:
        try:
            directory = resolver.find(package)
        except PackageNotFoundError as error:
            if missing is not None:
                return missing.add(package, error.searched, _current_file())
            raise WorkerAbort(
                {
                    "kind": "package_not_found",
                    "package": error.package,
                    "searched": error.searched,
                    "file": _current_file(),
                }
            ) from None
        except InputError as error:
            raise WorkerAbort({"kind": "input", "message": error.message}) from None
        confinement.allow(directory)
        return str(directory)

    saved_glob = xacro.glob
    xacro.open = confinement.open  # type: ignore[attr-defined]
    xacro.glob = types.SimpleNamespace(glob=confinement.glob)  # type: ignore[assignment]
    substitution_args.eval = _restricted_eval  # type: ignore[attr-defined]
    try:
        with find_hook(find):
            yield
    finally:
        del xacro.open  # type: ignore[attr-defined]
        del substitution_args.eval  # type: ignore[attr-defined]
        xacro.glob = saved_glob
        if saved_vars is not None:
            python_namespace["vars"] = saved_vars


def install_audit_hook(confinement: Confinement) -> None:
    """Refuse, for the rest of this process, file writes, reads and listings outside the allowed
    roots and Python's own directories (prefixes and the jacobcli package), process creation,
    signals, networking, ctypes and file-system changes."""
    sys.dont_write_bytecode = True
    jacob_package = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    python_roots = [
        os.path.realpath(p) for p in (sys.prefix, sys.base_prefix, sys.exec_prefix, jacob_package)
    ]

    def readable(path: Any) -> bool:
        if isinstance(path, int):
            return True
        text = os.fsdecode(path)
        real = os.path.realpath(text)
        return confinement.allows(text) or any(_is_within(real, r) for r in python_roots)

    def hook(event: str, args: tuple[Any, ...]) -> None:
        if event == "open":
            path, _mode, flags = args
            if (flags or 0) & _WRITE_FLAGS or not readable(path):
                raise PermissionError(f"jacob xacro sandbox: open of {path!r} refused")
        elif event in ("os.listdir", "os.scandir") and args and args[0] is not None:
            if not readable(args[0]):
                raise PermissionError(f"jacob xacro sandbox: listing {args[0]!r} refused")
        elif event.startswith(_BLOCKED_EVENT_PREFIXES):
            raise PermissionError(f"jacob xacro sandbox: {event} refused")

    sys.addaudithook(hook)


def _has_links(document: Any) -> bool:
    root = document.documentElement
    return any(
        node.nodeType == node.ELEMENT_NODE and node.tagName == "link" for node in root.childNodes
    )


def expand(request: dict[str, Any]) -> dict[str, Any]:
    """Expand the file named in ``request`` and return the response payload."""
    path = request["path"]
    resolver = PackageResolver.from_dict(request["resolver"])
    limits = request["limits"]
    confinement = Confinement(resolver.allowed_roots(), limits["max_include_depth"])
    install_audit_hook(confinement)
    tagger, reads, missing = OriginTagger(), EnvironmentReads(), MissingPackages()
    with (
        xacro_hooks(resolver, confinement, missing),
        tagging_parse(tagger),
        environment_hook(reads),
    ):
        try:
            document = xacro.process_file(path, mappings=dict(request["args"]))
            failure = None
        except WorkerAbort as abort:
            payload = {key: value for key, value in abort.payload.items() if value is not None}
            failure = {"file": path, **payload}
        except MemoryError:
            raise
        except Exception as error:  # xacro raises plain Exceptions of many kinds
            if any(isinstance(cause, MemoryError) for cause in causes(error)):
                raise MemoryError from None
            failure = error_payload(error, _current_file() or path, reads)
    if missing.names:
        missing.add_referenced(_texts(tagger.files, confinement), resolver.find)
        failure = {"file": path, **{k: v for k, v in missing.payload().items() if v is not None}}
    if failure is not None:
        return {"ok": False, "error": failure, "environment": reads.as_list()}
    if not _has_links(document):
        message = "expands to no <link>: a macro-only xacro file, not a robot"
        return {"ok": False, "error": {"kind": "not_a_robot", "message": message, "file": path}}
    origins = collect_origins(document, tagger.attribute)
    text = document.toprettyxml(indent="  ")  # as the xacro command writes it: one element a line
    size = len(text.encode("utf-8"))
    if size > limits["max_output_bytes"]:
        message = f"expanded URDF is {size} bytes, more than {limits['max_output_bytes']}"
        return {
            "ok": False,
            "error": {"kind": "limit", "limit": "xacro_output_bytes", "message": message},
        }
    return {
        "ok": True,
        "xml": text,
        "files": tagger.files,
        "origins": origins,
        "environment": reads.as_list(),
        "shadowed": [list(shadow) for shadow in resolver.shadowed()],
    }


def _texts(files: list[str], confinement: Confinement) -> Iterator[str]:
    """The text of each file xacro parsed (they were all allowed reads)."""
    for file in files:
        if confinement.allows(file):
            with (
                contextlib.suppress(OSError, UnicodeDecodeError),
                builtins.open(file, encoding="utf-8") as handle,
            ):
                yield handle.read()


def main() -> int:
    """Run one request from stdin; the response goes to stdout."""
    request = json.loads(sys.stdin.read())
    try:
        output = json.dumps(expand(request), ensure_ascii=False)
    except MemoryError:
        output = None
    if output is None:
        gc.collect()
        os.write(sys.stdout.fileno(), _MEMORY_RESPONSE)
        return 0
    sys.stdout.write(output)
    sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
