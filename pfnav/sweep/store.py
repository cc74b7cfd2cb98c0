"""Sweep outputs: sweep.csv streamed in point order as chunks finish, and the chunk journal for resume.

sweep.csv holds one row per point: index, the swept values, status, error, then the metrics (flat
names). Rows are written as soon as every earlier point is known, so the file grows while the sweep runs
and holds the same bytes whatever the order in which chunks finish.

The journal (``<out>/.<name>.journal/``, beside the run's final directory) keeps every finished chunk:
its kept time series are written first (atomic renames), then one line is appended to ``chunks.jsonl``
(its checksum, a space and its JSON record, encoded in the worker; flushed and fsynced), keyed by the
content hash of the chunk's points. A rerun into the same incomplete run (or ``--resume``) replays those
chunks instead of computing them.
"""

from __future__ import annotations

import csv
import hashlib
import json
import os
import shutil
import time
from pathlib import Path

import numpy as np

from pfnav.analysis.metrics import put_nested
from pfnav.sweep.engine import ChunkResult, csv_lines


def _python(value):
    return value.item() if isinstance(value, np.generic) else value


class SweepCsv:
    """sweep.csv written in point order while chunks finish in any order.

    The parent's work per chunk is a few slices: a chunk's points are consecutive rows of its result, so
    the run of points ready to write is found with numpy and copied chunk by chunk (the workers' rows as
    they are, when the chunk's group has the header's columns); only failed points and other groups'
    rows are formatted here, point by point."""

    def __init__(self, path: Path, columns: dict[str, np.ndarray], n: int, failures: dict[int, str],
                 groups_first: list[int], chunk_groups: list[int], wanted: list[str]):
        self.path, self.columns, self.n, self.failures = path, columns, n, failures
        self.params = list(columns)
        self.param_values = [column.tolist() if column.dtype != object else [_python(v) for v in column]
                             for column in columns.values()]  # as Python values, once
        self.group_names: dict[int, list[str]] = {}
        self.group_of_chunk = chunk_groups
        self.groups_first = groups_first
        self.chunks_left = {g: chunk_groups.count(g) for g in range(len(groups_first))}
        self.results: dict[int, ChunkResult] = {}  # chunks with rows not yet written
        self.chunk_of = np.full(n, -1, dtype=np.int64)  # per point: the chunk of its result (-1: none yet)
        self.row_of = np.zeros(n, dtype=np.int64)  # per point: its row in that result
        self.failed = np.zeros(n, dtype=bool)  # per point: failed its checks (no chunk)
        self.failed[list(failures)] = True
        self.next = 0
        self.header: list[str] | None = None
        self.status = ["failed"] * n
        self.errors = [""] * n
        for i, message in failures.items():
            self.errors[i] = message
        self.wanted = {name: [None] * n for name in wanted}  # metrics the claims read, per point
        self.handle = open(path, "w", newline="")
        self.writer = csv.writer(self.handle)

    def add(self, result: ChunkResult, group: int) -> None:
        if result.names and group not in self.group_names:
            self.group_names[group] = result.names
        self.chunks_left[group] -= 1
        indices = np.asarray(result.indices, dtype=np.int64)
        self.results[result.chunk] = result
        self.chunk_of[indices] = result.chunk
        self.row_of[indices] = np.arange(len(indices))
        self._flush()

    def _metric_names(self) -> list[str] | None:
        """Union of the groups' metric names (in group order), once every group's is known."""
        if any(g not in self.group_names and self.chunks_left[g] > 0 for g in range(len(self.groups_first))):
            return None
        names: list[str] = []
        for g in sorted(self.group_names, key=lambda g: self.groups_first[g]):
            names += [n for n in self.group_names[g] if n not in names]
        return names

    def _flush(self) -> None:
        if self.header is None:
            names = self._metric_names()
            if names is None:
                return
            self.header = names
            self.writer.writerow(["index", *self.params, "status", "error", *names])
            self.handle.flush()
        ready = self.failed[self.next :] | (self.chunk_of[self.next :] >= 0)
        stop = self.next + (int(np.argmin(ready)) if not ready.all() else len(ready))
        if stop == self.next:
            return
        # the points ready to write, in runs of one chunk (or of failed points)
        owner = np.where(self.failed[self.next : stop], -2, self.chunk_of[self.next : stop])
        bounds = [0, *(np.flatnonzero(np.diff(owner)) + 1).tolist(), stop - self.next]
        lines: list[str | tuple[list, str | None]] = []  # per point: its line, or a row to format (+ cells)
        for a, b in zip(bounds[:-1], bounds[1:], strict=True):
            start, end = self.next + a, self.next + b
            if owner[a] == -2:
                for i in range(start, end):
                    self.status[i], self.errors[i] = "failed", self.failures[i]
                    lines.append(([i, *(v[i] for v in self.param_values), "failed", self.failures[i],
                                   *([""] * len(self.header))], None))
                continue
            result = self.results[int(owner[a])]
            k0, k1 = int(self.row_of[start]), int(self.row_of[end - 1]) + 1  # consecutive rows of its result
            self.status[start:end], self.errors[start:end] = result.status[k0:k1], result.errors[k0:k1]
            for name, values in self.wanted.items():
                column = result.values.get(name)
                values[start:end] = column[k0:k1] if column is not None else [None] * (end - start)
            if result.rows is not None and result.names == self.header:  # the worker's rows as they are
                lines += result.rows[k0:k1]
            else:
                for i, k in zip(range(start, end), range(k0, k1), strict=True):
                    head = [i, *(v[i] for v in self.param_values), result.status[k], result.errors[k]]
                    if result.names == self.header:  # the worker's cells as they are
                        lines.append((head, result.cells[k]))
                    else:  # another group's columns, or none: cells by name, blank where missing
                        cells = next(csv.reader([result.cells[k]])) if result.names else []
                        found = dict(zip(result.names, cells, strict=True))
                        lines.append(([*head, *(found.get(n, "") for n in self.header)], None))
            if k1 == len(result.indices):  # its last rows: the result is no longer needed
                del self.results[result.chunk]
        self.next = stop
        heads = iter(csv_lines([line[0] for line in lines if not isinstance(line, str)]))  # one writerows
        text = []
        for line in lines:
            if isinstance(line, str):
                text.append(line)
            else:
                head = next(heads)
                text.append(head if line[1] is None else f"{head},{line[1]}")
        self.handle.write("\r\n".join(text) + "\r\n")
        self.handle.flush()

    def close(self) -> None:
        self._flush()
        self.handle.close()

    def points(self) -> list[dict]:
        """Per point: status, error, its parameters and the metrics the claims read (nested), for claim
        evaluation."""
        points = [{"status": status, "error": error, "parameters": dict(zip(self.params, values, strict=True))}
                  for status, error, *values in zip(self.status, self.errors, *self.param_values, strict=True)]
        for name, values in self.wanted.items():
            path = name.split(".")
            for point, value in zip(points, values, strict=True):
                put_nested(point, path, value)
        return points


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


