"""Bifurcation diagram of a heading law over the distance to the obstacle (attractor_dynamics Figs 3-5).

For every d of the grid: the fixed points of phi' = f(phi; d) on the circle (zeros and sign-changing
jumps, :mod:`pfnav.analysis.fixed_points`), written to ``bifurcation.csv`` (d, phi, kind, slope).

Metrics (every one measured from the fixed points; scalars where a sweep reports them per point):

* ``all`` / ``bands.<name>``: min/max numbers of attractors and repellers over the grid points strictly
  inside each band (the thresholds themselves are degenerate points);
* ``transitions``: where the (attractors, repellers) counts change along the grid, ``n_transitions``;
* ``regimes``: the count regimes from far to near (``sequence``, e.g. "1+1 > 2+2 > 1+1"), ``count``, and
  ``paper_picture`` (the sequence is exactly the paper's 1+1, 2+2, 1+1);
* ``thresholds``: the distances of the farthest (``upper``) and nearest (``lower``) transition, each
  refined from its grid bracket by bisection on the counts to ``refine_tol``;
* NLAD: ``pitchfork``: the fixed point at the target direction psi_t turns from attractor (far) to
  repeller (near) at ``measured`` (brentq on f'(psi_t; d)), against ``formula`` d* = beta2
  ln(beta1/lambda_t); probed at d* -+ eps (eps = 1, 2, 4, 8 mm): ``new_attractors`` (attractors within
  ``window`` of psi_t just inside), ``branch_exponent`` (slope of log phi_a vs log eps; 1/2 for the normal
  form of a pitchfork) and ``supercritical`` (an attractor at psi_t outside with no other fixed point in
  the window, inside a repeller at psi_t between two attractors that leave it continuously, exponent
  within 0.5 +- 0.15); ``back``: whether every attractor nearer than ``thresholds.lower`` sits at the back
  psi_t + pi, and where f'(psi_t + pi; d) changes sign (``back.measured``).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, PositiveFloat, PositiveInt

from pfnav.analysis.base import AnalysisSpec
from pfnav.analysis.fixed_points import counts, find_fixed_points, fixed_points_on_grid, transitions, write_csv
from pfnav.heading.fields import wrap_angle
from pfnav.heading.law_spec import HeadingLawSpec
from pfnav.registry import register

PAPER_SEQUENCE = ((1, 1), (2, 2), (1, 1))  # Fig 5, far to near
PROBE_STEPS = (0.001, 0.002, 0.004, 0.008)  # m, distances from the pitchfork at which its branches are measured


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


def regimes(per_d: dict[float, tuple[int, int]]) -> dict:
    """Runs of equal counts from far to near: the sequence, its length, and whether it is the paper's."""
    runs: list[tuple[int, int]] = []
    for d in sorted(per_d, reverse=True):
        if not runs or runs[-1] != per_d[d]:
            runs.append(per_d[d])
    return {"sequence": " > ".join(f"{a}+{r}" for a, r in runs), "count": len(runs),
            "paper_picture": tuple(runs) == PAPER_SEQUENCE}


class _Probe:
    """Fixed points of the law at single distances (refinement and pitchfork probes)."""

    def __init__(self, law: HeadingLawSpec, n_grid: int):
        self.field, self.n_grid = law.field(), n_grid

    def points(self, d: float):
        return find_fixed_points(lambda phi: self.field(phi[None, :], np.array([[d]]))[0], self.n_grid, d=d)

    def count(self, d: float) -> tuple[int, int]:
        pts = self.points(d)
        return (sum(p.kind == "attractor" for p in pts), sum(p.kind == "repeller" for p in pts))

    def slope(self, d, phi: float, step: float = 1e-6):
        """f'(phi; d) by a central difference; d a float or a 1-D array (one value per distance)."""
        dv = np.atleast_1d(np.asarray(d, dtype=float))
        f = self.field(np.tile([phi - step, phi + step], (dv.size, 1)), dv[:, None])
        s = (f[:, 1] - f[:, 0]) / (2 * step)
        return float(s[0]) if np.ndim(d) == 0 else s


