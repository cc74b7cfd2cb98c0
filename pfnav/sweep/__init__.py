"""Parameter sweeps: expansion into points, batching into chunks, process/dask backends."""
