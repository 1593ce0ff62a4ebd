"""A serialisable summary of a loaded robot, shared by every command's report."""

from __future__ import annotations

from typing import NamedTuple

from jacobcli.kinematics.robot import Robot


class MimicSummary(NamedTuple):
    """One mimic joint: ``q = multiplier * q_target + offset``, and whether it was honoured.

    Honoured: ``q = root_multiplier * q_root + root_offset`` in the model (``root`` is the
    target unless the target is itself a mimic). Otherwise ``reason`` says why it is an
    independent joint.
    """

    joint: str
    target: str
    multiplier: float
    offset: float
    honoured: bool
    root: str | None = None
    root_multiplier: float | None = None
    root_offset: float | None = None
    reason: str | None = None


class ModelSummary(NamedTuple):
    """What was loaded: dimensions, root, floating base and mimic treatment."""

    name: str
    nq: int
    nv: int
    njoints: int
    nframes: int
    nlinks: int
    root_link: str
    root_joint: str
    floating_base: bool
    mimic_requested: bool
    mimic_applied: bool
    mimic_joints: tuple[MimicSummary, ...]
    velocity_labels: tuple[str, ...]
    configuration_labels: tuple[str, ...]


def summarize_model(robot: Robot) -> ModelSummary:
    """Summarise ``robot`` (joints counted without Pinocchio's universe joint)."""
    mimics = tuple(
        MimicSummary(
            joint=d.joint,
            target=d.target,
            multiplier=d.multiplier,
            offset=d.offset,
            honoured=d.honoured,
            root=d.root if d.honoured else None,
            root_multiplier=d.root_multiplier if d.honoured else None,
            root_offset=d.root_offset if d.honoured else None,
            reason=d.reason,
        )
        for d in robot.mimics
    )
    floating = robot.root_joint == "free-flyer" or any(
        j.kind in ("free-flyer", "planar") for j in robot.joints
    )
    return ModelSummary(
        name=robot.name,
        nq=robot.nq,
        nv=robot.nv,
        njoints=len(robot.joints),
        nframes=int(robot.model.nframes),
        nlinks=len(robot.description.links),
        root_link=robot.description.root_link,
        root_joint=robot.root_joint,
        floating_base=floating,
        mimic_requested=robot.mimic_requested,
        mimic_applied=robot.mimic_applied,
        mimic_joints=mimics,
        velocity_labels=tuple(robot.velocity_labels()),
        configuration_labels=tuple(robot.configuration_labels()),
    )
