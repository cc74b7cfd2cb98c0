"""Per-point metrics of a simulated batch (the numbers that claims are checked against)."""

from __future__ import annotations

import math

import numpy as np

from pfnav.sim.result import Result

SETTLING_BAND = 0.02  # settling_time: error stays within 2 % of the initial goal distance


def _finite_or_none(value: float) -> float | None:
    value = float(value)
    return value if math.isfinite(value) else None


# The metrics reference (``pfnav list metrics``, the README's table): every column MetricStream.finish
# writes, by name (``<term>``, ``<state>``, ``<constraint>``, ``<obstacle>``: one column per such name). A test
# checks this against the columns a run produces. "Sample" = a recorded sample (``sim.record_dt``).
METRICS: dict[str, str] = {
    "final_time": "s; when the point's integration ended: sim.t_final, or earlier if it stopped "
                  "(sim.stop_at_goal) or failed",
    "final_goal_error": "task units; |task position - controller.goal| at the last sample",
    "reached": "bool; the point ran (status ok) and final_goal_error <= controller.goal_tolerance",
    "settling_time": "s; the arrival time: the first time after which the goal error stays within 2 % of the "
                     "initial goal distance (SETTLING_BAND); null if it never does or the point failed",
    "min_clearance": "task units; the smallest constraint margin or obstacle signed distance (negative: inside) "
                     "over the recorded samples: every integration step unless sim.record_dt is set (steps "
                     "between samples count once the integrator reports them, MetricStream.between); null "
                     "without constraints and obstacles",
    "final_clearance": "task units; the same at the last sample",
    "collided": "bool; some obstacle's signed distance was < 0 (at the same steps as min_clearance; the robot "
                "as a point unless the obstacle is grown by its radius)",
    "max_constraint_violation": "units of the bound; max(0, -smallest constraint margin); 0 without constraints",
    "path_length": "task units; the summed distance between consecutive samples of the task position",
    "path_jitter": "task units / s^2; RMS over the samples of the path's normal (centripetal) acceleration "
                   "(0 on a straight line; see path_jitter())",
    "motion_jitter": "task units / s^2; path_jitter over the samples where the task point moves (speed >= "
                     "MOTION_MIN_SPEED = 0.01 task units/s): the time at rest does not dilute it, so it does not "
                     "depend on the horizon (0 for a path that never moves)",
    "heading_variation": "rad; total turning of a planar path, moves slower than 1 mm/s ignored; null off the plane",
    "peak_control": "control units; the largest |u| (the total control) at a sample",
    "term_peak_control.<term>": "control units; the largest |u_<term>| at a sample",
    "term_active_time.<term>": "s; time during which u_<term> is non-zero",
    "state_min.<state>": "the smallest value of a state or output over the samples",
    "state_max.<state>": "the largest value of a state or output over the samples",
    "final_state.<state>": "a state or output at the last sample",
    "constraint_min_margin.<constraint>": "units of the bound; the smallest margin to the bound (negative: "
                                          "violated)",
    "obstacle_min_distance.<obstacle>": "task units; the smallest signed distance to the obstacle",
    "obstacle_bounces.<obstacle>": "count; sign changes of the distance's rate (rates under 1 mm/s ignored): "
                                   "approach-retreat cycles",
}
# Every sweep row also has `status` (ok | failed) and `error` (the reason), and metrics.json of a single run too.


def metric_family(column: str) -> str:
    """The reference entry of a column: ``state_min.x`` -> ``state_min.<state>``."""
    if column in METRICS:
        return column
    head = column.split(".", 1)[0]
    return next((name for name in METRICS if name.split(".", 1)[0] == head and "." in name), column)


def metrics_table() -> str:
    """The metrics reference as a Markdown table (the README's "Metrics" section is this text)."""
    lines = ["| metric | unit; meaning |", "|---|---|"]
    lines += [f"| `{name}` | {text} |" for name, text in METRICS.items()]
    return "\n".join(lines)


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


