"""jacob compare names the cause of each common mistake, injected into a correct Jacobian.

Every injected matrix is made here from jacob's own Jacobian or from the independent
implementation (``independent_kinematics``), by applying the mistake; the expected diagnosis
text is built from the injection (the joint flipped, dropped, the mimic relation as the URDF
text says), never read back from jacob.
"""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path

import numpy as np
import pytest
from conftest import SAMPLES, erd
from independent_kinematics import MOVING, IndependentKinematics, in_reference

from jacobcli.commands.compare import compare_jacobians
from jacobcli.kinematics.configuration import random_configuration
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot
from jacobcli.loading.user_jacobians import UserSample

LWA, WORLD, LOCAL = Reference.LOCAL_WORLD_ALIGNED, Reference.WORLD, Reference.LOCAL
ROBOTS = {
    "panda_hand": ("panda_description/urdf/panda.urdf", "panda_hand"),
    "ur5_tool0": ("ur_description/urdf/ur5_robot.urdf", "tool0"),
    "pr2_fingertip": ("pr2_description/urdf/pr2.urdf", "r_gripper_l_finger_tip_link"),
    "panda_right_finger": ("panda_description/urdf/panda.urdf", "panda_rightfinger"),
    "pr2_parallel": ("pr2_description/urdf/pr2.urdf", "r_gripper_r_parallel_link"),
    "tiago_tool": ("tiago_description/robots/tiago.urdf", "arm_tool_link"),
    "gripper_finger": (None, "right_finger"),
}

ARMS = ["panda_hand", "ur5_tool0", "pr2_fingertip", "tiago_tool"]
MIMIC_FRAMES = ["panda_right_finger", "pr2_fingertip", "pr2_parallel", "gripper_finger"]
SIGN = "has its sign flipped: a flipped joint axis or joint direction convention"
DEGREES = (
    "the whole matrix is scaled by pi/180: derivatives per degree of joint motion "
    "(angles in degrees?)"
)
WV = "rows are [w, v] (angular first), you declared [v, w]"


def _path(name: str) -> Path:
    relative, _ = ROBOTS[name]
    return SAMPLES / "gripper_mimic.urdf" if relative is None else erd(relative)


@cache
def _robot(path: Path):
    return load_robot(LoadOptions(str(path)))


class Setup:
    """A robot, its frame and four seeded configurations (jacob's q and the joint values)."""

    def __init__(self, name: str, count: int = 4) -> None:
        self.path = _path(name)
        self.robot = _robot(self.path)
        self.frame_name = ROBOTS[name][1]
        self.frame = self.robot.frame(self.frame_name)
        rng = np.random.default_rng(11)
        self.qs = [random_configuration(self.robot, rng) for _ in range(count)]
        self.labels = self.robot.velocity_labels()
        self.moving = [int(i) for i in self.robot.supporting_velocity_indices(self.frame)]

    def jacobian(self, q: np.ndarray, reference: Reference = LWA) -> np.ndarray:
        return self.robot.frame_jacobian(q, self.frame, reference)

    def compare(self, make, joints=None, declared=LWA, users=None):
        matrices = users if users is not None else [make(q) for q in self.qs]
        samples = [
            UserSample(f"s{i}", m, q_vector=tuple(q), joints=joints)
            for i, (q, m) in enumerate(zip(self.qs, matrices, strict=True))
        ]
        return compare_jacobians(self.robot, self.frame_name, declared, samples, 1e-6, 1e-6)


def _only(result):
    assert not result.passed
    assert len(result.diagnosis) == 1, [e.messages for e in result.diagnosis] or [
        e.messages for e in result.closest
    ]
    found = result.diagnosis[0]
    assert found.passed and found.residual < 1e-9
    assert found.worst is not None and found.worst[0] in ("vx", "vy", "vz", "wx", "wy", "wz")
    return found


def _flip(setup: Setup, columns, reference: Reference = LWA):
    def make(q):
        jac = setup.jacobian(q, reference).copy()
        jac[:, list(columns)] *= -1
        return jac

    return make


@pytest.mark.parametrize("name", ARMS)
def test_one_sign_flipped_column_names_its_joint(name):
    setup = Setup(name)
    column = setup.moving[2]
    found = _only(setup.compare(_flip(setup, [column])))
    joint = setup.labels[column]
    assert found.kinds == ("sign",)
    assert found.messages == (f"the column of {joint} {SIGN}",)
    assert found.sign_flipped == (joint,)


