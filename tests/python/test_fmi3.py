"""The FMI 3.0 Co-Simulation units (target/fmu/fmi3/): fmpy's validator finds no problem in any
of them, their committed modelDescription.xml passes the official FMI 3.0 XSD, simulate_fmu
runs each unit (SoftFingerHandHIL against the hand emulator), and the FMI 3 units equal their FMI 2 twins bit for bit: the
closed-loop unit over cases A-E, the generated closed loops, and the three units of Fig. 2 in
Gauss-Seidel order at h = T_c."""

import shutil
import subprocess
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy import extract, instantiate_fmu, read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import HAND_UNIT_KINDS, REPOSITORY, SCENARIOS, SHIPPED_HANDS, UNITS, load_scenario, start_values
import test_hil
from test_hil import emulator, emulator_binary  # noqa: F401 (fixtures)
from test_system import CONNECTIONS, PERIOD, STOP, gauss_seidel_over_fmpy

SCHEMA = Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3ModelDescription.xsd"
PAPER_UNITS = UNITS + ["SoftFingerHandHIL"]
HAND_UNITS = [f"{prefix}{kind}" for prefix in SHIPPED_HANDS.values() for kind in HAND_UNIT_KINDS]
COMMITTED = sorted((REPOSITORY / "modelDescription" / "fmi3").rglob("*.xml"))


def fmi3(directory: Path, unit: str) -> str:
    return str(directory / "fmi3" / f"{unit}.fmu")


@pytest.mark.parametrize("unit", PAPER_UNITS)
def test_fmpy_finds_no_problem_in_the_paper_units(fmu_directory, unit):
    assert validate_fmu(fmi3(fmu_directory, unit)) == []
    assert read_model_description(fmi3(fmu_directory, unit)).fmiVersion == "3.0"


@pytest.mark.parametrize("unit", HAND_UNITS)
def test_fmpy_finds_no_problem_in_the_generated_units(hand_fmu_directory, unit):
    assert validate_fmu(fmi3(hand_fmu_directory, unit)) == []


def test_every_unit_has_a_committed_fmi3_model_description():
    names = {path.stem for path in COMMITTED}
    assert names == set(PAPER_UNITS + HAND_UNITS)


