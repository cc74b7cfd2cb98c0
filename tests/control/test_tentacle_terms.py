"""Tentacle control terms: shapes, signs, the target readings, gradients of the potentials."""

import math

import numpy as np
import pytest

from pfnav.control.base import World
from pfnav.control.tentacle import (
    TentacleGravityCompensationSpec,
    TentacleRepulsionSpec,
    TentacleShapePDSpec,
    repulsive_force,
)
from pfnav.plants.tentacle_arm import TentacleArmSpec


def _world(n=4, batch=2, **arm):
    spec = TentacleArmSpec(segments=n, **arm)
    return World(plant=spec.build([spec] * batch), goal=np.zeros((batch, 3)))


def test_shape_pd_is_minus_the_gradient_of_the_discretised_eq_15_minus_damping():
    world = _world(n=4)
    arm = world.plant
    spec = TentacleShapePDSpec()
    term = spec.build([spec, spec], world)
    target = spec.target_angles(arm)
    np.testing.assert_allclose(target[:4], math.pi / 4 * arm.s_mid)  # eq 27 at the segment midpoints
    np.testing.assert_allclose(target[4:], target[:4])
    rng = np.random.default_rng(1)
    state = rng.uniform(-1, 1, (2, 16))
    force = term(0.0, state)
    assert force.shape == (2, 8)

    def potential(p):  # Pi_att = k1/2 int ((theta - theta_T)^2 + (q - q_T)^2) ds, midpoint rule
        return 0.5 * 12.5 * arm.h * np.sum((p[:, :8] - target) ** 2, axis=1)

    eps = 1e-6
    gradient = np.stack([(potential(state + eps * np.eye(16)[j]) - potential(state - eps * np.eye(16)[j])) / (2 * eps)
                         for j in range(8)], axis=1)
    np.testing.assert_allclose(force, -gradient - 1.58 * arm.h * state[:, 8:], atol=1e-8)
    at_target = np.concatenate([np.tile(target, (2, 1)), np.zeros((2, 8))], axis=1)
    np.testing.assert_allclose(term(0.0, at_target), 0.0, atol=1e-15)


def test_constant_target_reading_of_eq_28():
    world = _world(n=8)
    spec = TentacleShapePDSpec(target="constant")
    np.testing.assert_allclose(spec.target_angles(world.plant), math.pi / 4)


def test_gravity_compensation_cancels_gravity():
    world = _world()
    term = TentacleGravityCompensationSpec().build(None, world)
    state = np.random.default_rng(2).uniform(-1, 1, (2, 16))
    state[:, 8:] = 0.0
    np.testing.assert_allclose(world.plant.accelerations(state, term(0.0, state)), 0.0, atol=1e-9)
    assert np.all(term(0.0, np.zeros((2, 16)))[:, 4:] > 0)  # holding a horizontal arm up: positive q-torques


def test_gravity_compensation_is_the_gradient_of_eq_12_by_quadrature():
    """The compensation's closed form against eq 12 itself: E_pot = rho g int_0^l int_0^s sin q ds' ds,
    both integrals by fine midpoint sums of the piecewise-constant q, differentiated numerically."""
    world = _world(n=5, batch=1)
    arm = world.plant
    term = TentacleGravityCompensationSpec().build(None, world)
    rng = np.random.default_rng(7)
    state = np.concatenate([rng.uniform(-1, 1, 10), np.zeros(10)])[None]
    fine = (np.arange(4000) + 0.5) * arm.length / 4000

    def eq_12(p):
        q = p[5:10][np.minimum((fine / arm.h).astype(int), 4)]  # q(s) on the fine grid
        z = np.cumsum(np.sin(q)) * (fine[1] - fine[0])  # z(s) = int_0^s sin q ds'
        return arm.density * arm.gravity * np.sum(z) * (fine[1] - fine[0])

    eps = 1e-6
    gradient = [(eq_12(state[0] + eps * e) - eq_12(state[0] - eps * e)) / (2 * eps) for e in np.eye(20)[:10]]
    np.testing.assert_allclose(term(0.0, state)[0], gradient, rtol=2e-3, atol=1e-9)


