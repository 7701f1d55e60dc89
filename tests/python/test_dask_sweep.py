"""The Dask engine against the local Rust engine: the native engine's runs.csv is byte-identical
to `softfinger sweep`'s on a LocalCluster and on a real cluster (the `dask scheduler` and
`dask worker` programs on loopback), also when a worker is killed mid-sweep; the FMU engine's
rows equal the core's run by run to round-off (the FMU checked against the core)."""

import os
import re
import signal
import subprocess
import sys

import numpy
import pytest
from dask.distributed import Client

import softfinger
from conftest import FMU, REPOSITORY, cli_sweep, read_csv, write_sweep
from softfinger import dask_engine

GRID = ('base = "BASE"\n[grid]\nK = [250.0, 425.0, 500.0, 2500.0]\nB = [0.0, 10.0]\n'
        'gamma_mode = ["none", "model"]\n')
RANDOM = ('base = "BASE"\n[random]\nsamples = 6\nseed = 11\n[random.axes]\n'
          '"K[1]" = { uniform = [400.0, 900.0] }\nKv = { log_uniform = [0.01, 1.0] }\n')
#: 2,000 runs in chunks of 25: long enough to kill a worker while most chunks are still to run.
LONG = ('base = "BASE"\n[grid]\nK = { from = 300.0, to = 2500.0, count = 500 }\nB = [0.0, 10.0]\n'
        'gamma_mode = ["none", "model"]\n')

needs_fmu = pytest.mark.skipif(not FMU.is_file(),
                               reason=f"build {FMU} first (cargo run --release -p fmu-build)")


def engine_csv(client, sweep, **options):
    plan = softfinger.plan(sweep)
    return plan.csv(dask_engine.run_sweep(client, plan, **options))


def command(sweep, out, *options):
    """`python -m softfinger sweep` as a user runs it: (runs.csv bytes, its last line)."""
    completed = subprocess.run([sys.executable, "-m", "softfinger", "sweep", str(sweep), "--out",
                                str(out), "--no-progress", *options], check=True,
                               capture_output=True, text=True, cwd=REPOSITORY)
    return (out / "runs.csv").read_bytes(), completed.stdout.strip().splitlines()[-1]


def killer(client, after_chunks):
    """(pid of one of the cluster's worker processes, the runs of every finished chunk, a
    progress callback that SIGKILLs that worker when `after_chunks` chunks have finished)."""
    victim = sorted(client.run(os.getpid).values())[0]
    done = []

    def kill_once(runs):
        done.append(runs)
        if len(done) == after_chunks:
            os.kill(victim, signal.SIGKILL)

    return victim, done, kill_once


def test_native_rows_on_a_local_cluster_equal_the_local_engine(local_cluster_client,
                                                               softfinger_cli, tmp_path):
    for text in (GRID, RANDOM):
        sweep = write_sweep(tmp_path, text)
        expected = cli_sweep(softfinger_cli, sweep, tmp_path / "cli")
        assert engine_csv(local_cluster_client, sweep) == expected
        assert engine_csv(local_cluster_client, sweep, chunk_size=5) == expected


def test_the_command_on_a_local_cluster_and_in_process(softfinger_cli, tmp_path):
    sweep = write_sweep(tmp_path, GRID)
    expected = cli_sweep(softfinger_cli, sweep, tmp_path / "cli")
    for engine, options in (("local", ()), ("dask", ("--workers", "2"))):
        rows, last = command(sweep, tmp_path / engine, "--engine", engine, *options)
        assert rows == expected, engine
        assert re.fullmatch(r"16 runs in \d+\.\d\d s \(\d+ runs/s\)", last), last


def test_the_command_on_a_real_cluster_equals_the_local_engine(real_cluster, softfinger_cli,
                                                               tmp_path):
    sweep = write_sweep(tmp_path, LONG)
    expected = cli_sweep(softfinger_cli, sweep, tmp_path / "cli")
    rows, last = command(sweep, tmp_path / "dask", "--scheduler", real_cluster.address)
    assert rows == expected
    assert last.startswith("2000 runs in "), last


def test_a_worker_killed_mid_sweep_loses_no_run(real_cluster, softfinger_cli, tmp_path):
    sweep = write_sweep(tmp_path, LONG)
    expected = cli_sweep(softfinger_cli, sweep, tmp_path / "cli")
    plan = softfinger.plan(sweep)
    with Client(real_cluster.address) as client:
        client.wait_for_workers(2, timeout=60)
        victim, done, kill_once = killer(client, after_chunks=2)
        metrics = dask_engine.run_sweep(client, plan, kill_once, chunk_size=25)
        assert len(done) == 80, "every chunk reports exactly once"
        assert victim not in client.run(os.getpid).values(), "the victim was killed"
    assert plan.csv(metrics) == expected


@needs_fmu
def test_fmu_rows_equal_the_core_run_by_run(local_cluster_client, softfinger_cli, tmp_path):
    for text in (GRID, RANDOM):
        sweep = write_sweep(tmp_path, text)
        cli_sweep(softfinger_cli, sweep, tmp_path / "cli")
        local = read_csv(tmp_path / "cli" / "runs.csv")
        plan = softfinger.plan(sweep)
        metrics = dask_engine.run_sweep(local_cluster_client, plan, fmu_contents=FMU.read_bytes())
        softfinger.SweepResult(plan, metrics).write_csv(tmp_path / "fmu.csv")
        assert_same_rows(local, read_csv(tmp_path / "fmu.csv"))


