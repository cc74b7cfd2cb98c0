"""tentacle: every config's claims hold on freshly computed data, every figure is drawn, and the derived
files (arm.csv, shapes.csv, accelerations.csv) agree with the logged states.

The test-2 sweeps (test2_sweep*.yaml, test2_eta*.yaml: 48 runs up to N = 32) are left to `pfnav check tentacle`
(their cost would exceed this file's budget); one sweep point per file runs here through the same
point_metrics path."""

import numpy as np
import pytest

from pfnav.output import read_csv
from pfnav.runner import run_config
from tests.conftest import CONFIGS


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    from pfnav.cli import _configs_for
    from tests.conftest import CONFIGS

    out = tmp_path_factory.mktemp("tentacle")
    # the runs the tests below read (every config's claims: `pfnav check tentacle`, CI's second step)
    configs = [f for f in _configs_for("tentacle", CONFIGS) if f.stem in ("test1", "test2")]
    runs = [run_config(f, out=out, workers=1, progress=False) for f in configs]
    return {o.name.split("/")[-1]: o for o in runs}


def test_the_runs_claims_pass_and_their_figures_are_drawn(outcomes):
    assert not [(name, c.claim, c.measured) for name, o in outcomes.items() for c in o.failed_claims]
    drawn = {p.name for o in outcomes.values() for p in o.figures}
    assert {f"fig{k}.png" for k in range(1, 7)} <= drawn


def test_whole_arm_error_is_eq_32_from_the_logged_states(outcomes):
    run = outcomes["test1"].run_dir
    series, arm = read_csv(run / "timeseries.csv"), read_csv(run / "arm.csv")
    h = 0.2
    s = (np.arange(4) + 0.5) * h
    e = sum(h * (series[f"theta_{k + 1}"] - np.pi / 4 * s[k] + series[f"q_{k + 1}"] - np.pi / 4 * s[k])
            for k in range(4))
    np.testing.assert_allclose(arm["e"], e, atol=1e-12)
    np.testing.assert_allclose(arm["e"][0], -2 * np.pi / 4 * 0.8**2 / 2, rtol=1e-12)  # -2 int (pi/4) s ds
    e_dot = sum(h * (series[f"theta_dot_{k + 1}"] + series[f"q_dot_{k + 1}"]) for k in range(4))
    np.testing.assert_allclose(arm["e_dot"], e_dot, atol=1e-12)


def test_accelerations_agree_with_the_logged_velocities(outcomes):
    run = outcomes["test2"].run_dir
    series, acc = read_csv(run / "timeseries.csv"), read_csv(run / "accelerations.csv")
    t = series["t"]
    late = t > 0.05  # past the stiff start, where the 2 ms samples resolve the motion
    for name in ("theta_dot_4", "q_dot_2"):
        numeric = np.gradient(series[name], t)
        exact = acc[name.replace("_dot_", "_ddot_")]
        scale = np.max(np.abs(exact[late]))
        assert np.max(np.abs(numeric[late][1:-1] - exact[late][1:-1])) < 0.05 * scale


def test_shapes_start_on_the_y_axis_and_end_on_the_target(outcomes):
    run = outcomes["test2"].run_dir
    shapes, target = read_csv(run / "shapes.csv"), read_csv(run / "target_shape.csv")
    first = shapes["t"] == 0.0
    np.testing.assert_allclose(shapes["y"][first], [0.0, 0.2, 0.4, 0.6, 0.8], atol=1e-15)
    np.testing.assert_allclose(shapes["x"][first], 0.0, atol=1e-15)
    last = shapes["t"] == shapes["t"].max()
    np.testing.assert_allclose(np.c_[shapes["x"][last], shapes["y"][last], shapes["z"][last]],
                               np.c_[target["x"], target["y"], target["z"]], atol=1e-6)


def test_the_repulsion_changes_the_motion(outcomes):
    """Test 2's arm passes the obstacle point farther than test 1's free arm and ends on the same shape."""
    free, avoided = outcomes["test1"].metrics["arm"], outcomes["test2"].metrics["arm"]
    assert avoided["obstacle_min_distance"] > 4 * free["obstacle_min_distance"]
    assert free["target_shape_obstacle_distance"] > 0.1  # the target lies beyond d0: p_T is the equilibrium


def test_lsoda_agrees_with_fine_fixed_step_rk4():
    """The configs' stiff integrator (LSODA) against RK4 at dt = 2e-4 (below its stability limit ~3e-4)."""
    from pfnav.sim.simulate import simulate
    from pfnav.sim.system import build_system
    from pfnav.spec.load import load_spec
    from tests.conftest import CONFIGS

    path = CONFIGS / "tentacle" / "test1.yaml"
    results = []
    for extra in ([], ["sim.integrator=rk4", "sim.dt=2e-4"]):
        spec = load_spec(path, ["sim.t_final=0.2", *extra])
        results.append(simulate(build_system([spec]), spec.sim))
    lsoda, rk4 = results
    assert lsoda.task_position.shape == rk4.task_position.shape
    np.testing.assert_allclose(lsoda.task_position, rk4.task_position, atol=1e-7)
    np.testing.assert_allclose(lsoda.states, rk4.states, atol=1e-3)