def test_two_sign_flipped_columns_are_both_named():
    setup = Setup("ur5_tool0")
    columns = setup.moving[1], setup.moving[4]
    found = _only(setup.compare(_flip(setup, columns)))
    joints = [setup.labels[c] for c in columns]
    assert found.messages == (
        f"the columns of {joints[0]}, {joints[1]} have their signs flipped: flipped joint axes "
        "or joint direction conventions",
    )


@pytest.mark.parametrize("name", ARMS)
def test_a_joint_left_out_of_the_names(name):
    setup = Setup(name)
    dropped = setup.moving[3]
    kept = [i for i in range(setup.robot.nv) if i != dropped]
    names = tuple(setup.labels[i] for i in kept)
    found = _only(setup.compare(lambda q: setup.jacobian(q)[:, kept], joints=names))
    assert found.kinds == ("missing-column",)
    assert found.messages == (
        f"{setup.labels[dropped]} is missing from your columns, yet it moves "
        f"{setup.frame_name}: a joint dropped?",
    )
    assert found.missing_columns == (setup.labels[dropped],)


@pytest.mark.parametrize("name", ARMS)
def test_a_joint_dropped_without_names(name):
    setup = Setup(name)
    dropped = setup.moving[1]
    kept = [i for i in setup.moving if i != dropped]
    found = _only(setup.compare(lambda q: setup.jacobian(q)[:, kept]))
    assert found.messages == (
        f"{setup.labels[dropped]}'s column is missing (your {len(kept)} columns are jacob's "
        "without it): a joint dropped?",
    )


def _fixed_joints_between(setup: Setup, before: str | None, after: str | None) -> list[str]:
    """Fixed joints of the chain to the frame between two moving joints (the text's view)."""
    kinematics = IndependentKinematics(setup.path)
    link = setup.robot.description.urdf_joint(setup.frame_name)
    chain = kinematics.chain(link.child if link else setup.frame_name)
    names = [j.name for j in chain]
    start = names.index(before) + 1 if before else 0
    end = names.index(after) if after else len(names)
    return [j.name for j in chain[start:end] if j.type == "fixed"]


def _extra_message(column: int, fixed: list[str]) -> str:
    if len(fixed) == 1:
        hint = f"fixed joint {fixed[0]} counted as movable?"
    elif fixed:
        hint = f"one of the fixed joints {', '.join(fixed)} counted as movable?"
    else:
        hint = "a fixed joint counted as movable?"
    return f"column {column} has no joint in jacob's Jacobian (the others match without it): {hint}"


@pytest.mark.parametrize(
    ("name", "at"),
    [
        ("ur5_tool0", -1),
        ("tiago_tool", -1),
        ("ur5_tool0", 2),
        ("pr2_fingertip", 4),
        ("panda_hand", 3),
    ],
)
def test_an_extra_zero_column_names_the_fixed_joint_there(name, at):
    setup = Setup(name)
    at = len(setup.moving) if at < 0 else at

    def make(q):
        return np.insert(setup.jacobian(q)[:, setup.moving], at, 0.0, axis=1)

    found = _only(setup.compare(make))
    before = setup.labels[setup.moving[at - 1]] if at > 0 else None
    after = setup.labels[setup.moving[at]] if at < len(setup.moving) else None
    fixed = _fixed_joints_between(setup, before, after)
    assert found.kinds == ("extra-column",)
    assert found.messages == (_extra_message(at, fixed),)
    if at == len(setup.moving) and name == "ur5_tool0":
        assert fixed == ["wrist_3_link-tool0_fixed_joint"]


@pytest.mark.parametrize("name", ["panda_hand", "ur5_tool0", "pr2_fingertip"])
def test_a_named_fixed_joint_column(name):
    setup = Setup(name)
    fixed = _fixed_joints_between(setup, None, None)[-1]
    names = (*tuple(setup.labels[i] for i in setup.moving), fixed)
    found = _only(
        setup.compare(
            lambda q: np.hstack([setup.jacobian(q)[:, setup.moving], np.zeros((6, 1))]),
            joints=names,
        )
    )
    assert found.messages == (
        f"column {len(setup.moving)} names {fixed}, a joint with no velocity in jacob's model "
        "(a fixed joint counted as movable?)",
    )
    assert found.extra_columns == (fixed,)


