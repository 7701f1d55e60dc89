"""The SSP system (planner, controller and hand coupled as in Fig. 2) in three co-simulation
masters against the closed loop. Every master here is Jacobi-type: a connection arrives one
communication step late. The controller samples at its own T_c, so at a step of T_c / 10 only
the first tenth of each control period uses a torque computed from measurements one step old."""

import json

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd

from conftest import target_directory

PERIOD = 0.002
STOP = 1.6
TOLERANCE = 20e-6  # m, the requirement at a communication step of T_c / 10
MODES = {0: "none", 1: "model", 2: "planned", 3: "delayed"}
MEASUREMENTS = ["x_o", "v_o", "phi_dot[1]", "phi_dot[2]", "f_c[1]", "f_c[2]", "contact[1]", "contact[2]"]
CONNECTIONS = (
    [("trajectory", name, "controller", name) for name in ("x_d", "v_d", "a_d")]
    + [("controller", f"tau[{i}]", "hand", f"tau[{i}]") for i in (1, 2)]
    + [("hand", name, "controller", name) for name in MEASUREMENTS]
)


def closed_loop_positions(fmu_directory, mode):
    """x_o at every sample k T_c, k >= 1, of the closed-loop unit (equal to the core's)."""
    result = simulate_fmu(
        str(fmu_directory / "SoftFingerManipulation.fmu"),
        start_values={"gamma_mode": mode},
        stop_time=STOP,
        output_interval=PERIOD,
        output=["x_o"],
    )
    return result["x_o"][1:]


def worst_error(samples, reference):
    count = min(len(samples), len(reference))
    assert count >= len(reference) - 1
    return float(np.max(np.abs(np.asarray(samples[:count]) - reference[:count])))


