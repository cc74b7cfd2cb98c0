"""The compiled engine: a chunk's whole RK4 integration as one jax program (``lax.scan`` over samples).

The components are the same objects the numpy engine runs (:mod:`pfnav.arrays`): the built
:class:`~pfnav.sim.system.System` is split into its numeric arrays (per-point parameters, precomputed
fields: the program's arguments) and its structure (types, spec constants: the program's cache key), so
one compile serves every chunk, and every config of one process with the same structure. What the numpy
engine does step by step is done here in the carry of the scan, with the same formulas:

- RK4 steps, ``sim.every`` per sample (a ``fori_loop``), per-point stop masks (goal reached, non-finite
  state, step doubling every ``DOUBLING_EVERY`` steps, :mod:`pfnav.sim.simulate`);
- the streamed metrics of :class:`~pfnav.analysis.metrics.MetricStream` as a functional carry, finished by
  ``MetricStream.finish`` (one definition of every metric column);
- the samples of the kept rows (``keep``) as the scan's outputs.

Samples go in blocks of ``BLOCK`` (a fixed shape: one compile for any horizon); between blocks the host
stops early once every point has stopped and no row is kept. The numpy engine stays the reference: the
parity tests run every registered component on both.
"""

from __future__ import annotations

import collections
import functools
import os
import sys
import types
from pathlib import Path

import numpy as np

from pfnav.analysis.energy import EnergyBalance, energy_balance, energy_model
from pfnav.analysis.metrics import BOUNCE_DEADBAND, HEADING_MIN_SPEED, MOTION_MIN_SPEED, MetricStream
from pfnav.sim.result import Result
from pfnav.sim.simulate import DOUBLING_EVERY, DOUBLING_LIMIT, BatchRun, record_times
from pfnav.sim.system import System

PAD = 16  # batches are padded to a multiple of this many rows (see run_batch_compiled)
BLOCK = 512  # samples per compiled call (fixed: the program's shape does not depend on the horizon)
OK, NON_FINITE, UNRESOLVED = 0, 1, 2


class NotCompilable(Exception):
    """The system cannot be traced by jax (a component not written against :mod:`pfnav.arrays`)."""


# ---------------------------------------------------------------------------------------------- set-up
class DeferredSignals:
    """SIGINT/SIGTERM held while jax imports, compiles or runs, then delivered at a safe point (between
    blocks, or on leaving): a KeyboardInterrupt raised inside jax's C++ code (its gc callback, a compile)
    crashed the process (SIGSEGV) or was swallowed, so Ctrl-C did not exit 130. Only Python handlers are
    deferred: an ignored signal (a sweep worker's SIGINT) or the default action stays as it is."""

    SIGNALS = ("SIGINT", "SIGTERM")

    def __init__(self):
        self.pending: list = []
        self.previous: dict = {}

    def __enter__(self):
        import signal
        import threading

        if threading.current_thread() is threading.main_thread():
            for name in self.SIGNALS:
                number = getattr(signal, name)
                handler = signal.getsignal(number)
                if callable(handler):
                    self.previous[number] = handler
                    signal.signal(number, lambda signum, frame: self.pending.append((signum, frame)))
        return self

    def deliver(self) -> None:
        """Call the held signals' own handlers now (they raise: KeyboardInterrupt, the runner's exit)."""
        while self.pending:
            signum, frame = self.pending.pop(0)
            self.previous[signum](signum, frame)

    def __exit__(self, *exc):
        import signal

        for number, handler in self.previous.items():
            signal.signal(number, handler)
        if exc[0] is None:
            self.deliver()
        return False


@functools.cache
def jax_modules():
    """Import jax once, in float64, with the persistent compilation cache (``PFNAV_COMPILE_CACHE``)."""
    import jax

    jax.config.update("jax_enable_x64", True)
    _enable_cache(jax)
    import jax.numpy as jnp

    return jax, jnp


def cache_dir() -> Path | None:
    """The persistent compile cache: ``$PFNAV_COMPILE_CACHE`` (``0``/``off``: none), else the user's cache
    dir (``$XDG_CACHE_HOME`` or ``~/.cache``) ``/pfnav/jax``."""
    setting = os.environ.get("PFNAV_COMPILE_CACHE", "")
    if setting.lower() in ("0", "off", "false", "no"):
        return None
    if setting:
        return Path(setting)
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "pfnav" / "jax"


