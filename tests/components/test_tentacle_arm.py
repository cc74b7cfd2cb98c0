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
    inertia rho l^3/3 (the string of eq 11; + the cylinders' D^2/16 with ablation rotary_inertia) and
    gravity torque rho l g l/2, for any N."""
    for n, ablate in ((4, ()), (8, ()), (16, ()), (4, ("rotary_inertia",)), (8, ("rotary_inertia",))):
        arm = TentacleArmSpec(segments=n, ablate=ablate).build()
        state = np.zeros((1, 4 * n))
        # a rigid rotation q_k = phi for all k: the generalized inertia is 1^T M_qq 1, gravity 1^T g_q
        mass = arm.mass_matrix(state)[0, n:, n:]
        ones = np.ones(n)
        inertia = ones @ mass @ ones
        torque = ones @ arm.gravity_torque(state)[0, n:]
        total = arm.density * arm.length
        np.testing.assert_allclose(torque, total * arm.gravity * arm.length / 2, rtol=1e-12)
        rod = total * arm.length**2 / 3 + (total * arm.diameter**2 / 16 if ablate else 0.0)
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


def test_each_ablation_breaks_exactly_its_ingredient():
    """The declared ablations (issue 18), each against the intact arm at random states."""
    intact, state = _arm(4), _state(4)
    mass, velocity, gravity = intact.mass_matrix(state), intact.velocity_terms(state), intact.gravity_torque(state)

    def broken(name):
        return TentacleArmSpec(segments=4, ablate=[name]).build()

    np.testing.assert_array_equal(broken("inertia_coupling").mass_matrix(state), mass * np.eye(8))
    np.testing.assert_allclose(broken("inertia_x10").mass_matrix(state), 10 * mass, rtol=1e-14)
    np.testing.assert_allclose(broken("mass_error").mass_matrix(state), 1.1 * mass, rtol=1e-14)
    np.testing.assert_allclose(broken("mass_error").gravity_torque(state), 1.1 * gravity, rtol=1e-14)
    np.testing.assert_allclose(broken("gravity_sign").gravity_torque(state), -gravity, rtol=1e-14)
    coriolis, centrifugal = broken("coriolis").velocity_terms(state), broken("centrifugal").velocity_terms(state)
    np.testing.assert_allclose(coriolis + centrifugal, velocity, atol=1e-15)  # the two parts of c
    assert np.abs(coriolis - velocity).max() > 1e-3 and np.abs(centrifugal - velocity).max() > 1e-3
    # point masses at the segment ends: more inertia and a longer gravity lever than the rods'
    lumped = broken("point_masses")
    np.testing.assert_allclose(lumped.gravity_torque(state)[:, 4:] / gravity[:, 4:],
                               np.tile((4 - np.arange(4)) / (3.5 - np.arange(4)), (3, 1)), rtol=1e-12)
    assert np.all(np.linalg.eigvalsh(lumped.mass_matrix(state) - mass) > -1e-15)
    # the mirrored frames: the same dynamics (M, c invariant under the reflection), mirrored points
    for name, axes in (("mirrored_theta", [1, 0, 2]), ("mirrored_q", [0, 1, 2])):
        arm = broken(name)
        np.testing.assert_allclose(arm.mass_matrix(state), mass, atol=1e-15)
        np.testing.assert_allclose(arm.velocity_terms(state), velocity, atol=1e-15)
        points = intact.points(state, arm.s_mid)[..., axes]
        if name == "mirrored_q":
            points[..., 2] *= -1
        np.testing.assert_allclose(arm.points(state, arm.s_mid), points, atol=1e-15)
    np.testing.assert_allclose(broken("mirrored_q").gravity_torque(state), -gravity, atol=1e-15)  # z flips
    np.testing.assert_allclose(broken("mirrored_theta").gravity_torque(state), gravity, atol=1e-15)


@pytest.mark.parametrize("ablate", [["point_masses"], ["mirrored_theta", "gravity_sign"], ["rotary_inertia"],
                                    ["coriolis"], ["inertia_coupling"]])
def test_an_ablated_arm_is_still_a_lagrangian_system_where_it_should_be(ablate):
    """The analytic Jacobian follows every ablation it claims to (finite differences elsewhere), and the
    ablated arm's own energy (its gravity with its masses) is the gradient of its potential."""
    arm = TentacleArmSpec(segments=4, gravity_direction=(0.3, -1.0, 0.2), ablate=ablate).build()
    state = _state(4)
    control = RNG.normal(size=(3, 8)) * 0.01
    control_jacobian = RNG.normal(size=(3, 8, 16))
    exact = arm.derivative_jacobian(0.0, state, control, control_jacobian)
    numeric_x, numeric_u = arm._finite_difference_jacobian(0.0, state, control, eps=1e-6)
    numeric = numeric_x + np.einsum("bim,bmj->bij", numeric_u, control_jacobian)
    np.testing.assert_allclose(exact, numeric, atol=1e-6 * np.abs(numeric).max())
    np.testing.assert_allclose(arm.gravity_torque(state), _fd(arm.potential_energy, state, range(8)), atol=1e-9)


def test_a_segment_at_the_vertical_gives_non_finite_accelerations_and_a_warning():
    """cos q_k = 0: theta_k undefined, M singular; the point fails (NaN) instead of stalling the integrator."""
    arm = _arm(4)
    state = np.zeros((2, 16))
    state[1, 5] = -np.pi / 2 + 1e-4  # segment 2 of point 1 at the vertical
    with pytest.warns(RuntimeWarning, match="vertical"):
        accelerations = arm.accelerations(state, np.zeros((2, 8)))
    assert np.all(np.isfinite(accelerations[0])) and np.all(np.isnan(accelerations[1]))


def test_a_passive_drop_under_the_papers_gravity_is_refused_with_the_reason(tmp_path):
    from pfnav.runner import run_config
    from pfnav.spec.errors import SpecError

    config = tmp_path / "drop.yaml"
    config.write_text("paper: tentacle\nname: drop\nplant: {type: tentacle_arm}\ncontroller: {terms: []}\n"
                      "analysis: {type: tentacle_motion}\nsim: {integrator: solve_ivp, method: LSODA, t_final: 0.1}\n")
    with pytest.raises(SpecError, match="cos q = 0"):
        run_config(config, [], out=tmp_path / "out", force=True, workers=1, progress=False, draw=False)


@pytest.mark.parametrize("ablate", [[], ["mirrored_theta"], ["mirrored_q"]])
def test_generalized_force_is_the_jacobian_transpose_of_point_forces(ablate):
    """generalized_force (the repulsion's sum_i J(s_i)^T f_i without forming J) against the point Jacobians."""
    arm = TentacleArmSpec(segments=6, ablate=ablate).build()
    state, s = _state(6), np.linspace(0.01, 0.8, 11)
    force = RNG.normal(size=(3, 11, 3))
    want = np.einsum("bpdm,bpd->bm", arm.point_jacobians(state, s), force)
    np.testing.assert_allclose(arm.generalized_force(state, s, force), want, rtol=1e-13, atol=1e-15)
