"""Run one experiment config end to end: spec -> simulation or analysis -> run dir -> claims -> figures."""

from __future__ import annotations

import json
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

from pfnav.analysis.claims import ClaimResult, evaluate
from pfnav.output import (
    atomic_dir,
    manifest,
    prepare_out,
    run_dir_for,
    run_lock,
    write_csv,
    write_json,
    write_yaml,
)
from pfnav.spec.errors import SpecError
from pfnav.spec.load import load_raw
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
    def partial_failure(self) -> str | None:
        """A sweep some (not all) of whose points failed: a warning, the run itself succeeded (exit 0)."""
        failed = [i for i, p in enumerate(self.points or []) if p.get("status") != "ok"]
        if not failed or len(failed) == len(self.points):
            return None
        first = self.points[failed[0]].get("error") or "no reason recorded"
        return (f"{len(failed)} of {len(self.points)} sweep points failed (point {failed[0]}: {first}); their "
                "rows in sweep.csv have status `failed` and the reason in `error`")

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
    resume: bool = False,
) -> RunOutcome:
    """Run the experiment at ``path`` into ``out/<name>/`` and evaluate its claims.

    A sweep interrupted earlier (killed, Ctrl-C) resumes from its journal: only unfinished chunks are
    computed. With ``resume``, a finished run of the same spec is reused as it is (no work). The run
    directory stays inside ``out`` (:func:`run_dir_for`) and is locked while this run writes it and draws
    its figures, so a second run into it is refused (:func:`run_lock`)."""
    from pfnav.sweep.engine import start_backend

    started = time.perf_counter()
    workers_given = workers
    workers = workers or default_workers()
    session = start_backend(backend, workers)  # a dask cluster boots while the config is read and planned
    try:
        return _run_config(path, overrides, out, force, workers, backend, progress, draw, resume, started, session,
                           workers_given)
    finally:
        if session is not None:
            session.close()


def resume_command(path, overrides, out, force: bool, workers: int | None, backend: str) -> str:
    """The command that resumes an interrupted sweep: every option of this one, and ``--resume``."""
    import shlex

    from pfnav.plugins import command_line_plugins

    words = ["pfnav", *(w for name in command_line_plugins() for w in ("--plugins", name)), "run", str(path)]
    words += [w for o in overrides or [] for w in ("--set", o)] + ["--out", str(out)]
    words += [*(["--workers", str(workers)] if workers else []), *(["--backend", backend] if backend != "process"
                                                                   else []), *(["--force"] if force else [])]
    return shlex.join([*words, "--resume"])


def _run_config(path, overrides, out, force, workers, backend, progress, draw, resume, started, session,
                workers_given=None):
    data, files = load_raw(path, overrides)
    spec = validate_spec(data, str(path))
    if session is not None and spec.sweep is None:  # nothing to run on it
        session.close()
    final = run_dir_for(prepare_out(Path(out)), spec.name)
    with run_lock(final):
        if resume:
            finished = _finished_run(spec, spec_to_dict(spec), final)
            if finished is not None:
                return finished
        hint = resume_command(path, overrides, out, force, workers_given, backend)
        warm_up = _FigureWarmUp() if draw and spec.figures and spec.sweep is not None else None
        outcome = _write_run(spec, data, files, str(path), Path(out), final, force, workers, backend, progress,
                             started, hint, overrides, preload=warm_up, session=session)
        if draw:
            from pfnav.figures.base import draw_figures

            if warm_up is not None:
                warm_up.wait()
            outcome.figures = draw_figures(spec, final, Path(out), share=not overrides,
                                           failed=outcome.failure is not None)
    return outcome


class _FigureWarmUp:
    """While a sweep's workers compute, the waiting parent does the figures' one-time costs: matplotlib's
    imports, its fonts and math-text parser, a first Agg render (~1 s, that the figures drawn after the
    sweep then skip). Called in a thread by the engine (or never); :meth:`wait` before drawing."""

    def __init__(self):
        import threading

        self.started, self.done = threading.Event(), threading.Event()

    def __call__(self) -> None:
        self.started.set()
        try:
            import io

            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot  # noqa: F401  (what the figures use)
            from matplotlib.figure import Figure  # no pyplot state: the main thread may draw later

            figure = Figure(figsize=(1, 1))
            axes = figure.subplots()
            axes.plot([0, 1], [0, 1], label="$x_1$")
            axes.legend()
            figure.savefig(io.BytesIO(), format="png", dpi=20)
        finally:
            self.done.set()

    def wait(self) -> None:
        if self.started.is_set():
            self.done.wait(timeout=60)


