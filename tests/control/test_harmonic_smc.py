"""harmonic_smc term: reference (eqs 7-8), sliding variables and switching law (eqs 10-13)."""

import numpy as np
import pytest

from pfnav.control.base import World
from pfnav.control.gradient_reference import desired_speed, safe_zone_radius, speed_profiles
from pfnav.control.harmonic_smc import HarmonicSMCSpec
from pfnav.obstacles.motion import LinearSpec
from pfnav.obstacles.obstacle import Obstacle
from pfnav.obstacles.shapes import CircleSpec
from pfnav.plants.unicycle_dynamic import UnicycleDynamicSpec


def _term(world_obstacles=(), **kwargs):
    plant = UnicycleDynamicSpec().build()
    spec = HarmonicSMCSpec(**kwargs)
    return spec.build([spec], World(plant=plant, goal=np.zeros((1, 2)), obstacles=list(world_obstacles)))


def test_speed_reference_eq8_and_safe_zone_eq27():
    assert safe_zone_radius(0.2, 1.0) == pytest.approx(2.5)
    ramp, cruise, approach = speed_profiles(3.0, np.array([10.0, 1.0]), 0.2, 1.0)
    np.testing.assert_allclose(ramp, 0.6)
    np.testing.assert_allclose(approach, [2.0, np.sqrt(0.4)])
    np.testing.assert_allclose(desired_speed(3.0, np.array([10.0, 1.0]), 0.2, 1.0), [0.6, 0.6])
    np.testing.assert_allclose(desired_speed(30.0, np.array([10.0, 1.0]), 0.2, 1.0), [1.0, np.sqrt(0.4)])
    zeta = np.array([2.4, 2.5, 2.6])
    np.testing.assert_allclose(desired_speed(100.0, zeta, 0.2, 1.0) < 1.0, [True, False, False])


def test_free_field_points_at_the_goal_and_signs_of_the_law():
    term = _term()
    # at (-4, 3), heading straight at the goal, at rest: phi_d = atan2(-3, 4); t = 2 -> vd = 0.4 > vC = 0.
    phi_goal = np.arctan2(-3.0, 4.0)
    state = np.array([[-4.0, 3.0, phi_goal, 0.0, 0.0]])
    out = term.evaluate(2.0, state)
    assert out["phi_d"][0] == pytest.approx(phi_goal)
    assert out["s_t"][0] == pytest.approx(-0.4)
    assert out["tau_t"][0] == 2.5 and out["tau_r"][0] == 0.0
    # too fast and turned left of phi_d: both controls brake / turn right (eqs 12-13).
    state = np.array([[-4.0, 3.0, phi_goal + 0.3, 0.9, 0.0]])
    out = term.evaluate(2.0, state)
    assert out["s_t"][0] == pytest.approx(0.5)
    assert out["s_r"][0] > 0
    np.testing.assert_allclose(term(2.0, state), [[-2.5, -10.0]])


def test_phi_e_rate_is_omega_minus_rate_of_phi_d():
    term = _term()
    state = np.array([[-4.0, 3.0, 0.0, 1.0, 0.3]])  # moving along +x: the goal direction turns
    out = term.evaluate(0.0, state)
    dt = 1e-5
    ahead = state.copy()
    ahead[0, 0] += dt
    rate = (term.evaluate(dt, ahead)["phi_d"][0] - out["phi_d"][0]) / dt
    assert out["phi_d_rate"][0] == pytest.approx(rate, rel=1e-4)
    assert out["s_r"][0] == pytest.approx(out["phi_e"][0] + 0.3 - rate, rel=1e-4)


def test_boundary_layer_saturates():
    term = _term(boundary_layer=0.1)
    state = np.array([[-4.0, 3.0, np.arctan2(-3.0, 4.0), 0.42, 0.0]])  # s_t = 0.02 at t = 2
    assert term.evaluate(2.0, state)["tau_t"][0] == pytest.approx(-2.5 * 0.2)


def test_collision_cone_raises_the_radius_of_an_approaching_obstacle():
    coming = Obstacle("o", CircleSpec(center=(-2.0, 3.0), radius=0.3), LinearSpec(velocity_xy=(-0.8, 0.05)))
    term = _term([coming])
    out = term.evaluate(0.0, np.array([[-6.0, 3.0, 0.0, 0.5, 0.0]]))
    assert out["V_r_o"][0] < 0 and out["radius_o"][0] > 1.0
    assert out["radius_o"][0] == pytest.approx(min(20.0, 1.0 + 2.0 / (4.0 * out["beta_o"][0])))
    static = _term([coming], collision_cone=False).evaluate(0.0, np.array([[-6.0, 3.0, 0.0, 0.5, 0.0]]))
    assert static["radius_o"][0] == 1.0


