"""The reference results that fmu-build writes in the FMI cross-check layout: fmpy's
validate_vendor_repo finds no problem, and every FMU simulated with its _in.csv and _ref.opt
reproduces its _ref.csv to 1e-12 on every column. (fmpy's validate_result needs scipy, which the
test environment does not install, so the comparison is done here, and stricter.)"""

import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.cross_check.validate_vendor_repo import read_csv
from fmpy.fmi2 import FMU2Slave
from fmpy.util import read_ref_opt_file

from conftest import REPOSITORY, UNITS, target_directory

TOLERANCE = 1e-12


def crate_version() -> str:
    with open(REPOSITORY / "fmu-build" / "Cargo.toml", "rb") as file:
        return tomllib.load(file)["package"]["version"]


@pytest.fixture(scope="session")
def cross_check_directory(fmu_directory) -> Path:
    """<target>/cross-check, written by fmu-build together with the FMUs."""
    directory = target_directory() / "cross-check"
    assert directory.is_dir(), f"fmu-build wrote no {directory}"
    return directory


def model_directory(root: Path, model: str) -> Path:
    return root / "fmus" / "2.0" / "cs" / "linux64" / "softfinger" / crate_version() / model


def test_validate_vendor_repo_finds_no_problem(cross_check_directory):
    result = subprocess.run(
        [sys.executable, "-m", "fmpy.cross_check.validate_vendor_repo", str(cross_check_directory)],
        capture_output=True,
        text=True,
    )
    assert "0 problems found" in result.stdout, result.stdout + result.stderr
    assert f"Validated {len(UNITS)} FMUs" in result.stdout, result.stdout
    assert result.returncode == 0, result.stdout + result.stderr


def load(root: Path, model: str):
    directory = model_directory(root, model)
    reference = read_csv(directory / f"{model}_ref.csv")
    options = read_ref_opt_file(str(directory / f"{model}_ref.opt"))
    input_file = directory / f"{model}_in.csv"
    inputs = read_csv(input_file) if input_file.is_file() else None
    return directory / f"{model}.fmu", reference, options, inputs


def worst_deviation(result, reference, names=None) -> tuple:
    """Largest absolute difference over the columns `names` (every column of the reference by
    default), and its column."""
    assert len(result) == len(reference), (len(result), len(reference))
    names = reference.dtype.names if names is None else names
    return max((float(np.max(np.abs(np.asarray(result[name], dtype=float) - reference[name]))), name) for name in names)


def feedthrough_outputs(fmu) -> set:
    """The outputs that depend directly on an input (the hand's finger accelerations a_f)."""
    description = read_model_description(str(fmu))
    return {unknown.variable.name for unknown in description.outputs if any(known.causality == "input" for known in unknown.dependencies)}


# fmpy's simulate_fmu reads the outputs at t_k before it sets the inputs of row t_k, so for the
# controller's direct feedthrough it records the outputs for the previous row's inputs; the
# controller is checked through the importer below, which sets the inputs first. So are the
# other units' outputs with direct feedthrough, which are left out here.
WITHOUT_FEEDTHROUGH = [unit for unit in UNITS if unit != "SoftFingerController"]


@pytest.mark.parametrize("model", WITHOUT_FEEDTHROUGH)
def test_fmpy_simulation_reproduces_the_reference(cross_check_directory, model):
    """fmpy's simulate_fmu with the _in.csv and the _ref.opt settings."""
    fmu, reference, options, inputs = load(cross_check_directory, model)
    feedthrough = feedthrough_outputs(fmu)
    names = [name for name in reference.dtype.names[1:] if name not in feedthrough]
    result = simulate_fmu(
        str(fmu),
        start_time=options["StartTime"],
        stop_time=options["StopTime"],
        step_size=options["StepSize"],
        output_interval=options["StepSize"],
        relative_tolerance=options["RelTol"],
        input=inputs,
        output=names,
    )
    deviation, name = worst_deviation(result, reference, ["time", *names])
    assert deviation <= TOLERANCE, (name, deviation)


@pytest.mark.parametrize("model", UNITS)
def test_setting_the_inputs_at_each_communication_point_reproduces_the_reference(cross_check_directory, model):
    """An importer that sets the inputs of row t_k at the communication point t_k, then reads
    the outputs, then steps to t_k + StepSize."""
    fmu, reference, options, inputs = load(cross_check_directory, model)
    description = read_model_description(str(fmu))
    variables = {variable.name: variable for variable in description.modelVariables}
    unit = FMU2Slave(guid=description.guid, unzipDirectory=extract(str(fmu)), modelIdentifier=model, instanceName="importer")
    unit.instantiate()
    unit.setupExperiment(tolerance=options["RelTol"], startTime=options["StartTime"], stopTime=options["StopTime"])
    unit.enterInitializationMode()
    unit.exitInitializationMode()
    step = options["StepSize"]
    rows = []
    for index, time in enumerate(reference["time"]):
        if inputs is not None:
            assert inputs["time"][index] == time
            for name in inputs.dtype.names[1:]:
                variable = variables[name]
                if variable.type == "Boolean":
                    unit.setBoolean([variable.valueReference], [bool(inputs[name][index])])
                else:
                    unit.setReal([variable.valueReference], [float(inputs[name][index])])
        row = [time]
        for name in reference.dtype.names[1:]:
            variable = variables[name]
            if variable.type == "Boolean":
                row.append(1.0 if unit.getBoolean([variable.valueReference])[0] else 0.0)
            else:
                row.append(unit.getReal([variable.valueReference])[0])
        rows.append(tuple(row))
        if index + 1 < len(reference):
            unit.doStep(currentCommunicationPoint=options["StartTime"] + index * step, communicationStepSize=step)
    unit.terminate()
    unit.freeInstance()
    result = np.array(rows, dtype=reference.dtype)
    deviation, name = worst_deviation(result, reference)
    assert deviation <= TOLERANCE, (name, deviation)
