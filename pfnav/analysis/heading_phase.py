"""Phase portraits of heading laws: Fig 6 (f(phi) at several distances, target / obstacle / total) and
Fig 1 (the PFM laws eq 30 and eq 31 around psi_F) of attractor_dynamics.

Both write the sampled curves plus the fixed points found on them, so figures only read files.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveFloat, PositiveInt

from pfnav.analysis.base import AnalysisSpec
from pfnav.analysis.fixed_points import as_array, find_fixed_points, fixed_points_on_grid, write_csv
from pfnav.heading.fields import eq30_rate, eq31_rate
from pfnav.heading.law_spec import HeadingLawSpec
from pfnav.output import write_csv as write_table
from pfnav.registry import register


def distance_label(d: float) -> str:
    """Metric key of a distance: 0.5 -> 'd50cm' (dots would split the claim's metric path)."""
    return f"d{round(d * 100):d}cm" if abs(d * 100 - round(d * 100)) < 1e-9 else f"d{d * 1000:g}mm"


def summary(rows: np.ndarray) -> dict:
    att, rep = rows[rows["kind"] == "attractor"], rows[rows["kind"] == "repeller"]
    return {"attractors": len(att), "repellers": len(rep), "attractor_phi": [float(x) for x in att["phi"]],
            "attractor_slope": [float(x) for x in att["slope"]], "repeller_phi": [float(x) for x in rep["phi"]]}


@register("analysis", "heading_phase_portraits")
class HeadingPhasePortraitsSpec(AnalysisSpec):
    """f(phi) with target, obstacle and total terms at given distances (attractor_dynamics Fig 6)."""

    type: Literal["heading_phase_portraits"] = "heading_phase_portraits"
    heading: HeadingLawSpec = HeadingLawSpec(law="nlad")
    distances: list[PositiveFloat] = [1.0, 0.65, 0.5, 0.3, 0.15]
    n_phi: PositiveInt = Field(721, description="plotted samples over (-pi, pi]")
    n_grid: PositiveInt = 2048

    def execute(self, spec, run_dir: Path) -> dict:
        phi = np.linspace(-np.pi, np.pi, self.n_phi)
        ds = np.asarray(self.distances, dtype=float)
        terms = self.heading.terms(np.tile(phi, (len(ds), 1)), ds[:, None])
        table = np.column_stack([np.repeat(ds, len(phi)), np.tile(phi, len(ds)), terms.target.ravel(),
                                 terms.obstacle.ravel(), terms.total.ravel()])
        write_table(run_dir / "phase_portraits.csv", ["d", "phi", "target", "obstacle", "total"], table)
        rows = fixed_points_on_grid(self.heading.field(), ds, n_grid=self.n_grid)
        write_csv(rows, run_dir / "fixed_points.csv")
        warnings = self.heading.warnings()
        for warning in warnings:
            print(f"warning: {spec.name}: {warning}", file=sys.stderr)
        metrics = {"law": self.heading.law, "warnings": warnings,
                   "at": {distance_label(d): summary(rows[rows["d"] == d]) for d in ds}}
        metrics["decomposition"] = self._decomposition(phi, ds, terms)
        return metrics

    def _decomposition(self, phi, ds, terms) -> dict:
        """Fig 6's three curves against their equations: black = green + red (eq 23), green = eq 22
        (-lambda_t sin(phi - psi_t), psi_t = 0 in the Fig-2 scene; NLAD only), and red repels at the
        obstacle's direction 0: f_obs'(0) > 0 at every distance (eq 18 with lambda_i > 0)."""
        out = {"max_sum_error": float(np.max(np.abs(terms.total - terms.target - terms.obstacle)))}
        if self.heading.law == "nlad":
            out["max_target_error"] = float(np.max(np.abs(terms.target + self.heading.nlad.lambda_t * np.sin(phi))))
            h = 1e-5
            side = self.heading.terms(np.tile(np.array([-h, h]), (len(ds), 1)), ds[:, None]).obstacle
            out["min_obstacle_slope_at_obstacle"] = float(np.min((side[:, 1] - side[:, 0]) / (2 * h)))
        return out


@register("analysis", "pfm_phase_plots")
class PFMPhasePlotsSpec(AnalysisSpec):
    """Phase plots of eq 30 (linear) and eq 31 (sine) around psi_F (attractor_dynamics Fig 1)."""

    type: Literal["pfm_phase_plots"] = "pfm_phase_plots"
    psi_f: float = Field(0.0, description="rad, direction of the total force")
    k: NonNegativeFloat = 1.0  # 0 is accepted (and fails the claims: no fixed point is isolated)
    n_phi: PositiveInt = 721
    n_grid: PositiveInt = 2048

    def execute(self, spec, run_dir: Path) -> dict:
        phi = self.psi_f + np.linspace(-np.pi, np.pi, self.n_phi)  # one turn centred on psi_F
        linear, sine = eq30_rate(phi, self.psi_f, self.k), eq31_rate(phi, self.psi_f, self.k)
        linear[0] = -linear[-1]  # psi_F - pi and psi_F + pi are one point where eq 30 jumps: show the limit
        write_table(run_dir / "phase_plots.csv", ["phi", "eq30", "eq31"], np.column_stack([phi, linear, sine]))
        metrics = {}
        for name, rate in (("eq30", eq30_rate), ("eq31", eq31_rate)):
            found = as_array(find_fixed_points(lambda p, r=rate: r(p, self.psi_f, self.k), self.n_grid))
            found["d"] = 0.0
            write_csv(found, run_dir / f"fixed_points_{name}.csv")
            metrics[name] = summary(found)
            metrics[name]["jumps"] = int(np.sum(~np.isfinite(found["slope"])))
        return metrics
