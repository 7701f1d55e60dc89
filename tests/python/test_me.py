"""FMI 2.0 and FMI 3.0 Model Exchange of SoftFingerHand (issue 12), every test in both
standards: one FMU holding ME and CS that fmpy's validator accepts, simulate_fmu runs as ME
with CVode, and the plant integrated by fmpy's CVode equals the Co-Simulation plant (exact
propagators) of the same FMU driven by the same torques: the closed loop's
torques of each paper case, held per control period, and those torques with a pull on finger 1
that opens the contacts (in case D the damper brings the force to zero before the deformation).
|x_o(ME) - x_o(CS)| <= 1e-9 m at every sample, and every contact change is located within 1 us
of the CS plant's (found there by bisection of the step with FMU states). The machinery is shared with
the generated hands' test, test_hands_me.py, in model_exchange_support.py."""

from ctypes import POINTER, c_double

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import SCENARIOS, UNITS, load_scenario, start_values
from model_exchange_support import POSITION_TOLERANCE, RELATIVE_TOLERANCE, STANDARDS, Instance, Plant, compare

PERIOD = 0.002
PAPER_CASES = sorted(SCENARIOS.glob("case-*.toml"))


@pytest.fixture(scope="module", params=STANDARDS, ids=lambda standard: f"FMI{standard}")
def hand(fmu_directory, request):
    path = fmu_directory / ("fmi3" if request.param == "3.0" else "") / "SoftFingerHand.fmu"
    return Plant(path, request.param, ["tau[1]", "tau[2]"], ["contact[1]", "contact[2]"], ["x_o"])


def closed_loop(fmu_directory, settings):
    """The closed-loop unit's torques (row k: tau_k, held over [t_k, t_k+1)) and its x_o."""
    result = simulate_fmu(str(fmu_directory / "SoftFingerManipulation.fmu"), start_values=start_values(settings), stop_time=settings["t_stop"], output_interval=PERIOD, output=["x_o", "tau[1]", "tau[2]"])
    return np.column_stack([result["tau[1]"], result["tau[2]"]])[:-1], result["x_o"][1:]


def test_fmpy_finds_no_problem_in_the_hand_holding_both_interfaces(fmu_directory, hand):
    assert validate_fmu(hand.path) == []
    description = hand.description
    assert description.modelExchange is not None and description.coSimulation is not None
    assert (description.numberOfContinuousStates, description.numberOfEventIndicators) == (6, 4)
    derivatives = [variable.name for variable in description.modelVariables if variable.derivative is not None]
    assert derivatives == ["v_o", "a_o", "v_f[1]", "v_f[2]", "a_f[1]", "a_f[2]"]
    directory = fmu_directory / ("fmi3" if hand.standard == "3.0" else "")
    for unit in UNITS:
        if unit != "SoftFingerHand":
            assert read_model_description(str(directory / f"{unit}.fmu")).modelExchange is None, unit


def test_simulate_fmu_runs_the_hand_as_model_exchange_with_cvode(hand):
    """A constant torque on finger 1 pushes the grasped object: simulate_fmu's own ME loop with
    CVode follows the CS plant at every T_c."""
    settings = {"start_values": {"tau[1]": 0.05}, "stop_time": 0.2, "output_interval": PERIOD, "output": ["x_o", "contact[1]"]}
    model_exchange_result = simulate_fmu(hand.path, fmi_type="ModelExchange", solver="CVode", relative_tolerance=RELATIVE_TOLERANCE, **settings)
    co_simulation_result = simulate_fmu(hand.path, fmi_type="CoSimulation", **settings)
    assert np.max(np.abs(co_simulation_result["x_o"])) > 1e-4, "the object moves"
    cs_times = co_simulation_result["time"]
    me_at_samples = np.interp(cs_times, model_exchange_result["time"], model_exchange_result["x_o"])
    assert np.max(np.abs(me_at_samples - co_simulation_result["x_o"])) <= POSITION_TOLERANCE


