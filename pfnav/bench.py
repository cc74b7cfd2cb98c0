"""``make bench``: the sweep engine's speed and memory, measured as ratios in one run -> results/bench.md.

Never asserted in unit tests. What is measured (issue 8):

1. vector_potential Example 1 (the mass with the position PPC, eqs 15-18: x'' = u_g + u_x,
   u_g = -k x - b x', u_x = (a/dx) |x'| (1 - x/dx) inside the band 0 <= x <= dx), dt = 0.01, 20 s, random
   band width dx in [0.1, 0.8], without time series, through the real ``pfnav run`` CLI (a subprocess:
   start-up, planning, workers, sweep.csv included), default settings, 10,000 and 50,000 points;
2. the same points with a hand-fused numpy RK4 of the same equations, one process (the baseline: it lives
   here, never in the engine), which also tracks min x (checked against sweep.csv's state_min.x);
3. the same points one at a time with ``scipy.integrate.solve_ivp`` (RK45, rtol 1e-6, atol 1e-9, samples
   every 0.01 s): a subset is timed and the time extrapolated to the sweep;
4. 1 vs 2 workers; dask LocalCluster vs the process pool (50,000 points);
5. a compute-bound sweep (vector_potential Ex2, 200 random targets, harmonic-field terms, the first 20 s)
   1 vs 2 workers;
6. peak RSS of a 100,000-point sweep without time series, and the files it writes;
7. ``pfnav --help`` start-up.
"""

from __future__ import annotations

import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

EX1 = """
name: bench/ex1
plant: {{type: point_mass_1d}}
controller:
  goal: [0.0]
  terms: [{{type: pd_goal, name: goal, kp: 1.0, kd: 0.6}}]
constraints:
  - {{type: position_bound, name: ppc_x, bound: 0.0, side: lower, ppc: {{width: 0.2, gain: 2.0}}}}
initial: {{x: 1.0, v: 0.0}}
sim: {{t_final: 20.0, dt: 0.01}}
sweep:
  random:
    n: {n}
    seed: 0
    parameters:
      constraints[0].ppc.width: {{low: 0.1, high: 0.8}}
  save_timeseries: none
"""
KP, KD, GAIN, DT, T_FINAL, X0 = 1.0, 0.6, 2.0, 0.01, 20.0, 1.0
SOLVE_IVP_SUBSET = 200


def cli_environment(extra: dict | None = None) -> dict:
    """The environment of the timed ``pfnav`` processes: this one, but with Python's bytecode cache on (as in
    any installed package). ``PYTHONDONTWRITEBYTECODE`` (set by some sandboxes) would make every process,
    parent and workers, recompile pfnav's ~90 modules, ~0.1 s CPU each, which no user pays."""
    environment = {**os.environ, **(extra or {})}
    environment.pop("PYTHONDONTWRITEBYTECODE", None)
    return environment


def pfnav_command() -> list[str]:
    script = Path(sys.executable).with_name("pfnav")
    return [str(script)] if script.exists() else [sys.executable, "-m", "pfnav.cli"]


def widths(n: int) -> np.ndarray:
    """The band widths of the sweep's points (the engine draws them the same way)."""
    return np.random.default_rng(0).uniform(0.1, 0.8, n)


def fused_rk4(width: np.ndarray) -> tuple[float, np.ndarray, float]:
    """Hand-fused RK4 over all points at once; returns (seconds, min x per point, CPU seconds)."""
    started, cpu = time.perf_counter(), time.process_time()
    gain_per_width = GAIN / width

    def rate(x, v):
        in_band = (x >= 0.0) & (x <= width)
        return v, -KP * x - KD * v + np.where(in_band, gain_per_width * np.abs(v) * (1.0 - x / width), 0.0)

    x, v = np.full(width.shape, X0), np.zeros(width.shape)
    x_min = x.copy()
    h = DT
    for _ in range(int(round(T_FINAL / DT))):
        a1, b1 = rate(x, v)
        a2, b2 = rate(x + h / 2 * a1, v + h / 2 * b1)
        a3, b3 = rate(x + h / 2 * a2, v + h / 2 * b2)
        a4, b4 = rate(x + h * a3, v + h * b3)
        x, v = x + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4), v + h / 6 * (b1 + 2 * b2 + 2 * b3 + b4)
        np.minimum(x_min, x, out=x_min)
    return time.perf_counter() - started, x_min, time.process_time() - cpu


