"""SoftFingerHandHIL with `device` set to the Dynamixel emulator (two XM430-W350 servos on a
pseudo terminal): the case E closed loop in fmpy in lockstep against the same-step simulated
hand, in real time with every parameter at its default but `device` (1 Mbit/s, the baud rate the
docs name for a 2 ms period) in fmpy and in the C master, and SoftFingerSystemHIL.ssp in OSP
libcosim with the Dynamixel device string; the factory baud rate is refused with its reason."""

import subprocess

import numpy as np
import pytest

from conftest import REPOSITORY, SCENARIOS
from test_hil import emulator_binary  # noqa: F401 (the fixture)
from test_hil import HAND_PARAMETERS, serving, c_master, c_master_arguments, case_e_hand_values, closed_loop, hil_start_values, hil_system_for
from test_system import PERIOD, STOP

#: The baud rate docs/hil-drives.md names for a 2 ms period with two servos (0.78 ms of 2 ms).
BAUD = 1000000


@pytest.fixture(scope="module")
def calibration(tmp_path_factory):
    """The shipped XM430-W350 pair's calibration with case E's motor torque constant (26.1 mN
    m/A): the XM430's own 1.78 N m/A puts case E's torques (below 1 mN m) under one Goal Current
    unit (4.8 mN m), so case E cannot be driven through it. Both the emulator and the unit read
    this file."""
    text = (REPOSITORY / "hil" / "calibration" / "xm430-w350-pair.toml").read_text()
    assert text.count("torque_constant = [1.78, 1.78]") == 1
    path = tmp_path_factory.mktemp("calibration") / "xm430-w350-case-e.toml"
    path.write_text(text.replace("torque_constant = [1.78, 1.78]", "torque_constant = [0.0261, 0.0261]"))
    return path


def start(binary, mode, calibration, *extra):
    """A Dynamixel emulator of the experiment's hand in `mode`: (process, device)."""
    priority = ["--priority", "20"] if mode == "realtime" else []
    process = subprocess.Popen([str(binary), "--protocol", "dynamixel", "--pty", "--mode", mode, "--calibration", str(calibration), "--run-for", "120", *priority, *extra], stdout=subprocess.PIPE, text=True)
    kind, path = process.stdout.readline().split()
    assert kind == "pty"
    return process, f"dynamixel:{path}?baud={BAUD}&ids=1,2"


def dynamixel_serving(binary, mode, calibration, *extra):
    """Yields the device of a Dynamixel emulator in `mode`; kills it afterwards."""
    yield from serving(*start(binary, mode, calibration, *extra))


@pytest.fixture
def dynamixel_emulator(emulator_binary, calibration):
    yield from dynamixel_serving(emulator_binary, "lockstep", calibration)


@pytest.fixture
def realtime_dynamixel_emulator(emulator_binary, calibration):
    yield from dynamixel_serving(emulator_binary, "realtime", calibration)


@pytest.fixture
def simulated(fmu_directory):
    """The case E closed loop with the simulated hand: (x_o, x_d)."""
    positions, desired, _ = closed_loop(fmu_directory, "SoftFingerHand", {name: value for name, value in case_e_hand_values().items() if name in HAND_PARAMETERS})
    return positions, desired


def report(label, measured, simulated, desired):
    difference = float(np.max(np.abs(measured - simulated)))
    tracking = float(np.max(np.abs(measured - desired)))
    print(f"case E through the Dynamixel emulator, {label}: max |x_o - x_o simulated| = {difference:.3e} m, max |e_o| = {tracking:.3e} m (simulated {float(np.max(np.abs(simulated - desired))):.3e} m)")
    return difference, tracking


def hil_values(device, calibration, lockstep=True):
    """The HIL hand's start values: case E's hand, `device`, the calibration file; in lockstep
    (hil_start_values: no pacing, a 1 s watchdog), else every HIL parameter at its default."""
    values = hil_start_values(device) if lockstep else case_e_hand_values()
    values.update(device=device, calibration_file=str(calibration))
    return values


def ran_every_period(measured, simulated):
    """Real time: every period of the 1.6 s ran (0 faults is asserted with it), within 2 mm of
    the same-step simulated loop. The emulator's clock and the host's are not aligned, so a
    command may act a fraction of a period late or a reading repeat one; the observer follows
    that within what case E's poorly damped sampled loop (it grows at 1.6/s) makes of it:
    0.21 mm to 0.44 mm in the runs measured (docs/hil-drives.md; 1.3 mm to 211 mm with the
    torque-difference estimate the observer replaced)."""
    assert len(measured) == round(STOP / PERIOD) and np.all(np.isfinite(measured))
    assert float(np.max(np.abs(measured - simulated))) < 2e-3


