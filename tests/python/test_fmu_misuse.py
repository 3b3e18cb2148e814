"""Wrong call orders and bad arguments (including finite inputs too large to give finite
commands) get error statuses and log messages, and never take the host process down. The calls run in a subprocess that loads the FMU's binary with ctypes."""

import json
import subprocess
import sys
import textwrap

import pytest
from fmpy import extract, read_model_description

SCRIPT = textwrap.dedent(r'''
    import ctypes, json, math, sys
    from pathlib import Path
    lib = ctypes.CDLL(sys.argv[1])
    guid, resources = sys.argv[2].encode(), Path(sys.argv[3]).as_uri().encode()
    vr_x1 = int(sys.argv[4])
    LOGGER = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int,
                              ctypes.c_char_p, ctypes.c_char_p)
    messages = []
    @LOGGER
    def logger(env, name, status, category, message):
        messages.append(message.decode())
    class Callbacks(ctypes.Structure):
        _fields_ = [("logger", LOGGER), ("allocateMemory", ctypes.c_void_p),
                    ("freeMemory", ctypes.c_void_p), ("stepFinished", ctypes.c_void_p),
                    ("componentEnvironment", ctypes.c_void_p)]
    cb = Callbacks(logger, None, None, None, None)
    lib.fmi2Instantiate.restype = ctypes.c_void_p
    lib.fmi2Instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p,
                                    ctypes.c_char_p, ctypes.POINTER(Callbacks), ctypes.c_int,
                                    ctypes.c_int]
    for f in ["fmi2DoStep"]:
        getattr(lib, f).argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
    for f in ["fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
              "fmi2Reset"]:
        getattr(lib, f).argtypes = [ctypes.c_void_p]
    lib.fmi2FreeInstance.argtypes = [ctypes.c_void_p]
    Vr = ctypes.c_uint * 1
    Real = ctypes.c_double * 1
    for f in ["fmi2SetReal", "fmi2GetReal"]:
        getattr(lib, f).argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p]
    out = {}
    out["bad_guid"] = lib.fmi2Instantiate(b"a", 1, b"{nope}", resources, ctypes.byref(cb), 0, 0)
    out["model_exchange"] = lib.fmi2Instantiate(b"a", 0, guid, resources, ctypes.byref(cb), 0, 0)
    out["null_name"] = lib.fmi2Instantiate(None, 1, guid, resources, ctypes.byref(cb), 0, 0)
    c = lib.fmi2Instantiate(b"a", 1, guid, resources, ctypes.byref(cb), 0, 0)
    out["instantiated"] = bool(c)
    out["null_instance_step"] = lib.fmi2DoStep(None, 0.0, 0.1, 1)
    out["step_before_init"] = lib.fmi2DoStep(c, 0.0, 0.1, 1)
    out["exit_before_enter"] = lib.fmi2ExitInitializationMode(c)
    out["enter"] = lib.fmi2EnterInitializationMode(c)
    out["exit"] = lib.fmi2ExitInitializationMode(c)
    out["unknown_vr"] = lib.fmi2SetReal(c, Vr(99999999), 1, Real(1.0))
    out["nan_input"] = lib.fmi2SetReal(c, Vr(vr_x1), 1, Real(float("nan")))
    out["null_values"] = lib.fmi2SetReal(c, Vr(vr_x1), 1, None)
    out["set_output"] = lib.fmi2SetReal(c, Vr(0), 1, Real(1.0))
    out["negative_step"] = lib.fmi2DoStep(c, 0.0, -0.1, 1)
    out["huge_set"] = lib.fmi2SetReal(c, Vr(vr_x1), 1, Real(1e308))
    out["huge_step"] = lib.fmi2DoStep(c, 0.0, 0.1, 1)
    out["good_set"] = lib.fmi2SetReal(c, Vr(vr_x1), 1, Real(0.5))
    out["good_step"] = lib.fmi2DoStep(c, 0.0, 0.1, 1)
    out["terminate"] = lib.fmi2Terminate(c)
    out["step_after_terminate"] = lib.fmi2DoStep(c, 0.1, 0.1, 1)
    out["reset"] = lib.fmi2Reset(c)
    out["enter_after_reset"] = lib.fmi2EnterInitializationMode(c)
    lib.fmi2FreeInstance(c)
    out["messages"] = messages
    print(json.dumps(out))
''')


@pytest.mark.parametrize("model,real_input", [("controller", "x[1]"), ("swarm", "transform.x")])
def test_misuse_gives_errors_and_the_process_survives(fmu_path, model, real_input):
    path = fmu_path(model, 2, 3)
    md = read_model_description(path)
    d = extract(path)
    so = f"{d}/binaries/linux64/{md.coSimulation.modelIdentifier}.so"
    vr_x1 = next(v.valueReference for v in md.modelVariables if v.name == real_input)
    p = subprocess.run([sys.executable, "-c", SCRIPT, so, md.guid, f"{d}/resources", str(vr_x1)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    OK, ERROR = 0, 3
    assert out["bad_guid"] is None and out["model_exchange"] is None and out["null_name"] is None
    assert out["instantiated"]
    for k in ["null_instance_step", "step_before_init", "exit_before_enter", "unknown_vr",
              "nan_input", "null_values", "set_output", "negative_step", "huge_step",
              "step_after_terminate"]:
        assert out[k] == ERROR, (k, out[k])
    for k in ["enter", "exit", "huge_set", "good_set", "good_step", "terminate", "reset",
              "enter_after_reset"]:
        assert out[k] == OK, (k, out[k])
    text = "\n".join(out["messages"])
    assert "fmi2DoStep is not allowed in state Instantiated" in text
    assert "unknown value reference 99999999" in text
    assert "NaN is not finite" in text
    assert "too large for the field or the gains" in text  # finite inputs, infinite commands
    assert "does not match" in text  # the bad GUID