def fused_in_chunks(width: np.ndarray, chunk: int = 10_000) -> tuple[float, np.ndarray, float]:
    """The fused kernel over ``width`` in chunks of ``chunk`` points (its best size: larger ones fall out of cache)."""
    parts = [fused_rk4(width[k:k + chunk]) for k in range(0, len(width), chunk)]
    return sum(p[0] for p in parts), np.concatenate([p[1] for p in parts]), sum(p[2] for p in parts)


def solve_ivp_loop(width: np.ndarray) -> tuple[float, np.ndarray]:
    """One solve_ivp per point; returns (seconds, min x per point)."""
    from scipy.integrate import solve_ivp

    t_eval = np.arange(int(round(T_FINAL / DT)) + 1) * DT
    started = time.perf_counter()
    minima = []
    for w in width:
        def rhs(t, y, w=w):
            x, v = y
            ppc = GAIN / w * abs(v) * (1.0 - x / w) if 0.0 <= x <= w else 0.0
            return [v, -KP * x - KD * v + ppc]

        solution = solve_ivp(rhs, (0.0, T_FINAL), [X0, 0.0], t_eval=t_eval, rtol=1e-6, atol=1e-9)
        minima.append(solution.y[0].min())
    return time.perf_counter() - started, np.array(minima)


def run_cli(config: Path, out: Path, *args: str, env: dict | None = None, engine: str | None = None) -> dict:
    """``pfnav run`` as a subprocess: wall time, exit code, the largest peak RSS of the process tree."""
    wrapper = ("import resource, subprocess, sys; r = subprocess.run(sys.argv[1:]).returncode; "
               "u = resource.getrusage(resource.RUSAGE_CHILDREN); print(u.ru_maxrss, r, u.ru_utime + u.ru_stime)")
    engine_option = ["--engine", engine] if engine else []
    command = [sys.executable, "-c", wrapper, *pfnav_command(), *engine_option, "run", str(config), "--out", str(out),
               "--force", *args]
    started = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, env=cli_environment(env))
    wall = time.perf_counter() - started
    rss_kib, code, cpu = done.stdout.split()[-3:]
    if int(code) != 0:
        print(done.stdout, done.stderr, file=sys.stderr)
    return {"wall": wall, "code": int(code), "rss_mib": int(rss_kib) / 1024, "cpu": float(cpu)}


def sweep_csv_min_x(run_dir: Path) -> np.ndarray:
    import csv

    with open(run_dir / "sweep.csv", newline="") as handle:
        return np.array([float(row["state_min.x"]) for row in csv.DictReader(handle)])


def help_startup() -> float:
    times = []
    for _ in range(5):
        started = time.perf_counter()
        subprocess.run([*pfnav_command(), "--help"], capture_output=True, check=True, env=cli_environment())
        times.append(time.perf_counter() - started)
    return statistics.median(times)


def files_in(folder: Path) -> tuple[int, int]:
    files = [p for p in folder.rglob("*") if p.is_file()]
    return len(files), sum(p.stat().st_size for p in files)


def walls(runs: list[dict]) -> str:
    return ", ".join(f"{run['wall']:.2f}" for run in runs)


def machine() -> str:
    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), platform.processor()) if Path("/proc/cpuinfo").exists() else ""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    return f"{cpu}, {cores} cores usable; load average at start {load:.2f}"


