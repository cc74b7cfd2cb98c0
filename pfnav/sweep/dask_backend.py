"""Dask backend for sweeps (optional extra ``pfnav[dask]``): the same chunks on a dask.distributed cluster.

``PFNAV_DASK_SCHEDULER=tcp://host:port`` uses an existing cluster; otherwise a LocalCluster of
``workers`` single-threaded processes is started (and a chunk whose worker dies is retried once, as on
the process pool). A chunk lost for good (``KilledWorker``) has its points recorded failed.

Start-up is the backend's cost over the process pool, so a :class:`DaskSession` boots the cluster in a
background thread while the parent plans the sweep, its workers are forked from a forkserver that has
imported distributed, numpy and pfnav's simulation modules once (not spawned: each spawned worker would
import them, and re-run the ``pfnav`` script, itself), and the local cluster runs lean: no statistical
profiler, work stealing or memory manager in the workers, no compression on the loopback.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import threading

# What every worker needs for ``run_chunk`` (imported once, in the forkserver the workers fork from).
PRELOAD = ["distributed", "numpy", "pfnav.sweep.engine", "pfnav.spec.model", "pfnav.sim.batch", "pfnav.sim.simulate",
           "pfnav.sim.system", "pfnav.analysis.metrics"]


def _import_dask():
    try:
        import dask
        from dask.distributed import Client, LocalCluster
    except ImportError:
        raise RuntimeError("the dask backend needs the optional extra: pip install 'pfnav[dask]'") from None
    return dask, Client, LocalCluster


class DaskSession:
    """A dask client (and the LocalCluster it owns), started in a background thread (imports included);
    :meth:`client` waits for it, :meth:`close` stops it (whether or not it was used)."""

    def __init__(self, workers: int):
        self.address = os.environ.get("PFNAV_DASK_SCHEDULER")  # an existing cluster, else a local one
        self._client = self._cluster = self._config = self._error = None
        self._closed = False
        self._thread = threading.Thread(target=self._start, args=(workers,), name="pfnav-dask-start", daemon=True)
        self._thread.start()

    def _start(self, workers: int) -> None:
        try:
            forkserver = not self.address and "forkserver" in mp.get_all_start_methods()
            if forkserver:  # boots (importing PRELOAD) while this thread imports distributed
                from multiprocessing import forkserver as server

                server.set_forkserver_preload(PRELOAD)
                server.ensure_running()
            dask, Client, LocalCluster = _import_dask()
            # One task per worker thread at a time (worker-saturation 1.0), so a worker's death is charged to
            # the chunk it was running only; that chunk is then retried once (allowed-failures 1).
            settings = {"distributed.scheduler.allowed-failures": 1, "distributed.scheduler.worker-saturation": 1.0}
            if not self.address:
                settings.update({"distributed.worker.profile.enabled": False,
                                 "distributed.scheduler.work-stealing": False, "distributed.comm.compression": False})
            if forkserver:
                settings["distributed.worker.multiprocessing-method"] = "forkserver"
            self._config = dask.config.set(settings)  # global (not per thread), held until close()
            self._config.__enter__()
            if self.address:
                self._client = Client(self.address, timeout="20s")
                return
            self._cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                         dashboard_address=None, memory_limit=0)
            self._client = Client(self._cluster)
        except BaseException as exc:  # raised in the caller's thread by client()
            self._error = exc

    def client(self):
        self._thread.join()
        if self._error is not None:
            raise self._error
        return self._client

    def close(self) -> None:
        """Stop the client and the cluster it owns (once; later calls do nothing)."""
        self._thread.join()
        if self._closed:
            return
        self._closed = True
        try:
            for part in (self._client, self._cluster):
                if part is not None:
                    with contextlib.suppress(Exception):
                        part.close()
        finally:
            if self._config is not None:
                self._config.__exit__(None, None, None)


def execute_dask(payloads, workers, run_chunk, session: DaskSession | None = None, idle_work=None):
    """Yield ``run_chunk(payload)`` for every payload (as they finish) on the session's cluster (a session
    of its own, closed at the end, when none is given); ``idle_work`` runs in a thread meanwhile."""
    from dask.distributed import as_completed

    from pfnav.sweep.engine import ChunkResult
    from pfnav.sweep.pool import _quietly

    own = session is None
    session = session or DaskSession(workers)
    try:
        client = session.client()
        futures = client.map(run_chunk, payloads, pure=False)
        if idle_work is not None:
            threading.Thread(target=_quietly, args=(idle_work,), name="pfnav-idle-work", daemon=True).start()
        by_key = {future.key: payload for future, payload in zip(futures, payloads, strict=True)}
        for future in as_completed(futures):
            try:
                yield future.result()
            except Exception as exc:  # KilledWorker: the chunk's worker died twice
                yield ChunkResult.failed(by_key[future.key], f"dask: {type(exc).__name__}: {exc}")
    finally:
        if own:
            session.close()
