"""Step-by-step driving of the controller FMU through FMPy's low-level API."""

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

INPUTS = ["x", "y", "theta", "vx", "vy", "omega"]
OUTPUTS = ["wheel_left", "wheel_right", "v_cmd", "omega_cmd", "f", "grad_norm"]
TRANSFORM = ["transform.x", "transform.y", "transform.rotation", "transform.scale"]


class Controller:
    """One instance of the controller FMU (FMI 2 or 3) with whole-array access by name."""

    def __init__(self, path, name="ctrl", unzipdir=None):
        self.md = read_model_description(path)
        self.fmi = int(self.md.fmiVersion[0])
        self.unzipdir = unzipdir or extract(path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        cls = FMU2Slave if self.fmi == 2 else FMU3Slave
        # FMPy passes FMI 3's instantiationToken as guid too.
        self.fmu = cls(guid=self.md.guid, unzipDirectory=self.unzipdir,
                       modelIdentifier=self.md.coSimulation.modelIdentifier,
                       instanceName=name)
        self.n = int(self.vars["robots"].start)
        self.fmu.instantiate()
        if self.fmi == 2:
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(startTime=0.0)
        self.fmu.exitInitializationMode()

    def vrs(self, name):
        if self.fmi == 2:
            if name in self.vars:
                return [self.vars[name].valueReference]
            return [self.vars[f"{name}[{i + 1}]"].valueReference for i in range(self.n)]
        return [self.vars[name].valueReference]

    def set_real(self, name, values):
        values = list(np.atleast_1d(values).astype(float))
        if self.fmi == 2:
            self.fmu.setReal(self.vrs(name), values)
        else:
            self.fmu.setFloat64(self.vrs(name), values)

    def get_real(self, name):
        if self.fmi == 2:
            return np.array(self.fmu.getReal(self.vrs(name)))
        return np.array(self.fmu.getFloat64(self.vrs(name), nValues=self.n))

    def set_inputs(self, row):
        for k in INPUTS:
            self.set_real(k, row[k])
        if self.fmi == 2:
            self.fmu.setInteger(self.vrs("shape"), [row["shape"]])
            self.fmu.setBoolean(self.vrs("active"), row["active"])
        else:
            self.fmu.setInt64(self.vrs("shape"), [row["shape"]])
            self.fmu.setBoolean(self.vrs("active"), row["active"])
        for name, v in zip(TRANSFORM, row["transform"]):
            self.set_real(name, [v])

    def outputs(self):
        return {k: self.get_real(k) for k in OUTPUTS}

    def step(self, t, dt):
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=dt)

    def get_state(self):
        return self.fmu.getFMUstate() if self.fmi == 2 else self.fmu.getFMUState()

    def set_state(self, state):
        return self.fmu.setFMUstate(state) if self.fmi == 2 else self.fmu.setFMUState(state)

    def free_state(self, state):
        return self.fmu.freeFMUstate(state) if self.fmi == 2 else self.fmu.freeFMUState(state)

    def serialize(self, state):
        if self.fmi == 2:
            return bytes(self.fmu.serializeFMUstate(state))
        return bytes(self.fmu.serializeFMUState(state))

    def deserialize(self, blob):
        if self.fmi == 2:
            return self.fmu.deSerializeFMUstate(blob)
        return self.fmu.deserializeFMUState(blob)

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


SWARM_POSES = ["x", "y", "theta", "vx", "vy"]
SWARM_METRICS = ["fraction_converged", "mean_distance", "max_distance", "energy"]


class Swarm(Controller):
    """One instance of the swarm FMU: shape and transform in, poses and metrics out."""

    def set_shape(self, shape, transform=(0.0, 0.0, 0.0, 1.0)):
        if self.fmi == 2:
            self.fmu.setInteger(self.vrs("shape"), [int(shape)])
        else:
            self.fmu.setInt64(self.vrs("shape"), [int(shape)])
        for name, v in zip(TRANSFORM, transform):
            self.set_real(name, [v])

    def get_scalar(self, name):
        vr = [self.vars[name].valueReference]
        return (self.fmu.getReal(vr) if self.fmi == 2 else self.fmu.getFloat64(vr))[0]

    def outputs(self):
        out = {k: self.get_real(k) for k in SWARM_POSES}
        out.update({k: self.get_scalar(k) for k in SWARM_METRICS})
        return out
