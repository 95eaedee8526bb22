"""Dask executor, imported only for --scheduler / --dask-local: chunks as tasks, results as they complete,
two retries for a chunk whose worker died, a window of chunks in flight."""

from __future__ import annotations

import itertools


def dask_map(tasks, scheduler: str | None = None, local: bool = True, workers: int = 2):
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError as exc:
        from rocketsim_cli.errors import OutputError

        raise OutputError("a dispersion on Dask needs dask.distributed: pip install "
                          f"'rocketsim-trajectory[distributed]' ({exc})") from None

    from rocketsim_cli.dispersion.run import run_chunk

    cluster = None
    if scheduler is None:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                               host="127.0.0.1")
        client = Client(cluster)
    else:
        client = Client(scheduler)
    try:
        # a window of chunks in flight, refilled as they complete: a million runs never sit in the client at once
        window = max(64, 4 * len(client.scheduler_info().get("workers", {})))
        tasks = iter(tasks)
        queue = as_completed()
        for t in itertools.islice(tasks, window):
            queue.add(client.submit(run_chunk, t, retries=2, pure=False))
        for fut in queue:
            res = fut.result()
            fut.release()
            nxt = next(tasks, None)
            if nxt is not None:
                queue.add(client.submit(run_chunk, nxt, retries=2, pure=False))
            yield res
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
