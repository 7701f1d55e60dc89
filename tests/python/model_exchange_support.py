"""What the Model Exchange tests of the plants share (test_me.py: SoftFingerHand; test_hands_me.py:
the generated <Hand>Hand units): one plant FMU of one standard through fmpy's FMU2/FMU3 classes
as Co-Simulation or Model Exchange, the CS plant stepped per period with its contact changes
bisected with FMU states, the ME plant integrated by fmpy's CVode with the torques set at an
event each period, and the comparison of the two."""

import math

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.sundials import CVodeSolver

# CVode's relative tolerance (the absolute one is it times each state's nominal).
RELATIVE_TOLERANCE = 1e-12
POSITION_TOLERANCE = 1e-9
EVENT_TOLERANCE = 1e-6
# The CS plant's event time is bisected to this (s), well inside EVENT_TOLERANCE.
BISECTION = 1e-10
STANDARDS = ["2.0", "3.0"]


class Plant:
    """A plant FMU of one standard (extracted once): its description, the torque inputs, the
    contact flags and the position outputs that the comparison reads (by name, in order)."""

    def __init__(self, path, standard, torques, contacts, positions):
        self.standard = standard
        self.path = str(path)
        self.description = read_model_description(self.path)
        self.model_identifier = self.description.modelExchange.modelIdentifier
        self.directory = extract(self.path)
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.torque_names = list(torques)
        self.torque = [self.reference(name) for name in torques]
        self.contact = [self.reference(name) for name in contacts]
        self.positions = [self.reference(name) for name in positions]
        self.period = float(self.description.defaultExperiment.stepSize)

    def reference(self, name):
        return self.variables[name].valueReference

    def parameters(self, values):
        """Those of `values` (name -> value) that are parameters of this plant."""
        return {name: float(value) for name, value in values.items() if name in self.variables and self.variables[name].causality == "parameter"}


class Instance:
    """An initialized instance of a plant, with the calls the tests need under one name for
    both standards."""

    def __init__(self, plant, model_exchange, name, parameters):
        fmi3 = plant.standard == "3.0"
        kind = {(False, False): FMU2Slave, (False, True): FMU2Model, (True, False): FMU3Slave, (True, True): FMU3Model}[(fmi3, model_exchange)]
        self.fmu = kind(guid=plant.description.guid, unzipDirectory=plant.directory, modelIdentifier=plant.model_identifier, instanceName=name)
        self.fmi3 = fmi3
        self.fmu.instantiate()
        if not fmi3:
            self.fmu.setupExperiment(startTime=0.0)
        for variable, value in parameters.items():
            self.set_reals([plant.reference(variable)], [value])
        if fmi3:
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def set_reals(self, references, values):
        (self.fmu.setFloat64 if self.fmi3 else self.fmu.setReal)(references, values)

    def reals(self, references):
        return list((self.fmu.getFloat64 if self.fmi3 else self.fmu.getReal)(references))

    def real(self, reference):
        return self.reals([reference])[0]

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


def co_simulation(plant, parameters, torques):
    """The positions after each period of the CS plant (one row per period), and its contact
    changes (time, before, after): a period that changes the contact set is bisected with FMU
    states to BISECTION."""
    unit = Instance(plant, False, "cs", parameters)
    period = plant.period
    positions, events = [], []
    for index, torque in enumerate(torques):
        start = index * period
        unit.set_reals(plant.torque, list(torque))
        before, saved = unit.booleans(plant.contact), unit.save()
        unit.fmu.doStep(start, period)
        after = unit.booleans(plant.contact)
        if after != before:
            low, high = 0.0, period
            while high - low > BISECTION:
                middle = 0.5 * (low + high)
                unit.restore(saved)
                unit.fmu.doStep(start, middle)
                low, high = (middle, high) if unit.booleans(plant.contact) == before else (low, middle)
            events.append((start + high, before, after))
            unit.restore(saved)
            unit.fmu.doStep(start, period)
        unit.free_state(saved)
        positions.append(unit.reals(plant.positions))
    unit.finish()
    return np.array(positions), events


class HeldInputs:
    """The torques are set on the FMU at each period's event; CVode's root function asks its
    input to apply itself, which has nothing to do here."""

    def apply(self, *arguments, **keywords):
        pass


def model_exchange(plant, parameters, torques, relative_tolerance=RELATIVE_TOLERANCE):
    """The positions after each period of the ME plant under fmpy's CVode, and its contact
    changes (time, before, after, the indicators that crossed). Each period starts with an event
    where the new torques are set and the solver restarts; state events come from the
    indicators."""
    unit = Instance(plant, True, "me", parameters)
    fmu, description, period = unit.fmu, plant.description, plant.period
    solver, time, positions, events = None, 0.0, [], []
    for index, torque in enumerate(torques):
        if index > 0:
            fmu.enterEventMode()
        unit.set_reals(plant.torque, list(torque))
        unit.event_iteration()
        if solver is None:
            solver = CVodeSolver(nx=description.numberOfContinuousStates, nz=description.numberOfEventIndicators, get_x=fmu.getContinuousStates, set_x=fmu.setContinuousStates, get_dx=unit.derivatives(), get_z=fmu.getEventIndicators, get_nominals=fmu.getNominalsOfContinuousStates, set_time=fmu.setTime, input=HeldInputs(), startTime=time, relativeTolerance=relative_tolerance, maxNumSteps=100000)
        else:
            solver.reset(time)
        end = (index + 1) * period
        while time < end and not math.isclose(time, end, rel_tol=0, abs_tol=1e-15):
            state_event, roots, time = solver.step(time, end)
            fmu.setTime(time)
            fmu.completedIntegratorStep()
            if state_event:
                before = unit.booleans(plant.contact)
                fmu.enterEventMode()
                unit.event_iteration()
                events.append((time, before, unit.booleans(plant.contact), list(np.flatnonzero(roots))))
                solver.reset(time)
        positions.append(unit.reals(plant.positions))
    unit.finish()
    return np.array(positions), events


def largest_difference(me_positions, cs_positions):
    """The largest difference of any position output at any period (m)."""
    return np.max(np.abs(me_positions - cs_positions))


def compare(plant, parameters, torques, relative_tolerance=RELATIVE_TOLERANCE, distance=largest_difference):
    """Runs both plants; asserts `distance` of their positions (m) within POSITION_TOLERANCE
    and the same contact changes within EVENT_TOLERANCE; returns the CS events, the ME events
    that changed the contact set and the CS positions."""
    cs_positions, cs_events = co_simulation(plant, parameters, torques)
    me_positions, me_events = model_exchange(plant, parameters, torques, relative_tolerance)
    # Indicator crossings that leave the contact set as it is (a force crossing zero while the
    # fingertip is already off) are events for the integrator only.
    changes = [event for event in me_events if event[1] != event[2]]
    position_difference = distance(me_positions, cs_positions)
    assert position_difference <= POSITION_TOLERANCE, position_difference
    assert [event[1:3] for event in changes] == [event[1:] for event in cs_events]
    time_differences = [abs(me[0] - cs[0]) for me, cs in zip(changes, cs_events)]
    assert all(difference <= EVENT_TOLERANCE for difference in time_differences), time_differences
    print(f"{plant.model_identifier} FMI {plant.standard}: max position difference ME - CS = {position_difference:.3e} m, contact changes {len(cs_events)}, event time differences {[f'{d:.2e}' for d in time_differences]} s")
    return cs_events, changes, cs_positions