@pytest.mark.parametrize("document", COMMITTED, ids=lambda path: path.stem)
def test_committed_model_description_passes_the_official_schema(document):
    xmllint = shutil.which("xmllint")
    assert xmllint, "xmllint is missing: run scripts/install-system-deps"
    result = subprocess.run([xmllint, "--noout", "--schema", str(SCHEMA), str(document)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


def outputs_of(path: str) -> list[str]:
    return [v.name for v in read_model_description(path).modelVariables if v.causality == "output"]


def assert_bit_identical(first, second, names):
    assert len(first) == len(second)
    for name in ["time", *names]:
        assert np.array_equal(first[name], second[name], equal_nan=True), name


@pytest.mark.parametrize("unit", UNITS)
def test_simulate_fmu_runs_each_unit_as_its_fmi2_twin(fmu_directory, unit):
    """Every paper simulation unit through simulate_fmu with its defaults: every output at every
    T_c equals the FMI 2 unit's."""
    path = fmi3(fmu_directory, unit)
    names = outputs_of(path)
    run = lambda fmu: simulate_fmu(fmu, stop_time=0.2, output_interval=PERIOD, output=names)
    assert_bit_identical(run(path), run(str(fmu_directory / f"{unit}.fmu")), names)


@pytest.mark.parametrize("scenario", sorted(SCENARIOS.glob("case-*.toml")), ids=lambda path: path.stem)
def test_closed_loop_unit_equals_its_fmi2_twin(fmu_directory, scenario):
    settings = load_scenario(scenario)
    path = fmi3(fmu_directory, "SoftFingerManipulation")
    names = outputs_of(path)

    def run(fmu):
        return simulate_fmu(
            fmu,
            start_values=start_values(settings),
            stop_time=settings["t_stop"],
            output_interval=settings["parameters"]["T_c"],
            output=names,
        )

    assert_bit_identical(run(path), run(str(fmu_directory / "SoftFingerManipulation.fmu")), names)


@pytest.mark.parametrize("prefix", SHIPPED_HANDS.values())
def test_generated_units_run_as_their_fmi2_twins(hand_fmu_directory, prefix):
    """Each generated unit (resources/hand.toml read through FMI 3's resourcePath) over 0.1 s at
    its control period: every output equals the FMI 2 unit's."""
    for kind in HAND_UNIT_KINDS:
        unit = f"{prefix}{kind}"
        path = fmi3(hand_fmu_directory, unit)
        description = read_model_description(path)
        step = description.defaultExperiment.stepSize
        names = outputs_of(path)
        run = lambda fmu: simulate_fmu(fmu, stop_time=50 * float(step), output_interval=float(step), output=names)
        assert_bit_identical(run(path), run(str(hand_fmu_directory / f"{unit}.fmu")), names)


def test_simulate_fmu_runs_the_hil_unit_against_the_emulator(fmu_directory, emulator):
    """test_hil's checks of its FMI 2 run (no fault, no late step, the pad's grasp force), on the
    FMI 3 unit in fmi3/."""
    test_hil.test_simulate_fmu_runs_the_unit_against_the_emulator(fmu_directory / "fmi3", emulator)


def load_fmi3_unit(fmu_directory, identifier):
    """An instantiated FMI 3 unit and its variables by name: (value reference, type)."""
    path = fmi3(fmu_directory, identifier)
    description = read_model_description(path)
    unit = instantiate_fmu(extract(path), description, fmi_type="CoSimulation")
    variables = {v.name: (v.valueReference, v.type) for v in description.modelVariables}
    return unit, variables


def gauss_seidel_over_fmi3(fmu_directory, mode, step):
    """The Gauss-Seidel master of test_system over the FMI 3 units: the planner's and the hand's
    outputs go to the controller first, then the controller's torque to the hand, then all step."""
    units = {
        "trajectory": load_fmi3_unit(fmu_directory, "TrapezoidalTrajectory"),
        "controller": load_fmi3_unit(fmu_directory, "SoftFingerController"),
        "hand": load_fmi3_unit(fmu_directory, "SoftFingerHand"),
    }
    for name, (unit, variables) in units.items():
        if name == "controller":
            unit.setInt32([variables["gamma_mode"][0]], [mode])
        unit.enterInitializationMode(startTime=0.0)
        unit.exitInitializationMode()

    def transfer(start, start_name, end, end_name):
        (source, source_variables), (sink, sink_variables) = units[start], units[end]
        (reference, kind), (target, _) = source_variables[start_name], sink_variables[end_name]
        if kind == "Float64":
            sink.setFloat64([target], source.getFloat64([reference]))
        else:
            sink.setBoolean([target], source.getBoolean([reference]))

    to_controller = [c for c in CONNECTIONS if c[2] == "controller"]
    to_hand = [c for c in CONNECTIONS if c[2] == "hand"]
    samples = []
    for index in range(round(STOP / step)):
        for connection in to_controller + to_hand:
            transfer(*connection)
        for unit, _ in units.values():
            event, terminate, early, last = unit.doStep(currentCommunicationPoint=index * step, communicationStepSize=step)
            assert not (event or terminate or early) and last == index * step + step
        samples.append(units["hand"][0].getFloat64([units["hand"][1]["x_o"][0]])[0])
    for unit, _ in units.values():
        unit.terminate()
        unit.freeInstance()
    return samples


@pytest.mark.parametrize("mode", [0, 1, 2])
def test_gauss_seidel_system_of_fmi3_units_equals_fmi2_bit_for_bit(fmu_directory, mode):
    fmi3_samples = gauss_seidel_over_fmi3(fmu_directory, mode, PERIOD)
    fmi2_samples = gauss_seidel_over_fmpy(fmu_directory, mode, PERIOD)
    assert len(fmi3_samples) == len(fmi2_samples) == round(STOP / PERIOD)
    assert np.array_equal(np.array(fmi3_samples), np.array(fmi2_samples))