def test_lockstep_case_e_follows_the_same_step_simulated_hand(fmu_directory, dynamixel_emulator, calibration, simulated):
    measured, desired, faults = closed_loop(fmu_directory, "SoftFingerHandHIL", hil_values(dynamixel_emulator, calibration))
    assert faults and max(faults) == 0
    difference, _ = report("lockstep", measured, simulated[0], desired)
    # The backend's readings follow the plant within half a count (hil/tests/dynamixel.rs) and
    # the observer follows the plant within 0.75 um (hil/tests/observer_error.rs); what is left
    # is the Goal Current unit itself (0.44 N at the fingertip with case E's torque constant),
    # which alone puts the same loop 85 um off the unquantised one
    # (hil/tests/quantisation_floor.rs). Measured 65.5 um (the torque-difference estimate the
    # observer replaced: 239 um); lockstep is deterministic.
    assert difference < 80e-6


def test_the_defaults_run_case_e_in_real_time_in_fmpy(fmu_directory, realtime_dynamixel_emulator, calibration, simulated):
    values = hil_values(realtime_dynamixel_emulator, calibration, lockstep=False)
    measured, desired, faults = closed_loop(fmu_directory, "SoftFingerHandHIL", values)
    assert len(measured) == round(STOP / PERIOD) and max(faults) == 0
    report("real time, defaults, fmpy", measured, simulated[0], desired)
    ran_every_period(measured, simulated[0])


def test_the_defaults_run_case_e_in_real_time_in_a_c_master(fmu_directory, realtime_dynamixel_emulator, calibration, simulated, tmp_path):
    binary = c_master(tmp_path)
    values = hil_values(realtime_dynamixel_emulator, calibration, lockstep=False)
    run = subprocess.run([str(binary), *c_master_arguments(fmu_directory, tmp_path, values)], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    rows = np.array([[float(field) for field in line.split()] for line in run.stdout.splitlines()])
    assert rows.shape == (round(STOP / PERIOD), 4) and np.all(rows[:, 3] == 0), run.stderr
    report("real time, defaults, C master", rows[:, 1], simulated[0], rows[:, 2])
    ran_every_period(rows[:, 1], simulated[0])


def test_the_factory_baud_rate_is_refused_with_its_reason(fmu_directory, dynamixel_emulator, capsys):
    from test_hil import initialised_hil_unit

    slow = dynamixel_emulator.replace(f"baud={BAUD}", "baud=57600")
    unit, error = initialised_hil_unit(fmu_directory, "slow", slow)
    assert unit is None and error is not None
    output = capsys.readouterr().out
    assert "hil fault 11" in output and "13.541666ms on the wire at 57600 baud" in output and "1000000" in output, output


@pytest.fixture
def case_a_dynamixel_emulator(emulator_binary, calibration):
    yield from dynamixel_serving(emulator_binary, "lockstep", calibration, "--scenario", str(SCENARIOS / "case-a.toml"))


def lockstep_hil_system(fmu_directory, tmp_path, device, calibration=None):
    """SoftFingerSystemHIL.ssp with `device` (and `calibration_file`, when given) bound and, as
    the lockstep runs have, no pacing and a 1 s watchdog (the shipped system's 20 ms trips on a
    loaded machine while OSP steps a lockstep emulator): a copy."""
    import zipfile

    bound = hil_system_for(fmu_directory, tmp_path, device)
    copy = tmp_path / "SoftFingerSystemHIL-lockstep.ssp"
    empty = '<ssv:Parameter name="calibration_file">\n                    <ssv:String value=""/>'
    bindings = {
        '<ssv:Boolean value="true"/>\n                  </ssv:Parameter>\n                  <ssv:Parameter name="realtime_priority">': '<ssv:Boolean value="false"/>\n                  </ssv:Parameter>\n                  <ssv:Parameter name="realtime_priority">',
        '<ssv:Parameter name="watchdog_periods">\n                    <ssv:Integer value="10"/>': '<ssv:Parameter name="watchdog_periods">\n                    <ssv:Integer value="500"/>',
    }
    if calibration is not None:
        bindings[empty] = empty.replace('value=""', f'value="{calibration}"')
    with zipfile.ZipFile(bound) as source, zipfile.ZipFile(copy, "w") as target:
        for item in source.infolist():
            data = source.read(item.filename)
            if item.filename == "SystemStructure.ssd":
                text = data.decode()
                for shipped, bound in bindings.items():
                    assert text.count(shipped) == 1, shipped
                    text = text.replace(shipped, bound)
                data = text.encode()
            target.writestr(item, data)
    return copy


def test_the_hil_system_in_osp_libcosim_with_the_dynamixel_device(fmu_directory, case_a_dynamixel_emulator, calibration, tmp_path):
    from test_hil import compare_with_the_simulated_system, run_hil_system_in_osp
    from test_system import osp_positions

    system = lockstep_hil_system(fmu_directory, tmp_path, case_a_dynamixel_emulator, calibration)
    positions, desired, faults = run_hil_system_in_osp(system)
    assert max(faults) == 0
    compare_with_the_simulated_system("OSP libcosim, Dynamixel", positions, desired, osp_positions(fmu_directory, 0, PERIOD))
