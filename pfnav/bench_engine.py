"""``make bench``, part 1: the compiled engine against the code a researcher would write instead.

1. The new-user scene (a 2-D point mass, Khatib attractive + repulsive fields, three discs, 30 s, samples every
   10 ms, no figure) as a whole ``pfnav run`` process, the second of two runs (warm persistent compile cache;
   the first reported too), against the plain-Python RK4 loop below (the same equations, math module, one
   point), at dt 1e-3 and 1e-4; both end states are compared.
2. Ex1 (pfnav.bench's EX1 sweep): the engine's own integration throughput inside one chunk (point-steps/s,
   start-up and compile excluded, metrics streamed as in a real run), compiled and numpy, against the
   hand-fused numpy kernel on the same points.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

SCENE = """
name: bench/new_user
plant: {{type: point_mass_2d, mass: 1.0, damping: 0.5}}
controller:
  goal: [10.0, 0.0]
  terms:
    - {{type: khatib_attractive, xi: 1.0}}
    - {{type: khatib_repulsive, eta: 0.5, d0: 1.5}}
obstacles:
  - {{name: a, shape: {{type: circle, center: [3.0, 0.3], radius: 0.8}}}}
  - {{name: b, shape: {{type: circle, center: [6.0, -0.4], radius: 0.6}}}}
  - {{name: c, shape: {{type: circle, center: [8.0, 1.0], radius: 0.5}}}}
