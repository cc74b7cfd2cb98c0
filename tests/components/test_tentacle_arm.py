"""The tentacle arm's Lagrangian dynamics against invariants, finite differences and its own limit in N."""

import numpy as np
import pytest

from pfnav.plants.tentacle_arm import TentacleArmSpec
from pfnav.sim.integrators import rk4_step

RNG = np.random.default_rng(3)


def _arm(n):
    return TentacleArmSpec(segments=n).build()


def _state(n, batch=3, spread=1.0, speed=2.0):
    return np.concatenate([RNG.uniform(-spread, spread, (batch, 2 * n)), RNG.uniform(-speed, speed, (batch, 2 * n))],
                          axis=1)


def _fd(f, x, cols, eps=1e-6):
    """Central differences of the batched scalar f with respect to x[:, cols], (B, len(cols))."""
    out = np.empty((x.shape[0], len(cols)))
    for i, c in enumerate(cols):
        dx = np.zeros_like(x)
        dx[:, c] = eps
        out[:, i] = (f(x + dx) - f(x - dx)) / (2 * eps)
    return out


@pytest.mark.parametrize("n", [4, 8])
def test_mass_matrix_is_symmetric_positive_definite_and_matches_the_kinematic_jacobians(n):
    arm, state = _arm(n), _state(n)
    mass = arm.mass_matrix(state)
    np.testing.assert_allclose(mass, np.swapaxes(mass, 1, 2), atol=1e-15)
    assert np.all(np.linalg.eigvalsh(mass) > 0)
    # M = sum_k m J_k^T J_k (centres, J from finite differences of r) + I K_k^T K_k (directions)
    eps = 1e-6
    jac = np.empty((3, n, 3, 2 * n))
    dirs = np.empty((3, n + 1, 3, 2 * n))
    for j in range(2 * n):
        dx = np.zeros_like(state)
        dx[:, j] = eps
        jac[..., j] = (arm.points(state + dx, arm.s_mid) - arm.points(state - dx, arm.s_mid)) / (2 * eps)
        seg = np.diff(arm.joints(state + dx), axis=1) - np.diff(arm.joints(state - dx), axis=1)
        dirs[:, :n, :, j] = seg / (2 * eps * arm.h)
    expected = arm.mass * np.einsum("bkdi,bkdj->bij", jac, jac)
    expected += arm.inertia * np.einsum("bkdi,bkdj->bij", dirs[:, :n], dirs[:, :n])
    np.testing.assert_allclose(mass, expected, atol=1e-9)
    np.testing.assert_allclose(arm.point_jacobians(state, arm.s_mid), jac, atol=1e-8)


@pytest.mark.parametrize("n", [4, 8])
def test_velocity_terms_are_the_christoffel_form_of_the_mass_matrix(n):
    """c = dM/dt p' - 1/2 d(p'^T M p')/dp, both from finite differences of M."""
    arm, state = _arm(n), _state(n)
    velocity = state[:, 2 * n :]
    eps = 1e-6
    along = np.concatenate([velocity, np.zeros_like(velocity)], axis=1)
    m_dot = (arm.mass_matrix(state + eps * along) - arm.mass_matrix(state - eps * along)) / (2 * eps)
    dT = _fd(arm.kinetic_energy, state, range(2 * n))
    expected = np.einsum("bjl,bl->bj", m_dot, velocity) - dT
    np.testing.assert_allclose(arm.velocity_terms(state), expected, atol=1e-8)


@pytest.mark.parametrize("n", [4, 16])
def test_gravity_torque_is_the_gradient_of_eq_12(n):
    arm, state = _arm(n), _state(n)
    np.testing.assert_allclose(arm.gravity_torque(state), _fd(arm.potential_energy, state, range(2 * n)), atol=1e-9)
    # E_pot = rho g int_0^l z(s) ds (eq 12), by a fine quadrature of the polyline
    s = (np.arange(4000) + 0.5) * arm.length / 4000
    quadrature = arm.density * arm.gravity * arm.points(state, s)[..., 2].sum(axis=1) * arm.length / 4000
    np.testing.assert_allclose(arm.potential_energy(state), quadrature, rtol=1e-6, atol=1e-9)


def test_free_arm_conserves_energy():
    """u = 0, no damping: T + V is an invariant (RK4, dt = 1e-4, 0.15 s of a violent free fall)."""
    n = 4
    arm = _arm(n)
    state = _state(n, batch=2, spread=0.6, speed=1.0)
    zero = np.zeros((2, 2 * n))
    energy0 = arm.kinetic_energy(state) + arm.potential_energy(state)
    dt = 1e-4
    for k in range(1500):
        state = rk4_step(lambda t, s: arm.derivative(t, s, zero), k * dt, state, dt)
    energy = arm.kinetic_energy(state) + arm.potential_energy(state)
    scale = arm.mass * arm.segments * arm.gravity * arm.length  # m_total g l ~ 0.44 J
    np.testing.assert_allclose(energy, energy0, atol=1e-9 * scale)


