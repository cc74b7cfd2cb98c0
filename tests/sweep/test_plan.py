"""Sweep planning: structure validated once, batch fields as arrays, per-point checks, chunking."""

import numpy as np
import pytest

from pfnav.spec.errors import SpecError
from pfnav.spec.load import load_raw
from pfnav.spec.model import validate_spec
from pfnav.sweep.expand import expand_columns
from pfnav.sweep.plan import (
    MAX_BATCH,
    auto_batch_size,
    balanced_count_above,
    balanced_count_near,
    build_plan,
    split_evenly,
)
from tests.specs import POINT_MASS, POSITION_PPC

SPEC = """
name: plan
""" + POINT_MASS + "constraints:\n" + POSITION_PPC + """\
  - {type: velocity_bound, name: ppc_v, bound: -0.4, side: lower, ppc: {width: 0.05, gain: 1.0}}
initial: {x: 1.0, v: 0.0}
sim: {t_final: 2.0, dt: 0.01}
"""


def plan_for(write_yaml, sweep: str, extra: str = ""):
    path = write_yaml("plan.yaml", SPEC + extra + sweep)
    data, _ = load_raw(path)
    spec = validate_spec(data, str(path))
    n, columns = expand_columns(spec.sweep)
    return build_plan(spec, data, str(path), columns, n)


def test_batch_fields_are_arrays_and_structure_groups(write_yaml):
    plan = plan_for(write_yaml, """
sweep:
  grid:
    sim.t_final: [1.0, 2.0]
    constraints[0].ppc.width: [0.1, 0.2, 0.4]
    initial.x: [1.0, 0.5]
""")
    assert plan.array_paths == ["constraints[0].ppc.width", "initial.x"]
    assert len(plan.groups) == 2  # one validated spec per t_final
    assert [g.spec.sim.t_final for g in plan.groups] == [1.0, 2.0]
    assert sorted(np.concatenate([c for _, c in plan.chunks]).tolist()) == list(range(12))
    for g, chunk in plan.chunks:  # a chunk never mixes structures
        assert {float(plan.columns["sim.t_final"][i]) for i in chunk} == {plan.groups[g].spec.sim.t_final}


def test_invalid_values_fail_their_points_with_the_reason(write_yaml):
    plan = plan_for(write_yaml, """
sweep:
  grid:
    constraints[0].ppc.width: [0.2, -0.1, 0.3]
    constraints[1].bound: [-0.4, 0.3]
""")
    failures = plan.failures
    width = plan.columns["constraints[0].ppc.width"].astype(float)
    bound = plan.columns["constraints[1].bound"].astype(float)
    for i in range(plan.n):
        if width[i] == -0.1:
            assert "constraints[0].ppc.width" in failures[i] and "greater than 0" in failures[i]
        elif bound[i] == 0.3:
            assert "eq 14" in failures[i]  # the velocity-PPC conflict, checked per point
        else:
            assert i not in failures
    ran = np.concatenate([c for _, c in plan.chunks]).tolist()
    assert sorted(ran + list(failures)) == list(range(plan.n))


def test_a_start_inside_an_obstacle_fails_that_point(write_yaml):
    path = write_yaml("planar.yaml", """
name: planar
plant: {type: point_mass_2d}
controller: {goal: [2.0, 0.0], terms: [{type: khatib_attractive, xi: 1.0}]}
obstacles: [{name: disc, shape: {type: circle, center: [1.0, 0.0], radius: 0.3}}]
initial: {x: 0.0, y: 0.0}
sim: {t_final: 1.0, dt: 0.01}
sweep:
  zip: {initial.x: [0.0, 1.0, 0.2]}
""")
    data, _ = load_raw(path)
    spec = validate_spec(data, str(path))
    plan = build_plan(spec, data, str(path), *reversed(expand_columns(spec.sweep)))
    assert list(plan.failures) == [1] and "inside obstacle 'disc'" in plan.failures[1]


def test_a_path_that_does_not_resolve_is_bad_input(write_yaml):
    with pytest.raises(SpecError, match="kdd"):
        plan_for(write_yaml, "sweep:\n  grid:\n    controller.terms[0].kdd: [1.0, 2.0]\n")
    with pytest.raises(SpecError, match="terms\\[5\\]"):
        plan_for(write_yaml, "sweep:\n  grid:\n    controller.terms[5].kd: [1.0, 2.0]\n")


