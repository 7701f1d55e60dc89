"""The reference results that fmu-build writes in the FMI cross-check layout, one tree per FMI
version (2.0, 3.0) and interface (cs, me): fmpy's validate_vendor_repo finds no problem, the
Model Exchange trees hold exactly the units that declare Model Exchange, and every FMU simulated
with its _in.csv and _ref.opt reproduces its _ref.csv: to 1e-12 on every column in
Co-Simulation, and within ME_RELATIVE_TOLERANCE of each column's largest magnitude (x_o within
ME_POSITION_TOLERANCE, contact exactly) under fmpy's CVode in Model Exchange. (fmpy's
validate_result needs scipy, which the test environment does not install, so the comparison is
done here, and stricter.)"""

import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, instantiate_fmu, read_model_description, simulate_fmu
from fmpy.cross_check.validate_vendor_repo import read_csv
from fmpy.util import read_ref_opt_file

from conftest import REPOSITORY, UNITS, target_directory

TOLERANCE = 1e-12
# Model Exchange: CVode at the _ref.opt's RelTol 1e-12 (absolute tolerance RelTol times each
# state's nominal, 1 cm and 1 cm/s) restarts at the 800 torque steps, and its local errors add up
# over them: fmpy's simulate_fmu with those settings ends 6e-9 m off in x_o and 1.7e-6 of the
# column's largest value off in the worst column (a_o, which the stiff contact springs amplify),
# the same in both standards. The bounds keep a factor of about 2 and 6 over that.
ME_POSITION_TOLERANCE = 1e-8  # m
ME_RELATIVE_TOLERANCE = 1e-5
# (FMI version, interface, platform directory): the rules' linux64 for 2.0, the FMI 3.0
# platform tuple for 3.0, which the rules do not cover.
TREES = [("2.0", "cs", "linux64"), ("3.0", "cs", "x86_64-linux"), ("2.0", "me", "linux64"), ("3.0", "me", "x86_64-linux")]
CO_SIMULATION_TREES = [tree for tree in TREES if tree[1] == "cs"]
MODEL_EXCHANGE_TREES = [tree for tree in TREES if tree[1] == "me"]


def crate_version() -> str:
    with open(REPOSITORY / "fmu-build" / "Cargo.toml", "rb") as file:
        return tomllib.load(file)["package"]["version"]


@pytest.fixture(scope="session")
def cross_check_directory(fmu_directory) -> Path:
    """<target>/cross-check, written by fmu-build together with the FMUs."""
    directory = target_directory() / "cross-check"
    assert directory.is_dir(), f"fmu-build wrote no {directory}"
    return directory


def tree_directory(root: Path, tree) -> Path:
    version, interface, platform = tree
    return root / "fmus" / version / interface / platform / "softfinger" / crate_version()


def model_directory(root: Path, tree, model: str) -> Path:
    return tree_directory(root, tree) / model


def model_exchange_units(fmu_directory) -> list:
    """The units whose FMI 2.0 FMU declares Model Exchange."""
    return [unit for unit in UNITS if read_model_description(str(fmu_directory / f"{unit}.fmu")).modelExchange is not None]


def models_of(fmu_directory, tree) -> list:
    return UNITS if tree[1] == "cs" else model_exchange_units(fmu_directory)


def test_validate_vendor_repo_finds_no_problem(fmu_directory, cross_check_directory):
    result = subprocess.run(
        [sys.executable, "-m", "fmpy.cross_check.validate_vendor_repo", str(cross_check_directory)],
        capture_output=True,
        text=True,
    )
    count = sum(len(models_of(fmu_directory, tree)) for tree in TREES)
    assert "0 problems found" in result.stdout, result.stdout + result.stderr
    assert f"Validated {count} FMUs" in result.stdout, result.stdout
    assert result.returncode == 0, result.stdout + result.stderr


@pytest.mark.parametrize("tree", TREES, ids=lambda tree: "/".join(tree[:2]))
def test_each_tree_holds_the_units_of_its_interface_in_its_standard(fmu_directory, cross_check_directory, tree):
    models = models_of(fmu_directory, tree)
    assert sorted(path.name for path in tree_directory(cross_check_directory, tree).iterdir()) == sorted(models)
    if tree[1] == "me":
        assert "SoftFingerHand" in models
    for model in models:
        description = read_model_description(str(model_directory(cross_check_directory, tree, model) / f"{model}.fmu"))
        assert description.fmiVersion == tree[0]
        assert (description.modelExchange if tree[1] == "me" else description.coSimulation) is not None


def load(root: Path, tree, model: str):
    directory = model_directory(root, tree, model)
    reference = read_csv(directory / f"{model}_ref.csv")
    options = read_ref_opt_file(str(directory / f"{model}_ref.opt"))
    input_file = directory / f"{model}_in.csv"
    inputs = read_csv(input_file) if input_file.is_file() else None
    return directory / f"{model}.fmu", reference, options, inputs


def deviations(result, reference, names=None) -> dict:
    """The largest absolute difference in each column `names` (every column of the reference by
    default)."""
    assert len(result) == len(reference), (len(result), len(reference))
    names = reference.dtype.names if names is None else names
    return {name: float(np.max(np.abs(np.asarray(result[name], dtype=float) - reference[name]))) for name in names}


def worst_deviation(result, reference, names=None) -> tuple:
    """Largest absolute difference over the columns `names`, and its column."""
    return max((deviation, name) for name, deviation in deviations(result, reference, names).items())


