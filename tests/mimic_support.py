"""Helpers for the mimic-joint tests: small URDFs, and the checks every mimic model must pass.

A loaded robot is compared with values computed without its Pinocchio model: the second
implementation (tests/independent_kinematics.py, which composes mimic chains) for placements
and Jacobians, central differences of placements for J, and central differences of J along
q̇ (moving q with ``pin.integrate``) for dJ/dt.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from independent_kinematics import IndependentKinematics
from lxml import etree

from jacobcli.kinematics.reference import Reference
from jacobcli.kinematics.robot import Robot

INERTIAL = (
    '<inertial><mass value="0.5"/>'
    '<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>'
)


def joint(
    name: str,
    parent: str,
    child: str,
    *,
    kind: str = "revolute",
    xyz: str = "0 0 0.1",
    rpy: str = "0 0 0",
    axis: str = "0 0 1",
    mimic: tuple[str, float, float] | None = None,
) -> str:
    """One ``<joint>`` element (limits ±2, and a ``<mimic>`` when given)."""
    limit = "" if kind in ("fixed", "continuous") else '<limit lower="-2" upper="2" '
    limit += 'effort="5" velocity="2"/>' if limit else ""
    if kind == "continuous":
        limit = '<limit effort="5" velocity="2"/>'
    tag = (
        f'<mimic joint="{mimic[0]}" multiplier="{mimic[1]!r}" offset="{mimic[2]!r}"/>'
        if mimic
        else ""
    )
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{xyz}" rpy="{rpy}"/><axis xyz="{axis}"/>{limit}{tag}</joint>'
    )


def urdf(*joints: str, name: str = "mimic_test") -> str:
    """A robot made of ``joints``; every link they name is declared (with an inertial)."""
    links: dict[str, None] = {}
    for element in joints:
        parsed = etree.fromstring(element)
        links.setdefault(parsed.find("parent").get("link"), None)
        links.setdefault(parsed.find("child").get("link"), None)
    body = "".join(f'<link name="{link}">{INERTIAL}</link>' for link in links)
    return f'<robot name="{name}">{body}{"".join(joints)}</robot>'


def column_names(robot: Robot) -> list[str]:
    """The joint owning each Jacobian column (scalar joints only)."""
    return robot.velocity_labels()


def angles(robot: Robot, q: np.ndarray) -> dict[str, float]:
    """The value (rad or m) of every independent scalar joint at ``q``."""
    values = {}
    for info in robot.joints:
        if info.nv != 1:
            continue
        if info.nq == 2:
            values[info.name] = float(np.arctan2(q[info.idx_q + 1], q[info.idx_q]))
        else:
            values[info.name] = float(q[info.idx_q])
    return values


def second_implementation(robot: Robot) -> IndependentKinematics:
    """The independent kinematics of the robot the model describes: the URDF with the
    ``<mimic>`` of every joint the model keeps independent removed."""
    root = etree.fromstring(robot.description.urdf_text.encode("utf-8"))
    independent = {d.joint for d in robot.mimics if not d.honoured}
    for element in root.findall("joint"):
        mimic = element.find("mimic")
        if mimic is not None and element.get("name") in independent:
            element.remove(mimic)
    return IndependentKinematics(etree.tostring(root).decode("utf-8"))


def random_configuration(robot: Robot, seed: int) -> np.ndarray:
    """A seeded configuration: the neutral one moved by a tangent vector in ±1."""
    import pinocchio as pin

    rng = np.random.default_rng(seed)
    return robot.integrate(pin.neutral(robot.model), rng.uniform(-1.0, 1.0, robot.nv))


def fd_jacobian_lwa(robot: Robot, q: np.ndarray, frame, eps: float = 1e-6) -> np.ndarray:
    """Central differences of the frame placement along each tangent direction (LWA)."""
    import pinocchio as pin

    columns = []
    for i in range(robot.nv):
        dv = np.zeros(robot.nv)
        dv[i] = eps
        plus = robot.frame_placement(robot.integrate(q, dv), frame)
        minus = robot.frame_placement(robot.integrate(q, -dv), frame)
        linear = (plus.translation - minus.translation) / (2 * eps)
        angular = pin.log3(plus.rotation @ minus.rotation.T) / (2 * eps)
        columns.append(np.concatenate([linear, angular]))
    return np.array(columns).T.reshape(6, robot.nv)


def fd_time_variation(
    robot: Robot, q: np.ndarray, v: np.ndarray, frame, reference: Reference, eps: float = 1e-6
) -> np.ndarray:
    """``(J(integrate(q, eps v)) - J(integrate(q, -eps v))) / (2 eps)``."""
    plus = robot.frame_jacobian(robot.integrate(q, eps * v), frame, reference)
    minus = robot.frame_jacobian(robot.integrate(q, -eps * v), frame, reference)
    return (plus - minus) / (2 * eps)


def assert_kinematics_match(robot: Robot, links: Sequence[str], seeds: Sequence[int]) -> None:
    """Placements and LWA Jacobians of ``links`` equal the second implementation's and the
    finite differences of placements, at seeded configurations."""
    second = second_implementation(robot)
    columns = column_names(robot)
    for seed in seeds:
        q = random_configuration(robot, seed)
        for link in links:
            frame = robot.frame(link)
            jacobian = robot.frame_jacobian(q, frame, Reference.LOCAL_WORLD_ALIGNED)
            rotation, position, expected = second.placement_and_jacobian(
                link, angles(robot, q), columns
            )
            placement = robot.frame_placement(q, frame)
            np.testing.assert_allclose(placement.translation, position, atol=1e-12)
            np.testing.assert_allclose(placement.rotation, rotation, atol=1e-12)
            np.testing.assert_allclose(jacobian, expected, atol=1e-12)
            np.testing.assert_allclose(jacobian, fd_jacobian_lwa(robot, q, frame), atol=1e-7)


def assert_time_variation_matches(
    robot: Robot, links: Sequence[str], seeds: Sequence[int], atol: float = 1e-6
) -> None:
    """dJ/dt of ``links`` in every reference equals central differences of J along q̇."""
    for seed in seeds:
        q = random_configuration(robot, seed)
        v = np.random.default_rng(seed + 100).uniform(-1.0, 1.0, robot.nv)
        for link in links:
            frame = robot.frame(link)
            for reference in Reference:
                djac = robot.frame_jacobian_time_variation(q, v, frame, reference)
                expected = fd_time_variation(robot, q, v, frame, reference)
                np.testing.assert_allclose(djac, expected, atol=atol, err_msg=f"{link} {reference}")