def test_a_rigid_rotation_of_the_straight_arm_has_the_rods_inertia_and_gravity_torque():
    """Restricted to q_k = phi for every k (a rigid straight arm), M and g give a pinned uniform rod:
    inertia rho l^3/3 (+ the cylinders' D^2/16 term) and gravity torque rho l g l/2, for any N."""
    for n in (4, 8, 16):
        arm = _arm(n)
        state = np.zeros((1, 4 * n))
        # a rigid rotation q_k = phi for all k: the generalized inertia is 1^T M_qq 1, gravity 1^T g_q
        mass = arm.mass_matrix(state)[0, n:, n:]
        ones = np.ones(n)
        inertia = ones @ mass @ ones
        torque = ones @ arm.gravity_torque(state)[0, n:]
        total = arm.density * arm.length
        np.testing.assert_allclose(torque, total * arm.gravity * arm.length / 2, rtol=1e-12)
        rod = total * arm.length**2 / 3 + total * arm.diameter**2 / 16  # thin rod + the cylinders' D term
        np.testing.assert_allclose(inertia, rod, rtol=1e-12)


def test_free_fall_tip_converges_as_n_doubles():
    """The uncontrolled fall from the horizontal line (0.1 s): the tip's change halves (at least) per doubling
    (measured: 1.5 mm, 0.43 mm, 0.11 mm for 4->8->16->32). Early on the chain's points fall freely (no
    tension yet): the tip's z is -g t^2/2."""
    tips = []
    for n in (4, 8, 16):
        arm = _arm(n)
        state = np.zeros((1, 4 * n))
        zero = np.zeros((1, 2 * n))
        dt = 2.5e-4
        for k in range(400):
            state = rk4_step(lambda t, s, a=arm, z=zero: a.derivative(t, s, z), k * dt, state, dt)
        tips.append(arm.task_position(state)[0])
    first, second = np.linalg.norm(tips[1] - tips[0]), np.linalg.norm(tips[2] - tips[1])
    assert second < 0.5 * first
    np.testing.assert_allclose(tips[2][2], -9.81 * 0.1**2 / 2, atol=1e-6)
    np.testing.assert_allclose(tips[2][0], 0.0, atol=1e-15)


@pytest.mark.parametrize("n", [4, 8])
@pytest.mark.parametrize("direction", [(0.0, 0.0, -1.0), (0.3, -1.0, 0.2)])
def test_analytic_jacobian_matches_finite_differences(n, direction):
    """derivative_jacobian (for the implicit solver) against central differences of derivative."""
    arm = TentacleArmSpec(segments=n, gravity_direction=direction).build()
    state = _state(n)
    control = RNG.normal(size=(3, 2 * n)) * 0.01
    control_jacobian = RNG.normal(size=(3, 2 * n, 4 * n))  # du/dx of some state-dependent control
    exact = arm.derivative_jacobian(0.0, state, control, control_jacobian)
    numeric_x, numeric_u = arm._finite_difference_jacobian(0.0, state, control, eps=1e-6)
    numeric = numeric_x + np.einsum("bim,bmj->bij", numeric_u, control_jacobian)
    assert exact.shape == (3, 4 * n, 4 * n)
    np.testing.assert_allclose(exact, numeric, atol=1e-7 * np.abs(numeric).max())


def test_gravity_along_any_direction_is_the_gradient_of_the_potential():
    arm = TentacleArmSpec(segments=6, gravity_direction=(0.2, -0.9, 0.4)).build()
    state = _state(6)
    np.testing.assert_allclose(arm.gravity_torque(state), _fd(arm.potential_energy, state, range(12)), atol=1e-9)
    np.testing.assert_allclose(arm.gravity_torque_jacobian(state)[:, :, 0],
                               _fd(lambda x: arm.gravity_torque(x)[:, 0], state, range(12)), atol=1e-8)


@pytest.mark.parametrize("ablation", ["no_velocity_terms", "diagonal_mass", "mass_x10"])
def test_each_ablation_breaks_exactly_its_ingredient(ablation):
    """The power tests' switches: c = 0; M's off-diagonal entries dropped; M times 10."""
    intact = _arm(4)
    broken = TentacleArmSpec(segments=4, ablation=ablation).build()
    state = _state(4)
    if ablation == "no_velocity_terms":
        assert np.all(broken.velocity_terms(state) == 0) and np.any(intact.velocity_terms(state) != 0)
        np.testing.assert_array_equal(broken.mass_matrix(state), intact.mass_matrix(state))
    elif ablation == "diagonal_mass":
        mass = intact.mass_matrix(state)
        np.testing.assert_array_equal(broken.mass_matrix(state), mass * np.eye(8))
    else:
        np.testing.assert_allclose(broken.mass_matrix(state), 10 * intact.mass_matrix(state), rtol=1e-15)
