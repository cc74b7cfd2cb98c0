"""Power tests' helper: run a config with one physical ingredient broken and return the `paper` claims that
fail (a claim set that still passes with broken physics has no power)."""

from __future__ import annotations

from pathlib import Path

from pfnav.analysis.claims import ClaimResult
from pfnav.runner import reevaluate_claims, run_config


def failing_paper_claims(config: str | Path, overrides: list[str], out: Path, workers: int = 1) -> list[ClaimResult]:
    """Run ``config`` with ``--set``-style ``overrides`` into ``out`` (no figures, no progress bar) and return
    its failing ``paper`` claims. Cross-run claims (``value_from``) read the other run from ``out``: run it
    there first."""
    outcome = run_config(config, overrides, out=out, force=True, workers=workers, progress=False, draw=False)
    reevaluate_claims(outcome, out)
    return [c for c in outcome.claims if c.kind == "paper" and not c.passed]