HEADING_MIN_SPEED = 1e-3  # m/s: heading_variation ignores slower motion (a path at rest has no heading)
MOTION_MIN_SPEED = 0.01  # task units/s: motion_jitter's samples at rest (motion_metrics' default min_speed)
BOUNCE_DEADBAND = 1e-3  # m/s: obstacle_bounces ignores distance rates below this (settling, noise)


def heading_variation(t: np.ndarray, path: np.ndarray, min_speed: float = HEADING_MIN_SPEED) -> float | None:
    """Total turning [rad] of a planar path ``(T, 2)``: the sum of |change of heading| between consecutive
    first-order velocities (p_i - p_{i-1}) / (t_i - t_{i-1}) that both exceed ``min_speed`` (a path at rest
    adds nothing). Every wiggle adds twice its angle; a straight path gives 0. None unless planar, >= 3
    samples. :class:`MetricStream` accumulates the same sum."""
    if len(t) < 3 or path.shape[1] != 2:
        return None
    velocity = np.diff(path, axis=0) / np.diff(t)[:, None]
    moving = np.linalg.norm(velocity, axis=1) > min_speed
    heading = np.arctan2(velocity[:, 1], velocity[:, 0])
    turn = np.abs(np.angle(np.exp(1j * np.diff(heading))))
    return float(np.sum(turn[moving[1:] & moving[:-1]]))


def sign_changes(t: np.ndarray, values: np.ndarray, deadband: float) -> int:
    """How often the first-order rate of ``values`` changes sign, rates within +-``deadband`` not counting
    as a sign (:class:`MetricStream`'s obstacle_bounces)."""
    rate = np.diff(values) / np.diff(t)
    signs = np.sign(rate[np.abs(rate) > deadband])
    return int(np.sum(signs[1:] != signs[:-1]))


def active_time(t: np.ndarray, control: np.ndarray) -> float:
    """Seconds during which a control ``(T, m)`` is non-zero (sample intervals that start non-zero)."""
    if len(t) < 2:
        return 0.0
    active = np.any(control != 0.0, axis=1)
    return float(np.sum(np.diff(t)[active[:-1]]))