def feedthrough_outputs(fmu) -> set:
    """The outputs that depend directly on an input (the hand's finger accelerations a_f)."""
    description = read_model_description(str(fmu))
    return {unknown.variable.name for unknown in description.outputs if any(known.causality == "input" for known in unknown.dependencies)}


# fmpy's simulate_fmu reads the outputs at t_k before it sets the inputs of row t_k, so for the
# controller's direct feedthrough it records the outputs for the previous row's inputs; the
# controller is checked through the importer below, which sets the inputs first. So are the
# other units' outputs with direct feedthrough, which are left out here.
WITHOUT_FEEDTHROUGH = [unit for unit in UNITS if unit != "SoftFingerController"]


@pytest.mark.parametrize("tree", CO_SIMULATION_TREES, ids=lambda tree: tree[0])
@pytest.mark.parametrize("model", WITHOUT_FEEDTHROUGH)
def test_fmpy_simulation_reproduces_the_reference(cross_check_directory, tree, model):
    """fmpy's simulate_fmu with the _in.csv and the _ref.opt settings."""
    fmu, reference, options, inputs = load(cross_check_directory, tree, model)
    feedthrough = feedthrough_outputs(fmu)
    names = [name for name in reference.dtype.names[1:] if name not in feedthrough]
    result = simulate_fmu(
        str(fmu),
        fmi_type="CoSimulation",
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


class Importer:
    """An initialized Co-Simulation instance through fmpy's FMU2Slave or FMU3Slave, with the
    value getters and setters of both standards under one name."""

    def __init__(self, fmu, options):
        description = read_model_description(str(fmu))
        self.fmi3 = description.fmiVersion == "3.0"
        self.variables = {variable.name: variable for variable in description.modelVariables}
        self.unit = instantiate_fmu(extract(str(fmu)), description, fmi_type="CoSimulation")
        if self.fmi3:
            self.unit.enterInitializationMode(tolerance=options["RelTol"], startTime=options["StartTime"], stopTime=options["StopTime"])
        else:
            self.unit.setupExperiment(tolerance=options["RelTol"], startTime=options["StartTime"], stopTime=options["StopTime"])
            self.unit.enterInitializationMode()
        self.unit.exitInitializationMode()

    def set(self, name, value):
        variable = self.variables[name]
        if variable.type == "Boolean":
            self.unit.setBoolean([variable.valueReference], [bool(value)])
        else:
            (self.unit.setFloat64 if self.fmi3 else self.unit.setReal)([variable.valueReference], [float(value)])

    def get(self, name) -> float:
        variable = self.variables[name]
        if variable.type == "Boolean":
            return 1.0 if self.unit.getBoolean([variable.valueReference])[0] else 0.0
        return (self.unit.getFloat64 if self.fmi3 else self.unit.getReal)([variable.valueReference])[0]

    def finish(self):
        self.unit.terminate()
        self.unit.freeInstance()


@pytest.mark.parametrize("tree", CO_SIMULATION_TREES, ids=lambda tree: tree[0])
@pytest.mark.parametrize("model", UNITS)
def test_setting_the_inputs_at_each_communication_point_reproduces_the_reference(cross_check_directory, tree, model):
    """An importer that sets the inputs of row t_k at the communication point t_k, then reads
    the outputs, then steps to t_k + StepSize."""
    fmu, reference, options, inputs = load(cross_check_directory, tree, model)
    importer = Importer(fmu, options)
    step = options["StepSize"]
    rows = []
    for index, time in enumerate(reference["time"]):
        if inputs is not None:
            assert inputs["time"][index] == time
            for name in inputs.dtype.names[1:]:
                importer.set(name, inputs[name][index])
        rows.append((time, *(importer.get(name) for name in reference.dtype.names[1:])))
        if index + 1 < len(reference):
            importer.unit.doStep(options["StartTime"] + index * step, step)
    importer.finish()
    result = np.array(rows, dtype=reference.dtype)
    deviation, name = worst_deviation(result, reference)
    assert deviation <= TOLERANCE, (name, deviation)


@pytest.mark.parametrize("tree", MODEL_EXCHANGE_TREES, ids=lambda tree: tree[0])
def test_cvode_reproduces_the_model_exchange_reference(fmu_directory, cross_check_directory, tree):
    """fmpy's simulate_fmu as Model Exchange with its CVode, the _ref.opt's RelTol and output
    interval, and the _in.csv (its repeated instants are input events: the torques step there).
    Rows are recorded at the output instants only (after each event)."""
    for model in models_of(fmu_directory, tree):
        fmu, reference, options, inputs = load(cross_check_directory, tree, model)
        assert options["StepSize"] == 0.0, "a variable-step solver"
        result = simulate_fmu(
            str(fmu),
            fmi_type="ModelExchange",
            solver="CVode",
            start_time=options["StartTime"],
            stop_time=options["StopTime"],
            relative_tolerance=options["RelTol"],
            output_interval=options["OutputIntervalLength"],
            record_events=False,
            input=inputs,
            output=list(reference.dtype.names[1:]),
        )
        assert np.array_equal(result["time"], reference["time"])
        differences = deviations(result, reference, reference.dtype.names[1:])
        assert differences["x_o"] <= ME_POSITION_TOLERANCE, differences["x_o"]
        for name, difference in differences.items():
            if name.startswith("contact["):
                assert difference == 0.0, name
            else:
                assert difference <= ME_RELATIVE_TOLERANCE * np.max(np.abs(reference[name])), (model, name, difference)
