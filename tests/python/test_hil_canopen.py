"""SoftFingerHandHIL through its CANopen backend: `device` names the CANopen emulator
(`softfinger-hand-emulator --protocol canopen-slcan`, two CiA 402 drives behind an SLCAN adapter
on a pseudo terminal). Case E's closed loop in lockstep follows the same-step simulated system,
in fmpy; with every parameter at its default but `device`, real-time runs in fmpy and in the C
master complete 1.6 s with no fault; the HIL system (SoftFingerSystemHIL.ssp) runs with the
CANopen device string in OSP libcosim."""

import subprocess

import numpy as np
import pytest

from conftest import REPOSITORY, SCENARIOS
from test_hil import (  # noqa: F401 (emulator_binary is a fixture)
    assert_tracks_like_the_simulation,
    c_master,
    c_master_arguments,
    case_e_hand_values,
    closed_loop,
    emulator_binary,
    hil_start_values,
    run_hil_system_in_osp,
    serving,
)
from test_system import PERIOD, STOP


def start_canopen_emulator(binary, mode, scenario=None, calibration=None):
    """The CANopen emulator in `mode` on a new pseudo terminal: (process, device string). In
    real time its loop runs under SCHED_FIFO when permitted, as a drive's firmware runs alone."""
    arguments = ["--protocol", "canopen-slcan", "--pty", "--mode", mode, "--run-for", "120"]
    if mode == "realtime":
        arguments += ["--priority", "20"]
    if scenario is not None:
        arguments += ["--scenario", str(scenario)]
    if calibration is not None:
        arguments += ["--calibration", str(calibration)]
    process = subprocess.Popen([str(binary), *arguments], stdout=subprocess.PIPE, text=True)
    kind, path = process.stdout.readline().split()
    assert kind == "pty"
    return process, f"canopen-slcan:{path}?bitrate=1000000&nodes=1,2"


def emulated(binary, mode, scenario=None, calibration=None):
    """Yields the device of a CANopen emulator in `mode`; kills it afterwards."""
    yield from serving(*start_canopen_emulator(binary, mode, scenario, calibration))


@pytest.fixture
def canopen_lockstep(emulator_binary):  # noqa: F811
    yield from emulated(emulator_binary, "lockstep")


@pytest.fixture
def canopen_realtime(emulator_binary):  # noqa: F811
    yield from emulated(emulator_binary, "realtime")


@pytest.fixture
def canopen_case_a(emulator_binary):  # noqa: F811
    yield from emulated(emulator_binary, "lockstep", SCENARIOS / "case-a.toml")


@pytest.fixture(scope="module")
def simulated_case_e(fmu_directory):
    return closed_loop(fmu_directory, "SoftFingerHand", case_e_hand_values())


@pytest.fixture
def lockstep_run(fmu_directory, canopen_lockstep):
    return closed_loop(fmu_directory, "SoftFingerHandHIL", hil_start_values(canopen_lockstep))


def test_case_e_through_the_canopen_backend_in_lockstep_follows_the_simulated_system(simulated_case_e, lockstep_run):
    simulated, desired, _ = simulated_case_e
    measured, _, faults = lockstep_run
    assert len(measured) == round(STOP / PERIOD) and max(faults) == 0
    # Without pads the observer carries the hand and the object (hil/tests/observer_error.rs:
    # a few um of object error at most with these drives' units); the target torque's unit (per
    # mille of 16 mN m, 0.10 N at the fingertip) alone puts the same loop 3.3 um off the
    # unquantised one (hil/tests/quantisation_floor.rs). Measured 6.9 um (the torque-difference
    # estimate the observer replaced: 260 um); lockstep is deterministic.
    assert_tracks_like_the_simulation("CANopen backend in lockstep", measured, simulated, desired)
    assert float(np.max(np.abs(measured - simulated))) < 10e-6


@pytest.fixture(scope="module")
def fine_calibration(tmp_path_factory):
    """The shipped CiA 402 pair with the drives configured finer: rated torque 0x6076 = 1 mN m
    (target torque in uN m) and velocity actual in encoder increments per second (2 pi / 4096
    rad/s), the units 1 um needs (docs/hil-drives.md, the floor). Both the emulator and the unit
    read it."""
    text = (REPOSITORY / "hil" / "calibration" / "cia402-pair.toml").read_text()
    shipped = ("rated_torque = [0.016, 0.016]", "velocity_unit = 0.10471975511965977")
    assert all(text.count(line) == 1 for line in shipped)
    text = text.replace(shipped[0], "rated_torque = [0.001, 0.001]").replace(shipped[1], "velocity_unit = 0.0015339807878856412")
    path = tmp_path_factory.mktemp("calibration") / "cia402-fine.toml"
    path.write_text(text)
    return path


