"""Dask backend for sweeps (optional extra ``pfnav[dask]``): the same chunks on a dask.distributed cluster.

``PFNAV_DASK_SCHEDULER=tcp://host:port`` uses an existing cluster; otherwise a LocalCluster of
``workers`` single-threaded processes is started (and a chunk whose worker dies is retried once, as on
the process pool). A chunk lost for good (``KilledWorker``) has its points recorded failed.
"""

from __future__ import annotations

import os


def execute_dask(payloads, workers, run_chunk):
    try:
        import dask
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise RuntimeError("the dask backend needs the optional extra: pip install 'pfnav[dask]'") from None
    from pfnav.sweep.engine import ChunkResult

    address = os.environ.get("PFNAV_DASK_SCHEDULER")  # an existing cluster, else a local one
    cluster = None
    with dask.config.set({"distributed.scheduler.allowed-failures": 1, "distributed.worker.daemon": False}):
        if address:
            client = Client(address, timeout="20s")
        else:
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
            client = Client(cluster)
        try:
            futures = client.map(run_chunk, payloads, pure=False)
            by_key = {future.key: payload for future, payload in zip(futures, payloads, strict=True)}
            for future in as_completed(futures):
                try:
                    yield future.result()
                except Exception as exc:  # KilledWorker: the chunk's worker died twice
                    yield ChunkResult.failed(by_key[future.key], f"dask: {type(exc).__name__}: {exc}")
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
