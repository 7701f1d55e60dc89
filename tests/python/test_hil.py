"""SoftFingerHandHIL in fmpy and in a C master against the hand emulator (UDP loopback): fmpy's
validator finds no problem, simulate_fmu runs it, the closed loop of Fig. 2 with the HIL hand
tracks case E (the experiment's hand, which the emulator emulates) like the pure simulation in
lockstep, and with every parameter at its default but `device` a real-time run against the
real-time emulator completes the move and tracks within twice the lockstep run's error; one host
per board across copies of the FMU; SoftFingerSystemHIL.ssp in OSP libcosim and ecos."""

import shutil
import subprocess

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import REPOSITORY, SCENARIOS, load_scenario, start_values, target_directory
from test_system import CONNECTIONS, PERIOD, STOP, load_unit, transfer

CASE_E = load_scenario(SCENARIOS / "case-e.toml")
HAND_PARAMETERS = ["K[1]", "K[2]", "B[1]", "B[2]", "m_o", "m_f[1]", "m_f[2]", "I_m[1]", "I_m[2]", "D[1]", "D[2]", "l[1]", "l[2]", "r_tip", "d0[1]", "d0[2]"]
CONTROLLER_PARAMETERS = ["K[1]", "K[2]", "B[1]", "B[2]", "m_o", "m_f[1]", "m_f[2]", "I_m[1]", "I_m[2]", "D[1]", "D[2]", "Kp", "Kv", "gamma_mode", "T_c"]


@pytest.fixture(scope="session")
def emulator_binary():
    """The hand emulator, built in release mode (an up-to-date build takes a second)."""
    subprocess.run(["cargo", "build", "--quiet", "--release", "-p", "softfinger-hil", "--bin", "softfinger-hand-emulator"], cwd=REPOSITORY, check=True)
    return target_directory() / "release" / "softfinger-hand-emulator"


def start_emulator(binary, mode):
    """An emulator of the experiment's hand in `mode` on a free UDP port: (process, device). In
    real time its loop runs under SCHED_FIFO when permitted, as a board's firmware runs alone."""
    priority = ["--priority", "20"] if mode == "realtime" else []
    process = subprocess.Popen([str(binary), "--udp", "127.0.0.1:0", "--mode", mode, "--run-for", "120", *priority], stdout=subprocess.PIPE, text=True)
    kind, address = process.stdout.readline().split()
    assert kind == "udp"
    return process, f"udp:{address}"


def serving(process, device):
    """Yields `device`, the link of the emulator `process`; kills the emulator afterwards."""
    try:
        yield device
    finally:
        process.kill()
        process.wait()


@pytest.fixture
def emulator(emulator_binary):
    """A lockstep emulator of the experiment's hand on a free UDP port; yields the device."""
    yield from serving(*start_emulator(emulator_binary, "lockstep"))


@pytest.fixture
def realtime_emulator(emulator_binary):
    """A real-time emulator of the experiment's hand on a free UDP port; yields the device."""
    yield from serving(*start_emulator(emulator_binary, "realtime"))


def hil_start_values(device):
    values = {name: value for name, value in start_values(CASE_E).items() if name in HAND_PARAMETERS}
    # Lockstep: no pacing; a watchdog of 1 s for a loaded test machine.
    values.update(device=device, realtime=False, watchdog_periods=500)
    return values


def test_fmpy_finds_no_problem(fmu_directory):
    assert validate_fmu(str(fmu_directory / "SoftFingerHandHIL.fmu")) == []


def test_simulate_fmu_runs_the_unit_against_the_emulator(fmu_directory, emulator):
    result = simulate_fmu(
        str(fmu_directory / "SoftFingerHandHIL.fmu"),
        start_values=hil_start_values(emulator),
        stop_time=0.2,
        output_interval=PERIOD,
        output=["x_o", "x_f[1]", "f_c[1]", "hil_fault", "hil_late_steps", "hil_round_trip"],
    )
    assert len(result) == 101
    assert np.all(result["hil_fault"] == 0) and np.all(result["hil_late_steps"] == 0)
    assert np.all(np.isfinite(result["x_o"]))
    # The grasp force as the pad reads it (4 N, quantised to 1 mN), and a real round trip.
    assert abs(result["f_c[1]"][0] - 4.0) < 1e-3
    assert np.all(result["hil_round_trip"][1:] > 0)