def _enable_cache(jax) -> None:
    """A cache that cannot be used (read-only, full, corrupt) costs one warning line, never a run."""
    path = cache_dir()
    if path is None:
        return
    try:
        path.mkdir(parents=True, exist_ok=True)
        probe = path / ".writable"
        probe.write_text("ok")
        probe.unlink()
        jax.config.update("jax_compilation_cache_dir", str(path))
        jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.0)
        jax.config.update("jax_persistent_cache_min_entry_size_bytes", 0)
    except Exception as exc:  # noqa: BLE001 - any failure only turns the cache off
        print(f"warning: compile cache {path} not used ({type(exc).__name__}: {exc}); compiling in memory",
              file=sys.stderr)


def device_name() -> str:
    jax, _ = jax_modules()
    device = jax.devices()[0]
    return f"{device.platform}:{getattr(device, 'device_kind', '')}"


# ------------------------------------------------------------------------ the system as arrays + structure
class _Leaf:
    __slots__ = ("index",)

    def __init__(self, index: int):
        self.index = index


_CONSTANT_TYPES = (int, float, complex, str, bytes, bool, type(None), np.generic, type, types.FunctionType,
                   types.BuiltinFunctionType, types.MethodType, types.ModuleType, functools.partial, range, slice,
                   frozenset)


def split(obj, memo: dict, leaves: list):
    """A template of ``obj`` with every numeric numpy array replaced by a :class:`_Leaf` (appended to
    ``leaves``); shared objects stay shared. Pydantic specs and other constants are kept as they are."""
    key = id(obj)
    if key in memo:
        return memo[key]
    if isinstance(obj, np.ndarray) and obj.dtype.kind in "fiub":
        node = _Leaf(len(leaves))
        leaves.append(obj)
    elif isinstance(obj, _CONSTANT_TYPES) or _is_pydantic(obj):
        node = obj
    elif isinstance(obj, list):
        node = []
        memo[key] = node
        node.extend(split(x, memo, leaves) for x in obj)
    elif type(obj) is tuple:
        node = tuple(split(x, memo, leaves) for x in obj)
    elif isinstance(obj, dict):
        node = {}
        memo[key] = node
        node.update((k, split(v, memo, leaves)) for k, v in obj.items())
    elif hasattr(obj, "__dict__") and not isinstance(obj, np.ndarray):
        node = object.__new__(type(obj))
        memo[key] = node
        node.__dict__.update({k: split(v, memo, leaves) for k, v in vars(obj).items()})
    else:
        raise NotCompilable(f"cannot pass a {type(obj).__name__} into the compiled program")
    memo[key] = node
    return node


def _is_pydantic(obj) -> bool:
    return hasattr(type(obj), "model_fields") and hasattr(obj, "model_dump")


def rebuild(template, leaves, memo: dict | None = None):
    """``template`` with its leaves replaced by ``leaves`` (new objects; the template is untouched)."""
    memo = {} if memo is None else memo
    key = id(template)
    if key in memo:
        return memo[key]
    if isinstance(template, _Leaf):
        return leaves[template.index]
    if isinstance(template, list):
        node = []
        memo[key] = node
        node.extend(rebuild(x, leaves, memo) for x in template)
        return node
    if type(template) is tuple:
        return tuple(rebuild(x, leaves, memo) for x in template)
    if isinstance(template, dict):
        node = {}
        memo[key] = node
        node.update((k, rebuild(v, leaves, memo)) for k, v in template.items())
        return node
    if isinstance(template, _CONSTANT_TYPES) or _is_pydantic(template):
        return template
    node = object.__new__(type(template))
    memo[key] = node
    node.__dict__.update({k: rebuild(v, leaves, memo) for k, v in vars(template).items()})
    return node


def fingerprint(template, leaves, memo: dict | None = None):
    """A hashable description of the structure: types, constants, leaf shapes (the compile cache key)."""
    memo = {} if memo is None else memo
    key = id(template)
    if key in memo:
        return ("ref", memo[key])
    if isinstance(template, _Leaf):
        leaf = leaves[template.index]
        return ("leaf", leaf.shape, leaf.dtype.str)
    if isinstance(template, (list, tuple)):
        memo[key] = len(memo)
        return (type(template).__name__, tuple(fingerprint(x, leaves, memo) for x in template))
    if isinstance(template, dict):
        memo[key] = len(memo)
        return ("dict", tuple((repr(k), fingerprint(v, leaves, memo)) for k, v in template.items()))
    if isinstance(template, (types.FunctionType, types.MethodType, functools.partial)):
        return ("function", id(template))
    if isinstance(template, _CONSTANT_TYPES) or _is_pydantic(template):
        return (type(template).__qualname__, repr(template))
    memo[key] = len(memo)
    return (type(template).__module__, type(template).__qualname__, _methods(type(template)),
            tuple((k, fingerprint(v, leaves, memo)) for k, v in vars(template).items()))


