"""``make bench-ci``: CI's steps timed from a fresh clone (issue 17: test and check each <= 5 min here).

Clones this checkout's HEAD into a temporary directory, then runs ``make test`` (which creates the venv and
installs the package from scratch; pip's download cache is the machine's), ``.venv/bin/pfnav check all``
and ``make power-matrix`` (.ci/run's three steps) there, with a cold compile cache (``PFNAV_COMPILE_CACHE``
pointed at an empty directory). Writes ``results/bench_ci.md``. Not part of ``make bench`` (it takes as
long as CI)."""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def timed(command: list[str], cwd: Path, env: dict) -> tuple[float, int, str]:
    started = time.perf_counter()
    done = subprocess.run(command, cwd=cwd, env=env, capture_output=True, text=True)
    tail = (done.stdout.strip() or done.stderr.strip()).splitlines()[-2:]  # the summary lines (progress: stderr)
    return time.perf_counter() - started, done.returncode, " / ".join(tail)


def main() -> None:
    root = Path(__file__).resolve().parents[1]
    head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=root, capture_output=True,
                          text=True).stdout.strip()
    with tempfile.TemporaryDirectory(prefix="pfnav-ci-") as tmp:
        clone = Path(tmp) / "pfnav"
        subprocess.run(["git", "clone", "--quiet", str(root), str(clone)], check=True)
        env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV", "PFNAV_ENGINE")}
        env["PFNAV_COMPILE_CACHE"] = str(Path(tmp) / "jax-cache")
        load = os.getloadavg()[0]
        test = timed(["make", "test"], clone, env)
        check = timed([".venv/bin/pfnav", "check", "all", "--out", str(Path(tmp) / "results")], clone, env)
        power = timed(["make", "power-matrix"], clone, env)
    rows = [("`make test` (venv + install from scratch, ruff, pytest)", test, "<= 5 min"),
            ("`pfnav check all` (cold compile cache)", check, "<= 5 min"),
            ("`make power-matrix` (every paper's quick kill matrix)", power, "CI's 90 min in all")]
    lines = ["# CI from a fresh clone (`make bench-ci`)", "",
             f"Commit {head}; {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {os.cpu_count()} cores; "
             f"load average at start {load:.2f}, at end {os.getloadavg()[0]:.2f}.", "",
             "| step | wall | target | exit | last lines |", "|---|---|---|---|---|",
             *(f"| {what} | {seconds / 60:.1f} min | {target} | {code} | {tail[:200]} |"
               for what, (seconds, code, tail), target in rows), ""]
    out = root / "results/bench_ci.md"
    out.parent.mkdir(exist_ok=True)
    out.write_text("\n".join(lines))
    print("\n".join(lines))
    sys.exit(max(code for _, (_, code, _), _ in rows))


if __name__ == "__main__":
    main()