def closed_loop(fmu_directory, hand_identifier, hand_values):
    """A Gauss-Seidel master at h = T_c (measurements to the controller first, then the torque to
    the hand): x_o of the hand after every period."""
    case = start_values(CASE_E)
    units = {
        "trajectory": load_unit(fmu_directory, "TrapezoidalTrajectory", "trajectory"),
        "controller": load_unit(fmu_directory, "SoftFingerController", "controller"),
        "hand": load_unit(fmu_directory, hand_identifier, "hand"),
    }
    settings = {
        "trajectory": {name: case[name] for name in ("x_travel", "t_move", "accel_fraction", "t_start") if name in case},
        "controller": {name: case[name] for name in CONTROLLER_PARAMETERS},
        "hand": hand_values,
    }
    for name, (unit, variables) in units.items():
        unit.instantiate()
        unit.setupExperiment(startTime=0.0)
        for variable, value in settings[name].items():
            reference, kind = variables[variable]
            {"Real": unit.setReal, "Integer": unit.setInteger, "Boolean": unit.setBoolean, "String": unit.setString}[kind]([reference], [value])
        unit.enterInitializationMode()
        unit.exitInitializationMode()

    to_controller = [c for c in CONNECTIONS if c[2] == "controller"]
    to_hand = [c for c in CONNECTIONS if c[2] == "hand"]
    hand, hand_variables = units["hand"]
    trajectory, trajectory_variables = units["trajectory"]
    positions, desired, faults = [], [], []
    for index in range(round(STOP / PERIOD)):
        for connection in to_controller + to_hand:
            transfer(units, *connection)
        for unit, _ in units.values():
            unit.doStep(currentCommunicationPoint=index * PERIOD, communicationStepSize=PERIOD)
        positions.append(hand.getReal([hand_variables["x_o"][0]])[0])
        desired.append(trajectory.getReal([trajectory_variables["x_d"][0]])[0])
        if "hil_fault" in hand_variables:
            faults.append(hand.getInteger([hand_variables["hil_fault"][0]])[0])
    for unit, _ in units.values():
        unit.terminate()
        unit.freeInstance()
    return np.array(positions), np.array(desired), faults


def test_closed_loop_with_the_hil_hand_tracks_case_e_like_the_simulation(fmu_directory, emulator):
    simulated, desired, _ = closed_loop(fmu_directory, "SoftFingerHand", {name: value for name, value in start_values(CASE_E).items() if name in HAND_PARAMETERS})
    measured, _, faults = closed_loop(fmu_directory, "SoftFingerHandHIL", hil_start_values(emulator))
    assert faults and max(faults) == 0
    # The HIL loop sees x_o through the estimate (at most 0.33 um off: half an encoder count and
    # half a tactile count over K, fmu/tests/hil_unit.rs), v_o as its backward difference (half a
    # period late, and up to 2 x 0.33 um / 2 ms = 0.33 mm/s of quantisation noise, which Kv = 2.5
    # turns into command noise), and its hand starts after one period of zero torque (the initial
    # reading). Case E's sampled loop is poorly damped and grows at 1.6/s (README), so these small
    # per-sample errors grow over the 1.6 s move. "Tracks like the simulation" is asserted as: the
    # HIL loop stays closer to the simulated loop than half the simulated loop's own tracking error,
    # and its tracking error is within 25 % of the simulated one.
    assert_tracks_like_the_simulation("HIL hand on the emulator", measured, simulated, desired)


def assert_tracks_like_the_simulation(label, measured, simulated, desired):
    """The HIL loop's x_o closer to the simulated loop's than half the simulated loop's tracking
    error, and its own tracking error within 25 % of the simulated one (printed)."""
    difference = float(np.max(np.abs(measured - simulated)))
    tracking = {name: float(np.max(np.abs(desired - x))) for name, x in (("simulated", simulated), ("HIL", measured))}
    print(
        f"case E closed loop, {label} vs. the simulated hand: max |x_o difference| = {difference:.3e} m over {STOP} s; "
        f"max tracking error: simulated {tracking['simulated']:.3e} m, HIL {tracking['HIL']:.3e} m"
    )
    assert difference < 0.5 * tracking["simulated"]
    assert abs(tracking["HIL"] - tracking["simulated"]) < 0.25 * tracking["simulated"]


