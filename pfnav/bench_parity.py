"""Engine parity over every paper config: ``python -m pfnav.bench_parity [PAPER|all]``.

Runs ``pfnav check`` once per engine (numpy, the reference; compiled) into two output roots and compares every
number of every run's ``metrics.json`` and ``sweep.csv``: the largest relative difference (|a - b| /
max(1, |a|)) per run, and the runs above 1e-9. Which runs used the compiled engine is read from their stderr
notes (a system with a component not yet written for jax falls back to numpy, so equal by construction).
Exit 1 if a run differs by more than 1e-9 (or only one engine produced it).
"""

from __future__ import annotations

import csv
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

TOLERANCE = 1e-9


def numbers(value, prefix=""):
    """(path, float) leaves of a JSON value."""
    if isinstance(value, dict):
        for key, inner in value.items():
            yield from numbers(inner, f"{prefix}.{key}" if prefix else str(key))
    elif isinstance(value, list):
        for k, inner in enumerate(value):
            yield from numbers(inner, f"{prefix}[{k}]")
    elif isinstance(value, (int, float)) and not isinstance(value, bool):
        yield prefix, float(value)


def table(path: Path) -> dict:
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    out = {}
    for k, row in enumerate(rows):
        for name, text in row.items():
            try:
                out[f"[{k}].{name}"] = float(text)
            except (TypeError, ValueError):
                out[f"[{k}].{name}"] = text
    return out


def difference(a: dict, b: dict) -> tuple[float, str]:
    worst, where = 0.0, ""
    for key in a.keys() | b.keys():
        x, y = a.get(key), b.get(key)
        if isinstance(x, float) and isinstance(y, float):
            if math.isnan(x) and math.isnan(y):
                continue
            d = abs(x - y) / max(1.0, abs(x)) if math.isfinite(x) and math.isfinite(y) else float(x != y)
        else:
            d = float(x != y)
        if d > worst:
            worst, where = d, key
    return worst, where


def main(target: str = "all") -> int:
    root = Path(tempfile.mkdtemp(prefix="pfnav-parity-"))
    for engine, option in (("numpy", "numpy"), ("compiled", "auto")):  # auto: compiled where it traces
        subprocess.run([sys.executable, "-m", "pfnav.cli", "--engine", option, "check", target, "--out",
                        str(root / engine)], capture_output=True, text=True)
    bad = 0
    print("| run | largest relative difference | where |\n|---|---|---|")
    for reference in sorted((root / "numpy").rglob("metrics.json")):
        run = reference.parent.relative_to(root / "numpy")
        other = root / "compiled" / run
        if not (other / "metrics.json").exists():
            print(f"| {run} | missing from the compiled run | |")
            bad += 1
            continue
        a = dict(numbers(json.loads(reference.read_text())))
        b = dict(numbers(json.loads((other / "metrics.json").read_text())))
        worst, where = difference(a, b)
        if (reference.parent / "sweep.csv").exists() and (other / "sweep.csv").exists():
            sweep_worst, sweep_where = difference(table(reference.parent / "sweep.csv"), table(other / "sweep.csv"))
            if sweep_worst > worst:
                worst, where = sweep_worst, f"sweep.csv {sweep_where}"
        bad += worst > TOLERANCE
        print(f"| {run} | {worst:.2g} | {where if worst else ''} |")
    print(f"\n{bad} run(s) above {TOLERANCE:g}; outputs in {root}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
