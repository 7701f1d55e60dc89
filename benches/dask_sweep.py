"""Benchmark of the sweep engines on the paper's softness study scaled to RUNS runs (K from 200
to 2500 N/m in RUNS / 4 steps, B in {0, 10}, gamma none or model), all in the same run:

  1. `softfinger sweep` (the Rust CLI: rayon on every core),
  2. `python -m softfinger sweep --engine local` (the extension in one process, every core),
  3. `python -m softfinger sweep --engine dask --workers 2` (a LocalCluster of two
     single-threaded worker processes running chunks through the extension).

Each engine prints its own simulation time (without loading the sweep or starting the
cluster); the engines take turns in every repeat so that they share the machine's load, and
the medians are compared with the Rust engine's. Every engine's runs.csv must be byte-identical
to the Rust engine's. Needs target/release/softfinger and the `softfinger` package
(scripts/python-env):

    cargo build --release --bin softfinger
    .venv/bin/python benches/dask_sweep.py [--runs 20000] [--repeats 3]
"""

import argparse
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
CLI = ROOT / "target" / "release" / "softfinger"
#: What the issue asks of the Dask engine with two local workers.
REQUIRED_RUNS_PER_SECOND = 1500
REQUIRED_RATIO = 0.5


def sweep_file(directory, runs):
    """The softness study with RUNS / 4 stiffness values."""
    text = (ROOT / "examples" / "sweeps" / "softness.toml").read_text()
    text = text.replace('"../scenarios/case-b.toml"', f'"{ROOT / "examples" / "scenarios" / "case-b.toml"}"')
    text, replaced = re.subn(r"count = \d+", f"count = {runs // 4}", text)
    assert replaced == 1, "examples/sweeps/softness.toml has one K range"
    path = directory / "softness-scaled.toml"
    path.write_text(text)
    return path


def measure(command):
    """Runs an engine's command; (runs, seconds) from its last line `N runs in S s (R runs/s)`."""
    completed = subprocess.run(command, capture_output=True, text=True, cwd=ROOT)
    if completed.returncode != 0:
        sys.exit(f"{' '.join(map(str, command))} failed:\n{completed.stderr}")
    last = completed.stdout.strip().splitlines()[-1]
    found = re.fullmatch(r"(\d+) runs in ([\d.]+) s \(\d+ runs/s\)", last)
    if not found:
        sys.exit(f"unexpected last line {last!r} of {' '.join(map(str, command))}")
    return int(found[1]), float(found[2])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=20_000)
    parser.add_argument("--repeats", type=int, default=3)
    options = parser.parse_args()
    if not CLI.is_file():
        sys.exit(f"{CLI} is missing: cargo build --release --bin softfinger")
    with tempfile.TemporaryDirectory(prefix="softfinger-bench-") as scratch:
        scratch = pathlib.Path(scratch)
        sweep = sweep_file(scratch, options.runs)
        python = [sys.executable, "-m", "softfinger", "sweep", str(sweep), "--no-progress"]
        engines = {
            "softfinger sweep (Rust, rayon, all cores)": [str(CLI), "sweep", str(sweep)],
            "python -m softfinger --engine local": [*python, "--engine", "local"],
            "python -m softfinger --engine dask --workers 2": [*python, "--engine", "dask",
                                                               "--workers", "2"],
        }
        seconds = {name: [] for name in engines}
        for repeat in range(options.repeats):
            for index, (name, command) in enumerate(engines.items()):
                out = scratch / f"engine-{index}"
                runs, elapsed = measure([*command, "--out", str(out)])
                assert runs == options.runs, (name, runs)
                seconds[name].append(elapsed)
                print(f"repeat {repeat + 1}: {name}: {runs / elapsed:.0f} runs/s", file=sys.stderr)
            reference = (scratch / "engine-0" / "runs.csv").read_bytes()
            for index in range(1, len(engines)):
                assert (scratch / f"engine-{index}" / "runs.csv").read_bytes() == reference, (
                    f"{list(engines)[index]}: runs.csv differs from the Rust engine's")
    rates = {name: options.runs / statistics.median(values) for name, values in seconds.items()}
    rust = rates[next(iter(engines))]
    print(f"{options.runs} runs of the softness study, median of {options.repeats} repeats; "
          "every runs.csv byte-identical to the Rust engine's\n")
    print("| engine | median time (s) | runs/s | ratio to the Rust engine |")
    print("|---|---|---|---|")
    for name, rate in rates.items():
        print(f"| `{name}` | {options.runs / rate:.2f} | {rate:,.0f} | {rate / rust:.2f} |")
    dask = rates[list(engines)[-1]]
    verdict = dask >= REQUIRED_RUNS_PER_SECOND and dask >= REQUIRED_RATIO * rust
    print(f"\nDask with 2 workers: {dask:,.0f} runs/s ({dask / 2:,.0f} per worker), "
          f"{dask / rust:.2f}x the Rust engine; target >= {REQUIRED_RUNS_PER_SECOND} runs/s and "
          f">= {REQUIRED_RATIO}x: {'met' if verdict else 'NOT met'}")


if __name__ == "__main__":
    main()