def case_e_hand_values():
    return {name: value for name, value in start_values(CASE_E).items() if name in HAND_PARAMETERS}


@pytest.fixture
def lockstep_tracking(fmu_directory, emulator):
    """max |e_o| of the case E closed loop with the HIL hand against the lockstep emulator."""
    measured, desired, faults = closed_loop(fmu_directory, "SoftFingerHandHIL", hil_start_values(emulator))
    assert faults and max(faults) == 0
    return float(np.max(np.abs(measured - desired)))


def test_the_defaults_run_case_e_in_real_time_in_fmpy(fmu_directory, realtime_emulator, lockstep_tracking):
    """Every HIL parameter at its default but `device` (realtime = true, watchdog_periods = 10,
    SCHED_FIFO when permitted): the run completes 1.6 s and tracks within 2x of lockstep."""
    values = case_e_hand_values()
    values["device"] = realtime_emulator
    measured, desired, faults = closed_loop(fmu_directory, "SoftFingerHandHIL", values)
    assert len(measured) == round(STOP / PERIOD) and max(faults) == 0
    tracking = float(np.max(np.abs(measured - desired)))
    print(f"case E, defaults, real time in fmpy: max |e_o| = {tracking:.3e} m; lockstep {lockstep_tracking:.3e} m")
    assert tracking <= 2.0 * lockstep_tracking


def c_master(tmp_path):
    """tests/c/fmi2_master.c compiled with the C compiler."""
    compiler = shutil.which("gcc") or shutil.which("cc")
    if compiler is None:
        pytest.skip("no C compiler (gcc or cc) on PATH")
    binary = tmp_path / "fmi2_master"
    subprocess.run([compiler, "-std=c11", "-Wall", "-Wextra", "-Werror", "-O2", "-o", str(binary), str(REPOSITORY / "tests" / "c" / "fmi2_master.c"), "-ldl"], check=True)
    return binary


def c_master_arguments(fmu_directory, tmp_path, hand_values):
    """The C master's command line for the case E closed loop (Gauss-Seidel at h = T_c, as
    `closed_loop`), watching x_o and hil_fault of the hand and x_d of the trajectory."""
    case = start_values(CASE_E)
    names = ("trajectory", "controller", "hand")
    identifiers = ("TrapezoidalTrajectory", "SoftFingerController", "SoftFingerHandHIL")
    settings = (
        {name: case[name] for name in ("x_travel", "t_move", "accel_fraction", "t_start") if name in case},
        {name: case[name] for name in CONTROLLER_PARAMETERS},
        hand_values,
    )
    kinds = {"Real": "r", "Integer": "i", "Boolean": "b", "String": "s"}
    arguments, variables = [str(STOP), str(PERIOD)], {}
    for index, (name, identifier, setting) in enumerate(zip(names, identifiers, settings)):
        path = str(fmu_directory / f"{identifier}.fmu")
        description = read_model_description(path)
        variables[name] = {v.name: (v.valueReference, kinds[v.type]) for v in description.modelVariables}
        arguments += ["unit", name, extract(path, unzipdir=str(tmp_path / name)), identifier, description.guid]
        for variable, value in setting.items():
            reference, kind = variables[name][variable]
            arguments += ["set", kind, str(reference), str(int(value) if kind in "ib" else value)]
    index = {name: position for position, name in enumerate(names)}
    to_controller = [c for c in CONNECTIONS if c[2] == "controller"]
    to_hand = [c for c in CONNECTIONS if c[2] == "hand"]
    for start, start_name, end, end_name in to_controller + to_hand:
        reference, kind = variables[start][start_name]
        arguments += ["connect", kind, str(index[start]), str(reference), str(index[end]), str(variables[end][end_name][0])]
    for name, variable in (("hand", "x_o"), ("trajectory", "x_d"), ("hand", "hil_fault")):
        reference, kind = variables[name][variable]
        arguments += ["watch", kind, str(index[name]), str(reference)]
    return arguments


