import dataclasses

import numpy as np
import pytest

from pfnav.control.base import World
from pfnav.control.heading_noise import HeadingNoiseSpec
from pfnav.control.nlad_heading import NLADHeadingSpec, NLADVelocitySpec
from pfnav.control.pfm_heading import PFMHeadingSpec, PFMSpeedSpec
from pfnav.heading.fields import khatib_fig2_forces, nlad_fig2_terms, pfm_fig2_terms
from pfnav.heading.parameters import FOUR_CONES_NLAD, PAPER_PFM
from pfnav.obstacles.motion import StaticSpec
from pfnav.obstacles.obstacle import Obstacle
from pfnav.obstacles.shapes import CircleSpec
from pfnav.plants.heading_robot import HeadingRobotSpec
from pfnav.spec.model import SimSpec

R_OBS = 0.1


def world(batch, goal=(1.5, 0.0), seed=0, indices=None, sim=None):
    plant = HeadingRobotSpec().build()
    pole = Obstacle("pole", CircleSpec(center=(0.0, 0.0), radius=R_OBS), StaticSpec())
    return World(plant=plant, goal=np.tile(goal, (batch, 1)), obstacles=[pole], seed=seed,
                 point_indices=indices, sim=sim)


def fig2_states(d, phi):
    x = -(d + 0.2 + R_OBS)
    return np.stack([x, 0 * x, phi, 0 * x], axis=1)


def test_heading_robot_kinematics():
    plant = HeadingRobotSpec().build()
    state = np.array([[0.0, 0.0, np.pi / 2, 2.0]])
    out = plant.derivative(0.0, state, np.array([[0.3, -1.0]]))
    np.testing.assert_allclose(out, [[0.0, 2.0, 0.3, -1.0]], atol=1e-15)
    np.testing.assert_allclose(plant.task_velocity(state), [[0.0, 2.0]], atol=1e-15)


def test_nlad_axis_term_is_eq18_at_the_sensor_axis():
    """Virtual obstacle on the sensor axis (eq 18): the pole 35 deg left of the heading is seen by the
    +36 deg sensor only (cone 9..63 deg) and pushes the heading right by lambda (-theta) exp(-theta^2/2s^2)."""
    spec = NLADHeadingSpec()
    term = spec.build([spec], world(1, goal=(0.0, -5.0)))
    bearing = np.deg2rad(35.0)
    centre = 1.0  # robot centre to pole centre
    state = np.array([[-centre * np.cos(bearing), -centre * np.sin(bearing), 0.0, 0.0]])  # heading 0
    psi_i, d_i = term.readings(0.0, state)
    seen = np.flatnonzero(np.isfinite(d_i[0]))
    assert seen.tolist() == [1]
    reading = centre - R_OBS - 0.2  # the pole's centre lies inside the cone: the ray through it, from the rim
    assert d_i[0, 1] == pytest.approx(reading, rel=1e-12)
    theta = np.deg2rad(36.0)
    lam = spec.beta1 * np.exp(-reading / spec.beta2)
    sigma = np.arctan(np.tan(np.deg2rad(27.0)) + 0.2 / (0.2 + reading))
    psi_t = np.arctan2(-5.0 - state[0, 1], -state[0, 0])
    expected = -spec.lambda_t * np.sin(0.0 - psi_t) + lam * (-theta) * np.exp(-theta**2 / (2 * sigma**2))
    assert term(0.0, state)[0, 0] == pytest.approx(expected, rel=1e-12)
    np.testing.assert_allclose(psi_i[0], np.deg2rad(np.arange(10) * 36.0))


def test_nlad_bearing_term_equals_the_fig2_field_at_the_current_heading():
    d = np.array([1.0, 0.6, 0.3, 0.15])
    phi = np.array([0.0, 0.2, -0.4, 0.1])  # pole inside the central cone
    four = {"angles_deg": (0.0, 90.0, 180.0, -90.0), "dtheta_deg": 88.75, "virtual_direction": "bearing"}
    spec = NLADHeadingSpec(sensors=four)  # the documented four-wide-cone alternative
    term = spec.build([spec] * 4, world(4, goal=(1.0, 0.0)))
    out = term(0.0, fig2_states(d, phi))
    # the Fig-2 snapshot field with the virtual obstacle and the target at 0 (bearing), evaluated at phi
    snapshot = dataclasses.replace(FOUR_CONES_NLAD, virtual_direction="bearing")
    expected = [nlad_fig2_terms(np.array([p]), dv, snapshot, R_OBS).total[0] for p, dv in zip(phi, d, strict=True)]
    np.testing.assert_allclose(out[:, 0], expected, rtol=1e-9, atol=1e-12)
    np.testing.assert_array_equal(out[:, 1], 0.0)


