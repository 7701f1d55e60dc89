"""The Dask engine against the local Rust engine, run by run, and a worker killed mid-sweep.

Needs the built FMU (target/fmu) and CLI (target/release/softfinger): scripts/test builds both.
"""

import csv
import os
import pathlib
import signal
import subprocess

import pytest
from dask.distributed import Client, LocalCluster

from softfinger_fmi import dask_sweep

ROOT = pathlib.Path(__file__).resolve().parents[2]
TARGET = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
FMU = TARGET / "fmu" / "SoftFingerManipulation.fmu"
SOFTFINGER = TARGET / "release" / "softfinger"

pytestmark = pytest.mark.skipif(
    not (FMU.is_file() and SOFTFINGER.is_file()),
    reason=f"build {FMU} (cargo run --release -p fmu-build) and {SOFTFINGER} first",
)


def write_sweep(directory, text):
    path = directory / "sweep.toml"
    path.write_text(text.replace("BASE", str(ROOT / "examples" / "scenarios" / "case-b.toml")))
    return path


def local_rows(sweep, out):
    subprocess.run([str(SOFTFINGER), "sweep", str(sweep), "--out", str(out)], check=True,
                   capture_output=True)
    with open(out / "runs.csv", newline="") as handle:
        return list(csv.DictReader(handle))


def written_rows(directory, axes, rows):
    """The Dask engine's rows as its result file holds them."""
    path = directory / "dask" / "runs.csv"
    dask_sweep.write_rows(path, axes, rows)
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def dask_rows(client, sweep, directory):
    axes, rows = dask_sweep.run_sweep(client, FMU, sweep, SOFTFINGER, directory / "dask")
    return written_rows(directory, axes, rows)


@pytest.fixture(scope="module")
def client():
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:
        with Client(cluster) as client:
            yield client


def assert_same_rows(local, remote):
    assert len(local) == len(remote)
    for ours, theirs in zip(local, remote):
        assert ours.keys() == theirs.keys()
        for column, value in ours.items():
            if value == "":
                assert theirs[column] == "", column
            else:
                # Lengths in m, torques in N m: equal to 1e-12 (relative for large values).
                expected = float(value)
                assert abs(float(theirs[column]) - expected) <= 1e-12 * max(1.0, abs(expected)), (
                    ours["run"], column, value, theirs[column])


def test_dask_rows_equal_the_local_engine_run_by_run(client, tmp_path):
    sweep = write_sweep(
        tmp_path,
        'base = "BASE"\n[grid]\nK = [250.0, 425.0, 500.0, 2500.0]\nB = [0.0, 10.0]\n'
        'gamma_mode = ["none", "model"]\n',
    )
    assert_same_rows(local_rows(sweep, tmp_path / "local"), dask_rows(client, sweep, tmp_path))


def test_random_sweeps_use_the_local_engines_samples(client, tmp_path):
    sweep = write_sweep(
        tmp_path,
        'base = "BASE"\n[random]\nsamples = 6\nseed = 11\n[random.axes]\n'
        '"K[1]" = { uniform = [400.0, 900.0] }\nKv = { log_uniform = [0.01, 1.0] }\n',
    )
    assert_same_rows(local_rows(sweep, tmp_path / "local"), dask_rows(client, sweep, tmp_path))


def test_a_worker_killed_mid_sweep_loses_no_run(tmp_path):
    sweep = write_sweep(
        tmp_path,
        'base = "BASE"\n[grid]\nK = { from = 300.0, to = 2500.0, count = 30 }\n'
        'gamma_mode = ["none", "model"]\n',
    )
    local = local_rows(sweep, tmp_path / "local")
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster:
        with Client(cluster) as client:
            pids = client.run(os.getpid)
            victim = sorted(pids.values())[0]
            killed = []

            def kill_once(done, total):
                if done == 10 and not killed:
                    os.kill(victim, signal.SIGKILL)
                    killed.append(victim)

            axes, rows = dask_sweep.run_sweep(client, FMU, sweep, SOFTFINGER, tmp_path / "dask",
                                              kill_once)
            assert killed, "the sweep finished before a worker could be killed"
    remote = written_rows(tmp_path, axes, rows)
    assert [row["run"] for row in remote] == [str(run) for run in range(60)]
    assert_same_rows(local, remote)
