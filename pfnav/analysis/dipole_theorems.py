"""Numerical checks of harmonic_smc's Theorems 1 and 2 for the dipole field of eq 18 (obstacle frozen).

Frame of the proofs: obstacle centre at the origin, goal at (D, 0). A *case* fixes D and the radius law:
``beta: null`` is Case 1 (R~ = R constant, or Rbar), a number is Case 2 (R~(r) = min(Rbar, R + h/(r beta)),
beta held fixed, with the E2 term of eq 26 where R~ is not saturated).

Theorem 1: inside the security circle (r < R~(r)) the radial component of E = -grad U is positive (the
flow points away from the obstacle). The proof assumes R~ < D; points where R~(r) >= D are counted apart
(``outside_hypothesis``), not claimed. Theorem 2: every gradient line (dp/ds = E/|E|, integrated with
scipy's solve_ivp) started outside the security circle ends at the goal. Writes ``theorem1.csv`` and
``theorem2.csv`` (one row per gradient line) and ``gradient_lines.csv`` (the sampled lines).
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, PositiveFloat, PositiveInt

from pfnav.analysis.base import AnalysisSpec
from pfnav.fields.harmonic_dipole import dipole_field, radius_gradient_term
from pfnav.registry import register


class TheoremCase(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    D: PositiveFloat = Field(description="obstacle-goal distance [m]")
    beta: PositiveFloat | None = Field(None, description="None: R~ constant (Case 1); else Case 2 with this beta")
    radius: PositiveFloat | None = Field(None, description="Case 1's constant R~ (default R; Rbar is the other)")
    starts_box: tuple[float, float, float, float] | None = Field(None, description="default: the analysis' box")


def case_field(points: np.ndarray, case: TheoremCase, R: float, R_max: float, h: float):
    """``(E (..., 2), R~ (...), r (...))`` of a case at points ``(..., 2)`` (obstacle at the origin)."""
    goal = np.array([case.D, 0.0])
    centre = np.zeros(2)
    r = np.linalg.norm(points, axis=-1)
    if case.beta is None:
        radius = np.full(r.shape, case.radius or R)
        return dipole_field(points, goal, centre, radius, case.D), radius, r
    raised = R + h / (r * case.beta)
    radius = np.minimum(R_max, raised)
    E = dipole_field(points, goal, centre, radius, case.D)
    e2 = np.where(raised < R_max, radius_gradient_term(r, radius, case.D, case.beta, h), 0.0)
    return E + (e2 / r)[..., None] * points, radius, r


@register("analysis", "dipole_theorems")
class DipoleTheoremsSpec(AnalysisSpec):
    """harmonic_smc Theorems 1-2 for the eq-18 dipole: outward flow inside R~, gradient lines end at the goal.

    Theorem 1 on a polar grid (sign of the radial component); Theorem 2 by integrating gradient lines."""

    type: Literal["dipole_theorems"] = "dipole_theorems"
    R: PositiveFloat = 1.0
    R_max: PositiveFloat = 20.0
    h: PositiveFloat = 2.0
    cases: list[TheoremCase] = Field(default_factory=lambda: [TheoremCase(name="static", D=6.0)])
    n_radii: PositiveInt = Field(60, description="Theorem 1: radii per case (0 < r < R~)")
    n_angles: PositiveInt = Field(72, description="Theorem 1: angles per radius")
    starts_box: tuple[float, float, float, float] = (-15.0, 15.0, -15.0, 15.0)
    n_starts: PositiveInt = Field(10, description="Theorem 2: starts per side of the grid (n x n)")
    goal_radius: PositiveFloat = Field(0.05, description="a line 'ends at the goal' inside this radius [m]")
    max_length: PositiveFloat = Field(200.0, description="arc length [m] after which a line counts as failed")

    def execute(self, spec, run_dir: Path) -> dict:
        from pfnav.output import write_csv

        t1_rows, t2_rows, lines = [], [], []
        metrics: dict = {"theorem1": {}, "theorem2": {}}
        for index, case in enumerate(self.cases):
            t1, rows = self._theorem1(case)
            metrics["theorem1"][case.name] = t1
            t1_rows += [[index, *row] for row in rows]
            t2, rows, sampled = self._theorem2(case)
            metrics["theorem2"][case.name] = t2
            t2_rows += [[index, *row] for row in rows]
            lines += [[index, *row] for row in sampled]
        write_csv(run_dir / "theorem1.csv", ["case", "r", "phi", "radius", "E_r", "in_hypothesis"], np.array(t1_rows))
        write_csv(run_dir / "theorem2.csv", ["case", "x0", "y0", "x_end", "y_end", "length", "reached"],
                  np.array(t2_rows))
        write_csv(run_dir / "gradient_lines.csv", ["case", "line", "x", "y"], np.array(lines))
        metrics["cases"] = [c.model_dump() for c in self.cases]
        return metrics

    def _theorem1(self, case: TheoremCase):
        phi = np.linspace(0, 2 * np.pi, self.n_angles, endpoint=False)
        # radii up to the largest possible circle; keep the points inside their own R~(r)
        r = np.geomspace(1e-3, self.R_max, 4 * self.n_radii)
        rr, pp = np.meshgrid(r, phi, indexing="ij")
        points = np.stack([rr * np.cos(pp), rr * np.sin(pp)], axis=-1)
        E, radius, _ = case_field(points, case, self.R, self.R_max, self.h)
        radial = np.sum(E * points, axis=-1) / rr
        inside = rr < radius
        hypothesis = inside & (radius < case.D)
        relaxed = inside & ~hypothesis
        rows = np.column_stack([rr[inside], pp[inside], radius[inside], radial[inside], hypothesis[inside]])
        return {"points_in_hypothesis": int(hypothesis.sum()),
                "fraction_positive": float(np.mean(radial[hypothesis] > 0)) if hypothesis.any() else None,
                "min_E_r": float(radial[hypothesis].min()) if hypothesis.any() else None,
                "outside_hypothesis": {"points": int(relaxed.sum()),
                                       "fraction_positive": float(np.mean(radial[relaxed] > 0))
                                       if relaxed.any() else None}}, rows

    def _theorem2(self, case: TheoremCase):
        from scipy.integrate import solve_ivp

        goal = np.array([case.D, 0.0])
        box = case.starts_box or self.starts_box
        xs = np.linspace(box[0], box[1], self.n_starts)
        ys = np.linspace(box[2], box[3], self.n_starts)
        starts = np.array([(x, y) for x in xs for y in ys])
        _, radius, r = case_field(starts, case, self.R, self.R_max, self.h)
        starts = starts[(r > radius) & (np.linalg.norm(starts - goal, axis=1) > self.goal_radius)]

        def flow(s, p):
            E, _, _ = case_field(p[None], case, self.R, self.R_max, self.h)
            return E[0] / np.linalg.norm(E[0])

        def at_goal(s, p):
            return np.linalg.norm(p - goal) - self.goal_radius

        at_goal.terminal = True
        rows, sampled = [], []
        for k, start in enumerate(starts):
            sol = solve_ivp(flow, (0.0, self.max_length), start, events=at_goal, max_step=0.25, rtol=1e-6,
                            atol=1e-8)
            end = sol.y[:, -1]
            reached = bool(np.linalg.norm(end - goal) <= self.goal_radius * 1.01)
            rows.append([*start, *end, sol.t[-1], reached])
            keep = np.unique(np.linspace(0, sol.y.shape[1] - 1, min(sol.y.shape[1], 60)).astype(int))
            sampled += [[k, *sol.y[:, i]] for i in keep]
        reached = np.array([row[-1] for row in rows], dtype=bool)
        return {"starts": len(rows), "fraction_reached": float(reached.mean()) if len(rows) else None,
                "max_length": float(max(row[-2] for row in rows)) if rows else None}, rows, sampled
