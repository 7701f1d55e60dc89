"""The speed anchor of the general model (issues 10 and 26): in one process, one 2 ms control
period of
  (a) the MuJoCo twin of each grasp (python/softfinger_fmi/mujoco_twin.py): write the actuator
      commands, mj_step over the period. The spatial grasp (examples/hands/spatial-three-
      finger.toml, its twin generated from the hand file) at a 2 ms MuJoCo step (one step per
      period, MuJoCo's default timestep and the hand's T_c), at 1 ms (two steps), and at 2 ms
      without noslip (the sphere then slides out of the grasp); the LEAP hold and lift
      (examples/hands/leap-sphere.toml, leap-sphere-lift.toml, their twins the vendored
      Menagerie model examples/models/leap_hand/right_hand.xml with the sphere added,
      mujoco_twin_imported.py) at a 2 ms step;
  (b) our <Hand>Manipulation.fmu of each: fmi2DoStep of one period, called through ctypes
      directly on the FMU's shared library (the general model: task, eq. 33 with model gamma,
      plant);
  (c) the paper's SoftFingerManipulation.fmu the same way (the planar core), for reference;
and a ctypes call of a trivial C function (libc labs), the floor of every ctypes-timed call.

Every measurement is one whole task (1.5 s spatial, 1 s LEAP, the paper's 1.6 s for (c)) per
repetition, the time per period its mean; the repetitions of every row are interleaved so
that they share the machine's load, and the median over the repetitions is reported. Prints
the medians and the ratio ours / MuJoCo per grasp, and writes result.json and result.md to
--out.

Needs the FMUs: cargo run --release -p fmu-build, then -- --hand HAND for each grasp's hand
file. Skipped (exit 0, the reason printed) when the `mujoco` package is not importable.

Run: PYTHONPATH=python .venv/bin/python benches/mujoco_twin.py [--repetitions 7] [--grasps spatial leap leap-lift] [--out DIR]
"""

import argparse
import ctypes
import json
import os
import platform
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
HANDS = ROOT / "examples" / "hands"
LEAP_MODEL = ROOT / "examples" / "models" / "leap_hand" / "right_hand.xml"
# Per grasp: its hand file, the MJCF it was imported from (None: the twin is generated from the
# hand file), its closed-loop FMU, and the twins' (MuJoCo step (s), noslip iterations).
GRASPS = {
    "spatial": (HANDS / "spatial-three-finger.toml", None, "SpatialThreeFingerManipulation", [(0.002, 10), (0.001, 10), (0.002, 0)]),
    "leap": (HANDS / "leap-sphere.toml", LEAP_MODEL, "LeapSphereManipulation", [(0.002, 10)]),
    "leap-lift": (HANDS / "leap-sphere-lift.toml", LEAP_MODEL, "LeapSphereLiftManipulation", [(0.002, 10)]),
}
ANCHOR = (0.002, 10)


class DirectFMU:
    """An FMU instantiated and initialised through fmpy, stepped through the raw fmi2DoStep of
    its shared library."""

    def __init__(self, path, instance):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        description = read_model_description(str(path))
        self.slave = FMU2Slave(
            guid=description.guid,
            unzipDirectory=extract(str(path)),
            modelIdentifier=description.coSimulation.modelIdentifier,
            instanceName=instance,
        )
        self.slave.instantiate()
        # The default experiment: the task's duration in steps of T_c.
        self.period = float(description.defaultExperiment.stepSize)
        self.stop = float(description.defaultExperiment.stopTime)
        self.do_step = self.slave.dll.fmi2DoStep
        self.do_step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
        self.do_step.restype = ctypes.c_int
        self.component = ctypes.c_void_p(self.slave.component)

    def run(self):
        """One whole run from a fresh initialisation; returns the seconds per period of the
        fmi2DoStep loop."""
        slave = self.slave
        slave.reset()
        slave.setupExperiment(startTime=0.0, stopTime=self.stop)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        periods = round(self.stop / self.period)
        do_step, component, period = self.do_step, self.component, self.period
        failed = 0
        start = time.perf_counter_ns()
        for k in range(periods):
            failed |= do_step(component, k * period, period, 1)
        elapsed = time.perf_counter_ns() - start
        if failed:
            raise RuntimeError("fmi2DoStep did not return fmi2OK")
        return elapsed * 1e-9 / periods


def ctypes_floor(calls=200_000):
    """Seconds per ctypes call of libc labs in the same kind of loop."""
    labs = ctypes.CDLL(None).labs
    labs.argtypes = [ctypes.c_long]
    labs.restype = ctypes.c_long
    start = time.perf_counter_ns()
    for k in range(calls):
        labs(k)
    return (time.perf_counter_ns() - start) * 1e-9 / calls


def twin_run(twin, desired):
    """One whole task of the twin; returns (seconds per period, distance of the object from
    its desired final position (m))."""
    twin.reset()
    periods = len(twin.commands) - 1
    start = time.perf_counter_ns()
    for k in range(periods):
        twin.run_period(k)
    elapsed = time.perf_counter_ns() - start
    return elapsed * 1e-9 / periods, float(np.linalg.norm(twin.object_position() - desired))


