"""Plant dynamics against invariants and closed forms."""

import numpy as np

from pfnav.plants.point_mass_2d import PointMass2DSpec
from pfnav.plants.polar_arm import PolarArmSpec
from pfnav.sim.integrators import rk4_step


def test_polar_arm_free_motion_conserves_energy_and_angular_momentum():
    """With tau = F = 0 eq 20 is a free particle in polar coordinates: T and M r^2 theta' are invariants,
    and the gripper moves on a straight line at constant velocity."""
    plant = PolarArmSpec(mass=1.0).build([PolarArmSpec(mass=1.0), PolarArmSpec(mass=2.0)])
    state = np.array([[np.pi / 4, np.sqrt(8), 0.1, -0.2], [0.3, 1.5, -0.4, 0.5]])
    zero = np.zeros((2, 2))
    mass = np.array([1.0, 2.0])

    def invariants(s):
        energy = 0.5 * mass * (s[:, 3] ** 2 + s[:, 1] ** 2 * s[:, 2] ** 2)
        return energy, mass * s[:, 1] ** 2 * s[:, 2]

    start_position, start_velocity = plant.task_position(state), plant.task_velocity(state)
    energy0, momentum0 = invariants(state)
    dt, steps = 1e-3, 2000
    for k in range(steps):
        state = rk4_step(lambda t, s: plant.derivative(t, s, zero), k * dt, state, dt)
    energy, momentum = invariants(state)
    np.testing.assert_allclose(energy, energy0, rtol=1e-10)
    np.testing.assert_allclose(momentum, momentum0, rtol=1e-10)
    np.testing.assert_allclose(plant.task_position(state), start_position + steps * dt * start_velocity, atol=1e-9)


def test_polar_arm_jacobian_matches_finite_differences():
    plant = PolarArmSpec().build()
    state = np.array([[0.7, 2.0, 0.0, 0.0]])
    step = 1e-6
    columns = []
    for i in range(2):
        delta = np.zeros((1, 4))
        delta[0, i] = step
        columns.append((plant.task_position(state + delta) - plant.task_position(state - delta))[0] / (2 * step))
    np.testing.assert_allclose(plant.jacobian(state)[0], np.stack(columns, axis=1), atol=1e-8)
    np.testing.assert_allclose(plant.configuration_from_task(plant.task_position(state)), state[:, :2])


def test_damped_point_mass_velocity_decays_exponentially():
    plant = PointMass2DSpec(damping=0.5).build()
    state = np.array([[0.0, 0.0, 1.0, -2.0]])
    dt = 1e-3
    for k in range(1000):
        state = rk4_step(lambda t, s: plant.derivative(t, s, np.zeros((1, 2))), k * dt, state, dt)
    np.testing.assert_allclose(state[0, 2:], np.array([1.0, -2.0]) * np.exp(-0.5), rtol=1e-10)
