"""The hand-sweep anchor (issue 27): the same N runs of a hand's task (by default the spatial
three-finger grasp, examples/sweeps/spatial-grasp.toml's friction x internal-force grid scaled
to 20 x 10 runs; --hand planar-three-finger and kim-two-finger have grids of their own, GRIDS)
through

  (a) `softfinger sweep --lanes N` for each N of --lanes (default 1 and 4; the Rust CLI,
      RAYON_NUM_THREADS threads), its own simulation time
      (the line `N runs of T s in S s`), and
  (b) `mujoco.rollout.rollout` of the repository's MuJoCo twin (python/softfinger_fmi/
      mujoco_twin.py) with one model per run (the Coulomb friction of its contact pairs set
      per run, the grasp's feed-forward per internal force), on as many threads as (a), timed
      around the rollout call (the models, controls and initial states are built before).

Both do the hand's whole task (the spatial hand's 1.5 s are 750 control periods of 2 ms;
MuJoCo at a 2 ms step with noslip 10, the twin of benches/mujoco_twin.py). The repetitions alternate (a) and (b) so that
they share the machine's load; the medians, the rates and the ratios softfinger / MuJoCo are
printed and written to result.json and result.md in --out. Skipped (exit 0, the reason
printed) when the `mujoco` package is not importable.

Needs target/release/softfinger (cargo build --release --bin softfinger).
Run: PYTHONPATH=python .venv/bin/python benches/hand_sweep.py [--hand NAME] [--repetitions 5] [--threads 2]
"""

import argparse
import copy
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
CLI = TARGET / "release" / "softfinger"
HANDS = ROOT / "examples" / "hands"
FRICTION = "fingers[*].fingertip.friction"  # Coulomb mu of every fingertip (1)
INTERNAL_FORCE = "controller.internal_force"  # mean normal grasp force (N)
STIFFNESS_SCALE = "fingers[*].fingertip.stiffness_scale"  # factor on every fingertip's K (1)
OBJECT_MASS = "object.mass"  # kg
#: Per hand, its grid of 20 x 10 = 200 runs: (axis, values) twice, the first axis major. The
#: spatial one is examples/sweeps/spatial-grasp.toml's ranges; the paper's hand has no
#: friction in its x-only contacts, its grid is the paper's stiffness range (425 to 500 N/m)
#: and the object's mass; the planar fingers reach full stretch along the task above 3 N.
GRIDS = {
    "spatial-three-finger": ((FRICTION, np.linspace(0.15, 0.8, 20)), (INTERNAL_FORCE, np.linspace(1.0, 6.0, 10))),
    "planar-three-finger": ((FRICTION, np.linspace(0.3, 1.0, 20)), (INTERNAL_FORCE, np.linspace(1.0, 3.0, 10))),
    "kim-two-finger": ((STIFFNESS_SCALE, np.linspace(0.85, 1.0, 20)), (OBJECT_MASS, np.linspace(1.8, 2.6, 10))),
}

sys.path.insert(0, str(ROOT / "python"))
from softfinger_fmi import mujoco_twin  # noqa: E402 (the repository's python/ is not installed)


def sweep_file(directory, hand):
    """The hand's sweep file, its first axis major as the grid expands."""
    path = directory / f"{hand}-sweep.toml"
    axes = "".join(f'"{axis}" = [{", ".join(repr(float(v)) for v in values)}]\n' for axis, values in GRIDS[hand])
    path.write_text(f'base = "{HANDS / (hand + ".toml")}"\n\n[grid]\n{axes}')
    return path


def softfinger_seconds(sweep, out, threads, lanes):
    """One `softfinger sweep --lanes LANES`: its own simulation time (s) and the number of runs."""
    environment = dict(os.environ, RAYON_NUM_THREADS=str(threads))
    result = subprocess.run(
        [str(CLI), "sweep", str(sweep), "--out", str(out), "--lanes", str(lanes)],
        check=True, capture_output=True, text=True, env=environment,
    )
    match = re.search(r"(\d+) runs of \S+ s in ([0-9.]+) s", result.stdout)
    if match is None:
        raise RuntimeError(f"softfinger sweep printed no rate:\n{result.stdout}{result.stderr}")
    return float(match.group(2)), int(match.group(1))


def set_on_model(model, axis, value):
    """Sets a grid axis other than the internal force on a copy of a twin's model: the pairs'
    Coulomb friction, their solref stiffness (and critical damping) scaled, the object's mass."""
    if axis == FRICTION:
        model.pair_friction[:, 0:2] = value
    elif axis == STIFFNESS_SCALE:
        model.pair_solref[:, 0] *= value
        model.pair_solref[:, 1] *= np.sqrt(value)
    elif axis == OBJECT_MASS:
        model.body_mass[model.body("object").id] = value
    else:
        raise ValueError(f"the twin cannot set {axis}")


