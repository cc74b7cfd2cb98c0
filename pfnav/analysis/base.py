"""The analysis-experiment contract: a registered spec (kind "analysis") that computes tables and metrics
instead of (or on top of) a time simulation.

``execute(spec, run_dir) -> metrics`` writes its CSV tables into ``run_dir`` (the run's temp dir, renamed
into place afterwards) and returns the metrics that claims are checked against.
"""

from __future__ import annotations

import math
from pathlib import Path

from pfnav.registry import ComponentSpec


def unmeasured_if_not_finite(metrics):
    """``metrics`` with every NaN or infinite number replaced by None: not measured, so a claim on it fails
    (as on NaN), and metrics.json stays JSON. An ablated or diverged run gives such values in any analysis."""
    if isinstance(metrics, dict):
        return {k: unmeasured_if_not_finite(v) for k, v in metrics.items()}
    if isinstance(metrics, (list, tuple)):
        return [unmeasured_if_not_finite(v) for v in metrics]
    if isinstance(metrics, float) and not math.isfinite(metrics):
        return None
    return metrics


class AnalysisSpec(ComponentSpec):
    """Base of analysis specs."""

    def execute(self, spec, run_dir: Path) -> dict:  # pragma: no cover - abstract
        raise NotImplementedError

    @staticmethod
    def simulate_run(spec, run_dir: Path):
        """The spec's single run, as ``pfnav run`` would make it: ``(system, result, metrics)``, with its
        ``timeseries.csv`` written into ``run_dir`` (for analyses that add metrics on top of a simulation)."""
        from pfnav.analysis.metrics import point_metrics
        from pfnav.output import write_csv
        from pfnav.sim.simulate import simulate
        from pfnav.sim.system import build_system

        system = build_system([spec])
        result = simulate(system, spec.sim)
        write_csv(run_dir / "timeseries.csv", result.columns(), result.table(0))
        return system, result, point_metrics(result, 0)
