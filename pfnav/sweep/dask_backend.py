"""Dask backend for sweeps (optional extra ``pfnav[dask]``): the same chunks on a dask.distributed cluster."""

from __future__ import annotations

import os


def execute_dask(payloads, workers, run_chunk, on_done=None):
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise RuntimeError("the dask backend needs the optional extra: pip install 'pfnav[dask]'") from None
    address = os.environ.get("PFNAV_DASK_SCHEDULER")  # an existing cluster, else a local one
    if address:
        client = Client(address)
        cluster = None
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        futures = client.map(run_chunk, payloads, pure=False)
        for future in as_completed(futures):
            outcomes = future.result()
            if on_done:
                on_done(outcomes)
            yield from outcomes
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
