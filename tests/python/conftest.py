"""Shared set-up of the Python tests: where the built FMUs are, the core's CLI (the reference),
its reference runs, and a scenario file's parameters (read by the core, through the `softfinger`
package) as the closed-loop FMU's start values (one vocabulary); for the `softfinger` package's
tests, sweep files over the shipped scenarios and the Dask clusters the engine runs on: a
LocalCluster, and the real `dask scheduler` and `dask worker` programs on loopback."""

import csv
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import softfinger

REPOSITORY = Path(__file__).resolve().parents[2]
SCENARIOS = REPOSITORY / "examples" / "scenarios"
UNITS = ["SoftFingerManipulation", "SoftFingerHand", "SoftFingerController", "TrapezoidalTrajectory"]


def target_directory() -> Path:
    """Cargo's target directory: CARGO_TARGET_DIR or <repository>/target."""
    configured = os.environ.get("CARGO_TARGET_DIR")
    return Path(configured).resolve() if configured else REPOSITORY / "target"


@pytest.fixture(scope="session")
def fmu_directory() -> Path:
    """The FMUs and the SSP, built (or brought up to date) once per session by fmu-build."""
    subprocess.run(["cargo", "run", "--quiet", "--release", "-p", "fmu-build"], cwd=REPOSITORY, check=True, stdout=subprocess.DEVNULL)
    directory = target_directory() / "fmu"
    missing = [unit for unit in UNITS if not (directory / f"{unit}.fmu").is_file()]
    assert not missing and (directory / "SoftFingerSystem.ssp").is_file(), f"fmu-build wrote no {missing or 'SoftFingerSystem.ssp'} into {directory}"
    return directory


HANDS = REPOSITORY / "examples" / "hands"
# Model-identifier prefix of each shipped hand file's units (CamelCase of its `name`).
SHIPPED_HANDS = {
    "kim-two-finger.toml": "KimTwoFinger",
    "planar-three-finger.toml": "PlanarThreeFinger",
    "spatial-three-finger.toml": "SpatialThreeFinger",
}
HAND_UNIT_KINDS = ["Hand", "Controller", "Task", "Manipulation"]


@pytest.fixture(scope="session")
def hand_fmu_directory(fmu_directory) -> Path:
    """The FMUs of every shipped hand file, written by `fmu-build --hand FILE`."""
    arguments = []
    for file in SHIPPED_HANDS:
        arguments += ["--hand", str(HANDS / file)]
    subprocess.run(["cargo", "run", "--quiet", "--release", "-p", "fmu-build", "--", *arguments], cwd=REPOSITORY, check=True, stdout=subprocess.DEVNULL)
    missing = [f"{prefix}{kind}" for prefix in SHIPPED_HANDS.values() for kind in HAND_UNIT_KINDS if not (fmu_directory / f"{prefix}{kind}.fmu").is_file()]
    assert not missing, f"fmu-build --hand wrote no {missing} into {fmu_directory}"
    return fmu_directory


@pytest.fixture(scope="session")
def softfinger_cli() -> Path:
    """The core's command-line program, built in release mode (quick when it is current)."""
    subprocess.run(["cargo", "build", "--quiet", "--release", "--bin", "softfinger"], cwd=REPOSITORY, check=True)
    return target_directory() / "release" / "softfinger"


def load_scenario(path: Path) -> dict:
    """The scenario as the core reads it (name, t_stop, parameters by vocabulary name, ...)."""
    return softfinger.scenario(path)


def start_values(scenario: dict) -> dict:
    """The SoftFingerManipulation start values for a scenario: the core's parameters, whose names
    are the FMU's (gamma_mode as the Integer the FMU declares)."""
    assert scenario["parameters"]["x_start"] == 0.0, "the FMU starts at x_o = 0"
    return {**scenario["parameters"], "gamma_mode": int(scenario["parameters"]["gamma_mode"])}


def core_run(binary: Path, scenario: Path, directory: Path) -> dict:
    """The core's per-sample output for a scenario, column name -> array."""
    output = directory / f"{scenario.stem}.csv"
    subprocess.run([str(binary), "run", str(scenario), "--csv", str(output)], check=True, capture_output=True)
    with open(output, newline="") as file:
        rows = list(csv.reader(file))
    header, body = rows[0], np.array(rows[1:], dtype=float)
    return {name: body[:, column] for column, name in enumerate(header)}


# The `softfinger` package's tests.

#: The closed-loop FMU that the Dask engine's FMU runs simulate.
FMU = target_directory() / "fmu" / "SoftFingerManipulation.fmu"
#: The `dask` command-line program of the environment running the tests.
DASK = Path(sys.executable).parent / "dask"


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
