"""``inspect --json`` streams its evaluations: each computed when it is written, never held.

The planar 2R arm's closed form checks the streamed values; a counting facade checks that
nothing is computed before the document asks for it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import SAMPLES, run_jacob
from test_inspect import closed_form, tip_position

from jacobcli.commands.inspect import frame_report, inspect_robot
from jacobcli.kinematics.configuration import Configuration
from jacobcli.kinematics.reference import Reference
from jacobcli.loading.loader import LoadOptions, load_robot
from jacobcli.output.jsonable import to_jsonable
from jacobcli.output.render_inspect import inspect_json, inspect_json_stream

pytestmark = pytest.mark.usefixtures("clean_env")

PLANAR = SAMPLES / "planar_2r.urdf"


def test_many_q_file_rows_are_streamed_with_closed_form_values(tmp_path) -> None:
    rng = np.random.default_rng(18)
    rows = rng.uniform(-math.pi, math.pi, size=(2000, 2))
    np.save(tmp_path / "q.npy", rows)
    run = run_jacob(["inspect", PLANAR, "-f", "tip", "--q-file", tmp_path / "q.npy", "--json"])
    assert run.code == 0, run.stderr
    evaluations = run.json()["result"]["evaluations"]
    assert len(evaluations) == len(rows)
    for k in (0, 777, 1999):
        q1, q2 = rows[k]
        reference = Reference.LOCAL_WORLD_ALIGNED
        data = np.array(evaluations[k]["jacobian"]["data"])
        np.testing.assert_allclose(data, closed_form(q1, q2, reference), atol=1e-9)
        translation = evaluations[k]["placement"]["translation"]
        np.testing.assert_allclose(translation, tip_position(q1, q2), atol=1e-9)


def test_streamed_evaluations_are_computed_only_when_read(monkeypatch) -> None:
    robot = load_robot(LoadOptions(str(PLANAR)))
    calls: list[np.ndarray] = []
    jacobian = type(robot).frame_jacobian

    def counted(self, q, *args, **kwargs):  # type: ignore[no-untyped-def]
        calls.append(np.array(q))
        return jacobian(self, q, *args, **kwargs)

    monkeypatch.setattr(type(robot), "frame_jacobian", counted)
    configurations = tuple(Configuration(f"c{i}", np.array([0.1 * i, -0.2 * i])) for i in range(5))
    frame, reference = robot.frame("tip"), Reference.LOCAL_WORLD_ALIGNED
    streamed = frame_report(robot, frame, reference, configurations, stream=True)
    assert calls == []
    first = next(iter(streamed.evaluations))
    assert len(calls) == 1 and first.label == "c0"
    held = frame_report(robot, frame, reference, configurations)
    assert len(calls) == 1 + len(configurations)  # not streamed: every evaluation at once
    assert isinstance(held.evaluations, tuple)


def test_the_streamed_document_is_the_held_one() -> None:
    robot = load_robot(LoadOptions(str(PLANAR)))
    configurations = tuple(Configuration(f"c{i}", np.array([0.3 * i, 0.1])) for i in range(4))
    frame = robot.frame("tip")

    def document(stream: bool) -> object:
        result = inspect_robot(robot, frame=frame, configurations=configurations, stream=stream)
        if not stream:
            return inspect_json(result)
        streamed = inspect_json_stream(result)
        streamed["evaluations"] = [to_jsonable(e) for e in streamed["evaluations"]]
        return streamed

    assert document(stream=True) == document(stream=False)
