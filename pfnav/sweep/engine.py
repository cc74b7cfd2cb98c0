"""The sweep engine: validate points, group them into batches, integrate chunks on a backend.

Chunks depend only on the spec (point order and ``sim.batch_size``), never on the number of workers, so
every backend and worker count computes exactly the same floating-point operations.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np

from pfnav.sim.simulate import simulate
from pfnav.sim.system import build_system


@dataclass
class PointOutcome:
    index: int
    metrics: dict
    columns: list[str] | None = None
    table: np.ndarray | None = None


def _strip(data: dict, dotted: str) -> None:
    *parents, leaf = dotted.split(".")
    for key in parents:
        data = data.get(key) if isinstance(data, dict) else None
        if data is None:
            return
    if isinstance(data, dict):
        data.pop(leaf, None)


def structure_key(spec) -> str:
    """What must be equal for two points to share a batch: the spec without its batch fields."""
    data = spec.model_dump(mode="json")
    for key in ("name", "description", "expect", "figures", "sweep", "paper", "extends"):
        data.pop(key, None)
    data["initial"] = sorted(data["initial"])
    data["controller"]["goal"] = len(data["controller"]["goal"])
    for field in type(spec.plant).batch_fields:
        _strip(data["plant"], field)
    for group in ("terms", "constraints"):
        items = spec.controller.terms if group == "terms" else spec.constraints
        dumped = data["controller"]["terms"] if group == "terms" else data["constraints"]
        for item_data, item in zip(dumped, items, strict=True):
            for field in type(item).batch_fields:
                _strip(item_data, field)
    return json.dumps(data, sort_keys=True)


def make_chunks(specs: dict[int, object], batch_size: int) -> list[list[int]]:
    """Point indices grouped by structure, split into chunks of at most ``batch_size``, in index order."""
    groups: dict[str, list[int]] = {}
    for index in sorted(specs):
        groups.setdefault(structure_key(specs[index]), []).append(index)
    chunks = [members[i : i + batch_size] for members in groups.values() for i in range(0, len(members), batch_size)]
    return sorted(chunks, key=lambda chunk: chunk[0])


def run_chunk(payload: tuple[list[int], list[dict], bool]) -> list[PointOutcome]:
    """Integrate one chunk as a single batch (runs in a worker process)."""
    from pfnav.analysis.metrics import point_metrics
    from pfnav.spec.model import validate_spec

    indices, spec_dicts, keep_timeseries = payload
    try:
        specs = [validate_spec(data, f"sweep point {i}") for i, data in zip(indices, spec_dicts, strict=True)]
        system = build_system(specs, indices)
        result = simulate(system, specs[0].sim)
    except Exception as exc:  # a broken chunk fails its points, never the sweep
        message = f"{type(exc).__name__}: {exc}"
        return [PointOutcome(i, {"status": "failed", "error": message}) for i in indices]
    columns = result.columns()
    outcomes = []
    extra = getattr(specs[0].analysis, "point_metrics", None)  # an analysis's own per-point metrics
    for b, index in enumerate(indices):
        table = result.table(b) if keep_timeseries else None
        metrics = point_metrics(result, b)
        if extra is not None:
            metrics.update(extra(specs[b], system, result, b))
        outcomes.append(PointOutcome(index, metrics, columns, table))
    return outcomes


def execute(
    payloads: list[tuple[list[int], list[dict], bool]],
    workers: int,
    backend: str = "process",
    on_done: Callable[[list[PointOutcome]], None] | None = None,
) -> Iterable[PointOutcome]:
    """Run every chunk on ``backend`` ("process" or "dask"); yields outcomes as chunks finish."""
    if workers <= 1 and backend == "process":
        for payload in payloads:
            outcomes = run_chunk(payload)
            if on_done:
                on_done(outcomes)
            yield from outcomes
        return
    if backend == "dask":
        from pfnav.sweep.dask_backend import execute_dask

        yield from execute_dask(payloads, workers, run_chunk, on_done)
        return
    from concurrent.futures import ProcessPoolExecutor, as_completed

    with ProcessPoolExecutor(max_workers=workers) as pool:
        futures = [pool.submit(run_chunk, payload) for payload in payloads]
        for future in as_completed(futures):
            outcomes = future.result()
            if on_done:
                on_done(outcomes)
            yield from outcomes
