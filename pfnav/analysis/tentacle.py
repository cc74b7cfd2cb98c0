"""Analyses of the tentacle paper: a simulated motion with its whole-arm quantities, and convergence in N.

``tentacle_motion`` simulates the spec (as a plain run: ``timeseries.csv``) and derives from the LOGGED
states (never re-simulated):
- ``arm.csv``: t, e(t) = int_0^l ((theta - theta_T) + (q - q_T)) ds (eq 32, with the upper limit l; the
  printed t is a typo), e'(t) = int_0^l (theta' + q') ds (eq 33), the minimum distance of the whole arm to
  the obstacle point (exact point-to-polyline distance: the segments are straight).
- ``shapes.csv``: the joint positions r(0), r(h), .., r(l) at every logged time (Figs 1/4);
  ``target_shape.csv``: those of the target shape p_T.
- ``accelerations.csv``: p'' at every logged time, M(p)^-1 (u - c - g) from the logged state and control;
  ``accelerations_start.csv``: the same over the first ``start_detail`` seconds, from a second simulation
  sampled 500 times (the stiff start's spike decays within ~1 ms, faster than the record grid).
The integrals are midpoint sums over the segments (exact for the piecewise-constant discretised angles).

In a sweep (test2_sweep*.yaml) the engine executes the analysis for every point.

``tentacle_convergence`` runs the same spec with N = 4, 8, 16, .. segments and measures how the tip
trajectory and e(t) change as N doubles (``convergence.csv``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

import numpy as np
from pydantic import Field, NonNegativeFloat

from pfnav.analysis.base import AnalysisSpec
from pfnav.output import write_csv
from pfnav.registry import register


def polyline_closest(joints: np.ndarray, point: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Minimum distance from ``point`` (3,) to the polylines ``joints`` (T, N + 1, 3) and the arc length
    (in segment units: 0 = base, N = tip) of the closest point, per row (T,)."""
    start, end = joints[:, :-1], joints[:, 1:]
    direction = end - start
    length2 = np.maximum(np.sum(direction**2, axis=-1), 1e-300)
    fraction = np.clip(np.sum((point - start) * direction, axis=-1) / length2, 0.0, 1.0)
    closest = start + fraction[..., None] * direction
    distance = np.linalg.norm(closest - point, axis=-1)
    segment = np.argmin(distance, axis=1)
    rows = np.arange(len(joints))
    return distance[rows, segment], segment + fraction[rows, segment]


def polyline_distance(joints: np.ndarray, point: np.ndarray) -> np.ndarray:
    """Minimum distance from ``point`` (3,) to the polylines ``joints`` (T, N + 1, 3), per row (T,)."""
    return polyline_closest(joints, point)[0]


def _build(build_system, specs):
    """build_system, with a build error (e.g. a tentacle term on another plant) as one SpecError paragraph."""
    from pfnav.spec.errors import SpecError

    try:
        return build_system(specs)
    except ValueError as exc:
        raise SpecError(specs[0].name, str(exc)) from None


def _term(spec, label: str, kind: str):
    terms = {t.label: t for t in spec.controller.terms}
    term = terms.get(label)
    if term is None or term.type != kind:
        raise ValueError(f"{spec.name}: the analysis needs a {kind} term named {label!r}; terms: {list(terms)}")
    return term


