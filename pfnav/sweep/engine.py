"""The sweep engine: integrate chunks of a :class:`~pfnav.sweep.plan.SweepPlan` on a backend.

Chunks depend only on the spec (point order, structure, batch size), never on the number of workers or
the backend, so every worker count and backend computes exactly the same floating-point operations.
A worker receives one validated spec per chunk plus the (B, P) array of its points' batch-field values,
and returns metric columns (and the samples of the points whose time series are kept).
"""

from __future__ import annotations

import contextlib
import csv
import functools
import io
import json
import math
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
    wanted: tuple[str, ...] = ()  # metrics the claims read (returned as values, the rest as CSV text only)
    params: list[list] | None = None  # per sweep parameter, its points' values (sweep.csv's cells)


@dataclass
class ChunkResult:
    chunk: int
    indices: list[int]
    names: list[str]  # metric columns, in order
    cells: list[str]  # per point, its metric cells as CSV text (formatted once, in the worker)
    values: dict[str, list]  # the metrics the claims read, per point (None: not defined)
    status: list[str]
    errors: list[str]
    files: dict[int, dict[str, bytes]] = field(default_factory=dict)  # index -> {runs/<i>/ file: content}
    rows: list[str] | None = None  # per point, its whole sweep.csv row (index, parameters, status, error, cells)
    record: str | None = None  # its journal record's fields as JSON text (encoded in the worker)

    def record_text(self) -> str:
        """The journal's fields of this result as one JSON object (see :class:`~pfnav.sweep.store.Journal`)."""
        return json.dumps({"indices": self.indices, "names": self.names, "cells": self.cells, "values": self.values,
                           "status": self.status, "errors": self.errors}, allow_nan=False)  # not rows: the cells

    @classmethod
    def build(cls, chunk, indices, names, columns, status, errors, files=None, wanted=(),
              params=None) -> ChunkResult:
        """From metric columns (plain values): the CSV text of every point, the wanted columns kept; with the
        points' ``params`` values also their whole sweep.csv rows (so that the parent only writes them)."""
        cells = format_cells(columns, len(indices))
        values = {n: c for n, c in zip(names, columns, strict=True) if n in wanted}
        rows = None
        if params is not None and names:
            heads = csv_lines(list(zip(indices, *params, status, errors, strict=True)))
            rows = [f"{head},{tail}" for head, tail in zip(heads, cells, strict=True)]
        result = cls(chunk, list(indices), list(names), cells, values, list(status), list(errors), files or {}, rows)
        with contextlib.suppress(ValueError):  # not JSON (a NaN): the parent's journal reports it
            result.record = result.record_text()
        return result

    @classmethod
    def failed(cls, payload: ChunkPayload, message: str) -> ChunkResult:
        n = len(payload.indices)
        return cls(payload.chunk, [int(i) for i in payload.indices], [], [""] * n, {}, ["failed"] * n, [message] * n)


def format_cells(columns: list[list], n: int) -> list[str]:
    """Each point's cells joined as one CSV row would hold them (the csv module's quoting and float repr)."""
    if not columns:
        return [""] * n
    return csv_lines(list(zip(*columns, strict=True)))


def csv_lines(rows: list) -> list[str]:
    """Each row as the csv module writes it, without its "\r\n" terminator: one ``writerows`` and a split
    (row by row only if a quoted cell holds a line break itself)."""
    buffer = io.StringIO()
    csv.writer(buffer).writerows(rows)
    lines = buffer.getvalue().split("\r\n")
    if len(lines) == len(rows) + 1:
        return lines[:-1]
    buffer.seek(0)
    buffer.truncate(0)
    writer = csv.writer(buffer)
    cells = []
    for row in rows:
        writer.writerow(row)
        cells.append(buffer.getvalue()[:-2])  # without the "\r\n" terminator
        buffer.seek(0)
        buffer.truncate(0)
    return cells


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
    return ChunkResult.build(payload.chunk, [int(i) for i in payload.indices], names,
                             [_plain(run.metrics[n]) for n in names], run.status, run.errors, files, payload.wanted,
                             payload.params)


def csv_bytes(columns: list[str], table: np.ndarray) -> bytes:
    """The bytes :func:`pfnav.output.write_csv` writes (17 significant digits: round-trip exact)."""
    buffer = io.BytesIO()
    np.savetxt(buffer, table, delimiter=",", header=",".join(columns), comments="", fmt="%.17g")
    return buffer.getvalue()


def _run_analysis_chunk(payload: ChunkPayload) -> ChunkResult:
    """Analysis kinds sweep point by point: each point's full spec is validated and executed; its tables
    are kept (runs/<i>/) when its time series would be."""
    import copy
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
        rows.append({n: _finite(v) for n, v in metrics.items()})
        status.append("ok")
        errors.append("")
    columns = [[row.get(n) for row in rows] for n in names]
    return ChunkResult.build(payload.chunk, payload.indices.tolist(), names, columns, status, errors, files,
                             payload.wanted, payload.params)


def _finite(value):
    """A metric value as plain JSON data; non-finite numbers (also inside lists) become None."""
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    return value


def start_backend(backend: str, workers: int):
    """What to start before planning, so that it boots while the parent plans: the dask cluster (a
    :class:`~pfnav.sweep.dask_backend.DaskSession`, to be closed); None for the process pool (forked
    workers start in milliseconds, with the parent's modules)."""
    if backend != "dask":
        return None
    from pfnav.sweep.dask_backend import DaskSession

    return DaskSession(workers)


def execute(
    payloads: list[ChunkPayload],
    workers: int,
    backend: str = "process",
    session=None,
    idle_work: Callable[[], None] | None = None,
) -> Iterator[ChunkResult]:
    """Run every chunk on ``backend`` ("process" or "dask"; ``session`` from :func:`start_backend`);
    yields results as chunks finish. ``idle_work`` runs in a thread of this process while workers compute
    (not when the chunks run here, one by one)."""
    if backend == "dask":
        from pfnav.sweep.dask_backend import execute_dask

        yield from execute_dask(payloads, workers, run_chunk, session, idle_work)
        return
    if workers <= 1 or len(payloads) <= 1:
        for payload in payloads:
            yield run_chunk(payload)
        return
    from pfnav.sweep.pool import FORK, run_pool

    if FORK and sum(p.key == payloads[0].key for p in payloads) > 1:  # the caches then serve several workers
        warm_up(payloads[0])
    yield from run_pool(payloads, workers, run_chunk, ChunkResult.failed, idle_work)


def warm_up(payload: ChunkPayload) -> None:
    """Build one point of ``payload``'s system here, before the workers fork: they inherit what a first
    build imports and caches (component modules, the group's validated spec, solved band fields) instead of
    each redoing it, and the parent has them for its figures. Failures are left to the worker to report."""
    from pfnav.sim.batch import SpecBatch
    from pfnav.sim.system import build_system

    try:
        spec = _group_spec(payload.key, json.dumps(payload.spec_data, sort_keys=True))
        if spec.analysis is not None or not len(payload.indices):
            return
        build_system(SpecBatch(spec, 1, {p: payload.values[:1, k] for k, p in enumerate(payload.paths)}),
                     payload.indices[:1])
    except Exception:  # the chunk's worker reports it, with its points
        pass


RunChunk = Callable[[ChunkPayload], ChunkResult]
