"""``jacob svd`` over many configurations: the ten worst, the sigma_min histogram, ``--all``.

The table must list exactly the configurations the JSON ranks worst, the histogram's bars must
count the JSON's sigma_min values, and ``--all`` changes the table only (never the JSON).
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from conftest import SAMPLES

from jacobcli.numerics.histogram import histogram

ARM = str(SAMPLES / "arm7.urdf")
ARGS = ["svd", ARM, "-f", "tcp", "--length-scale", "0.5", "-n", "40", "--color", "never"]


def _table_labels(stdout: str) -> list[str]:
    """The first cell of each row of the configurations table."""
    table = stdout.split("Minimum singular value")[0]
    return re.findall(r"^│ (\S+)\s+│", table, flags=re.M)


def _bars(stdout: str) -> list[tuple[float, float, int]]:
    """(low, high, count) of each histogram line."""
    block = stdout.split("Minimum singular value")[1].split("Detail of the worst")[0]
    found = re.findall(r"^\s+(\S+) \.\. (\S+)\s+[█▏]* ?(\d+)$", block, flags=re.M)
    return [(float(lo), float(hi), int(n)) for lo, hi, n in found]


@pytest.fixture(scope="module")
def runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, object]:
    from conftest import run_jacob

    table = run_jacob(ARGS)
    every = run_jacob([*ARGS, "--all"])
    document = run_jacob([*ARGS, "--json"])
    document_all = run_jacob([*ARGS, "--json", "--all"])
    for done in (table, every, document, document_all):
        assert done.code == 0, done.stderr
    return {"table": table, "all": every, "json": document.json(), "json_all": document_all.json()}


def test_the_table_lists_the_ten_worst_configurations_smallest_first(runs) -> None:
    evaluations = runs["json"]["result"]["evaluations"]
    assert len(evaluations) == 41
    ranked = sorted(evaluations, key=lambda e: e["min_singular_value"])
    assert _table_labels(runs["table"].stdout) == [e["label"] for e in ranked[:10]]
    assert "The 10 worst of 41 configurations (--all: every one)" in runs["table"].stdout


def test_all_lists_every_configuration_in_order_and_leaves_the_json_alone(runs) -> None:
    evaluations = runs["json"]["result"]["evaluations"]
    assert _table_labels(runs["all"].stdout) == [e["label"] for e in evaluations]
    assert runs["json_all"]["result"] == runs["json"]["result"]


def test_the_histogram_counts_the_minimum_singular_values(runs) -> None:
    sigma = np.array([e["min_singular_value"] for e in runs["json"]["result"]["evaluations"]])
    bars = _bars(runs["table"].stdout)
    assert len(bars) == 12
    assert sum(n for _, _, n in bars) == sigma.size
    counts, edges = np.histogram(sigma, bins=12, range=(sigma.min(), sigma.max()))
    assert [n for _, _, n in bars] == counts.tolist()
    assert bars[0][0] == pytest.approx(sigma.min(), rel=1e-2)
    assert bars[-1][1] == pytest.approx(sigma.max(), rel=1e-2)
    assert all(hi == pytest.approx(edges[i + 1], rel=1e-2) for i, (_, hi, _) in enumerate(bars))


def test_ten_or_fewer_configurations_are_all_listed() -> None:
    from conftest import run_jacob

    done = run_jacob(["svd", ARM, "-f", "tcp", "-n", "4", "--color", "never"])
    assert done.code == 0
    assert len(_table_labels(done.stdout)) == 5
    assert "worst of" not in done.stdout


def test_histogram_bins_finite_values_and_counts_the_missing() -> None:
    bins = histogram([0.0, 1.0, 2.0, 3.0, float("nan"), 4.0], bins=4)
    assert bins.edges == (0.0, 1.0, 2.0, 3.0, 4.0)
    assert bins.counts == (1, 1, 1, 2)  # the last bin holds its right edge
    assert (bins.missing, bins.total) == (1, 5)
    same = histogram([0.5, 0.5, 0.5])
    assert same.counts == (3,) and same.edges == (0.5, 0.5)
    empty = histogram([math.inf])
    assert empty.counts == () and empty.missing == 1
