"""The configs of ``pfnav check`` / ``reproduce``, several at once: whole configs in spawned processes (jax
is not fork-safe), one per core by default. Each config writes its own run directory, as it would alone;
the outcomes come back in the configs' order, and the claims that compare runs are evaluated afterwards by
the caller, once every config has run."""

from __future__ import annotations

import os
import time
import traceback
from dataclasses import dataclass
from pathlib import Path

GRACE = 30.0  # seconds an interrupted job has to end its run on its own


def _cores() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


def components_a_job_cannot_import() -> list[str]:
    """Registered components from neither pfnav nor an enabled plugin (which a job enables again)."""
    from pfnav.plugins import enabled
    from pfnav.registry import KINDS, registered

    plugins = {p.module for p in enabled()}
    return [f"{kind} {name!r} ({cls.__module__})" for kind in KINDS for name, cls in registered(kind).items()
            if not any(cls.__module__ == m or cls.__module__.startswith(m + ".") for m in {"pfnav", *plugins})]


@dataclass
class _JobFailed:
    """An exception of a job, sent back as text: a SpecError's constructor does not survive pickling."""

    spec_error: bool
    source: str
    message: str
    traceback: str


@dataclass
class _JobInterrupted:
    code: int


class ConfigJobError(Exception):
    """A config that failed in a job process (not bad input): its traceback is the job's."""

    def __init__(self, message: str, remote_traceback: str):
        super().__init__(message)
        self.remote_traceback = remote_traceback

    def __str__(self) -> str:
        return f"{self.args[0]}\n\nin the job process:\n{self.remote_traceback}"


def _job(config: Path, out: Path, workers: int | None, plugin_names: tuple = ()):
    from pfnav.runner import run_config
    from pfnav.spec.errors import SpecError

    started = time.perf_counter()
    try:
        if plugin_names:  # a spawned job: the --plugins of the command (PFNAV_PLUGINS is in its environment)
            from pfnav.plugins import enable, enabled

            enabled()
            enable(list(plugin_names), "--plugins")
        outcome = run_config(config, out=out, force=True, workers=workers, draw=False)
    except SpecError as exc:
        return _JobFailed(True, exc.source, exc.message, traceback.format_exc())
    except Exception as exc:  # noqa: BLE001 - re-raised in the parent, with this traceback
        return _JobFailed(False, str(config), f"{type(exc).__name__}: {exc}", traceback.format_exc())
    return outcome, time.perf_counter() - started


def _remote_job(config: Path, out: Path, workers: int | None, plugin_names: tuple):
    """:func:`_job` in a spawned process: the outcome goes back without its spec (a model class built at run
    time, from the registry, which pickle cannot name); the parent validates the config again. Ctrl-C or
    SIGTERM (the runner's exit 130/143, a sweep's journal kept) is reported back, as the run's own exit:
    the pool's worker loop, which would catch it, stays usable until the pool shuts down."""
    try:
        result = _job(config, out, workers, plugin_names)
    except KeyboardInterrupt:
        return _JobInterrupted(130)
    except SystemExit as done:  # the runner's RunInterrupted (130, 143)
        return _JobInterrupted(done.code if isinstance(done.code, int) else 1)
    if not isinstance(result, _JobFailed):
        result[0].spec = None
    return result


def _watch_parent(parent: int) -> None:
    """A job outlives no parent: killed, it leaves the pool's queue open in the jobs, which would wait on it."""
    import threading

    def watch():
        while os.getppid() == parent:
            time.sleep(1.0)
        os._exit(143)

    threading.Thread(target=watch, daemon=True, name="pfnav-parent-watch").start()


def _raise(failed: _JobFailed):
    from pfnav.spec.errors import SpecError

    if failed.spec_error:
        raise SpecError(failed.source, failed.message)
    raise ConfigJobError(f"{failed.source}: {failed.message}", failed.traceback)


def run_configs(files: list[Path], out: Path, workers: int | None, jobs: int, done) -> list:
    """Run every config into ``out``; ``done(number, total, outcome, seconds)`` as each one finishes.
    ``jobs`` 1: in this process, one after the other (compiled programs shared between configs); 0: one
    job per usable core, no more than there are configs, or 1 when a component was registered by code that
    a spawned job would not import (a script's or a test's own)."""
    from pfnav.spec.errors import SpecError

    outside = components_a_job_cannot_import() if jobs != 1 and len(files) > 1 else []
    if jobs == 0:
        jobs = 1 if outside else max(1, min(_cores(), len(files)))
    elif outside:
        raise SpecError("--jobs", f"{jobs} jobs cannot run {outside[0]}: a job process imports only pfnav and "
                        "the enabled plugins (--plugins, PFNAV_PLUGINS, entry points); use --jobs 1")
    if jobs <= 1 or len(files) <= 1:
        outcomes = []
        for number, config in enumerate(files, 1):
            result = _job(config, out, workers)
            if isinstance(result, _JobFailed):
                _raise(result)
            outcomes.append(result[0])
            done(number, len(files), *result)
        return outcomes
    import multiprocessing
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

    from pfnav.plugins import command_line_plugins
    from pfnav.runner import RunInterrupted
    from pfnav.spec.load import load_spec

    plugin_names = tuple(command_line_plugins())
    outcomes: list = [None] * len(files)
    pool = ProcessPoolExecutor(jobs, mp_context=multiprocessing.get_context("spawn"), initializer=_watch_parent,
                               initargs=(os.getpid(),))
    pending = {pool.submit(_remote_job, config, out, workers, plugin_names): k for k, config in enumerate(files)}
    try:
        number = 0
        while pending:
            finished, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in finished:
                k = pending.pop(future)
                result = future.result()
                if isinstance(result, _JobFailed):
                    _raise(result)
                if isinstance(result, _JobInterrupted):  # a job alone was signalled: the check stops too
                    raise RunInterrupted(result.code)
                number += 1
                outcomes[k] = result[0]
                outcomes[k].spec = load_spec(files[k])  # as the job read it (no overrides)
                done(number, len(files), *result)
    except BaseException:
        # Ctrl-C reached the jobs too (the terminal's process group): each ends its run as `pfnav run` would
        # (a single run's temp dir removed, a sweep's journal kept) and reports it; a job still running after
        # GRACE seconds (only this process was signalled) is terminated
        for future in pending:
            future.cancel()
        wait(pending, timeout=GRACE)
        for process in list((getattr(pool, "_processes", None) or {}).values()):
            if process.is_alive() and any(f.running() for f in pending):
                process.terminate()
        pool.shutdown(wait=True, cancel_futures=True)
        raise
    pool.shutdown()
    return outcomes