@needs_fmu
def test_the_fmu_engine_loses_no_run_when_a_worker_is_killed(softfinger_cli, tmp_path):
    from dask.distributed import LocalCluster

    sweep = write_sweep(tmp_path, 'base = "BASE"\n[grid]\nK = { from = 300.0, to = 2500.0, '
                                  'count = 30 }\ngamma_mode = ["none", "model"]\n')
    cli_sweep(softfinger_cli, sweep, tmp_path / "cli")
    plan = softfinger.plan(sweep)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        _, done, kill_once = killer(client, after_chunks=3)
        metrics = dask_engine.run_sweep(client, plan, kill_once, FMU.read_bytes(), chunk_size=2)
        assert sum(done) == 60 and len(done) == 30
    softfinger.SweepResult(plan, metrics).write_csv(tmp_path / "fmu.csv")
    assert_same_rows(read_csv(tmp_path / "cli" / "runs.csv"), read_csv(tmp_path / "fmu.csv"))


def assert_same_rows(local, remote):
    """Equal to 1e-12 (relative for large values): the FMU's outputs pass through fmpy."""
    assert len(local) == len(remote)
    for ours, theirs in zip(local, remote):
        assert ours.keys() == theirs.keys()
        for column, value in ours.items():
            if value == "":
                assert theirs[column] == "", column
            else:
                expected = float(value)
                assert abs(float(theirs[column]) - expected) <= 1e-12 * max(1.0, abs(expected)), (
                    ours["run"], column, value, theirs[column])


def test_chunks_adapt_to_the_sweep_and_the_cluster():
    plan = softfinger.plan({"base": str(REPOSITORY / "examples" / "scenarios" / "case-b.toml"),
                            "grid": {"K": {"from": 300.0, "to": 2500.0, "count": 20000}}})
    assert plan.periods_per_run == 800
    assert softfinger.chunk_size(plan, 2) == 1250  # 8 chunks per worker, 1e6 periods at most
    assert softfinger.chunk_size(plan, 64) == 40  # many workers: smaller chunks
    assert softfinger.chunk_size(plan.chunk(0, 5), 2) == 1
    longer = softfinger.plan({"base": str(REPOSITORY / "examples" / "scenarios" / "case-b.toml"),
                              "t_stop": 16.0, "grid": {"K": {"from": 300.0, "to": 2500.0,
                                                            "count": 20000}}})
    assert softfinger.chunk_size(longer, 2) == 125  # ten times longer runs, ten times fewer
    assert numpy.array_equal(numpy.concatenate([c.runs for c in softfinger.chunks(plan, 1250)]),
                             plan.runs)


#: A hand sweep of 8 runs of 0.2 s of the spatial grasp; the delayed mode's runs diverge at
#: 0.15-0.19 s, in the middle of every chunk of 3 and of the lanes.
HAND = ('base = "BASE"\nt_stop = 0.2\n[grid]\n"fingers[*].fingertip.friction" = [0.3, 0.8]\n'
        '"controller.gamma_mode" = ["model", "delayed"]\n'
        '"controller.internal_force" = [2.0, 6.0]\n')


def test_a_hand_sweep_in_lanes_equals_the_cli_in_process_and_on_a_local_cluster(
        local_cluster_client, softfinger_cli, tmp_path):
    import pickle

    hand = REPOSITORY / "examples" / "hands" / "spatial-three-finger.toml"
    sweep = tmp_path / "hand-sweep.toml"
    sweep.write_text(HAND.replace("BASE", str(hand)))
    expected = cli_sweep(softfinger_cli, sweep, tmp_path / "cli")
    plan = softfinger.plan(sweep)
    assert plan.is_hand_sweep and plan.periods_per_run == 100
    # Chunks that fill the lanes: 4 runs per thread (one chunk of 8 on 2 cores in process).
    assert softfinger.chunk_size(plan, 2) == 4
    assert softfinger.chunk_size(plan, 2, threads_per_chunk=2) == 8
    table = softfinger.sweep(plan)
    assert table.names == list(read_csv(tmp_path / "cli" / "runs.csv")[0])
    assert table["diverged"].tolist() == [0, 0, 1, 1] * 2
    table.write_csv(tmp_path / "runs.csv")
    assert (tmp_path / "runs.csv").read_bytes() == expected
    for index, row in enumerate(read_csv(tmp_path / "cli" / "runs.csv")):
        for name, text in row.items():
            value = table[name][index]
            assert (numpy.isnan(value) if text == "" else value == float(text)), (index, name)
    # A chunk pickles with its hand file's text and runs in lanes in the calling thread.
    chunk = pickle.loads(pickle.dumps(plan.chunk(1, 6)))
    assert chunk.is_hand_sweep and chunk.first_run == 1
    for lanes in (1, 2, 8):
        rows = chunk.simulate(parallel=False, lanes=lanes)
        assert numpy.array_equal(rows, table.metrics[1:6], equal_nan=True), lanes
    with pytest.raises(ValueError, match="3 lanes: use 1, 2, 4 or 8"):
        chunk.simulate(lanes=3)
    assert engine_csv(local_cluster_client, sweep, chunk_size=3) == expected
