"""vector_potential Example 1: every claim of the paper's configs holds on freshly simulated data."""

import json

import numpy as np
import pytest

from pfnav.runner import run_config

EX1 = ["ex1_free", "ex1_velocity", "ex1_position_velocity", "ex1_critical", "ex1_position_dx",
       "ex1_position_dx_paper_gain", "ex1_position_flat"]


@pytest.mark.parametrize("name", EX1)
def test_example1_claims(tmp_path, configs, name):
    outcome = run_config(configs / f"vector_potential/{name}.yaml", out=tmp_path, workers=1, progress=False,
                         draw=False)
    assert outcome.claims, "every Example 1 config states at least one claim"
    assert all(c.kind for c in outcome.claims), "every claim has a kind"
    failed = [(c.claim, c.measured, c.expected) for c in outcome.failed_claims]
    assert not failed


def test_free_overshoot_is_the_analytic_one(tmp_path, configs):
    """Independent of the config's claim: min x = -exp(-pi xi / sqrt(1 - xi^2)) for xi = 0.3."""
    outcome = run_config(configs / "vector_potential/ex1_free.yaml", out=tmp_path, progress=False, draw=False)
    xi = 0.3
    expected = -np.exp(-np.pi * xi / np.sqrt(1 - xi**2))
    assert outcome.metrics["state_min"]["x"] == pytest.approx(expected, rel=1e-4)  # record_dt = 0.01 sampling


def test_ppc_terms_are_logged_and_add_up(tmp_path, configs):
    run_config(configs / "vector_potential/ex1_position_velocity.yaml", out=tmp_path, progress=False, draw=False)
    run_dir = tmp_path / "vector_potential/ex1_position_velocity"
    header = (run_dir / "timeseries.csv").read_text().splitlines()[0].split(",")
    assert header == ["t", "x", "v", "u_goal", "u_ppc_x", "u_ppc_v", "u"]
    data = np.loadtxt(run_dir / "timeseries.csv", delimiter=",", skiprows=1)
    np.testing.assert_allclose(data[:, 3] + data[:, 4] + data[:, 5], data[:, 6], atol=1e-12)
    assert np.max(data[:, 4]) > 0 and np.max(data[:, 5]) > 0  # both PPCs acted
    metrics = json.loads((run_dir / "metrics.json").read_text())
    assert metrics["max_constraint_violation"] == 0.0


def test_printed_gain_dip_grows_with_the_band_width(tmp_path, configs):
    """The finding's numbers, per dx: with k = 1 min x = -0.038, -0.042, -0.055, -0.090 (dx = 0.1 .. 0.8)."""
    outcome = run_config(configs / "vector_potential/ex1_position_dx_paper_gain.yaml", out=tmp_path, progress=False,
                         draw=False)
    dips = [p["state_min"]["x"] for p in outcome.points]
    np.testing.assert_allclose(dips, [-0.0382, -0.0422, -0.0549, -0.0897], atol=5e-4)