def test_a_tentacle_term_on_another_plant_is_one_spec_error(write_yaml, tmp_path):
    from pfnav.runner import validate_config
    from pfnav.spec.errors import SpecError

    path = write_yaml("bad.yaml", "name: bad\nplant: {type: point_mass_2d}\n"
                      "controller: {terms: [{type: tentacle_shape_pd, name: shape}]}\n"
                      "analysis: {type: tentacle_motion}\n")
    with pytest.raises(SpecError, match="acts on a tentacle_arm plant"):
        run_config(path, out=tmp_path / "out", progress=False, draw=False)
    with pytest.raises(SpecError, match="bad.yaml: the spec cannot be built: tentacle_shape_pd acts on a tentacle_arm"):
        validate_config(path)  # `pfnav validate` says so too, without running


def test_an_unstable_fixed_step_is_reported_failed_with_the_reason(tmp_path):
    """RK4 at dt = 5e-4 is beyond the stiff arm's stability limit (~3e-4): the state stays finite (angles
    grow to O(10) rad) but the step-doubling check fails the run; the claims then fail too."""
    outcome = run_config(CONFIGS / "tentacle" / "test2.yaml",
                         ["sim.integrator=rk4", "sim.dt=5e-4", "sim.record_dt=5e-4", "sim.t_final=0.1"],
                         out=tmp_path, progress=False, draw=False)
    assert outcome.metrics["status"] == "failed"
    assert "does not resolve the dynamics" in outcome.metrics["error"]
    assert outcome.metrics["final_time"] < 0.05
    assert outcome.failed_claims


def test_the_analytic_jacobian_leaves_the_motion_unchanged(monkeypatch):
    """LSODA with the analytic Jacobian (jac=) against LSODA's own finite-difference Jacobian: the Jacobian
    only steers the Newton iterations, so the motion agrees to the tolerances."""
    from pfnav.sim.simulate import simulate
    from pfnav.sim.system import System, build_system
    from pfnav.spec.load import load_spec

    spec = load_spec(CONFIGS / "tentacle" / "test2.yaml", ["sim.t_final=0.3"])
    exact = simulate(build_system([spec]), spec.sim)
    monkeypatch.setattr(System, "has_jacobian", property(lambda self: False))
    numeric = simulate(build_system([spec]), spec.sim)
    assert exact.status == numeric.status == ["ok"]
    np.testing.assert_allclose(exact.task_position, numeric.task_position, atol=1e-7)


@pytest.mark.slow  # 5-9 min of LSODA at N = 32 on this machine: `make test-all`
def test_the_passive_checks_hold_at_n_32(tmp_path):
    """The held-out runs: hanging_chain and passive_energy with --set plant.segments=32."""
    for name in ("hanging_chain", "passive_energy"):
        outcome = run_config(CONFIGS / "tentacle" / f"{name}.yaml", ["plant.segments=32"], out=tmp_path,
                             progress=False, draw=False)
        assert outcome.metrics["segments"] == 32
        assert not outcome.failed_claims, [(c.claim, c.measured) for c in outcome.failed_claims]
    metrics = outcome.metrics
    assert metrics["energy_relative_drift"] < 1e-6


def test_a_sweep_point_gets_the_whole_arm_metrics(tmp_path):
    """A sweep point of test 2 gets tentacle_motion's whole-arm metrics (arm.*): a 1-point sweep at
    test2.yaml's obstacle point (x only set; y, z as test2.yaml's)."""
    outcome = run_config(CONFIGS / "tentacle" / "test2_sweep.yaml",
                         ["sweep.grid={}", "sweep.zip={'controller.terms[2].point[0]': [0.095]}", "sim.t_final=0.2"],
                         out=tmp_path, progress=False)
    (point,) = outcome.points
    assert point["status"] == "ok"
    assert point["arm"]["obstacle_min_distance"] > 0.025
    np.testing.assert_allclose(point["arm"]["target_shape_obstacle_distance"], 0.2028, atol=1e-4)
    header = (outcome.run_dir / "sweep.csv").read_text().splitlines()[0]
    assert "arm.obstacle_min_distance" in header
    assert [p.name for p in outcome.figures] == ["fig4_sweep.png"]


def test_the_analysis_references_are_the_papers_equations():
    """Gamma_T (eq 24 summed), the rods' M (finite differences of eq 24's rods) and the barrier integral
    B(d) against the plant's intact kinematics, its mass matrix and a fine quadrature."""
    from pfnav.analysis.tentacle import barrier_integral, eq24_joints, rods_mass_matrix
    from pfnav.plants.tentacle_arm import TentacleArmSpec

    arm = TentacleArmSpec(segments=6).build()
    angles = np.random.default_rng(5).uniform(-1, 1, 12)
    state = np.concatenate([angles, np.zeros(12)])[None]
    np.testing.assert_allclose(eq24_joints(angles, arm.length), arm.joints(state)[0], atol=1e-15)
    np.testing.assert_allclose(rods_mass_matrix(angles, arm.length, arm.density), arm.mass_matrix(state)[0],
                               atol=1e-10)
    x = np.linspace(0.025, 0.1, 200001)
    quadrature = np.sum(((1 / x - 1 / 0.1) ** 2)[:-1] + ((1 / x - 1 / 0.1) ** 2)[1:]) / 2 * (x[1] - x[0])
    np.testing.assert_allclose(barrier_integral(0.025, 0.1), quadrature, rtol=1e-8)
    assert barrier_integral(0.2, 0.1) == 0.0
