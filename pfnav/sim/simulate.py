"""Integrate a batched system: fixed-step RK4 (default) or solve_ivp, with per-point terminal events.

A point stops early when it reaches the goal (``sim.stop_at_goal``) or when its state becomes non-finite;
the latter is recorded as a failed point, never raised, and the other points go on. RK4 also fails a point
whose step does not resolve its dynamics (an unstable step, e.g. a stiff arm at too large a dt, which can
stay finite): every ``DOUBLING_EVERY`` steps one step of 2 dt is compared with the two steps of dt just
taken (step doubling); a mismatch above ``DOUBLING_LIMIT`` of the state's size fails the point.
"""

from __future__ import annotations

import numpy as np

from pfnav.sim.integrators import rk4_step, solve_ivp_batch, step_doubling_mismatch
from pfnav.sim.result import Result
from pfnav.sim.system import System

DOUBLING_EVERY = 16  # steps between step-doubling checks (+1/16 of the cost)
DOUBLING_LIMIT = 0.25  # mismatch / max(1, |state|): far above a resolved step's O(dt^5), reached fast when unstable


def record_times(sim) -> tuple[np.ndarray, int, int]:
    """Sample times, number of steps and steps per sample."""
    n_steps = int(round(sim.t_final / sim.dt))
    every = max(1, int(round((sim.record_dt or sim.dt) / sim.dt)))
    indices = np.arange(0, n_steps + 1, every)
    return indices * sim.dt, n_steps, every


def _at_goal(system: System, state: np.ndarray, speed_tolerance: float) -> np.ndarray:
    plant = system.plant
    error = np.linalg.norm(plant.task_position(state) - system.goal, axis=1)
    speed = np.linalg.norm(plant.task_velocity(state), axis=1)
    return (error < system.goal_tolerance) & (speed < speed_tolerance)


def integrate(system: System, sim) -> tuple[np.ndarray, np.ndarray, np.ndarray, list[str], list[str]]:
    """Sampled states ``(T, B, n)`` plus per-point final time, status and error."""
    t_samples, n_steps, every = record_times(sim)
    state = system.initial.copy()
    batch = state.shape[0]
    status = ["ok"] * batch
    errors = [""] * batch
    final_time = np.full(batch, t_samples[-1])
    if sim.integrator == "solve_ivp":
        jacobian = system.jacobian if system.has_jacobian else None
        states, ok, message = solve_ivp_batch(system.derivative, state, t_samples, sim.method, sim.rtol, sim.atol,
                                              jacobian)
        if not ok or not np.all(np.isfinite(states)):
            status, errors = ["failed"] * batch, [f"solve_ivp: {message}"] * batch
        return t_samples, states, final_time, status, errors

    samples = np.empty((len(t_samples), batch, state.shape[1]))
    samples[0] = state
    active = np.ones(batch, dtype=bool)
    two_back = state
    with np.errstate(all="ignore"):  # non-finite states are detected below, per point
        for step in range(1, n_steps + 1):
            t = (step - 1) * sim.dt
            proposed = rk4_step(system.derivative, t, state, sim.dt)
            finite = np.all(np.isfinite(proposed), axis=1)
            for b in np.flatnonzero(active & ~finite):
                status[b], errors[b] = "failed", f"non-finite state at t = {t + sim.dt:.6g}"
                final_time[b] = t
            active &= finite
            if step % DOUBLING_EVERY == 0:
                mismatch = step_doubling_mismatch(system.derivative, t - sim.dt, two_back, proposed, sim.dt)
                for b in np.flatnonzero(active & ~(mismatch <= DOUBLING_LIMIT)):
                    status[b], final_time[b] = "failed", t
                    errors[b] = (f"RK4 step dt = {sim.dt:g} does not resolve the dynamics (unstable) at t = "
                                 f"{t + sim.dt:.6g}: one step of 2 dt and two of dt differ by {mismatch[b]:.3g} x "
                                 f"max(1, |state|) (limit {DOUBLING_LIMIT}); reduce sim.dt or use solve_ivp")
                    active[b] = False
            two_back = state
            state = np.where(active[:, None], proposed, state)
            if sim.stop_at_goal:
                arrived = active & _at_goal(system, state, sim.goal_speed_tolerance)
                final_time[arrived] = step * sim.dt
                active &= ~arrived
            if step % every == 0:
                samples[step // every] = state
            if not active.any():
                samples[step // every + 1 :] = state
                break
    return t_samples, samples, final_time, status, errors


def simulate(system: System, sim) -> Result:
    """Integrate and evaluate every logged quantity at the samples."""
    t, states, final_time, status, errors = integrate(system, sim)
    plant = system.plant
    term_controls = {name: np.empty((len(t), states.shape[1], plant.n_controls)) for name in system.term_names}
    outputs = np.empty((len(t), states.shape[1], len(plant.output_names)))
    task = np.empty((len(t), states.shape[1], len(plant.task_names)))
    margins = {c.name: np.empty((len(t), states.shape[1])) for c in system.constraints}
    distances = {o.name: np.empty((len(t), states.shape[1])) for o in system.obstacles}
    with np.errstate(all="ignore"):
        for i, (time, state) in enumerate(zip(t, states, strict=True)):
            for name, value in zip(system.term_names, system.control_terms(time, state), strict=True):
                term_controls[name][i] = value
            outputs[i] = plant.outputs(state)
            task[i] = plant.task_position(state)
            for c in system.constraints:
                margins[c.name][i] = c.margin(state)
            for o in system.obstacles:
                distances[o.name][i] = o.signed_distance(task[i], time)
    total = sum(term_controls.values()) if term_controls else np.zeros((len(t), states.shape[1], plant.n_controls))
    return Result(
        t=t,
        states=states,
        outputs=outputs,
        task_position=task,
        term_controls=term_controls,
        total_control=total,
        constraint_margins=margins,
        obstacle_distances=distances,
        goal=system.goal,
        goal_tolerance=system.goal_tolerance,
        final_time=final_time,
        status=status,
        errors=errors,
        state_names=plant.state_names,
        output_names=plant.output_names,
        control_names=plant.control_names,
    )
