"""attractor_dynamics: every config's claims hold on freshly computed data, and every figure is drawn."""

import numpy as np
import pytest

from pfnav.analysis.fixed_points import read_csv
from pfnav.runner import run_config


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    from pfnav.cli import _configs_for
    from tests.conftest import CONFIGS

    out = tmp_path_factory.mktemp("ad")
    runs = [run_config(f, out=out, workers=1, progress=False, draw=False)
            for f in _configs_for("attractor_dynamics", CONFIGS)]
    from pfnav.figures.base import draw_figures

    for outcome in runs:  # after all runs: the comparison figure reads three of them
        outcome.figures = draw_figures(outcome.spec, outcome.run_dir, out)
    return {o.name.split("/")[-1]: o for o in runs}


def test_every_claim_passes(outcomes):
    failed = [(name, c.claim, c.measured, c.expected) for name, o in outcomes.items() for c in o.failed_claims]
    assert not failed
    assert all(o.claims for o in outcomes.values()), "every attractor_dynamics config states claims"


def test_every_figure_is_drawn(outcomes):
    drawn = {p.name for o in outcomes.values() for p in o.figures}
    assert {"fig1.png", "fig3.png", "fig4.png", "fig5.png", "fig6.png", "fig7.png", "fig2_comparison.png"} <= drawn


def test_bifurcation_csv_columns_and_nlad_thresholds(outcomes):
    rows = read_csv(outcomes["fig5_nlad"].run_dir / "bifurcation.csv")
    header = (outcomes["fig5_nlad"].run_dir / "bifurcation.csv").read_text().splitlines()[0]
    assert header == "d,phi,kind,slope"
    changes = outcomes["fig5_nlad"].metrics["transitions"]
    assert [(t["before"], t["after"]) for t in changes] == [([1, 1], [2, 2]), ([2, 2], [1, 1])]
    assert np.all(np.abs(rows["phi"]) <= np.pi)


def test_fig7_attractors_are_logged_for_every_sample(outcomes):
    run = outcomes["fig7_nlad_approach"].run_dir
    rows = read_csv(run / "attractors.csv")
    samples = np.loadtxt(run / "timeseries.csv", delimiter=",", skiprows=1)[:, 0]
    assert set(np.round(rows["d"], 9)) == set(np.round(samples, 9))
