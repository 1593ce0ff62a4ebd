"""The nine classic compare diagnoses, on three real robots, with the exact text; row labels.

Each injected matrix is jacob's correct Jacobian with the mistake applied.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from conftest import validate_output
from test_compare_mistakes import DEGREES, LOCAL, LWA, WORLD, WV, Setup, _only

THREE = ["panda_hand", "ur5_tool0", "pr2_fingertip"]


@pytest.mark.parametrize("name", THREE)
def test_correct_passes_and_noise_is_numerical(name):
    setup = Setup(name)
    assert setup.compare(setup.jacobian).passed
    rng = np.random.default_rng(2)
    noisy = setup.compare(
        lambda q: setup.jacobian(q) + 1e-4 * rng.standard_normal((*q.shape[:0], 6, setup.robot.nv))
    )
    assert noisy.diagnosis == () and noisy.closest[0].mistakes == 0
    assert noisy.closest[0].residual < 1e-3 and noisy.closest[0].worst is not None


@pytest.mark.parametrize("name", THREE)
@pytest.mark.parametrize(("actual", "word"), [(WORLD, "WORLD"), (LOCAL, "LOCAL")])
def test_other_reference(name, actual, word):
    setup = Setup(name)
    found = _only(setup.compare(lambda q: setup.jacobian(q, actual)))
    assert found.messages == (f"matches {word}, you declared LOCAL_WORLD_ALIGNED",)


@pytest.mark.parametrize("name", THREE)
def test_angular_first(name):
    setup = Setup(name)
    found = _only(
        setup.compare(lambda q: np.vstack([setup.jacobian(q)[3:], setup.jacobian(q)[:3]]))
    )
    assert found.messages == (WV,)


@pytest.mark.parametrize("name", THREE)
def test_degrees(name):
    setup = Setup(name)
    found = _only(setup.compare(lambda q: setup.jacobian(q) * math.pi / 180))
    assert found.messages == (DEGREES,)


@pytest.mark.parametrize("name", THREE)
def test_permuted_columns(name):
    setup = Setup(name)
    a, b = setup.moving[1], setup.moving[3]
    order = list(range(setup.robot.nv))
    order[a], order[b] = b, a
    found = _only(setup.compare(lambda q: setup.jacobian(q)[:, order]))
    assert found.messages == (
        f"columns are permuted: column {a} is {setup.labels[b]}; column {b} is {setup.labels[a]}",
    )


@pytest.mark.parametrize("name", THREE)
def test_transposed(name):
    setup = Setup(name)
    found = _only(setup.compare(lambda q: setup.jacobian(q).T))
    assert found.messages == ("the matrix is transposed (one row per joint): jacob expects 6 x nv",)


@pytest.mark.parametrize("name", THREE)
def test_parent_link_in_local(name):
    setup = Setup(name)
    parent = setup.robot.description.urdf_joint(
        next(j.name for j in setup.robot.description.joints if j.child == setup.frame_name)
    ).parent
    frame = setup.robot.frame(parent)
    found = _only(
        setup.compare(lambda q: setup.robot.frame_jacobian(q, frame, LOCAL), declared=LOCAL)
    )
    assert found.kinds in (("frame",), ("offset",))
    if found.kinds == ("frame",):
        assert found.messages[0].startswith("matches frame ")
        assert found.messages[0].endswith(f", not the declared {setup.frame_name}")
        assert parent in found.frame_twins


@pytest.mark.parametrize("name", THREE)
def test_a_point_offset_is_solved(name):
    """The parent link's Jacobian in LWA: same rotation rows, linear rows at another point."""
    setup = Setup(name)
    joint = next(j for j in setup.robot.description.joints if j.child == setup.frame_name)
    frame = setup.robot.frame(joint.parent)
    result = setup.compare(lambda q: setup.robot.frame_jacobian(q, frame, LWA))
    if not any(joint.origin_xyz):  # the same point: the same LWA Jacobian
        assert result.passed
        return
    found = _only(result)
    if joint.type == "fixed":
        assert found.kinds == ("offset",)
        placement = setup.robot.frame_placement(setup.qs[0], setup.frame)
        other = setup.robot.frame_placement(setup.qs[0], frame)
        expected = placement.rotation.T @ (other.translation - placement.translation)
        np.testing.assert_allclose(found.offset, expected, atol=1e-9)
        assert found.messages[0].startswith("linear rows match a point ")


