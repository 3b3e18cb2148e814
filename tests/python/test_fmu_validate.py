"""FMPy's own validator finds nothing wrong with either standard's controller FMU."""

import fmpy
from fmpy.validation import validate_fmu
import pytest


@pytest.mark.parametrize("fmi", [2, 3])
def test_controller_fmu_passes_fmpy_validation(fmu_path, fmi):
    path = fmu_path("controller", fmi, 5)
    problems = validate_fmu(path)
    assert problems == [], problems
    md = fmpy.read_model_description(path)
    assert md.fmiVersion == f"{fmi}.0"
    assert md.coSimulation.canGetAndSetFMUstate
    assert md.coSimulation.canSerializeFMUstate
    assert not md.coSimulation.canBeInstantiatedOnlyOncePerProcess
    names = {v.name for v in md.modelVariables}
    if fmi == 2:
        assert {"x[1]", "x[5]", "wheel_left[5]", "shape", "k"} <= names
    else:
        assert {"x", "wheel_left", "robots", "shape", "k"} <= names
