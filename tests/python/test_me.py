"""FMI 2.0 and FMI 3.0 Model Exchange of SoftFingerHand (issue 12), every test in both
standards: one FMU holding ME and CS that fmpy's validator accepts, simulate_fmu runs as ME
with CVode, and the plant integrated by fmpy's CVode equals the Co-Simulation plant (exact
propagators) of the same FMU driven by the same torques: the closed loop's
torques of each paper case, held per control period, and those torques with a pull on finger 1
that opens the contacts (in case D the damper brings the force to zero before the deformation).
|x_o(ME) - x_o(CS)| <= 1e-9 m at every sample, and every contact change is located within 1 us
of the CS plant's (found there by bisection of the step with FMU states)."""

import math
from ctypes import POINTER, c_double

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.sundials import CVodeSolver
from fmpy.validation import validate_fmu

from conftest import SCENARIOS, UNITS, load_scenario, start_values

PERIOD = 0.002
# CVode's relative tolerance (the absolute one is it times each state's nominal, 1 cm or 1 cm/s).
RELATIVE_TOLERANCE = 1e-12
POSITION_TOLERANCE = 1e-9
EVENT_TOLERANCE = 1e-6
# The CS plant's event time is bisected to this (s), well inside EVENT_TOLERANCE.
BISECTION = 1e-10
PAPER_CASES = sorted(SCENARIOS.glob("case-*.toml"))
STANDARDS = ["2.0", "3.0"]