# ----- mimic joints, from the independent implementation ------------------------------------
def _unfolded(setup: Setup, values: dict[str, float], reference: str = "local-world-aligned"):
    """(joint names, the frame's Jacobian with every joint of the chain independent, the mimic
    relations (mimic -> (target, multiplier))), all read from the URDF text."""
    kinematics = IndependentKinematics(setup.path)
    relations = {}
    for joint in kinematics.joints.values():
        if joint.mimic is not None:
            target, multiplier, offset = joint.mimic
            relations[joint.name] = (target, multiplier)
            values = {**values, joint.name: multiplier * values.get(target, 0.0) + offset}
            joint.mimic = None
    names = [j.name for j in kinematics.chain(setup.frame_name) if j.type in MOVING]
    rotation, position, jac = kinematics.placement_and_jacobian(setup.frame_name, values, names)
    return names, in_reference(jac, rotation, position, reference), relations


def _joint_values(setup: Setup, rng) -> list[dict[str, float]]:
    kinematics = IndependentKinematics(setup.path)
    return [{n: float(rng.uniform(0.05, 0.45)) for n in kinematics.actuated()} for _ in range(4)]


def _fold(target: str, mimic: str, multiplier: float) -> str:
    sign = "-" if multiplier < 0 else "+"
    return f"J[:, {target}] {sign} {abs(multiplier):g} * J[:, {mimic}]"


def _mimic_samples(setup: Setup, mistake: str, reference: str = "local-world-aligned"):
    """Samples with one column per independent joint, the mimic not folded (``unfolded``), or
    one column per joint, mimics included (``own``); and the mimic, target, multiplier."""
    rng = np.random.default_rng(5)
    samples = []
    for i, values in enumerate(_joint_values(setup, rng)):
        names, jac, relations = _unfolded(setup, values, reference)
        (mimic,) = [n for n in names if n in relations]
        target, multiplier = relations[mimic]
        if mistake == "unfolded":
            columns = [n for n in names if n != mimic] + ([target] if target not in names else [])
            jac = np.column_stack(
                [jac[:, names.index(n)] if n in names else np.zeros(6) for n in columns]
            )
            names = columns
        samples.append(UserSample(f"s{i}", jac, q_joints=values, joints=tuple(names)))
    return samples, mimic, target, multiplier


@pytest.mark.parametrize("name", MIMIC_FRAMES)
def test_mimic_contribution_not_folded_into_its_target(name):
    setup = Setup(name)
    samples, mimic, target, multiplier = _mimic_samples(setup, "unfolded")
    result = compare_jacobians(setup.robot, setup.frame_name, LWA, samples)
    found = _only(result)
    assert found.kinds == ("mimic-unfolded",)
    assert found.messages == (
        f"mimic joint {mimic} (multiplier {multiplier:g}) is not folded into its target "
        f"{target}'s column: jacob's column is {_fold(target, mimic, multiplier)}",
    )
    assert [tuple(f) for f in found.mimic_folds] == [(mimic, target, multiplier, None)]


@pytest.mark.parametrize("name", MIMIC_FRAMES)
def test_a_mimic_joint_with_its_own_named_column(name):
    setup = Setup(name)
    samples, mimic, target, multiplier = _mimic_samples(setup, "own")
    column = samples[0].joints.index(mimic)
    found = _only(compare_jacobians(setup.robot, setup.frame_name, LWA, samples))
    assert found.kinds == ("mimic-columns",)
    assert found.messages == (
        f"column {column} is mimic joint {mimic}'s own column: fold it into its target "
        f"{target}'s column with multiplier {multiplier:g} ({_fold(target, mimic, multiplier)}); "
        "jacob has one column per independent joint",
    )
    assert [tuple(f) for f in found.mimic_folds] == [(mimic, target, multiplier, column)]


@pytest.mark.parametrize("name", ["panda_right_finger", "pr2_fingertip", "gripper_finger"])
def test_one_unnamed_column_per_joint_mimics_included(name):
    """All joints in Pinocchio's order, each mimic joint with a column of its own."""
    setup = Setup(name)
    samples, mimic, target, multiplier = _mimic_samples(setup, "own")
    order = [j.name for j in setup.robot.joints if j.nv > 0 or j.kind == "mimic"]
    unnamed = [
        s._replace(
            joints=None,
            jacobian=np.column_stack(
                [s.jacobian[:, s.joints.index(n)] if n in s.joints else np.zeros(6) for n in order]
            ),
        )
        for s in samples
    ]
    column = order.index(mimic)
    found = _only(compare_jacobians(setup.robot, setup.frame_name, LWA, unnamed))
    prefix = "one column per joint, mimic joints included (Pinocchio's joint order): "
    assert found.messages[0].startswith(prefix)
    clauses = found.messages[0].removeprefix(prefix).split("; ")
    (clause,) = [m for m in clauses if m.startswith(f"column {column} ")]
    assert clause == (
        f"column {column} is mimic joint {mimic}'s own column: fold it into its target "
        f"{target}'s column with multiplier {multiplier:g} ({_fold(target, mimic, multiplier)})"
    )
    assert found.messages[0].endswith("; jacob has one column per independent joint")