def _whole_arm(plant, states: np.ndarray, target: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    m = plant.n_controls
    e = plant.h * np.sum(states[:, :m] - target, axis=1)
    e_dot = plant.h * np.sum(states[:, m : 2 * m], axis=1)
    return e, e_dot


@register("analysis", "tentacle_motion")
class TentacleMotionSpec(AnalysisSpec):
    """Simulate the tentacle arm; whole-arm error e, e' (eqs 32-33), shapes, accelerations, obstacle distance."""

    type: Literal["tentacle_motion"] = "tentacle_motion"
    shape_term: str = Field("shape", description="the tentacle_shape_pd term that defines p_T")
    obstacle_point: tuple[float, float, float] | None = Field(
        None, description="point whose distance to the arm is measured; default: the tentacle_repulsion term's")
    start_detail: NonNegativeFloat = Field(
        0.005, description="also simulate [0, start_detail] s sampled 500 times (accelerations_start.csv): the "
        "stiff start's acceleration spike, faster than the record grid; 0: not")

    def _obstacle(self, spec):
        if self.obstacle_point is not None:
            return np.asarray(self.obstacle_point, float)
        for term in spec.controller.terms:
            if term.type == "tentacle_repulsion":
                return np.asarray(term.point, float)
        return None

    def arm_quantities(self, spec, plant, t: np.ndarray, states: np.ndarray, control: np.ndarray) -> dict:
        """Whole-arm time series from logged states: e, e', joints, obstacle distance, accelerations."""
        target = _term(spec, self.shape_term, "tentacle_shape_pd").target_angles(plant)
        e, e_dot = _whole_arm(plant, states, target)
        joints = plant.joints(states)  # (T, N + 1, 3)
        target_joints = plant.joints(np.concatenate([target, np.zeros_like(target)])[None])[0]
        obstacle = self._obstacle(spec)
        if obstacle is not None:
            distance, closest_s = polyline_closest(joints, obstacle)
            closest_s = closest_s * plant.h
        else:
            distance = closest_s = np.full(len(t), np.nan)
        return dict(t=t, states=states, control=control, target=target, e=e, e_dot=e_dot, joints=joints,
                    target_joints=target_joints, obstacle=obstacle, distance=distance, closest_s=closest_s,
                    accelerations=plant.accelerations(states, control))

    def arm_metrics(self, plant, q: dict) -> dict:
        m = plant.n_controls
        e, states, joints, target_joints = q["e"], q["states"], q["joints"], q["target_joints"]
        arm = {
            "segments": plant.segments,
            "e_initial": float(e[0]),
            "e_final": float(e[-1]),
            "e_final_abs": float(abs(e[-1])),
            "e_dot_final_abs": float(abs(q["e_dot"][-1])),
            "e_max_abs": float(np.max(np.abs(e))),
            "final_max_angle_error": float(np.max(np.abs(states[-1, :m] - q["target"]))),
            "final_tip_to_target_tip": float(np.linalg.norm(joints[-1, -1] - target_joints[-1])),
            "final_max_joint_to_target": float(np.max(np.linalg.norm(joints[-1] - target_joints, axis=1))),
            "max_abs_acceleration": float(np.max(np.abs(q["accelerations"]))),
        }
        if q["obstacle"] is not None:
            distance = q["distance"]
            k = int(np.argmin(distance))
            arm.update(obstacle_min_distance=float(distance[k]), obstacle_min_distance_time=float(q["t"][k]),
                       obstacle_min_distance_arc_length=float(q["closest_s"][k]),
                       obstacle_final_distance=float(distance[-1]),
                       target_shape_obstacle_distance=float(polyline_distance(target_joints[None],
                                                                              q["obstacle"])[0]))
        return arm

    def execute(self, spec, run_dir: Path) -> dict:
        from pfnav.analysis.metrics import point_metrics
        from pfnav.sim.simulate import simulate
        from pfnav.sim.system import build_system

        system = _build(build_system, [spec])
        plant = system.plant
        result = simulate(system, spec.sim)
        write_csv(run_dir / "timeseries.csv", result.columns(), result.table(0))
        metrics = point_metrics(result, 0)
        rows = result.rows(0)
        q = self.arm_quantities(spec, plant, result.t[rows], result.states[rows, 0], result.total_control[rows, 0])
        t, joints = q["t"], q["joints"]
        write_csv(run_dir / "arm.csv", ["t", "e", "e_dot", "obstacle_distance", "obstacle_closest_s"],
                  np.column_stack([t, q["e"], q["e_dot"], q["distance"], q["closest_s"]]))
        n_joints = joints.shape[1]
        s = np.arange(n_joints) * plant.h
        table = np.column_stack([np.repeat(t, n_joints), np.tile(np.arange(n_joints), len(t)), np.tile(s, len(t)),
                                 joints.reshape(-1, 3)])
        write_csv(run_dir / "shapes.csv", ["t", "joint", "s", "x", "y", "z"], table)
        write_csv(run_dir / "target_shape.csv", ["joint", "s", "x", "y", "z"],
                  np.column_stack([np.arange(n_joints), s, q["target_joints"]]))
        m = plant.n_controls
        names = [n.replace("_dot_", "_ddot_") for n in plant.state_names[m:]]
        write_csv(run_dir / "accelerations.csv", ["t", *names], np.column_stack([t, q["accelerations"]]))
        metrics["arm"] = self.arm_metrics(plant, q)
        if self.start_detail > 0:
            step = self.start_detail / 500
            start_sim = spec.sim.model_copy(update={"t_final": self.start_detail, "dt": step, "record_dt": step})
            start = simulate(system, start_sim)
            accelerations = plant.accelerations(start.states[:, 0], start.total_control[:, 0])
            write_csv(run_dir / "accelerations_start.csv", ["t", *names], np.column_stack([start.t, accelerations]))
        return metrics


@register("analysis", "tentacle_convergence")
class TentacleConvergenceSpec(AnalysisSpec):
    """Run the spec with N = 4, 8, 16, .. segments: the tip path and e(t) converge as N doubles."""

    type: Literal["tentacle_convergence"] = "tentacle_convergence"
    segments: list[int] = Field([4, 8, 16, 32], min_length=3, description="increasing N (each twice the last)")
    shape_term: str = "shape"

    def execute(self, spec, run_dir: Path) -> dict:
        from pfnav.sim.simulate import simulate
        from pfnav.sim.system import build_system

        if spec.initial:
            raise ValueError("tentacle_convergence: `initial` names N-dependent states; use the default shape")
        runs = []
        for n in self.segments:
            point = spec.model_copy(update={"plant": spec.plant.model_copy(update={"segments": n})})
            system = _build(build_system, [point])
            result = simulate(system, spec.sim)
            if result.status[0] != "ok":
                raise ValueError(f"tentacle_convergence: N = {n} failed: {result.errors[0]}")
            target = _term(point, self.shape_term, "tentacle_shape_pd").target_angles(system.plant)
            e, _ = _whole_arm(system.plant, result.states[:, 0], target)
            runs.append((result.t, result.task_position[:, 0], e))
        rows, tip_changes, e_changes = [], [], []
        for k in range(len(runs) - 1):
            (n0, (_, tip0, e0)), (n1, (_, tip1, e1)) = (self.segments[k], runs[k]), (self.segments[k + 1], runs[k + 1])
            tip_changes.append(float(np.max(np.linalg.norm(tip1 - tip0, axis=1))))
            e_changes.append(float(np.max(np.abs(e1 - e0))))
            rows.append([n0, n1, tip_changes[-1], e_changes[-1]])
        write_csv(run_dir / "convergence.csv", ["n_from", "n_to", "max_tip_change", "max_e_change"], np.array(rows))
        tip_ratios = [b / a for a, b in zip(tip_changes, tip_changes[1:], strict=False)]
        e_ratios = [b / a for a, b in zip(e_changes, e_changes[1:], strict=False)]
        return {
            "status": "ok",
            "segments": list(self.segments),
            "max_tip_change": tip_changes,
            "max_e_change": e_changes,
            "tip_change_ratio_max": max(tip_ratios),
            "e_change_ratio_max": max(e_ratios),
            "observed_order_tip_min": float(min(-np.log2(r) for r in tip_ratios)),
            "finest_tip_change": tip_changes[-1],
        }