def main() -> None:
    root = Path(tempfile.mkdtemp(prefix="pfnav-bench-"))
    load_start = machine()
    rows: list[tuple[str, str]] = []
    configs = {}
    for n in (10_000, 50_000, 100_000, 200_000):
        configs[n] = root / f"ex1_{n}.yaml"
        configs[n].write_text(EX1.format(n=n))

    # one untimed start-up writes pfnav's bytecode cache, so that no timed run pays the compilation
    subprocess.run([*pfnav_command(), "validate", str(configs[10_000])], capture_output=True, env=cli_environment())
    from pfnav.bench_engine import chunk_throughput_rows, monte_carlo_rows, new_user_rows

    rows += new_user_rows(root, run_cli)
    rows += chunk_throughput_rows(10_000, fused_rk4, widths, EX1)
    results = {}
    for n in (10_000, 50_000, 200_000):
        fused_s, fused_min, fused_cpu = fused_in_chunks(widths(n))
        default = run_cli(configs[n], root / f"d{n}")
        agreement = float(np.max(np.abs(sweep_csv_min_x(root / f"d{n}" / "bench/ex1") - fused_min)))
        subset_s, subset_min = solve_ivp_loop(widths(n)[:SOLVE_IVP_SUBSET])
        ivp_s = subset_s * n / SOLVE_IVP_SUBSET
        ivp_agreement = float(np.max(np.abs(subset_min - fused_min[:SOLVE_IVP_SUBSET])))
        results[n] = (fused_s, default, ivp_s)
        rows += [
            (f"**Ex1, {n:,} points**", ""),
            ("hand-fused numpy RK4, chunks of 10,000 points, 1 process: wall (CPU)",
             f"{fused_s:.2f} s ({fused_cpu:.2f} s)"),
            (f"`pfnav run` (CLI process, default settings: {os.cpu_count()} workers, auto batch): wall (CPU, "
             "all processes)", f"{default['wall']:.2f} s ({default['cpu']:.2f} s; exit {default['code']})"),
            (f"pfnav speed / fused kernel speed (in chunks of 10,000), wall (target >= "
             f"{ {10_000: 'none', 50_000: '1', 200_000: '2'}[n]})", f"**{fused_s / default['wall']:.2f}**"),
            ("fused kernel CPU / pfnav CPU (the work ratio, less sensitive to a loaded machine)",
             f"{fused_cpu / default['cpu']:.2f}"),
            (f"per-point solve_ivp loop (RK45, rtol 1e-6; {SOLVE_IVP_SUBSET} points timed, x {n / SOLVE_IVP_SUBSET:g})",
             f"{ivp_s:.1f} s (extrapolated)"),
            ("pfnav speed / solve_ivp loop speed", f"**{ivp_s / default['wall']:.0f}x**"),
            ("max abs difference of min x: pfnav vs fused; solve_ivp vs fused",
             f"{agreement:.1e}; {ivp_agreement:.1e}"),
        ]

    one = run_cli(configs[10_000], root / "w1", "--workers", "1")
    two = results[10_000][1]
    rows += [("**Workers (Ex1, 10,000 points)**", ""),
             ("`--workers 1`: wall (CPU)", f"{one['wall']:.2f} s ({one['cpu']:.2f} s)"),
             ("`--workers 2` (the default run above)", f"{two['wall']:.2f} s ({two['cpu']:.2f} s)"),
             ("speed-up 2 vs 1 worker (target >= 1.25)", f"**{one['wall'] / two['wall']:.2f}x**")]

    try:
        import distributed  # noqa: F401

        # alternating pool / dask runs, the best of each (a shared machine's load drifts during a run)
        def dask_run():
            return run_cli(configs[50_000], root / "dask", "--backend", "dask", "--workers", "2")

        pools, dasks = [results[50_000][1]], [dask_run()]
        pools.append(run_cli(configs[50_000], root / "pool", "--workers", "2"))
        dasks.append(dask_run())
        pool, dask = min(pools, key=lambda r: r["wall"]), min(dasks, key=lambda r: r["wall"])
        rows += [("**Backends (Ex1, 50,000 points, 2 workers; the best of 2 runs each, alternating)**", ""),
                 ("process pool", f"{pool['wall']:.2f} s (runs: {walls(pools)})"),
                 ("dask LocalCluster (cluster start-up and shutdown included)",
                  f"{dask['wall']:.2f} s (runs: {walls(dasks)}; exit {dask['code']})"),
                 ("dask / process pool time (target <= 1.10)", f"**{dask['wall'] / pool['wall']:.2f}**")]
    except ImportError:
        rows.append(("dask", "not installed"))

    ex2 = Path(__file__).resolve().parents[1] / "configs/vector_potential/ex2_targets_sweep.yaml"
    if ex2.exists():
        from pfnav.spec.load import load_raw

        # 200 targets (the compute-bound sweep; the config has 60), the engine's automatic chunks
        # (4 of 50), the first 20 s of the 60 (keeps `make bench` short); figure drawn, as `pfnav run` does
        heavy = ["sim.batch_size=null", "sim.t_final=20.0", "expect=[]", "sweep.random.n=200"]
        dt = load_raw(ex2, heavy)[0]["sim"]["dt"]
        sets = [a for h in heavy for a in ("--set", h)]
        heavy1 = run_cli(ex2, root / "ex2_w1", "--workers", "1", *sets)
        heavy2 = run_cli(ex2, root / "ex2_w2", "--workers", "2", *sets)
        rows += [(f"**Compute-bound: Ex2 (Fig 8 controller, harmonic-field terms), 200 random targets, 20 s at dt "
                  f"{dt:g}**", ""),
                 ("`--workers 1`: wall (CPU)", f"{heavy1['wall']:.2f} s ({heavy1['cpu']:.2f} s)"),
                 ("`--workers 2`: wall (CPU, all processes)", f"{heavy2['wall']:.2f} s ({heavy2['cpu']:.2f} s)"),
                 ("CPU with 2 workers / CPU with 1 (1.00: no work repeated per worker; more on a loaded machine)",
                  f"{heavy2['cpu'] / heavy1['cpu']:.2f}"),
                 ("speed-up 2 vs 1 worker (target >= 1.7)", f"**{heavy1['wall'] / heavy2['wall']:.2f}x**")]

    rows += monte_carlo_rows(run_cli)
    big = run_cli(configs[100_000], root / "big")
    count, size = files_in(root / "big" / "bench/ex1")
    rows += [("**Memory: Ex1, 100,000 points, no time series, default settings**", ""),
             ("wall (CPU)", f"{big['wall']:.2f} s ({big['cpu']:.2f} s; exit {big['code']})"),
             ("peak RSS of the largest process (parent or worker; target < 200 MiB)", f"**{big['rss_mib']:.0f} MiB**"),
             ("files written", f"{count} ({size / 2**20:.1f} MiB; sweep.csv + config, metrics, claims, manifest)")]
    validate = []
    for _ in range(3):
        started = time.perf_counter()
        subprocess.run([*pfnav_command(), "validate", str(configs[10_000])], capture_output=True, check=True,
                       env=cli_environment())
        validate.append(time.perf_counter() - started)
    rows += [("**Start-up**", ""), ("`pfnav --help` (median of 5)", f"{help_startup():.3f} s"),
             ("`pfnav validate` of the sweep config (imports + registry + spec; median of 3): the start-up "
              "inside every `pfnav run` above", f"{statistics.median(validate):.3f} s")]

    import numpy

    lines = [
        "# pfnav benchmark (`make bench`)",
        "",
        f"Date {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {load_start}; "
        f"load average at end {os.getloadavg()[0]:.2f}.",
        f"Python {sys.version.split()[0]}, numpy {numpy.__version__}. One run each; wall-clock times. "
        "Timings on a machine shared with other jobs are pessimistic (see the load averages). "
        "The `pfnav` processes run with the bytecode cache on (PYTHONDONTWRITEBYTECODE removed from their "
        "environment, as for any installed package).",
        "",
        "| what | value |",
        "|---|---|",
        *(f"| {what} | {value} |" for what, value in rows),
        "",
    ]
    from pfnav.bench_tentacle import markdown, tentacle_cost_rows

    lines += ["## Stiff integration: tentacle test 2 per N (LSODA, simulation CPU, one run each)", "",
              markdown(tentacle_cost_rows()), ""]
    out = Path("results/bench.md")
    out.parent.mkdir(exist_ok=True)
    out.write_text("\n".join(lines))
    print("\n".join(lines))
    import shutil

    shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    main()