# ----- row labels ------------------------------------------------------------------------
def _labelled(setup: Setup, rows: list[str], data) -> dict:
    return {
        "frame": setup.frame_name,
        "samples": [
            {
                "q": list(q),
                "jacobian": {"rows": rows, "cols": setup.labels, "data": data(q).tolist()},
            }
            for q in setup.qs
        ],
    }


ANGULAR_FIRST = ["wx", "wy", "wz", "vx", "vy", "vz"]


@pytest.mark.parametrize("name", THREE)
def test_labelled_rows_are_read(name, jacob, tmp_path):
    setup = Setup(name)
    path = tmp_path / "labelled.json"
    swapped = lambda q: np.vstack([setup.jacobian(q)[3:], setup.jacobian(q)[:3]])  # noqa: E731
    path.write_text(json.dumps(_labelled(setup, ANGULAR_FIRST, swapped)))
    run = jacob(["compare", setup.path, "--jacobian", path])
    assert run.code == 0, run.stdout
    scrambled = [2, 5, 0, 3]  # vz, wz, vx, wx
    path.write_text(
        json.dumps(
            _labelled(setup, ["vz", "wz", "vx", "wx"], lambda q: setup.jacobian(q)[scrambled])
        )
    )
    assert jacob(["compare", setup.path, "--jacobian", path]).code == 0


@pytest.mark.parametrize("name", THREE)
def test_wrong_row_labels_are_diagnosed(name, jacob, tmp_path, output_schema):
    setup = Setup(name)
    path = tmp_path / "labelled.json"
    path.write_text(json.dumps(_labelled(setup, ANGULAR_FIRST, setup.jacobian)))
    run = jacob(["compare", setup.path, "--jacobian", path, "--json"])
    assert run.code == 1
    validate_output(run.json(), output_schema)
    result = run.json()["result"]
    assert result["declared"]["row_labels"] == ANGULAR_FIRST
    (diagnosis,) = result["diagnosis"]
    assert diagnosis["messages"] == [
        "rows are [vx, vy, vz, wx, wy, wz], you labelled them [wx, wy, wz, vx, vy, vz]"
    ]
    assert diagnosis["worst"]["row"] in ANGULAR_FIRST


def test_row_labels_must_be_known_and_fit(tmp_path):
    from jacobcli.errors import InputError
    from jacobcli.loading.user_jacobians import load_user_jacobians

    path = tmp_path / "bad.json"
    matrix = {"rows": ["vx", "speed"], "data": [[1.0], [2.0]]}
    path.write_text(json.dumps({"q": [0.0], "jacobian": matrix}))
    with pytest.raises(InputError, match="row labels must be among vx, vy, vz, wx, wy, wz"):
        load_user_jacobians(path)
    path.write_text(json.dumps({"q": [0.0], "jacobian": {"rows": ["vx"], "data": [[1], [2]]}}))
    with pytest.raises(InputError, match="1 row labels for a matrix of 2 rows"):
        load_user_jacobians(path)


def test_json_of_a_new_diagnosis_is_schema_valid(jacob, tmp_path, output_schema):
    setup = Setup("ur5_tool0")
    column = setup.moving[2]
    document = {
        "frame": "tool0",
        "samples": [
            {
                "q": list(q),
                "jacobian": (setup.jacobian(q) * np.where(np.arange(6) == column, -1, 1)).tolist(),
            }
            for q in setup.qs
        ],
    }
    path = tmp_path / "flip.json"
    path.write_text(json.dumps(document))
    run = jacob(["compare", setup.path, "--jacobian", path, "--json"])
    assert run.code == 1
    out = run.json()
    validate_output(out, output_schema)
    (diagnosis,) = out["result"]["diagnosis"]
    assert out["result"]["explained"] is True
    assert diagnosis["mistakes"] == ["sign"] and diagnosis["sign_flipped"] == [setup.labels[column]]
    assert diagnosis["column_mismatch"] == 0.0