def refine(probe: _Probe, lo: float, hi: float, tol: float) -> float:
    """Bisection on the counts between grid neighbours lo < hi whose counts differ: the transition point."""
    near = probe.count(lo)
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if probe.count(mid) == near:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def thresholds(probe: _Probe, changes: list[tuple], tol: float) -> dict:
    if not changes:
        return {"upper": None, "lower": None}
    out = {"upper": None, "lower": None}
    for name, (lo, hi, _, _) in (("upper", changes[-1]), ("lower", changes[0]))[: min(len(changes), 2)]:
        out[name] = refine(probe, lo, hi, tol)
        out[f"{name}_bracket"] = [float(lo), float(hi)]
    return out


def kind_at(points, phi: float, tol: float = 1e-6) -> str | None:
    here = [p.kind for p in points if abs(wrap_angle(p.phi - phi)) < tol]
    return here[0] if here else None


def sign_change(probe: _Probe, phi: float, ds: np.ndarray, negative_far: bool) -> tuple[float, float] | None:
    """The farthest grid bracket where f'(phi; d) changes sign, from negative far away when ``negative_far``
    (an attractor far away becomes a repeller) or positive far away otherwise."""
    s = probe.slope(ds, phi)
    for k in range(len(ds) - 1, 0, -1):
        far, near = s[k], s[k - 1]
        if (far < 0 < near) if negative_far else (far > 0 > near):
            return float(ds[k - 1]), float(ds[k])
    return None


def pitchfork(probe: _Probe, ds: np.ndarray, psi_t: float, formula: float | None, window: float) -> dict:
    """Where the fixed point at psi_t turns from attractor to repeller, and the branches there."""
    out: dict = {"formula": formula, "measured": None, "supercritical": False}
    bracket = sign_change(probe, psi_t, ds, negative_far=True)
    if bracket is None:
        return out
    from scipy.optimize import brentq

    d_star = float(brentq(lambda d: probe.slope(d, psi_t), *bracket, xtol=1e-10))
    out.update(measured=d_star, bracket=list(bracket),
               formula_error=None if formula is None else abs(d_star - formula))
    offsets, outside_ok, inside_ok = [], True, True
    for eps in PROBE_STEPS:
        far = probe.points(d_star + eps)
        close = [p for p in far if abs(wrap_angle(p.phi - psi_t)) < window]
        outside_ok &= kind_at(far, psi_t) == "attractor" and len(close) == 1
        near = probe.points(d_star - eps)
        side = [p for p in near if p.kind == "attractor" and 1e-6 < abs(wrap_angle(p.phi - psi_t)) < window]
        inside_ok &= kind_at(near, psi_t) == "repeller" and len(side) == 2
        if len(side) == 2:
            a, b = sorted(wrap_angle(p.phi - psi_t) for p in side)
            inside_ok &= bool(abs(a + b) < 1e-6)
            offsets.append(0.5 * (b - a))
    exponent = (float(np.polyfit(np.log(PROBE_STEPS), np.log(offsets), 1)[0])
                if len(offsets) == len(PROBE_STEPS) else None)
    out.update(center_far_is_attractor=bool(outside_ok), center_near_is_repeller=bool(inside_ok),
               new_attractors=len(side), branch_offset_deg=[float(np.rad2deg(x)) for x in offsets],
               branch_exponent=exponent,
               supercritical=bool(outside_ok and inside_ok and exponent is not None and abs(exponent - 0.5) <= 0.15))
    return out


def back(probe: _Probe, rows: np.ndarray, ds: np.ndarray, psi_back: float, lower: float | None) -> dict:
    """Attractors nearer than the lower threshold: all at the back? And where f'(back) changes sign."""
    from scipy.optimize import brentq

    bracket = sign_change(probe, psi_back, ds, negative_far=False)
    measured = (float(brentq(lambda d: probe.slope(d, psi_back), *bracket, xtol=1e-10))
                if bracket is not None else None)
    if lower is None:
        return {"measured": measured, "attractor_at_back": False, "max_offset_deg": None}
    att = rows[(rows["kind"] == "attractor") & (rows["d"] < lower)]
    offset = np.abs(wrap_angle(att["phi"] - psi_back))
    return {"measured": measured, "attractor_at_back": bool(len(att) and np.all(offset < 1e-6)),
            "max_offset_deg": float(np.rad2deg(offset.max())) if len(att) else None}