class Journal:
    """Finished chunks of one sweep, kept across a kill of the run (see the module docstring)."""

    def __init__(self, final: Path, fingerprint: str):
        self.dir = final.parent / f".{final.name}.journal"
        self.fingerprint = fingerprint
        self.records: dict[str, dict] = {}
        self.notes: list[str] = []

    def open(self) -> None:
        from pfnav.spec.errors import SpecError

        header_path = self.dir / "header.json"
        if self.dir.exists():
            try:
                header = json.loads(header_path.read_text())
            except (OSError, ValueError):
                header = {}
            owner = int(header.get("pid", 0) or 0)
            if owner and owner != os.getpid() and _pid_alive(owner):
                raise SpecError(str(self.dir), f"another pfnav run (pid {owner}) is writing this sweep; wait for it "
                                               "or stop it")
            if header.get("fingerprint") != self.fingerprint:
                self.notes.append(f"discarded the journal of an earlier run with a different spec or pfnav "
                                  f"version ({self.dir})")
                shutil.rmtree(self.dir)
            else:
                self._load()
                if self.records:
                    self.notes.append(f"resuming: {len(self.records)} finished chunks found in {self.dir}")
        self.dir.mkdir(parents=True, exist_ok=True)
        tmp = header_path.with_suffix(".tmp")
        tmp.write_text(json.dumps({"fingerprint": self.fingerprint, "pid": os.getpid(),
                                   "started": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}))
        os.replace(tmp, header_path)

    def _load(self) -> None:
        path = self.dir / "chunks.jsonl"
        if not path.exists():
            return
        for line in path.read_text().splitlines():
            sha, _, body = line.partition(" ")
            try:
                if hashlib.sha256(body.encode()).hexdigest() != sha:
                    continue
                data = json.loads(body)
                self.records[data["key"]] = data
            except (ValueError, KeyError, TypeError):
                continue  # a line torn by a kill mid-write: that chunk is recomputed

    def get(self, key: str, chunk: int) -> ChunkResult | None:
        data = self.records.get(key)
        if data is None:
            return None
        for index, names in data["kept"].items():
            if not all((self.dir / "runs" / index / name).exists() for name in names):
                return None
        return ChunkResult(chunk, data["indices"], data["names"], data["cells"], data["values"], data["status"],
                           data["errors"])  # its rows formatted again here (a resume only)

    def add(self, key: str, result: ChunkResult) -> None:
        """Write the chunk's kept files (time series), then append its record durably."""
        for index, files in result.files.items():
            for name, content in files.items():
                target = self.dir / "runs" / str(index) / name
                target.parent.mkdir(parents=True, exist_ok=True)
                tmp = target.with_name(f".{target.name}.tmp")
                tmp.write_bytes(content)
                os.replace(tmp, target)
        fields = result.record if result.record is not None else result.record_text()  # JSON, from the worker
        head = json.dumps({"key": key, "kept": {str(i): sorted(files) for i, files in result.files.items()}})
        body = f"{head[:-1]}, {fields[1:]}"  # one JSON object: key, kept and the result's fields
        line = f"{hashlib.sha256(body.encode()).hexdigest()} {body}\n"  # JSON text has no raw line break
        with open(self.dir / "chunks.jsonl", "a") as handle:
            handle.write(line)
            handle.flush()
            os.fsync(handle.fileno())

    def move_runs(self, run_dir: Path) -> None:
        """The kept time series into the finished run directory."""
        runs = self.dir / "runs"
        if runs.exists():
            os.replace(runs, run_dir / "runs")

    def remove(self) -> None:
        shutil.rmtree(self.dir, ignore_errors=True)


def stale_temp_dirs(final: Path) -> list[Path]:
    """Temp dirs ``.<name>.tmp-<pid>`` beside ``final`` left by runs that died (their pid is gone)."""
    stale = []
    for path in final.parent.glob(f".{final.name}.tmp-*"):
        pid = path.name.rsplit("-", 1)[-1]
        if pid.isdigit() and int(pid) != os.getpid() and not _pid_alive(int(pid)):
            stale.append(path)
    return sorted(stale)
