"""fmi3/SoftFingerSystem.ssp, the system of Fig. 2 (planner, controller, hand) from the FMI 3.0
units. fmpy's SSP master runs FMI 1.0 and 2.0 components only (fmpy.ssp.simulation instantiates
every component as FMU1Slave or FMU2Slave and converts Real, Integer and Boolean values only), so
the SSD is checked against the SSP 1.0 schema and the structure of the FMI 2 system, and the
three FMI 3 FMUs it holds are driven from the SSD itself (its components, their parameter
bindings and its connections) by a Gauss-Seidel master over fmpy's FMU3Slave. At h = T_c that
system equals the FMI 2 system, driven by the same master from its own SSD and by test_system's
master, bit for bit. ecos runs the FMI 3 SSP itself (its Jacobi master, at T_c / 10 as
test_system runs the FMI 2 one): equal to its run of the FMI 2 SSP bit for bit. OSP libcosim
cannot load it (it imports FMI 1.0 and 2.0 only: open-simulation-platform/libcosim#741)."""

import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd

from test_system import CONNECTIONS, PERIOD, STOP, TOLERANCE, closed_loop_positions, gauss_seidel_over_fmpy, worst_error


def systems(fmu_directory) -> dict:
    """The SSP of each standard."""
    return {"2.0": fmu_directory / "SoftFingerSystem.ssp", "3.0": fmu_directory / "fmi3" / "SoftFingerSystem.ssp"}