def _write_run(spec, data, files, source, out, final, force, workers, backend, progress, started,
               resume_hint, overrides=None, preload=None, session=None) -> RunOutcome:
    """Write the run directory ``final`` (the caller holds its lock): config, results, metrics, claims."""
    resolved = spec_to_dict(spec)
    journal = None
    with atomic_dir(final, force) as tmp:
        write_yaml(tmp / "config.yaml", resolved)
        points = None
        if spec.sweep is not None:
            metrics, points, journal = _run_sweep(spec, data, source, tmp, workers, backend, progress, final,
                                                  resume_hint, preload, session)
        elif spec.analysis is not None:
            from pfnav.analysis.base import unmeasured_if_not_finite

            metrics = unmeasured_if_not_finite(spec.analysis.execute(spec, tmp))
        else:
            metrics = _run_single(spec, tmp, source)
        claims = [evaluate(claim, metrics, points, out) for claim in spec.expect]
        write_json(tmp / "metrics.json", metrics)
        write_json(tmp / "claims.json", [c.as_dict() for c in claims])
        wall_time = time.perf_counter() - started
        write_json(tmp / "manifest.json", manifest(resolved, spec.sim.seed, wall_time, files, workers,
                                                          overrides))
    if journal is not None:
        journal.remove()
    return RunOutcome(spec.name, final, spec, metrics, points, claims)


def _finished_run(spec, resolved: dict, final: Path) -> RunOutcome | None:
    """The finished run at ``final`` if it ran this very spec (same hash), loaded from its files."""
    from pfnav.output import spec_hash

    try:
        recorded = json.loads((final / "manifest.json").read_text())
        metrics = json.loads((final / "metrics.json").read_text())
        claims = [ClaimResult(**c) for c in json.loads((final / "claims.json").read_text())]
    except (OSError, ValueError, TypeError):
        return None
    if recorded.get("spec_hash") != spec_hash(resolved):
        return None
    import sys

    print(f"note: {final} is finished and its spec unchanged: nothing to do", file=sys.stderr)
    return RunOutcome(spec.name, final, spec, metrics, None, claims)


def recheck_cross_run_claims(spec, metrics: dict, points, run_dir: Path, out: str | Path) -> list | None:
    """Re-check a run's claims when some compare with another run (``value_from``), once every run of a
    batch of configs is done, so that the order in which configs ran does not matter; rewrites
    claims.json. Returns the new claims, or None when the spec has no cross-run claim."""
    if not any(claim.value_from is not None or claim.distance_from is not None for claim in spec.expect):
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


def _build_single(spec, source: str):
    """The simulated system of a single run; a component that cannot be built from the spec is bad input."""
    from pfnav.sim.system import build_system

    try:
        return build_system([spec])
    except ValueError as exc:
        raise SpecError(source, f"the spec cannot be built: {exc}") from None


def validate_config(path: str | Path, overrides: list[str] | None = None) -> str:
    """Every check ``pfnav run`` makes before it integrates (spec, components, a sweep's paths and points),
    without running anything: raises :class:`SpecError` on bad input, else returns a one-line summary."""
    data, _ = load_raw(path, overrides)
    spec = validate_spec(data, str(path))
    if spec.sweep is not None:
        from pfnav.sweep.expand import expand_columns
        from pfnav.sweep.plan import build_plan

        n, columns = expand_columns(spec.sweep)
        plan = build_plan(spec, data, str(path), columns, n)
        failures = dict(plan.failures)
        if spec.analysis is None:  # each group's components, as its chunks will build them
            for group in plan.groups:
                try:
                    _build_single(group.spec, str(path))
                except SpecError as exc:
                    failures.update({int(i): exc.message for i in group.indices})
        refuse_when_every_point_fails(failures, n, str(path), "would fail")
        if failures:
            first = min(failures)
            return (f"ok ({spec.name}): a sweep of {n} points, of which {len(failures)} would fail "
                    f"(point {first}: {failures[first]})")
        return f"ok ({spec.name}): a sweep of {n} points"
    if spec.plant is not None:  # an analysis builds its system itself, from the same components
        _build_single(spec, str(path))
    return f"ok ({spec.name})"


def refuse_when_every_point_fails(failures: dict[int, str], n: int, source: str, verb: str) -> None:
    """A sweep none of whose points can run is bad input (:class:`SpecError`, exit 2), for validate and run."""
    if n and len(failures) == n:
        first = min(failures)
        raise SpecError(source, f"every point of the sweep {verb} (point {first}: {failures[first]})")


def _run_single(spec, run_dir: Path, source: str) -> dict:
    from pfnav.analysis.metrics import point_metrics
    from pfnav.sim.simulate import simulate

    system = _build_single(spec, source)
    result = simulate(system, spec.sim)
    write_csv(run_dir / "timeseries.csv", result.columns(), result.table(0))
    return point_metrics(result, 0)