def _methods(cls) -> tuple:
    """The identities of a class's functions (its MRO's): a method replaced at run time (a test's monkeypatch,
    a reloaded module) is another program."""
    return tuple((name, id(value)) for base in cls.__mro__[:-1] for name, value in vars(base).items()
                 if callable(value) or isinstance(value, (property, staticmethod, classmethod)))


# ------------------------------------------------------------------------------------------- the program
def _program(template, n_keep: int, planar: bool, plane: bool, stop_at_goal: bool, uniform: bool):
    """The jitted block function for one structure (see :func:`_compiled`)."""
    jax, jnp = jax_modules()
    lax = jax.lax

    def norm(x):
        return jnp.abs(x[:, 0]) if x.shape[1] == 1 else jnp.sqrt(jnp.sum(x * x, axis=1))

    def interior(f0, f1, f2, t0, t1, t2):
        hd, hs = t1 - t0, t2 - t1
        return -hs / (hd * (hd + hs)) * f0 + (hs - hd) / (hd * hs) * f1 + hd / (hs * (hd + hs)) * f2

    def normal_sq(a, v):
        speed = jnp.sqrt(jnp.sum(v * v, axis=1, keepdims=True))
        moving = speed > 1e-12
        unit = jnp.where(moving, v / jnp.where(moving, speed, 1.0), 0.0)
        normal = a - jnp.sum(a * unit, axis=1, keepdims=True) * unit
        return jnp.where(moving[:, 0], jnp.sum(normal * normal, axis=1), 0.0)

    def motion(a, v):
        """motion_jitter's a_n^2 and count at a sample (MetricStream._motion)."""
        moving = norm(v) >= MOTION_MIN_SPEED
        return jnp.where(moving, normal_sq(a, v), 0.0), moving.astype(float)

    def block(leaves, carry, times, settings):
        system: System = rebuild(template, leaves)
        plant = system.plant
        energy = energy_model(plant)
        dt, every, n_steps, n_samples, speed_tolerance, keep = settings

        def rate(t, x, control):
            """(x', q' . u - P_loss) under ``control``: the power only for a plant with an energy model."""
            if energy is None:
                return plant.derivative(t, x, control), jnp.zeros(x.shape[0])
            return plant.derivative(t, x, control), energy.power(t, x, control)

        @jax.jit  # traced once for every stage that calls it: half the tracing and lowering
        def derivative(t, x):
            return rate(t, x, system.control(t, x))

        def rk4(t, x, h, k1, p1):
            """One RK4 step of the state and of the work integral (the same stages: EnergyBalance)."""
            k2, p2 = derivative(t + h / 2, x + h / 2 * k1)
            k3, p3 = derivative(t + h / 2, x + h / 2 * k2)
            k4, p4 = derivative(t + h, x + h * k3)
            return x + h / 6 * (k1 + 2.0 * (k2 + k3) + k4), h / 6 * (p1 + 2.0 * (p2 + p3) + p4)

        def row_max_abs(values):
            return jnp.max(jnp.abs(values), axis=1)

        def one_step(s, c, first_stage=None):
            """Step ``s`` (from t = (s - 1) dt); ``first_stage``: RK4's k1 and power if known (a sample's)."""
            state, active, final_time, code, mismatch_at, two_back, two_back_rate, step_min, work = c
            t = (s - 1) * dt
            valid = s <= n_steps
            live = active & valid
            k1, p1 = derivative(t, state) if first_stage is None else first_stage
            proposed, increment = rk4(t, state, dt, k1, p1)
            finite = jnp.all(jnp.isfinite(proposed), axis=1)
            failed = live & ~finite
            final_time = jnp.where(failed, t, final_time)
            code = jnp.where(failed, NON_FINITE, code)
            live = live & finite

            def doubled(_):
                one, _ = rk4(t - dt, two_back, 2 * dt, two_back_rate, jnp.zeros(state.shape[0]))
                return row_max_abs(proposed - one) / jnp.maximum(1.0, row_max_abs(proposed))

            check = (s % DOUBLING_EVERY == 0) & valid
            mismatch = lax.cond(check, doubled, lambda _: jnp.zeros(state.shape[0]), None)
            unresolved = live & check & ~(mismatch <= DOUBLING_LIMIT)
            final_time = jnp.where(unresolved, t, final_time)
            code = jnp.where(unresolved, UNRESOLVED, code)
            mismatch_at = jnp.where(unresolved, mismatch, mismatch_at)
            live = live & ~unresolved
            two_back = jnp.where(valid, state, two_back)
            two_back_rate = jnp.where(valid, k1, two_back_rate)
            state = jnp.where(live[:, None], proposed, state)
            work = jnp.where(live, work + increment, work)
            active = jnp.where(valid, live, active)
            if stop_at_goal:
                error = norm(plant.task_position(state) - system.goal)
                speed = norm(plant.task_velocity(state))
                arrived = active & valid & (error < system.goal_tolerance) & (speed < speed_tolerance)
                final_time = jnp.where(arrived, s * dt, final_time)
                active = active & ~arrived
            if step_min:  # boundaries between samples (MetricStream.between): exact min_clearance
                between = valid & (s % every != 0)
                step_min = [jnp.where(between, jnp.minimum(low, x), low)
                            for low, x in zip(step_min, boundaries(s * dt, state), strict=True)]
            return state, active, final_time, code, mismatch_at, two_back, two_back_rate, step_min, work

        def boundaries(t, x):
            task = plant.task_position(x)
            return [c.margin(x) for c in system.constraints] + [o.signed_distance(task, t) for o in system.obstacles]

        def observe(t, x):
            terms = [term(t, x) for term in system.terms]
            total = system.total(x, terms)
            outputs, task = plant.outputs(x), plant.task_position(x)
            margins = [c.margin(x) for c in system.constraints]
            distances = [o.signed_distance(task, t) for o in system.obstacles]
            return terms, total, outputs, task, margins, distances

        def sample(c, time_row):
            integ, m, first_stage = c
            i, t_i, t_1, t_2, t_3 = time_row
            first = (i - 1) * every + 1

            def interval_step(s, integ):
                """The interval's first step starts from the last sample, whose control is known (as numpy's);
                a cond rather than a first step of its own: the step's code once in the program, a third
                less to compile and to load from the cache."""
                stage = lax.cond(s == first, lambda: first_stage, lambda: derivative((s - 1) * dt, integ[0]))
                return one_step(s, integ, stage)

            integ = lax.fori_loop(first, first + every, interval_step, integ)
            state, final_time = integ[0], integ[2]
            terms, total, outputs, task, margins, distances = observe(t_i, state)
            first_stage = rate((first + every - 1) * dt, state, total)
            m, kept = _update(m, i, (t_i, t_1, t_2, t_3), n_samples, final_time, state, terms, total, outputs,
                              task, margins, distances, integ[7])
            integ = (*integ[:7], [jnp.full_like(low, jnp.inf) for low in integ[7]], integ[8])
            if "energy" in m:  # the work-energy balance: EnergyBalance.update, traced
                balance = object.__new__(EnergyBalance)
                balance.__dict__.update(m["energy"], model=energy, final_time=final_time)
                within = (t_1 < final_time - 1e-12) & (i < n_samples)
                balance.update(i, state, total, within, work=integ[8], times=(t_i, t_1, t_2))
                m = {**m, "energy": {k: getattr(balance, k) for k in m["energy"]}}
            picked = (state[keep], outputs[keep], task[keep], [u[keep] for u in terms], total[keep],
                      [x[keep] for x in margins], [x[keep] for x in distances]) if n_keep else ()
            return (integ, m, first_stage), picked

        return lax.scan(sample, carry, times)

    def _update(m, i, times, n_samples, final_time, state, terms, total, outputs, task, margins, distances,
                step_min):
        t_i, t_1, t_2, t_3 = times
        # one (B,) array per quantity: 1-D updates fuse into a few loops (stacked (K, B) ones did not)
        values = [state[:, k] for k in range(state.shape[1])] + [outputs[:, k] for k in range(outputs.shape[1])]
        within = (t_1 < final_time - 1e-12) & (i < n_samples)
        error = norm(task - m["goal"])
        m = dict(m)
        m["value_min"] = [jnp.where(within, jnp.minimum(a, v), a) for a, v in zip(m["value_min"], values, strict=True)]
        m["value_max"] = [jnp.where(within, jnp.maximum(a, v), a) for a, v in zip(m["value_max"], values, strict=True)]
        m["final_values"] = [jnp.where(within, v, a) for a, v in zip(m["final_values"], values, strict=True)]
        m["final_error"] = jnp.where(within, error, m["final_error"])
        p1 = m["p1"]
        m["path_length"] = m["path_length"] + jnp.where(within, norm(task - p1), 0.0)
        boundaries = [*margins, *distances]
        m["boundary_min"] = [jnp.where(within, jnp.minimum(jnp.minimum(low, x), between), low)
                             for low, x, between in zip(m["boundary_min"], boundaries, step_min, strict=True)]
        m["final_boundary"] = [jnp.where(within, x, last) for last, x in zip(m["final_boundary"], boundaries,
                                                                              strict=True)]
        m["last_outside"] = jnp.where((error > m["band"]) & within, i, m["last_outside"])
        norms = [norm(total), *[norm(u) for u in terms]]
        m["peaks"] = [jnp.where(within, jnp.maximum(a, x), a) for a, x in zip(m["peaks"], norms, strict=True)]
        term_norms = norms[1:]
        dt_i = t_i - t_1
        if len(terms):
            was = m["term_was_active"] if uniform else [dt_i * x for x in m["term_was_active"]]
            m["term_active"] = [a + jnp.where(within, x, 0.0) for a, x in zip(m["term_active"], was, strict=True)]
            m["term_was_active"] = [(x > 0).astype(float) for x in term_norms]
        signs, bounces = [], []
        for d, d_last, last, count in zip(distances, m["distance_last"], m["bounce_sign"], m["bounces"],
                                          strict=True):
            rate = (d - d_last) / dt_i
            sign = jnp.where(jnp.abs(rate) > BOUNCE_DEADBAND, jnp.sign(rate), 0.0)
            bounces.append(count + jnp.where(within & (sign != 0) & (last != 0) & (sign != last), 1.0, 0.0))
            signs.append(jnp.where((sign != 0) & within, sign, last))
        m["bounce_sign"], m["bounces"], m["distance_last"] = signs, bounces, list(distances)
        if plane:
            v = (task - p1) / dt_i
            vf = m["v_first"]
            moving = (norm(v) > HEADING_MIN_SPEED) & (norm(vf) > HEADING_MIN_SPEED) & (i >= 2)
            turn = jnp.abs(jnp.angle(jnp.exp(1j * (jnp.arctan2(v[:, 1], v[:, 0]) - jnp.arctan2(vf[:, 1], vf[:, 0])))))
            m["heading_sum"] = m["heading_sum"] + jnp.where(moving & within, turn, 0.0)
            m["v_first"] = v
        if planar:
            p2 = m["p2"]
            # v_{i-1}: first order at i = 1, else np.gradient's centred difference
            v_prev = jnp.where(i == 1, (task - p1) / (t_i - t_1), interior(p2, p1, task, t_2, t_1, t_i))
            va, vb = m["vb"], v_prev  # v_{i-2}, v_{i-1}
            a = jnp.where(i == 2, (vb - va) / (t_1 - t_2), interior(m["v_older"], va, vb, t_3, t_2, t_1))
            regular = within & (i >= 2)
            m["normal_sq_sum"] = m["normal_sq_sum"] + jnp.where(regular, normal_sq(a, va), 0.0)
            sq, count = motion(a, va)
            m["motion_sq_sum"] = m["motion_sq_sum"] + jnp.where(regular, sq, 0.0)
            m["motion_count"] = m["motion_count"] + jnp.where(regular, count, 0.0)
            v_end = (task - p1) / (t_i - t_1)  # the end terms, were row i the point's last (added at finish)
            a_mid = interior(va, vb, v_end, t_2, t_1, t_i)
            a_end = (v_end - vb) / (t_i - t_1)
            end = normal_sq(a_mid, vb) + normal_sq(a_end, v_end)
            m["pending_end"] = jnp.where(regular, end, m["pending_end"])
            (sq_mid, count_mid), (sq_end, count_end) = motion(a_mid, vb), motion(a_end, v_end)
            m["pending_motion_sq"] = jnp.where(regular, sq_mid + sq_end, m["pending_motion_sq"])
            m["pending_motion_count"] = jnp.where(regular, count_mid + count_end, m["pending_motion_count"])
            m["v_older"] = jnp.where(i >= 2, va, m["v_older"])
            m["vb"] = v_prev
            m["p2"] = p1
        m["p1"] = task
        return m, None

    return jax.jit(block)


