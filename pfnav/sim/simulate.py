"""Integrate a batched system: fixed-step RK4 (default) or solve_ivp, with per-point terminal events.

A point stops early when it reaches the goal (``sim.stop_at_goal``) or when its state becomes non-finite;
the latter is recorded as a failed point, never raised, and the other points go on. RK4 also fails a point
whose step does not resolve its dynamics (an unstable step, e.g. a stiff arm at too large a dt, which can
stay finite): every ``DOUBLING_EVERY`` steps one step of 2 dt is compared with the two steps of dt just
taken (step doubling); a mismatch above ``DOUBLING_LIMIT`` of the state's size fails the point.
solve_ivp gets the system's Jacobian (``jac=``) when the plant provides one (``System.has_jacobian``).

Metrics are accumulated during the integration (:class:`~pfnav.analysis.metrics.MetricStream`); samples
are stored only for the rows asked for (``keep``), so a sweep without time series holds no (T, B) array.
At a sampled RK4 step the control terms are evaluated once, for the first stage and the metrics alike.
"""

from __future__ import annotations

import os
import sys
from dataclasses import dataclass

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


@dataclass
class BatchRun:
    """What one integrated batch gives: per-point metric columns, status, and the kept rows' samples."""

    t: np.ndarray
    final_time: np.ndarray
    status: list[str]
    errors: list[str]
    metrics: dict[str, np.ndarray]  # flat metric name -> (B,)
    kept: np.ndarray  # batch rows whose samples are in ``result``
    result: Result | None


class _Samples:
    """Storage of the sampled quantities of the kept rows (a Result's arrays)."""

    def __init__(self, system: System, n_samples: int, keep: np.ndarray, batch: int):
        plant = system.plant
        self.rows = None if len(keep) == batch else keep
        k = len(keep)
        self.states = np.empty((n_samples, k, plant.n_states))
        self.outputs = np.empty((n_samples, k, len(plant.output_names)))
        self.task = np.empty((n_samples, k, len(plant.task_names)))
        self.terms = {name: np.empty((n_samples, k, plant.n_controls)) for name in system.term_names}
        self.total = np.empty((n_samples, k, plant.n_controls))
        self.margins = {c.name: np.empty((n_samples, k)) for c in system.constraints}
        self.distances = {o.name: np.empty((n_samples, k)) for o in system.obstacles}

    def put(self, i, state, outputs, task, terms, total, margins, distances) -> None:
        pick = (lambda a: a) if self.rows is None else (lambda a: a[self.rows])
        self.states[i], self.outputs[i], self.task[i], self.total[i] = pick(state), pick(outputs), pick(task), \
            pick(total)
        for store, value in zip(self.terms.values(), terms, strict=True):
            store[i] = pick(value)
        for store, value in zip(self.margins.values(), margins, strict=True):
            store[i] = pick(value)
        for store, value in zip(self.distances.values(), distances, strict=True):
            store[i] = pick(value)


def engine_of(sim) -> str:
    """``compiled`` or ``numpy`` or ``auto``: ``$PFNAV_ENGINE`` (set by ``--engine``) over ``sim.engine``."""
    chosen = os.environ.get("PFNAV_ENGINE") or getattr(sim, "engine", "auto")
    if chosen not in ("auto", "compiled", "numpy"):
        raise ValueError(f"PFNAV_ENGINE={chosen!r}: expected auto, compiled or numpy")
    return chosen


_FELL_BACK: set = set()


def run_batch(system: System, sim, keep: np.ndarray | None = None) -> BatchRun:
    """Integrate the batch, streaming its metrics; store the samples of rows ``keep`` (default: all).

    RK4 runs compiled (:mod:`pfnav.sim.compiled`) unless the engine is ``numpy``; under ``auto`` a system
    whose components do not trace under jax falls back to numpy with one warning line per structure."""
    engine = engine_of(sim)
    if engine != "numpy" and sim.integrator == "rk4":
        from pfnav.sim.compiled import NotCompilable, run_batch_compiled

        try:
            return run_batch_compiled(system, sim, keep)
        except NotCompilable as exc:
            if engine == "compiled":
                raise
            reason = str(exc)
            if reason not in _FELL_BACK:
                _FELL_BACK.add(reason)
                print(f"note: numpy engine for {', '.join(system.term_names) or 'this system'} ({reason})",
                      file=sys.stderr)
    return run_numpy(system, sim, keep)