@pytest.mark.parametrize("scenario", PAPER_CASES, ids=lambda path: path.stem)
def test_the_me_plant_under_cvode_is_the_cs_plant_over_the_paper_cases(fmu_directory, hand, scenario):
    settings = load_scenario(scenario)
    torques, loop_positions = closed_loop(fmu_directory, settings)
    _, _, cs_positions = compare(hand, hand.parameters(start_values(settings)), torques)
    # The recorded torques are the loop's: the CS plant they drive is the closed loop's plant.
    assert np.max(np.abs(cs_positions[:, 0] - loop_positions)) <= 1e-12


@pytest.mark.parametrize("case", ["case-a.toml", "case-d.toml"])
def test_contact_opening_events_are_located_within_a_microsecond(fmu_directory, hand, case):
    """The loop's torques with finger 1 pulled back by 1 N m over [0.1, 0.13) s: fingertip 1
    lets go, the object flies off and fingertip 2 lets go too. Without damping (case A) the
    deformation and the force reach zero together; with it (case D) the force first."""
    settings = load_scenario(SCENARIOS / case)
    torques, _ = closed_loop(fmu_directory, settings)
    torques = torques.copy()
    torques[round(0.1 / PERIOD):round(0.13 / PERIOD), 0] -= 1.0
    cs_events, changes, _ = compare(hand, hand.parameters(start_values(settings)), torques)
    assert [event[1:] for event in cs_events] == [([True, True], [False, True]), ([False, True], [False, False])]
    first_opening_indicators = changes[0][3]
    # Indicators 2i and 2i+1 (0-based) are fingertip i's compression and compressive force.
    assert first_opening_indicators == ([1] if case == "case-d.toml" else [0, 1])


def pointer(array):
    """The data of a float64 array as fmpy's state functions take it."""
    return array.ctypes.data_as(POINTER(c_double))


def test_directional_derivatives_are_the_central_differences(hand):
    """d(derivatives)/d(states, torques) from the FMU's directional derivatives equal central
    finite differences of its derivatives within 1e-6 relative, at 10 random states in each of
    two contact sets: both fingertips touching, and fingertip 1 off (taken at an event)."""
    description = hand.description
    states = len(description.derivatives)
    derivatives = [unknown.variable.valueReference for unknown in description.derivatives]
    state_references = [unknown.variable.derivative.valueReference for unknown in description.derivatives]
    random = np.random.default_rng(12)
    for finger_off in (False, True):
        unit = Instance(hand, True, "jacobian", {})
        fmu = unit.fmu
        unit.event_iteration()
        x = np.zeros(states)
        fmu.getContinuousStates(pointer(x), states)
        if finger_off:
            x[0] -= 0.01
            fmu.setContinuousStates(pointer(x), states)
            fmu.enterEventMode()
            unit.event_iteration()
        assert unit.booleans(hand.contact) == [not finger_off, True]
        base = x.copy()

        def rate(point, torque):
            fmu.setContinuousStates(pointer(np.ascontiguousarray(point, dtype=float)), states)
            unit.set_reals(hand.torque, list(torque))
            out = np.zeros(states)
            unit.derivatives()(pointer(out), states)
            return out

        for _ in range(10):
            point = base + random.uniform(-1e-4, 1e-4, states)
            torque = random.uniform(-0.5, 0.5, 2)
            knowns = state_references + hand.torque
            for column, known in enumerate(knowns):
                step = 1e-7
                up, down = point.copy(), point.copy()
                up_torque, down_torque = torque.copy(), torque.copy()
                if column < states:
                    up[column] += step
                    down[column] -= step
                else:
                    up_torque[column - states] += step
                    down_torque[column - states] -= step
                central = (rate(up, up_torque) - rate(down, down_torque)) / (2 * step)
                rate(point, torque)
                exact = np.array(fmu.getDirectionalDerivative(derivatives, [known], [1.0]))
                scale = max(np.max(np.abs(central)), 1e-300)
                assert np.max(np.abs(exact - central)) <= 1e-6 * scale, (finger_off, known, exact, central)
        unit.finish()