class MujocoBatch:
    """One twin model per run with its axis values (the internal force as the twin's grasp
    feed-forward), the controls of every run, the initial states and the output buffer:
    everything but the rollout itself."""

    def __init__(self, mujoco, twin_module, threads, hand):
        from mujoco import rollout

        self.rollout = rollout.rollout
        path = HANDS / f"{hand}.toml"
        base = twin_module.build(path, timestep=0.002, noslip_iterations=10)
        self.twin = base
        self.final = twin_module.desired_object_position(base.hand, base.hand["task"]["duration"])
        (major, major_values), (minor, minor_values) = GRIDS[hand]

        def twin_for(values):
            force = values.get(INTERNAL_FORCE)
            if force is None:
                return base
            if force not in twins:
                twins[force] = twin_module.build(path, 0.002, 10, stiffness=base.stiffness, internal_force=force)
            return twins[force]

        twins = {}
        self.models, controls, states = [], [], []
        spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
        for major_value in major_values:
            for minor_value in minor_values:
                values = {major: major_value, minor: minor_value}
                twin = twin_for(values)
                model = copy.copy(twin.model)
                for axis, value in values.items():
                    if axis != INTERNAL_FORCE:
                        set_on_model(model, axis, value)
                self.models.append(model)
                controls.append(twin.commands[:-1])
                twin.reset()
                state = np.empty(mujoco.mj_stateSize(model, spec))
                mujoco.mj_getState(model, twin.data, state, spec)
                states.append(state)
        self.controls = np.ascontiguousarray(controls)
        self.initial = np.array(states)
        self.datas = [mujoco.MjData(self.models[0]) for _ in range(threads)]
        self.states = np.empty((len(self.models), self.controls.shape[1], self.initial.shape[1]))

    def seconds(self):
        """One rollout of every run; its wall time (s)."""
        start = time.perf_counter()
        self.rollout(self.models, self.datas, self.initial, self.controls, state=self.states)
        return time.perf_counter() - start

    def held(self, tolerance=1e-3):
        """Runs whose object ends within `tolerance` (m) of the task's final position."""
        # FULLPHYSICS state: time, then qpos.
        qpos = self.states[:, -1, 1 : 1 + self.twin.model.nq]
        errors = [np.linalg.norm(self.twin.object_position_in(q) - self.final) for q in qpos]
        return int(np.sum(np.array(errors) < tolerance))


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--hand", choices=sorted(GRIDS), default="spatial-three-finger")
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--lanes", default="1,4",
                        help="the lane counts of softfinger sweep to time, comma-separated (each its own engine)")
    parser.add_argument("--out", type=Path, default=TARGET / "hand-sweep")
    return parser.parse_args()


def main():
    arguments = parse_arguments()
    mujoco = mujoco_twin.import_mujoco("benches/hand_sweep.py")
    if mujoco is None:
        return 0
    if not CLI.is_file():
        print(f"benches/hand_sweep.py: build {CLI} first (cargo build --release --bin softfinger)",
              file=sys.stderr)
        return 1
    arguments.out.mkdir(parents=True, exist_ok=True)
    sweep = sweep_file(arguments.out, arguments.hand)
    batch = MujocoBatch(mujoco, mujoco_twin, arguments.threads, arguments.hand)
    runs = len(batch.models)
    lane_counts = [int(count) for count in arguments.lanes.split(",")]
    engines = {f"softfinger sweep --lanes {count}": count for count in lane_counts}
    samples = {name: [] for name in [*engines, "mujoco.rollout"]}
    for _ in range(arguments.repetitions):
        for name, count in engines.items():
            seconds, swept = softfinger_seconds(sweep, arguments.out / "softfinger", arguments.threads, count)
            if swept != runs:
                raise RuntimeError(f"softfinger sweep ran {swept} runs, the rollout {runs}")
            samples[name].append(seconds)
        samples["mujoco.rollout"].append(batch.seconds())
    rates = {name: runs / statistics.median(values) for name, values in samples.items()}
    ratios = {name: rates[name] / rates["mujoco.rollout"] for name in engines}
    result = {
        "measured": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "machine": f"{platform.machine()}, {os.cpu_count()} cores, load average "
                   f"{' '.join(f'{x:.1f}' for x in os.getloadavg())} at the end",
        "mujoco": mujoco.__version__,
        "hand": arguments.hand,
        "runs": runs,
        "threads": arguments.threads,
        "repetitions": arguments.repetitions,
        "seconds": samples,
        "runs_per_second": rates,
        "ratio_softfinger_to_mujoco": ratios,
        "mujoco_runs_holding_the_sphere_within_1_mm": batch.held(),
    }
    (arguments.out / "result.json").write_text(json.dumps(result, indent=2) + "\n")
    markdown = "\n".join([
        f"Measured {result['measured']}, {result['machine']}, MuJoCo {result['mujoco']}: "
        f"{runs} runs of the {arguments.hand} hand's {batch.twin.hand['task']['duration']} s task on "
        f"{arguments.threads} threads, median of "
        f"{arguments.repetitions} alternating repetitions.",
        "",
        "| engine | median (s) | runs/s |",
        "|---|---|---|",
        *[f"| {name} | {statistics.median(values):.3f} | {rates[name]:.1f} |" for name, values in samples.items()],
        "",
        "Ratio softfinger / mujoco.rollout: "
        + ", ".join(f"{name} {ratio:.2f}" for name, ratio in ratios.items())
        + f" (MuJoCo's object ends within 1 mm of the task in {result['mujoco_runs_holding_the_sphere_within_1_mm']} of {runs} runs)",
    ])
    (arguments.out / "result.md").write_text(markdown + "\n")
    print(markdown)
    return 0


if __name__ == "__main__":
    sys.exit(main())
