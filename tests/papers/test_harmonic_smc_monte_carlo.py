"""harmonic_smc Monte Carlo: its scenes respect section V's assumption, and a batched chunk of scenes (obstacle
shapes and motions as per-point arrays) gives the metrics of the same scenes run one by one."""

import copy

import numpy as np
import pytest

from pfnav.sim.batch import SpecBatch
from pfnav.sim.simulate import run_batch
from pfnav.sim.system import build_system
from pfnav.spec.load import load_spec, set_path
from pfnav.spec.model import spec_to_dict, validate_spec
from pfnav.sweep.expand import expand_columns
from tests.conftest import CONFIGS

MONTE_CARLO = CONFIGS / "harmonic_smc" / "monte_carlo.yaml"


def test_every_drawn_obstacle2_line_keeps_out_of_the_safe_zone():
    """Section V: no obstacle enters the safe zone (2.5 m, eq 27; plus the obstacle's 0.5 m). Obstacle 2 moves
    on a line through its drawn centre: its distance from the goal (the origin) is |C x u| >= 3 m. Obstacle 1
    stays on its 6 m orbit."""
    spec = load_spec(MONTE_CARLO)
    n, columns = expand_columns(spec.sweep)
    assert n >= 1000
    heading = columns["obstacles[1].motion.heading"]
    cx, cy = columns["obstacles[1].shape.shape.center[0]"], columns["obstacles[1].shape.shape.center[1]"]
    distance = np.abs(cx * np.sin(heading) - cy * np.cos(heading))
    assert distance.min() >= 3.0
    orbit = np.hypot(*spec.obstacles[0].motion.reference)
    assert orbit == pytest.approx(6.0, abs=1e-9)


def test_a_batched_chunk_of_scenes_equals_the_scenes_run_one_by_one():
    spec = load_spec(MONTE_CARLO, ["sweep.random.n=4", "sim.t_final=12.0"])
    n, columns = expand_columns(spec.sweep)
    values = {path: np.asarray(column, dtype=float) for path, column in columns.items()}
    batched = run_batch(build_system(SpecBatch(spec, n, values)), spec.sim, [])
    data = spec_to_dict(spec)
    data.pop("sweep")
    data["expect"] = []
    for i in range(n):
        point = copy.deepcopy(data)
        for path, column in values.items():
            set_path(point, path, float(column[i]))
        single_spec = validate_spec(point, f"point {i}")
        single = run_batch(build_system([single_spec]), single_spec.sim, [])
        for name in ("min_clearance", "final_goal_error", "obstacle_min_distance.obstacle1",
                     "obstacle_min_distance.obstacle2", "path_length"):
            assert batched.metrics[name][i] == pytest.approx(single.metrics[name][0], rel=1e-12, abs=1e-12), name
