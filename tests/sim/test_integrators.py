"""RK4 against the closed-form damped oscillator, and its order under step halving."""

import numpy as np
import pytest

from pfnav.sim.integrators import rk4_step
from pfnav.sim.simulate import simulate
from pfnav.sim.system import build_system
from pfnav.spec.model import validate_spec


def damped_free_response(t, xi, x0=1.0):
    """x'' + 2 xi x' + x = 0, x(0) = x0, x'(0) = 0 (xi < 1): the textbook underdamped solution."""
    wd = np.sqrt(1 - xi**2)
    envelope = x0 * np.exp(-xi * t)
    x = envelope * (np.cos(wd * t) + xi / wd * np.sin(wd * t))
    v = -x0 * np.exp(-xi * t) * np.sin(wd * t) / wd
    return x, v


def free_spec(xi, dt, t_final=10.0, integrator="rk4"):
    return validate_spec(
        {
            "name": "free",
            "plant": {"type": "point_mass_1d"},
            "controller": {"goal": [0.0], "terms": [{"type": "pd_goal", "kp": 1.0, "kd": 2 * xi}]},
            "initial": {"x": 1.0},
            "sim": {"t_final": t_final, "dt": dt, "integrator": integrator},
        },
        "test",
    )


def test_free_response_matches_closed_form():
    spec = free_spec(0.3, 1e-3)
    result = simulate(build_system([spec]), spec.sim)
    x, v = damped_free_response(result.t, 0.3)
    error = np.max(np.abs(result.states[:, 0, 0] - x)) + np.max(np.abs(result.states[:, 0, 1] - v))
    assert error < 1e-8  # RK4 at dt = 1e-3: local error ~ dt^5, global ~ 1e-13 * t


def test_solve_ivp_matches_closed_form():
    spec = free_spec(0.3, 1e-2, integrator="solve_ivp")
    result = simulate(build_system([spec]), spec.sim)
    x, _ = damped_free_response(result.t, 0.3)
    assert np.max(np.abs(result.states[:, 0, 0] - x)) < 1e-7  # rtol 1e-9, atol 1e-12


def test_rk4_is_fourth_order():
    def f(t, state):  # the xi = 0.3 oscillator as a batch of one
        return np.stack([state[:, 1], -state[:, 0] - 0.6 * state[:, 1]], axis=1)

    errors = []
    for dt in (0.2, 0.1, 0.05, 0.025):
        state = np.array([[1.0, 0.0]])
        steps = int(round(4.0 / dt))
        for k in range(steps):
            state = rk4_step(f, k * dt, state, dt)
        exact, _ = damped_free_response(np.array(4.0), 0.3)
        errors.append(abs(state[0, 0] - exact))
    orders = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    assert orders == pytest.approx(4.0, abs=0.15)


def test_batch_rows_match_single_runs():
    """A batch of different gains gives each row exactly what it gives alone."""
    specs = [free_spec(xi, 1e-2) for xi in (0.2, 0.5, 1.0)]
    batch = simulate(build_system(specs), specs[0].sim)
    for b, spec in enumerate(specs):
        alone = simulate(build_system([spec]), spec.sim)
        np.testing.assert_allclose(batch.states[:, b], alone.states[:, 0], rtol=0, atol=1e-14)


def test_non_finite_state_is_a_failed_point_not_a_crash():
    spec = validate_spec(
        {
            "name": "blowup",
            "plant": {"type": "point_mass_1d"},
            "controller": {"goal": [0.0], "terms": [{"type": "pd_goal", "kp": 1e200, "kd": 0.0}]},
            "initial": {"x": 1e200},
            "sim": {"t_final": 1.0, "dt": 0.1},
        },
        "test",
    )
    result = simulate(build_system([spec]), spec.sim)
    assert result.status == ["failed"]
    assert "non-finite" in result.errors[0]
    assert np.all(np.isfinite(result.states))
