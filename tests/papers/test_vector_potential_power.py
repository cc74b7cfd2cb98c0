"""vector_potential power tests (issue 7 item 3): each breaks one physical ingredient of a config and asserts
that at least one of its `paper` claims fails. Horizons are shortened where the claim that catches the
break is decided early (the landing on the rectangle happens within ~15 s)."""

import pytest

from tests.conftest import CONFIGS
from tests.power import failing_paper_claims

VP = CONFIGS / "vector_potential"


def _failing(tmp_path, name, overrides):
    return {c.claim for c in failing_paper_claims(VP / f"{name}.yaml", overrides, tmp_path)}


def test_dropping_the_lac_leaves_fig8_trapped(tmp_path):
    """Ingredient: the LAC (gain and u_g dominance to 0). Caught by: "Fig 8: u_g sweeps the gripper to the
    target" and "the LAC acts" — with PPC + clamp + damping alone the gripper stays on the top face."""
    failed = _failing(tmp_path, "ex2_full", ["controller.terms[2].gain=0", "controller.terms[2].dominate=0",
                                             "sim.t_final=50"])
    assert any("sweeps the gripper to the target" in c for c in failed), failed


def test_dropping_the_clamp_leaves_fig8_trapped(tmp_path):
    """Ingredient: the clamp of eq 7 (its a0 to 0). Caught by: "Fig 8: u_g sweeps the gripper to the
    target" — without the clamp the PPC holds the gripper beyond Gamma', where the LAC is zero."""
    failed = _failing(tmp_path, "ex2_full", ["controller.terms[3].a0=0", "sim.t_final=50"])
    assert any("sweeps the gripper to the target" in c for c in failed), failed


def test_zero_normal_damping_in_fig8_leaves_fig9_no_shakier(tmp_path):
    """Ingredient: the damping along the normal (section V's u_d, gain to 0) in Fig 8. Caught by: "Fig 9:
    ... visibly shakier than Fig 8's" (Fig 8's 2 cm clearance, which it also costs, is a finding: it holds at
    34/60 targets only) — undamped, Fig 8 is Fig 9 and the ratio is 1."""
    horizon = "sim.t_final=40"  # motion.jitter does not depend on the horizon once the arm rests
    _failing(tmp_path, "ex2_full", ["controller.terms[4].gain=0", horizon])
    failed = _failing(tmp_path, "ex2_no_damping", [horizon])
    assert any("visibly shakier" in c for c in failed), failed


def test_fig9_with_the_normal_damping_back_is_not_shakier(tmp_path):
    """Ingredient: Fig 9's removal of the normal damping (put back, Fig 9 is Fig 8 again). Caught by: "Fig 9:
    ... visibly shakier than Fig 8's (jitter > 1.25x)" — the claim that reads Fig 8's run."""
    import yaml

    horizon = "sim.t_final=40"  # both runs alike: Fig 8 reaches at ~29 s
    assert not _failing(tmp_path, "ex2_full", [horizon])
    terms = yaml.safe_load((VP / "ex2_full.yaml").read_text())["controller"]["terms"]
    damped = f"controller.terms={yaml.safe_dump(terms, default_flow_style=True, width=10**6).strip()}"
    failed = _failing(tmp_path, "ex2_no_damping", [horizon, damped])
    assert any("visibly shakier" in c for c in failed), failed


def test_a_weak_ppc_lets_fig7_through(tmp_path):
    """Ingredient: the PPC's static gain alpha_1'' (a0 off by a factor 1/4). Caught by: "Fig 7: the PPC
    prevents the gripper from colliding" — u_g's push into the top face (~0.34 N) beats 0.25 V2n."""
    failed = _failing(tmp_path, "ex2_ppc", ["controller.terms[1].a0=0.25", "sim.t_final=25"])
    assert any("prevents the gripper from colliding" in c for c in failed), failed


@pytest.mark.parametrize("side", ["upper"])
def test_a_flipped_position_ppc_lets_x_cross_zero(tmp_path, side):
    """Ingredient: the sign of the position PPC's e_n (eq 18 points to +x; flipped it points to -x and
    guards the wrong side). Caught by: "Fig 3.3: x >= 0 at all times"."""
    failed = _failing(tmp_path, "ex1_position_velocity", [f"constraints[0].side={side}"])
    assert any("x >= 0 at all times" in c for c in failed), failed


def test_a_position_ppc_gain_off_by_a_factor_lets_x_cross_zero(tmp_path):
    """Ingredient: the position PPC's gain k of eq 18 (2 -> 0.5, a factor 4). Caught by: "Fig 4: x >= 0 for
    every dx shown"."""
    failed = _failing(tmp_path, "ex1_position_dx", ["constraints[0].ppc.gain=0.5"])
    assert any("x >= 0 for every dx" in c for c in failed), failed


def test_a_velocity_ppc_gain_off_by_a_factor_lets_the_speed_through(tmp_path):
    """Ingredient: alpha_2 of eq 19 (1.12 -> 0.28, a factor 1/4). Caught by: "Fig 3.2: x' >= vc = -0.2 at
    all times"."""
    failed = _failing(tmp_path, "ex1_velocity", ["constraints[0].ppc.gain=0.28"])
    assert any("x' >= vc" in c for c in failed), failed
