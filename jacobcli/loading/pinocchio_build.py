"""Building the Pinocchio model from validated URDF text.

Pinocchio's URDF parser writes its diagnostics straight to file descriptor 2 (with C++ source
lines) and raises only "does not contain a valid URDF model"; we capture descriptor 2 while it
runs and fold the first meaningful line into jacob's own message.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from typing import IO, Any, NamedTuple

from jacobcli.errors import ModelBuildError

ROOT_JOINTS = ("fixed", "free-flyer", "planar")


class BuiltModel(NamedTuple):
    """A Pinocchio model plus how mimic joints were treated and what the parser said."""

    model: Any
    mimic_applied: bool
    warnings: tuple[str, ...]


def _scratch_file() -> IO[bytes]:
    """An anonymous read-write file: in memory where Linux offers it, else a temporary file."""
    if hasattr(os, "memfd_create"):
        return open(os.memfd_create("jacob-stderr"), "w+b")
    import tempfile  # imports random: only where memfd is missing

    return tempfile.TemporaryFile(mode="w+b")


@contextlib.contextmanager
def captured_stderr_fd() -> Iterator[list[str]]:
    """Redirect file descriptor 2 to a scratch file; yield a list filled with its lines."""
    lines: list[str] = []
    with _scratch_file() as sink:
        saved = os.dup(2)
        try:
            os.dup2(sink.fileno(), 2)
            yield lines
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            sink.seek(0)
            text = sink.read(65536).decode("utf-8", errors="replace")
            lines.extend(line.strip() for line in text.splitlines() if line.strip())


def _first_parser_error(lines: list[str]) -> str | None:
    for line in lines:
        lowered = line.lower()
        if "error" in lowered or "failed" in lowered or "invalid" in lowered:
            # Drop "at line N in /path/to/file.cpp" tails from the C++ parser.
            return line.split(" at line ")[0].removeprefix("Error:").strip()
    return lines[0] if lines else None


def _exception_summary(error: Exception) -> str:
    """One line from a Pinocchio exception without its C++ file and function signature.

    Pinocchio's own checks raise ``From file: ...hxx / in function: ... / at line: N /
    message: ... / hint: ...``; only the message and the hint are for the user.
    """
    text = str(error)
    if "\nmessage:" not in text:
        return text.splitlines()[0] if text.strip() else type(error).__name__
    tail = text.split("\nmessage:", 1)[1]
    message, _, hint = tail.partition("\nhint:")
    summary = " ".join(message.split())
    return f"{summary} ({' '.join(hint.split())})" if hint.strip() else summary


def _root_joint_model(kind: str) -> Any:
    import pinocchio as pin

    if kind == "free-flyer":
        return pin.JointModelFreeFlyer()
    if kind == "planar":
        return pin.JointModelPlanar()
    return None


def root_joint_name(taken: frozenset[str]) -> str:
    """``root_joint`` (Pinocchio's usual name), or the first ``jacob_root_joint[_N]`` free
    when the URDF already names a joint or link so (the two would be indistinguishable)."""
    for name in (
        "root_joint",
        "jacob_root_joint",
        *(f"jacob_root_joint_{i}" for i in range(1, 99)),
    ):
        if name not in taken:
            return name
    raise ModelBuildError("no free name for the root joint")


def build_model(
    urdf_text: str,
    *,
    root_joint: str,
    mimic: bool,
    file: str,
    taken_names: frozenset[str] = frozenset(),
) -> BuiltModel:
    """Build a Pinocchio model from URDF text.

    With ``mimic`` True, mimic joints follow their targets (nv counts independent joints only).
    When Pinocchio cannot honour a mimic, the model is rebuilt with independent joints and a
    warning says so; it never falls back silently. A free-flyer or planar root joint is named
    by :func:`root_joint_name` so that it never shares a name in ``taken_names`` (the URDF's
    joints and links).
    """
    if root_joint not in ROOT_JOINTS:
        raise ModelBuildError(f"unknown root joint '{root_joint}'", file=file)
    warnings: list[str] = []
    name = root_joint_name(taken_names)
    if root_joint != "fixed" and name != "root_joint":
        warnings.append(
            f"the URDF already has a joint or link named 'root_joint': the {root_joint} root "
            f"joint jacob adds is named '{name}'"
        )
    if mimic:
        try:
            model = _build(urdf_text, root_joint, name, True, file)
            return BuiltModel(model, True, tuple(warnings))
        except ModelBuildError as error:
            warnings.append(
                f"Pinocchio cannot honour the mimic joints ({error.message}); "
                "treating them as independent joints"
            )
    model = _build(urdf_text, root_joint, name, False, file)
    return BuiltModel(model, False, tuple(warnings))


def _build(urdf_text: str, root_joint: str, root_name: str, mimic: bool, file: str) -> Any:
    import pinocchio as pin

    root = _root_joint_model(root_joint)
    with captured_stderr_fd() as lines:
        try:
            if root is None:
                model = pin.buildModelFromXML(urdf_text, mimic=mimic)
            else:
                model = pin.buildModelFromXML(urdf_text, root, root_name, mimic=mimic)
        except (ValueError, RuntimeError, IndexError, KeyError) as error:
            failure: Exception | None = error
        else:
            failure = None
    if failure is not None:
        detail = _first_parser_error(lines) or _exception_summary(failure)
        raise ModelBuildError(f"Pinocchio could not build the model: {detail}", file=file)
    return model
