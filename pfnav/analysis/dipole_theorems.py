"""Numerical checks of harmonic_smc's Theorems 1 and 2 for the dipole field of eq 18 (obstacle frozen).

Frame of the proofs: obstacle centre at the origin, goal at (D, 0). A *case* fixes D and the radius law:
``beta: null`` is Case 1 (R~ = R constant, or Rbar), a number is Case 2 (R~(r) = min(Rbar, R + h/(r beta)),
beta held fixed, with the E2 term of eq 26 where R~ is not saturated).

Theorem 1: inside the security circle (r < R~(r)) the radial component of E = -grad U is positive (the
flow points away from the obstacle). The proof assumes R~ < D; points where R~(r) >= D are counted apart
(``outside_hypothesis``), not claimed. Theorem 2: every gradient line (dp/ds = E/|E|, integrated with
scipy's solve_ivp) started outside the security circle ends at the goal. Writes ``theorem1.csv`` and
``theorem2.csv`` (one row per gradient line) and ``gradient_lines.csv`` (the sampled lines).

The field is the harmonic_smc term's own (:func:`pfnav.fields.harmonic_dipole.time_varying_field` with the
term's law: its E2 flag, beta guard and ablations), each case's radius branch set by the relative velocity
(:func:`case_velocity`). Two direct checks beside the theorems: E against a central-difference gradient of
eq 18 written from the paper (``gradient``: E2 of eq 26 is the part through R~(r)), and the zero of E_r
behind the obstacle against R~ (``far_side_zero``: rho1 = R~/(R~ + D) puts it on the security circle).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, PositiveFloat, PositiveInt

from pfnav.analysis.base import AnalysisSpec
from pfnav.fields.harmonic_dipole import DipoleLaw, time_varying_field
from pfnav.registry import register


class TheoremCase(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    D: PositiveFloat = Field(description="obstacle-goal distance [m]")
    beta: PositiveFloat | None = Field(None, description="None: R~ constant (Case 1); else Case 2 with this beta")
    radius: PositiveFloat | None = Field(None, description="Case 1's constant R~ (default R; Rbar is the other)")
    starts_box: tuple[float, float, float, float] | None = Field(None, description="default: the analysis' box")


def case_velocity(points: np.ndarray, case: TheoremCase, law: DipoleLaw) -> tuple[np.ndarray, DipoleLaw]:
    """The robot velocity ``(..., 2)`` (obstacle at rest) that puts every point on the case's radius branch
    of eqs 19-20 through the term's own law: receding (V_r = +1 m/s: R~ = R), head-on (V_theta = 0,
    V_r = -1: beta = 0, R~ = Rbar) or approaching with |V_theta|/|V| = beta (R~ = R + h/(r beta)). A Case 1
    radius other than R or Rbar is the law with R set to it (receding). Returns the velocity and the law."""
    r = np.linalg.norm(points, axis=-1, keepdims=True)
    e = -points / np.maximum(r, 1e-300)  # robot -> obstacle (at the origin)
    across = np.stack([-e[..., 1], e[..., 0]], axis=-1)
    if case.beta is not None:
        # V_r < 0 even at beta = 1 (a purely tangential V is not approaching): -1e-6 m/s at least
        closing = max(np.sqrt(max(1 - case.beta**2, 0.0)), 1e-6)
        relative = -closing * e + np.sqrt(1 - closing**2) * across
    elif case.radius is not None and np.isclose(case.radius, law.R_max):
        relative = -e
    else:
        relative = e
        if case.radius is not None and not np.isclose(case.radius, law.R):
            law = replace(law, R=case.radius, R_max=max(law.R_max, 2 * case.radius))
    return -relative, law  # V_O - V_R = relative with V_O = 0


def case_field(points: np.ndarray, case: TheoremCase, law: DipoleLaw):
    """``(E (..., 2), R~ (...), r (...), grown (...))`` of a case at points ``(..., 2)`` (obstacle at the
    origin, goal at (D, 0)), evaluated by the harmonic_smc term's own field code with its law (flags,
    beta's guard, ablations): a Theorem check then follows the controller, E2 included or not."""
    points = np.asarray(points, dtype=float)
    velocity, law = case_velocity(points, case, law)
    E, info = time_varying_field(points, velocity, np.array([case.D, 0.0]), np.zeros(2), np.zeros(2), law)
    return E, info["radius"], info["r"], info["grown"]


def potential_eq18(points: np.ndarray, D: float, R: float, h: float, beta: float) -> np.ndarray:
    """U of eq 18 with R~(r) = R + h/(r beta) (the grown branch, beta fixed), written from the paper:
    U = R~/(R~ + D) ln(R~/delta1) - ln(1/delta0), obstacle at the origin, goal at (D, 0)."""
    delta1 = np.linalg.norm(points, axis=-1)
    delta0 = np.linalg.norm(points - np.array([D, 0.0]), axis=-1)
    radius = R + h / (delta1 * beta)
    return radius / (radius + D) * np.log(radius / delta1) - np.log(1 / delta0)


