"""The versioned JSON envelope every command writes (``schema_version`` 1).

Keys: ``schema_version``, ``tool``, ``command``, ``input``, ``model``, ``frame``, ``reference``,
``row_order``, ``q`` (the first configuration), ``warnings``, ``settings`` and ``result``.
The schema is ``jacobcli/schema/jacob-output.schema.json``; new keys may be added within a
version, existing keys never change meaning.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

from jacobcli import __version__
from jacobcli.kinematics.reference import ROW_LABELS
from jacobcli.output.jsonable import to_jsonable

if TYPE_CHECKING:
    from jacobcli.kinematics.configuration import Configuration
    from jacobcli.kinematics.reference import Reference
    from jacobcli.kinematics.robot import FrameRef, Robot
    from jacobcli.loading.description import Description

SCHEMA_VERSION = 1


def input_block(description: Description) -> dict[str, Any]:
    """Where the model came from: path, sha256 of the raw input, xacro arguments, and the
    ``--override`` edits applied to it (only when there are any)."""
    block: dict[str, Any] = {
        "path": description.display_name,
        "sha256": description.sha256,
        "xacro": description.from_xacro,
        "xacro_args": dict(description.xacro_args),
    }
    if description.overrides:
        block["overrides"] = list(description.overrides)
    return block


def frame_block(frame: FrameRef | None) -> dict[str, Any] | None:
    """The frame a result is about (None for model-wide commands)."""
    if frame is None:
        return None
    return {
        "name": frame.name,
        "index": frame.frame_id,
        "kind": frame.kind,
        "parent_joint": frame.parent_joint,
        "note": frame.note,
    }


def configuration_block(robot: Robot, configuration: Configuration) -> dict[str, Any]:
    """A configuration as ``{"label", "q", "labels"}`` (q in Pinocchio's layout)."""
    return {
        "label": configuration.label,
        "q": configuration.q,
        "labels": robot.configuration_labels(),
    }


def make_envelope(
    command: str,
    *,
    result: Any,
    description: Description | None = None,
    robot: Robot | None = None,
    frame: FrameRef | None = None,
    reference: Reference | None = None,
    configurations: Sequence[Configuration] = (),
    settings: Mapping[str, Any] | None = None,
    warnings: Sequence[str] = (),
) -> dict[str, Any]:
    """Assemble the envelope around a command's ``result`` (already JSON-shaped or dataclasses)."""
    from jacobcli.commands.model_summary import summarize_model

    if description is None and robot is not None:
        description = robot.description
    return {
        "schema_version": SCHEMA_VERSION,
        "tool": {"name": "jacob", "version": __version__},
        "command": command,
        "input": input_block(description) if description is not None else None,
        "model": to_jsonable(summarize_model(robot)) if robot is not None else None,
        "frame": frame_block(frame),
        "reference": reference.value if reference is not None else None,
        "row_order": list(ROW_LABELS),
        "q": configurations[0].q if configurations else None,
        "warnings": list(warnings),
        "settings": _with_overrides(settings, description),
        "result": result,
    }


def _with_overrides(
    settings: Mapping[str, Any] | None, description: Description | None
) -> dict[str, Any]:
    """The command's settings, plus ``overrides`` when the model was edited by ``--override``."""
    merged = dict(settings or {})
    if description is not None and description.overrides:
        merged["overrides"] = list(description.overrides)
    return merged
