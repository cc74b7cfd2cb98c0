"""Simulate an NLAD robot and find the attractors of its heading dynamics at every logged time
(attractor_dynamics Fig 7).

The run writes ``timeseries.csv`` (as a plain simulation) and ``attractors.csv`` (t, phi, kind, slope):
at each logged sample the heading field f(phi) = f_tar + f_obs (eq 23 without f_stoch) is rebuilt from
the logged state (target direction, the sensor readings of that pose, virtual obstacles frozen at the
sensor directions of that pose) and its fixed points are found on the circle. ``tracking`` measures how
far the heading is from the nearest attractor after ``settle_time``.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveFloat, PositiveInt

from pfnav.analysis.base import AnalysisSpec
from pfnav.analysis.fixed_points import fixed_points_on_grid, write_csv
from pfnav.heading.fields import check_relaxation_hierarchy, nlad_terms, wrap_angle
from pfnav.registry import register


def heading_offsets(t: np.ndarray, phi: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """|wrap(phi(t) - nearest attractor)| per sample (rad; nan where there is no attractor)."""
    out = np.full(len(t), np.nan)
    att = rows[rows["kind"] == "attractor"]
    for k, tk in enumerate(t):
        here = att["phi"][att["d"] == tk]
        if len(here):
            out[k] = np.min(np.abs(wrap_angle(phi[k] - here)))
    return out


def tracking_metrics(t, offsets, settle_time: float, angle_deg: float) -> dict:
    after = t >= settle_time
    deg = np.rad2deg(offsets)
    outside = np.flatnonzero(~(deg <= angle_deg))  # nan (no attractor) counts as outside
    stays_from = float(t[0]) if len(outside) == 0 else (float(t[outside[-1] + 1]) if outside[-1] + 1 < len(t)
                                                         else None)
    return {"settle_time": settle_time, "angle_deg": angle_deg,
            "max_offset_deg": float(np.nanmax(deg[after])) if np.any(after) else None,
            "samples_without_attractor": int(np.sum(np.isnan(deg[after]))),
            "fraction_within": float(np.mean(deg[after] <= angle_deg)) if np.any(after) else None,
            "stays_within_from": stays_from, "max_offset_deg_whole_run": float(np.nanmax(deg))}


@register("analysis", "heading_attractors")
class HeadingAttractorsSpec(AnalysisSpec):
    """Simulate, then the heading attractors at every logged time from the logged state (Fig 7)."""

    type: Literal["heading_attractors"] = "heading_attractors"
    term: str = Field("heading", description="name of the nlad_heading term whose field is analysed")
    velocity_term: str | None = Field("velocity", description="nlad_velocity term for the eq-25 check")
    settle_time: NonNegativeFloat = 0.0
    angle_deg: PositiveFloat = 5.0
    n_grid: PositiveInt = 1024

    def execute(self, spec, run_dir: Path) -> dict:
        from pfnav.analysis.metrics import point_metrics
        from pfnav.control.nlad_heading import target_direction
        from pfnav.output import write_csv as write_table
        from pfnav.sim.simulate import simulate
        from pfnav.sim.system import build_system

        system = build_system([spec])
        result = simulate(system, spec.sim)
        write_table(run_dir / "timeseries.csv", result.columns(), result.table(0))
        metrics = point_metrics(result, 0)
        term_spec = {t.label: t for t in spec.controller.terms}
        heading, term = term_spec[self.term], system.terms[system.term_names.index(self.term)]
        rows = result.rows(0)
        t, states = result.t[rows], result.states[rows, 0]
        readings = [term.readings(tk, states[k:k + 1]) for k, tk in enumerate(t)]
        psi_i = np.concatenate([r[0] for r in readings])
        d_i = np.concatenate([r[1] for r in readings])
        psi_t = target_direction(system.plant, states, system.goal)
        params = heading.sensors.nlad_params(heading.beta1, heading.beta2, heading.lambda_t, heading.periodic)

        def field(phi, index):
            i = np.asarray(index, dtype=int)[:, 0]
            return nlad_terms(phi, psi_t[i], psi_i[i], d_i[i], params).total

        found = fixed_points_on_grid(field, np.arange(len(t), dtype=float), n_grid=self.n_grid)
        found["d"] = t[found["d"].astype(int)]
        write_csv(found, run_dir / "attractors.csv")
        phi = system.plant.heading(states)
        offsets = heading_offsets(t, phi, found)
        metrics["tracking"] = tracking_metrics(t, offsets, self.settle_time, self.angle_deg)
        metrics["warnings"] = self._hierarchy(spec, heading)
        for warning in metrics["warnings"]:
            print(f"warning: {spec.name}: {warning}", file=sys.stderr)
        return metrics

    def _hierarchy(self, spec, heading) -> list[str]:
        velocity = {t.label: t for t in spec.controller.terms}.get(self.velocity_term or "")
        inf = float("inf")
        c1, c2 = (velocity.c1, velocity.c2) if velocity is not None else (inf, inf)
        return check_relaxation_hierarchy(heading.lambda_t, heading.beta1, c1, c2)
