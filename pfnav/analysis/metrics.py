"""Per-point metrics of a simulated batch (the numbers that claims are checked against)."""

from __future__ import annotations

import math

import numpy as np

from pfnav.sim.result import Result

SETTLING_BAND = 0.02  # settling_time: error stays within 2 % of the initial goal distance


def _finite_or_none(value: float) -> float | None:
    value = float(value)
    return value if math.isfinite(value) else None


def settling_time(t: np.ndarray, error: np.ndarray, band: float) -> float | None:
    """First time after which ``error`` stays within ``band``; None if it never does."""
    outside = np.flatnonzero(error > band)
    if len(outside) == 0:
        return float(t[0])
    if outside[-1] == len(t) - 1:
        return None
    return float(t[outside[-1] + 1])


def path_jitter(t: np.ndarray, path: np.ndarray) -> float | None:
    """RMS over time of the normal (centripetal) acceleration of a task-space path ``(T, d)``.

    a_n = |a - (a . v/|v|) v/|v||, with v and a second-order finite differences of the sampled path
    (``np.gradient``); a_n = 0 where the path is at rest. It is zero for a straight path whatever its speed
    profile and grows with every wiggle, so it measures how shaky a path is for any d >= 1 (always 0 in
    1-D). It sees wiggles slower than the sampling (``sim.record_dt``) only. None with < 3 samples."""
    if len(t) < 3:
        return None
    velocity = np.gradient(path, t, axis=0)
    acceleration = np.gradient(velocity, t, axis=0)
    speed = np.linalg.norm(velocity, axis=1, keepdims=True)
    moving = speed > 1e-12
    unit = np.divide(velocity, speed, out=np.zeros_like(velocity), where=moving)
    normal = acceleration - np.sum(acceleration * unit, axis=1, keepdims=True) * unit
    normal = np.where(moving, normal, 0.0)
    return _finite_or_none(np.sqrt(np.mean(np.sum(normal**2, axis=1))))


def heading_variation(t: np.ndarray, path: np.ndarray, min_speed: float = 1e-3) -> float | None:
    """Total turning [rad] of a planar path ``(T, 2)``: the sum of |change of the velocity's heading| between
    consecutive samples where the speed is above ``min_speed`` (so a path at rest adds nothing). Every
    wiggle adds twice its angle; a straight path gives 0. None unless the path is planar with >= 3 samples."""
    if len(t) < 3 or path.shape[1] != 2:
        return None
    velocity = np.gradient(path, t, axis=0)
    moving = np.linalg.norm(velocity, axis=1) > min_speed
    heading = np.arctan2(velocity[:, 1], velocity[:, 0])
    turn = np.abs(np.angle(np.exp(1j * np.diff(heading))))
    return float(np.sum(turn[moving[1:] & moving[:-1]]))


def sign_changes(t: np.ndarray, values: np.ndarray, deadband: float) -> int:
    """How often the rate of ``values`` changes sign, rates within +-``deadband`` not counting as a sign."""
    rate = np.gradient(values, t)
    signs = np.sign(rate[np.abs(rate) > deadband])
    return int(np.sum(signs[1:] != signs[:-1]))


def active_time(t: np.ndarray, control: np.ndarray) -> float:
    """Seconds during which a control ``(T, m)`` is non-zero (sample intervals that start non-zero)."""
    if len(t) < 2:
        return 0.0
    active = np.any(control != 0.0, axis=1)
    return float(np.sum(np.diff(t)[active[:-1]]))


BOUNCE_DEADBAND = 1e-3  # m/s: obstacle_bounces ignores distance rates below this (settling, noise)


def point_metrics(result: Result, b: int) -> dict:
    """The metrics of batch row ``b``."""
    rows = result.rows(b)
    t = result.t[rows]
    states = result.states[rows, b]
    task = result.task_position[rows, b]
    goal_error = np.linalg.norm(task - result.goal[b], axis=1)
    margins = [m[rows, b] for m in result.constraint_margins.values()]
    distances = [d[rows, b] for d in result.obstacle_distances.values()]
    boundaries = margins + distances
    min_clearance = min(float(np.min(x)) for x in boundaries) if boundaries else None
    min_margin = min(float(np.min(m)) for m in margins) if margins else None
    control = result.total_control[rows, b]
    names = (*result.state_names, *result.output_names)
    values = np.concatenate([states, result.outputs[rows, b]], axis=1)
    final_goal_error = float(goal_error[-1])
    ok = result.status[b] == "ok"
    return {
        "status": result.status[b],
        "error": result.errors[b],
        "final_time": float(result.final_time[b]),
        "final_goal_error": _finite_or_none(final_goal_error),
        "reached": bool(ok and final_goal_error <= result.goal_tolerance),
        "min_clearance": _finite_or_none(min_clearance) if min_clearance is not None else None,
        "final_clearance": _finite_or_none(min(float(x[-1]) for x in boundaries)) if boundaries else None,
        "collided": bool(any(np.any(d < 0) for d in distances)),
        "max_constraint_violation": max(0.0, -min_margin) if min_margin is not None else 0.0,
        "path_length": _finite_or_none(np.sum(np.linalg.norm(np.diff(task, axis=0), axis=1))),
        "path_jitter": path_jitter(t, task),
        "heading_variation": heading_variation(t, task),
        "peak_control": _finite_or_none(np.max(np.linalg.norm(control, axis=1))),
        "term_peak_control": {
            n: _finite_or_none(np.max(np.linalg.norm(u[rows, b], axis=1))) for n, u in result.term_controls.items()
        },
        "settling_time": settling_time(t, goal_error, SETTLING_BAND * goal_error[0]) if ok else None,
        "state_min": {n: _finite_or_none(v) for n, v in zip(names, values.min(axis=0), strict=True)},
        "state_max": {n: _finite_or_none(v) for n, v in zip(names, values.max(axis=0), strict=True)},
        "final_state": {n: _finite_or_none(v) for n, v in zip(names, values[-1], strict=True)},
        "constraint_min_margin": {n: float(np.min(m[rows, b])) for n, m in result.constraint_margins.items()},
        "obstacle_min_distance": {n: float(np.min(d[rows, b])) for n, d in result.obstacle_distances.items()},
        "obstacle_bounces": {
            n: sign_changes(t, d[rows, b], BOUNCE_DEADBAND) for n, d in result.obstacle_distances.items()
        },
        "term_active_time": {n: active_time(t, u[rows, b]) for n, u in result.term_controls.items()},
    }


def flatten(metrics: dict, prefix: str = "") -> dict:
    """``{"state_min": {"x": 1}}`` -> ``{"state_min.x": 1}`` (for sweep.csv columns)."""
    flat = {}
    for key, value in metrics.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            flat.update(flatten(value, f"{name}."))
        else:
            flat[name] = value
    return flat
