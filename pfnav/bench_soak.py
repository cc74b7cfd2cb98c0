"""Soak test of the sweep engine's fault tolerance (not in ``make test``: ``make soak``, a few minutes).

Eight sweeps run at once (``pfnav run --workers 2``, compiled engine) while parents and workers are killed
(SIGKILL) at random moments; a killed parent is started again with the same command, which resumes from its
journal. Every sweep must end with exit 0 and a ``sweep.csv`` byte-identical to its clean, uninterrupted run.
Bounded: at most ``KILLS`` kills and ``DEADLINE`` seconds; prints one line per sweep and exits 1 on any mismatch.
"""

from __future__ import annotations

import os
import random
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SWEEPS, KILLS, DEADLINE = 8, 24, 600.0


def config_text(k: int) -> str:
    """The bench's Ex1 sweep (3,000 points, chunks of 250), its own name and seed per sweep."""
    from pfnav.bench import EX1

    return (EX1.format(n=3000).replace("name: bench/ex1", f"name: soak/s{k}").replace("seed: 0", f"seed: {k}")
            .replace("dt: 0.01}", "dt: 0.01, batch_size: 250}"))


def command(config: Path, out: Path, workers: int) -> list[str]:
    return [sys.executable, "-m", "pfnav.cli", "run", str(config), "--out", str(out), "--workers", str(workers)]


def children(pid: int) -> list[int]:
    try:
        found = subprocess.run(["pgrep", "-P", str(pid)], capture_output=True, text=True).stdout.split()
    except FileNotFoundError:
        return []
    return [int(p) for p in found]


def main() -> int:
    rng = random.Random(0)
    root = Path(tempfile.mkdtemp(prefix="pfnav-soak-"))
    configs = []
    for k in range(SWEEPS):
        configs.append(root / f"s{k}.yaml")
        configs[-1].write_text(config_text(k))
    for config in configs:  # the clean runs, one worker each
        subprocess.run(command(config, root / "clean", 1), check=True, capture_output=True)
    running = {k: subprocess.Popen(command(c, root / "soak", 2), stdout=subprocess.DEVNULL,
                                   stderr=subprocess.DEVNULL) for k, c in enumerate(configs)}
    restarts, kills, started = [0] * SWEEPS, 0, time.monotonic()
    done: dict[int, int] = {}
    while running and time.monotonic() - started < DEADLINE:
        time.sleep(rng.uniform(0.05, 0.6))
        for k, process in list(running.items()):
            code = process.poll()
            if code is None:
                continue
            if code == 0:
                done[k] = 0
                del running[k]
            else:  # killed (or failed): start it again, it resumes from the journal
                restarts[k] += 1
                running[k] = subprocess.Popen(command(configs[k], root / "soak", 2), stdout=subprocess.DEVNULL,
                                              stderr=subprocess.DEVNULL)
        if kills < KILLS and running:
            k = rng.choice(list(running))
            targets = children(running[k].pid) if rng.random() < 0.6 else []
            victim = rng.choice(targets) if targets else running[k].pid
            try:
                os.kill(victim, signal.SIGKILL)
                kills += 1
            except ProcessLookupError:
                pass
    for process in running.values():
        process.kill()
    bad = 0
    for k in range(SWEEPS):
        clean = (root / "clean" / f"soak/s{k}" / "sweep.csv").read_bytes()
        path = root / "soak" / f"soak/s{k}" / "sweep.csv"
        same = k in done and path.exists() and path.read_bytes() == clean
        bad += not same
        print(f"sweep {k}: {'identical' if same else 'DIFFERENT or unfinished'} after {restarts[k]} restart(s)")
    print(f"{kills} kills in {time.monotonic() - started:.0f} s; {SWEEPS - bad}/{SWEEPS} sweeps byte-identical")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
