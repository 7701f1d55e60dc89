"""Runs the closed-loop FMU (SoftFingerManipulation) through fmpy's FMI 2.0 interface, one
communication step per control period, keeping one instance per process and resetting it for
every run."""

import hashlib
import os
import pathlib
import tempfile

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

# One instance per (process, FMU contents): a Dask worker instantiates the FMU once.
_INSTANCES = {}


class ClosedLoopFMU:
    """An instantiated SoftFingerManipulation FMU with its variables by name."""

    def __init__(self, path):
        self.description = read_model_description(path)
        self.variables = {v.name: v for v in self.description.modelVariables}
        self.directory = extract(path)
        self.slave = FMU2Slave(
            guid=self.description.guid,
            unzipDirectory=self.directory,
            modelIdentifier=self.description.coSimulation.modelIdentifier,
            instanceName="sweep",
        )
        self.slave.instantiate()
        self.fingers = sum(1 for name in self.variables if name.startswith("d["))
        self.real_outputs = ["e_o"] + [
            f"{name}[{i}]" for name in ("d", "tau", "gamma") for i in range(1, self.fingers + 1)
        ]
        self.real_references = [self.variables[n].valueReference for n in self.real_outputs]
        self.contact_references = [
            self.variables[f"contact[{i}]"].valueReference for i in range(1, self.fingers + 1)
        ]

    def _sample(self, time):
        reals = self.slave.getReal(self.real_references)
        n = self.fingers
        return {
            "time": time,
            "e_o": reals[0],
            "d": reals[1 : 1 + n],
            "tau": reals[1 + n : 1 + 2 * n],
            "gamma": reals[1 + 2 * n : 1 + 3 * n],
            "contact": list(self.slave.getBoolean(self.contact_references)),
        }

    def run(self, start_values, t_stop, period):
        """Resets the instance, sets `start_values` and returns the outputs at every k * period
        from 0 to t_stop."""
        slave = self.slave
        slave.reset()
        for name, value in start_values.items():
            variable = self.variables[name]
            if variable.type == "Integer":
                slave.setInteger([variable.valueReference], [int(value)])
            else:
                slave.setReal([variable.valueReference], [float(value)])
        slave.setupExperiment(startTime=0.0, stopTime=t_stop)
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        steps = round(t_stop / period)
        samples = [self._sample(0.0)]
        for k in range(steps):
            slave.doStep(currentCommunicationPoint=k * period, communicationStepSize=period)
            samples.append(self._sample((k + 1) * period))
        return samples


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
