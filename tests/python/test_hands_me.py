"""FMI 2.0 and FMI 3.0 Model Exchange of the generated <Hand>Hand units (issue 12), every test in
both standards for every shipped hand: one FMU holding ME and CS that fmpy's validator accepts,
simulate_fmu runs as ME with CVode, and the plant integrated by fmpy's CVode equals the
Co-Simulation plant of the same FMU (the hand's adaptive integrator) driven by the same torques:
the <Hand>Manipulation closed loop's torques over the hand's task, held per control period, and
for the paper's hand those torques with a pull on finger 1 that opens both contacts. The object
pose agrees to 1e-9 m (position, plus the rotation difference times the distance of the
farthest contact point from the centre of mass) at every period, and every contact change is
located within 1 us of the CS plant's. The machinery is model_exchange_support.py's, shared
with test_me.py."""

import tomllib
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import HANDS, SHIPPED_HANDS
from model_exchange_support import POSITION_TOLERANCE, STANDARDS, Plant, compare

# CVode's relative tolerance for the generated hands: at 1e-12 the rotation of the planar and
# spatial hands' objects, which the recorded torques drive open loop, drifts by up to 3.6e-8 rad
# from the CS plant's over the task; at 1e-13 by 3.1e-9 rad (docs/fmi.md).
RELATIVE_TOLERANCE = 1e-13
POSE = ["object.position[1]", "object.position[2]", "object.position[3]", "object.orientation[1]", "object.orientation[2]", "object.orientation[3]", "object.orientation[4]"]
PREFIXES = {prefix: file for file, prefix in SHIPPED_HANDS.items()}


def reach(prefix):
    """The distance of the farthest contact point from the object's centre of mass (m)."""
    hand = tomllib.loads((HANDS / PREFIXES[prefix]).read_text())
    return max(np.linalg.norm(finger["contact"]["point"]) for finger in hand["fingers"])


def pose_distance(prefix):
    """The largest displacement of a point of the object within reach of its contacts between
    two pose histories (rows [p_o (m), q_o]): |p_o difference| + reach x rotation angle."""
    radius = reach(prefix)

    def distance(me, cs):
        angle = 4 * np.arcsin(np.minimum(np.linalg.norm(me[:, 3:] - cs[:, 3:], axis=1) / 2, 1))
        return np.max(np.linalg.norm(me[:, :3] - cs[:, :3], axis=1) + radius * angle)

    return distance


def hand_plant(fmu_directory, prefix, standard):
    path = fmu_directory / ("fmi3" if standard == "3.0" else "") / f"{prefix}Hand.fmu"
    description = fmpy.read_model_description(str(path))
    torques = [v.name for v in description.modelVariables if v.causality == "input" and v.name.endswith(".tau")]
    contacts = [v.name for v in description.modelVariables if v.causality == "output" and v.name.endswith(".contact")]
    return Plant(path, standard, torques, contacts, POSE)


@pytest.fixture(scope="module", params=[(prefix, standard) for prefix in PREFIXES for standard in STANDARDS], ids=lambda parameter: f"{parameter[0]}-FMI{parameter[1]}")
def hand(hand_fmu_directory, request):
    prefix, standard = request.param
    return prefix, hand_plant(hand_fmu_directory, prefix, standard)


def closed_loop(fmu_directory, prefix, plant):
    """The closed-loop unit's torques (row k: tau_k, held over [t_k, t_k+1)) and its object.x."""
    names = plant.torque_names
    result = fmpy.simulate_fmu(str(fmu_directory / f"{prefix}Manipulation.fmu"), output_interval=plant.period, output=["object.x", *names])
    return np.column_stack([result[name] for name in names])[:-1], result["object.x"][1:]