def test_nlad_velocity_relaxes_to_the_target_speed_in_free_space():
    spec = NLADVelocitySpec(c1=10.0, c2=260.0, psi_dot_max=0.5, v_max=0.3)
    term = spec.build([spec], world(1, goal=(0.0, 50.0)))
    state = np.array([[0.0, 40.0, np.pi, 0.1]])  # looking away from the pole, 10 m from the goal
    v_tar, v_obs, w = term.desired(0.0, state)
    assert v_tar[0] == pytest.approx(0.3) and w[0] < 1e-30
    assert term(0.0, state)[0, 1] == pytest.approx(-10.0 * (0.1 - 0.3))


@pytest.mark.parametrize("law", ["linear", "sine"])
def test_pfm_heading_matches_eq14_eq15_on_the_fig2_line(law):
    d = np.array([0.15, 0.3, 0.45, 1.0])
    spec = PFMHeadingSpec(law=law, k=1.0, xi=1.0, eta=0.02, d0=0.5)
    goal = (PAPER_PFM.target_gap - R_OBS, 0.0)  # robot-target distance d + target_gap, as on the Fig-2 line
    phi = np.array([0.3, -2.0, 1.0, 3.0])
    state = np.stack([-(d + R_OBS), 0 * d, phi, 0 * d], axis=1)  # PFM: d from the point robot
    out = spec.build([spec] * 4, world(4, goal=goal))(0.0, state)
    expected = [pfm_fig2_terms(np.array([p]), dv, PAPER_PFM, law).total[0] for p, dv in zip(phi, d, strict=True)]
    np.testing.assert_allclose(out[:, 0], expected, rtol=1e-7, atol=1e-9)
    speed = PFMSpeedSpec(kd=1.0).build([PFMSpeedSpec(kd=1.0)] * 4, world(4, goal=goal))(0.0, state)
    fa, fr = khatib_fig2_forces(d, PAPER_PFM)
    f = (fa + fr)[:, 0]
    np.testing.assert_allclose(speed[:, 1], f * np.cos(phi), rtol=1e-7)  # eq 27 with v = 0


def test_pfm_speed_brakes_but_never_reverses():
    """min_speed = 0: v' >= -v / brake_time, so v(t) >= 0 for the exact flow; above the limit eq 27 as is."""
    spec = PFMSpeedSpec(kd=1.0, eta=0.02, d0=0.5, robot_radius=0.2, min_speed=0.0, brake_time=0.05)  # 20 /s
    term = spec.build([spec] * 3, world(3))
    # facing away from the goal next to the pole (F points backwards): eq 27 asks for strong braking
    state = np.array([[-0.32, 0.0, 0.0, 1.0], [-0.32, 0.0, 0.0, 0.0], [-3.0, 0.0, 0.0, 0.5]])
    raw = PFMSpeedSpec(kd=1.0, eta=0.02, d0=0.5, robot_radius=0.2).build([spec] * 3, world(3))(0.0, state)[:, 1]
    out = term(0.0, state)[:, 1]
    assert raw[0] < -1.0 / 0.05 and out[0] == pytest.approx(-1.0 / 0.05)
    assert raw[1] < 0 and out[1] == 0.0
    assert out[2] == raw[2] > 0  # far from the pole, accelerating toward the goal: unchanged


def test_noise_is_deterministic_by_seed_and_point_index():
    sim = SimSpec(t_final=5.0, dt=0.01)
    spec = HeadingNoiseSpec(strength=0.01, hold=0.05)
    state = np.zeros((3, 4))
    a = spec.build([spec] * 3, world(3, seed=4, indices=[0, 1, 2], sim=sim))
    b = spec.build([spec] * 2, world(2, seed=4, indices=[2, 0], sim=sim))  # other batch composition
    c = spec.build([spec] * 3, world(3, seed=5, indices=[0, 1, 2], sim=sim))
    for t in (0.0, 0.031, 1.7, 4.99):
        np.testing.assert_array_equal(a(t, state)[[2, 0], 0], b(t, state[:2])[:, 0])
        assert not np.allclose(a(t, state)[:, 0], c(t, state)[:, 0])
    assert a.samples.std() == pytest.approx(np.sqrt(0.01 / 0.05), rel=0.15)
    np.testing.assert_array_equal(a(0.01, state), a(0.04, state))  # held for 0.05 s