@pytest.fixture
def canopen_fine_lockstep(emulator_binary, fine_calibration):  # noqa: F811
    yield from emulated(emulator_binary, "lockstep", calibration=fine_calibration)


def test_case_e_through_finely_configured_drives_in_lockstep_is_within_1_um_of_the_simulated_system(fmu_directory, simulated_case_e, canopen_fine_lockstep, fine_calibration):
    values = hil_start_values(canopen_fine_lockstep)
    values["calibration_file"] = str(fine_calibration)
    measured, _, faults = closed_loop(fmu_directory, "SoftFingerHandHIL", values)
    assert len(measured) == round(STOP / PERIOD) and max(faults) == 0
    difference = float(np.max(np.abs(measured - simulated_case_e[0])))
    print(f"case E closed loop, CANopen backend in lockstep, 0x6076 = 1 mN m, velocity in increments/s: max |x_o difference| = {difference:.3e} m")
    # Measured 0.68 um (the shipped 16 mN m and 1 rev/min: 6.9 um, their floor 3.3 um);
    # lockstep is deterministic.
    assert difference < 1e-6


def realtime_values(device):
    values = case_e_hand_values()
    values["device"] = device
    return values


def report_real_time(master, measured, desired, lockstep_run, simulated_case_e):
    """Prints the real-time run's tracking and its distance from the same-step simulated loop,
    and asserts the tracking within 2x of lockstep. In real time the drives sample at the SYNC,
    before they apply its torque (CiA 402's synchronous TPDO), so the loop reads the hand one
    period late: a loop of its own, not the same-step simulated one."""
    tracking = float(np.max(np.abs(measured - desired)))
    lockstep_tracking = float(np.max(np.abs(lockstep_run[0] - lockstep_run[1])))
    difference = float(np.max(np.abs(measured - simulated_case_e[0])))
    print(f"case E, defaults, CANopen backend in real time in {master}: max |e_o| = {tracking:.3e} m; lockstep {lockstep_tracking:.3e} m; max |x_o - x_o simulated| = {difference:.3e} m")
    assert tracking <= 2.0 * lockstep_tracking


def test_the_defaults_run_case_e_in_real_time_through_the_canopen_backend_in_fmpy(fmu_directory, canopen_realtime, lockstep_run, simulated_case_e):
    measured, desired, faults = closed_loop(fmu_directory, "SoftFingerHandHIL", realtime_values(canopen_realtime))
    assert len(measured) == round(STOP / PERIOD) and max(faults) == 0
    report_real_time("fmpy", measured, desired, lockstep_run, simulated_case_e)


def test_the_defaults_run_case_e_in_real_time_through_the_canopen_backend_in_a_c_master(fmu_directory, canopen_realtime, lockstep_run, simulated_case_e, tmp_path):
    binary = c_master(tmp_path)
    arguments = c_master_arguments(fmu_directory, tmp_path, realtime_values(canopen_realtime))
    run = subprocess.run([str(binary), *arguments], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    rows = np.array([[float(field) for field in line.split()] for line in run.stdout.splitlines()])
    assert rows.shape == (round(STOP / PERIOD), 4) and np.all(rows[:, 3] == 0), run.stderr
    report_real_time("the C master", rows[:, 1], rows[:, 2], lockstep_run, simulated_case_e)


def test_the_hil_system_runs_with_the_canopen_device_in_osp_libcosim(fmu_directory, canopen_case_a, tmp_path):
    from test_system import osp_positions

    from test_hil_dynamixel import lockstep_hil_system

    # No pacing and a 1 s watchdog, as every lockstep run has: the shipped 20 ms tripped once
    # on this loaded machine while OSP stepped the lockstep emulator.
    positions, desired, faults = run_hil_system_in_osp(lockstep_hil_system(fmu_directory, tmp_path, canopen_case_a))
    assert len(positions) == round(STOP / PERIOD) and max(faults) == 0
    simulated = np.array(osp_positions(fmu_directory, 0, PERIOD))
    difference = float(np.max(np.abs(np.array(positions) - simulated)))
    tracking = float(np.max(np.abs(np.array(desired) - simulated)))
    print(f"OSP libcosim, CANopen backend: SoftFingerSystemHIL vs SoftFingerSystem at h = T_c: max |x_o difference| = {difference:.3e} m, simulated tracking error {tracking:.3e} m")
    # Measured 16.3 um (the observer, no pads; the board with its pads: 1.3 um): within the
    # command unit's floor's reach, not within 1 um (docs/hil-drives.md).
    assert difference < 30e-6 and difference < tracking