def test_fmpy_finds_no_problem_in_the_hand_holding_both_interfaces(hand):
    prefix, plant = hand
    assert validate_fmu(plant.path) == []
    description = plant.description
    assert description.modelExchange is not None and description.coSimulation is not None
    # fmpy parses the FMI 2 flag only: read both standards' from the XML.
    root = ElementTree.parse(Path(plant.directory) / "modelDescription.xml").getroot()
    flag = "providesDirectionalDerivatives" if plant.standard == "3.0" else "providesDirectionalDerivative"
    assert [root.find(interface).get(flag) for interface in ("ModelExchange", "CoSimulation")] == ["true", "true"]
    joints, fingers = len(plant.torque), len(plant.contact)
    # The general plant's state vector: phi, phi_dot, p_o, q_o, v_o, omega_o, psi.
    assert description.numberOfContinuousStates == 2 * joints + 13 + fingers
    assert description.numberOfEventIndicators == 2 * fingers
    states = [derivative.variable.derivative.name for derivative in description.derivatives]
    assert states[2 * joints:2 * joints + 7] == POSE
    assert states[-fingers:] == [f"finger[{i}].deformation[4]" for i in range(1, fingers + 1)]
    assert fingers == {"KimTwoFinger": 2}.get(prefix, 3)


def test_simulate_fmu_runs_the_hand_as_model_exchange_with_cvode(hand):
    """With its start values (no torque) the hand lets the object go or fall: simulate_fmu's own
    ME loop with CVode runs it and follows the CS plant at every T_c."""
    _, plant = hand
    settings = {"stop_time": 0.1, "output_interval": plant.period, "output": POSE}
    model_exchange_result = fmpy.simulate_fmu(plant.path, fmi_type="ModelExchange", solver="CVode", relative_tolerance=RELATIVE_TOLERANCE, **settings)
    co_simulation_result = fmpy.simulate_fmu(plant.path, fmi_type="CoSimulation", **settings)
    assert model_exchange_result["time"][-1] == pytest.approx(0.1)
    cs_times = co_simulation_result["time"]
    for name in POSE:
        me_at_samples = np.interp(cs_times, model_exchange_result["time"], model_exchange_result[name])
        assert np.max(np.abs(me_at_samples - co_simulation_result[name])) <= POSITION_TOLERANCE, name


def test_the_me_plant_under_cvode_is_the_cs_plant_over_the_task(hand_fmu_directory, hand):
    prefix, plant = hand
    torques, loop_x = closed_loop(hand_fmu_directory, prefix, plant)
    _, _, cs_positions = compare(plant, {}, torques, RELATIVE_TOLERANCE, pose_distance(prefix))
    # The recorded torques are the loop's: the CS plant they drive is the closed loop's plant.
    assert np.max(np.abs(cs_positions[:, 0] - loop_x)) <= 1e-12


@pytest.mark.parametrize("standard", STANDARDS, ids=lambda standard: f"FMI{standard}")
def test_contact_opening_events_are_located_within_a_microsecond(hand_fmu_directory, standard):
    """The paper's hand with the loop's torques and finger 1 pulled back by 1 N m at its motor
    (1/D on the joint) over [0.1, 0.13) s: fingertip 1 lets go, the object flies off and
    fingertip 2 lets go too, located by the compression and force indicators together (no
    damper)."""
    prefix = "KimTwoFinger"
    plant = hand_plant(hand_fmu_directory, prefix, standard)
    torques, _ = closed_loop(hand_fmu_directory, prefix, plant)
    torques = torques.copy()
    transmission = tomllib.loads((HANDS / PREFIXES[prefix]).read_text())["fingers"][0]["joints"][0]["transmission"]
    torques[round(0.1 / plant.period):round(0.13 / plant.period), 0] -= 1.0 / transmission
    cs_events, changes, _ = compare(plant, {}, torques, RELATIVE_TOLERANCE, pose_distance(prefix))
    assert [event[1:] for event in cs_events] == [([True, True], [False, True]), ([False, True], [False, False])]
    # Indicators 2i and 2i+1 (0-based) are fingertip i's compression and compressive force.
    assert changes[0][3] == [0, 1]
