"""tentacle power tests: break one physical ingredient and see a claim fail (issue 7 item 3, issue 13).

The controlled runs (tests 1-2) are overdamped and nearly kinematic, so their `paper` claims catch broken
CONTROL ingredients (gravity compensation, a gain, the repulsion); broken INERTIA ingredients (Coriolis and
centrifugal terms, the mass matrix) are caught by the passive-arm `check` claims of hanging_chain.yaml and
passive_energy.yaml (plant.ablation is the plant's power-test switch)."""

import pytest

from pfnav.runner import run_config
from tests.conftest import CONFIGS
from tests.power import failing_paper_claims

TENTACLE = CONFIGS / "tentacle"


def _failing_claims(config, overrides, out):
    outcome = run_config(config, overrides, out=out, force=True, workers=1, progress=False, draw=False)
    return {c.metric for c in outcome.claims if not c.passed}


def test_without_gravity_compensation_test_1_misses_the_target(tmp_path):
    """Breaks: the gravity compensation (first terms of eqs 16-17). Caught by: test1's paper claims
    arm.final_max_angle_error / arm.final_max_joint_to_target (the arm sags ~0.03 rad below p_T)."""
    failing = failing_paper_claims(TENTACLE / "test1.yaml",
                                   ["controller.terms=[{type: tentacle_shape_pd, name: shape}]"], tmp_path)
    assert {"arm.final_max_angle_error", "arm.final_max_joint_to_target"} <= {c.metric for c in failing}


@pytest.mark.parametrize("gain", ["k1", "k2"])
def test_a_pd_gain_at_zero_fails_test_1(tmp_path, gain):
    """Breaks: k1 (no pull to p_T: the arm stays where it is) or k2 (no damping: it oscillates about p_T)
    of eq 31. Caught by: test1's paper claim arm.final_max_angle_error."""
    failing = failing_paper_claims(TENTACLE / "test1.yaml", [f"controller.terms[1].{gain}=0"], tmp_path)
    assert "arm.final_max_angle_error" in {c.metric for c in failing}


def test_without_repulsion_test_2_collides(tmp_path):
    """Breaks: the repulsion (eta of eq 23 at ~0). Caught by: test2's paper claim arm.obstacle_min_distance
    (the free arm passes 7.8 mm from the point, inside the arm's radius)."""
    failing = failing_paper_claims(TENTACLE / "test2.yaml", ["controller.terms[2].eta=1e-9"], tmp_path)
    assert "arm.obstacle_min_distance" in {c.metric for c in failing}


def test_without_coriolis_terms_energy_is_not_conserved(tmp_path):
    """Breaks: the Coriolis and centrifugal terms c(p, p'). Caught by: passive_energy's check
    energy_relative_drift (measured 0.019 after 0.2 s, against <= 1e-6)."""
    failing = _failing_claims(TENTACLE / "passive_energy.yaml",
                              ["plant.ablation=no_velocity_terms", "sim.t_final=0.2"], tmp_path)
    assert "energy_relative_drift" in failing


@pytest.mark.parametrize("ablation", ["diagonal_mass", "mass_x10"])
def test_a_wrong_mass_matrix_changes_the_hanging_frequencies_and_the_energy(tmp_path, ablation):
    """Breaks: the mass matrix (off-diagonal coupling dropped, or M x 10). Caught by: hanging_chain's checks
    lowest_vs_continuum_relative and lowest_vs_linearised_relative (diagonal: the lowest frequency doubles;
    x10: it drops by sqrt(10)), and passive_energy's energy_relative_drift."""
    hanging = _failing_claims(TENTACLE / "hanging_chain.yaml", [f"plant.ablation={ablation}"], tmp_path / "h")
    assert {"lowest_vs_continuum_relative", "lowest_vs_linearised_relative"} <= hanging
    energy = _failing_claims(TENTACLE / "passive_energy.yaml", [f"plant.ablation={ablation}", "sim.t_final=0.2"],
                             tmp_path / "e")
    assert "energy_relative_drift" in energy
