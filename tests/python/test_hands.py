"""The units generated from the shipped hand files (`fmu-build --hand FILE`) in fmpy: they
validate, the paper's hand through the general path equals the paper's units, the plant,
controller and task units co-simulated at h = T_c equal the closed-loop unit, the planar
three-finger hand needs the gamma compensation, and the spatial hand reports its friction."""

from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from conftest import HAND_UNIT_KINDS, SHIPPED_HANDS


@pytest.mark.parametrize("prefix", SHIPPED_HANDS.values())
def test_every_generated_unit_validates(hand_fmu_directory, prefix):
    for kind in HAND_UNIT_KINDS:
        assert validate_fmu(str(hand_fmu_directory / f"{prefix}{kind}.fmu")) == [], f"{prefix}{kind}"


@pytest.mark.parametrize("gamma_mode", [0, 1, 2])
def test_kim_two_finger_equals_the_papers_closed_loop(hand_fmu_directory, gamma_mode):
    """Issue 5: the paper's hand through the general path within 1e-9 m of the planar core
    (measured: about 1e-15 m in every mode)."""
    planar = fmpy.simulate_fmu(str(hand_fmu_directory / "SoftFingerManipulation.fmu"), start_values={"gamma_mode": gamma_mode}, output_interval=0.002)
    general = fmpy.simulate_fmu(str(hand_fmu_directory / "KimTwoFingerManipulation.fmu"), start_values={"gamma_mode": gamma_mode}, output_interval=0.002)
    assert len(planar) == len(general) == 801
    np.testing.assert_array_equal(planar["time"], general["time"])
    assert np.max(np.abs(planar["x_o"] - general["object.x"])) <= 1e-9


class Unit:
    """One instantiated FMU with its variables by name."""

    def __init__(self, path: Path, name: str):
        description = fmpy.read_model_description(str(path))
        self.references = {v.name: v.valueReference for v in description.modelVariables}
        self.kinds = {v.name: v.type for v in description.modelVariables}
        self.outputs = [v.name for v in description.modelVariables if v.causality == "output"]
        self.inputs = [v.name for v in description.modelVariables if v.causality == "input"]
        self.step_size = float(description.defaultExperiment.stepSize)
        self.stop_time = float(description.defaultExperiment.stopTime)
        self.slave = FMU2Slave(guid=description.guid, unzipDirectory=fmpy.extract(str(path)), modelIdentifier=description.coSimulation.modelIdentifier, instanceName=name)
        self.slave.instantiate()
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()

    def get(self, names):
        return dict(zip(names, self.slave.getReal([self.references[n] for n in names])))

    def set(self, values: dict):
        names = [n for n in values if n in self.inputs]
        self.slave.setReal([self.references[n] for n in names], [values[n] for n in names])

    def real_outputs(self):
        return [n for n in self.outputs if self.kinds[n] == "Real"]

    def close(self):
        self.slave.terminate()
        self.slave.freeInstance()


@pytest.mark.parametrize("prefix", SHIPPED_HANDS.values())
def test_co_simulated_units_equal_the_closed_loop_unit(hand_fmu_directory, prefix):
    """Task -> controller -> hand in Gauss-Seidel order at h = T_c, connected by equal names,
    is the closed loop: every object coordinate agrees with <Hand>Manipulation to round-off."""
    units = {kind: Unit(hand_fmu_directory / f"{prefix}{kind}.fmu", kind) for kind in HAND_UNIT_KINDS}
    task, controller, hand, closed_loop = (units[k] for k in ["Task", "Controller", "Hand", "Manipulation"])
    coordinates = [n for n in closed_loop.real_outputs() if n.startswith("object.")]
    step, steps = hand.step_size, round(hand.stop_time / hand.step_size)
    largest = 0.0
    try:
        for k in range(steps):
            time = k * step
            controller.set(task.get(task.real_outputs()))
            controller.set(hand.get(hand.real_outputs()))
            hand.set(controller.get(controller.real_outputs()))
            measured, reference = hand.get(coordinates), closed_loop.get(coordinates)
            largest = max(largest, *(abs(measured[n] - reference[n]) for n in coordinates))
            for unit in units.values():
                unit.slave.doStep(currentCommunicationPoint=time, communicationStepSize=step)
    finally:
        for unit in units.values():
            unit.close()
    assert largest <= 1e-12, f"{prefix}: co-simulation differs from the closed loop by {largest}"


def tracking_errors(fmu: Path, start_values: dict) -> dict:
    result = fmpy.simulate_fmu(str(fmu), start_values=start_values)
    coordinates = [n.split(".", 1)[1] for n in result.dtype.names if n.startswith("object.")]
    return {c: float(np.max(np.abs(result[f"object.{c}"] - result[f"desired.{c}"]))) for c in coordinates}


def test_planar_three_finger_hand_needs_the_gamma_compensation(hand_fmu_directory):
    """Translation in x, y and rotation rz: with model gamma the errors are 1e-7 m / 2e-6 rad;
    without it 2e-5 m / 3.5e-4 rad (measured). Require a factor 20 in every coordinate."""
    fmu = hand_fmu_directory / "PlanarThreeFingerManipulation.fmu"
    compensated, uncompensated = tracking_errors(fmu, {"gamma_mode": 1}), tracking_errors(fmu, {"gamma_mode": 0})
    assert set(compensated) == {"x", "y", "rz"}
    assert compensated["x"] < 1e-6 and compensated["y"] < 1e-6 and compensated["rz"] < 1e-5, compensated
    for coordinate, error in compensated.items():
        assert uncompensated[coordinate] > 20 * error, (coordinate, compensated, uncompensated)


def test_spatial_hand_reports_the_friction_margin_and_the_slip_risk(hand_fmu_directory):
    """Held against gravity with mu = 0.8 the margin stays near 0.73 (measured); with mu = 0.2
    the tangential load exceeds the cone: negative margin and slip risk on every fingertip."""
    fmu = str(hand_fmu_directory / "SpatialThreeFingerManipulation.fmu")
    fingers = (1, 2, 3)
    held = fmpy.simulate_fmu(fmu)
    assert all(np.min(held[f"finger[{i}].friction_margin"]) > 0.5 for i in fingers)
    assert not any(np.any(held[f"finger[{i}].slip_risk"]) for i in fingers)
    slipping = fmpy.simulate_fmu(fmu, start_values={f"finger[{i}].friction": 0.2 for i in fingers})
    assert all(np.min(slipping[f"finger[{i}].friction_margin"]) < 0 for i in fingers)
    assert all(np.any(slipping[f"finger[{i}].slip_risk"]) for i in fingers)
    assert abs(held["object.z"][-1] - held["desired.z"][-1]) < 1e-6
