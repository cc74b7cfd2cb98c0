"""harmonic_smc power tests: break one ingredient of the method and a `paper` claim of the scenario fails.

Every run is the scenario shortened to 30 s at a 20 ms step (the step the Monte-Carlo sweep uses, checked
against 10 ms in test_harmonic_smc.py); the baseline shows that the shortened scenario passes every paper
claim, so each failure below comes from the broken ingredient."""

import pytest

from tests.conftest import CONFIGS
from tests.power import failing_paper_claims

SCENARIO = CONFIGS / "harmonic_smc" / "scenario.yaml"
SHORT = ["sim.t_final=30.0", "sim.dt=0.02", "figures=[]"]
TERM = "controller.terms[0]"


def _failing(tmp_path, *overrides):
    return {c.metric for c in failing_paper_claims(SCENARIO, [*SHORT, *overrides], tmp_path)}


def _failing_any_kind(tmp_path, *overrides):
    """The failing claims of every kind (paper claims and physics checks)."""
    from pfnav.runner import run_config

    outcome = run_config(SCENARIO, [*SHORT, *overrides], out=tmp_path, force=True, workers=1, progress=False,
                         draw=False)
    return {c.metric for c in outcome.claims if c.kind in ("paper", "check") and not c.passed}


def test_baseline_short_scenario_passes_every_paper_claim(tmp_path):
    assert _failing(tmp_path) == set()


def test_no_collision_cone_growth_is_caught(tmp_path):
    """Ingredient: the collision-cone growth of the security radius (eqs 19-20), off (R~ = R).
    Caught by: Fig 7's radius of obstacle 1 rising above R, and R~ growing where the robot and an obstacle
    approach (checks: the scene's obstacle 1 does threaten)."""
    failing = _failing_any_kind(tmp_path, f"{TERM}.collision_cone=false")
    assert {"security_radius_max.obstacle1", "collision_cone.obstacle1.fraction_agree"} <= failing


def test_reversed_collision_cone_is_caught(tmp_path):
    """Ingredient: the direction of eq 19's test (V_r < 0), reversed. Caught by: the cone-branch check against
    the approach measured from the logged distances (Fig 7)."""
    assert "collision_cone.obstacle1.fraction_agree" in _failing_any_kind(tmp_path, f"{TERM}.ablate=[cone_reversed]")


def test_s_r_without_its_phi_d_rate_is_caught(tmp_path):
    """Ingredient: the -phi_d' of eq 11's phi_e', dropped in the controller. The analysis judges eq 11 itself:
    Fig 8's s_r steered to zero fails."""
    assert _failing(tmp_path, f"{TERM}.ablate=[no_phi_d_rate]") & {"sliding.s_r_median_abs",
                                                                     "sliding.reaching_unreturned"}


def test_field_without_the_obstacle_term_is_caught(tmp_path):
    """Ingredient: the obstacles' part of the field (eq 18), dropped (straight to the goal).
    Caught by: Figs 4/6 'the robot correctly avoids the obstacles' (collided)."""
    assert "collided" in _failing(tmp_path, f"{TERM}.obstacles=[]")


@pytest.mark.parametrize("gain", ["tau_r", "tau_t"])
def test_sliding_gain_near_zero_is_caught(tmp_path, gain):
    """Ingredient: the switching gain tau_r~ or tau_t~ of eqs 12-13, at 1e-3 of the paper's (a gain must be
    > 0 in the spec). Caught by: the heading/speed tracking claims (Fig 8) and reaching the goal (Fig 4)."""
    failing = _failing(tmp_path, f"{TERM}.{gain}=0.001")
    assert failing & {"reached", "arrival.arrival_time", "collided", "sliding.s_t_max_abs",
                      "sliding.s_t_fraction_within", "sliding.reaching_unreturned", "sliding.s_r_max_abs_final"}


def test_mass_off_by_a_factor_is_caught(tmp_path):
    """Ingredient: the plant within the bounds (4): m = 3 x 10 kg, so (tau_t~ - N_t+)/m = 0.067 m/s^2 < a0
    and the speed cannot follow vd. Caught by: Fig 8's s_t steered to zero."""
    assert _failing(tmp_path, "plant.mass=30.0") & {"sliding.s_t_max_abs", "sliding.s_t_fraction_within"}


def test_no_terminal_mode_is_caught(tmp_path):
    """Ingredient: the terminal mode that stops the robot (the printed law does not). Caught by: 'reaches the
    goal point in finite time and then it stops' (reached, arrival, final speed)."""
    assert _failing(tmp_path, f"{TERM}.terminal=false") & {"reached", "arrival.arrival_time", "arrival.final_speed"}


@pytest.mark.parametrize("variation", [
    ["plant.mass=9.0", "plant.inertia=11.0", "obstacles[1].motion.heading=0.8", "sim.stop_at_goal=true"],
    ["plant.mass=11.0", "plant.inertia=9.0", "obstacles[1].motion.heading=-0.7"],
])
def test_held_out_variations_are_stopped_at_the_goal_by_the_controller(tmp_path, variation):
    """m, J at other points of the bounds, another heading of obstacle 2, the stop rule on or off: the
    controller brings the robot to rest at the goal. (Collisions over the open scene are a rate, in
    monte_carlo.yaml: the first variation here, obstacle 2 at 46 deg running along the robot's detour,
    clips obstacle 2 by 0.12 m -- at 20 ms and 10 ms; 0.06 m clear at 5 ms.)"""
    failing = _failing(tmp_path, "sim.t_final=50.0", *variation)  # the scene's full horizon: detours take longer
    assert not failing & {"reached", "arrival.arrival_time", "arrival.final_speed", "arrival.final_turn_rate"}


FIELD_ABLATIONS = ["no_radius_gradient", "e2_sign", "rho1_fixed", "cone_reversed", "no_beta", "obstacle_sign"]


@pytest.mark.parametrize("ablation", FIELD_ABLATIONS)
def test_field_ablations_fail_a_theorems_check(ablation):
    """The field's ingredients (eqs 18-20, 26), each broken through the term's `ablate`: the theorems config
    (which evaluates the term's own field) fails its E-vs-gradient check (1e-5) or its rho1 check (1e-6).
    Runs the analysis' direct checks only (the gradient lines of Theorem 2 are slow)."""
    from pfnav.spec.load import load_spec

    spec = load_spec(CONFIGS / "harmonic_smc" / "theorems.yaml", [f"{TERM}.ablate=[{ablation}]"])
    analysis = spec.analysis
    law = analysis.law(spec)
    gradient = [analysis._gradient(c, law)["max_relative_error"] for c in analysis.cases if c.beta is not None]
    ratios = {c.name: analysis._far_side_zero(c, law)["ratio"] for c in analysis.cases}
    rho1_ok = all(r is not None and abs(r - 1) <= 1e-6 for n, r in ratios.items() if n.startswith(("static", "rbar")))
    assert max(gradient) > 1e-5 or not rho1_ok, (gradient, ratios)


def test_unablated_field_passes_the_theorems_direct_checks():
    from pfnav.spec.load import load_spec

    spec = load_spec(CONFIGS / "harmonic_smc" / "theorems.yaml")
    analysis, law = spec.analysis, spec.analysis.law(spec)
    assert law.radius_gradient and law.speed_floor == 0.05
    assert max(analysis._gradient(c, law)["max_relative_error"] for c in analysis.cases if c.beta) <= 1e-5
    assert all(abs(analysis._far_side_zero(c, law)["ratio"] - 1) <= 1e-6 for c in analysis.cases if c.beta is None)
