"""A small process pool that knows which chunk each worker holds.

- A worker that dies (``kill -9``, the OOM killer) loses only its chunk: the chunk is retried once in a
  fresh worker, then its points are recorded failed with the reason; the other chunks go on.
- Workers die with the parent: on Linux ``prctl(PR_SET_PDEATHSIG, SIGKILL)``; elsewhere a thread in the
  worker watches the parent's pid. Workers ignore SIGINT (the parent decides), and the parent kills them
  when it stops for any reason (Ctrl-C, SIGTERM, an error), so no orphan is left.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import signal
import sys
import threading
import time
from collections import deque
from multiprocessing.connection import wait

RETRIES = 1  # a chunk whose worker died is tried once more in a fresh worker
FORK = sys.platform.startswith("linux")  # workers are forked (a copy of the parent), else spawned


def _die_with_parent(parent: int) -> None:
    if sys.platform.startswith("linux"):
        with contextlib.suppress(Exception):
            import ctypes

            libc = ctypes.CDLL("libc.so.6", use_errno=True)
            libc.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    if os.getppid() != parent:  # the parent died before prctl took effect
        os._exit(1)

    def watch():
        while True:
            if os.getppid() != parent:
                os._exit(1)
            time.sleep(0.5)

    threading.Thread(target=watch, daemon=True).start()


def _worker(connection, parent: int, run_chunk) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    _die_with_parent(parent or os.getppid())
    while True:
        try:
            payload = connection.recv()
        except EOFError:
            return
        if payload is None:
            return
        connection.send(run_chunk(payload))


class _Worker:
    def __init__(self, context, run_chunk):
        self.connection, child = context.Pipe()
        # a forked worker watches this process; one from a fork server watches the server (its parent, which
        # exits when this process does)
        parent = os.getpid() if context.get_start_method() == "fork" else 0
        self.process = context.Process(target=_worker, args=(child, parent, run_chunk), daemon=True)
        self.process.start()
        child.close()
        self.chunk = None  # position in payloads of the chunk it holds

    def kill(self) -> None:
        with contextlib.suppress(Exception):
            self.process.kill()
        with contextlib.suppress(Exception):
            self.process.join(timeout=1.0)
        with contextlib.suppress(Exception):
            self.connection.close()


def _quietly(work) -> None:
    """Idle-time work is an optimisation only: its failure must not stop the sweep."""
    with contextlib.suppress(Exception):
        work()


# What a worker started from the fork server needs for ``run_chunk`` (imported once, in the server).
PRELOAD = ["numpy", "pfnav.sweep.engine", "pfnav.spec.model", "pfnav.sim.batch", "pfnav.sim.simulate",
           "pfnav.sim.system", "pfnav.analysis.metrics"]


def _context():
    """Workers are forked from this process (a copy: cheapest), unless it runs a jax backend, whose threads
    make a fork unsafe (a compiled single run before a sweep, in ``pfnav check``): then from a fork server
    started clean, with pfnav preloaded. Elsewhere than Linux, spawned."""
    if not FORK:
        return mp.get_context("spawn")
    from pfnav.arrays import jax_started

    if not jax_started():
        return mp.get_context("fork")
    context = mp.get_context("forkserver")
    context.set_forkserver_preload(PRELOAD)
    return context


def run_pool(payloads, workers: int, run_chunk, failed_result, idle_work=None):
    """Yield ``run_chunk(payload)`` for every payload (as they finish) on ``workers`` processes.

    A worker whose result arrives is given its next chunk before the result is handed on, so no worker
    waits while the caller writes (sweep.csv, the journal's fsync). ``idle_work`` (a callable) runs in a
    thread once the first workers are forked; a later fork (a retry) waits for it, so that no worker is
    forked while another thread of this process may hold a lock (an import's)."""
    context = _context()
    pending = deque(range(len(payloads)))
    deaths = [0] * len(payloads)
    pool: list[_Worker] = []
    background: threading.Thread | None = None

    def dispatch() -> None:
        """Start workers (up to ``workers``) and give every idle one the next pending chunk."""
        while pending and len(pool) < workers:
            if background is not None:
                background.join()
            pool.append(_Worker(context, run_chunk))
        for worker in list(pool):
            if worker.chunk is None and pending:
                chunk = pending.popleft()
                try:
                    worker.connection.send(payloads[chunk])
                    worker.chunk = chunk
                except OSError:  # died while idle: not the chunk's fault
                    pending.appendleft(chunk)
                    worker.kill()
                    pool.remove(worker)

    try:
        while pending or any(w.chunk is not None for w in pool):
            dispatch()
            if idle_work is not None and background is None:
                background = threading.Thread(target=_quietly, args=(idle_work,), name="pfnav-idle-work", daemon=True)
                background.start()
            busy = [w for w in pool if w.chunk is not None]
            ready = set(wait([w.connection for w in busy] + [w.process.sentinel for w in busy]))
            finished = []
            for worker in busy:
                if worker.connection not in ready and worker.process.sentinel not in ready:
                    continue
                result = None
                try:
                    if worker.connection.poll():
                        result = worker.connection.recv()
                except (EOFError, OSError):
                    result = None
                if result is not None:
                    worker.chunk = None
                    finished.append(result)
                    continue
                if worker.process.is_alive() and worker.process.sentinel not in ready:
                    continue
                chunk, worker.chunk = worker.chunk, None
                worker.process.join(timeout=2.0)  # reap it, for its exit code
                code = worker.process.exitcode
                worker.kill()
                pool.remove(worker)
                deaths[chunk] += 1
                if deaths[chunk] <= RETRIES:
                    pending.appendleft(chunk)
                else:
                    reason = f"signal {-code}" if code is not None and code < 0 else f"exit code {code}"
                    finished.append(failed_result(payloads[chunk],
                                                  f"worker died twice on this chunk ({reason}; e.g. out of memory)"))
            dispatch()  # the workers that just finished compute on while the caller handles their results
            yield from finished
        for worker in pool:
            with contextlib.suppress(Exception):
                worker.connection.send(None)
    finally:
        for worker in pool:
            worker.kill()
