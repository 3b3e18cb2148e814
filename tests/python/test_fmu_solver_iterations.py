"""The swarm FMU's `solver_iterations` through FMPy, FMI 2 and 3: a fixed integer parameter
starting at rapier's 4, set in initialization mode, refused outside 1..64 there (the value
kept), and refused once the instance steps (fixed parameters do not change while running)."""

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave


def get(fmu, fmi, vr):
    return (fmu.getInteger([vr]) if fmi == 2 else fmu.getInt64([vr]))[0]


def put(fmu, fmi, vr, v):
    (fmu.setInteger if fmi == 2 else fmu.setInt64)([vr], [v])


@pytest.mark.parametrize("fmi", [2, 3])
def test_solver_iterations_are_a_fixed_parameter_set_before_the_run(fmu_path, fmi):
    path = fmu_path("swarm", fmi, 4)
    md = read_model_description(path)
    v = next(v for v in md.modelVariables if v.name == "solver_iterations")
    assert (v.causality, v.variability, int(v.start)) == ("parameter", "fixed", 4)
    assert v.type == ("Integer" if fmi == 2 else "Int64")
    cls = FMU2Slave if fmi == 2 else FMU3Slave
    fmu = cls(guid=md.guid, unzipDirectory=extract(path),
              modelIdentifier=md.coSimulation.modelIdentifier, instanceName="iters")
    fmu.instantiate()
    if fmi == 2:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
    else:
        fmu.enterInitializationMode(startTime=0.0)
    vr = v.valueReference
    for bad in [0, 65]:
        with pytest.raises(Exception):
            put(fmu, fmi, vr, bad)
        assert get(fmu, fmi, vr) == 4
    put(fmu, fmi, vr, 2)
    assert get(fmu, fmi, vr) == 2
    fmu.exitInitializationMode()
    fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.5)
    with pytest.raises(Exception):
        put(fmu, fmi, vr, 3)
    assert get(fmu, fmi, vr) == 2
    fmu.doStep(currentCommunicationPoint=0.5, communicationStepSize=0.5)
    fmu.terminate()
    fmu.freeInstance()
