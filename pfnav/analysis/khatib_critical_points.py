"""Critical points of the 2-D Khatib potential with the damped point mass's eigenvalues (attractor_dynamics
eqs 4-5 and 9-13).

U(x) = xi |x - x_t|^2 / 2 + sum_i eta (1/d_i - 1/d0)^2 / 2 (d_i < d0), d_i the signed distance to the
experiment's obstacles (any shape). Each critical point gets its Hessian, the eq-11 Jacobian eigenvalues
(numerically) and those of eqs 12-13 (closed form); both are written to ``critical_points.csv``. A second
check on a case with a closed form: the single quadratic well (no obstacle) has A = C = xi, B = 0, so
each of mu_{1,2}, mu_{3,4} is the double pair (-kd +- sqrt(kd^2 - 4 xi)) / 2. With disc obstacles only,
each Hessian is also compared with its closed form (:func:`disc_hessian`). ``robot_radius`` measures d from
a disc robot's rim, as the heading-robot PFM terms do. A sink away from the goal (a spurious minimum, the
paper's footnote 2) is reported with its Hessian eigenvalues (``spurious_minimum``).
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
from pfnav.obstacles.shapes import CircleSpec
from pfnav.registry import register

CSV_COLUMNS = ["x", "y", "kind", "potential_kind", "value", "A", "B", "C",
               *[f"mu{i}_{part}" for i in range(1, 5) for part in ("re", "im")], "closed_form_deviation"]


def khatib_potential(obstacles, goal, xi: float, eta: float, d0: float, robot_radius: float = 0.0):
    """U(x, y), batched over arrays of any shape; +inf inside obstacles.

    d is measured from a disc robot's rim (``robot_radius``, the obstacles grown by it; 0: a point robot),
    as the heading-robot PFM terms do."""
    def U(x, y):
        points = np.stack(np.broadcast_arrays(np.asarray(x, float), np.asarray(y, float)), axis=-1)
        flat = points.reshape(-1, 2)
        u = 0.5 * xi * np.sum((flat - goal) ** 2, axis=1)
        for obstacle in obstacles:
            d = obstacle.signed_distance(flat) - robot_radius
            with np.errstate(divide="ignore", invalid="ignore"):
                rep = np.where(d < d0, 0.5 * eta * (1.0 / d - 1.0 / d0) ** 2, 0.0)
            u = u + np.where(d > 0, rep, np.inf)
        return u.reshape(points.shape[:-1])
    return U


def disc_hessian(point, discs, xi: float, eta: float, d0: float, robot_radius: float = 0.0) -> np.ndarray:
    """Closed-form Hessian of U (eqs 4-5) at ``point`` for disc obstacles ``discs = [(centre, radius), ...]``.

    The attractive part gives xi I.
    Each disc's U_r depends on x through d = |x - c| - r - R only: with n = (x - c)/|x - c|,
    grad d = n and Hess d = (I - n n^T)/|x - c|, so Hess U_r = U_r''(d) n n^T + U_r'(d) (I - n n^T)/|x - c|,
    U_r' = -eta (1/d - 1/d0)/d^2, U_r'' = eta (1/d^4 + 2 (1/d - 1/d0)/d^3) (d < d0; 0 beyond). An
    independent check of the finite-difference Hessian the classification uses.
    """
    hessian = xi * np.eye(2)
    for centre, radius in discs:
        offset = np.asarray(point, float) - np.asarray(centre, float)
        rho = float(np.hypot(*offset))
        d = rho - radius - robot_radius
        if d >= d0:
            continue
        n = offset / rho
        g = 1.0 / d - 1.0 / d0
        first, second = -eta * g / d**2, eta * (1.0 / d**4 + 2.0 * g / d**3)
        hessian = hessian + second * np.outer(n, n) + first * (np.eye(2) - np.outer(n, n)) / rho
    return hessian


SAME_POINT = 1e-3  # m, a sink this close to the goal is the goal's


def spurious_minimum(point) -> dict:
    """Position, Hessian eigenvalues (eq 11's A, B, C) and the flow's slowest rate at a sink that is not the goal."""
    h = np.linalg.eigvalsh(point.hessian)
    return {"x": point.x, "y": point.y, "hessian_min_eigenvalue": float(h[0]), "hessian_max_eigenvalue": float(h[1]),
            "max_real_mu": float(np.max(point.eigenvalues.real)), "value": point.value}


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
    robot_radius: NonNegativeFloat = Field(0.0, description="m, d of eq 4 from the robot's rim (0: a point)")

    def execute(self, spec, run_dir: Path) -> dict:
        obstacles = [Obstacle(o.name or f"obstacle{i}", o.shape.build(), o.motion.build())
                     for i, o in enumerate(spec.obstacles)]
        U = khatib_potential(obstacles, np.asarray(self.goal), self.xi, self.eta, self.d0, self.robot_radius)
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
        discs = [(np.asarray(o.shape.center) + np.asarray(o.motion.build().offset(0.0)), o.shape.radius)
                 for o in spec.obstacles if isinstance(o.shape, CircleSpec)]
        analytic = None
        if len(discs) == len(spec.obstacles):  # every obstacle a disc: Hessians in closed form
            analytic = max((float(np.max(np.abs(p.hessian - disc_hessian((p.x, p.y), discs, self.xi,
                                                                          self.eta, self.d0, self.robot_radius))))
                            / max(1.0, float(np.max(np.abs(p.hessian)))) for p in points), default=None)
        kinds = [p.kind for p in points]
        sinks = [p for p in points if p.kind == "sink"]
        well = np.array([[self.xi, 0.0], [0.0, self.xi]])
        root = np.sqrt(self.kd**2 - 4 * self.xi + 0j)
        expected = np.array([(-self.kd + root) / 2] * 2 + [(-self.kd - root) / 2] * 2)
        numeric = damped_eigenvalues(well, self.kd)
        well_error = float(max(np.min(np.abs(numeric - mu)) for mu in expected))
        spurious = [p for p in sinks if np.hypot(p.x - self.goal[0], p.y - self.goal[1]) > SAME_POINT]
        return {
            "n_points": len(points),
            "n_spurious_sinks": len(spurious),
            "spurious_minimum": spurious_minimum(spurious[0]) if spurious else None,
            "n_sinks": kinds.count("sink"),
            "n_saddles": kinds.count("saddle"),
            "n_other": len(points) - kinds.count("sink") - kinds.count("saddle"),
            "sinks_are_minima": all(p.potential_kind == "minimum" for p in sinks),
            "saddles_are_not_minima": all(p.potential_kind != "minimum" for p in points if p.kind == "saddle"),
            "max_hessian_deviation_from_closed_form": analytic,
            "max_closed_form_deviation": max(deviations) if deviations else None,
            "goal_sink_error": min((float(np.hypot(p.x - self.goal[0], p.y - self.goal[1])) for p in sinks),
                                   default=None),
            "quadratic_well_deviation": well_error,
            "points": [{"x": p.x, "y": p.y, "kind": p.kind, "potential_kind": p.potential_kind} for p in points],
        }