class MetricStream:
    """Per-point metrics of a batch, accumulated sample by sample during the integration.

    Nothing of size (samples x points) is kept: running minima/maxima, sums, the last row where the goal
    error left the settling band, and a 3-sample window for the path's velocity and acceleration (the
    same second-order differences as ``np.gradient``, first order at the ends, see :func:`path_jitter`).
    Point ``b`` counts samples ``0 .. last_row[b]`` only (:meth:`Result.rows`): the integrator sets
    ``last_row`` when a point stops early.
    """

    def __init__(self, t: np.ndarray, batch: int, goal: np.ndarray, goal_tolerance: float, names: dict,
                 energy=None):
        self.t = t
        self.energy = energy  # the work-energy balance of a mechanical plant (pfnav.analysis.energy), or None
        self.goal = goal
        self.goal_tolerance = goal_tolerance
        self.value_names = (*names["states"], *names["outputs"])
        self.term_names = list(names["terms"])
        self.margin_names = list(names["margins"])
        self.distance_names = list(names["distances"])
        self.last_row = np.full(batch, len(t) - 1)
        self.first_end = len(t) - 1  # the smallest last row (a plain int: no reduction per sample)
        self.planar = len(names.get("task", (0, 0))) > 1  # the normal acceleration is 0 on a line
        self.plane = len(names.get("task", (0, 0))) == 2  # heading_variation: the plane only
        self.batch = batch
        inf = np.full(batch, np.inf)
        self.value_min = self.value_max = self.final_values = None
        self.path_length = np.zeros(batch)
        # |total control| and |term k| of the current sample (rows 0 and 1..K), and their running peaks:
        # one (1 + K, B) buffer, so the peaks and the active counts are one array operation each
        self.norms = np.empty((1 + len(self.term_names), batch))
        self.peaks = np.full_like(self.norms, -np.inf)
        self.peak, self.term_peak = self.peaks[0], list(self.peaks[1:])
        steps = np.diff(t)
        # term_active_time: with evenly spaced samples, the count of active intervals times the spacing
        self.spacing = float(steps[0]) if len(steps) and np.allclose(steps, steps[0], rtol=1e-9, atol=0) else None
        self.margin_min = [inf.copy() for _ in self.margin_names]
        self.distance_min = [inf.copy() for _ in self.distance_names]
        self.final_boundary = [np.full(batch, np.nan) for _ in (*self.margin_names, *self.distance_names)]
        self.final_error = np.full(batch, np.nan)
        self.last_outside = np.full(batch, -1)
        self.band = None
        self.normal_sq_sum = np.zeros(batch)
        self.motion_sq_sum, self.motion_count = np.zeros(batch), np.zeros(batch)  # motion_jitter
        self.heading_sum = np.zeros(batch)  # heading_variation
        self.v_first = None  # the last first-order velocity
        self.distance_last = [None for _ in self.distance_names]
        self.bounce_sign = [np.zeros(batch) for _ in self.distance_names]
        self.bounces = [np.zeros(batch) for _ in self.distance_names]
        self.term_active = np.zeros((len(self.term_names), batch))  # active intervals (or seconds)
        self.term_was_active = None
        self.p = []  # the last positions (window of 2)
        self.v = []  # the last velocities (window of 2)
        self.i = -1

    def _within(self, i: int) -> np.ndarray | None:
        """Points whose rows include sample ``i`` (None: every point, the common fast path)."""
        if self.first_end >= i:
            return None
        return self.last_row >= i

    def update(self, i, state, outputs, task, terms, total, margins, distances, work=None) -> None:
        """Sample ``i`` (in order, 0, 1, ...) of the whole batch; ``work`` (B,): the work integral the
        integrator accumulated through its stages (:class:`~pfnav.analysis.energy.EnergyBalance`), if any."""
        assert i == self.i + 1
        self.i = i
        within = self._within(i)
        values = np.concatenate([state, outputs], axis=1) if outputs.shape[1] else state
        error = _norm(task - self.goal)
        if i == 0:
            self.value_min, self.value_max, self.final_values = values.copy(), values.copy(), values.copy()
            self.band = SETTLING_BAND * error
        else:
            _running(np.minimum, self.value_min, values, within)
            _running(np.maximum, self.value_max, values, within)
            _add(self.path_length, _norm(task - self.p[-1]), within)
        boundaries = [*margins, *distances]
        self._current = (values, error, boundaries)
        if i == 0:
            self._finalise(np.ones(self.batch, dtype=bool))
        elif i >= self.first_end:
            self._finalise(self.last_row == i)  # rows that end here give the final values
        outside = error > self.band
        if within is not None:
            outside &= within
        np.copyto(self.last_outside, i, where=outside)
        norms = self.norms
        _norm_into(total, norms[0])
        for k, u in enumerate(terms):
            _norm_into(u, norms[k + 1])
        _running(np.maximum, self.peaks, norms, None if within is None else within[None, :])
        term_norms = norms[1:]
        for low, x in zip([*self.margin_min, *self.distance_min], boundaries, strict=True):
            _running(np.minimum, low, x, within)
        self._events(i, task, term_norms, distances, within)
        if self.energy is not None:
            self.energy.update(i, state, total, within, work=work)
        if self.planar:
            self._jitter(i, task)
        else:
            self.p = [task]

    def between(self, margins, distances) -> None:
        """The boundary values (constraint margins, obstacle distances: lists of (B,)) at an integration step
        after sample ``i`` and before the next one (``sim.record_dt > sim.dt``): they count in min_clearance,
        collided, constraint_min_margin and obstacle_min_distance, which are then exact at every step, not
        only at the samples. A point whose rows have ended (stopped, failed) is left as it is."""
        within = None if self.first_end > self.i else self.last_row > self.i
        for low, x in zip([*self.margin_min, *self.distance_min], [*margins, *distances], strict=True):
            _running(np.minimum, low, x, within)

    def _events(self, i, task, term_norms, distances, within) -> None:
        """term_active_time, obstacle_bounces and heading_variation (first-order differences)."""
        dt = self.t[i] - self.t[i - 1] if i else 0.0
        if i and len(term_norms):
            was_active = self.term_was_active if self.spacing is not None else dt * self.term_was_active
            _add(self.term_active, was_active, None if within is None else within[None, :])
        self.term_was_active = term_norms > 0
        for k, d in enumerate(distances):
            if i:
                rate = (d - self.distance_last[k]) / dt
                sign = np.where(np.abs(rate) > BOUNCE_DEADBAND, np.sign(rate), 0.0)
                last = self.bounce_sign[k]
                _add(self.bounces[k], ((sign != 0) & (last != 0) & (sign != last)).astype(float), within)
                keep = sign != 0 if within is None else (sign != 0) & within
                self.bounce_sign[k] = np.where(keep, sign, last)
            self.distance_last[k] = d
        if self.plane and i:
            v = (task - self.p[-1]) / dt
            if self.v_first is not None:
                moving = (_norm(v) > HEADING_MIN_SPEED) & (_norm(self.v_first) > HEADING_MIN_SPEED)
                turn = np.abs(np.angle(np.exp(1j * (np.arctan2(v[:, 1], v[:, 0])
                                                    - np.arctan2(self.v_first[:, 1], self.v_first[:, 0])))))
                _add(self.heading_sum, np.where(moving, turn, 0.0), within)
            self.v_first = v

    def _finalise(self, rows: np.ndarray) -> None:
        values, error, boundaries = self._current
        _assign(self.final_values, values, rows)
        _assign(self.final_error, error, rows)
        for last, x in zip(self.final_boundary, boundaries, strict=True):
            _assign(last, x, rows)

    def stop(self, points: np.ndarray, final_time: np.ndarray) -> None:
        """Points (mask) that stopped at ``final_time``: their last row is the first sample at or after it."""
        rows = np.searchsorted(self.t, final_time[points] - 1e-12, side="left")
        if self.energy is not None:
            self.energy.stop(points, final_time)
        self.last_row[points] = np.minimum(rows, len(self.t) - 1)
        self.first_end = int(self.last_row.min())
        ended = np.zeros_like(points)
        ended[points] = self.last_row[points] == self.i  # that sample is already in: close its path now
        if ended.any():
            self._finalise(ended)
        if ended.any() and self.i >= 2 and self.planar:
            self._end_terms(self.i, self.p[-1], self.p[-2], ended)

    def _end_terms(self, j: int, p: np.ndarray, p_before: np.ndarray, ending: np.ndarray) -> None:
        """v_j and a_j at a point's last row ``j``, first order; a_{j-1} centred."""
        t, v = self.t, self.v  # v_{j-2}, v_{j-1}
        v_end = (p - p_before) / (t[j] - t[j - 1])
        a_mid = _interior(v[0], v[1], v_end, t[j - 2], t[j - 1], t[j])
        a_end = (v_end - v[1]) / (t[j] - t[j - 1])
        _add(self.normal_sq_sum, _normal_sq(a_mid, v[1]) + _normal_sq(a_end, v_end), ending)
        for a_j, v_j in ((a_mid, v[1]), (a_end, v_end)):
            self._motion(a_j, v_j, ending)

    def _motion(self, a: np.ndarray, v: np.ndarray, within: np.ndarray) -> None:
        """motion_jitter's sums: a_n^2 and the count of the samples that move."""
        moving = _norm(v) >= MOTION_MIN_SPEED
        _add(self.motion_sq_sum, np.where(moving, _normal_sq(a, v), 0.0), within)
        _add(self.motion_count, moving.astype(float), within)

    def _jitter(self, j: int, p: np.ndarray) -> None:
        """Normal accelerations a_n of the path, one sample behind (see :func:`path_jitter`)."""
        t = self.t
        if j >= 1:
            if j == 1:
                v_prev = (p - self.p[-1]) / (t[1] - t[0])  # v_0, first order
            else:
                v_prev = _interior(self.p[-2], self.p[-1], p, t[j - 2], t[j - 1], t[j])  # v_{j-1}
            self.v = [*self.v[-1:], v_prev]
        if j >= 2:
            v = self.v  # v_{j-2}, v_{j-1}
            if j == 2:
                a = (v[1] - v[0]) / (t[1] - t[0])  # a_0, first order
            else:
                a = _interior(self.v_older, v[0], v[1], t[j - 3], t[j - 2], t[j - 1])  # a_{j-2}
            _add(self.normal_sq_sum, _normal_sq(a, v[0]), self.last_row >= j)
            self._motion(a, v[0], self.last_row >= j)
            ending = self.last_row == j
            if ending.any():
                self._end_terms(j, p, self.p[-1], ending)
            self.v_older = v[0]
        self.p = [*self.p[-1:], p]

    def finish(self, final_time: np.ndarray, status: list[str], errors: list[str]) -> dict[str, np.ndarray]:
        """The metrics of every point as columns ``{flat name: (B,) array}`` (NaN: not defined)."""
        ok = np.array([s == "ok" for s in status])
        rows = self.last_row + 1
        t = self.t
        margin_min = np.min(self.margin_min, axis=0) if self.margin_names else None
        boundary_min = [*self.margin_min, *self.distance_min]
        settle = np.where(self.last_outside < 0, t[0], t[np.minimum(self.last_outside + 1, len(t) - 1)])
        settle = np.where((self.last_outside == self.last_row) | ~ok, np.nan, settle)
        nan = np.full(self.batch, np.nan)
        columns: dict[str, np.ndarray] = {
            "final_time": np.asarray(final_time, dtype=float),
            "final_goal_error": self.final_error,
            "reached": ok & (self.final_error <= self.goal_tolerance),
            "min_clearance": np.min(boundary_min, axis=0) if boundary_min else nan,
            "final_clearance": np.min(self.final_boundary, axis=0) if self.final_boundary else nan,
            "collided": np.any(np.array(self.distance_min) < 0, axis=0) if self.distance_names
            else np.zeros(self.batch, dtype=bool),
            "max_constraint_violation": np.maximum(0.0, -margin_min) if margin_min is not None
            else np.zeros(self.batch),
            "path_length": self.path_length,
            "path_jitter": np.where(rows >= 3, np.sqrt(self.normal_sq_sum / rows), np.nan),  # 0 on a line
            "motion_jitter": np.where(rows >= 3, np.sqrt(self.motion_sq_sum / np.maximum(self.motion_count, 1.0)),
                                      np.nan),
            "heading_variation": np.where(rows >= 3, self.heading_sum, np.nan) if self.plane else nan,
            "peak_control": self.peak,
        }
        columns.update({f"term_peak_control.{n}": v for n, v in zip(self.term_names, self.term_peak, strict=True)})
        columns["settling_time"] = settle
        if self.energy is not None:
            columns.update(self.energy.columns())
        for prefix, table in (("state_min", self.value_min), ("state_max", self.value_max),
                              ("final_state", self.final_values)):
            columns.update({f"{prefix}.{n}": table[:, k] for k, n in enumerate(self.value_names)})
        columns.update({f"constraint_min_margin.{n}": v for n, v in zip(self.margin_names, self.margin_min,
                                                                          strict=True)})
        columns.update({f"obstacle_min_distance.{n}": v for n, v in zip(self.distance_names, self.distance_min,
                                                                          strict=True)})
        columns.update({f"obstacle_bounces.{n}": v for n, v in zip(self.distance_names, self.bounces, strict=True)})
        active = self.term_active * self.spacing if self.spacing is not None else self.term_active
        columns.update({f"term_active_time.{n}": v for n, v in zip(self.term_names, active, strict=True)})
        return columns


