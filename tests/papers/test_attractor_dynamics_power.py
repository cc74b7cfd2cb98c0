"""attractor_dynamics power tests: break one physical ingredient, and a `paper` claim must fail.

Each test names the ingredient it breaks and the claim that catches it. Grids are coarsened (5 mm, 512
headings) to keep them fast; the broken physics moves the counts by far more than that."""

import pytest

from tests.conftest import CONFIGS
from tests.power import failing_paper_claims

PAPER = CONFIGS / "attractor_dynamics"
COARSE = ["analysis.distances.step=0.005", "analysis.n_grid=512"]


def failing(config, overrides, tmp_path):
    return {c.claim for c in failing_paper_claims(PAPER / config, overrides, tmp_path)}


def test_literal_wrapped_forcelet_breaks_the_regimes(tmp_path):
    """Ingredient: eq 18 on the circle (periodic images). The literal wrapped forcelet adds a jump attractor
    at the back; caught by 'The counts from far to near are exactly 1+1, 2+2, 1+1' and the band counts."""
    claims = failing("fig5_nlad.yaml", [*COARSE, "analysis.heading.nlad.periodic=principal"], tmp_path)
    assert "The counts from far to near are exactly 1+1, 2+2, 1+1" in claims


def test_no_obstacle_forcelet_has_no_bifurcation(tmp_path):
    """Ingredient: the obstacle forcelet (beta1 -> 0). Caught by the 22.5-62.5 cm band (two attractors)."""
    claims = failing("fig5_nlad.yaml", [*COARSE, "analysis.heading.nlad.beta1=0"], tmp_path)
    assert "Fig 5, 22.5 to 62.5 cm: two attractors at every distance (min)" in claims


def test_reversed_target_term(tmp_path):
    """Ingredient: the sign of lambda_t (eq 22, the target attracts). Caught by the regime sequence."""
    claims = failing("fig5_nlad.yaml", [*COARSE, "analysis.heading.nlad.lambda_t=-1.0"], tmp_path)
    assert "The counts from far to near are exactly 1+1, 2+2, 1+1" in claims


@pytest.mark.parametrize("override", ["analysis.heading.nlad.beta2=0.4", "analysis.heading.nlad.beta1=77.37"])
def test_a_beta_off_by_a_factor(tmp_path, override):
    """Ingredient: the repulsion's size (beta2 x 2, or beta1 x 3): the far transition moves to 1.3 m or
    0.87 m. Caught by the band claims beyond 67.5 cm / 22.5-62.5 cm."""
    claims = failing("fig5_nlad.yaml", [*COARSE, override], tmp_path)
    assert any(c.startswith("Fig 5, 67.5 cm to 1.5 m") or c.startswith("Fig 5, 22.5 to 62.5 cm") for c in claims)


def test_narrow_cones_lose_the_back_attractor(tmp_path):
    """Ingredient: the sensor cone (eq 20's dtheta, 54 -> 36 deg). The back never turns attracting; caught
    by the 10-17.5 cm band (the 20 cm threshold itself is a check: the layout was selected)."""
    claims = failing("fig5_nlad.yaml", [*COARSE, "analysis.heading.nlad.sensors.dtheta_deg=36"], tmp_path)
    assert "Fig 5, 10 to 17.5 cm: one attractor at every distance (min)" in claims


def test_nlad_without_obstacle_term_does_not_get_around(tmp_path):
    """Ingredient: the obstacle forcelet in the time simulation (beta1 -> 0): nothing turns the heading off
    the pole, eq 24 slows the robot to a stop in front of it; caught by 'the NLAD robot goes around the
    obstacle to the target in every perturbed run'."""
    claims = failing("fig2_nlad.yaml", ["controller.terms[0].beta1=0", "sweep.random.n=2"], tmp_path)
    assert "Fig-2 scene: the NLAD robot goes around the obstacle to the target in every perturbed run" in claims


def test_pfm_sine_without_repulsion_collides(tmp_path):
    """Ingredient: Khatib's repulsive potential (eta -> 0) in eqs 15/27: caught by the no-collision rate."""
    overrides = ["controller.terms[0].eta=0", "controller.terms[2].eta=0", "sweep.random.n=2", "sim.t_final=10"]
    claims = failing("fig2_pfm_sine.yaml", overrides, tmp_path)
    assert any("keeps its rim more than 5 cm from the obstacle" in c for c in claims)


def test_pfm_bifurcation_without_repulsion(tmp_path):
    """Ingredient: Khatib's repulsion in the PFM heading field (eta -> 0): the count of Fig 3 is unchanged
    (eq 30 always has one attractor), but psi_F no longer turns away from the obstacle; caught by
    'Fig 3: at 10 cm the repulsion dominates, the attractor psi_F points away from the obstacle (pi)'."""
    claims = failing("fig3_pfm_linear.yaml", [*COARSE, "analysis.heading.pfm.eta=0"], tmp_path)
    assert any(c.startswith("Fig 3: at 10 cm the repulsion dominates") for c in claims)


def failing_checks(config, overrides, tmp_path):
    from pfnav.runner import reevaluate_claims, run_config

    outcome = run_config(PAPER / config, overrides, out=tmp_path, force=True, workers=1, progress=False, draw=False)
    reevaluate_claims(outcome, tmp_path)
    return {c.claim for c in outcome.claims if c.kind == "check" and not c.passed}


@pytest.mark.parametrize("ablation", ["unit_mass", "no_damping"])
def test_point_mass_ablations_miss_the_closed_form(tmp_path, ablation):
    """Ingredient: eq 9's mass and damping (declared ablations of point_mass_2d). The m = 2 kg well's
    undershoot exp(-pi zeta / sqrt(1 - zeta^2)) = 0.0432 becomes 0.163 (unit mass) or 1.0 (no damping)."""
    claims = failing_checks("point_mass_well.yaml", [f"plant.ablate=[{ablation}]"], tmp_path)
    assert any(c.startswith("Eqs 9-10 with m = 2") for c in claims)


@pytest.mark.parametrize("override", ["plant.ablate=[heading_clockwise]", "controller.terms[1].ablate=[no_damping]",
                                      "controller.terms[0].ablate=[force_direction_arctan]"])
def test_polar_form_breaks_with_a_heading_robot_ablation(tmp_path, override):
    """Ingredients: the turning sense, eq 27's damping, psi_F's quadrant. Eqs 26-27 on the heading robot
    then no longer follow the point mass of eqs 9-10 (run first, unablated)."""
    failing_checks("polar_point_mass.yaml", [], tmp_path)
    claims = failing_checks("polar_heading_robot.yaml", [override], tmp_path)
    assert any(c.startswith("Eqs 26-27 are eqs 9-10 in polar form") for c in claims)
