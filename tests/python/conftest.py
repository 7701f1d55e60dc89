"""Shared set-up of the FMU tests: where the built FMUs are, the core's reference runs, and a
scenario file's parameters (read by the core, through the `softfinger` package) as the
closed-loop FMU's start values (one vocabulary)."""

import csv
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import softfinger

REPOSITORY = Path(__file__).resolve().parents[2]
SCENARIOS = REPOSITORY / "examples" / "scenarios"
UNITS = ["SoftFingerManipulation", "SoftFingerHand", "SoftFingerController", "TrapezoidalTrajectory"]


def target_directory() -> Path:
    """Cargo's target directory: CARGO_TARGET_DIR or <repository>/target."""
    configured = os.environ.get("CARGO_TARGET_DIR")
    return Path(configured).resolve() if configured else REPOSITORY / "target"


@pytest.fixture(scope="session")
def fmu_directory() -> Path:
    """The FMUs and the SSP, built (or brought up to date) once per session by fmu-build."""
    subprocess.run(["cargo", "run", "--quiet", "--release", "-p", "fmu-build"], cwd=REPOSITORY, check=True, stdout=subprocess.DEVNULL)
    directory = target_directory() / "fmu"
    missing = [unit for unit in UNITS if not (directory / f"{unit}.fmu").is_file()]
    assert not missing and (directory / "SoftFingerSystem.ssp").is_file(), f"fmu-build wrote no {missing or 'SoftFingerSystem.ssp'} into {directory}"
    return directory


HANDS = REPOSITORY / "examples" / "hands"
# Model-identifier prefix of each shipped hand file's units (CamelCase of its `name`).
SHIPPED_HANDS = {
    "kim-two-finger.toml": "KimTwoFinger",
    "planar-three-finger.toml": "PlanarThreeFinger",
    "spatial-three-finger.toml": "SpatialThreeFinger",
}
HAND_UNIT_KINDS = ["Hand", "Controller", "Task", "Manipulation"]


@pytest.fixture(scope="session")
def hand_fmu_directory(fmu_directory) -> Path:
    """The FMUs of every shipped hand file, written by `fmu-build --hand FILE`."""
    arguments = []
    for file in SHIPPED_HANDS:
        arguments += ["--hand", str(HANDS / file)]
    subprocess.run(["cargo", "run", "--quiet", "--release", "-p", "fmu-build", "--", *arguments], cwd=REPOSITORY, check=True, stdout=subprocess.DEVNULL)
    missing = [f"{prefix}{kind}" for prefix in SHIPPED_HANDS.values() for kind in HAND_UNIT_KINDS if not (fmu_directory / f"{prefix}{kind}.fmu").is_file()]
    assert not missing, f"fmu-build --hand wrote no {missing} into {fmu_directory}"
    return fmu_directory


@pytest.fixture(scope="session")
def softfinger_binary() -> Path:
    """The core's CLI, built in release mode when missing."""
    binary = target_directory() / "release" / "softfinger"
    if not binary.is_file():
        subprocess.run(
            ["cargo", "build", "--release", "--bin", "softfinger"],
            cwd=REPOSITORY,
            check=True,
        )
    return binary


def load_scenario(path: Path) -> dict:
    """The scenario as the core reads it (name, t_stop, parameters by vocabulary name, ...)."""
    return softfinger.scenario(path)


def start_values(scenario: dict) -> dict:
    """The SoftFingerManipulation start values for a scenario: the core's parameters, whose names
    are the FMU's (gamma_mode as the Integer the FMU declares)."""
    assert scenario["parameters"]["x_start"] == 0.0, "the FMU starts at x_o = 0"
    return {**scenario["parameters"], "gamma_mode": int(scenario["parameters"]["gamma_mode"])}


def core_run(binary: Path, scenario: Path, directory: Path) -> dict:
    """The core's per-sample output for a scenario, column name -> array."""
    output = directory / f"{scenario.stem}.csv"
    subprocess.run([str(binary), "run", str(scenario), "--csv", str(output)], check=True, capture_output=True)
    with open(output, newline="") as file:
        rows = list(csv.reader(file))
    header, body = rows[0], np.array(rows[1:], dtype=float)
    return {name: body[:, column] for column, name in enumerate(header)}