# structure key -> jitted block function (the template is read only when tracing), the most recent last.
# Bounded: each loaded executable holds ~340 memory mappings (XLA's CPU runtime maps every kernel's
# sections), and at Linux's default vm.max_map_count (65,530) the ~190th program of one process aborted
# it ("LLVM ERROR: Unable to allocate section memory"; `pfnav power` runs hundreds). A program dropped
# here is freed with its executable; needed again, it is read back from the persistent cache.
_PROGRAMS: collections.OrderedDict = collections.OrderedDict()
PROGRAMS_KEPT = 48


def _compiled(key, template, n_keep, planar, plane, stop_at_goal, uniform):
    if key in _PROGRAMS:
        _PROGRAMS.move_to_end(key)
        return _PROGRAMS[key]
    _PROGRAMS[key] = _program(template, n_keep, planar, plane, stop_at_goal, uniform)
    while len(_PROGRAMS) > PROGRAMS_KEPT:
        _PROGRAMS.popitem(last=False)
    return _PROGRAMS[key]


# ------------------------------------------------------------------------------------------- the driver
def run_batch_compiled(system: System, sim, keep: np.ndarray | None = None) -> BatchRun:
    """:func:`pfnav.sim.simulate.run_batch` for ``sim.integrator == "rk4"`` (signals held: DeferredSignals)."""
    with DeferredSignals() as signals:
        return _run_batch_compiled(system, sim, keep, signals)


