"""python -m softfinger sweep SWEEP_FILE --out DIR [--engine local|dask|fmu]
[--workers N | --scheduler ADDR]: the parameter sweeps of `softfinger sweep` from Python.

Engines: `local` runs the sweep in this process on all cores through the extension; `dask`
(the default) runs chunks of runs through the extension on the workers of a Dask cluster: a
LocalCluster of --workers single-threaded processes, started and stopped here, or the running
cluster whose scheduler is at --scheduler (tcp://HOST:8786); `fmu` runs them through the
closed-loop FMU in fmpy on such a cluster, to check the FMU against the core. Writes
DIR/runs.csv with the same columns and rows as `softfinger sweep` (atomically), shows progress
on standard error, and prints the file and, last, `N runs in S s (R runs/s)` (the time of the
simulation, from the first chunk submitted to the last result). A sweep of a hand file runs
its runs in lanes, 4 at a time in every thread (the `local` and `dask` engines).
"""

import argparse
import os
import pathlib
import sys
import time

import softfinger


def arguments():
    parser = argparse.ArgumentParser(prog="python -m softfinger", description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    sweep = commands.add_parser("sweep", help="run a sweep file", description=__doc__)
    sweep.add_argument("sweep", type=pathlib.Path, help="the sweep file (TOML)")
    sweep.add_argument("--out", required=True, type=pathlib.Path, help="directory for runs.csv")
    sweep.add_argument("--engine", choices=("local", "dask", "fmu"), default="dask")
    where = sweep.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running Dask scheduler")
    where.add_argument("--workers", type=int, default=os.cpu_count(),
                       help="processes of the LocalCluster started when no --scheduler is given")
    sweep.add_argument("--chunk-size", type=int, help="runs per task instead of the adaptive size")
    sweep.add_argument("--fmu", type=pathlib.Path, default="target/fmu/SoftFingerManipulation.fmu",
                       help="the closed-loop FMU of --engine fmu")
    sweep.add_argument("--no-progress", action="store_true", help="no progress bar")
    return parser.parse_args()


def cluster_client(options):
    """(client, cluster or None): the scheduler's client, or a new LocalCluster's."""
    from dask.distributed import Client, LocalCluster

    if options.scheduler:
        return Client(options.scheduler), None
    cluster = LocalCluster(n_workers=options.workers, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    return Client(cluster), cluster


def simulate(options, plan):
    """(metrics of every run by the chosen engine, seconds the simulation took), with a
    progress bar; the time excludes starting or connecting to a cluster."""
    progress = not options.no_progress
    if options.engine == "local":
        start = time.monotonic()
        metrics = softfinger.sweep(plan, progress=progress).metrics
        return metrics, time.monotonic() - start
    from softfinger import dask_engine

    fmu_contents = options.fmu.read_bytes() if options.engine == "fmu" else None
    client, cluster = cluster_client(options)
    bar = softfinger.progress_bar(len(plan), progress)
    try:
        start = time.monotonic()
        metrics = dask_engine.run_sweep(client, plan, bar.update if bar else None, fmu_contents,
                                        options.chunk_size)
        return metrics, time.monotonic() - start
    finally:
        if bar is not None:
            bar.close()
        client.close()
        if cluster is not None:
            cluster.close()


def main():
    options = arguments()
    if options.engine == "fmu" and not options.fmu.is_file():
        sys.exit(f"error: {options.fmu} is missing: run `cargo run --release -p fmu-build` first")
    if options.chunk_size is not None and options.chunk_size < 1:
        sys.exit("error: --chunk-size must be at least 1")
    try:
        plan = softfinger.plan(options.sweep)
    except softfinger.SoftfingerError as error:
        sys.exit(f"error: {error}")
    if options.engine == "fmu" and plan.is_hand_sweep:
        sys.exit(f"error: {options.sweep} sweeps a hand file: the fmu engine runs scenario sweeps "
                 "through SoftFingerManipulation.fmu; use --engine local or dask")
    options.out.mkdir(parents=True, exist_ok=True)
    metrics, seconds = simulate(options, plan)
    path = options.out / "runs.csv"
    softfinger.SweepResult(plan, metrics).write_csv(path)
    print(path)
    print(f"{len(plan)} runs in {seconds:.2f} s ({len(plan) / seconds:.0f} runs/s)")


if __name__ == "__main__":
    main()
