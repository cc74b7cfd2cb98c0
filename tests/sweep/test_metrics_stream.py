"""The streamed metrics equal the metrics computed afterwards from every stored sample (the former
per-point implementation, kept here as the reference), including points that stop early."""

import math

import numpy as np
import pytest

from pfnav.analysis.metrics import MOTION_MIN_SPEED, SETTLING_BAND, path_jitter, point_metrics, settling_time
from pfnav.analysis.motion_metrics import motion_shake
from pfnav.sim.simulate import run_batch
from pfnav.sim.system import build_system
from pfnav.spec.model import validate_spec


def reference_metrics(result, b):
    """The metrics of row ``b`` from the stored (T, B) samples, as pfnav computed them before streaming."""
    rows = result.rows(b)
    t = result.t[rows]
    task = result.task_position[rows, b]
    error = np.linalg.norm(task - result.goal[b], axis=1)
    margins = [m[rows, b] for m in result.constraint_margins.values()]
    distances = [d[rows, b] for d in result.obstacle_distances.values()]
    boundaries = margins + distances
    values = np.concatenate([result.states[rows, b], result.outputs[rows, b]], axis=1)
    ok = result.status[b] == "ok"
    names = (*result.state_names, *result.output_names)
    metrics = {
        "final_time": float(result.final_time[b]),
        "final_goal_error": float(error[-1]),
        "reached": bool(ok and error[-1] <= result.goal_tolerance),
        "min_clearance": min(float(np.min(x)) for x in boundaries) if boundaries else None,
        "final_clearance": min(float(x[-1]) for x in boundaries) if boundaries else None,
        "collided": bool(any(np.any(d < 0) for d in distances)),
        "path_length": float(np.sum(np.linalg.norm(np.diff(task, axis=0), axis=1))),
        "path_jitter": path_jitter(t, task),
        "motion_jitter": motion_shake(t, task, MOTION_MIN_SPEED)["jitter"] if len(t) >= 3 else None,
        "peak_control": float(np.max(np.linalg.norm(result.total_control[rows, b], axis=1))),
        "settling_time": settling_time(t, error, SETTLING_BAND * error[0]) if ok else None,
    }
    for n, u in result.term_controls.items():
        metrics[f"term_peak_control.{n}"] = float(np.max(np.linalg.norm(u[rows, b], axis=1)))
    for k, n in enumerate(names):
        metrics[f"state_min.{n}"] = float(values[:, k].min())
        metrics[f"state_max.{n}"] = float(values[:, k].max())
        metrics[f"final_state.{n}"] = float(values[-1, k])
    return metrics


def flat(metrics, prefix=""):
    out = {}
    for key, value in metrics.items():
        if isinstance(value, dict):
            out.update(flat(value, f"{prefix}{key}."))
        else:
            out[f"{prefix}{key}"] = value
    return out


def planar_specs():
    """Khatib navigation past a moving disc; goal stop and a non-finite point make rows end early."""
    base = {
        "name": "planar",
        "plant": {"type": "point_mass_2d", "damping": 1.0},
        "controller": {"goal": [2.0, 0.3], "goal_tolerance": 0.05, "terms": [
            {"type": "khatib_attractive", "xi": 1.0},
            {"type": "khatib_repulsive", "eta": 0.05, "d0": 0.6}]},
        "obstacles": [{"name": "disc", "shape": {"type": "circle", "center": [1.0, 0.0], "radius": 0.3},
                       "motion": {"type": "linear", "velocity_xy": [0.0, 0.05]}}],
        "initial": {"x": 0.0, "y": 0.0},
        "sim": {"t_final": 12.0, "dt": 0.01, "record_dt": 0.03, "stop_at_goal": True, "goal_speed_tolerance": 0.05},
    }
    specs = []
    for y0, xi in [(0.0, 1.0), (0.2, 3.0), (-0.4, 0.5), (0.1, 1e308)]:
        data = {**base, "initial": {"x": 0.0, "y": y0}}
        data["controller"] = {**base["controller"], "terms": [dict(base["controller"]["terms"][0], xi=xi),
                                                             base["controller"]["terms"][1]]}
        specs.append(validate_spec(data, "test"))
    return specs


@pytest.mark.parametrize("keep", [None, np.array([], dtype=int)])
def test_streamed_metrics_equal_the_stored_sample_reference(keep):
    specs = planar_specs()
    system = build_system(specs)
    stored = run_batch(build_system(specs), specs[0].sim).result
    run = run_batch(system, specs[0].sim, keep)
    assert stored.status[3] == "failed" and stored.status[0] == "ok"
    assert len(set(stored.final_time.tolist())) > 2  # rows end at different samples
    for b in range(len(specs)):
        expected = reference_metrics(stored, b)
        got = {k: v[b] for k, v in run.metrics.items()}
        for name, value in expected.items():
            measured = got[name]
            if value is None or (isinstance(value, float) and not math.isfinite(value)):
                assert measured is None or not np.isfinite(measured), (b, name)
            elif isinstance(value, bool):
                assert bool(measured) == value, (b, name)
            elif name.split(".")[0] in BETWEEN_SAMPLES:  # every step counts, not only the samples
                assert measured <= value + 1e-12, (b, name)
            else:
                assert measured == pytest.approx(value, rel=1e-12, abs=1e-12), (b, name)


# boundary minima are taken at every integration step (MetricStream.between), the sample reference only sees
# the recorded samples: the streamed value is at most the reference's, and equal to a run sampling every step
BETWEEN_SAMPLES = {"min_clearance", "obstacle_min_distance", "constraint_min_margin", "max_constraint_violation"}


@pytest.mark.parametrize("engine", ["numpy", "compiled"])
def test_min_clearance_counts_every_step(engine, monkeypatch):
    monkeypatch.setenv("PFNAV_ENGINE", engine)
    specs = planar_specs()[:3]
    every_step = [s.model_copy(update={"sim": s.sim.model_copy(update={"record_dt": None})}) for s in specs]
    coarse = run_batch(build_system(specs), specs[0].sim, np.array([], dtype=int))
    fine = run_batch(build_system(every_step), every_step[0].sim, np.array([], dtype=int))
    sampled = run_batch(build_system(specs), specs[0].sim).result
    for name in ("min_clearance", "obstacle_min_distance.disc"):
        np.testing.assert_allclose(coarse.metrics[name], fine.metrics[name], rtol=1e-12, atol=1e-12)
    assert np.any(coarse.metrics["min_clearance"] < np.min(sampled.obstacle_distances["disc"], axis=0) - 1e-9)


def test_point_metrics_is_json_ready_without_non_finite_values():
    import json

    specs = planar_specs()
    result = run_batch(build_system(specs), specs[0].sim).result
    for b in range(len(specs)):
        text = json.dumps(point_metrics(result, b), allow_nan=False)  # raises on NaN or infinity
        assert "final_state" in text