def _norm(x: np.ndarray) -> np.ndarray:
    """Row norms of ``x (B, d)`` as a new array (:func:`_norm_into` writes them into a given one)."""
    out = np.empty(x.shape[0])
    _norm_into(x, out)
    return out


def _norm_into(x: np.ndarray, out: np.ndarray) -> None:
    if x.shape[1] == 1:
        np.abs(x[:, 0], out=out)
    else:
        np.sqrt(np.sum(x * x, axis=1), out=out)


def _interior(f0, f1, f2, t0, t1, t2):
    """np.gradient's second-order difference at the middle of three unevenly spaced samples."""
    hd, hs = t1 - t0, t2 - t1
    return -hs / (hd * (hd + hs)) * f0 + (hs - hd) / (hd * hs) * f1 + hd / (hs * (hd + hs)) * f2


def _normal_sq(a: np.ndarray, v: np.ndarray) -> np.ndarray:
    """|a - (a . v^) v^|^2, zero where the path is at rest."""
    speed = np.sqrt(np.sum(v * v, axis=1, keepdims=True))
    moving = speed > 1e-12
    unit = np.divide(v, speed, out=np.zeros_like(v), where=moving)
    normal = a - np.sum(a * unit, axis=1, keepdims=True) * unit
    return np.where(moving[:, 0], np.sum(normal * normal, axis=1), 0.0)