def _run_batch_compiled(system: System, sim, keep: np.ndarray | None, signals: DeferredSignals) -> BatchRun:
    """:func:`pfnav.sim.simulate.run_batch` for ``sim.integrator == "rk4"``, as one compiled program.

    The batch is padded to a multiple of ``PAD`` rows (the last point repeated; ``System.padded``): XLA's
    code for a ragged tail can round differently from its vector loop, and a point's bits must not depend
    on the batch it was integrated in (the sweep's workers and chunking)."""
    batch = system.initial.shape[0]
    keep = np.arange(batch) if keep is None else np.asarray(keep, dtype=int)
    if batch % PAD and system.padded is not None:
        run = _run(system.padded(-(-batch // PAD) * PAD), sim, keep, signals)
        return _cut(run, batch)
    return _run(system, sim, keep, signals)


def _cut(run: BatchRun, batch: int) -> BatchRun:
    return BatchRun(run.t, run.final_time[:batch], run.status[:batch], run.errors[:batch],
                    {name: values[:batch] for name, values in run.metrics.items()}, run.kept, run.result)


def _run(system: System, sim, keep: np.ndarray, signals: DeferredSignals | None = None) -> BatchRun:
    jax, jnp = jax_modules()
    leaves: list = []
    template = split(system.unpadded(), {}, leaves)
    t_samples, n_steps, every = record_times(sim)
    n_samples = len(t_samples)
    plant = system.plant
    batch = system.initial.shape[0]
    n_task = len(plant.task_names)
    planar, plane = n_task > 1, n_task == 2
    uniform = bool(np.allclose(np.diff(t_samples), t_samples[1] - t_samples[0], rtol=1e-9, atol=0)) \
        if n_samples > 1 else True
    key = (fingerprint(template, leaves), batch, len(keep), sim.stop_at_goal, uniform)
    program = _compiled(key, template, len(keep), planar, plane, sim.stop_at_goal, uniform)

    state0 = np.asarray(system.initial, dtype=float)
    with np.errstate(all="ignore"):
        terms0 = system.control_terms(t_samples[0], state0)
        total0 = system.total(state0, terms0)
        outputs0, task0 = plant.outputs(state0), plant.task_position(state0)
        margins0 = [c.margin(state0) for c in system.constraints]
        distances0 = [o.signed_distance(task0, t_samples[0]) for o in system.obstacles]
        stream = MetricStream(t_samples, batch, system.goal, system.goal_tolerance, _names(system),
                              energy=energy_balance(plant, sim, t_samples, batch))
        stream.update(0, state0, outputs0, task0, terms0, total0, margins0, distances0)
    m = _initial_metrics(stream, system, state0, task0, terms0, distances0, planar, plane)
    if stream.energy is not None:
        m["energy"] = {k: getattr(stream.energy, k) for k in EnergyBalance.CARRY if k != "final_time"}
    integ = (state0, np.ones(batch, bool), np.full(batch, np.inf), np.zeros(batch, np.int32), np.zeros(batch),
             state0, np.zeros_like(state0), [np.full(batch, np.inf) for _ in (*system.constraints, *system.obstacles)],
             np.zeros(batch))
    with np.errstate(all="ignore"):  # RK4's first stage of step 1: the control of sample 0
        energy = stream.energy.model if stream.energy is not None else None
        power0 = energy.power(0.0, state0, total0) if energy is not None else np.zeros(batch)
        first_stage = (np.asarray(plant.derivative(0.0, state0, total0), dtype=float), np.asarray(power0, dtype=float))
    carry = (integ, m, first_stage)  # numpy arrays go into the program as they are (no compiled copies)
    settings = (float(sim.dt), int(every), int(n_steps), int(n_samples), float(sim.goal_speed_tolerance),
                np.asarray(keep, dtype=np.int64))
    n_intervals = -(-n_steps // every)  # sample intervals, the last maybe partial (steps past the last sample)
    kept_blocks = []
    device_leaves = list(leaves)
    for start in range(1, n_intervals + 1, BLOCK):
        i = np.arange(start, start + BLOCK)
        t_of = np.concatenate([t_samples, (np.arange(n_samples, n_samples + BLOCK + 4)) * every * sim.dt])
        rows = (i, t_of[np.minimum(i, len(t_of) - 1)], t_of[i - 1], t_of[np.maximum(i - 2, 0)],
                t_of[np.maximum(i - 3, 0)])
        try:
            carry, picked = program(device_leaves, carry, rows, settings)
        except NotCompilable:
            raise
        except Exception as exc:  # noqa: BLE001 - tracing errors of a component not written for jax
            if start == 1 and _is_trace_error(exc):
                first = str(exc).splitlines()[0] if str(exc) else ""
                raise NotCompilable(f"{_culprit(exc)} is not written for jax ({type(exc).__name__}: {first[:160]})") \
                    from exc
            raise
        if signals is not None:
            signals.deliver()  # a safe point: between two compiled calls
        if len(keep):
            kept_blocks.append(jax.device_get(picked))
        elif not bool(np.any(np.asarray(carry[0][1]))):  # every point stopped: later samples count for none
            break
    integ, m, _ = jax.device_get(carry)
    sample0 = (state0, outputs0, task0, terms0, total0, margins0, distances0)
    return _finish(system, sim, stream, integ, m, t_samples, keep, kept_blocks, n_samples, planar, sample0)


def _culprit(exc: Exception) -> str:
    """The component module whose code failed to trace: the innermost pfnav frame outside the engine."""
    import traceback

    modules = [frame.f_code.co_filename for frame, _ in traceback.walk_tb(exc.__traceback__)]
    mine = [f for f in modules if "/pfnav/" in f and not f.endswith(("/sim/compiled.py", "/sim/system.py",
                                                                     "/arrays.py"))]
    if not mine:
        return "a component"
    return "pfnav." + mine[-1].split("/pfnav/", 1)[1].removesuffix(".py").replace("/", ".")


def _is_trace_error(exc: Exception) -> bool:
    module = type(exc).__module__
    return module.startswith("jax") or isinstance(exc, (TypeError, ValueError, AttributeError, IndexError,
                                                        NotImplementedError))


def _names(system: System) -> dict:
    plant = system.plant
    return {"states": plant.state_names, "outputs": plant.output_names, "terms": system.term_names,
            "task": plant.task_names, "margins": [c.name for c in system.constraints],
            "distances": [o.name for o in system.obstacles]}


def _initial_metrics(stream, system, state0, task0, terms0, distances0, planar, plane) -> dict:
    """The carry after sample 0, taken from the numpy stream that processed it (one definition)."""
    batch = state0.shape[0]
    zeros = np.zeros((batch, len(system.plant.task_names)))
    m = {
        "goal": np.asarray(system.goal, dtype=float),
        "band": stream.band,
        "value_min": list(stream.value_min.T), "value_max": list(stream.value_max.T),
        "final_values": list(stream.final_values.T),
        "final_error": stream.final_error, "path_length": stream.path_length,
        "boundary_min": [*stream.margin_min, *stream.distance_min],
        "final_boundary": list(stream.final_boundary),
        "last_outside": stream.last_outside.astype(np.int64),
        "term_active": list(stream.term_active), "peaks": list(stream.peaks),
        "term_was_active": list((stream.norms[1:] > 0).astype(float)),
        "distance_last": [np.asarray(d, dtype=float) for d in distances0],
        "bounce_sign": list(stream.bounce_sign), "bounces": list(stream.bounces),
        "p1": np.asarray(task0, dtype=float),
    }
    if plane:
        m["heading_sum"], m["v_first"] = stream.heading_sum, zeros.copy()
    if planar:
        m.update(motion_sq_sum=stream.motion_sq_sum, motion_count=stream.motion_count,
                 pending_motion_sq=np.zeros(batch), pending_motion_count=np.zeros(batch))
        m.update(normal_sq_sum=stream.normal_sq_sum, pending_end=np.zeros(batch), p2=zeros.copy(),
                 vb=zeros.copy(), v_older=zeros.copy())
    return {k: (np.array(v) if not isinstance(v, list) else [np.array(x) for x in v]) for k, v in m.items()}


def _finish(system, sim, stream: MetricStream, integ, m, t_samples, keep, kept_blocks, n_samples, planar, sample0):
    state, active, final_time, code, mismatch, *_ = (np.asarray(x) for x in integ)
    batch = state.shape[0]
    status, errors = ["ok"] * batch, [""] * batch
    for b in np.flatnonzero(code == NON_FINITE):
        status[b], errors[b] = "failed", f"non-finite state at t = {final_time[b] + sim.dt:.6g}"
    for b in np.flatnonzero(code == UNRESOLVED):
        status[b], errors[b] = "failed", (
            f"RK4 step dt = {sim.dt:g} does not resolve the dynamics (unstable) at t = {final_time[b] + sim.dt:.6g}: "
            f"one step of 2 dt and two of dt differ by {mismatch[b]:.3g} x max(1, |state|) (limit "
            f"{DOUBLING_LIMIT}); reduce sim.dt or use solve_ivp")
    stopped = np.isfinite(final_time)
    final_time = np.where(stopped, final_time, t_samples[-1])
    rows = np.searchsorted(t_samples, final_time - 1e-12, side="left")
    stream.last_row = np.where(stopped, np.minimum(rows, n_samples - 1), n_samples - 1)
    n_margins = len(system.constraints)
    stream.value_min, stream.value_max, stream.final_values = (np.stack(m[k], axis=1) for k in
                                                               ("value_min", "value_max", "final_values"))
    stream.final_error, stream.path_length = m["final_error"], m["path_length"]
    stream.margin_min, stream.distance_min = list(m["boundary_min"][:n_margins]), list(m["boundary_min"][n_margins:])
    stream.final_boundary = list(m["final_boundary"])
    stream.last_outside = m["last_outside"]
    stream.peak, stream.term_peak = m["peaks"][0], list(m["peaks"][1:])
    stream.term_active = np.array(m["term_active"]).reshape(len(m["term_active"]), batch)
    stream.bounces = list(m["bounces"])
    if "heading_sum" in m:
        stream.heading_sum = m["heading_sum"]
    if stream.energy is not None:
        for name, value in m["energy"].items():
            setattr(stream.energy, name, value)
        stream.energy.final_time = np.where(stopped, final_time, np.inf)
    if planar:
        ends = stream.last_row >= 2
        stream.normal_sq_sum = m["normal_sq_sum"] + np.where(ends, m["pending_end"], 0.0)
        stream.motion_sq_sum = m["motion_sq_sum"] + np.where(ends, m["pending_motion_sq"], 0.0)
        stream.motion_count = m["motion_count"] + np.where(ends, m["pending_motion_count"], 0.0)
    metrics = stream.finish(final_time, status, errors)
    result = None
    if len(keep):
        result = _result(system, t_samples, keep, kept_blocks, final_time, status, errors, metrics, sample0)
    return BatchRun(t_samples, final_time, status, errors, metrics, keep, result)


def _result(system, t_samples, keep, kept_blocks, final_time, status, errors, metrics, sample0) -> Result:
    """The kept rows' samples: sample 0 from the host, then the blocks (cut at the last sample)."""
    plant = system.plant
    n = len(t_samples) - 1

    def series(first, pick):
        later = [pick(block) for block in kept_blocks]
        return np.concatenate([np.asarray(first)[None], *later], axis=0)[: n + 1]

    state0, outputs0, task0, terms0, total0, margins0, distances0 = sample0  # evaluated once, in _run
    first = (state0[keep], outputs0[keep], task0[keep], [u[keep] for u in terms0], total0[keep],
             [x[keep] for x in margins0], [x[keep] for x in distances0])
    states = series(first[0], lambda b: b[0])
    outputs = series(first[1], lambda b: b[1])
    task = series(first[2], lambda b: b[2])
    terms = {name: series(first[3][k], lambda b, k=k: b[3][k]) for k, name in enumerate(system.term_names)}
    total = series(first[4], lambda b: b[4])
    margins = {c.name: series(first[5][k], lambda b, k=k: b[5][k]) for k, c in enumerate(system.constraints)}
    distances = {o.name: series(first[6][k], lambda b, k=k: b[6][k]) for k, o in enumerate(system.obstacles)}
    result = Result(
        t=t_samples, states=states, outputs=outputs, task_position=task, term_controls=terms, total_control=total,
        constraint_margins=margins, obstacle_distances=distances, goal=system.goal[keep],
        goal_tolerance=system.goal_tolerance, final_time=final_time[keep], status=[status[b] for b in keep],
        errors=[errors[b] for b in keep], state_names=plant.state_names, output_names=plant.output_names,
        control_names=plant.control_names)
    result._metric_columns = {name: values[keep] for name, values in metrics.items()}
    return result
