import numpy as np
import pytest

from pfnav.control.base import World
from pfnav.control.heading_noise import HeadingNoiseSpec
from pfnav.control.nlad_heading import NLADHeadingSpec, NLADVelocitySpec
from pfnav.control.pfm_heading import PFMHeadingSpec, PFMSpeedSpec
from pfnav.heading.fields import khatib_fig2_forces, nlad_fig2_terms, pfm_fig2_terms
from pfnav.heading.parameters import PAPER_NLAD, PAPER_PFM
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


def test_nlad_term_equals_the_fig2_field_at_the_current_heading():
    d = np.array([1.0, 0.6, 0.3, 0.15])
    phi = np.array([0.0, 0.2, -0.4, 0.1])  # pole inside the central cone
    term = NLADHeadingSpec().build([NLADHeadingSpec()] * 4, world(4, goal=(1.0, 0.0)))
    out = term(0.0, fig2_states(d, phi))
    # the Fig-2 snapshot field with the virtual obstacle and the target at 0 (bearing), evaluated at phi
    expected = [nlad_fig2_terms(np.array([p]), dv, PAPER_NLAD, R_OBS).total[0] for p, dv in zip(phi, d, strict=True)]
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
