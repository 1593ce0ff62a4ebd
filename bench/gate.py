"""``jacob check`` as a gate runs it on one file: pre-commit's hook, real xacro robots (issue 16).

Anchors in the same rounds: ``python -c "import pinocchio"`` for the pre-commit hook on one
small URDF (target <= 2x), and ``jacob inspect`` of the same file for UR5e (ROS 1) and TIAGo from
the real-world corpus (``../shared/realworld`` or ``$JACOB_REALWORLD``), every rule on, J202
included (target <= 2x). A missing corpus leaves its rows out and says so.
"""

from __future__ import annotations

import os
from pathlib import Path

from common import JACOB, PANDA, PYTHON, REPO, Row, measure_processes, mebibytes, milliseconds

HOOK_RATIO = 2.0
XACRO_RATIO = 2.0
TIAGO_PACKAGES = (
    "tiago_robot",
    "pmb2_robot",
    "pal_hey5",
    "pal_gripper",
    "pal_urdf_utils",
    "pal_robotiq_gripper",
)


def realworld() -> Path | None:
    """The real-world corpus, found as the tests find it."""
    configured = os.environ.get("JACOB_REALWORLD")
    if configured:
        return Path(configured)
    return next(
        (p / "shared" / "realworld" for p in REPO.parents if (p / "shared/realworld").is_dir()),
        None,
    )


def robots(root: Path, quick: bool) -> dict[str, list[str]]:
    """``name: [file, options...]`` of the real xacro robots (UR5e only when ``quick``)."""
    found = {"UR5e (ROS 1 xacro)": [str(root / "universal_robot/ur_description/urdf/ur5e.xacro")]}
    if not quick:
        paths = [a for name in TIAGO_PACKAGES for a in ("--package-path", str(root / name))]
        tiago = root / "tiago_robot/tiago_description/robots/tiago.urdf.xacro"
        found["TIAGo (xacro, 6 packages)"] = [str(tiago), *paths]
    return found


def run(repetitions: int, quick: bool) -> list[Row]:
    """The hook on Panda's URDF, and check against inspect on each real robot."""
    hook = [JACOB, "check", "--force-exclude", "--skip-non-robots", "--format", "concise"]
    commands = {
        "import pinocchio": [PYTHON, "-c", "import pinocchio"],
        "hook": [*hook, "--no-config", "--", str(PANDA)],
    }
    root = realworld()
    real = robots(root, quick) if root is not None else {}
    for name, (file, *options) in real.items():
        commands[f"inspect {name}"] = [JACOB, "inspect", file, *options, "--json"]
        commands[f"check {name}"] = [JACOB, "check", "--no-config", "-F", "json", file, *options]
    samples = measure_processes(commands, repetitions)
    anchor, hooked = samples["import pinocchio"], samples["hook"]
    rows = [
        Row("python -c 'import pinocchio'", milliseconds(anchor.median)),
        Row(
            "pre-commit hook: jacob check --format concise, Panda's URDF",
            milliseconds(hooked.median),
            anchor="import pinocchio",
            ratio=hooked.median / anchor.median,
            target=f"<= {HOOK_RATIO:.0f}x",
            ok=hooked.median / anchor.median <= HOOK_RATIO,
            memory=mebibytes(hooked.peak_kib),
        ),
    ]
    if root is None:
        rows.append(Row("real xacro robots: ../shared/realworld not found", "-"))
    for name in real:
        inspected, checked = samples[f"inspect {name}"], samples[f"check {name}"]
        ratio = checked.median / inspected.median
        rows.append(
            Row(
                f"jacob inspect {name}",
                milliseconds(inspected.median),
                memory=mebibytes(inspected.peak_kib),
            )
        )
        rows.append(
            Row(
                f"jacob check {name}, every rule",
                milliseconds(checked.median),
                anchor="jacob inspect",
                ratio=ratio,
                target=f"<= {XACRO_RATIO:.0f}x",
                ok=ratio <= XACRO_RATIO,
                memory=mebibytes(checked.peak_kib),
            )
        )
    return rows
