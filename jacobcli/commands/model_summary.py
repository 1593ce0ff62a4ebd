"""A serialisable summary of a loaded robot, shared by every command's report."""

from __future__ import annotations

from typing import NamedTuple

from jacobcli.kinematics.robot import Robot


class MimicSummary(NamedTuple):
    """One mimic joint: ``q = multiplier * q_target + offset``, and whether it was honoured."""

    joint: str
    target: str
    multiplier: float
    offset: float
    honoured: bool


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
            joint=j.name,
            target=j.mimic.joint,
            multiplier=j.mimic.multiplier,
            offset=j.mimic.offset,
            honoured=robot.mimic_applied,
        )
        for j in robot.description.joints
        if j.mimic is not None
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