def test_gravity_compensation_does_not_see_the_plants_ablations():
    """Built from eq 12 with the nominal parameters: on an arm whose gravity or masses are not eq 12's it
    leaves a residual torque (what makes test 1's target claims see those ablations)."""
    state = np.concatenate([np.full(8, 0.3), np.zeros(8)])[None]
    for ablate in (["gravity_sign"], ["point_masses"], ["mirrored_q"], ["mass_error"]):
        world = _world(n=4, batch=1, ablate=ablate)
        term = TentacleGravityCompensationSpec().build(None, world)
        residual = world.plant.gravity_torque(state) - term(0.0, state)
        assert np.abs(residual).max() > 1e-3 * np.abs(term(0.0, state)).max(), ablate
    world = _world(n=4, batch=1)
    np.testing.assert_allclose(TentacleGravityCompensationSpec(ablate=["sign"]).build(None, world)(0.0, state),
                               -world.plant.gravity_torque(state), rtol=1e-14)
    np.testing.assert_array_equal(TentacleGravityCompensationSpec(ablate=["omitted"]).build(None, world)(0.0, state),
                                  0.0)


def test_pd_and_repulsion_ablations_flip_or_drop_their_factor():
    world = _world(n=4, batch=1)
    state = np.random.default_rng(3).uniform(-0.3, 0.3, (1, 16))
    pd = {a: TentacleShapePDSpec(ablate=a).build(None, world)(0.0, state) for a in
          ((), ("proportional",), ("derivative",), ("proportional_sign",), ("derivative_sign",))}
    proportional, derivative = pd[("derivative",)], pd[("proportional",)]
    np.testing.assert_allclose(proportional + derivative, pd[()], atol=1e-15)
    np.testing.assert_allclose(pd[("proportional_sign",)], derivative - proportional, atol=1e-15)
    np.testing.assert_allclose(pd[("derivative_sign",)], proportional - derivative, atol=1e-15)
    near = dict(point=(0.03, 0.35, 0.0), eta=0.02, d0=0.1)
    straight = np.zeros((1, 16))  # segments 1-3 within d0 of the point
    rep = {a: TentacleRepulsionSpec(**near, ablate=a).build(None, world)(0.0, straight) for a in
           ((), ("sign",), ("omitted",), ("gradient_factor",))}
    assert np.abs(rep[()]).max() > 0
    np.testing.assert_allclose(rep[("sign",)], -rep[()], atol=1e-15)
    np.testing.assert_array_equal(rep[("omitted",)], 0.0)
    ratio = np.abs(rep[("gradient_factor",)]).max() / np.abs(rep[()]).max()
    assert 0.01**2 < ratio < 0.1**2  # the 1/d^2 dropped, for d between 0.01 and 0.1


def test_repulsive_force_is_minus_the_gradient_of_eq_23_and_vanishes_beyond_d0():
    eta, d0, obstacle = 0.02, 0.1, np.array([0.1, 0.7, 0.1])
    points = obstacle + np.array([[0.03, 0.0, 0.0], [0.0, -0.05, 0.02], [0.2, 0.0, 0.0]])

    def potential(x):
        d = np.linalg.norm(x - obstacle, axis=-1)
        return np.where(d <= d0, 0.5 * eta * (1 / d - 1 / d0) ** 2, 0.0)

    eps = 1e-7
    gradient = np.stack([(potential(points + eps * e) - potential(points - eps * e)) / (2 * eps) for e in np.eye(3)],
                        axis=1)
    np.testing.assert_allclose(repulsive_force(points, obstacle, eta, d0), -gradient, rtol=1e-6, atol=1e-9)
    np.testing.assert_array_equal(repulsive_force(points, obstacle, eta, d0)[2], 0.0)
    # points away from the obstacle
    assert np.all(np.sum(repulsive_force(points[:2], obstacle, eta, d0) * (points[:2] - obstacle), axis=1) > 0)


def test_repulsion_acts_on_every_point_of_the_arm_through_its_jacobian():
    """An obstacle near the arm's MIDDLE (not the tip) gives a generalized force; it is minus the gradient
    of the integrated potential int Pi_rep ds (midpoint rule of the term's points)."""
    world = _world(n=4, batch=1)
    arm = world.plant
    spec = TentacleRepulsionSpec(point=(0.03, 0.35, 0.0), eta=0.02, d0=0.1, points_per_segment=8)
    term = spec.build(None, world)
    state = np.zeros((1, 16))
    force = term(0.0, state)
    assert force.shape == (1, 8)
    assert np.linalg.norm(force) > 0
    # points of segments 2-3 (y in 0.26-0.44) lie within d0: segments 1-3 are pushed toward -x (theta < 0),
    # away from x = 0.03; segment 4 (y >= 0.6) moves none of them
    assert np.all(force[0, :3] < 0)
    assert force[0, 3] == 0.0

    def potential(p):
        d = np.linalg.norm(arm.points(p, term.s) - np.array(spec.point), axis=-1)
        return term.weight * np.sum(np.where(d <= spec.d0, 0.5 * spec.eta * (1 / d - 1 / spec.d0) ** 2, 0.0), axis=1)

    eps = 1e-7
    state = np.random.default_rng(4).uniform(-0.05, 0.05, (1, 16))
    gradient = np.array([(potential(state + eps * e) - potential(state - eps * e))[0] / (2 * eps)
                         for e in np.eye(16)[:8]])
    np.testing.assert_allclose(term(0.0, state)[0], -gradient, rtol=1e-5, atol=1e-9)