def run_numpy(system: System, sim, keep: np.ndarray | None = None) -> BatchRun:
    """The numpy engine (the reference the compiled one is tested against)."""
    from pfnav.analysis.energy import energy_balance
    from pfnav.analysis.metrics import MetricStream

    t_samples, n_steps, every = record_times(sim)
    plant = system.plant
    state = system.initial.copy()
    batch = state.shape[0]
    keep = np.arange(batch) if keep is None else np.asarray(keep, dtype=int)
    status, errors = ["ok"] * batch, [""] * batch
    final_time = np.full(batch, t_samples[-1])
    names = {"states": plant.state_names, "outputs": plant.output_names, "terms": system.term_names,
             "task": plant.task_names,
             "margins": [c.name for c in system.constraints], "distances": [o.name for o in system.obstacles]}
    stream = MetricStream(t_samples, batch, system.goal, system.goal_tolerance, names,
                          energy=energy_balance(plant, sim, t_samples, batch))
    store = _Samples(system, len(t_samples), keep, batch) if len(keep) else None

    def sample(i: int, x: np.ndarray, work: np.ndarray | None = None) -> np.ndarray:
        """Evaluate every logged quantity at sample ``i``; returns the total control (RK4's first stage)."""
        time = t_samples[i]
        terms = system.control_terms(time, x)
        total = system.total(x, terms)
        outputs, task = plant.outputs(x), plant.task_position(x)
        margins = [c.margin(x) for c in system.constraints]
        distances = [o.signed_distance(task, time) for o in system.obstacles]
        stream.update(i, x, outputs, task, terms, total, margins, distances, work)
        if store is not None:
            store.put(i, x, outputs, task, terms, total, margins, distances)
        return total

    with np.errstate(all="ignore"):  # non-finite states are detected per point, below
        if sim.integrator == "solve_ivp":
            jacobian = system.jacobian if system.has_jacobian else None
            states, ok, message = solve_ivp_batch(system.derivative, state, t_samples, sim.method, sim.rtol,
                                                  sim.atol, jacobian)
            if not ok or not np.all(np.isfinite(states)):
                status, errors = ["failed"] * batch, [f"solve_ivp: {message}"] * batch
            for i, x in enumerate(states):
                sample(i, x)
        else:
            _integrate_rk4(system, sim, state, t_samples, n_steps, every, sample, stream, status, errors,
                           final_time, store is not None)
    metrics = stream.finish(final_time, status, errors)
    result = None
    if store is not None:
        result = Result(
            t=t_samples, states=store.states, outputs=store.outputs, task_position=store.task,
            term_controls=store.terms, total_control=store.total, constraint_margins=store.margins,
            obstacle_distances=store.distances, goal=system.goal[keep], goal_tolerance=system.goal_tolerance,
            final_time=final_time[keep], status=[status[b] for b in keep], errors=[errors[b] for b in keep],
            state_names=plant.state_names, output_names=plant.output_names, control_names=plant.control_names,
        )
        result._metric_columns = {name: values[keep] for name, values in metrics.items()}
    return BatchRun(t_samples, final_time, status, errors, metrics, keep, result)


