"""Bifurcation diagram of a heading law over the distance to the obstacle (attractor_dynamics Figs 3-5).

For every d of the grid: the fixed points of phi' = f(phi; d) on the circle (zeros and sign-changing
jumps, :mod:`pfnav.analysis.fixed_points`), written to ``bifurcation.csv`` (d, phi, kind, slope).
Metrics: counts over the whole grid and per distance band (the interior d_min < d < d_max of each band),
the count transitions, and for NLAD the measured pitchfork (where the fixed point at the target
direction turns from attractor to repeller) against d* = beta2 ln(beta1 / lambda_t).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, PositiveFloat, PositiveInt

from pfnav.analysis.base import AnalysisSpec
from pfnav.analysis.fixed_points import counts, fixed_points_on_grid, transitions, write_csv
from pfnav.heading.fields import wrap_angle
from pfnav.heading.law_spec import HeadingLawSpec
from pfnav.registry import register


class DistanceBandSpec(BaseModel):
    """A distance band; counts are taken over the grid points strictly inside (d_min, d_max)."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    name: str
    d_min: float
    d_max: float


class DistanceGridSpec(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)
    d_min: PositiveFloat = 0.1
    d_max: PositiveFloat = 1.5
    step: PositiveFloat = 0.001

    def values(self) -> np.ndarray:
        n = int(round((self.d_max - self.d_min) / self.step))
        return np.round(self.d_min + self.step * np.arange(n + 1), 9)


def band_counts(per_d: dict[float, tuple[int, int]], lo: float, hi: float) -> dict:
    """min/max numbers of attractors and repellers over the distances strictly inside (lo, hi)."""
    inside = [c for d, c in per_d.items() if lo < d < hi]
    if not inside:
        return {"n_distances": 0}
    att, rep = np.array([c[0] for c in inside]), np.array([c[1] for c in inside])
    return {"n_distances": len(inside), "min_attractors": int(att.min()), "max_attractors": int(att.max()),
            "min_repellers": int(rep.min()), "max_repellers": int(rep.max())}


def pitchfork(rows: np.ndarray, ds: np.ndarray, heading: float, formula: float) -> dict:
    """Bracket of the largest d where the fixed point at ``heading`` changes kind (attractor far away)."""
    at = rows[np.abs(wrap_angle(rows["phi"] - heading)) < 1e-6]
    kind = {float(r["d"]): str(r["kind"]) for r in at}
    seq = [(d, kind.get(float(d))) for d in ds]
    flips = [(a, b) for (a, ka), (b, kb) in zip(seq[:-1], seq[1:], strict=True)
             if ka == "repeller" and kb == "attractor"]
    if not flips:
        return {"formula": formula, "measured": None, "within_resolution": False}
    lo, hi = flips[-1]
    return {"formula": formula, "measured": 0.5 * (lo + hi), "bracket": [float(lo), float(hi)],
            "resolution": float(hi - lo), "abs_error": abs(0.5 * (lo + hi) - formula),
            "within_resolution": bool(abs(0.5 * (lo + hi) - formula) <= 0.5 * (hi - lo) + 1e-12)}


@register("analysis", "heading_bifurcation")
class HeadingBifurcationSpec(AnalysisSpec):
    """Fixed points of a heading law vs obstacle distance (attractor_dynamics Figs 3-5), bifurcation.csv."""

    type: Literal["heading_bifurcation"] = "heading_bifurcation"
    heading: HeadingLawSpec = HeadingLawSpec(law="nlad")
    distances: DistanceGridSpec = DistanceGridSpec()
    n_grid: PositiveInt = Field(2048, description="heading samples on the circle before brentq refinement")
    bands: list[DistanceBandSpec] = Field(default_factory=list)

    def execute(self, spec, run_dir: Path) -> dict:
        ds = self.distances.values()
        rows = fixed_points_on_grid(self.heading.field(), ds, n_grid=self.n_grid)
        write_csv(rows, run_dir / "bifurcation.csv")
        per_d = counts(rows, ds)
        metrics = {
            "law": self.heading.law,
            "grid": {"d_min": float(ds[0]), "d_max": float(ds[-1]), "step": self.distances.step,
                     "n_distances": len(ds), "n_grid": self.n_grid},
            "all": band_counts(per_d, -np.inf, np.inf),
            "bands": {b.name: band_counts(per_d, b.d_min, b.d_max) for b in self.bands},
            "transitions": [{"d_before": a, "d_after": b, "before": list(ca), "after": list(cb)}
                            for a, b, ca, cb in transitions(rows, ds)],
            "warnings": self.heading.warnings(),
        }
        if self.heading.law == "nlad":
            metrics["pitchfork"] = pitchfork(rows, ds, 0.0, self.heading.nlad.pitchfork_formula())
        else:
            att = rows[rows["kind"] == "attractor"]
            offset = wrap_angle(att["phi"] - self.heading.force_direction(att["d"]))
            metrics["max_attractor_offset_from_psi_f"] = float(np.max(np.abs(offset))) if len(att) else None
        for warning in metrics["warnings"]:
            print(f"warning: {spec.name}: {warning}", file=sys.stderr)
        return metrics