def _running(op, acc: np.ndarray, x: np.ndarray, within) -> None:
    if within is None:
        op(acc, x, out=acc)
    else:
        mask = within if within.ndim == x.ndim else within[:, None]  # 1-D points mask, or pre-shaped
        acc[...] = np.where(mask, op(acc, x), acc)


def _add(acc: np.ndarray, x: np.ndarray, within) -> None:
    if within is None:
        acc += x
    else:
        acc += np.where(within, x, 0.0)


def _assign(target: np.ndarray, x: np.ndarray, where: np.ndarray) -> None:
    np.copyto(target, x, where=where if x.ndim == 1 else where[:, None])


def columns_to_points(columns: dict[str, np.ndarray], status: list[str], errors: list[str]) -> list[dict]:
    """Nested metric dicts per point (for metrics.json); NaN and infinities become None."""
    names = list(columns)
    lists = [_plain(columns[n]) for n in names]
    points = []
    for b, (state, error) in enumerate(zip(status, errors, strict=True)):
        point: dict = {"status": state, "error": error}
        for name, values in zip(names, lists, strict=True):
            put_nested(point, name.split(".", 1) if name.split(".")[0] in NESTED else [name], values[b])
        points.append(point)
    return points


def put_nested(node: dict, keys: list[str], value) -> None:
    """``node[k1][k2]...[kn] = value``, creating the inner dicts."""
    *parents, leaf = keys
    for key in parents:
        node = node.setdefault(key, {})
    node[leaf] = value


