"""Command lines whose ``--json`` documents the schema tests validate: every command that
writes JSON, several option combinations each, on the bundled samples.

``{q2}`` is a two-column ``--q-file``, ``{jac}`` a Jacobian file exported by ``compare``,
``{jac_wrong}`` the same with its columns swapped, ``{jac_short}`` one a row short,
``{moved}`` arm7 with a joint moved, ``{renamed}`` arm7 with a joint renamed, ``{rigid}`` a
robot without degrees of freedom (all written by tests/test_schema.py).
"""

from __future__ import annotations

S = "sample_urdfs"
PLANAR = f"{S}/planar_2r.urdf"
ARM7 = f"{S}/arm7.urdf"
MIMIC = f"{S}/gripper_mimic.urdf"
FLOATING = f"{S}/floating_base.urdf"
WHEEL = f"{S}/continuous_wheel.urdf"
VERTICAL = f"{S}/vertical_2r.urdf"
XACRO = f"{S}/xacro_arm/urdf/arm.urdf.xacro"

CASES: dict[str, list[list[str]]] = {
    "inspect": [
        [PLANAR],
        [PLANAR, "-f", "tip", "--tree", "--frames"],
        [PLANAR, "-f", "tip", "--q-file", "{q2}", "--qdot", "0.5,-1"],
        [WHEEL, "-f", "tool", "--samples", "2", "-r", "world"],
        [FLOATING, "-f", "left_foot", "--samples", "1", "--qdot", ",".join(["0.1"] * 10)],
        [MIMIC, "-f", "tcp", "--joint", "left_finger_joint=0.5"],
        [MIMIC, "-f", "tcp", "--no-mimic", "-r", "local"],
        [XACRO, "--xacro-arg", "fore_len:=0.4"],
        [f"{S}/cartesian_gantry.urdf", "-f", "tool", "--reach", "--reach-samples", "50"],
    ],
    "svd": [
        [PLANAR, "-f", "tip"],
        [PLANAR, "-f", "tip", "--task", "vx,vy", "--q-file", "{q2}"],
        [ARM7, "-f", "tcp", "--samples", "3", "--all"],
        [MIMIC, "-f", "tcp", "--near-singular", "0.5"],
        [FLOATING, "-f", "left_foot", "-r", "local"],
        ["{rigid}", "--samples", "1"],
    ],
    "ik-step": [
        [PLANAR, "-f", "tip", "--twist", "0.1,0,0,0,0,0"],
        [PLANAR, "-f", "tip", "--target-xyz", "1.0,0.8,0", "--iterations", "20"],
        [
            ARM7,
            "-f",
            "tcp",
            "--twist",
            "0.1,0,0,0,0,0",
            "--samples",
            "2",
            "--nullspace",
            "mid-range",
        ],
        [MIMIC, "-f", "tcp", "--twist", "0,0,0.01,0,0,0"],
        [PLANAR, "-f", "tip", "--task", "vx,vy", "--twist", "0.1,0,0,0,0,0", "--q-file", "{q2}"],
        ["{rigid}", "--target-xyz", "1,0,0"],
    ],
    "torque": [
        [VERTICAL, "-f", "tip", "--gravity"],
        [VERTICAL, "-f", "tip", "--wrench", "0,0,-10,0,0,0", "--capacity"],
        [VERTICAL, "-f", "tip", "--payload", "2", "--q-file", "{q2}"],
        [VERTICAL, "-f", "tip", "--payload", "100", "--capacity"],
        ["{rigid}", "--gravity"],
        [ARM7, "-f", "tcp", "--gravity", "--samples", "2"],
        [MIMIC, "-f", "tcp", "--wrench", "0,0,-1,0,0,0"],
    ],
    "fd-check": [
        [PLANAR, "-f", "tip"],
        [ARM7, "-f", "tcp", "--samples", "3"],
        [PLANAR, "-f", "tip", "--q-file", "{q2}", "--cross-parser"],
        [MIMIC, "-f", "tcp", "--samples", "2"],
        [FLOATING, "-f", "left_foot", "--samples", "1"],
        [WHEEL, "-f", "tool", "--samples", "1", "--eps-sweep"],
        ["{rigid}", "--samples", "1"],
    ],
    "compare": [
        [PLANAR, "-f", "tip", "--jacobian", "{jac}"],
        [PLANAR, "-f", "tip", "--jacobian", "{jac_wrong}"],
        [PLANAR, "-f", "tip", "--jacobian", "{jac_short}"],
        [PLANAR, "-f", "tip", "--jacobian", "{jac}", "--rows", "wv", "--atol", "1e-3"],
    ],
    "diff": [
        [ARM7, ARM7, "--samples", "2"],
        [ARM7, "{moved}", "--samples", "3", "--max-pose-change", "0.005"],
        [ARM7, "{renamed}", "--samples", "1"],
    ],
    "check": [
        [PLANAR],
        [f"{S}/broken"],
        [f"{S}/broken/malformed.urdf", MIMIC, "--samples", "2"],
        [f"{S}/rules", "--select", "J0"],
        [MIMIC, "--select", "J201,J301", "--ignore", "J302"],
    ],
    "rule": [
        ["--all"],
        ["J201"],
        ["jacobian-fd-mismatch"],
    ],
}
"""Command name -> argument lists (``--json`` is appended)."""