def test_unknown_obstacle_name_is_rejected():
    with pytest.raises(ValueError, match="unknown obstacles"):
        _term([], obstacles=["nope"])


def test_terminal_mode_brakes_along_the_line_to_the_goal():
    term = _term()
    # 0.3 m before the goal, heading at it: vd = sqrt(2 a_T e) with a_T = 0.1, phi_d = the goal direction
    ahead = term.evaluate(30.0, np.array([[-0.3, 0.0, 0.0, 0.2, 0.0]]))
    assert ahead["terminal"][0] == 1.0
    assert ahead["vd"][0] == pytest.approx(np.sqrt(2 * 0.1 * 0.3))
    assert ahead["phi_d"][0] == pytest.approx(0.0, abs=1e-12)
    # the goal 0.3 m behind: reverse (vd < 0) with the line's other direction as heading reference
    behind = term.evaluate(30.0, np.array([[0.3, 0.0, 0.1, 0.0, 0.0]]))
    assert behind["vd"][0] == pytest.approx(-np.sqrt(2 * 0.1 * 0.3 * np.cos(0.1)))
    assert behind["phi_d"][0] == pytest.approx(0.0, abs=1e-12)
    # within hold_radius: heading held (phi_e = 0, phi_d' = 0), so s_r = omega and s_t = vC - vd
    hold = term.evaluate(30.0, np.array([[0.004, 0.003, 1.0, 0.0, 0.2]]))
    assert hold["phi_e"][0] == 0.0 and hold["s_r"][0] == pytest.approx(0.2)
    # outside terminal_radius the printed law (eq 8) is untouched, and terminal: false never switches
    far = term.evaluate(30.0, np.array([[-0.8, 0.0, 0.0, 0.4, 0.0]]))
    assert far["terminal"][0] == 0.0 and far["vd"][0] == pytest.approx(np.sqrt(2 * 0.2 * 0.8))
    printed = _term(terminal=False).evaluate(30.0, np.array([[-0.3, 0.0, 0.0, 0.2, 0.0]]))
    assert printed["terminal"][0] == 0.0 and printed["vd"][0] == pytest.approx(np.sqrt(2 * 0.2 * 0.3))


def test_phi_d_rate_is_taken_on_the_branch_at_t_without_a_spike():
    """At t = 0 the obstacle's V_r changes sign (the robot passes abeam of it): R~ jumps from R to
    R + h/(r beta) across t, so a difference across the switch spikes, the branch-frozen one does not."""
    passing = Obstacle("o", CircleSpec(center=(-4.0, 1.5), radius=0.3), LinearSpec(velocity_xy=(0.0, 0.0)))
    term = _term([passing])
    state = np.array([[-4.0, -0.5, 0.0, 1.0, 0.0]])  # moving along +x, the obstacle straight abeam (V_r = 0)
    out = term.evaluate(0.0, state)
    eps = term.spec.fd_step
    position, velocity = state[:, :2], np.array([[1.0, 0.0]])
    shifted = np.stack([position - eps * velocity, position + eps * velocity])
    # each side on its own branch (what a plain central difference sees)
    E0, info0, _ = term.field((-eps,), shifted[:1], velocity[None])
    E1, info1, _ = term.field((eps,), shifted[1:], velocity[None])
    assert info0["radius"][0, 0, 0] > 1.0 and info1["radius"][0, 0, 0] == 1.0  # the switch lies within +-eps
    from pfnav.control.gradient_reference import desired_heading, wrap_angle

    across = wrap_angle(desired_heading(E1[0]) - desired_heading(E0[0]))[0] / (2 * eps)
    assert abs(across) > 100.0  # the spike a plain central difference would give
    assert abs(out["phi_d_rate"][0]) < 2.0  # of the order of v / r
    # and it is the rate of the branch at t (V_r = 0 counts as receding, R~ = R: the side t >= 0)
    after = term.evaluate(1e-3, state + [[1e-3, 0.0, 0.0, 0.0, 0.0]])
    assert out["phi_d_rate"][0] == pytest.approx((after["phi_d"][0] - out["phi_d"][0]) / 1e-3, rel=0.05, abs=0.02)
