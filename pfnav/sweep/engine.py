"""The sweep engine: integrate chunks of a :class:`~pfnav.sweep.plan.SweepPlan` on a backend.

Chunks depend only on the spec (point order, structure, batch size), never on the number of workers or
the backend, so every worker count and backend computes exactly the same floating-point operations.
A worker receives one validated spec per chunk plus the (B, P) array of its points' batch-field values,
and returns metric columns (and the samples of the points whose time series are kept).
"""

from __future__ import annotations

import functools
import io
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
    files: dict[int, dict[str, bytes]] = field(default_factory=dict)  # index -> {runs/<i>/ file: content}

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
        if spec.analysis is not None:
            return _run_analysis_chunk(payload)
        values = {p: payload.values[:, k] for k, p in enumerate(payload.paths)}
        batch = SpecBatch(spec, len(payload.indices), values)
        system = build_system(batch, payload.indices)
        run = run_batch(system, spec.sim, payload.keep)
    except Exception as exc:  # a broken chunk fails its points, never the sweep
        return ChunkResult.failed(payload, f"{type(exc).__name__}: {exc}")
    files = {}
    if run.result is not None:
        columns = run.result.columns()
        files = {int(payload.indices[b]): {"timeseries.csv": csv_bytes(columns, run.result.table(k))}
                 for k, b in enumerate(run.kept)}
    names = list(run.metrics)
    return ChunkResult(payload.chunk, [int(i) for i in payload.indices], names,
                       [_plain(run.metrics[n]) for n in names], run.status, run.errors, files)


def csv_bytes(columns: list[str], table: np.ndarray) -> bytes:
    """The bytes :func:`pfnav.output.write_csv` writes (17 significant digits: round-trip exact)."""
    buffer = io.BytesIO()
    np.savetxt(buffer, table, delimiter=",", header=",".join(columns), comments="", fmt="%.17g")
    return buffer.getvalue()


def _run_analysis_chunk(payload: ChunkPayload) -> ChunkResult:
    """Analysis kinds sweep point by point: each point's full spec is validated and executed; its tables
    are kept (runs/<i>/) when its time series would be."""
    import copy
    import math
    import tempfile
    from pathlib import Path

    from pfnav.analysis.metrics import flatten
    from pfnav.spec.load import set_path
    from pfnav.spec.model import validate_spec

    names: list[str] = []
    rows, status, errors, files = [], [], [], {}
    keep = {int(payload.indices[k]) for k in payload.keep}
    for k, index in enumerate(payload.indices.tolist()):
        data = copy.deepcopy(payload.spec_data)
        for j, path in enumerate(payload.paths):
            set_path(data, path, float(payload.values[k, j]))
        try:
            spec = validate_spec(data, f"sweep point {index}")
            with tempfile.TemporaryDirectory(prefix="pfnav-analysis-") as folder:
                metrics = flatten(spec.analysis.execute(spec, Path(folder)))
                if index in keep:
                    files[index] = {p.relative_to(folder).as_posix(): p.read_bytes()
                                    for p in sorted(Path(folder).rglob("*")) if p.is_file()}
        except Exception as exc:  # one failing point fails alone
            rows.append({})
            status.append("failed")
            errors.append(f"{type(exc).__name__}: {exc}")
            continue
        names += [n for n in metrics if n not in names]
        rows.append({n: None if isinstance(v, float) and not math.isfinite(v) else _scalar(v)
                     for n, v in metrics.items()})
        status.append("ok")
        errors.append("")
    columns = [[row.get(n) for row in rows] for n in names]
    return ChunkResult(payload.chunk, payload.indices.tolist(), names, columns, status, errors, files)


def _scalar(value):
    return value.item() if isinstance(value, np.generic) else value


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
