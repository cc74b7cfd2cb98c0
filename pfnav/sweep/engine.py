"""The sweep engine: integrate chunks of a :class:`~pfnav.sweep.plan.SweepPlan` on a backend.

Chunks depend only on the spec (point order, structure, batch size), never on the number of workers or
the backend, so every worker count and backend computes exactly the same floating-point operations.
A worker receives one validated spec per chunk plus the (B, P) array of its points' batch-field values,
and returns metric columns (and the samples of the points whose time series are kept).
"""

from __future__ import annotations

import functools
import json
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

import numpy as np


@dataclass
class ChunkPayload:
    chunk: int  # position in the plan's chunk list
    key: str  # content hash of the group's spec
    spec_data: dict
    paths: list[str]
    values: np.ndarray  # (B, P)
    indices: np.ndarray  # (B,) global point indices
    keep: np.ndarray  # batch rows whose time series are kept


@dataclass
class ChunkResult:
    chunk: int
    indices: list[int]
    names: list[str]  # metric columns, in order
    columns: list[list]  # per metric, the values of the chunk's points (None: not defined)
    status: list[str]
    errors: list[str]
    tables: dict[int, tuple[list[str], np.ndarray]] = field(default_factory=dict)  # index -> time series

    @classmethod
    def failed(cls, payload: ChunkPayload, message: str) -> ChunkResult:
        n = len(payload.indices)
        return cls(payload.chunk, [int(i) for i in payload.indices], [], [], ["failed"] * n, [message] * n)


@functools.lru_cache(maxsize=16)
def _group_spec(key: str, text: str):
    from pfnav.spec.model import validate_spec

    return validate_spec(json.loads(text), f"sweep group {key[:12]}")


def run_chunk(payload: ChunkPayload) -> ChunkResult:
    """Integrate one chunk as a single batch (in a worker process); a failing chunk fails its points."""
    from pfnav.analysis.metrics import _plain
    from pfnav.sim.batch import SpecBatch
    from pfnav.sim.simulate import run_batch
    from pfnav.sim.system import build_system

    try:
        spec = _group_spec(payload.key, json.dumps(payload.spec_data, sort_keys=True))
        values = {p: payload.values[:, k] for k, p in enumerate(payload.paths)}
        batch = SpecBatch(spec, len(payload.indices), values)
        system = build_system(batch, payload.indices)
        run = run_batch(system, spec.sim, payload.keep)
    except Exception as exc:  # a broken chunk fails its points, never the sweep
        return ChunkResult.failed(payload, f"{type(exc).__name__}: {exc}")
    tables = {}
    if run.result is not None:
        columns = run.result.columns()
        tables = {int(payload.indices[b]): (columns, run.result.table(k)) for k, b in enumerate(run.kept)}
    names = list(run.metrics)
    return ChunkResult(payload.chunk, [int(i) for i in payload.indices], names,
                       [_plain(run.metrics[n]) for n in names], run.status, run.errors, tables)


def execute(
    payloads: list[ChunkPayload],
    workers: int,
    backend: str = "process",
) -> Iterator[ChunkResult]:
    """Run every chunk on ``backend`` ("process" or "dask"); yields results as chunks finish."""
    if backend == "dask":
        from pfnav.sweep.dask_backend import execute_dask

        yield from execute_dask(payloads, workers, run_chunk)
        return
    if workers <= 1 or len(payloads) <= 1:
        for payload in payloads:
            yield run_chunk(payload)
        return
    from pfnav.sweep.pool import run_pool

    yield from run_pool(payloads, workers, run_chunk, ChunkResult.failed)


RunChunk = Callable[[ChunkPayload], ChunkResult]
