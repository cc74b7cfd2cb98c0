"""Simulate an NLAD robot and find the attractors of its heading dynamics at every logged time
(attractor_dynamics Fig 7).

The run writes ``timeseries.csv`` (as a plain simulation) and ``attractors.csv`` (t, phi, kind, slope):
at each logged sample the heading field f(phi) = f_tar + f_obs (eq 23 without f_stoch) is rebuilt from
the logged state (target direction, the sensor readings of that pose, virtual obstacles frozen at the
sensor directions of that pose) and its fixed points are found on the circle. ``tracking`` measures how
far the heading is from the nearest attractor after ``settle_time``, in the worst of ``realisations``
noise realisations (batch rows with point indices 0..n-1; row 0 is the one written and drawn).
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


def excursions(t: np.ndarray, outside: np.ndarray) -> list[tuple[float, float]]:
    """Maximal runs of consecutive samples flagged ``outside``: [(t_start, t_end)] (sample times)."""
    flags = np.concatenate([[False], outside, [False]])
    starts = np.flatnonzero(~flags[:-1] & flags[1:])
    ends = np.flatnonzero(flags[:-1] & ~flags[1:]) - 1
    return [(float(t[a]), float(t[b])) for a, b in zip(starts, ends, strict=True)]


def tracking_metrics(t, offsets, settle_time: float, angle_deg: float) -> dict:
    """How far the heading is from the nearest attractor: after ``settle_time`` and over the whole run.

    An excursion is a run of samples farther than ``angle_deg`` (or without any attractor); its duration
    counts from its first to one sample past its last outside sample.
    """
    after = t >= settle_time
    deg = np.rad2deg(offsets)
    outside_flags = ~(deg <= angle_deg)  # nan (no attractor) counts as outside
    outside = np.flatnonzero(outside_flags)
    stays_from = float(t[0]) if len(outside) == 0 else (float(t[outside[-1] + 1]) if outside[-1] + 1 < len(t)
                                                         else None)
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    runs = excursions(t, outside_flags)
    durations = [b - a + dt for a, b in runs]
    worst = int(np.nanargmax(deg)) if np.any(np.isfinite(deg)) else 0
    return {"settle_time": settle_time, "angle_deg": angle_deg,
            "max_offset_deg": float(np.nanmax(deg[after])) if np.any(after) else None,
            "samples_without_attractor": int(np.sum(np.isnan(deg[after]))),
            "fraction_within": float(np.mean(deg[after] <= angle_deg)) if np.any(after) else None,
            "stays_within_from": stays_from, "max_offset_deg_whole_run": float(np.nanmax(deg)),
            "time_of_max_offset": float(t[worst]),
            "excursions": len(runs), "time_outside": float(sum(durations)),
            "longest_excursion": float(max(durations)) if durations else 0.0,
            "excursion_intervals": [[a, b + dt] for a, b in runs]}


def _in_every_row(state: np.ndarray, system) -> np.ndarray:
    """One logged state as a batch (every row): a term's obstacles are per point, so row b of its answer is
    batch row b's own reading of that state."""
    return np.repeat(state[None], system.initial.shape[0], axis=0)


def _row_of(values: tuple, b: int) -> tuple:
    """Row ``b`` (kept as a batch of one) of each array of a term's answer."""
    return tuple(v[b : b + 1] for v in values) if isinstance(values, tuple) else values[b : b + 1]


def _worst(per_realisation: list[dict]) -> dict:
    """The tracking metrics of the worst realisation, field by field (largest offset, latest time)."""
    worst = dict(per_realisation[0])
    for key in ("max_offset_deg", "samples_without_attractor", "max_offset_deg_whole_run", "excursions",
                "time_outside", "longest_excursion", "first_two_attractors_time"):
        values = [m[key] for m in per_realisation]
        worst[key] = None if any(v is None for v in values) else max(values)
    worst["min_max_offset_deg_whole_run"] = min(m["max_offset_deg_whole_run"] for m in per_realisation)
    worst["min_longest_excursion"] = min(m["longest_excursion"] for m in per_realisation)
    fractions = [m["fraction_within"] for m in per_realisation]
    worst["fraction_within"] = None if any(f is None for f in fractions) else min(fractions)
    stays = [m["stays_within_from"] for m in per_realisation]
    worst["stays_within_from"] = None if any(v is None for v in stays) else max(stays)
    worst.pop("excursion_intervals", None)
    worst.pop("time_of_max_offset", None)
    return worst