class Unit:
    """An initialized instance of the hand through fmpy's FMU2 or FMU3 classes, with the calls
    the tests need under one name for both standards."""

    def __init__(self, hand, model_exchange, name, parameters):
        fmi3 = hand.standard == "3.0"
        kind = {(False, False): FMU2Slave, (False, True): FMU2Model, (True, False): FMU3Slave, (True, True): FMU3Model}[(fmi3, model_exchange)]
        self.fmu = kind(guid=hand.description.guid, unzipDirectory=hand.directory, modelIdentifier="SoftFingerHand", instanceName=name)
        self.fmi3 = fmi3
        self.fmu.instantiate()
        if not fmi3:
            self.fmu.setupExperiment(startTime=0.0)
        for variable, value in parameters.items():
            self.set_reals([hand.reference(variable)], [value])
        if fmi3:
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def set_reals(self, references, values):
        (self.fmu.setFloat64 if self.fmi3 else self.fmu.setReal)(references, values)

    def real(self, reference):
        return (self.fmu.getFloat64 if self.fmi3 else self.fmu.getReal)([reference])[0]

    def booleans(self, references):
        return list(self.fmu.getBoolean(references))

    def save(self):
        return self.fmu.getFMUState() if self.fmi3 else self.fmu.getFMUstate()

    def restore(self, state):
        (self.fmu.setFMUState if self.fmi3 else self.fmu.setFMUstate)(state)

    def free_state(self, state):
        (self.fmu.freeFMUState if self.fmi3 else self.fmu.freeFMUstate)(state)

    def derivatives(self):
        """The getter of the derivatives, as CVodeSolver calls it."""
        return self.fmu.getContinuousStateDerivatives if self.fmi3 else self.fmu.getDerivatives

    def event_iteration(self):
        update = self.fmu.updateDiscreteStates if self.fmi3 else self.fmu.newDiscreteStates
        while update()[0]:
            pass
        self.fmu.enterContinuousTimeMode()

    def finish(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


class Hand:
    """The hand FMU of one standard: its description, extracted once."""

    def __init__(self, fmu_directory, standard):
        self.standard = standard
        self.path = str(fmu_directory / ("fmi3" if standard == "3.0" else "") / "SoftFingerHand.fmu")
        self.description = read_model_description(self.path)
        self.directory = extract(self.path)
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.torque = [self.reference("tau[1]"), self.reference("tau[2]")]
        self.contact = [self.reference("contact[1]"), self.reference("contact[2]")]

    def reference(self, name):
        return self.variables[name].valueReference

    def parameters(self, scenario_start_values):
        """The scenario's values of the hand's parameters (the closed loop has more)."""
        return {
            name: float(value)
            for name, value in scenario_start_values.items()
            if name in self.variables and self.variables[name].causality == "parameter"
        }



@pytest.fixture(scope="module", params=STANDARDS, ids=lambda standard: f"FMI{standard}")
def hand(fmu_directory, request):
    return Hand(fmu_directory, request.param)


def closed_loop(fmu_directory, settings):
    """The closed-loop unit's torques (row k: tau_k, held over [t_k, t_k+1)) and its x_o."""
    result = simulate_fmu(str(fmu_directory / "SoftFingerManipulation.fmu"), start_values=start_values(settings), stop_time=settings["t_stop"], output_interval=PERIOD, output=["x_o", "tau[1]", "tau[2]"])
    return np.column_stack([result["tau[1]"], result["tau[2]"]])[:-1], result["x_o"][1:]


def co_simulation(hand, parameters, torques):
    """x_o after each period of the CS plant, and its contact changes (time, before, after):
    a period that changes the contact set is bisected with FMU states to BISECTION."""
    unit = Unit(hand, False, "cs", parameters)
    positions, events = [], []
    for index, torque in enumerate(torques):
        start = index * PERIOD
        unit.set_reals(hand.torque, list(torque))
        before, saved = unit.booleans(hand.contact), unit.save()
        unit.fmu.doStep(start, PERIOD)
        after = unit.booleans(hand.contact)
        if after != before:
            low, high = 0.0, PERIOD
            while high - low > BISECTION:
                middle = 0.5 * (low + high)
                unit.restore(saved)
                unit.fmu.doStep(start, middle)
                low, high = (middle, high) if unit.booleans(hand.contact) == before else (low, middle)
            events.append((start + high, before, after))
            unit.restore(saved)
            unit.fmu.doStep(start, PERIOD)
        unit.free_state(saved)
        positions.append(unit.real(hand.reference("x_o")))
    unit.finish()
    return np.array(positions), events


class HeldInputs:
    """The torques are set on the FMU at each period's event; CVode's root function asks its
    input to apply itself, which has nothing to do here."""

    def apply(self, *arguments, **keywords):
        pass


def model_exchange(hand, parameters, torques):
    """x_o after each period of the ME plant under fmpy's CVode, and its contact changes (time,
    before, after, the indicators that crossed). Each period starts with an event where the new
    torques are set and the solver restarts; state events come from the four indicators."""
    unit = Unit(hand, True, "me", parameters)
    fmu, description = unit.fmu, hand.description
    solver, time, positions, events = None, 0.0, [], []
    for index, torque in enumerate(torques):
        if index > 0:
            fmu.enterEventMode()
        unit.set_reals(hand.torque, list(torque))
        unit.event_iteration()
        if solver is None:
            solver = CVodeSolver(nx=description.numberOfContinuousStates, nz=description.numberOfEventIndicators, get_x=fmu.getContinuousStates, set_x=fmu.setContinuousStates, get_dx=unit.derivatives(), get_z=fmu.getEventIndicators, get_nominals=fmu.getNominalsOfContinuousStates, set_time=fmu.setTime, input=HeldInputs(), startTime=time, relativeTolerance=RELATIVE_TOLERANCE, maxNumSteps=100000)
        else:
            solver.reset(time)
        end = (index + 1) * PERIOD
        while time < end and not math.isclose(time, end, rel_tol=0, abs_tol=1e-15):
            state_event, roots, time = solver.step(time, end)
            fmu.setTime(time)
            fmu.completedIntegratorStep()
            if state_event:
                before = unit.booleans(hand.contact)
                fmu.enterEventMode()
                unit.event_iteration()
                events.append((time, before, unit.booleans(hand.contact), list(np.flatnonzero(roots))))
                solver.reset(time)
        positions.append(unit.real(hand.reference("x_o")))
    unit.finish()
    return np.array(positions), events


def compare(hand, parameters, torques):
    """Runs both plants; asserts x_o within POSITION_TOLERANCE and the same contact changes
    within EVENT_TOLERANCE; returns the CS events, the ME events and the differences."""
    cs_positions, cs_events = co_simulation(hand, parameters, torques)
    me_positions, me_events = model_exchange(hand, parameters, torques)
    # Indicator crossings that leave the contact set as it is (a force crossing zero while the
    # fingertip is already off) are events for the integrator only.
    changes = [event for event in me_events if event[1] != event[2]]
    position_difference = np.max(np.abs(me_positions - cs_positions))
    assert position_difference <= POSITION_TOLERANCE, position_difference
    assert [event[1:3] for event in changes] == [event[1:] for event in cs_events]
    time_differences = [abs(me[0] - cs[0]) for me, cs in zip(changes, cs_events)]
    assert all(difference <= EVENT_TOLERANCE for difference in time_differences), time_differences
    print(f"FMI {hand.standard}: max |x_o(ME) - x_o(CS)| = {position_difference:.3e} m, contact changes {len(cs_events)}, event time differences {[f'{d:.2e}' for d in time_differences]} s")
    return cs_events, changes, cs_positions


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
    assert np.max(np.abs(cs_positions - loop_positions)) <= 1e-12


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
        unit = Unit(hand, True, "jacobian", {})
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
