"""Critical points of the 2-D Khatib potential with the damped point mass's eigenvalues (attractor_dynamics
eqs 4-5 and 9-13).

U(x) = xi |x - x_t|^2 / 2 + sum_i eta (1/d_i - 1/d0)^2 / 2 (d_i < d0), d_i the signed distance to the
experiment's obstacles (any shape). Each critical point gets its Hessian, the eq-11 Jacobian eigenvalues
(numerically) and those of eqs 12-13 (closed form); both are written to ``critical_points.csv``. A second
check on a case with a closed form: the single quadratic well (no obstacle) has A = C = xi, B = 0, so
each of mu_{1,2}, mu_{3,4} is the double pair (-kd +- sqrt(kd^2 - 4 xi)) / 2.
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveFloat, PositiveInt

from pfnav.analysis.base import AnalysisSpec
from pfnav.analysis.critical_points import damped_eigenvalues, damped_eigenvalues_closed_form, find_critical_points
from pfnav.obstacles.obstacle import Obstacle
from pfnav.registry import register

CSV_COLUMNS = ["x", "y", "kind", "potential_kind", "value", "A", "B", "C",
               *[f"mu{i}_{part}" for i in range(1, 5) for part in ("re", "im")], "closed_form_deviation"]


def khatib_potential(obstacles, goal, xi: float, eta: float, d0: float):
    """U(x, y), batched over arrays of any shape; +inf inside obstacles."""
    def U(x, y):
        points = np.stack(np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float)), axis=-1)
        flat = points.reshape(-1, 2)
        u = 0.5 * xi * np.sum((flat - goal) ** 2, axis=1)
        for obstacle in obstacles:
            d = obstacle.signed_distance(flat)
            with np.errstate(divide="ignore", invalid="ignore"):
                rep = np.where(d < d0, 0.5 * eta * (1.0 / d - 1.0 / d0) ** 2, 0.0)
            u = u + np.where(d > 0, rep, np.inf)
        return u.reshape(points.shape[:-1])
    return U


def closed_form_deviation(hessian: np.ndarray, kd: float, numeric: np.ndarray) -> float:
    """Largest distance from each eq 12-13 eigenvalue to the numerically computed set."""
    (A, B), (_, C) = hessian
    closed = damped_eigenvalues_closed_form(A, B, C, kd)
    return float(max(np.min(np.abs(numeric - mu)) for mu in closed))


@register("analysis", "khatib_critical_points")
class KhatibCriticalPointsSpec(AnalysisSpec):
    """Critical points of the Khatib potential, eq 11-13 eigenvalues and type (attractor_dynamics 2.2)."""

    type: Literal["khatib_critical_points"] = "khatib_critical_points"
    xi: PositiveFloat = 1.0
    eta: NonNegativeFloat = 0.02
    d0: PositiveFloat = 0.5
    kd: NonNegativeFloat = 1.0
    goal: tuple[float, float] = (0.6, 0.0)
    box: tuple[tuple[float, float], tuple[float, float]] = ((-1.5, 1.5), (-1.5, 1.5))
    n_grid: PositiveInt = Field(121, description="seed grid per axis")

    def execute(self, spec, run_dir: Path) -> dict:
        obstacles = [Obstacle(o.name or f"obstacle{i}", o.shape.build(), o.motion.build())
                     for i, o in enumerate(spec.obstacles)]
        U = khatib_potential(obstacles, np.asarray(self.goal), self.xi, self.eta, self.d0)
        points = find_critical_points(U, self.box, self.kd, n_grid=self.n_grid)
        rows, deviations = [], []
        for p in points:
            deviation = closed_form_deviation(p.hessian, self.kd, p.eigenvalues)
            deviations.append(deviation)
            mu = [v for m in p.eigenvalues for v in (m.real, m.imag)]
            rows.append([p.x, p.y, p.kind, p.potential_kind, p.value, p.hessian[0, 0], p.hessian[0, 1],
                         p.hessian[1, 1], *mu, deviation])
        with open(run_dir / "critical_points.csv", "w", newline="") as handle:
            writer = csv.writer(handle)
            writer.writerow(CSV_COLUMNS)
            writer.writerows([[v if isinstance(v, str) else repr(float(v)) for v in row] for row in rows])
        kinds = [p.kind for p in points]
        sinks = [p for p in points if p.kind == "sink"]
        well = np.array([[self.xi, 0.0], [0.0, self.xi]])
        root = np.sqrt(self.kd**2 - 4 * self.xi + 0j)
        expected = np.array([(-self.kd + root) / 2] * 2 + [(-self.kd - root) / 2] * 2)
        numeric = damped_eigenvalues(well, self.kd)
        well_error = float(max(np.min(np.abs(numeric - mu)) for mu in expected))
        return {
            "n_points": len(points),
            "n_sinks": kinds.count("sink"),
            "n_saddles": kinds.count("saddle"),
            "n_other": len(points) - kinds.count("sink") - kinds.count("saddle"),
            "sinks_are_minima": all(p.potential_kind == "minimum" for p in sinks),
            "saddles_are_not_minima": all(p.potential_kind != "minimum" for p in points if p.kind == "saddle"),
            "max_closed_form_deviation": max(deviations) if deviations else None,
            "goal_sink_error": min((float(np.hypot(p.x - self.goal[0], p.y - self.goal[1])) for p in sinks),
                                   default=None),
            "quadratic_well_deviation": well_error,
            "points": [{"x": p.x, "y": p.y, "kind": p.kind, "potential_kind": p.potential_kind} for p in points],
        }
