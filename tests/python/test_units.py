"""Every unit passes fmpy's validation, its committed modelDescription.xml passes the official
FMI 2.0 XSD, and the closed loop run through fmpy reproduces the core's per-sample output."""

import shutil
import subprocess
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import REPOSITORY, SCENARIOS, UNITS, core_run, load_scenario, start_values

SCHEMA = Path(fmpy.__file__).parent / "schema" / "fmi2" / "fmi2ModelDescription.xsd"
METRES = ["x_o", "x_d", "e_o", "x_f[1]", "x_f[2]", "d[1]", "d[2]"]


@pytest.mark.parametrize("unit", UNITS)
def test_fmpy_finds_no_problem(fmu_directory, unit):
    assert validate_fmu(str(fmu_directory / f"{unit}.fmu")) == []


@pytest.mark.parametrize("unit", UNITS)
def test_committed_model_description_passes_the_official_schema(unit):
    xmllint = shutil.which("xmllint")
    assert xmllint, "xmllint is missing: run scripts/install-system-deps"
    document = REPOSITORY / "modelDescription" / f"{unit}.xml"
    result = subprocess.run([xmllint, "--noout", "--schema", str(SCHEMA), str(document)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr


@pytest.mark.parametrize("scenario", sorted(SCENARIOS.glob("case-*.toml")), ids=lambda path: path.stem)
def test_closed_loop_fmu_reproduces_the_core(fmu_directory, softfinger_cli, tmp_path, scenario):
    reference = core_run(softfinger_cli, scenario, tmp_path)
    settings = load_scenario(scenario)
    period = settings["parameters"]["T_c"]
    names = [name for name in reference if name != "time"]
    result = fmpy.simulate_fmu(
        str(fmu_directory / "SoftFingerManipulation.fmu"),
        start_values=start_values(settings),
        stop_time=settings["t_stop"],
        output_interval=period,
        output=names,
    )
    assert len(result) == len(reference["time"])
    assert np.max(np.abs(result["time"] - reference["time"])) < 1e-12
    worst_metres = max(np.max(np.abs(result[name] - reference[name])) for name in METRES)
    assert worst_metres <= 1e-12, f"{scenario.stem}: {worst_metres} m"
    for name in names:
        if np.all(np.isfinite(reference[name])):
            assert np.array_equal(result[name].astype(float), reference[name]), name