def twin_label(grasp, timestep, noslip_iterations):
    steps = round(0.002 / timestep)
    step = "2 ms step" if steps == 1 else f"{timestep * 1e3:g} ms steps x {steps}"
    return f"{grasp}: mujoco {step}, " + (f"noslip {noslip_iterations}" if noslip_iterations else "no noslip")


def median_us(values):
    return statistics.median(values) * 1e6


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repetitions", type=int, default=7)
    parser.add_argument("--grasps", nargs="+", choices=sorted(GRASPS), default=sorted(GRASPS))
    parser.add_argument("--out", type=Path, default=TARGET / "mujoco-twin")
    arguments = parser.parse_args()
    sys.path.insert(0, str(ROOT / "python"))
    from softfinger_fmi import mujoco_twin

    mujoco = mujoco_twin.import_mujoco("benches/mujoco_twin.py")
    if mujoco is None:
        return 0
    fmus = {f"{grasp}: ours": TARGET / "fmu" / f"{GRASPS[grasp][2]}.fmu" for grasp in arguments.grasps}
    fmus["planar"] = TARGET / "fmu" / "SoftFingerManipulation.fmu"
    missing = [str(path) for path in fmus.values() if not path.is_file()]
    if missing:
        hands = " ".join(str(GRASPS[grasp][0].relative_to(ROOT)) for grasp in arguments.grasps)
        print(f"benches/mujoco_twin.py: build {missing} first (cargo run --release -p fmu-build, "
              f"and -- --hand HAND for each of {hands})", file=sys.stderr)
        return 1
    twins, finals = {}, {}
    for grasp in arguments.grasps:
        hand_path, source, _, variants = GRASPS[grasp]
        hand = mujoco_twin.load_hand(hand_path)
        for timestep, noslip_iterations in variants:
            name = twin_label(grasp, timestep, noslip_iterations)
            twins[name] = mujoco_twin.build(hand_path, timestep=timestep, noslip_iterations=noslip_iterations, source=source)
            finals[name] = mujoco_twin.desired_object_position(hand, hand["task"]["duration"])
    direct = {name: DirectFMU(path, name) for name, path in fmus.items()}
    samples = {name: [] for name in [*twins, *direct, "ctypes floor"]}
    errors = {name: [] for name in twins}
    for _ in range(arguments.repetitions):
        for name, twin in twins.items():
            seconds, error = twin_run(twin, finals[name])
            samples[name].append(seconds)
            errors[name].append(error)
        for name, fmu in direct.items():
            samples[name].append(fmu.run())
        samples["ctypes floor"].append(ctypes_floor())
    medians = {name: median_us(values) for name, values in samples.items()}
    anchors = {grasp: twin_label(grasp, *ANCHOR) for grasp in arguments.grasps}
    result = {
        "measured": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "machine": f"{platform.machine()}, {os.cpu_count()} cores, load average "
                   f"{' '.join(f'{x:.1f}' for x in os.getloadavg())} at the end",
        "mujoco": mujoco.__version__,
        "repetitions": arguments.repetitions,
        "median_us_per_2ms_period": medians,
        "ratio_ours_to_mujoco": {grasp: medians[f"{grasp}: ours"] / medians[anchor] for grasp, anchor in anchors.items()},
        "twins": {
            grasp: {"solref_stiffness_per_s2": twins[anchor].stiffness.tolist()} for grasp, anchor in anchors.items()
        },
        "twin_final_object_position_error_m": {name: statistics.median(values) for name, values in errors.items()},
    }
    arguments.out.mkdir(parents=True, exist_ok=True)
    (arguments.out / "result.json").write_text(json.dumps(result, indent=2) + "\n")
    labels = {
        **{f"{grasp}: ours": f"{grasp}: {GRASPS[grasp][2]} `fmi2DoStep` (ctypes, the general model)" for grasp in arguments.grasps},
        "planar": "SoftFingerManipulation `fmi2DoStep` (ctypes, the planar core), reference",
        "ctypes floor": "a ctypes call of libc `labs` (the floor of the ctypes-timed rows)",
    }
    rows = [f"| {labels.get(name, name)} | {value:.2f} |" for name, value in medians.items()]
    markdown = "\n".join([
        f"Measured {result['measured']}, {result['machine']}, MuJoCo {result['mujoco']}, "
        f"median of {arguments.repetitions} interleaved repetitions of the whole task.",
        "",
        "| one 2 ms control period | median (us) |",
        "|---|---|",
        *rows,
        "",
        "Ratio ours / MuJoCo (2 ms step, noslip 10): "
        + ", ".join(f"{grasp} {ratio:.2f}" for grasp, ratio in result["ratio_ours_to_mujoco"].items()),
        "",
        "Twin's object distance from its desired final position (m): "
        + ", ".join(f"{name}: {value:.2e}" for name, value in result["twin_final_object_position_error_m"].items()),
    ])
    (arguments.out / "result.md").write_text(markdown + "\n")
    print(markdown)
    print(f"wrote {arguments.out / 'result.json'} and {arguments.out / 'result.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