@register("analysis", "heading_bifurcation")
class HeadingBifurcationSpec(AnalysisSpec):
    """Fixed points of a heading law vs obstacle distance (attractor_dynamics Figs 3-5), bifurcation.csv."""

    type: Literal["heading_bifurcation"] = "heading_bifurcation"
    heading: HeadingLawSpec = HeadingLawSpec(law="nlad")
    distances: DistanceGridSpec = DistanceGridSpec()
    n_grid: PositiveInt = Field(2048, description="heading samples on the circle before brentq refinement")
    bands: list[DistanceBandSpec] = Field(default_factory=list)
    refine_tol: PositiveFloat = Field(1e-6, description="m, bisection tolerance of the refined thresholds")
    # thresholds.lower is the nearest transition only when there are two or more
    window_deg: PositiveFloat = Field(45.0, description="neighbourhood of psi_t in which the pitchfork "
                                      "branches are looked for")

    def execute(self, spec, run_dir: Path) -> dict:
        ds = self.distances.values()
        rows = fixed_points_on_grid(self.heading.field(), ds, n_grid=self.n_grid)
        write_csv(rows, run_dir / "bifurcation.csv")
        per_d = counts(rows, ds)
        changes = transitions(rows, ds)
        probe = _Probe(self.heading, self.n_grid)
        metrics = {
            "law": self.heading.law,
            "grid": {"d_min": float(ds[0]), "d_max": float(ds[-1]), "step": self.distances.step,
                     "n_distances": len(ds), "n_grid": self.n_grid},
            "all": band_counts(per_d, -np.inf, np.inf),
            "bands": {b.name: band_counts(per_d, b.d_min, b.d_max) for b in self.bands},
            "transitions": [{"d_before": a, "d_after": b, "before": list(ca), "after": list(cb)}
                            for a, b, ca, cb in changes],
            "n_transitions": len(changes),
            "regimes": regimes(per_d),
            "thresholds": thresholds(probe, changes, self.refine_tol),
            "warnings": self.heading.warnings(),
        }
        if self.heading.law == "nlad":
            metrics["pitchfork"] = pitchfork(probe, ds, 0.0, self.heading.nlad.pitchfork_formula(),
                                             np.deg2rad(self.window_deg))
            metrics["back"] = back(probe, rows, ds, np.pi, metrics["thresholds"]["lower"])
        else:
            att = rows[rows["kind"] == "attractor"]
            offset = wrap_angle(att["phi"] - self.heading.force_direction(att["d"]))
            metrics["max_attractor_offset_from_psi_f"] = float(np.max(np.abs(offset))) if len(att) else None
            metrics["jumps"] = int(np.sum(~np.isfinite(rows["slope"])))
            for name, d in (("nearest", ds[0]), ("farthest", ds[-1])):  # |phi*| of the attractor, degrees
                here = att[att["d"] == d]
                deg = float(np.rad2deg(np.abs(here["phi"]).max())) if len(here) else None
                metrics[f"attractor_deg_at_{name}"] = deg
            metrics["zeros"] = int(np.sum(np.isfinite(rows["slope"])))
            per_d_zeros = [int(np.sum(np.isfinite(rows["slope"][rows["d"] == d]))) for d in ds]
            per_d_jumps = [int(np.sum(~np.isfinite(rows["slope"][rows["d"] == d]))) for d in ds]
            metrics["zeros_per_distance"] = {"min": min(per_d_zeros), "max": max(per_d_zeros)}
            metrics["jumps_per_distance"] = {"min": min(per_d_jumps), "max": max(per_d_jumps)}
        for warning in metrics["warnings"]:
            print(f"warning: {spec.name}: {warning}", file=sys.stderr)
        return metrics

