"""Sweeps on a Dask distributed cluster: the plan is cut into chunks of consecutive runs
(:func:`softfinger.chunk_size`), each chunk is one task, and a worker runs its chunk in the
core through the extension (``Plan.simulate(parallel=False)``, without the GIL), so a worker
runs at the core's speed. The FMU engine runs the chunks through the closed-loop FMU in fmpy
instead, to check the FMU against the core.

A task whose worker dies is run again by the scheduler on another worker, and every chunk's
result lands in its own rows, so a killed worker loses no run and duplicates none. Chunks
carry their base scenario's text, so the workers need none of the files; they need the
``softfinger`` package (and fmpy for the FMU engine) installed.
"""

import numpy
from dask.distributed import as_completed

import softfinger

#: How often a chunk may be started again after it raised (a worker's death is counted by the
#: scheduler's own `distributed.scheduler.allowed-failures`, 3 by default).
RETRIES = 3


def simulate_chunk(chunk):
    """One task on a worker: the chunk's runs in the core in the worker's thread (a hand
    sweep's 4 at a time, in lanes)."""
    return chunk.simulate(parallel=False)


def worker_count(client):
    """The cluster's threads (at least 1): how many chunks run at once."""
    return max(1, sum(client.nthreads().values()))


def run_sweep(client, plan, on_progress=None, fmu_contents=None, chunk_size=None):
    """Runs every run of `plan` on the cluster behind `client` and returns the metrics, one row
    per run in run order (as `Plan.simulate`). With `fmu_contents` (the bytes of
    SoftFingerManipulation.fmu) the runs go through the FMU. `on_progress(runs)` is called with
    the number of runs of every chunk that finished."""
    size = chunk_size or softfinger.chunk_size(plan, worker_count(client))
    function, extra = (simulate_chunk, ())
    if fmu_contents is not None:
        from softfinger import fmu

        function, extra = fmu.simulate_chunk, (client.scatter(fmu_contents, broadcast=True),)
    futures = {}
    for chunk in softfinger.chunks(plan, size):
        future = client.submit(function, *extra, chunk, retries=RETRIES, pure=False)
        futures[future] = chunk.first_run
    metrics = numpy.empty((len(plan), len(plan.metric_columns)))
    for future in as_completed(futures):
        rows = future.result()
        start = futures[future]
        metrics[start : start + len(rows)] = rows
        if on_progress:
            on_progress(len(rows))
    return metrics
