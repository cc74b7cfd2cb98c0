"""``make bench``: measured speed, written to results/bench.md (never asserted in unit tests).

1. vector_potential Example 1 sweep of 1,000 points (random dx, damping, start), integrated as batched RK4
   chunks vs the same points integrated one by one with ``scipy.integrate.solve_ivp``; one run, as a ratio.
2. ``pfnav --help`` start-up time (median of 5 runs).
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

POINTS = 1000
BASE = {
    "name": "bench/ex1",
    "plant": {"type": "point_mass_1d"},
    "controller": {"goal": [0.0], "terms": [{"type": "pd_goal", "name": "goal", "kp": 1.0, "kd": 0.6}]},
    "constraints": [
        {"type": "position_bound", "name": "ppc_x", "bound": 0.0, "ppc": {"width": 0.2, "gain": 2.0}},
        {"type": "velocity_bound", "name": "ppc_v", "bound": -0.2, "ppc": {"width": 0.05, "gain": 1.12}},
    ],
    "initial": {"x": 1.0, "v": 0.0},
    "sim": {"t_final": 20.0, "dt": 0.01, "batch_size": 250},
}


def point_specs():
    from pfnav.spec.load import set_path
    from pfnav.spec.model import validate_spec

    rng = np.random.default_rng(0)
    widths, dampings, starts = rng.uniform(0.1, 0.8, POINTS), rng.uniform(0.2, 1.0, POINTS), rng.uniform(0.5, 1, POINTS)
    specs = []
    for width, kd, x0 in zip(widths, dampings, starts, strict=True):
        data = {**BASE, "constraints": [dict(c, ppc=dict(c["ppc"])) for c in BASE["constraints"]]}
        data["controller"] = {**BASE["controller"], "terms": [dict(BASE["controller"]["terms"][0])]}
        set_path(data, "constraints[0].ppc.width", float(width))
        set_path(data, "controller.terms[0].kd", float(kd))
        data["initial"] = {"x": float(x0), "v": 0.0}
        specs.append(validate_spec(data, "bench"))
    return specs


def bench_batched(specs) -> tuple[float, np.ndarray]:
    from pfnav.sim.simulate import simulate
    from pfnav.sim.system import build_system

    started = time.perf_counter()
    minima = []
    size = specs[0].sim.batch_size
    for start in range(0, len(specs), size):
        chunk = specs[start : start + size]
        result = simulate(build_system(chunk), chunk[0].sim)
        minima.append(result.states[:, :, 0].min(axis=0))
    return time.perf_counter() - started, np.concatenate(minima)


def bench_one_by_one(specs) -> tuple[float, np.ndarray]:
    from scipy.integrate import solve_ivp

    from pfnav.sim.simulate import record_times
    from pfnav.sim.system import build_system

    started = time.perf_counter()
    minima = []
    for spec in specs:
        system = build_system([spec])
        t_eval, _, _ = record_times(spec.sim)

        def rhs(t, y, system=system):
            return system.derivative(t, y[None, :])[0]

        solution = solve_ivp(rhs, (0.0, spec.sim.t_final), system.initial[0], t_eval=t_eval, rtol=1e-8, atol=1e-10)
        minima.append(solution.y[0].min())
    return time.perf_counter() - started, np.array(minima)


def help_startup() -> float:
    times = []
    for _ in range(5):
        started = time.perf_counter()
        subprocess.run([sys.executable, "-m", "pfnav.cli", "--help"], capture_output=True, check=True)
        times.append(time.perf_counter() - started)
    return statistics.median(times)


def main() -> None:
    specs = point_specs()
    batched_s, batched_min = bench_batched(specs)
    single_s, single_min = bench_one_by_one(specs)
    startup = help_startup()
    agreement = float(np.max(np.abs(batched_min - single_min)))
    lines = [
        "# pfnav benchmark",
        "",
        f"Machine: {Path('/proc/cpuinfo').read_text().count('processor')} cores; Python {sys.version.split()[0]}.",
        "",
        "| what | value |",
        "|---|---|",
        f"| Ex1 sweep, {POINTS} points, batched RK4 (dt = 0.01, chunks of 250, 1 process) | {batched_s:.2f} s |",
        f"| same points one by one, solve_ivp RK45 (rtol 1e-8) | {single_s:.2f} s |",
        f"| ratio one-by-one / batched | {single_s / batched_s:.1f}x |",
        f"| max difference of min x between the two | {agreement:.2e} |",
        f"| `pfnav --help` start-up (median of 5, target < 0.3 s) | {startup:.3f} s |",
        "",
    ]
    out = Path("results/bench.md")
    out.parent.mkdir(exist_ok=True)
    out.write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