def test_ssd_passes_the_schema_and_is_the_fmi2_systems_structure(fmu_directory):
    paths = systems(fmu_directory)
    fmi3 = read_ssd(str(paths["3.0"]), validate=True)
    fmi2 = read_ssd(str(paths["2.0"]), validate=True)
    wired = {(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in fmi3.system.connections}
    assert wired == set(CONNECTIONS)
    assert [(e.name, e.source) for e in fmi3.system.elements] == [(e.name, e.source) for e in fmi2.system.elements]
    for element, twin in zip(fmi3.system.elements, fmi2.system.elements):
        assert [(c.name, c.kind) for c in element.connectors] == [(c.name, c.kind) for c in twin.connectors]
        bound = lambda e: [(p.name, p.type, p.value) for b in e.parameterBindings for s in b.parameterValues for p in s.parameters]
        assert bound(element) == bound(twin)


def test_the_ssp_holds_the_fmi3_units(fmu_directory, tmp_path):
    path = systems(fmu_directory)["3.0"]
    description = read_ssd(str(path), validate=True)
    with zipfile.ZipFile(path) as archive:
        archive.extractall(tmp_path)
    for element in description.system.elements:
        fmu = tmp_path / element.source
        assert fmu.read_bytes() == (fmu_directory / "fmi3" / fmu.name).read_bytes(), element.source
        model = read_model_description(str(fmu))
        assert model.fmiVersion == "3.0" and model.coSimulation is not None, element.source
        names = {variable.name for variable in model.modelVariables}
        assert {connector.name for connector in element.connectors} <= names, element.name


def test_fmpy_ssp_master_does_not_run_fmi3_components(fmu_directory):
    """Pins the reason the master below exists: fmpy's simulate_ssp loads every FMI 2.0+
    component as FMU2Slave, which finds no binaries/linux64 library in an FMI 3.0 FMU. When fmpy
    gains FMI 3 components this fails, and the system should be run by simulate_ssp instead."""
    with pytest.raises(Exception, match="binaries/linux64"):
        simulate_ssp(str(systems(fmu_directory)["3.0"]), stop_time=10 * PERIOD, step_size=PERIOD)


class Element:
    """One component of an SSD, instantiated from the FMU the SSP holds, its bound parameters
    set: value getters and setters by variable name for both standards."""

    def __init__(self, component, directory):
        path = str(directory / component.source)
        description = read_model_description(path)
        self.fmi3 = description.fmiVersion == "3.0"
        self.variables = {variable.name: variable for variable in description.modelVariables}
        kind = FMU3Slave if self.fmi3 else FMU2Slave
        self.unit = kind(guid=description.guid, unzipDirectory=extract(path), modelIdentifier=description.coSimulation.modelIdentifier, instanceName=component.name)
        self.unit.instantiate()
        if not self.fmi3:
            self.unit.setupExperiment(startTime=0.0)
        for binding in component.parameterBindings:
            for parameter_set in binding.parameterValues:
                for parameter in parameter_set.parameters:
                    self.set(parameter.name, parameter.value)

    def set(self, name, value):
        variable = self.variables[name]
        reference = [variable.valueReference]
        if variable.type in ("Real", "Float64"):
            (self.unit.setFloat64 if self.fmi3 else self.unit.setReal)(reference, [float(value)])
        elif variable.type in ("Integer", "Int32"):
            (self.unit.setInt32 if self.fmi3 else self.unit.setInteger)(reference, [int(value)])
        elif variable.type == "Boolean":
            self.unit.setBoolean(reference, [value in (True, 1, "true", "1")])
        else:
            raise AssertionError(f"{name}: type {variable.type} is not in this system")

    def get(self, name):
        variable = self.variables[name]
        reference = [variable.valueReference]
        if variable.type == "Boolean":
            return self.unit.getBoolean(reference)[0]
        return (self.unit.getFloat64 if self.fmi3 else self.unit.getReal)(reference)[0]

    def initialize(self):
        if self.fmi3:
            self.unit.enterInitializationMode(startTime=0.0)
        else:
            self.unit.enterInitializationMode()
        self.unit.exitInitializationMode()

    def step(self, time, step):
        if self.fmi3:
            event, terminate, early, last = self.unit.doStep(currentCommunicationPoint=time, communicationStepSize=step)
            assert not (event or terminate or early) and last == time + step
        else:
            self.unit.doStep(currentCommunicationPoint=time, communicationStepSize=step)


def gauss_seidel_over_ssd(path, directory, mode, step):
    """The system of the SSP at `path` (extracted into `directory`) under a Gauss-Seidel master:
    at each communication point the connections into the controller first, then those out of it,
    then every element steps; x_o of the hand after each step. The controller's gamma_mode is set
    to `mode` over its binding."""
    with zipfile.ZipFile(path) as archive:
        archive.extractall(directory)
    description = read_ssd(str(path), validate=True)
    elements = {component.name: Element(component, directory) for component in description.system.elements}
    elements["controller"].set("gamma_mode", mode)
    for element in elements.values():
        element.initialize()
    connections = description.system.connections
    order = [c for c in connections if c.endElement == "controller"] + [c for c in connections if c.startElement == "controller"]
    assert len(order) == len(connections)
    samples = []
    for index in range(round(STOP / step)):
        for connection in order:
            value = elements[connection.startElement].get(connection.startConnector)
            elements[connection.endElement].set(connection.endConnector, value)
        for element in elements.values():
            element.step(index * step, step)
        samples.append(elements["hand"].get("x_o"))
    for element in elements.values():
        element.unit.terminate()
        element.unit.freeInstance()
    return np.array(samples)


@pytest.mark.parametrize("mode", [0, 1, 2])
def test_the_fmi3_system_equals_the_fmi2_system_bit_for_bit(fmu_directory, tmp_path, mode):
    paths = systems(fmu_directory)
    fmi3 = gauss_seidel_over_ssd(paths["3.0"], tmp_path / "fmi3", mode, PERIOD)
    fmi2 = gauss_seidel_over_ssd(paths["2.0"], tmp_path / "fmi2", mode, PERIOD)
    assert len(fmi3) == round(STOP / PERIOD)
    assert np.max(np.abs(fmi3)) > 1e-3, "the object moves"
    assert np.array_equal(fmi3, fmi2)
    assert np.array_equal(fmi2, np.array(gauss_seidel_over_fmpy(fmu_directory, mode, PERIOD)))


def ecos_positions(path, step):
    """x_o at every T_c of the system at `path` under ecos with communication step `step`."""
    try:
        from ecospy.EcosSimulation import EcosSimulation
    except (ImportError, OSError) as error:
        pytest.skip(f"ecospy is not usable here: {error}")
    per_period = round(PERIOD / step)
    samples = []
    with EcosSimulation(ssp_path=str(path), step_size=step) as simulation:
        simulation.init()
        for index in range(round(STOP / step)):
            simulation.step()
            if (index + 1) % per_period == 0:
                samples.append(simulation.get_real("hand::x_o"))
        simulation.terminate()
    return np.array(samples)


def test_ecos_runs_the_fmi3_system_as_the_fmi2_system(fmu_directory):
    paths = systems(fmu_directory)
    fmi3 = ecos_positions(paths["3.0"], PERIOD / 10)
    assert np.array_equal(fmi3, ecos_positions(paths["2.0"], PERIOD / 10))
    assert worst_error(fmi3, closed_loop_positions(fmu_directory, 1)) < TOLERANCE