@register("analysis", "heading_attractors")
class HeadingAttractorsSpec(AnalysisSpec):
    """Simulate, then the heading attractors at every logged time from the logged state (Fig 7)."""

    type: Literal["heading_attractors"] = "heading_attractors"
    term: str = Field("heading", description="name of the nlad_heading term whose field is analysed")
    velocity_term: str | None = Field("velocity", description="nlad_velocity term for the eq-25 check")
    settle_time: NonNegativeFloat = 0.0
    angle_deg: PositiveFloat = 5.0
    n_grid: PositiveInt = 1024
    realisations: PositiveInt = Field(1, description="noise realisations (batch rows); claims use the worst")

    def execute(self, spec, run_dir: Path) -> dict:
        from pfnav.analysis.metrics import point_metrics
        from pfnav.output import write_csv as write_table
        from pfnav.sim.simulate import simulate
        from pfnav.sim.system import build_system

        # Realisation r is batch row r with point index r: its stochastic force comes from
        # default_rng([seed, r]), so realisation 0 is the plain single run of this spec.
        system = build_system([spec] * self.realisations, point_indices=range(self.realisations))
        result = simulate(system, spec.sim)
        write_table(run_dir / "timeseries.csv", result.columns(), result.table(0))
        metrics = point_metrics(result, 0)
        heading = {t.label: t for t in spec.controller.terms}[self.term]
        per_realisation = []
        for b in range(self.realisations):
            t, phi, found = self._attractors(spec, system, result, heading, b)
            if b == 0:
                write_csv(found, run_dir / "attractors.csv")
            tracking = tracking_metrics(t, heading_offsets(t, phi, found), self.settle_time, self.angle_deg)
            n_att = np.array([np.sum((found["d"] == tk) & (found["kind"] == "attractor")) for tk in t])
            two = np.flatnonzero(n_att >= 2)
            tracking["first_two_attractors_time"] = float(t[two[0]]) if len(two) else None
            per_realisation.append(tracking)
        metrics["tracking"] = _worst(per_realisation)
        if self.velocity_term in system.term_names:
            closest = [self._closest_approach(system, result, b) for b in range(self.realisations)]
            metrics["closest_approach"] = min(closest, key=lambda c: c["obstacle_dominance"])
            metrics["closest_approach"]["max_min_reading"] = max(c["min_reading"] for c in closest)
        metrics["tracking_per_realisation"] = per_realisation
        every = [point_metrics(result, b) for b in range(self.realisations)]
        metrics["realisations_reached"] = int(sum(m["reached"] for m in every))
        metrics["realisations_min_clearance"] = min(m["min_clearance"] for m in every)
        metrics["warnings"] = self._hierarchy(spec, heading)
        for warning in metrics["warnings"]:
            print(f"warning: {spec.name}: {warning}", file=sys.stderr)
        return metrics

    def _attractors(self, spec, system, result, heading, b: int):
        """Logged times, heading and the fixed points of f (eq 23 without f_stoch) of batch row ``b``."""
        from pfnav.control.nlad_heading import target_direction

        term = system.terms[system.term_names.index(self.term)]
        rows = result.rows(b)
        t, states = result.t[rows], result.states[rows, b]
        readings = [_row_of(term.readings(tk, _in_every_row(states[k], system)), b) for k, tk in enumerate(t)]
        psi_i = np.concatenate([r[0] for r in readings])
        d_i = np.concatenate([r[1] for r in readings])
        psi_t = target_direction(system.plant, states, system.goal[b : b + 1])
        if heading.ablated("target_direction_relative"):  # the field the robot obeyed
            psi_t = psi_t - system.plant.heading(states)
        params = heading.law_params(heading.beta1, heading.beta2, heading.lambda_t)

        def field(phi, index):
            i = np.asarray(index, dtype=int)[:, 0]
            if len(i) == 1:  # the finder's scalar refinement: only the sensors that see something
                seen = np.isfinite(d_i[i[0]])
                return nlad_terms(phi, psi_t[i], psi_i[i][:, seen], d_i[i][:, seen], params).total
            return nlad_terms(phi, psi_t[i], psi_i[i], d_i[i], params).total

        found = fixed_points_on_grid(field, np.arange(len(t), dtype=float), n_grid=self.n_grid)
        found["d"] = t[found["d"].astype(int)]
        return t, system.plant.heading(states), found

    def _closest_approach(self, system, result, b: int) -> dict:
        """Eq 24 where the sensors read least (batch row ``b``): the speed v and the two desired speeds.

        ``obstacle_dominance`` = |v - V_tar| - |v - V_obs| > 0 when v is nearer V_obs ("in the presence of
        strong obstacle contributions the obstacle, c2, term dominates")."""
        velocity = system.terms[system.term_names.index(self.velocity_term)]
        rows = result.rows(b)
        t, states = result.t[rows], result.states[rows, b]
        readings = np.array([np.min(_row_of(velocity.readings(tk, _in_every_row(states[k], system)), b))
                             for k, tk in enumerate(t)])
        k = int(np.argmin(readings))
        v = float(system.plant.speed(states[k:k + 1])[0])
        desired = _row_of(velocity.desired(t[k], _in_every_row(states[k], system)), b)  # at that sample only
        v_tar, v_obs, w = (float(x[0]) for x in desired)
        return {"time": float(t[k]), "min_reading": float(readings[k]), "speed": v, "v_tar": v_tar, "v_obs": v_obs,
                "obstacle_weight": w, "obstacle_dominance": abs(v - v_tar) - abs(v - v_obs)}

    def _hierarchy(self, spec, heading) -> list[str]:
        velocity = {t.label: t for t in spec.controller.terms}.get(self.velocity_term or "")
        inf = float("inf")
        c1, c2 = (velocity.c1, velocity.c2) if velocity is not None else (inf, inf)
        return check_relaxation_hierarchy(abs(heading.lambda_t), heading.beta1, c1, c2)