def _integrate_rk4(system, sim, state, t_samples, n_steps, every, sample, stream, status, errors, final_time,
                   storing: bool) -> None:
    active = np.ones(state.shape[0], dtype=bool)
    all_active = True  # fast path: no point has stopped, no masking needed
    total = sample(0, state)
    last_sample = 0
    two_back = two_back_rate = None  # the state two steps before `proposed` and its rate (step doubling)
    power = _stage_power(system, stream)
    work = np.zeros(state.shape[0]) if power is not None else None
    for step in range(1, n_steps + 1):
        t = (step - 1) * sim.dt
        if power is None:
            k1 = system.plant.derivative(t, state, total) if total is not None else system.derivative(t, state)
            proposed = rk4_step(system.derivative, t, state, sim.dt, k1)
        else:  # the work integral through RK4's own stages (EnergyBalance: no quadrature of the samples)
            control = total if total is not None else system.control(t, state)
            k1, p1 = system.plant.derivative(t, state, control), power.model.power(t, state, control)
            proposed = rk4_step(power.recording, t, state, sim.dt, k1)
            p2, p3, p4 = power.take()
            increment = (p1 + 2.0 * (p2 + p3) + p4) * (sim.dt / 6)
        if not np.isfinite(proposed).all():
            finite = np.all(np.isfinite(proposed), axis=1)
            stopped = active & ~finite
            if stopped.any():
                for b in np.flatnonzero(stopped):
                    status[b], errors[b] = "failed", f"non-finite state at t = {t + sim.dt:.6g}"
                final_time[stopped] = t
                active &= finite
                all_active = False
                stream.stop(stopped, final_time)
        if step % DOUBLING_EVERY == 0:
            mismatch = step_doubling_mismatch(system.derivative, t - sim.dt, two_back, proposed, sim.dt,
                                              two_back_rate)
            unresolved = active & ~(mismatch <= DOUBLING_LIMIT)
            if unresolved.any():
                for b in np.flatnonzero(unresolved):
                    status[b], errors[b] = "failed", (
                        f"RK4 step dt = {sim.dt:g} does not resolve the dynamics (unstable) at t = {t + sim.dt:.6g}: "
                        f"one step of 2 dt and two of dt differ by {mismatch[b]:.3g} x max(1, |state|) (limit "
                        f"{DOUBLING_LIMIT}); reduce sim.dt or use solve_ivp")
                final_time[unresolved] = t
                active &= ~unresolved
                all_active = False
                stream.stop(unresolved, final_time)
        two_back, two_back_rate = state, k1
        state = proposed if all_active else np.where(active[:, None], proposed, state)
        if work is not None:
            work = work + increment if all_active else np.where(active, work + increment, work)
        if sim.stop_at_goal:
            arrived = active & _at_goal(system, state, sim.goal_speed_tolerance)
            if arrived.any():
                final_time[arrived] = step * sim.dt
                active &= ~arrived
                all_active = False
                stream.stop(arrived, final_time)
        total = None
        if step % every == 0:
            last_sample = step // every
            total = sample(last_sample, state, work)
        elif stream.margin_min or stream.distance_min:  # boundaries between samples: exact min_clearance
            task = system.plant.task_position(state)
            stream.between([c.margin(state) for c in system.constraints],
                           [o.signed_distance(task, step * sim.dt) for o in system.obstacles])
        if not all_active and not active.any():  # every point is frozen: remaining samples hold final states
            end = len(t_samples) - 1 if storing else int(stream.last_row.max())
            for i in range(last_sample + 1, end + 1):
                sample(i, state, work)
            break


class _StagePower:
    """The power q' . u - P_loss at RK4's stages, so that the work integral is integrated by the same RK4
    step as the state (``recording`` is the system's derivative, recording the power of each call)."""

    def __init__(self, system, model):
        self.system, self.model, self.powers = system, model, []

    def recording(self, t, state):
        control = self.system.control(t, state)
        self.powers.append(self.model.power(t, state, control))
        return self.system.plant.derivative(t, state, control)

    def take(self):
        powers, self.powers = self.powers, []
        return powers


def _stage_power(system, stream) -> _StagePower | None:
    return None if stream.energy is None else _StagePower(system, stream.energy.model)


def simulate(system: System, sim) -> Result:
    """Integrate and keep every sample of every point (single runs, analyses, kept time series).

    One point is integrated alone, not padded to the compiled engine's batch multiple: its bits cannot
    depend on a batch it is never part of (only a sweep's chunks are padded), and one row runs twice as
    fast as sixteen."""
    if system.initial.shape[0] == 1:
        system = system.unpadded()
    return run_batch(system, sim).result
