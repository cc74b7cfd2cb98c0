"""attractor_dynamics: every config's claims hold on freshly computed data, and every figure is drawn.

The Fig-5 robustness sweeps (fig5_sweep_*, engine sweeps of the bifurcation analysis) run in
`pfnav check attractor_dynamics`; here one of them runs on a reduced point set to check the per-point
sweep.csv rows."""

import csv

import numpy as np
import pytest

from pfnav.analysis.fixed_points import read_csv
from pfnav.runner import reevaluate_claims, run_config
from tests.conftest import CONFIGS

PAPER = CONFIGS / "attractor_dynamics"


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    from pfnav.cli import _configs_for
    from pfnav.figures.base import draw_figures

    out = tmp_path_factory.mktemp("ad")
    # the runs the tests below read (every config's claims: `pfnav check attractor_dynamics`, CI's second step)
    wanted = ("fig5_nlad", "fig7_nlad_approach", "fig2_nlad", "fig2_pfm_linear", "fig2_pfm_sine")
    runs = [run_config(f, out=out, workers=1, progress=False, draw=False)
            for f in _configs_for("attractor_dynamics", CONFIGS) if f.stem in wanted]
    for outcome in runs:  # after all runs: the comparison figures and the cross-run claims read others
        reevaluate_claims(outcome, out)
        outcome.figures = draw_figures(outcome.spec, outcome.run_dir, out)
    return {o.name.split("/")[-1]: o for o in runs}


def test_the_runs_claims_pass_and_their_figures_are_drawn(outcomes):
    assert not [(name, c.claim, c.measured) for name, o in outcomes.items() for c in o.failed_claims]
    drawn = {p.name for o in outcomes.values() for p in o.figures}
    assert {"fig2_comparison.png", "fig5.png", "fig7.png"} <= drawn


def test_bifurcation_csv_columns_and_nlad_thresholds(outcomes):
    run = outcomes["fig5_nlad"]
    rows = read_csv(run.run_dir / "bifurcation.csv")
    header = (run.run_dir / "bifurcation.csv").read_text().splitlines()[0]
    assert header == "d,phi,kind,slope"
    changes = run.metrics["transitions"]
    assert [(t["before"], t["after"]) for t in changes] == [([1, 1], [2, 2]), ([2, 2], [1, 1])]
    assert np.all(np.abs(rows["phi"]) <= np.pi)
    # the refined thresholds lie inside their grid brackets
    th = run.metrics["thresholds"]
    assert th["lower_bracket"][0] <= th["lower"] <= th["lower_bracket"][1]
    assert th["upper_bracket"][0] <= th["upper"] <= th["upper_bracket"][1]


def test_fig7_attractors_are_logged_for_every_sample(outcomes):
    run = outcomes["fig7_nlad_approach"].run_dir
    rows = read_csv(run / "attractors.csv")
    samples = np.loadtxt(run / "timeseries.csv", delimiter=",", skiprows=1)[:, 0]
    assert set(np.round(rows["d"], 9)) == set(np.round(samples, 9))


def test_fig2_runs_share_noise_and_start_perturbations(outcomes):
    """Fairness: point i of every controller starts from the same perturbed pose."""
    starts = {}
    for name in ("fig2_nlad", "fig2_pfm_linear", "fig2_pfm_sine"):
        with open(outcomes[name].run_dir / "sweep.csv") as handle:
            starts[name] = [(r["initial.y"], r["initial.phi"]) for r in csv.DictReader(handle)]
    assert len(starts["fig2_nlad"]) == 20
    assert starts["fig2_nlad"] == starts["fig2_pfm_linear"] == starts["fig2_pfm_sine"]
    specs = [outcomes[n].spec.controller.terms for n in starts]
    noise = [[t for t in terms if t.type == "heading_noise"] for terms in specs]
    assert all(len(n) == 1 and n[0] == noise[0][0] for n in noise)
    assert len({outcomes[n].spec.sim.seed for n in starts}) == 1


def test_a_robustness_sweep_gives_one_row_per_point(tmp_path):
    grid = "sweep.grid={analysis.heading.nlad.sensors.robot_radius: [0.15, 0.3]}"
    outcome = run_config(PAPER / "fig5_sweep_radius.yaml", [grid, "analysis.distances.step=0.01"], out=tmp_path,
                         workers=1, progress=False, draw=False)
    with open(outcome.run_dir / "sweep.csv") as handle:
        rows = list(csv.DictReader(handle))
    assert [float(r["analysis.heading.nlad.sensors.robot_radius"]) for r in rows] == [0.15, 0.3]
    assert all(r["status"] == "ok" and r["regimes.paper_picture"] == "True" for r in rows)
    lower = [float(r["thresholds.lower"]) for r in rows]
    assert lower[0] < lower[1]  # a larger robot widens sigma (eq 20): the back turns attracting farther out
    assert (outcome.run_dir / "runs" / "1" / "bifurcation.csv").exists()
    assert not outcome.failed_claims


def test_a_sweep_over_the_fig5_config_draws_its_first_point(tmp_path):
    """A user's own sweep of fig5_nlad.yaml: one sweep.csv row per point, and Fig 5 drawn from runs/0."""
    overrides = ["sweep={grid: {analysis.heading.nlad.beta2: [0.15, 0.25]}}", "analysis.distances.step=0.01",
                 "expect=[]"]
    outcome = run_config(PAPER / "fig5_nlad.yaml", overrides, out=tmp_path, workers=1, progress=False)
    with open(outcome.run_dir / "sweep.csv") as handle:
        rows = list(csv.DictReader(handle))
    upper = [float(r["thresholds.upper"]) for r in rows]
    assert upper == pytest.approx([0.15 * 3.25, 0.25 * 3.25], abs=1e-5)  # d* = beta2 ln(beta1/lambda_t)
    assert [p.name for p in outcome.figures] == ["fig5.png"]
