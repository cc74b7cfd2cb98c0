"""harmonic_smc: the scenario's and the Monte Carlo's outputs (reference CSV, sweep columns, figures 4-8), and
the configs agree. Every config's claims are `pfnav check harmonic_smc` (CI runs `pfnav check all`).

The Monte-Carlo sweeps (1000 batched scenes, with the avoiding and the blind robot) run their first 6 scenes
here (same seed, same draws) so that their claims, sweep.csv columns and integration step are exercised;
`pfnav check harmonic_smc` runs all 1000."""

import csv
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
import yaml

from pfnav.output import read_csv
from pfnav.runner import recheck_cross_run_claims, run_config

MONTE_CARLO_POINTS = 6


@dataclass
class Outcome:
    """What a worker process sends back (run outcomes hold unpicklable spec models)."""

    path: Path
    name: str
    run_dir: Path
    claims: list
    metrics: dict = field(default_factory=dict)
    figures: list = field(default_factory=list)

    @property
    def failed_claims(self):
        return [c for c in self.claims if not c.passed]


def _run(path, out):
    monte_carlo = Path(path).stem in ("monte_carlo", "monte_carlo_blind")
    overrides = [f"sweep.random.n={MONTE_CARLO_POINTS}"] if monte_carlo else []
    outcome = run_config(path, overrides, out=out, workers=1, progress=False, draw=False)
    return Outcome(Path(path), outcome.name, outcome.run_dir, outcome.claims, outcome.metrics)


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    from pfnav.cli import _configs_for
    from pfnav.figures.base import draw_figures
    from pfnav.spec.load import load_spec
    from tests.conftest import CONFIGS

    out = tmp_path_factory.mktemp("hsmc")
    # the runs the tests below read (every config's claims: `pfnav check harmonic_smc`, CI's second step)
    files = [f for f in _configs_for("harmonic_smc", CONFIGS) if f.stem in ("scenario", "monte_carlo")]
    # in this process, one after the other: a process that has started jax must not fork (pfnav/arrays.py)
    runs = [_run(path, out) for path in files]
    for run in runs:  # after all runs: static_radius, hard_scene_fine compare with other runs
        spec = load_spec(run.path)
        metrics = json.loads((run.run_dir / "metrics.json").read_text())
        run.claims = recheck_cross_run_claims(spec, metrics, None, run.run_dir, out) or run.claims
        run.figures = draw_figures(spec, run.run_dir, out)
    return {o.name.split("/")[-1]: o for o in runs}


def test_the_scenario_claims_pass_and_its_figures_are_drawn(outcomes):
    scenario = outcomes["scenario"]
    assert scenario.claims and not scenario.failed_claims
    assert {f"fig{k}.png" for k in range(4, 9)} <= {p.name for p in scenario.figures}


def test_reference_csv_is_what_the_law_computed(outcomes):
    """vd = min of the three profiles (eq 8) and s_t = vC - vd (eq 10) at every logged sample of the
    printed law; in the terminal mode vd is the braking reference sign(e) sqrt(2 a_T |e|)."""
    run = outcomes["scenario"].run_dir
    ref, series = read_csv(run / "reference.csv"), read_csv(run / "timeseries.csv")
    np.testing.assert_allclose(ref["t"], series["t"])
    law = ref["terminal"] == 0
    eq8 = np.minimum.reduce([ref["v_ramp"], ref["v_cruise"], ref["v_approach"]])
    np.testing.assert_allclose(ref["vd"][law], eq8[law])
    along = -(series["x"] * np.cos(series["phi"]) + series["y"] * np.sin(series["phi"]))
    terminal = ~law
    np.testing.assert_allclose(ref["vd"][terminal], np.sign(along[terminal]) * np.sqrt(0.2 * np.abs(along[terminal])),
                               atol=1e-12)
    assert np.all(ref["zeta"][terminal] < 0.5) and np.all(ref["zeta"][law] >= 0.5)
    np.testing.assert_allclose(ref["s_t"], series["vC"] - ref["vd"], atol=1e-12)
    np.testing.assert_allclose(ref["zeta"], np.hypot(series["x"], series["y"]), atol=1e-12)
    for name in ("obstacle1", "obstacle2"):
        np.testing.assert_allclose(ref[f"d_{name}"], ref[f"r_{name}"] - ref[f"radius_{name}"], atol=1e-12)


