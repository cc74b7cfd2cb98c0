"""The process pool's scheduling: a worker is never idle while the caller handles its result."""

import time
from pathlib import Path

from pfnav.sweep.pool import run_pool


def _mark_and_square(payload):
    folder, value = payload
    Path(folder, f"started-{value}").touch()
    return value * value


def test_a_worker_has_its_next_chunk_while_the_caller_handles_its_result(tmp_path):
    payloads = [(str(tmp_path), i) for i in range(6)]
    results = []
    for result in run_pool(payloads, 1, _mark_and_square, lambda p, why: ("failed", p, why)):
        results.append(result)
        k = len(results)  # one worker: chunk k is its next one, sent before result k - 1 was handed on
        deadline = time.monotonic() + 60
        while k < len(payloads) and not (tmp_path / f"started-{k}").exists():
            assert time.monotonic() < deadline, f"chunk {k} did not start while result {k - 1} was being handled"
            time.sleep(0.01)
    assert results == [i * i for i in range(6)]


def _payload(write_yaml, spec_text: str):
    import numpy as np

    from pfnav.spec.load import load_raw
    from pfnav.spec.model import validate_spec
    from pfnav.sweep.engine import ChunkPayload
    from pfnav.sweep.expand import expand_columns
    from pfnav.sweep.plan import build_plan

    path = write_yaml("warm.yaml", spec_text)
    data, _ = load_raw(path)
    spec = validate_spec(data, str(path))
    n, columns = expand_columns(spec.sweep)
    plan = build_plan(spec, data, str(path), columns, n)
    g, indices = plan.chunks[0]
    group = plan.groups[g]
    return ChunkPayload(0, group.key, group.data, plan.array_paths, plan.values(indices), indices,
                        np.array([], dtype=int))


def test_the_warm_up_before_forking_leaves_workers_the_validated_spec(write_yaml):
    from pfnav.sweep.engine import _group_spec, run_chunk, warm_up
    from tests.specs import POINT_MASS

    payload = _payload(write_yaml, POINT_MASS + """sim: {t_final: 1.0, dt: 0.01, batch_size: 10}
sweep:
  grid:
    controller.terms[0].kd: [0.5, 1.0, 1.5]
  save_timeseries: none
""")
    _group_spec.cache_clear()
    warm_up(payload)
    assert _group_spec.cache_info().currsize == 1  # what a forked worker inherits
    result = run_chunk(payload)
    assert _group_spec.cache_info().hits == 1 and result.status == ["ok"] * 3


def test_a_warm_up_that_fails_leaves_the_error_to_the_chunk(write_yaml):
    from pfnav.sweep.engine import run_chunk, warm_up
    from tests.specs import POINT_MASS

    payload = _payload(write_yaml, POINT_MASS + """sim: {t_final: 1.0, dt: 0.01, batch_size: 10}
sweep:
  grid:
    controller.terms[0].kd: [0.5, 1.0]
  save_timeseries: none
""")
    payload.spec_data = {**payload.spec_data, "plant": {"type": "no_such_plant"}}
    payload.key = "broken"
    warm_up(payload)  # no exception here
    result = run_chunk(payload)
    assert result.status == ["failed", "failed"] and "no_such_plant" in result.errors[0]


def _square(value):
    return value * value


def test_idle_work_runs_in_a_parent_thread_and_its_failure_does_not_stop_the_pool():
    import threading

    seen = []

    def idle_work():
        seen.append(threading.current_thread().name)
        raise RuntimeError("idle work failing is only a lost optimisation")

    results = sorted(run_pool(list(range(5)), 2, _square, lambda p, why: ("failed", p, why), idle_work))
    deadline = time.monotonic() + 30
    while not seen and time.monotonic() < deadline:
        time.sleep(0.01)
    assert results == [0, 1, 4, 9, 16] and seen == ["pfnav-idle-work"]


def test_the_figure_warm_up_renders_without_pyplot_state_and_drawing_waits_for_it():
    import matplotlib.pyplot as plt

    from pfnav.runner import _FigureWarmUp

    before = plt.get_fignums()  # other tests may have left pyplot figures open
    warm = _FigureWarmUp()
    warm.wait()  # never started (no idle parent): returns at once
    assert not warm.done.is_set()
    warm()  # raises if the render fails
    assert warm.done.is_set()
    assert plt.get_fignums() == before  # pyplot's figures untouched (the main thread may draw meanwhile)
