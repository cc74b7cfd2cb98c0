"""Fig 6 against an independent integration of vector_potential eq 20 (issue 19 item 3).

The run is simulated as usual (pfnav's plant, controller and fixed-step integrator), then eq 20 under the
same joint PD is integrated again here, written out from the paper and nothing else: no pfnav plant,
term or integrator code, only ``scipy.integrate.solve_ivp`` (DOP853, rtol 1e-11) on

    M r^2 theta'' + 2 M r r' theta' = tau,      tau = -kp (theta - theta_d) - kd theta',
    M r''         -   M r theta'^2  = F,        F   = -kp (r - r_d)         - kd r',

(theta_d, r_d) the polar coordinates of the target. Metrics ``eq20_reference.max_deviation`` /
``final_deviation``: the largest / last distance [m] between the two gripper paths at the recorded samples.
Any change to the plant's inertia, Coriolis or centrifugal terms (the polar_arm ablations) moves the path
by centimetres, while the fixed-step RK4's own error is ~1e-7 m (a check claim pins it; the tolerance is
derived in configs/vector_potential/ex2_free.yaml).
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field

from pfnav.analysis.base import AnalysisSpec
from pfnav.registry import register


def eq20_closed_loop(mass: float, kp: float, kd: float, goal: tuple[float, float]):
    """The right-hand side of eq 20 under the joint PD toward ``goal``, state (theta, r, theta', r')."""
    theta_d, r_d = np.arctan2(goal[1], goal[0]), np.hypot(goal[0], goal[1])

    def rate(t, y):
        theta, r, w, v = y
        tau = -kp * (theta - theta_d) - kd * w
        force = -kp * (r - r_d) - kd * v
        return [w, v, (tau - 2 * mass * r * v * w) / (mass * r * r), (force + mass * r * w * w) / mass]

    return rate


def eq20_path(mass, kp, kd, goal, initial, t) -> np.ndarray:
    """The gripper's (x, y) at times ``t`` from the independent integration, ``(T, 2)``."""
    from scipy.integrate import solve_ivp

    solution = solve_ivp(eq20_closed_loop(mass, kp, kd, goal), (t[0], t[-1]), initial, method="DOP853",
                         t_eval=t, rtol=1e-11, atol=1e-12)
    if not solution.success:
        raise RuntimeError(f"eq20_reference: solve_ivp failed: {solution.message}")
    theta, r = solution.y[0], solution.y[1]
    return np.stack([r * np.cos(theta), r * np.sin(theta)], axis=1)


@register("analysis", "eq20_reference")
class Eq20ReferenceSpec(AnalysisSpec):
    """Simulate, then compare the gripper path with an independent solve_ivp integration of eq 20."""

    type: Literal["eq20_reference"] = "eq20_reference"
    term: str = Field("goal", description="name of the joint-space pd_goal term (the only term of the run)")

    def execute(self, spec, run_dir: Path) -> dict:
        from pfnav.output import write_csv

        terms = spec.controller.terms
        if spec.plant.type != "polar_arm" or len(terms) != 1 or terms[0].type != "pd_goal" \
                or terms[0].space != "joint" or spec.constraints:
            raise ValueError("eq20_reference: needs a polar_arm plant driven by one joint-space pd_goal term "
                             "(Fig 6's free run), nothing else")
        system, result, metrics = self.simulate_run(spec, run_dir)
        rows = result.rows(0)
        t, states = result.t[rows], result.states[rows, 0]
        names = system.plant.state_names
        initial = [float(spec.initial.get(name, 0.0)) for name in names]
        reference = eq20_path(spec.plant.mass, terms[0].kp, terms[0].kd, tuple(spec.controller.goal), initial, t)
        theta, r = states[:, names.index("theta")], states[:, names.index("r")]
        simulated = np.stack([r * np.cos(theta), r * np.sin(theta)], axis=1)
        deviation = np.linalg.norm(simulated - reference, axis=1)
        write_csv(run_dir / "eq20_reference.csv", ["t", "x_ref", "y_ref", "deviation"],
                  np.column_stack([t, reference, deviation]))
        metrics["eq20_reference"] = {"max_deviation": float(deviation.max()),
                                     "final_deviation": float(deviation[-1])}
        return metrics