def test_a_mimic_column_used_to_be_an_input_error(jacob, tmp_path):
    """The CLI reads a named mimic column (it was exit 2, 'names no velocity coordinate')."""
    import json

    setup = Setup("panda_right_finger")
    samples, mimic, _, _ = _mimic_samples(setup, "own")
    document = {
        "frame": setup.frame_name,
        "samples": [
            {"q": s.q_joints, "joints": list(s.joints), "jacobian": s.jacobian.tolist()}
            for s in samples
        ],
    }
    path = tmp_path / "own.json"
    path.write_text(json.dumps(document))
    run = jacob(["compare", setup.path, "--jacobian", path])
    assert run.code == 1, run.stderr
    assert f"is mimic joint {mimic}'s own column" in " ".join(run.stdout.split())


# ----- two mistakes together --------------------------------------------------------------
@pytest.mark.parametrize("name", ["panda_hand", "ur5_tool0", "pr2_fingertip"])
def test_angular_first_rows_and_local(name):
    setup = Setup(name)

    def make(q):
        jac = setup.jacobian(q, LOCAL)
        return np.vstack([jac[3:], jac[:3]])

    found = _only(setup.compare(make))
    assert found.messages == (WV, "matches LOCAL, you declared LOCAL_WORLD_ALIGNED")


@pytest.mark.parametrize("name", ["panda_hand", "ur5_tool0", "pr2_fingertip"])
def test_sign_flip_and_degrees(name):
    setup = Setup(name)
    column = setup.moving[0]
    flipped = _flip(setup, [column])
    found = _only(setup.compare(lambda q: flipped(q) * math.pi / 180))
    assert found.messages == (DEGREES, f"the column of {setup.labels[column]} {SIGN}")


@pytest.mark.parametrize("name", ["panda_hand", "ur5_tool0", "tiago_tool"])
def test_dropped_joint_in_world(name):
    setup = Setup(name)
    dropped = setup.moving[-1]
    kept = [i for i in setup.moving if i != dropped]
    found = _only(setup.compare(lambda q: setup.jacobian(q, WORLD)[:, kept]))
    assert found.messages == (
        f"{setup.labels[dropped]}'s column is missing (your {len(kept)} columns are jacob's "
        "without it): a joint dropped?",
        "matches WORLD, you declared LOCAL_WORLD_ALIGNED",
    )


@pytest.mark.parametrize("name", ["panda_right_finger", "pr2_fingertip", "gripper_finger"])
def test_mimic_not_folded_in_local(name):
    setup = Setup(name)
    samples, mimic, target, multiplier = _mimic_samples(setup, "unfolded", "local")
    found = _only(compare_jacobians(setup.robot, setup.frame_name, LWA, samples))
    assert found.messages == (
        f"mimic joint {mimic} (multiplier {multiplier:g}) is not folded into its target "
        f"{target}'s column: jacob's column is {_fold(target, mimic, multiplier)}",
        "matches LOCAL, you declared LOCAL_WORLD_ALIGNED",
    )


# ----- nothing explains: the best partial explanation, its residual and worst column ---------
@pytest.mark.parametrize("name", ["panda_hand", "ur5_tool0", "pr2_fingertip"])
def test_three_mistakes_give_a_marked_partial_explanation(name, jacob, tmp_path):
    setup = Setup(name)
    column = setup.moving[1]
    flipped = _flip(setup, [column], LOCAL)
    result = setup.compare(lambda q: np.vstack([flipped(q)[3:], flipped(q)[:3]]))
    assert not result.passed and result.diagnosis == ()
    best = result.closest[0]
    assert not best.passed and best.messages == (
        WV,
        "matches LOCAL, you declared LOCAL_WORLD_ALIGNED",
    )
    assert best.worst[1] == setup.labels[column]
    largest = max(float(np.max(np.abs(setup.jacobian(q, LOCAL)[:, column]))) for q in setup.qs)
    assert best.residual == pytest.approx(2 * largest, rel=1e-9)
    assert all(e.worst is not None for e in result.closest)


