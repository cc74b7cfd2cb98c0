"""Integrators for batched systems ``x' = f(t, x)``, ``x`` of shape (B, n)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

Derivative = Callable[[float, np.ndarray], np.ndarray]


def rk4_step(f: Derivative, t: float, x: np.ndarray, dt: float, k1: np.ndarray | None = None) -> np.ndarray:
    """One classical 4th-order Runge-Kutta step of the whole batch (``k1``: f(t, x) if already known).

    The stage states and the weighted sum are built in place (one new array each): a sweep's step is a
    few dozen array operations, and at ~5000 points each saved temporary is ~1 % of the step."""
    k1 = f(t, x) if k1 is None else k1
    half = dt / 2
    k2 = f(t + half, _stage(x, half, k1))
    k3 = f(t + half, _stage(x, half, k2))
    k4 = f(t + dt, _stage(x, dt, k3))
    weighted = k2 + k3  # x + dt/6 (k1 + 2 k2 + 2 k3 + k4)
    weighted *= 2.0
    weighted += k1
    weighted += k4
    weighted *= dt / 6
    weighted += x
    return weighted


def _stage(x: np.ndarray, h: float, k: np.ndarray) -> np.ndarray:
    """x + h k, as a new array."""
    stage = k * h
    stage += x
    return stage


def step_doubling_mismatch(f: Derivative, t: float, x: np.ndarray, two_steps: np.ndarray, dt: float,
                           k1: np.ndarray | None = None) -> np.ndarray:
    """Per point: |two RK4 steps of dt from (t, x), ``two_steps``, minus one step of 2 dt|_inf, relative to
    max(1, |two_steps|_inf). O(dt^5) while the step resolves the dynamics; O(1) once a mode is unstable.
    ``k1``: f(t, x), already known from the first of the two steps."""
    one_step = rk4_step(f, t, x, 2 * dt, k1)
    scale = np.maximum(1.0, _row_max_abs(two_steps))
    return _row_max_abs(two_steps - one_step) / scale


def _row_max_abs(values: np.ndarray) -> np.ndarray:
    """``np.max(np.abs(values), axis=1)`` (the same values, NaN included) as elementwise maxima over the
    few columns: numpy's reduction along a short inner axis costs ~70 us at B = 5000, this ~10 us."""
    magnitude = np.abs(values)
    if magnitude.shape[1] > 16:
        return np.max(magnitude, axis=1)
    result = magnitude[:, 0].copy()
    for j in range(1, magnitude.shape[1]):
        np.maximum(result, magnitude[:, j], out=result)
    return result


def solve_ivp_batch(f: Derivative, x0: np.ndarray, t_eval: np.ndarray, method: str, rtol: float, atol: float,
                    jacobian: Callable[[float, np.ndarray], np.ndarray] | None = None):
    """The whole batch as one flat system through ``scipy.integrate.solve_ivp`` (adaptive, for checks).

    ``jacobian(t, x) -> (B, n, n)`` (optional) is passed to the implicit methods as ``jac=``, block
    diagonal over the batch (the points are independent). Returns ``(states (T, B, n), ok, message)``.
    """
    from scipy.integrate import solve_ivp
    from scipy.linalg import block_diag

    shape = x0.shape

    def flat(t, y):
        return f(t, y.reshape(shape)).ravel()

    options = {}
    if jacobian is not None and method in ("LSODA", "BDF", "Radau"):  # the explicit methods take no jac
        def jac(t, y):
            blocks = jacobian(t, y.reshape(shape))
            return blocks[0] if len(blocks) == 1 else block_diag(*blocks)

        options["jac"] = jac
    solution = solve_ivp(flat, (t_eval[0], t_eval[-1]), x0.ravel(), method=method, t_eval=t_eval, rtol=rtol, atol=atol,
                         **options)
    states = solution.y.T.reshape(-1, *shape)
    if states.shape[0] < len(t_eval):  # failed part-way: pad with the last state
        pad = np.repeat(states[-1:] if len(states) else x0[None], len(t_eval) - states.shape[0], axis=0)
        states = np.concatenate([states, pad])
    return states, bool(solution.success), solution.message
