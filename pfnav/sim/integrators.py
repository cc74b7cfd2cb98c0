"""Integrators for batched systems ``x' = f(t, x)``, ``x`` of shape (B, n)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

Derivative = Callable[[float, np.ndarray], np.ndarray]


def rk4_step(f: Derivative, t: float, x: np.ndarray, dt: float, k1: np.ndarray | None = None) -> np.ndarray:
    """One classical 4th-order Runge-Kutta step of the whole batch (``k1``: f(t, x) if already known)."""
    k1 = f(t, x) if k1 is None else k1
    k2 = f(t + dt / 2, x + dt / 2 * k1)
    k3 = f(t + dt / 2, x + dt / 2 * k2)
    k4 = f(t + dt, x + dt * k3)
    return x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def solve_ivp_batch(f: Derivative, x0: np.ndarray, t_eval: np.ndarray, method: str, rtol: float, atol: float):
    """The whole batch as one flat system through ``scipy.integrate.solve_ivp`` (adaptive, for checks).

    Returns ``(states (T, B, n), ok, message)``.
    """
    from scipy.integrate import solve_ivp

    shape = x0.shape

    def flat(t, y):
        return f(t, y.reshape(shape)).ravel()

    solution = solve_ivp(flat, (t_eval[0], t_eval[-1]), x0.ravel(), method=method, t_eval=t_eval, rtol=rtol, atol=atol)
    states = solution.y.T.reshape(-1, *shape)
    if states.shape[0] < len(t_eval):  # failed part-way: pad with the last state
        pad = np.repeat(states[-1:] if len(states) else x0[None], len(t_eval) - states.shape[0], axis=0)
        states = np.concatenate([states, pad])
    return states, bool(solution.success), solution.message