@register("analysis", "dipole_theorems")
class DipoleTheoremsSpec(AnalysisSpec):
    """harmonic_smc Theorems 1-2 for the eq-18 dipole: outward flow inside R~, gradient lines end at the goal.

    Theorem 1 on a polar grid (sign of the radial component); Theorem 2 by integrating gradient lines."""

    type: Literal["dipole_theorems"] = "dipole_theorems"
    term: str = Field("smc", description="the harmonic_smc term whose law is checked (if the spec has one)")
    R: PositiveFloat = Field(1.0, description="R without such a term")
    R_max: PositiveFloat = Field(20.0, description="Rbar without such a term")
    h: PositiveFloat = Field(2.0, description="h without such a term")
    cases: list[TheoremCase] = Field(default_factory=lambda: [TheoremCase(name="static", D=6.0)])
    n_radii: PositiveInt = Field(60, description="Theorem 1: radii per case (0 < r < R~)")
    n_angles: PositiveInt = Field(72, description="Theorem 1: angles per radius")
    starts_box: tuple[float, float, float, float] = (-15.0, 15.0, -15.0, 15.0)
    n_starts: PositiveInt = Field(10, description="Theorem 2: starts per side of the grid (n x n)")
    goal_radius: PositiveFloat = Field(0.05, description="a line 'ends at the goal' inside this radius [m]")
    max_length: PositiveFloat = Field(200.0, description="arc length [m] after which a line counts as failed")

    def law(self, spec=None) -> DipoleLaw:
        """The field law checked: the harmonic_smc term ``term`` of the spec's controller if it has one (its
        R, Rbar, h, E2 flag, beta guard and ablations), else R, R_max, h here with E2."""
        terms = [t for t in (spec.controller.terms if spec is not None and spec.controller else [])
                 if t.type == "harmonic_smc" and t.label == self.term]
        return terms[0].law if terms else DipoleLaw(R=self.R, R_max=self.R_max, h=self.h)

    def execute(self, spec, run_dir: Path) -> dict:
        from pfnav.output import write_csv

        law = self.law(spec)
        t1_rows, t2_rows, lines = [], [], []
        metrics: dict = {"theorem1": {}, "theorem2": {}, "gradient": {}, "far_side_zero": {},
                         "law": {"R": law.R, "R_max": law.R_max, "h": law.h, "E2": law.radius_gradient}}
        for index, case in enumerate(self.cases):
            t1, rows = self._theorem1(case, law)
            metrics["theorem1"][case.name] = t1
            t1_rows += [[index, *row] for row in rows]
            t2, rows, sampled = self._theorem2(case, law)
            metrics["theorem2"][case.name] = t2
            t2_rows += [[index, *row] for row in rows]
            lines += [[index, *row] for row in sampled]
            metrics["far_side_zero"][case.name] = self._far_side_zero(case, law)
            if case.beta is not None:
                metrics["gradient"][case.name] = self._gradient(case, law)
        write_csv(run_dir / "theorem1.csv", ["case", "r", "phi", "radius", "E_r", "in_hypothesis"], np.array(t1_rows))
        write_csv(run_dir / "theorem2.csv", ["case", "x0", "y0", "x_end", "y_end", "length", "reached"],
                  np.array(t2_rows))
        write_csv(run_dir / "gradient_lines.csv", ["case", "line", "x", "y"], np.array(lines))
        metrics["cases"] = [c.model_dump() for c in self.cases]
        return metrics

    def _gradient(self, case: TheoremCase, law: DipoleLaw, step: float = 1e-6) -> dict:
        """E of the term against -grad U of eq 18 (:func:`potential_eq18`) by central differences, on a
        polar grid where R~ = R + h/(r beta) is not saturated (0.05 m < r < 3 R~, away from the goal):
        the E2 term of eq 26 is the part of -grad U that comes through R~(r). Relative error per point."""
        phi = np.linspace(0, 2 * np.pi, self.n_angles, endpoint=False)
        r = np.geomspace(0.05, 3 * (law.R + law.h / case.beta), self.n_radii)
        rr, pp = np.meshgrid(r, phi, indexing="ij")
        points = np.stack([rr * np.cos(pp), rr * np.sin(pp)], axis=-1).reshape(-1, 2)
        raised = law.R + law.h / (np.linalg.norm(points, axis=1) * case.beta)
        keep = (raised < law.R_max * (1 - 1e-3)) & (np.linalg.norm(points - [case.D, 0.0], axis=1) > 0.05)
        points = points[keep]
        E, _, _, grown = case_field(points, case, law)
        grad = np.stack([(potential_eq18(points + d, case.D, law.R, law.h, case.beta)
                          - potential_eq18(points - d, case.D, law.R, law.h, case.beta)) / (2 * step)
                         for d in (np.array([step, 0.0]), np.array([0.0, step]))], axis=-1)
        error = np.linalg.norm(E + grad, axis=1) / np.linalg.norm(grad, axis=1)
        return {"points": int(len(points)), "grown_fraction": float(np.mean(grown)),
                "max_relative_error": float(error.max()), "median_relative_error": float(np.median(error))}

    def _far_side_zero(self, case: TheoremCase, law: DipoleLaw) -> dict:
        """Where E_r = 0 on the axis behind the obstacle (phi = pi, away from the goal), by bisection of the
        term's field, against R~ there. Theorem 1's invariant circle: with rho1 = R~/(R~ + D), eq 22 gives
        E_r = rho1/r - 1/(r + D) on that axis, zero exactly at r = rho1 D/(1 - rho1) = R~ (Case 1); with
        E2 > 0 (Case 2) the zero lies outside, r >= R~(r)."""
        def radial(r):
            E, radius, _, _ = case_field(np.array([[-r, 0.0]]), case, law)
            return -E[0, 0], radius[0]

        low, high = 1e-3, 10 * law.R_max
        if radial(low)[0] <= 0 or radial(high)[0] >= 0:
            return {"radius": None, "ratio": None}
        for _ in range(200):
            mid = np.sqrt(low * high)
            low, high = (mid, high) if radial(mid)[0] > 0 else (low, mid)
        zero = float(np.sqrt(low * high))
        return {"radius": zero, "security_radius": float(radial(zero)[1]), "ratio": zero / float(radial(zero)[1])}

    def _theorem1(self, case: TheoremCase, law: DipoleLaw | None = None):
        law = law or self.law()
        phi = np.linspace(0, 2 * np.pi, self.n_angles, endpoint=False)
        # radii up to the largest possible circle; keep the points inside their own R~(r)
        r = np.geomspace(1e-3, law.R_max, 4 * self.n_radii)
        rr, pp = np.meshgrid(r, phi, indexing="ij")
        points = np.stack([rr * np.cos(pp), rr * np.sin(pp)], axis=-1)
        E, radius, _, _ = case_field(points, case, law)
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

    def _theorem2(self, case: TheoremCase, law: DipoleLaw | None = None):
        law = law or self.law()
        from scipy.integrate import solve_ivp

        goal = np.array([case.D, 0.0])
        box = case.starts_box or self.starts_box
        xs = np.linspace(box[0], box[1], self.n_starts)
        ys = np.linspace(box[2], box[3], self.n_starts)
        starts = np.array([(x, y) for x in xs for y in ys])
        _, radius, r, _ = case_field(starts, case, law)
        starts = starts[(r > radius) & (np.linalg.norm(starts - goal, axis=1) > self.goal_radius)]

        # every line at once, one solve_ivp: d(p_k)/ds = E/|E| slowed to min(1, (d_k - r_g)/r_g) within 2 r_g
        # of the goal (d_k its distance). That reparametrises each line without bending it, and stops it
        # smoothly at the goal circle; the last state component of each line is its own arc length.
        n, radius_g = len(starts), self.goal_radius

        def flow(s, y):
            p = y[:2 * n].reshape(n, 2)
            E, _, _, _ = case_field(p, case, law)
            to_goal = np.linalg.norm(p - goal, axis=1)
            speed = np.clip((to_goal - radius_g) / radius_g, 0.0, 1.0)
            direction = E / np.maximum(np.linalg.norm(E, axis=1, keepdims=True), 1e-300)
            return np.concatenate([(speed[:, None] * direction).ravel(), speed])

        def all_at_goal(s, y):
            return np.max(np.linalg.norm(y[:2 * n].reshape(n, 2) - goal, axis=1)) - 1.005 * radius_g  # < 1.01

        all_at_goal.terminal = True
        rows, sampled = [], []
        if n:
            sol = solve_ivp(flow, (0.0, self.max_length), np.concatenate([starts.ravel(), np.zeros(n)]),
                            events=all_at_goal, max_step=0.25, rtol=1e-6, atol=1e-8)
            paths, lengths = sol.y[:2 * n].reshape(n, 2, -1), sol.y[2 * n:, -1]
            keep = np.unique(np.linspace(0, sol.y.shape[1] - 1, min(sol.y.shape[1], 60)).astype(int))
            for k, start in enumerate(starts):
                end = paths[k, :, -1]
                reached = bool(np.linalg.norm(end - goal) <= radius_g * 1.01)
                rows.append([*start, *end, float(lengths[k]), reached])
                sampled += [[k, *paths[k, :, i]] for i in keep]
        reached = np.array([row[-1] for row in rows], dtype=bool)
        return {"starts": len(rows), "fraction_reached": float(reached.mean()) if len(rows) else None,
                "max_length": float(max(row[-2] for row in rows)) if rows else None}, rows, sampled
