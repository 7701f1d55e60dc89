"""Directional derivatives in Co-Simulation through an independent importer (issue 12):
providesDirectionalDerivative(s) is true on the CoSimulation interfaces of SoftFingerHand,
SoftFingerController and every generated <Hand>Hand, in FMI 2.0 and FMI 3.0 (fmpy reads the FMI 2 flag; it parses no FMI 3
one, so that is read from the XML), and fmpy's getDirectionalDerivative answers, for every
output with the inputs its ModelStructure dependencies list (as fmpy parses them), the central
differences of the outputs through fmpy's own set and get calls: the controller at a sample
instant with random inputs in every gamma mode, the hands after a step with random torques. The
outputs are affine in those inputs there, so the differences carry round-off only. Every pair,
the states' columns and the misuse are checked in fmu/tests/directional_derivatives.rs (the
paper's units) and fmu/tests/me_master.rs (the generated hands)."""

import xml.etree.ElementTree as ElementTree
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from conftest import SHIPPED_HANDS

STANDARDS = ["2.0", "3.0"]
STEP = 1e-6


class Slave:
    """An initialized Co-Simulation instance through fmpy, for either standard."""

    def __init__(self, fmu_directory, identifier, standard, integers=None):
        fmi3 = standard == "3.0"
        path = str(fmu_directory / ("fmi3" if fmi3 else "") / f"{identifier}.fmu")
        self.description = read_model_description(path)
        self.variables = {v.name: v for v in self.description.modelVariables}
        kind = FMU3Slave if fmi3 else FMU2Slave
        directory = extract(path)
        if fmi3:
            element = ElementTree.parse(Path(directory) / "modelDescription.xml").getroot().find("CoSimulation")
            self.provides_directional_derivatives = element.get("providesDirectionalDerivatives") == "true"
        else:
            self.provides_directional_derivatives = self.description.coSimulation.providesDirectionalDerivative
        self.fmu = kind(guid=self.description.guid, unzipDirectory=directory, modelIdentifier=identifier, instanceName="derivatives")
        self.fmi3 = fmi3
        self.fmu.instantiate()
        if not fmi3:
            self.fmu.setupExperiment(startTime=0.0)
        for name, value in (integers or {}).items():
            (self.fmu.setInt32 if fmi3 else self.fmu.setInteger)([self.reference(name)], [value])
        if fmi3:
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def reference(self, name):
        return self.variables[name].valueReference

    def set_reals(self, references, values):
        (self.fmu.setFloat64 if self.fmi3 else self.fmu.setReal)(references, list(values))

    def reals(self, references):
        return np.array((self.fmu.getFloat64 if self.fmi3 else self.fmu.getReal)(references))

    def declared_input_pairs(self):
        """Each Real output with the Real inputs among its declared dependencies."""
        real = ("Float64", "Real")
        pairs = []
        for unknown in self.description.outputs:
            if unknown.variable.type not in real:
                continue
            inputs = [v.valueReference for v in unknown.dependencies if v.causality == "input" and v.type in real]
            if inputs:
                pairs.append((unknown.variable.valueReference, inputs))
        return pairs

    def check_against_central_differences(self, inputs, values):
        """Every declared output / input pair against the central difference at `values`."""
        pairs = self.declared_input_pairs()
        assert pairs
        for unknown, knowns in pairs:
            row = []
            for known in knowns:
                index = inputs.index(known)
                up, down = np.array(values, dtype=float), np.array(values, dtype=float)
                up[index] += STEP
                down[index] -= STEP
                self.set_reals(inputs, up)
                high = self.reals([unknown])[0]
                self.set_reals(inputs, down)
                low = self.reals([unknown])[0]
                self.set_reals(inputs, values)
                exact = self.fmu.getDirectionalDerivative([unknown], [known], [1.0])[0]
                row.append((known, exact, (high - low) / (2 * STEP)))
            scale = max(abs(exact) for _, exact, _ in row)
            for known, exact, central in row:
                assert abs(exact - central) <= 1e-6 * scale, (unknown, known, exact, central)

    def finish(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


@pytest.mark.parametrize("standard", STANDARDS, ids=lambda standard: f"FMI{standard}")
@pytest.mark.parametrize("gamma_mode", [0, 1, 2, 3])
def test_the_controller_answers_its_jacobian_at_a_sample(fmu_directory, standard, gamma_mode):
    random = np.random.default_rng(33 + gamma_mode)
    controller = Slave(fmu_directory, "SoftFingerController", standard, {"gamma_mode": gamma_mode})
    assert controller.provides_directional_derivatives
    names = ["x_o", "v_o", "phi_dot[1]", "phi_dot[2]", "f_c[1]", "f_c[2]", "x_d", "v_d", "a_d"]
    inputs = [controller.reference(name) for name in names]
    controller.fmu.setBoolean([controller.reference("contact[1]"), controller.reference("contact[2]")], [True, True])
    for _ in range(10):
        values = random.uniform([-1e-3, -0.03, -200, -200, 0.5, -5, -1e-3, 0, -0.1], [1e-3, 0.03, 200, 200, 5, -0.5, 1e-3, 0.03, 0.1])
        controller.set_reals(inputs, values)
        controller.check_against_central_differences(inputs, list(values))
    controller.finish()


@pytest.mark.parametrize("standard", STANDARDS, ids=lambda standard: f"FMI{standard}")
def test_the_hand_answers_its_feedthrough_after_a_step(fmu_directory, standard):
    random = np.random.default_rng(34)
    hand = Slave(fmu_directory, "SoftFingerHand", standard)
    assert hand.provides_directional_derivatives
    torques = [hand.reference("tau[1]"), hand.reference("tau[2]")]
    time = 0.0
    for _ in range(10):
        hand.set_reals(torques, random.uniform(-1e-4, 1e-4, 2) + [2e-4, -2e-4])
        hand.fmu.doStep(currentCommunicationPoint=time, communicationStepSize=0.002)
        time += 0.002
        values = list(random.uniform(-0.5, 0.5, 2))
        hand.set_reals(torques, values)
        hand.check_against_central_differences(torques, values)
    hand.finish()


@pytest.mark.parametrize("standard", STANDARDS, ids=lambda standard: f"FMI{standard}")
@pytest.mark.parametrize("prefix", SHIPPED_HANDS.values())
def test_a_generated_hand_answers_its_feedthrough_after_a_step(hand_fmu_directory, standard, prefix):
    random = np.random.default_rng(35)
    hand = Slave(hand_fmu_directory, f"{prefix}Hand", standard)
    assert hand.provides_directional_derivatives
    torques = [v.valueReference for v in hand.description.modelVariables if v.causality == "input"]
    time = 0.0
    for _ in range(10):
        hand.fmu.doStep(currentCommunicationPoint=time, communicationStepSize=0.002)
        time += 0.002
        values = list(random.uniform(-0.05, 0.05, len(torques)))
        hand.set_reals(torques, values)
        hand.check_against_central_differences(torques, values)
    hand.finish()
