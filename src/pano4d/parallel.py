"""Dask clients for the per-frame work (``pano4d run --scheduler``, ``pano4d batch``).

Frames are independent given the reference, so they are plain Dask tasks
(:func:`pano4d.track.track` with ``client=``); nothing here schedules anything itself.
"""

from __future__ import annotations

import contextlib
import logging
import os
from collections.abc import Iterator

from pano4d.errors import InputError

#: Worker settings for tracking. Dask's nanny starts workers with ``MALLOC_TRIM_THRESHOLD_=65536``
#: (it returns freed memory to the system at once); matching a frame allocates and frees large
#: arrays all the time, and under that setting it ran much slower in a worker than in a plain
#: process (docs/design-notes.md, dask-malloc-trim). The statistical profiler, which samples
#: every thread's stack every 10 ms, cost a few per cent more. Both are off here; BLAS
#: and OpenMP stay at one thread per worker thread, as Dask sets them.
WORKER_CONFIG: dict = {
    "distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None,
    "distributed.nanny.pre-spawn-environ.OMP_NUM_THREADS": 1,
    "distributed.nanny.pre-spawn-environ.MKL_NUM_THREADS": 1,
    "distributed.nanny.pre-spawn-environ.OPENBLAS_NUM_THREADS": 1,
    "distributed.worker.profile.enabled": False,
}


def local_client(workers: int | None = None):
    """A ``distributed.Client`` on a new local cluster: ``workers`` processes (default: one per
    core) of one thread each. Close it with :func:`close_client`."""
    import dask
    from distributed import Client, LocalCluster

    n = workers or max(1, os.cpu_count() or 1)
    with dask.config.set(WORKER_CONFIG):
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                               silence_logs=logging.ERROR)
    return Client(cluster)


def connect(scheduler: str, workers: int | None = None):
    """A client for ``--scheduler``: ``"serial"`` -> ``None`` (in this process), ``"local"`` ->
    :func:`local_client`, else the address of a running ``distributed`` scheduler
    (``tcp://host:8786``), whose workers are its own.

    Raises
    ------
    InputError
        An unreachable scheduler, or ``workers`` given for an existing cluster.
    """
    if scheduler == "serial":
        return None
    if scheduler == "local":
        return local_client(workers)
    if workers is not None:
        raise InputError("--workers sizes a local cluster only (an existing cluster has its own workers)")
    from distributed import Client

    try:
        return Client(scheduler, timeout="10s")
    except (OSError, TimeoutError, ValueError) as exc:
        raise InputError(f"cannot reach the Dask scheduler {scheduler} ({type(exc).__name__})") from None


def close_client(client) -> None:
    """Close a client from :func:`connect` (and its local cluster, if it made one)."""
    if client is None:
        return
    cluster = getattr(client, "cluster", None)
    client.close()
    if cluster is not None:
        cluster.close()


@contextlib.contextmanager
def scheduler_client(scheduler: str, workers: int | None = None) -> Iterator:
    """:func:`connect` for the block, then :func:`close_client` (also on error)."""
    client = connect(scheduler, workers)
    try:
        yield client
    finally:
        close_client(client)