initial: {{x: 0.0, y: 0.0, vx: 0.0, vy: 0.0}}
sim: {{t_final: 30.0, dt: {dt}, record_dt: 0.01}}
"""
DISCS = ((3.0, 0.3, 0.8), (6.0, -0.4, 0.6), (8.0, 1.0, 0.5))


def plain_loop(dt: float, t_final: float = 30.0, record_dt: float = 0.01):
    """The 25-line loop a researcher writes: RK4 of x'' = u - c x', u = Khatib's eqs 4-7. Returns (seconds,
    final state, recorded samples)."""
    started = time.perf_counter()
    xi, eta, d0, damping, gx, gy = 1.0, 0.5, 1.5, 0.5, 10.0, 0.0

    def rate(x, y, vx, vy):
        fx, fy = -xi * (x - gx), -xi * (y - gy)
        for cx, cy, r in DISCS:
            ox, oy = x - cx, y - cy
            dist = math.hypot(ox, oy)
            d = max(dist - r, 1e-6)
            if d <= d0:
                k = eta * (1 / d - 1 / d0) / d**2 / dist
                fx, fy = fx + k * ox, fy + k * oy
        return vx, vy, fx - damping * vx, fy - damping * vy

    s = (0.0, 0.0, 0.0, 0.0)
    every = round(record_dt / dt)
    samples = [s]
    for step in range(1, round(t_final / dt) + 1):
        k1 = rate(*s)
        k2 = rate(*(a + dt / 2 * b for a, b in zip(s, k1, strict=True)))
        k3 = rate(*(a + dt / 2 * b for a, b in zip(s, k2, strict=True)))
        k4 = rate(*(a + dt * b for a, b in zip(s, k3, strict=True)))
        s = tuple(a + dt / 6 * (p + 2 * q + 2 * r + w) for a, p, q, r, w in zip(s, k1, k2, k3, k4, strict=True))
        if step % every == 0:
            samples.append(s)
    return time.perf_counter() - started, np.array(s), len(samples)


def final_state(run_dir: Path) -> np.ndarray:
    import csv

    with open(run_dir / "timeseries.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    return np.array([float(rows[-1][k]) for k in ("x", "y", "vx", "vy")])


def new_user_rows(root: Path, run_cli) -> list[tuple[str, str]]:
    rows = [("**The new-user scene: one point, 3 discs, 30 s (whole `pfnav run` process vs a plain-Python RK4 "
             "loop)**", "")]
    for dt, target in ((1e-3, 5.0), (1e-4, 1.0)):
        config = root / f"user_{dt:g}.yaml"
        config.write_text(SCENE.format(dt=dt))
        loop_s, loop_end, _ = plain_loop(dt)
        first = run_cli(config, root / f"user_{dt:g}_a")
        second = run_cli(config, root / f"user_{dt:g}_b")
        numpy_run = run_cli(config, root / f"user_{dt:g}_n", engine="numpy")
        end = final_state(root / f"user_{dt:g}_b" / "bench/new_user")
        rows += [
            (f"dt {dt:g}: plain-Python loop", f"{loop_s:.2f} s"),
            (f"dt {dt:g}: `pfnav run`, compiled: first run (cold cache) / second run (warm), wall",
             f"{first['wall']:.2f} s / {second['wall']:.2f} s (exit {second['code']})"),
            (f"dt {dt:g}: `pfnav --engine numpy run`, wall", f"{numpy_run['wall']:.2f} s"),
            (f"dt {dt:g}: pfnav (second run) / loop time (target <= {target:g})",
             f"**{second['wall'] / loop_s:.2f}**"),
            (f"dt {dt:g}: max abs difference of the final state, pfnav vs loop",
             f"{np.max(np.abs(end - loop_end)):.1e}"),
        ]
    return rows


def chunk_throughput_rows(n: int, fused_rk4, widths, ex1_text: str) -> list[tuple[str, str]]:
    """Point-steps per second inside one chunk of n points (the second of two runs: compile excluded)."""
    import yaml

    from pfnav.sim.batch import SpecBatch
    from pfnav.sim.compiled import device_name, run_batch_compiled
    from pfnav.sim.simulate import run_numpy
    from pfnav.sim.system import build_system
    from pfnav.spec.model import validate_spec

    spec = validate_spec(yaml.safe_load(ex1_text.format(n=n)), "bench")
    w = widths(n)
    steps = round(spec.sim.t_final / spec.sim.dt)

    def timed(run) -> tuple[float, dict, float]:
        system = build_system(SpecBatch(spec, n, {"constraints[0].ppc.width": w}), np.arange(n))
        started, wall = time.process_time(), time.perf_counter()
        result = run(system, spec.sim, np.array([], dtype=int))
        return time.process_time() - started, result.metrics, time.perf_counter() - wall

    timed(run_batch_compiled)
    compiled_cpu, metrics, compiled_wall = timed(run_batch_compiled)
    numpy_cpu, numpy_metrics, _ = timed(run_numpy)
    _, fused_min, fused_cpu = fused_rk4(w)
    jax_cpu, jax_min = jax_fused_rk4(w, steps)
    rate = n * steps
    agreement = float(np.max(np.abs(metrics["state_min.x"] - fused_min)))
    parity = float(np.max(np.abs(metrics["state_min.x"] - numpy_metrics["state_min.x"])))
    return [
        (f"**Ex1 inside one chunk of {n:,} points ({steps} steps, every metric streamed; CPU seconds, "
         f"device {device_name()})**", ""),
        ("compiled engine / numpy engine / hand-fused numpy kernel (min x only)",
         f"{compiled_cpu:.2f} s / {numpy_cpu:.2f} s / {fused_cpu:.2f} s"),
        ("point-steps per second: compiled / numpy / fused",
         f"{rate / compiled_cpu:.3g} / {rate / numpy_cpu:.3g} / {rate / fused_cpu:.3g}"),
        ("compiled throughput / fused kernel's (target >= 3)", f"**{fused_cpu / compiled_cpu:.2f}**"),
        ("compiled throughput / numpy engine's", f"**{numpy_cpu / compiled_cpu:.2f}**"),
        ("compiled engine: wall s; CPU / wall (one process: XLA runs a chunk on a thread per core, so one "
         "worker already uses every core and a second one adds start-up only)",
         f"{compiled_wall:.2f} s; {compiled_cpu / compiled_wall:.2f}"),
        ("the ceiling: the fused kernel written for jax (1-D arrays, min x only) / numpy fused; CPU s",
         f"**{fused_cpu / jax_cpu:.2f}** ({jax_cpu:.2f} s; min x differs by "
         f"{float(np.max(np.abs(jax_min - fused_min))):.1e})"),
        ("max abs difference of min x: compiled vs fused; compiled vs numpy engine", f"{agreement:.1e}; {parity:.1e}"),
    ]


def jax_fused_rk4(width: np.ndarray, steps: int) -> tuple[float, np.ndarray]:
    """pfnav.bench's fused kernel as one jax program (RK4 in ``fori_loop``, min x in the carry): what jax
    gives on this machine with no engine around it. CPU seconds of the second call, and min x."""
    from pfnav.bench import DT, GAIN, KD, KP, X0
    from pfnav.sim.compiled import jax_modules

    jax, jnp = jax_modules()

    @jax.jit
    def kernel(width):
        gain = GAIN / width

        def rate(x, v):
            in_band = (x >= 0.0) & (x <= width)
            return v, -KP * x - KD * v + jnp.where(in_band, gain * jnp.abs(v) * (1.0 - x / width), 0.0)

        def step(_, carry):
            x, v, low = carry
            a1, b1 = rate(x, v)
            a2, b2 = rate(x + DT / 2 * a1, v + DT / 2 * b1)
            a3, b3 = rate(x + DT / 2 * a2, v + DT / 2 * b2)
            a4, b4 = rate(x + DT * a3, v + DT * b3)
            x, v = x + DT / 6 * (a1 + 2 * a2 + 2 * a3 + a4), v + DT / 6 * (b1 + 2 * b2 + 2 * b3 + b4)
            return x, v, jnp.minimum(low, x)

        x = jnp.full(width.shape, X0)
        return jax.lax.fori_loop(0, steps, step, (x, jnp.zeros_like(x), x))[2]

    kernel(width).block_until_ready()
    started = time.process_time()
    low = np.asarray(kernel(width).block_until_ready())
    return time.process_time() - started, low


def monte_carlo_rows(run_cli) -> list[tuple[str, str]]:
    """The harmonic_smc Monte Carlo (configs/harmonic_smc/monte_carlo.yaml) as a whole ``pfnav run``: CPU
    seconds of every process per scene, against the 2.2 s per scene of one batch per scene (issue 17)."""
    import tempfile

    from pfnav.spec.load import load_raw

    config = Path(__file__).resolve().parents[1] / "configs/harmonic_smc/monte_carlo.yaml"
    if not config.exists():
        return []
    scenes = int(load_raw(config, [])[0]["sweep"]["random"]["n"])
    with tempfile.TemporaryDirectory(prefix="pfnav-bench-mc-") as out:
        run = run_cli(config, Path(out), "--workers", "1")
    per_scene = run["cpu"] / scenes
    return [(f"**harmonic_smc Monte Carlo: {scenes} scenes, whole `pfnav run --workers 1` process**", ""),
            ("wall (CPU, all processes)", f"{run['wall']:.2f} s ({run['cpu']:.2f} s; exit {run['code']})"),
            ("CPU seconds per scene (one batch per scene before: 2.2 s)", f"{per_scene:.3f} s"),
            ("fewer CPU seconds per scene than one batch per scene (target >= 10)", f"**{2.2 / per_scene:.0f}x**")]
