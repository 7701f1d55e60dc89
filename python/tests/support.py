"""Shared set-up of the `softfinger` package's tests (a module of its own, not a conftest.py:
tests/python's conftest is imported by name, and a second conftest module would shadow it): the core's CLI (built when missing) as the
reference, sweep files over the shipped scenarios, and the Dask clusters the engine runs on: a
LocalCluster, and the real `dask scheduler` and `dask worker` programs on loopback."""

import csv
import json
import os
import pathlib
import subprocess
import sys
import time

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
SCENARIOS = ROOT / "examples" / "scenarios"
FMU = TARGET / "fmu" / "SoftFingerManipulation.fmu"
#: The `dask` command-line program of the environment running the tests.
DASK = pathlib.Path(sys.executable).parent / "dask"


@pytest.fixture(scope="session")
def softfinger_cli():
    """The core's command-line program, built in release mode (quick when it is current)."""
    subprocess.run(["cargo", "build", "--quiet", "--release", "--bin", "softfinger"], cwd=ROOT,
                   check=True)
    return TARGET / "release" / "softfinger"


def write_sweep(directory, text):
    """A sweep file in `directory` whose `base = "BASE"` is case B."""
    path = directory / "sweep.toml"
    path.write_text(text.replace("BASE", str(SCENARIOS / "case-b.toml")))
    return path


def read_csv(path):
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def cli_sweep(softfinger_cli, sweep, out):
    """`softfinger sweep`'s runs.csv as bytes."""
    subprocess.run([str(softfinger_cli), "sweep", str(sweep), "--out", str(out)], check=True,
                   capture_output=True)
    return (out / "runs.csv").read_bytes()


@pytest.fixture(scope="module")
def local_cluster_client():
    """A client of a LocalCluster with two single-threaded worker processes."""
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:
        with Client(cluster) as client:
            yield client


class RealCluster:
    """`dask scheduler` and two `dask worker` processes (each one single-threaded worker under
    its nanny) on 127.0.0.1, as a cluster's machines would run them."""

    def __init__(self, directory):
        scheduler_file = directory / "scheduler.json"
        log = open(directory / "cluster.log", "w")
        self.processes = [subprocess.Popen(
            [str(DASK), "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
             "--scheduler-file", str(scheduler_file)], stdout=log, stderr=log)]
        deadline = time.monotonic() + 60
        while not scheduler_file.is_file() or not scheduler_file.read_text().strip():
            assert time.monotonic() < deadline, (directory / "cluster.log").read_text()
            assert self.processes[0].poll() is None, (directory / "cluster.log").read_text()
            time.sleep(0.1)
        self.address = json.loads(scheduler_file.read_text())["address"]
        assert self.address.startswith("tcp://127.0.0.1:"), self.address
        for _ in range(2):
            self.processes.append(subprocess.Popen(
                [str(DASK), "worker", self.address, "--host", "127.0.0.1", "--nthreads", "1",
                 "--nworkers", "1", "--no-dashboard", "--local-directory", str(directory)],
                stdout=log, stderr=log))

    def close(self):
        """Shuts the cluster down through its scheduler, then ends what is left of it."""
        from dask.distributed import Client

        try:
            with Client(self.address, timeout=10) as client:
                client.shutdown()
        except OSError:
            pass  # the scheduler is gone already; the processes are ended below
        for process in reversed(self.processes):
            try:
                process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                process.terminate()
        for process in reversed(self.processes):
            try:
                process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()


@pytest.fixture(scope="module")
def real_cluster(tmp_path_factory):
    """A running RealCluster whose two workers have joined; its scheduler's address."""
    from dask.distributed import Client

    cluster = RealCluster(tmp_path_factory.mktemp("cluster"))
    try:
        with Client(cluster.address) as client:
            client.wait_for_workers(2, timeout=60)
        yield cluster
    finally:
        cluster.close()
