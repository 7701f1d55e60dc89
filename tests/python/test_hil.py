"""SoftFingerHandHIL in fmpy against the hand emulator (UDP loopback, lockstep): fmpy's validator
finds no problem, simulate_fmu runs it, and the closed loop of Fig. 2 with the HIL hand tracks
case E (the experiment's hand, which the emulator emulates) like the pure simulation."""

import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu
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


@pytest.fixture
def emulator(emulator_binary):
    """A lockstep emulator of the experiment's hand on a free UDP port; yields the device."""
    process = subprocess.Popen([str(emulator_binary), "--udp", "127.0.0.1:0", "--mode", "lockstep", "--run-for", "120"], stdout=subprocess.PIPE, text=True)
    try:
        kind, address = process.stdout.readline().split()
        assert kind == "udp"
        yield f"udp:{address}"
    finally:
        process.kill()
        process.wait()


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
    difference = float(np.max(np.abs(measured - simulated)))
    tracking = {name: float(np.max(np.abs(desired - x))) for name, x in (("simulated", simulated), ("HIL", measured))}
    print(
        f"case E closed loop, HIL hand on the emulator vs. the simulated hand: max |x_o difference| = {difference:.3e} m over {STOP} s; "
        f"max tracking error: simulated {tracking['simulated']:.3e} m, HIL {tracking['HIL']:.3e} m"
    )
    # The HIL loop sees x_o through the estimate (at most 0.33 um off: half an encoder count and
    # half a tactile count over K, fmu/tests/hil_unit.rs), v_o as its backward difference (half a
    # period late, and up to 2 x 0.33 um / 2 ms = 0.33 mm/s of quantisation noise, which Kv = 2.5
    # turns into command noise), and its hand starts after one period of zero torque (the initial
    # reading). Case E's sampled loop is poorly damped and grows at 1.6/s (README), so these small
    # per-sample errors grow over the 1.6 s move. "Tracks like the simulation" is asserted as: the
    # HIL loop stays closer to the simulated loop than half the simulated loop's own tracking error,
    # and its tracking error is within 25 % of the simulated one.
    assert difference < 0.5 * tracking["simulated"]
    assert abs(tracking["HIL"] - tracking["simulated"]) < 0.25 * tracking["simulated"]
