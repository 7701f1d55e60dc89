"""The closed-loop FMU (SoftFingerManipulation) through fmpy's FMI 2.0 interface, one
communication step per control period, one instance per process reset for every run: the
FMU engine of the sweeps, which checks the FMU against the core (the metrics are the core's,
computed from the FMU's outputs). Needs fmpy."""

import hashlib
import os
import pathlib
import tempfile

import numpy

# One instance per (process, FMU contents): a Dask worker instantiates the FMU once.
_INSTANCES = {}


class ClosedLoopFMU:
    """An instantiated SoftFingerManipulation FMU with its variables by name."""

    def __init__(self, path):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        self.description = read_model_description(path)
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.parameters = {v.name for v in self.description.modelVariables if v.causality == "parameter"}
        self.directory = extract(path)
        self.slave = FMU2Slave(
            guid=self.description.guid,
            unzipDirectory=self.directory,
            modelIdentifier=self.description.coSimulation.modelIdentifier,
            instanceName="sweep",
        )
        self.slave.instantiate()
        self.fingers = sum(1 for name in self.variables if name.startswith("d["))
        per_finger = [f"{name}[{i}]" for name in ("d", "tau", "gamma") for i in range(1, self.fingers + 1)]
        self.real_outputs = ["e_o", *per_finger]
        self.real_references = [self.variables[n].valueReference for n in self.real_outputs]
        self.contact_outputs = [f"contact[{i}]" for i in range(1, self.fingers + 1)]
        self.contact_references = [self.variables[n].valueReference for n in self.contact_outputs]

    def run(self, start_values, t_stop, period):
        """Resets the instance, sets the FMU's parameters from `start_values` (names the FMU
        does not have are skipped) and returns the outputs at every k * period from 0 to
        t_stop: column name -> numpy array (`time`, `e_o`, `d[i]`, `tau[i]`, `gamma[i]`,
        `contact[i]` as 1 or 0)."""
        slave = self.slave
        slave.reset()
        for name, value in start_values.items():
            if name not in self.parameters:
                continue
            variable = self.variables[name]
            if variable.type == "Integer":
                slave.setInteger([variable.valueReference], [int(value)])
            else:
                slave.setReal([variable.valueReference], [float(value)])
        slave.setupExperiment(startTime=0.0, stopTime=t_stop)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        steps = round(t_stop / period)
        reals = numpy.empty((steps + 1, len(self.real_references)))
        contacts = numpy.empty((steps + 1, len(self.contact_references)))
        for k in range(steps + 1):
            if k > 0:
                slave.doStep(currentCommunicationPoint=(k - 1) * period, communicationStepSize=period)
            reals[k] = slave.getReal(self.real_references)
            contacts[k] = slave.getBoolean(self.contact_references)
        columns = {"time": numpy.arange(steps + 1) * period}
        columns.update(zip(self.real_outputs, reals.T))
        columns.update(zip(self.contact_outputs, contacts.T))
        return columns


def instance_for(contents):
    """The process's instance of the FMU with these bytes (written to a private temporary file
    the first time, so workers on other machines need no shared file system)."""
    key = hashlib.sha256(contents).hexdigest()
    if key not in _INSTANCES:
        directory = pathlib.Path(tempfile.mkdtemp(prefix=f"softfinger-fmu-{os.getpid()}-"))
        path = directory / "SoftFingerManipulation.fmu"
        path.write_bytes(contents)
        _INSTANCES[key] = ClosedLoopFMU(str(path))
    return _INSTANCES[key]


def simulate_chunk(contents, chunk):
    """The runs of a plan chunk through the FMU with these bytes, on a worker: one row of the
    core's metrics per run, as `Plan.simulate` returns them."""
    fmu = instance_for(contents)
    rows = []
    for index in range(len(chunk)):
        parameters = chunk.parameters(index)
        columns = fmu.run(parameters, chunk.t_stop, parameters["T_c"])
        rows.append(chunk.metrics(index, columns))
    return numpy.array(rows)