def sweep_point_specs(spec, data: dict, source: str) -> tuple[list[dict], dict[int, object], dict[int, str]]:
    """Expand and plan the sweep (small sweeps, tests): every point's parameters, the validated spec of
    each point's group (batch fields not applied), and the failed points' reasons."""
    from pfnav.sweep.expand import expand, expand_columns
    from pfnav.sweep.plan import build_plan

    n, columns = expand_columns(spec.sweep)
    plan = build_plan(spec, data, source, columns, n)
    specs = {int(i): group.spec for group in plan.groups for i in group.indices}
    return expand(spec.sweep), specs, plan.failures


class RunInterrupted(SystemExit):
    """Ctrl-C (130) or SIGTERM (143) during a sweep: workers stopped, finished chunks kept."""


def _terminate(signum, frame):
    raise RunInterrupted(143)


def _run_sweep(spec, data, source, run_dir: Path, workers: int, backend: str, progress: bool,
               final: Path, resume_hint: str, preload=None, session=None):
    """``preload``: work for the parent's idle time while its workers compute (e.g. the figures' imports);
    ``session``: the backend :func:`run_config` started (:func:`~pfnav.sweep.engine.start_backend`), which
    boots while the sweep is planned."""
    import shutil
    import signal
    import sys

    import numpy as np

    from pfnav import __version__
    from pfnav.output import git_commit, spec_hash
    from pfnav.progress import SweepProgress
    from pfnav.sweep.engine import ChunkPayload, execute
    from pfnav.sweep.expand import expand_columns
    from pfnav.sweep.plan import build_plan
    from pfnav.sweep.store import Journal, SweepCsv, stale_temp_dirs

    n, columns = expand_columns(spec.sweep)
    plan = build_plan(spec, data, source, columns, n)
    refuse_when_every_point_fails(plan.failures, n, source, "is invalid")  # exit 2, nothing written
    kept = spec.sweep.kept_points(n)
    fingerprint = spec_hash({"spec": spec_to_dict(spec), "pfnav": __version__, "commit": git_commit()})
    journal = Journal(final, fingerprint)
    journal.open()
    for stale in stale_temp_dirs(final):  # a dead run's half-written copy; its finished chunks are journaled
        shutil.rmtree(stale, ignore_errors=True)
        journal.notes.append(f"removed {stale}, the temp dir of a run that died")
    for note in journal.notes:
        print(f"note: {note}", file=sys.stderr)
    first = [int(g.indices[0]) if len(g.indices) else n + k for k, g in enumerate(plan.groups)]
    wanted = sorted({m for c in spec.expect for m in (c.distance_from.metrics if c.distance_from else [c.metric])})
    writer = SweepCsv(run_dir / "sweep.csv", columns, n, plan.failures, first, [g for g, _ in plan.chunks], wanted)
    payloads, keys, cached = [], {}, []
    for c, (g, indices) in enumerate(plan.chunks):
        keep_rows = np.flatnonzero(indices < kept)
        values = plan.values(indices)
        keys[c] = plan.chunk_key(g, values, keep_rows)
        found = journal.get(keys[c], c)
        if found is not None:
            cached.append(found)
            continue
        group = plan.groups[g]
        params = [[writer.param_values[k][i] for i in indices.tolist()] for k in range(len(columns))]
        payloads.append(ChunkPayload(c, group.key, group.data, plan.array_paths, values, indices, keep_rows,
                                     tuple(wanted), params))
    previous = signal.signal(signal.SIGTERM, _terminate) if _main_thread() else None
    try:
        with SweepProgress(progress, n, len(plan.chunks), spec.name) as advance:
            advance(len(plan.failures))
            for result in cached:
                writer.add(result, plan.chunks[result.chunk][0])
                advance(len(result.indices), 1)
            for result in execute(payloads, workers, backend, session, preload):
                journal.add(keys[result.chunk], result)
                writer.add(result, plan.chunks[result.chunk][0])
                advance(len(result.indices), 1)
    except (KeyboardInterrupt, RunInterrupted) as exc:
        if _main_thread():
            signal.signal(signal.SIGINT, signal.SIG_DFL)  # a second Ctrl-C ends the process at once
        writer.handle.close()
        code = exc.code if isinstance(exc, RunInterrupted) else 130
        what = "terminated" if code == 143 else "interrupted"
        print(f"{what}: finished chunks are kept in {journal.dir}; resume with: {resume_hint}", file=sys.stderr)
        raise RunInterrupted(code) from None
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)
    writer.close()
    journal.move_runs(run_dir)
    points = writer.points()
    ok = sum(s == "ok" for s in writer.status)
    summary = {"points": n, "ok": ok, "failed": n - ok, "parameters": list(spec.sweep.paths),
               "batch_size": plan.batch_size, "chunks": len(plan.chunks), "chunks_resumed": len(cached)}
    return summary, points, journal


def _main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()
