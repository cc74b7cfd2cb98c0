"""harmonic_smc: every config's claims hold on freshly computed data, figures are drawn, configs agree."""

import functools
import json
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
import yaml

from pfnav.output import read_csv
from pfnav.runner import recheck_cross_run_claims, run_config


@dataclass
class Outcome:
    """What a worker process sends back (run outcomes hold unpicklable spec models)."""

    path: Path
    name: str
    run_dir: Path
    claims: list
    figures: list = field(default_factory=list)

    @property
    def failed_claims(self):
        return [c for c in self.claims if not c.passed]


def _run(path, out):
    outcome = run_config(path, out=out, workers=1, progress=False, draw=False)
    return Outcome(Path(path), outcome.name, outcome.run_dir, outcome.claims)


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    from pfnav.cli import _configs_for
    from pfnav.figures.base import draw_figures
    from pfnav.spec.load import load_spec
    from tests.conftest import CONFIGS

    out = tmp_path_factory.mktemp("hsmc")
    files = _configs_for("harmonic_smc", CONFIGS)
    # The configs are independent: two at a time (this machine has 2 cores), sweeps on one worker each.
    with ProcessPoolExecutor(2) as pool:
        runs = list(pool.map(functools.partial(_run, out=out), files))
    for run in runs:  # after all runs: static_radius compares with the scenario (value_from)
        spec = load_spec(run.path)
        metrics = json.loads((run.run_dir / "metrics.json").read_text())
        run.claims = recheck_cross_run_claims(spec, metrics, None, run.run_dir, out) or run.claims
        run.figures = draw_figures(spec, run.run_dir, out)
    return {o.name.split("/")[-1]: o for o in runs}


def test_every_claim_passes(outcomes):
    failed = [(name, c.claim, c.measured, c.expected) for name, o in outcomes.items() for c in o.failed_claims]
    assert not failed
    assert all(o.claims for o in outcomes.values()), "every harmonic_smc config states claims"


def test_every_figure_is_drawn(outcomes):
    drawn = {p.name for o in outcomes.values() for p in o.figures}
    assert {f"fig{k}.png" for k in range(4, 9)} | {"theorems.png", "threat_no_field.png"} <= drawn


def test_reference_csv_is_what_the_law_computed(outcomes):
    """vd = min of the three profiles (eq 8) and s_t = vC - vd (eq 10) at every logged sample."""
    run = outcomes["scenario"].run_dir
    ref, series = read_csv(run / "reference.csv"), read_csv(run / "timeseries.csv")
    np.testing.assert_allclose(ref["t"], series["t"])
    np.testing.assert_allclose(ref["vd"], np.minimum.reduce([ref["v_ramp"], ref["v_cruise"], ref["v_approach"]]))
    np.testing.assert_allclose(ref["s_t"], series["vC"] - ref["vd"], atol=1e-12)
    np.testing.assert_allclose(ref["zeta"], np.hypot(series["x"], series["y"]), atol=1e-12)
    for name in ("obstacle1", "obstacle2"):
        assert np.all((ref[f"radius_{name}"] >= 1.0) & (ref[f"radius_{name}"] <= 20.0))
        np.testing.assert_allclose(ref[f"d_{name}"], ref[f"r_{name}"] - ref[f"radius_{name}"], atol=1e-12)


def test_configs_share_the_scenario_term(configs):
    """The comparison configs repeat the scene's term; only `obstacles` / `collision_cone` may differ."""
    base = yaml.safe_load((configs / "harmonic_smc" / "_scene.yaml").read_text())["controller"]
    for name, allowed in (("threat_no_field", {"obstacles"}), ("static_radius", {"collision_cone"})):
        other = yaml.safe_load((configs / "harmonic_smc" / f"{name}.yaml").read_text())["controller"]
        assert other["goal"] == base["goal"] and other["goal_tolerance"] == base["goal_tolerance"]
        a, b = base["terms"][0], other["terms"][0]
        assert {k: v for k, v in b.items() if k not in allowed} == a, name
