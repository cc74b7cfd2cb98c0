"""The analysis-experiment contract: a registered spec (kind "analysis") that computes tables and metrics
instead of (or on top of) a time simulation.

``execute(spec, run_dir) -> metrics`` writes its CSV tables into ``run_dir`` (the run's temp dir, renamed
into place afterwards) and returns the metrics that claims are checked against.
"""

from __future__ import annotations

from pathlib import Path

from pfnav.registry import ComponentSpec


class AnalysisSpec(ComponentSpec):
    """Base of analysis specs."""

    def execute(self, spec, run_dir: Path) -> dict:  # pragma: no cover - abstract
        raise NotImplementedError
