"""The metrics reference (`pfnav list metrics`, the README's table) documents exactly the columns a run
writes; MetricStream.between makes the clearance exact at the steps between recorded samples."""

import numpy as np
import pytest
from typer.testing import CliRunner

from pfnav.analysis.metrics import METRICS, MetricStream, metric_family, metrics_table
from pfnav.cli import app
from tests.conftest import ROOT


def _stream(t, batch=1, distances=("disc",), margins=(), terms=("goal",)):
    names = {"states": ["x", "y"], "outputs": [], "terms": list(terms), "task": ["x", "y"],
             "margins": list(margins), "distances": list(distances)}
    return MetricStream(t, batch, np.zeros((batch, 2)), 0.01, names)


def _sample(stream, i, p, d, m=()):
    state = np.asarray(p, dtype=float)[None, :]
    u = np.zeros((1, 2))
    stream.update(i, state, np.zeros((1, 0)), state, [u], u, [np.array([v]) for v in m], [np.array([d])])


def test_the_reference_names_every_column_a_run_writes_and_nothing_else():
    t = np.linspace(0.0, 1.0, 5)
    stream = _stream(t, margins=("bound",))
    for i in range(len(t)):
        _sample(stream, i, (1.0 - t[i], 0.0), 1.0, m=(0.5,))
    columns = stream.finish(np.array([1.0]), ["ok"], [""])
    assert {metric_family(c) for c in columns} == set(METRICS)


def test_between_counts_the_closest_approach_that_the_samples_miss():
    """A point passes a unit disc centred at (0, 1.2) along the x axis at 1 m/s: closest 0.2 m at t = 5 s,
    sampled every 2 s (t = 4, 6: 1.2 * ... > 0.2), integrated every 0.01 s."""
    t = np.arange(0.0, 10.01, 2.0)
    stream = _stream(t)

    def distance(time):
        return float(np.hypot(time - 5.0, 1.2) - 1.0)

    for i, time in enumerate(t):
        _sample(stream, i, (time - 5.0, 0.0), distance(time))
        if i + 1 < len(t):
            for step in np.arange(time + 0.01, t[i + 1] - 1e-9, 0.01):
                stream.between([], [np.array([distance(step)])])
    columns = stream.finish(np.array([10.0]), ["ok"], [""])
    assert columns["min_clearance"][0] == pytest.approx(0.2, abs=1e-9)
    sampled = min(distance(time) for time in t)
    assert sampled > 0.5  # what the samples alone would say


def test_list_metrics_prints_the_reference():
    result = CliRunner().invoke(app, ["list", "metrics"])
    assert result.exit_code == 0, result.output
    for name in METRICS:
        assert name in result.output


def test_the_readme_table_is_the_generated_one():
    assert metrics_table() in (ROOT / "README.md").read_text()
