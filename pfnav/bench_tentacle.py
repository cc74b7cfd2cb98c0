"""Cost of the stiff tentacle arm per N, for ``make bench``: test 2 (configs/tentacle/test2.yaml) simulated
with N = 4, 8, 16, 32 segments, with the analytic Jacobian (the configs' LSODA) and, for comparison, with
LSODA's own finite-difference Jacobian. CPU time of the simulation only (``time.process_time``), one run
each. ``python -m pfnav.bench_tentacle`` prints the table; :func:`tentacle_cost_rows` returns it.
"""

from __future__ import annotations

import time
from pathlib import Path

CONFIG = Path(__file__).resolve().parents[1] / "configs" / "tentacle" / "test2.yaml"


def simulate_cost(segments: int, analytic: bool = True, config: Path = CONFIG) -> tuple[float, str]:
    """CPU seconds to simulate ``config`` with ``segments`` (and the run's status)."""
    from pfnav.sim.simulate import simulate
    from pfnav.sim.system import build_system
    from pfnav.spec.load import load_spec

    spec = load_spec(config, [f"plant.segments={segments}"])
    system = build_system([spec])
    if not analytic:  # LSODA falls back to finite differences of the derivative
        system.plant = _WithoutJacobian(system.plant)
    started = time.process_time()
    result = simulate(system, spec.sim)
    return time.process_time() - started, result.status[0]


class _WithoutJacobian:
    """The plant without ``derivative_jacobian`` (every other attribute forwarded)."""

    def __init__(self, plant):
        self._plant = plant

    def __getattr__(self, name):
        if name == "derivative_jacobian":
            raise AttributeError(name)
        return getattr(self._plant, name)


def tentacle_cost_rows(segments=(4, 8, 16, 32), finite_difference: bool = True) -> list[dict]:
    rows = []
    for n in segments:
        exact, status = simulate_cost(n, True)
        row = {"N": n, "analytic_jacobian_s": exact, "status": status}
        if finite_difference:
            row["finite_difference_jacobian_s"] = simulate_cost(n, False)[0]
        rows.append(row)
    base = rows[0]["analytic_jacobian_s"]
    for row in rows:
        row["ratio_to_first"] = row["analytic_jacobian_s"] / base
    return rows


def markdown(rows: list[dict]) -> str:
    lines = ["| N | analytic Jacobian [s CPU] | x N = 4 | finite-difference Jacobian [s CPU] |", "|---|---|---|---|"]
    for row in rows:
        fd = row.get("finite_difference_jacobian_s")
        lines.append(f"| {row['N']} | {row['analytic_jacobian_s']:.2f} | {row['ratio_to_first']:.1f} | "
                     f"{'-' if fd is None else f'{fd:.2f}'} |")
    return "\n".join(lines)


if __name__ == "__main__":
    print("tentacle test 2 (t_final = 2 s, LSODA rtol 1e-8), simulation CPU time per N:")
    print(markdown(tentacle_cost_rows()))