def test_phi_d_rate_has_no_finite_difference_spike(outcomes):
    """phi_d' is taken on the branch of the field at t: where phi_d jumps (a switching event) the logged
    rate stays of the order of the robot's turning, never jump / 2e-4 s (the old central difference gave
    -2606 rad/s). 10 rad/s: ten times the largest rate a robot at v0 = 1 m/s skirting a security circle of
    R = 1 m sees (v0 / R = 1 rad/s)."""
    ref = read_csv(outcomes["scenario"].run_dir / "reference.csv")
    law = ref["terminal"] == 0
    assert np.max(np.abs(ref["phi_d_rate"][law])) < 10.0
    assert outcomes["scenario"].metrics["sliding"]["events"] >= 3  # and the field does switch in this run


def test_the_controller_stops_the_robot_not_the_simulator(outcomes):
    """The scene runs without the stop rule: the robot sits at the goal, at rest, until t_final."""
    scene = yaml.safe_load((Path(__file__).parents[2] / "configs/harmonic_smc/_scene.yaml").read_text())
    assert scene["sim"]["stop_at_goal"] is False
    arrival = outcomes["scenario"].metrics["arrival"]
    assert arrival["time_at_goal"] >= 10.0 and arrival["final_speed"] < 0.01
    assert outcomes["scenario"].metrics["final_time"] == scene["sim"]["t_final"]


def test_monte_carlo_sweep_csv_has_reached_and_collided(outcomes):
    with open(outcomes["monte_carlo"].run_dir / "sweep.csv") as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == MONTE_CARLO_POINTS
    assert {"reached", "collided", "min_clearance", "obstacles[1].motion.heading", "obstacles[1].shape.shape.center[0]",
            "plant.mass"} <= set(rows[0])
    headings = [float(r["obstacles[1].motion.heading"]) for r in rows]
    assert len(set(headings)) == MONTE_CARLO_POINTS  # the scenes differ


def test_coarse_monte_carlo_step_agrees_with_the_scenario_step(tmp_path):
    """The Monte-Carlo integrates at 20 ms, the scenario at 10 ms: same route, arrival and clearance."""
    config = Path(__file__).parents[2] / "configs/harmonic_smc/scenario.yaml"
    fine = run_config(config, ["sim.t_final=25.0", "expect=[]", "figures=[]"], out=tmp_path / "fine",
                      progress=False, draw=False).metrics
    coarse = run_config(config, ["sim.t_final=25.0", "sim.dt=0.02", "expect=[]", "figures=[]"],
                        out=tmp_path / "coarse", progress=False, draw=False).metrics
    assert coarse["arrival"]["arrival_time"] == pytest.approx(fine["arrival"]["arrival_time"], abs=0.1)
    assert coarse["min_clearance"] == pytest.approx(fine["min_clearance"], abs=0.02)
    assert coarse["settling_time"] == pytest.approx(fine["settling_time"], abs=0.1)
    assert coarse["path_length"] == pytest.approx(fine["path_length"], rel=0.01)


def test_configs_share_the_scenario_term(configs):
    """The comparison configs repeat the scene's term; only the ablated field may differ."""
    base = yaml.safe_load((configs / "harmonic_smc" / "_scene.yaml").read_text())["controller"]
    for name, allowed in (("threat_no_field", {"obstacles"}), ("static_radius", {"collision_cone"}),
                          ("printed_law_at_goal", {"terminal"}), ("monte_carlo_blind", {"obstacles"}),
                          ("energy_balance", {"boundary_layer"})):
        other = yaml.safe_load((configs / "harmonic_smc" / f"{name}.yaml").read_text())["controller"]
        assert other["goal"] == base["goal"] and other["goal_tolerance"] == base["goal_tolerance"]
        a, b = base["terms"][0], other["terms"][0]
        assert {k: v for k, v in b.items() if k not in allowed} == {k: v for k, v in a.items() if k not in allowed}
        assert any(b.get(k) != a.get(k) for k in allowed), name