def test_tip_only_repulsion_ignores_an_obstacle_near_the_middle():
    world = _world(n=4, batch=1)
    state = np.zeros((1, 16))
    near_middle = dict(point=(0.03, 0.35, 0.0), eta=0.02, d0=0.1)
    assert np.linalg.norm(TentacleRepulsionSpec(**near_middle, acts_on="arm").build(None, world)(0.0, state)) > 0
    np.testing.assert_array_equal(TentacleRepulsionSpec(**near_middle, acts_on="tip").build(None, world)(0.0, state),
                                  0.0)
    near_tip = dict(point=(0.03, 0.8, 0.0), eta=0.02, d0=0.1)
    tip = TentacleRepulsionSpec(**near_tip, acts_on="tip").build(None, world)(0.0, state)
    assert np.all(tip[0, :4] < 0)  # every theta_k moves the tip: all pushed toward -x


@pytest.mark.parametrize("ablate", [(), ("mirrored_theta",), ("mirrored_q",)])
def test_every_term_has_its_exact_state_jacobian(ablate):
    """state_jacobian (used by the implicit solver) against central differences, near the obstacle point,
    also on a mirrored arm and for the terms' ablations."""
    world = _world(n=8, batch=1, ablate=ablate)
    rng = np.random.default_rng(4)
    point = (0.095, 0.785, 0.085) if not ablate else tuple(world.plant.points(
        np.concatenate([np.full(16, 0.12), np.zeros(16)])[None], np.array([0.8]))[0, 0])
    specs = [TentacleGravityCompensationSpec(), TentacleGravityCompensationSpec(ablate=["sign"]),
             TentacleShapePDSpec(), TentacleShapePDSpec(ablate=["derivative_sign", "proportional"]),
             TentacleRepulsionSpec(point=point, eta=0.02, d0=0.1),
             TentacleRepulsionSpec(point=point, eta=0.02, d0=0.1, ablate=["gradient_factor"])]
    for spec in specs:
        term = spec.build([spec], world)
        for _ in range(3):  # tip near the point: the repulsion acts on part of the arm
            state = np.concatenate([0.12 + 0.05 * rng.normal(size=16), 0.3 * rng.normal(size=16)])[None]
            exact = term.state_jacobian(0.0, state)
            eps = 1e-7
            numeric = np.stack([(term(0.0, state + eps * np.eye(32)[j]) - term(0.0, state - eps * np.eye(32)[j]))
                                / (2 * eps) for j in range(32)], axis=2)
            scale = max(np.abs(numeric).max(), 1e-12)
            np.testing.assert_allclose(exact, numeric, atol=1e-6 * scale)
        if isinstance(spec, TentacleRepulsionSpec):
            assert np.abs(numeric).max() > (1e-3 if spec.ablate else 1.0)  # the repulsion did act


def test_the_system_jacobian_differentiates_a_term_without_state_jacobian_numerically(monkeypatch):
    """System.jacobian: exact term Jacobians, or (a term without one) central differences: same result."""
    from pfnav.control.tentacle import Repulsion
    from pfnav.sim.system import build_system
    from pfnav.spec.load import load_spec
    from tests.conftest import CONFIGS

    spec = load_spec(CONFIGS / "tentacle" / "test2.yaml", [])
    state = np.concatenate([np.full(8, 0.12), np.full(8, 0.1)])[None]  # the tip near the obstacle point
    exact = build_system([spec]).jacobian(0.0, state)
    monkeypatch.delattr(Repulsion, "state_jacobian")
    numeric = build_system([spec]).jacobian(0.0, state)
    np.testing.assert_allclose(numeric, exact, atol=1e-6 * np.abs(exact).max())
