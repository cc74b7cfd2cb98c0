"""Run one experiment config end to end: spec -> simulation or analysis -> run dir -> claims -> figures."""

from __future__ import annotations

import copy
import json
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

from pfnav.analysis.claims import ClaimResult, evaluate
from pfnav.analysis.metrics import flatten
from pfnav.output import (
    atomic_dir,
    ensure_writable,
    manifest,
    prepare_out,
    run_dir_for,
    run_lock,
    write_csv,
    write_json,
    write_yaml,
)
from pfnav.spec.errors import SpecError
from pfnav.spec.load import load_raw, set_path
from pfnav.spec.model import spec_to_dict, validate_spec


@dataclass
class RunOutcome:
    name: str
    run_dir: Path
    spec: object
    metrics: dict
    points: list[dict] | None = None
    claims: list[ClaimResult] = field(default_factory=list)
    figures: list[Path] = field(default_factory=list)

    @property
    def failed_claims(self) -> list[ClaimResult]:
        return [c for c in self.claims if not c.passed]

    @property
    def failure(self) -> str | None:
        """Why the run failed (exit code 3): its integration, or every point of its sweep; None if it ran."""
        if self.points is not None:
            if self.points and all(p.get("status") != "ok" for p in self.points):
                first = self.points[0].get("error")
                return f"every one of its {len(self.points)} sweep points failed (point 0: {first})"
            return None
        if self.metrics.get("status") == "failed":
            return f"the integration failed: {self.metrics.get('error') or 'no reason recorded'}"
        return None


def default_workers() -> int:
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1)


def run_config(
    path: str | Path,
    overrides: list[str] | None = None,
    out: str | Path = "results",
    force: bool = False,
    workers: int | None = None,
    backend: str = "process",
    progress: bool = True,
    draw: bool = True,
) -> RunOutcome:
    """Run the experiment at ``path`` into ``out/<name>/`` and evaluate its claims.

    The run directory stays inside ``out`` (:func:`run_dir_for`) and is locked while this run writes it
    and draws its figures, so a second run into it is refused (:func:`run_lock`)."""
    started = time.perf_counter()
    data, files = load_raw(path, overrides)
    spec = validate_spec(data, str(path))
    resolved = spec_to_dict(spec)
    final = run_dir_for(prepare_out(Path(out)), spec.name)
    with run_lock(final):
        ensure_writable(final, force)
        workers = workers or default_workers()
        with atomic_dir(final, force) as tmp:
            write_yaml(tmp / "config.yaml", resolved)
            points = None
            if spec.sweep is not None:
                metrics, points = _run_sweep(spec, data, str(path), tmp, workers, backend, progress)
            elif spec.analysis is not None:
                metrics = spec.analysis.execute(spec, tmp)
            else:
                metrics = _run_single(spec, tmp)
            claims = [evaluate(claim, metrics, points, Path(out)) for claim in spec.expect]
            write_json(tmp / "metrics.json", metrics)
            write_json(tmp / "claims.json", [c.as_dict() for c in claims])
            wall_time = time.perf_counter() - started
            write_json(tmp / "manifest.json", manifest(resolved, spec.sim.seed, wall_time, files, workers))
        outcome = RunOutcome(spec.name, final, spec, metrics, points, claims)
        if draw:
            from pfnav.figures.base import draw_figures

            outcome.figures = draw_figures(spec, final, Path(out))
    return outcome


def recheck_cross_run_claims(spec, metrics: dict, points, run_dir: Path, out: str | Path) -> list | None:
    """Re-check a run's claims when some compare with another run (``value_from``), once every run of a
    batch of configs is done, so that the order in which configs ran does not matter; rewrites
    claims.json. Returns the new claims, or None when the spec has no cross-run claim."""
    if not any(claim.value_from is not None for claim in spec.expect):
        return None
    claims = [evaluate(c, metrics, points, Path(out)) for c in spec.expect]
    from pfnav.output import write_text_atomic

    write_text_atomic(Path(run_dir) / "claims.json", json.dumps([c.as_dict() for c in claims], indent=2))
    return claims


def reevaluate_claims(outcome: RunOutcome, out: str | Path) -> None:
    """:func:`recheck_cross_run_claims` for an in-memory outcome."""
    claims = recheck_cross_run_claims(outcome.spec, outcome.metrics, outcome.points, outcome.run_dir, out)
    if claims is not None:
        outcome.claims = claims


