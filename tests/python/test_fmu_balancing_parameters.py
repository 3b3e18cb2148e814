"""Balancing across contour pieces in both FMUs, FMI 2 and 3, through FMPy: its parameters
are tunable by name, read back what was set, keep the defaults of the controller otherwise,
and a value the controller cannot take is refused without changing what was there."""

import pytest

from fmu_helpers import Controller, Swarm


def flag(c, name, value=None):
    vr = [c.vars[name].valueReference]
    if value is not None:
        c.fmu.setBoolean(vr, [value])
    return bool(c.fmu.getBoolean(vr)[0])


def scalar(c, name, value=None):
    vr = [c.vars[name].valueReference]
    if value is not None:
        (c.fmu.setReal if c.fmi == 2 else c.fmu.setFloat64)(vr, [value])
    return (c.fmu.getReal(vr) if c.fmi == 2 else c.fmu.getFloat64(vr))[0]


@pytest.mark.parametrize("model, cls", [("controller", Controller), ("swarm", Swarm)])
@pytest.mark.parametrize("fmi", [2, 3])
def test_balancing_is_tunable_by_name_and_refuses_what_it_cannot_take(fmu_path, model, cls, fmi):
    c = cls(fmu_path(model, fmi, 4))
    v = c.vars["balance.enabled"]
    assert v.causality == "parameter" and v.variability == "tunable" and v.start in ("false", "0", False)
    assert (scalar(c, "balance.margin"), scalar(c, "balance.period")) == (0.2, 12.0)
    assert flag(c, "balance.enabled", True) is True
    assert scalar(c, "balance.margin", 0.3) == 0.3
    with pytest.raises(Exception):
        scalar(c, "balance.margin", 1.5)
    with pytest.raises(Exception):
        scalar(c, "balance.period", float("nan"))
    assert scalar(c, "balance.margin") == 0.3 and scalar(c, "balance.period") == 12.0
    # Steps go on with balancing on.
    if model == "swarm":
        c.step(0.0, 0.2)
    c.free()
