"""``compare`` on 20,000 mismatching samples: a bounded answer (a hang guard, not a benchmark).

The samples are the planar 2R arm's closed-form Jacobians with joint2's column negated: every
sample fails, the table lists only the worst, and the diagnosis still names the flipped sign.
"""

from __future__ import annotations

import re
import time

import numpy as np
import pytest
from conftest import SAMPLES, hang_guard, run_jacob
from test_inspect import closed_form

from jacobcli.kinematics.reference import Reference

pytestmark = pytest.mark.usefixtures("clean_env")

PLANAR = SAMPLES / "planar_2r.urdf"
COUNT = 20_000


def test_twenty_thousand_mismatching_samples_are_a_bounded_answer(tmp_path) -> None:
    rng = np.random.default_rng(1818)
    q = rng.uniform(-3.0, 3.0, size=(COUNT, 2))
    jacobians = np.array([closed_form(a, b, Reference.LOCAL_WORLD_ALIGNED) for a, b in q])
    jacobians[:, :, 1] *= -1.0
    np.savez(tmp_path / "mine.npz", q=q, jacobian=jacobians, frame=np.array("tip"))
    started = time.monotonic()
    run = run_jacob(["compare", PLANAR, "-f", "tip", "--jacobian", tmp_path / "mine.npz"])
    assert time.monotonic() - started < hang_guard(60)
    assert run.code == 1, run.stderr
    rows = re.findall(r"^│ sample\[(\d+)\]", run.stdout, flags=re.M)
    assert 0 < len(rows) <= 50, run.stdout[-2000:]
    assert f"of {COUNT} samples" in run.stdout
    assert f"FAIL: 0 of {COUNT} samples within tolerance" in run.stdout
    diagnosis = run.stdout.split("Diagnosis", 1)[1]
    assert "explains every sample" in diagnosis, diagnosis
    assert "the column of joint2 has its sign flipped" in diagnosis, diagnosis