def test_partial_explanation_is_marked_in_the_table(jacob, tmp_path):
    import json

    setup = Setup("ur5_tool0")
    flipped = _flip(setup, [setup.moving[1]], LOCAL)
    document = {
        "frame": "tool0",
        "samples": [
            {"q": list(q), "jacobian": np.vstack([flipped(q)[3:], flipped(q)[:3]]).tolist()}
            for q in setup.qs
        ],
    }
    path = tmp_path / "three.json"
    path.write_text(json.dumps(document))
    text = " ".join(jacob(["compare", setup.path, "--jacobian", path]).stdout.split())
    assert "nothing explains every sample" in text
    assert f"best partial explanation (does not fit): {WV}" in text
    assert "worst entry" in text and setup.labels[setup.moving[1]] in text


# ----- many samples: a bounded search, confirmed on all -----------------------------------
def test_thousands_of_samples_are_diagnosed_on_a_spread_and_confirmed_on_all():
    setup = Setup("ur5_tool0", count=1500)
    column = setup.moving[2]
    result = setup.compare(_flip(setup, [column]))
    assert result.diagnosed_samples == 12
    found = _only(result)
    assert found.messages == (f"the column of {setup.labels[column]} {SIGN}",)


def test_a_claim_is_confirmed_on_every_sample():
    """Samples the search did not see still decide: one of them breaks the explanation."""
    setup = Setup("ur5_tool0", count=100)
    column = setup.moving[2]
    flipped = _flip(setup, [column])
    users = [flipped(q) for q in setup.qs]
    users[1] = users[1] + 1e-3  # sample 1 is not among the 12 spread over 100
    result = setup.compare(None, users=users)
    assert result.diagnosis == ()
    assert result.closest[0].messages == (f"the column of {setup.labels[column]} {SIGN}",)
    assert result.closest[0].residual == pytest.approx(1e-3, rel=1e-6)


def test_a_mimic_chain_is_folded_into_the_joint_at_its_end():
    """A mimic of a mimic (the thumb of an Inspire-style hand): each mimic column folds into the
    independent joint at the end of the chain, with the composed multiplier (1.6 * 2.4)."""
    path = Path(__file__).parent / "data" / "mimic" / "hand_mimic_chain.urdf"
    frame = "L_thumb_distal"
    rng = np.random.default_rng(3)
    samples = []
    for i in range(4):
        kinematics = IndependentKinematics(path)
        given = {n: float(rng.uniform(0.05, 0.3)) for n in kinematics.actuated()}
        values = dict(given)
        for _ in kinematics.joints:  # compose the chain, whatever order the joints come in
            for joint in kinematics.joints.values():
                if joint.mimic is not None:
                    target, multiplier, offset = joint.mimic
                    values[joint.name] = multiplier * values.get(target, 0.0) + offset
        for joint in kinematics.joints.values():
            joint.mimic = None
        names = [j.name for j in kinematics.chain(frame) if j.type in MOVING]
        rotation, position, jac = kinematics.placement_and_jacobian(frame, values, names)
        jac = in_reference(jac, rotation, position, "local-world-aligned")
        samples.append(UserSample(f"s{i}", jac, q_joints=given, joints=tuple(names)))
    robot = load_robot(LoadOptions(str(path)))
    found = _only(compare_jacobians(robot, frame, LWA, samples))
    assert found.kinds == ("mimic-columns",)
    root = "L_thumb_proximal_pitch_joint"
    assert [(f.mimic, f.target, f.column) for f in found.mimic_folds] == [
        ("L_thumb_intermediate_joint", root, 2),
        ("L_thumb_distal_joint", root, 3),
    ]
    assert [f.multiplier for f in found.mimic_folds] == pytest.approx([1.6, 1.6 * 2.4])


def test_an_explained_mistake_names_the_column_in_the_table_not_rounding_noise(jacob, tmp_path):
    import json

    setup = Setup("ur5_tool0")
    column = setup.moving[1]
    flipped = _flip(setup, [column])
    document = {
        "frame": "tool0",
        "reference": "local-world-aligned",
        "samples": [{"q": list(q), "jacobian": flipped(q).tolist()} for q in setup.qs],
    }
    path = tmp_path / "flipped.json"
    path.write_text(json.dumps(document))
    run = jacob(["compare", setup.path, "--jacobian", path])
    lines = run.stdout.splitlines()
    (diagnosis,) = [line for line in lines if "sign flipped" in line]
    assert setup.labels[column] in diagnosis and "worst entry" not in diagnosis
    rows = [line for line in lines if "FAIL" in line and "/" in line]
    assert rows and all(f"/ {setup.labels[column]}" in line for line in rows), rows
