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

The references the claims compare with are built HERE from the paper's equations and the arm's nominal
parameters, never from the plant's code (so that a plant ablation, issue 18, shows as a mismatch):
- the target curve Gamma_T (``target_shape.csv``): eq 24 summed over the segments at p_T, in the paper's
  frame (theta from Y toward X, q up);
- the rods' mass matrix M_rods(p) = sum_k m J_k^T J_k + m h^2/12 sum_k K_k^T K_k (eq 11's string in
  uniform rods), with J_k, K_k the central differences of the rods' centres and directions of eq 24;
- Fig 3c/6c: at rest at t = 0 the acceleration is M_rods(p0)^-1 (u(0) - dE_pot/dp(p0)) (eq 12's gradient),
  the largest of the motion (the stiff start: the PD's pull is largest and no damping acts yet);
- Fig 3a/3b: the closed loop linearised about p_T, M_rods(p_T) x'' + k2 h x' + k1 h x = 0, has slow rates
  r(mu) = (k2 h - sqrt(k2^2 h^2 - 4 mu k1 h)) / (2 mu) between k1/k2 (mu -> 0) and r(mu_max); the decay
  rate of e fitted over the last second lies in that bracket (``e_decay_rate_in_bracket`` in [0, 1]).
- the Lyapunov bound of test 2 (``eta_guarantee``): with exact compensation E = T + Pi_att + Pi_rep never
  grows, so Pi_rep(t) <= Pi(0); a centreline within d of the point puts at least the arm's length on one
  side of its closest point within d + |sigma| (|r(s) - r(s*)| <= |s - s*|), so Pi_rep >= eta/2 B(d),
  B(d) = int_d^d0 (1/x - 1/d0)^2 dx. With Pi(0) = Pi_att(0) + eta P0 (P0: Pi_rep(0) per unit eta), the
  surface (D/2) stays clear for eta > Pi_att(0) / (B(D/2)/2 - P0) (up to the term's quadrature of eq 23).

In a sweep (test2_sweep*.yaml) the engine executes the analysis for every point.

``tentacle_convergence`` runs the same spec with N = 4, 8, 16, .. segments and measures how the tip
trajectory and e(t) change as N doubles (``convergence.csv``).
"""

from __future__ import annotations

from pathlib import Path
from typing import ClassVar, Literal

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


def refuse_vertical_drop(spec, plant) -> None:
    """A passive arm (no control terms) falls to hang along gravity; along the paper's -z (or any
    direction within 60 deg of the z axis) the hanging segments sit at or near cos q = 0, the (theta, q)
    chart's singularity (theta undefined, M singular): refused with the reason instead of a stalled run."""
    from pfnav.spec.errors import SpecError

    vertical = abs(float(plant.gravity_direction[2]))
    if not spec.controller.terms and vertical > np.sin(np.pi / 3):
        raise SpecError(spec.name, (
            f"plant.gravity_direction {list(spec.plant.gravity_direction)} with controller.terms empty: the "
            "passive arm falls to hang along gravity, i.e. near cos q = 0, where theta is undefined and the mass "
            "matrix of eqs 11, 24 is singular (the integration would stall). Expected a gravity direction "
            "with a horizontal axis for a passive arm, e.g. [0, -1, 0] (hanging_chain.yaml, passive_energy.yaml: "
            "the world rotated by 90 deg, which changes nothing physical), or control terms that hold the arm."))


def _term(spec, label: str, kind: str):
    terms = {t.label: t for t in spec.controller.terms}
    term = terms.get(label)
    if term is None or term.type != kind:
        raise ValueError(f"{spec.name}: the analysis needs a {kind} term named {label!r}; terms: {list(terms)}")
    return term


def eq24_joints(angles: np.ndarray, length: float) -> np.ndarray:
    """The joints r(0), r(h), .., r(l) (N + 1, 3) of eq 24 for angles (theta_1..theta_N, q_1..q_N)
    constant on N equal segments: r(kh) = h sum_{j<k} (sin th_j cos q_j, cos th_j cos q_j, sin q_j)."""
    n = len(angles) // 2
    theta, q = angles[:n], angles[n:]
    steps = length / n * np.column_stack([np.sin(theta) * np.cos(q), np.cos(theta) * np.cos(q), np.sin(q)])
    return np.concatenate([np.zeros((1, 3)), np.cumsum(steps, axis=0)])


def rods_mass_matrix(angles: np.ndarray, length: float, density: float, eps: float = 1e-6) -> np.ndarray:
    """M_rods(p) (2N x 2N) of uniform rods on eq 24's polyline (eq 11's string): m sum_k J_k^T J_k +
    m h^2/12 sum_k K_k^T K_k, J_k = d(centre_k)/dp and K_k = d(direction_k)/dp by central differences."""
    n = len(angles) // 2
    h = length / n

    def centres_and_directions(p):
        joints = eq24_joints(p, length)
        return np.concatenate([(joints[:-1] + joints[1:]) / 2, np.diff(joints, axis=0) / h])  # (2N, 3)

    columns = [(centres_and_directions(angles + eps * e) - centres_and_directions(angles - eps * e)) / (2 * eps)
               for e in np.eye(2 * n)]
    jac = np.stack(columns, axis=-1)  # (2N bodies: N centres then N directions, 3, 2N)
    centres, turns = jac[:n], jac[n:]
    mass = density * h
    return mass * np.einsum("kdi,kdj->ij", centres, centres) + mass * h**2 / 12 * np.einsum("kdi,kdj->ij", turns, turns)


def barrier_integral(d: float, d0: float) -> float:
    """B(d) = int_d^d0 (1/x - 1/d0)^2 dx (0 for d >= d0)."""
    if d >= d0:
        return 0.0
    return (1 / d - 1 / d0) - 2 / d0 * np.log(d0 / d) + (d0 - d) / d0**2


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
        joints = plant.joints(states)  # (T, N + 1, 3): the plant's own kinematics
        target_joints = eq24_joints(target, plant.length)  # eq 24 in the paper's frame, independently
        obstacle = self._obstacle(spec)
        if obstacle is not None:
            distance, closest_s = polyline_closest(joints, obstacle)
            closest_s = closest_s * plant.h
        else:
            distance = closest_s = np.full(len(t), np.nan)
        return dict(t=t, states=states, control=control, target=target, e=e, e_dot=e_dot, joints=joints,
                    target_joints=target_joints, obstacle=obstacle, distance=distance, closest_s=closest_s,
                    accelerations=plant.accelerations(states, control))

    def figure_3_metrics(self, spec, plant, q: dict, start_accelerations: np.ndarray | None) -> dict:
        """Figs 3/6: the peak acceleration against the rods' t = 0 value, the settling rates of e against
        the linearised closed loop's slow-rate bracket, the final rates."""
        from pfnav.control.tentacle import eq12_gradient
        from pfnav.plants.tentacle_arm import unit_derivative

        m, n = plant.n_controls, plant.segments
        t, states = q["t"], q["states"]
        shape = _term(spec, self.shape_term, "tentacle_shape_pd")
        out = {"final_max_rate": float(np.max(np.abs(states[-1, m:])))}
        accelerations = q["accelerations"] if start_accelerations is None else np.concatenate(
            [start_accelerations, q["accelerations"]])
        out["peak_acceleration"] = float(np.max(np.abs(accelerations)))
        p0 = states[0, :m]
        if np.all(states[0, m:] == 0):  # at rest: no velocity terms
            gravity = np.concatenate([eq12_gradient(p0[None, :n], p0[None, n:], lambda th, qq, i=i, j=j:
                                                    unit_derivative(th, qq, i, j), plant.density, plant.gravity,
                                                    plant.length, plant.gravity_direction)[0]
                                      for i, j in ((1, 0), (0, 1))])
            expected = np.linalg.solve(rods_mass_matrix(p0, plant.length, plant.density), q["control"][0] - gravity)
            out["initial_acceleration_rods"] = scale = float(np.max(np.abs(expected)))
            if scale > 0:  # (0: nothing pulls at t = 0, e.g. k1 ablated; not measured)
                out["peak_acceleration_vs_rods"] = float(abs(out["peak_acceleration"] / scale - 1))
        k1, k2, h = shape.k1, shape.k2, plant.h
        mu_max = float(np.linalg.eigvalsh(rods_mass_matrix(q["target"], plant.length, plant.density)).max())
        low = k1 / k2
        disc = (k2 * h) ** 2 - 4 * mu_max * k1 * h
        high = (k2 * h - np.sqrt(disc)) / (2 * mu_max) if disc >= 0 else k2 * h / (2 * mu_max)
        late = (t >= t[-1] - 1.0) & (np.abs(q["e"]) > 0)
        if late.sum() >= 10 and k2 > 0:
            rate = float(-np.polyfit(t[late], np.log(np.abs(q["e"][late])), 1)[0])
            out.update(e_decay_rate=rate, slow_rate_low=float(low), slow_rate_high=float(high),
                       e_decay_rate_in_bracket=float((rate - low) / (high - low)))
        return out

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

    def mismatch_metrics(self, spec, plant, q: dict) -> dict:
        """A plant heavier or lighter than the compensation's model of rho (test1_mass_error.yaml): the
        static equilibrium k1 h (p - p_T) + (rho - rho_c) dE_pot/dp / rho = 0 of eqs 12, 29-31 (theta_k =
        theta_T,k; q_k by Newton per segment) against the settled shape."""
        compensation = next((t for t in spec.controller.terms if t.type == "tentacle_gravity_compensation"), None)
        if compensation is None or compensation.density in (None, plant.density) or compensation.ablate:
            return {}
        shape = _term(spec, self.shape_term, "tentacle_shape_pd")
        n = plant.segments
        lever = (plant.density - compensation.density) * plant.gravity * plant.h * (plant.length - plant.s_mid)
        if abs(plant.gravity_direction[2]) != 1.0:
            return {}  # the per-segment form below is eq 12's for gravity along z
        lever = lever * -plant.gravity_direction[2]
        stiffness = shape.k1 * plant.h
        q_target = q["target"][n:]
        angle = q_target.copy()
        for _ in range(50):  # Newton on k1 h (q - q_T) + lever cos q = 0
            angle -= (stiffness * (angle - q_target) + lever * np.cos(angle)) / (stiffness - lever * np.sin(angle))
        equilibrium = np.concatenate([q["target"][:n], angle])
        offset = np.max(np.abs(equilibrium - q["target"]))
        settled = q["states"][-1, : 2 * n]
        return {"predicted_static_offset": float(offset),
                "static_offset_vs_equilibrium": float(np.max(np.abs(settled - equilibrium)) / offset)}

    def barrier_metrics(self, spec, plant, q: dict) -> dict:
        """Test 2: the eta above which the Lyapunov bound guarantees the surface's clearance (module doc)."""
        repulsion = next((t for t in spec.controller.terms if t.type == "tentacle_repulsion"), None)
        if repulsion is None or q["obstacle"] is None:
            return {}
        shape = _term(spec, self.shape_term, "tentacle_shape_pd")
        m = plant.n_controls
        attraction = 0.5 * shape.k1 * plant.h * float(np.sum((q["states"][0, :m] - q["target"]) ** 2))
        # Pi_rep(0) per unit eta, with the term's own quadrature (the arm at rest at t = 0: T(0) = 0)
        k = repulsion.points_per_segment
        s = (np.arange(plant.segments * k) + 0.5) * plant.h / k
        d = np.linalg.norm(plant.points(q["states"][:1], s)[0] - q["obstacle"], axis=-1)
        start = float(np.sum(np.where(d <= repulsion.d0, 0.5 * (1 / d - 1 / repulsion.d0) ** 2, 0.0))) * plant.h / k
        barrier = 0.5 * barrier_integral(plant.diameter / 2, repulsion.d0)
        return {"start_potential": attraction + repulsion.eta * start,
                "eta_guarantee": attraction / (barrier - start) if barrier > start else None}

    def execute(self, spec, run_dir: Path) -> dict:
        from pfnav.analysis.metrics import point_metrics
        from pfnav.sim.simulate import simulate
        from pfnav.sim.system import build_system

        system = _build(build_system, [spec])
        plant = system.plant
        refuse_vertical_drop(spec, plant)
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
        start_accelerations = None
        if self.start_detail > 0:
            step = self.start_detail / 500
            start_sim = spec.sim.model_copy(update={"t_final": self.start_detail, "dt": step, "record_dt": step})
            start = simulate(system, start_sim)
            start_accelerations = plant.accelerations(start.states[:, 0], start.total_control[:, 0])
            write_csv(run_dir / "accelerations_start.csv", ["t", *names],
                      np.column_stack([start.t, start_accelerations]))
        metrics["arm"].update(self.figure_3_metrics(spec, plant, q, start_accelerations))
        metrics["arm"].update(self.barrier_metrics(spec, plant, q))
        metrics["arm"].update(self.mismatch_metrics(spec, plant, q))
        # a diverged run (an ablation, say): a non-finite value is not measured (None fails its claims)
        metrics["arm"] = {k: None if isinstance(v, float) and not np.isfinite(v) else v
                          for k, v in metrics["arm"].items()}
        return metrics


@register("analysis", "tentacle_convergence")
class TentacleConvergenceSpec(AnalysisSpec):
    """Run the spec with N = 4, 8, 16, .. segments: the tip path and e(t) converge as N doubles."""

    type: Literal["tentacle_convergence"] = "tentacle_convergence"
    METRICS: ClassVar[tuple[str, ...]] = ("max_tip_change", "max_e_change", "tip_change_ratio_max",
                                          "e_change_ratio_max", "observed_order_tip_min", "finest_tip_change")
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
            if result.status[0] != "ok":  # a diverged arm (an ablation, say): a failed run, its claims unmeasured
                return {"status": "failed", "error": f"tentacle_convergence: N = {n}: {result.errors[0]}",
                        "segments": list(self.segments), **dict.fromkeys(self.METRICS)}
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
        # an arm that does not move (an ablation) gives 0/0: NaN, unmeasured (the runner writes it as null)
        with np.errstate(divide="ignore", invalid="ignore"):
            tip_ratios = np.divide(tip_changes[1:], tip_changes[:-1])
            e_ratios = np.divide(e_changes[1:], e_changes[:-1])
            order = -np.log2(tip_ratios)
        return {
            "status": "ok",
            "segments": list(self.segments),
            "max_tip_change": tip_changes,
            "max_e_change": e_changes,
            "tip_change_ratio_max": float(np.max(tip_ratios)),
            "e_change_ratio_max": float(np.max(e_ratios)),
            "observed_order_tip_min": float(np.min(order)),
            "finest_tip_change": tip_changes[-1],
        }