NESTED = ("term_peak_control", "state_min", "state_max", "final_state", "constraint_min_margin",
          "obstacle_min_distance", "obstacle_bounces", "term_active_time")


def _plain(values: np.ndarray) -> list:
    """Python values of a metric column: bools stay bools, non-finite floats become None."""
    if values.dtype == bool:
        return values.tolist()
    values = values.astype(float)
    if np.isfinite(values).all():  # the common case, without a Python test per value
        return values.tolist()
    return [v if math.isfinite(v) else None for v in values.tolist()]


def result_columns(result: Result) -> dict[str, np.ndarray]:
    """:class:`MetricStream` over the stored samples of a :class:`Result` (cached on the result)."""
    cached = getattr(result, "_metric_columns", None)
    if cached is not None:
        return cached
    names = {"states": result.state_names, "outputs": result.output_names, "terms": list(result.term_controls),
             "task": range(result.task_position.shape[2]),
             "margins": list(result.constraint_margins), "distances": list(result.obstacle_distances)}
    stream = MetricStream(result.t, result.batch_size, result.goal, result.goal_tolerance, names)
    stream.last_row = np.array([result.rows(b).stop - 1 for b in range(result.batch_size)])
    for i in range(len(result.t)):
        stream.update(i, result.states[i], result.outputs[i], result.task_position[i],
                      [u[i] for u in result.term_controls.values()], result.total_control[i],
                      [m[i] for m in result.constraint_margins.values()],
                      [d[i] for d in result.obstacle_distances.values()])
    columns = stream.finish(result.final_time, result.status, result.errors)
    result._metric_columns = columns
    return columns


@np.errstate(all="ignore")  # a diverged point's overflow is reported by its status and None values, not warnings
def point_metrics(result: Result, b: int) -> dict:
    """The metrics of batch row ``b`` (nested, JSON-ready)."""
    columns = result_columns(result)
    row = {name: values[b : b + 1] for name, values in columns.items()}
    return columns_to_points(row, [result.status[b]], [result.errors[b]])[0]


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
