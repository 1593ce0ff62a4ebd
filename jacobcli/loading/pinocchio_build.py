"""Building the Pinocchio model from validated URDF text.

Pinocchio's URDF parser writes its diagnostics straight to file descriptor 2 (with C++ source
lines) and raises only "does not contain a valid URDF model"; we capture descriptor 2 while it
runs and fold the first meaningful line into jacob's own message.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator, Sequence
from typing import IO, Any, NamedTuple

from jacobcli.errors import ModelBuildError
from jacobcli.loading.description import UrdfJoint
from jacobcli.loading.mimic_plan import MimicDecision, plan_mimics

ROOT_JOINTS = ("fixed", "free-flyer", "planar")


class BuiltModel(NamedTuple):
    """A Pinocchio model, how each mimic joint was treated and what the parser said.

    ``full_model`` is the same robot with every joint independent, kept when some mimic is
    honoured (quantities Pinocchio gets wrong on mimic models are computed on it and folded
    back, :mod:`jacobcli.kinematics.mimic_fold`); ``mimics`` has one decision per moving
    ``<mimic>`` joint (with ``mimic`` False, none is honoured and the reason says so).
    """

    model: Any
    mimics: tuple[MimicDecision, ...] = ()
    warnings: tuple[str, ...] = ()
    full_model: Any = None

    @property
    def mimic_applied(self) -> bool:
        """True when at least one mimic joint follows its target in ``model``."""
        return any(decision.honoured for decision in self.mimics)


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
    joints: Sequence[UrdfJoint] = (),
) -> BuiltModel:
    """Build a Pinocchio model from URDF text (``joints``: the same file's joint records).

    With ``mimic`` True, every mimic joint jacob can honour follows the independent joint at
    the end of its chain (nv counts independent joints only; see
    :mod:`jacobcli.loading.mimic_model`); each one it cannot honour stays independent and one
    warning names them. A free-flyer or planar root joint is named by :func:`root_joint_name`
    so that it never shares a name in ``taken_names`` (the URDF's joints and links).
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
    if any(j.mimic is not None and not j.mimic.joint for j in joints):
        urdf_text = _without_targetless_mimics(urdf_text)
    full = _build(urdf_text, root_joint, name, file)
    if not any(j.mimic is not None for j in joints):
        return BuiltModel(full, (), tuple(warnings))
    if not mimic:
        asked = {j.name: NO_MIMIC_REASON for j in joints if j.mimic is not None}
        decisions = plan_mimics(joints, asked)
        return BuiltModel(full, decisions, tuple(warnings))
    from jacobcli.loading.mimic_model import MimicModel, build_mimic_model

    try:
        built = build_mimic_model(full, joints)
    except (ValueError, RuntimeError, IndexError, KeyError) as error:  # never expected
        refused = f"Pinocchio refused the model with mimic joints: {_exception_summary(error)}"
        decisions = plan_mimics(joints, {j.name: refused for j in joints if j.mimic is not None})
        built = MimicModel(full, decisions)
    independent = [d for d in built.decisions if not d.honoured]
    if independent:
        warnings.append(_independent_warning(independent))
    if not any(d.honoured for d in built.decisions):
        return BuiltModel(full, built.decisions, tuple(warnings))
    return BuiltModel(built.model, built.decisions, tuple(warnings), full)


NO_MIMIC_REASON = "--no-mimic was given"


def _without_targetless_mimics(urdf_text: str) -> str:
    """The text without ``<mimic>`` elements that name no joint.

    urdfdom refuses ``<mimic/>`` ("no mimic joint specified") but reads ``<mimic joint=""/>``;
    jacob builds mimics itself (and keeps such a joint independent, J116), so Pinocchio gets
    neither and the two spellings of one defect behave alike.
    """
    from lxml import etree

    parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False)
    root = etree.fromstring(urdf_text.encode("utf-8"), parser)
    for mimic in root.iterfind("joint/mimic"):
        if not mimic.get("joint"):
            parent = mimic.getparent()
            assert parent is not None
            parent.remove(mimic)
    return etree.tostring(root, encoding="unicode")


def _independent_warning(independent: Sequence[MimicDecision]) -> str:
    first = independent[0]
    more = f" (and {len(independent) - 1} more; J132 names each)" if len(independent) > 1 else ""
    what = "it is an independent joint" if len(independent) == 1 else "they are independent joints"
    return f"mimic joint '{first.joint}' cannot be honoured ({first.reason}){more}: {what}"


def _build(urdf_text: str, root_joint: str, root_name: str, file: str) -> Any:
    """Pinocchio's parse of the text with every joint independent."""
    import pinocchio as pin

    root = _root_joint_model(root_joint)
    with captured_stderr_fd() as lines:
        try:
            if root is None:
                model = pin.buildModelFromXML(urdf_text)
            else:
                model = pin.buildModelFromXML(urdf_text, root, root_name)
        except (ValueError, RuntimeError, IndexError, KeyError) as error:
            failure: Exception | None = error
        else:
            failure = None
    if failure is not None:
        detail = _first_parser_error(lines) or _exception_summary(failure)
        raise ModelBuildError(f"Pinocchio could not build the model: {detail}", file=file)
    return model
