"""The dynamic unicycle (harmonic_smc eqs 1-3) against closed forms."""

import numpy as np

from pfnav.plants.unicycle_dynamic import UnicycleDynamicSpec
from pfnav.sim.integrators import rk4_step


def _run(plant, state, control, t_final, dt=1e-3):
    steps = int(round(t_final / dt))
    for k in range(steps):
        state = rk4_step(lambda t, s: plant.derivative(t, s, control), k * dt, state, dt)
    return state


def test_constant_torque_with_constant_disturbance_gives_linear_speed():
    """tau_t = m vC' + N_t with N_t = const (frequency 0, phase pi/2): vC = (tau - N)/m t; straight line."""
    specs = [UnicycleDynamicSpec(mass=m, Nt_amplitude=0.5, Nt_frequency=0.0, Nt_phase=np.pi / 2) for m in (9.0, 11.0)]
    plant = specs[0].build(specs)
    state = np.zeros((2, 5))
    control = np.array([[2.5, 0.0], [2.5, 0.0]])
    end = _run(plant, state, control, 2.0)
    mass = np.array([9.0, 11.0])
    np.testing.assert_allclose(end[:, 3], (2.5 - 0.5) / mass * 2.0, rtol=1e-10)
    np.testing.assert_allclose(end[:, 0], 0.5 * (2.5 - 0.5) / mass * 4.0, rtol=1e-9)
    np.testing.assert_allclose(end[:, 1], 0.0, atol=1e-12)


def test_sinusoidal_disturbance_and_turning():
    """omega' = (tau_r - 0.5 sin(w t))/J: omega(t) = (tau_r t - 0.5 (1 - cos w t)/w)/J; with vC = 0 the
    robot turns on the spot."""
    spec = UnicycleDynamicSpec(inertia=9.0, Nr_amplitude=0.5, Nr_frequency=2.0)
    plant = spec.build()
    end = _run(plant, np.zeros((1, 5)), np.array([[0.0, 1.0]]), 1.5)
    t, w = 1.5, 2.0
    np.testing.assert_allclose(end[0, 4], (1.0 * t - 0.5 * (1 - np.cos(w * t)) / w) / 9.0, rtol=1e-9)
    np.testing.assert_allclose(end[0, 2], (0.5 * t**2 - 0.5 * (t - np.sin(w * t) / w) / w) / 9.0, rtol=1e-8)
    np.testing.assert_allclose(end[0, :2], 0.0, atol=1e-12)


def test_kinematics_follow_heading():
    plant = UnicycleDynamicSpec().build()
    state = np.array([[1.0, 2.0, np.pi / 3, 0.7, 0.0]])
    d = plant.derivative(0.0, state, np.zeros((1, 2)))
    np.testing.assert_allclose(d[0, :3], [0.7 * np.cos(np.pi / 3), 0.7 * np.sin(np.pi / 3), 0.0])
    np.testing.assert_allclose(plant.task_velocity(state)[0], d[0, :2])