def test_ssd_is_valid_and_wired_as_fig_2(fmu_directory):
    description = read_ssd(str(fmu_directory / "SoftFingerSystem.ssp"), validate=True)
    names = sorted(element.name for element in description.system.elements)
    assert names == ["controller", "hand", "trajectory"]
    wired = {(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in description.system.connections}
    assert wired == set(CONNECTIONS)


def test_fmpy_ssp_master(fmu_directory):
    """fmpy's SSP master starts every connection at 0.0 instead of the units' initial outputs,
    so the controller's first sample sees no contact and no forces: that first period costs
    about 17 um more than a master that passes initial values (see the tests below), still
    within the requirement."""
    step = PERIOD / 10
    result = simulate_ssp(str(fmu_directory / "SoftFingerSystem.ssp"), stop_time=STOP, step_size=step)
    # Row n holds the outputs after the step from n h to (n + 1) h.
    samples = result["hand.x_o"][9::10]
    error = worst_error(samples, closed_loop_positions(fmu_directory, 1))
    assert np.all(np.isfinite(result["hand.x_o"]))
    assert error < TOLERANCE, error


def load_unit(fmu_directory, identifier, instance_name):
    path = str(fmu_directory / f"{identifier}.fmu")
    description = read_model_description(path)
    unit = FMU2Slave(
        guid=description.guid,
        unzipDirectory=extract(path),
        modelIdentifier=identifier,
        instanceName=instance_name,
    )
    variables = {v.name: (v.valueReference, v.type) for v in description.modelVariables}
    return unit, variables


def initialized_units(fmu_directory, mode):
    """The three units of the SSP system, instantiated and initialised (controller in `mode`),
    by instance name."""
    units = {
        "trajectory": load_unit(fmu_directory, "TrapezoidalTrajectory", "trajectory"),
        "controller": load_unit(fmu_directory, "SoftFingerController", "controller"),
        "hand": load_unit(fmu_directory, "SoftFingerHand", "hand"),
    }
    for name, (unit, variables) in units.items():
        unit.instantiate()
        unit.setupExperiment(startTime=0.0)
        if name == "controller":
            unit.setInteger([variables["gamma_mode"][0]], [mode])
        unit.enterInitializationMode()
        unit.exitInitializationMode()
    return units


def jacobi_over_fmpy(fmu_directory, mode, step):
    """A Jacobi master over fmpy's FMU2Slave that passes the initial outputs before the first
    step, as OSP and ecos do."""
    units = initialized_units(fmu_directory, mode)

    def get(name, variable):
        unit, variables = units[name]
        reference, kind = variables[variable]
        return unit.getReal([reference])[0] if kind == "Real" else unit.getBoolean([reference])[0]

    def put(name, variable, value):
        unit, variables = units[name]
        reference, kind = variables[variable]
        if kind == "Real":
            unit.setReal([reference], [value])
        else:
            unit.setBoolean([reference], [value])

    values = {(end, end_name): get(start, start_name) for start, start_name, end, end_name in CONNECTIONS}
    per_period = round(PERIOD / step)
    samples = []
    for index in range(round(STOP / step)):
        for (name, variable), value in values.items():
            put(name, variable, value)
        for unit, _ in units.values():
            unit.doStep(currentCommunicationPoint=index * step, communicationStepSize=step)
        values = {(end, end_name): get(start, start_name) for start, start_name, end, end_name in CONNECTIONS}
        if (index + 1) % per_period == 0:
            samples.append(get("hand", "x_o"))
    for unit, _ in units.values():
        unit.terminate()
        unit.freeInstance()
    return samples


def test_jacobi_master_over_fmpy_within_20_um(fmu_directory):
    samples = jacobi_over_fmpy(fmu_directory, 1, PERIOD / 10)
    assert worst_error(samples, closed_loop_positions(fmu_directory, 1)) < TOLERANCE


def osp_positions(fmu_directory, mode, step):
    cosim = pytest.importorskip("libcosimpy.CosimExecution", reason="libcosimpy (OSP) did not install")
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    nanoseconds = round(step * 1e9)
    execution = cosim.CosimExecution.from_ssp_file(str(fmu_directory / "SoftFingerSystem.ssp"), step_size=nanoseconds)
    controller = execution.slave_index_from_instance_name("controller")
    hand = execution.slave_index_from_instance_name("hand")
    reference = {v.name.decode(): v.reference for v in execution.slave_variables(controller)}
    execution.integer_initial_value(controller, reference["gamma_mode"], mode)
    position = next(v.reference for v in execution.slave_variables(hand) if v.name.decode() == "x_o")
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    per_period = round(PERIOD / step)
    samples = []
    for index in range(round(STOP / step)):
        assert execution.step(1)
        if (index + 1) % per_period == 0:
            samples.append(observer.last_real_values(hand, [position])[0])
    return samples


def test_osp_libcosim_within_20_um(fmu_directory):
    samples = osp_positions(fmu_directory, 1, PERIOD / 10)
    assert worst_error(samples, closed_loop_positions(fmu_directory, 1)) < TOLERANCE


def test_ecos_within_20_um(fmu_directory):
    try:
        from ecospy.EcosSimulation import EcosSimulation
    except (ImportError, OSError) as error:
        pytest.skip(f"ecospy is not usable here: {error}")
    step = PERIOD / 10
    samples = []
    with EcosSimulation(ssp_path=str(fmu_directory / "SoftFingerSystem.ssp"), step_size=step) as simulation:
        simulation.init()
        for index in range(round(STOP / step)):
            simulation.step()
            if (index + 1) % 10 == 0:
                samples.append(simulation.get_real("hand::x_o"))
        simulation.terminate()
    assert worst_error(samples, closed_loop_positions(fmu_directory, 1)) < TOLERANCE


def test_communication_step_study(fmu_directory):
    """What the one-step connection delay does to each gamma mode, in OSP, written to
    <target>/fmu/communication-step-study.json for docs/fmi.md."""
    steps = [PERIOD / 10, PERIOD / 2, PERIOD]
    study = {}
    for mode, name in MODES.items():
        reference = closed_loop_positions(fmu_directory, mode)
        study[name] = {
            f"{step * 1e3:g} ms": worst_error(osp_positions(fmu_directory, mode, step), reference) for step in steps
        }
    (target_directory() / "fmu" / "communication-step-study.json").write_text(json.dumps(study, indent=2) + "\n")
    # No compensation: the delay only adds a tracking error.
    assert study["none"]["0.2 ms"] < TOLERANCE and study["none"]["2 ms"] < 0.5e-3
    # Model compensation is dead-beat on the measured forces: fine at T_c / 10, unstable
    # when the forces arrive a whole period late.
    assert study["model"]["0.2 ms"] < TOLERANCE and not study["model"]["2 ms"] < 1.0


def transfer(units, start, start_name, end, end_name):
    """Copies one connection's value between two units (by instance name) of `units`."""
    (source, source_variables), (sink, sink_variables) = units[start], units[end]
    (reference, kind), (target, _) = source_variables[start_name], sink_variables[end_name]
    if kind == "Real":
        sink.setReal([target], source.getReal([reference]))
    else:
        sink.setBoolean([target], source.getBoolean([reference]))


def gauss_seidel_over_fmpy(fmu_directory, mode, step):
    """A Gauss-Seidel master: at each communication point the planner's and the hand's outputs
    go to the controller first, then the controller's torque to the hand, then all step."""
    units = initialized_units(fmu_directory, mode)
    to_controller = [c for c in CONNECTIONS if c[2] == "controller"]
    to_hand = [c for c in CONNECTIONS if c[2] == "hand"]
    samples = []
    for index in range(round(STOP / step)):
        for connection in to_controller + to_hand:
            transfer(units, *connection)
        for unit, _ in units.values():
            unit.doStep(currentCommunicationPoint=index * step, communicationStepSize=step)
        samples.append(units["hand"][0].getReal([units["hand"][1]["x_o"][0]])[0])
    for unit, _ in units.values():
        unit.terminate()
        unit.freeInstance()
    return samples


@pytest.mark.parametrize("mode", [0, 1, 2])
def test_gauss_seidel_at_the_control_period_is_the_closed_loop(fmu_directory, mode):
    """With the measurements passed to the controller before the torque goes to the hand, the
    three units at h = T_c are the closed loop: only the round trip phi_dot = v / D, v = D phi_dot
    and the hand's own propagation differ in the last bits."""
    samples = gauss_seidel_over_fmpy(fmu_directory, mode, PERIOD)
    assert worst_error(samples, closed_loop_positions(fmu_directory, mode)) <= 1e-12