def test_the_defaults_run_case_e_in_real_time_in_a_c_master(fmu_directory, realtime_emulator, lockstep_tracking, tmp_path):
    """The same run through tests/c/fmi2_master.c, a plain C master (dlopen, the FMI 2.0 C API)."""
    binary = c_master(tmp_path)
    values = case_e_hand_values()
    values["device"] = realtime_emulator
    run = subprocess.run([str(binary), *c_master_arguments(fmu_directory, tmp_path, values)], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    rows = np.array([[float(field) for field in line.split()] for line in run.stdout.splitlines()])
    assert rows.shape == (round(STOP / PERIOD), 4) and np.all(rows[:, 3] == 0), run.stderr
    tracking = float(np.max(np.abs(rows[:, 1] - rows[:, 2])))
    print(f"case E, defaults, real time in the C master: max |e_o| = {tracking:.3e} m; lockstep {lockstep_tracking:.3e} m")
    assert tracking <= 2.0 * lockstep_tracking


def initialised_hil_unit(fmu_directory, name, device):
    """A HIL unit from its own extraction of the FMU (fmpy's default), set up for `device` and
    taken through fmi2ExitInitializationMode; the exception of a failed initialisation."""
    unit, variables = load_unit(fmu_directory, "SoftFingerHandHIL", name)
    unit.instantiate()
    unit.setupExperiment(startTime=0.0)
    for variable, value in hil_start_values(device).items():
        reference, kind = variables[variable]
        {"Real": unit.setReal, "Integer": unit.setInteger, "Boolean": unit.setBoolean, "String": unit.setString}[kind]([reference], [value])
    unit.enterInitializationMode()
    try:
        unit.exitInitializationMode()
    except Exception as error:
        unit.freeInstance()
        return None, error
    return unit, None


def test_one_host_per_board_across_copies_of_the_fmu_and_a_new_session_after_the_first(fmu_directory, emulator, capsys):
    """Two extractions of the FMU are two copies of the library in one process: the host lock
    refuses the second, naming this process; once the first has ended, a new session opens."""
    import os

    first, error = initialised_hil_unit(fmu_directory, "first", emulator)
    assert error is None, error
    first.doStep(currentCommunicationPoint=0.0, communicationStepSize=PERIOD)
    second, error = initialised_hil_unit(fmu_directory, "second", emulator)
    assert second is None and error is not None
    output = capsys.readouterr().out
    assert f"is in use by process {os.getpid()} (this process" in output and "hil fault 13 (BoardLocked)" in output, output
    first.terminate()
    first.freeInstance()
    third, error = initialised_hil_unit(fmu_directory, "third", emulator)
    assert error is None, error
    third.doStep(currentCommunicationPoint=0.0, communicationStepSize=PERIOD)
    third.terminate()
    third.freeInstance()


@pytest.fixture
def case_a_emulator(emulator_binary):
    """A lockstep emulator of case A's hand (the systems' hand) on a free UDP port."""
    process = subprocess.Popen([str(emulator_binary), "--udp", "127.0.0.1:0", "--mode", "lockstep", "--scenario", str(SCENARIOS / "case-a.toml"), "--run-for", "120"], stdout=subprocess.PIPE, text=True)
    try:
        kind, address = process.stdout.readline().split()
        assert kind == "udp"
        yield f"udp:{address}"
    finally:
        process.kill()
        process.wait()


def hil_system_for(fmu_directory, tmp_path, device):
    """SoftFingerSystemHIL.ssp with its `device` String parameter bound to `device` (a copy: the
    shipped one names udp:127.0.0.1:7000)."""
    import zipfile

    shipped = fmu_directory / "SoftFingerSystemHIL.ssp"
    copy = tmp_path / "SoftFingerSystemHIL.ssp"
    with zipfile.ZipFile(shipped) as source, zipfile.ZipFile(copy, "w") as target:
        for item in source.infolist():
            data = source.read(item.filename)
            if item.filename == "SystemStructure.ssd":
                text = data.decode()
                assert text.count('value="udp:127.0.0.1:7000"') == 1
                data = text.replace('value="udp:127.0.0.1:7000"', f'value="{device}"').encode()
            target.writestr(item, data)
    return copy


def test_the_hil_system_is_valid_and_has_the_hil_hand(fmu_directory):
    from fmpy.ssp.ssd import read_ssd

    description = read_ssd(str(fmu_directory / "SoftFingerSystemHIL.ssp"), validate=True)
    sources = {element.name: element.source for element in description.system.elements}
    assert sources == {"trajectory": "resources/TrapezoidalTrajectory.fmu", "controller": "resources/SoftFingerController.fmu", "hand": "resources/SoftFingerHandHIL.fmu"}


def compare_with_the_simulated_system(master, hil, desired, simulated):
    """The HIL system against the simulated one in the same master at h = T_c, gamma none."""
    count = min(len(hil), len(simulated))
    assert count == round(STOP / PERIOD)
    difference = float(np.max(np.abs(np.array(hil[:count]) - np.array(simulated[:count]))))
    tracking = float(np.max(np.abs(np.array(desired[:count]) - np.array(simulated[:count]))))
    print(f"{master}: SoftFingerSystemHIL vs SoftFingerSystem at h = T_c: max |x_o difference| = {difference:.3e} m, simulated tracking error {tracking:.3e} m")
    assert difference < 0.5 * tracking


def run_hil_system_in_osp(system):
    """SoftFingerSystemHIL (the SSP file `system`) in OSP libcosim at h = T_c for STOP: x_o of
    the hand, x_d of the trajectory, the hand's hil_fault, per period."""
    cosim = pytest.importorskip("libcosimpy.CosimExecution", reason="libcosimpy (OSP) did not install")
    from libcosimpy.CosimObserver import CosimObserver

    execution = cosim.CosimExecution.from_ssp_file(str(system), step_size=round(PERIOD * 1e9))
    hand = execution.slave_index_from_instance_name("hand")
    trajectory = execution.slave_index_from_instance_name("trajectory")
    references = {v.name.decode(): v.reference for v in execution.slave_variables(hand)}
    desired_reference = next(v.reference for v in execution.slave_variables(trajectory) if v.name.decode() == "x_d")
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    positions, desired, faults = [], [], []
    for _ in range(round(STOP / PERIOD)):
        assert execution.step(1)
        positions.append(observer.last_real_values(hand, [references["x_o"]])[0])
        desired.append(observer.last_real_values(trajectory, [desired_reference])[0])
        faults.append(observer.last_integer_values(hand, [references["hil_fault"]])[0])
    return positions, desired, faults


def test_the_hil_system_in_osp_libcosim_against_the_emulator(fmu_directory, case_a_emulator, tmp_path):
    from test_system import osp_positions

    positions, desired, faults = run_hil_system_in_osp(hil_system_for(fmu_directory, tmp_path, case_a_emulator))
    assert max(faults) == 0
    compare_with_the_simulated_system("OSP libcosim", positions, desired, osp_positions(fmu_directory, 0, PERIOD))


def test_the_hil_system_in_ecos_against_the_emulator(fmu_directory, case_a_emulator, tmp_path):
    from test_system import osp_positions

    try:
        from ecospy.EcosSimulation import EcosSimulation
    except (ImportError, OSError) as error:
        pytest.skip(f"ecospy is not usable here: {error}")
    positions, desired, faults = [], [], []
    with EcosSimulation(ssp_path=str(hil_system_for(fmu_directory, tmp_path, case_a_emulator)), step_size=PERIOD) as simulation:
        # ecos does not apply the SSD's inline parameter bindings (it starts every unit at its
        # modelDescription defaults): set the two that differ from them.
        simulation.set_string("hand::device", case_a_emulator)
        simulation.set_integer("controller::gamma_mode", 0)
        simulation.init()
        assert simulation.get_string("hand::device") == case_a_emulator
        for _ in range(round(STOP / PERIOD)):
            simulation.step()
            positions.append(simulation.get_real("hand::x_o"))
            desired.append(simulation.get_real("trajectory::x_d"))
            faults.append(simulation.get_integer("hand::hil_fault"))
        simulation.terminate()
    assert max(faults) == 0
    # OSP's run of the simulated system at the same step is the reference (both are Jacobi).
    compare_with_the_simulated_system("ecos", positions, desired, osp_positions(fmu_directory, 0, PERIOD))