def test_auto_batch_size_follows_points_state_and_memory(write_yaml):
    sweep = "sweep: {random: {n: 100, parameters: {initial.x: {low: 0, high: 1}}}, save_timeseries: none}\n"
    path = write_yaml("plan.yaml", SPEC + sweep)
    data, _ = load_raw(path)
    spec = validate_spec(data, str(path))
    assert auto_batch_size(spec, 1) == 1
    assert auto_batch_size(spec, 10) == 5  # few points: two chunks, so that two workers share them
    assert auto_batch_size(spec, 60) == 30
    assert auto_batch_size(spec, 200) == 50  # a small sweep: up to 8 chunks of >= 32 points (here 4)
    assert auto_batch_size(spec, 1000) == 125
    assert auto_batch_size(spec, 10_000) == 5000  # large: equal chunks of about 4096 points
    assert auto_batch_size(spec, 14_000) == 3500  # 4 chunks, not 3 (which would leave a worker idle)
    assert auto_batch_size(spec, 50_000) == 4167  # 12 chunks
    assert auto_batch_size(spec, 10**6) == 4099  # 10**6 / 244 (244 = 4 x 61: balanced, nearest 10**6 / 4096)
    kept = spec.model_copy(update={"sweep": spec.sweep.model_copy(update={"save_timeseries": "all"}),
                                   "sim": spec.sim.model_copy(update={"t_final": 20.0, "dt": 0.001})})
    size = auto_batch_size(kept, 10**6, budget=64 * 2**20)
    samples, columns = 20_001, 2 + 1 + 3 + 2  # states, task, goal + 2 PPC terms + total, 2 margins
    assert 1 <= size < MAX_BATCH and size * samples * columns * 8 <= 64 * 2**20


def test_batch_size_override_sets_the_chunks(write_yaml):
    plan = plan_for(write_yaml, "sweep: {random: {n: 10, parameters: {initial.x: {low: 0.5, high: 1}}}}\n",
                    extra="")
    assert [len(c) for _, c in plan.chunks] == [5, 5]  # automatic: two chunks
    path = write_yaml("plan2.yaml", SPEC.replace("dt: 0.01}", "dt: 0.01, batch_size: 3}")
                      + "sweep: {random: {n: 10, parameters: {initial.x: {low: 0.5, high: 1}}}}\n")
    data, _ = load_raw(path)
    spec = validate_spec(data, str(path))
    plan = build_plan(spec, data, str(path), *reversed(expand_columns(spec.sweep)))
    assert [len(c) for _, c in plan.chunks] == [3, 3, 2, 2]  # at most 3, sizes within one


def test_balanced_chunk_counts_share_evenly_among_1_2_and_4_workers():
    assert [balanced_count_above(k) for k in (0.2, 1, 1.5, 2, 2.1, 4, 5, 8.5, 13)] == [1, 1, 2, 2, 4, 4, 8, 12, 16]
    assert [balanced_count_near(k) for k in (1.4, 1.5, 2.44, 3.4, 6, 12.2, 13.9, 24.4)] == [1, 2, 2, 4, 8, 12, 12, 24]


@pytest.mark.parametrize("n", [1, 2, 3, 9, 10, 33, 60, 61, 200, 255, 1000, 8191, 8192, 14_000, 50_000, 123_457])
def test_auto_chunks_are_even_and_share_among_two_and_four_workers(write_yaml, n):
    sweep = "sweep: {random: {n: 100, parameters: {initial.x: {low: 0, high: 1}}}, save_timeseries: none}\n"
    path = write_yaml("plan.yaml", SPEC + sweep)
    data, _ = load_raw(path)
    spec = validate_spec(data, str(path))
    chunks = split_evenly(np.arange(n), auto_batch_size(spec, n))
    sizes = [len(c) for c in chunks]
    assert sum(sizes) == n and np.array_equal(np.concatenate(chunks), np.arange(n))
    assert max(sizes) - min(sizes) <= 1 and max(sizes) <= MAX_BATCH
    assert len(chunks) == min(n, 2) or len(chunks) % 4 == 0  # 1, 2 or a multiple of 4
    assert n < 64 or min(sizes) >= 32  # no needlessly small chunk (numpy's per-call cost)


def test_split_evenly_keeps_the_order_and_the_bound():
    parts = split_evenly(np.arange(10, 20), 3)
    assert [p.tolist() for p in parts] == [[10, 11, 12], [13, 14, 15], [16, 17], [18, 19]]
    assert split_evenly(np.arange(0), 3) == []