def _run_single(spec, run_dir: Path) -> dict:
    from pfnav.analysis.metrics import point_metrics
    from pfnav.sim.simulate import simulate
    from pfnav.sim.system import build_system

    try:
        system = build_system([spec])
    except ValueError as exc:
        raise SpecError(spec.name, str(exc)) from None
    result = simulate(system, spec.sim)
    write_csv(run_dir / "timeseries.csv", result.columns(), result.table(0))
    return point_metrics(result, 0)


def sweep_point_specs(spec, data: dict, source: str) -> tuple[list[dict], dict[int, object], dict[int, dict]]:
    """Expand the sweep: every point's parameters, its validated spec, or its validation error."""
    from pfnav.sweep.expand import expand

    params = expand(spec.sweep)
    base = copy.deepcopy(data)
    base.pop("sweep", None)
    base["expect"], base["figures"] = [], []
    specs: dict[int, object] = {}
    failures: dict[int, dict] = {}
    for index, point in enumerate(params):
        point_data = copy.deepcopy(base)
        try:
            for key, value in point.items():
                set_path(point_data, key, value)
        except (ValueError, KeyError, IndexError) as exc:
            raise SpecError(source, f"field `sweep`: path {key!r} does not resolve: {exc}") from None
        try:
            specs[index] = validate_spec(point_data, f"{source} (sweep point {index})")
        except SpecError as exc:
            if index == 0 and "unknown field" in exc.message:
                raise SpecError(source, f"field `sweep`: {exc.message}") from None
            failures[index] = {"status": "failed", "error": exc.message}
    return params, specs, failures


def _run_sweep(spec, data, source, run_dir: Path, workers: int, backend: str, progress: bool):
    from pfnav.sweep.engine import execute, make_chunks

    params, specs, failures = sweep_point_specs(spec, data, source)
    chunks = make_chunks(specs, spec.sim.batch_size)
    keep = spec.sweep.save_timeseries
    payloads = [(chunk, [spec_to_dict(specs[i]) for i in chunk], keep) for chunk in chunks]
    outcomes: dict[int, dict] = dict(failures)
    with _progress(progress, len(params), spec.name) as advance:
        advance(len(failures))
        for outcome in execute(payloads, workers, backend, on_done=lambda done: advance(len(done))):
            outcomes[outcome.index] = outcome.metrics
            point_dir = run_dir / "runs" / str(outcome.index)
            point_dir.mkdir(parents=True)
            write_json(point_dir / "metrics.json", outcome.metrics)
            if outcome.table is not None:
                write_csv(point_dir / "timeseries.csv", outcome.columns, outcome.table)
    points = [outcomes[i] for i in range(len(params))]
    _write_sweep_csv(run_dir / "sweep.csv", params, points)
    ok = sum(p.get("status") == "ok" for p in points)
    summary = {"points": len(points), "ok": ok, "failed": len(points) - ok, "parameters": list(spec.sweep.paths)}
    return summary, points


def _write_sweep_csv(path: Path, params: list[dict], points: list[dict]) -> None:
    import csv

    flat = [flatten(p) for p in points]
    param_names = list(params[0]) if params else []
    metric_names: list[str] = []
    for row in flat:
        metric_names += [k for k in row if k not in metric_names and k not in ("status", "error")]
    with open(path, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["index", *param_names, "status", "error", *metric_names])
        for index, (point, row) in enumerate(zip(params, flat, strict=True)):
            values = [repr(v) if isinstance(v, float) else v for v in (row.get(m) for m in metric_names)]
            writer.writerow([index, *point.values(), row.get("status"), row.get("error", ""), *values])


class _progress:
    """A rich progress bar over sweep points (silent when disabled)."""

    def __init__(self, enabled: bool, total: int, label: str):
        self.enabled, self.total, self.label = enabled, total, label

    def __enter__(self):
        if not self.enabled:
            return lambda n: None
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeRemainingColumn

        self.bar = Progress("[bold]{task.description}", BarColumn(), MofNCompleteColumn(), TimeRemainingColumn(),
                            transient=True)
        self.bar.start()
        task = self.bar.add_task(self.label, total=self.total)
        return lambda n: self.bar.advance(task, n)

    def __exit__(self, *exc):
        if self.enabled:
            self.bar.stop()
        return False
