"""fmpy loads and unloads the library for every simulation (dlclose in freeInstance): a study of
many runs in one process must not grow with the runs (issue 15)."""

import subprocess
import sys
import textwrap

RUNS = 200
# The first hundred runs grow the interpreter's and fmpy's own memory (about 330 kB, the same
# with any FMU); the runs after them are measured.
WARM_UP = 100
# Largest resident-memory growth per run (bytes), the acceptance bound.
GROWTH_PER_RUN = 2048

STUDY = textwrap.dedent(
    """
    import gc
    import sys
    import fmpy

    def resident_bytes():
        with open("/proc/self/statm") as statm:
            return int(statm.read().split()[1]) * 4096

    directory = fmpy.extract(sys.argv[1])
    runs, warm_up = int(sys.argv[2]), int(sys.argv[3])
    for run in range(warm_up + runs):
        if run == warm_up:
            gc.collect()
            before = resident_bytes()
        fmpy.simulate_fmu(directory, stop_time=0.02, output_interval=0.002, output=["x_o"])
    gc.collect()
    print(resident_bytes() - before)
    """
)


def test_simulations_in_one_process_do_not_grow_it(fmu_directory):
    fmu = fmu_directory / "SoftFingerManipulation.fmu"
    done = subprocess.run(
        [sys.executable, "-c", STUDY, str(fmu), str(RUNS), str(WARM_UP)],
        check=True,
        capture_output=True,
        text=True,
    )
    growth = int(done.stdout.split()[-1])
    print(f"{RUNS} fmpy.simulate_fmu runs after {WARM_UP}: resident memory +{growth} B ({growth / RUNS:.0f} B per run)")
    assert growth <= GROWTH_PER_RUN * RUNS, f"{RUNS} runs grew the process by {growth} B"
