"""The parameter sweeps of `softfinger sweep`, run through the closed-loop FMU with fmpy on a
Dask distributed cluster: process workers with one thread each, each worker instantiating the
FMU once and resetting it for every run.

    python -m softfinger_fmi.dask_sweep examples/sweeps/softness.toml --out target/sweep-dask \
        [--scheduler tcp://host:8786 | --workers 2]

Without --scheduler a LocalCluster is started (and stopped at the end); with it, that cluster is
used as it is. The sweep is expanded by `softfinger sweep --plan-only`, so grid order and
random samples are exactly the local engine's; the rows written to OUT/runs.csv are the same as
the local engine's runs.csv. A worker that dies mid-sweep loses no run: Dask runs its tasks
again elsewhere, and every run appears exactly once in the result file.
"""

import argparse
import csv
import os
import pathlib
import subprocess
import sys
import time

from dask.distributed import Client, LocalCluster, as_completed

from softfinger_fmi import fmu_runner, metrics, scenario

#: How often a run may be started again after its worker died.
RETRIES = 3


def plan(sweep_file, softfinger, directory):
    """The runs of a sweep file: (axes, [(run, [values...])]), from `softfinger --plan-only`."""
    completed = subprocess.run(
        [str(softfinger), "sweep", str(sweep_file), "--out", str(directory), "--plan-only"],
        capture_output=True,
        text=True,
    )
    if completed.returncode != 0:
        raise SystemExit(completed.stderr.strip() or f"{softfinger} failed")
    with open(pathlib.Path(directory) / "plan.csv", newline="") as handle:
        rows = list(csv.reader(handle))
    axes = rows[0][1:]
    return axes, [(int(row[0]), [float(v) for v in row[1:]]) for row in rows[1:]]


def base_scenario(sweep_file):
    """The sweep's base scenario (its path is relative to the sweep file) and the t_stop."""
    sweep = scenario.load(sweep_file)
    base = scenario.load(pathlib.Path(sweep_file).parent / sweep["base"])
    return base, sweep.get("t_stop", base["t_stop"])


def simulate(fmu_contents, start_values, t_stop, period, t_start, t_move):
    """One run on a worker: the FMU's outputs every period, reduced to the metrics."""
    fmu = fmu_runner.instance_for(fmu_contents)
    samples = fmu.run(start_values, t_stop, period)
    return metrics.compute(samples, t_start, t_move)


def run_sweep(client, fmu_path, sweep_file, softfinger, out, on_result=None):
    """Runs every run of the sweep on the cluster behind `client`; returns (axes, rows) with
    rows[i] = (run, values, metrics) in run order. `on_result(done, total)` follows progress."""
    axes, runs = plan(sweep_file, softfinger, out)
    base, t_stop = base_scenario(sweep_file)
    fingers = scenario.finger_count(base)
    contents = client.scatter(pathlib.Path(fmu_path).read_bytes(), broadcast=True)
    futures = {}
    for run, values in runs:
        start = scenario.start_values(base)
        for axis, value in zip(axes, values):
            scenario.apply_axis(start, axis, value, fingers)
        future = client.submit(
            simulate,
            contents,
            start,
            t_stop,
            start["T_c"],
            start["t_start"],
            start["t_move"],
            key=f"softfinger-run-{run}-{os.getpid()}-{time.monotonic_ns()}",
            retries=RETRIES,
            pure=False,
        )
        futures[future] = (run, values)
    results = {}
    for done, future in enumerate(as_completed(futures), start=1):
        run, values = futures[future]
        results[run] = (run, values, future.result())
        if on_result:
            on_result(done, len(futures))
    return axes, [results[run] for run, _ in runs]


def format_number(value):
    """As Rust's `{:?}` writes an f64, so that both engines' files can be compared as text."""
    if value is None:
        return ""
    text = repr(float(value))
    return text if "e" not in text else text.replace("e-0", "e-").replace("e+", "e")


def write_rows(path, axes, rows):
    """OUT/runs.csv, written to a temporary name and renamed: never half-written."""
    path = pathlib.Path(path)
    temporary = path.with_suffix(".partial")
    with open(temporary, "w", newline="") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(["run", *axes, *metrics.COLUMNS])
        for run, values, result in rows:
            writer.writerow(
                [run, *map(format_number, values), *(format_number(result[c]) for c in metrics.COLUMNS)]
            )
    os.replace(temporary, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep", type=pathlib.Path)
    parser.add_argument("--out", required=True, type=pathlib.Path)
    parser.add_argument("--fmu", type=pathlib.Path, default="target/fmu/SoftFingerManipulation.fmu")
    parser.add_argument("--softfinger", type=pathlib.Path, default="target/release/softfinger")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler")
    parser.add_argument("--workers", type=int, default=os.cpu_count(), help="local workers")
    arguments = parser.parse_args()
    for path, how in ((arguments.fmu, "cargo run --release -p fmu-build"),
                      (arguments.softfinger, "cargo build --release --bin softfinger")):
        if not path.is_file():
            sys.exit(f"error: {path} is missing: run `{how}` first")
    arguments.out.mkdir(parents=True, exist_ok=True)
    cluster = None
    if arguments.scheduler:
        client = Client(arguments.scheduler)
    else:
        cluster = LocalCluster(n_workers=arguments.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        start = time.monotonic()
        progress = lambda done, total: print(f"\r{done}/{total} runs", end="", file=sys.stderr)
        axes, rows = run_sweep(client, arguments.fmu, arguments.sweep, arguments.softfinger,
                               arguments.out, progress)
        seconds = time.monotonic() - start
        print(file=sys.stderr)
        write_rows(arguments.out / "runs.csv", axes, rows)
        print(arguments.out / "runs.csv")
        print(f"{len(rows)} runs in {seconds:.2f} s ({len(rows) / seconds:.0f} runs/s)")
    finally:
        client.close()
        if cluster:
            cluster.close()


if __name__ == "__main__":
    main()
