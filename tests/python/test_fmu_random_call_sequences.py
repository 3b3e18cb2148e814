"""Random sequences of FMI calls through the exported C functions of both FMUs (controller and
swarm), FMI 2 and 3: calls in any order and state, value references real and made up, values
NaN, infinite, huge or negative, bad step sizes, FMU states taken, restored, serialised and
garbled, instances freed and made again. The process never crashes, aborts or hangs; every
status is OK, Warning, Discard or Error (never Fatal), and every Discard or Error comes with a
logged reason. Each sequence runs in a subprocess (ctypes on the FMU's binary) under a
timeout; ISOSWARM_LONG_FAULTS=1 runs 50 times as many calls."""

import json
import os
import subprocess
import sys
import textwrap

import pytest
from fmpy import extract, read_model_description

LONG = os.environ.get("ISOSWARM_LONG_FAULTS") == "1"
CALLS = 60_000 if LONG else 1_200

DRIVER = textwrap.dedent(r'''
    import ctypes as C, json, math, random, sys
    from pathlib import Path
    so, fmi, token, resources, calls, seed = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], int(sys.argv[5]), int(sys.argv[6])
    variables = json.loads(sys.argv[7])  # [[vr, type, count], ...]
    lib = C.CDLL(so)
    rng = random.Random(seed)
    logged = [0]
    last_message = [""]
    if fmi == 2:
        LOGGER = C.CFUNCTYPE(None, C.c_void_p, C.c_char_p, C.c_int, C.c_char_p, C.c_char_p)
        @LOGGER
        def logger(env, name, status, category, message):
            logged[0] += 1
            last_message[0] = (message or b"").decode(errors="replace")
        class Callbacks(C.Structure):
            _fields_ = [("logger", LOGGER), ("allocateMemory", C.c_void_p),
                        ("freeMemory", C.c_void_p), ("stepFinished", C.c_void_p),
                        ("componentEnvironment", C.c_void_p)]
        cb = Callbacks(logger, None, None, None, None)
        uri = Path(resources).as_uri().encode()
        lib.fmi2Instantiate.restype = C.c_void_p
        lib.fmi2Instantiate.argtypes = [C.c_char_p, C.c_int, C.c_char_p, C.c_char_p,
                                        C.POINTER(Callbacks), C.c_int, C.c_int]
        def instantiate():
            return lib.fmi2Instantiate(b"fuzz", 1, token.encode(), uri, C.byref(cb), 0, 1)
        P = C.c_void_p
        sig = {
            "fmi2FreeInstance": [P], "fmi2EnterInitializationMode": [P],
            "fmi2ExitInitializationMode": [P], "fmi2Terminate": [P], "fmi2Reset": [P],
            "fmi2SetupExperiment": [P, C.c_int, C.c_double, C.c_double, C.c_int, C.c_double],
            "fmi2DoStep": [P, C.c_double, C.c_double, C.c_int],
            "fmi2SetReal": [P, P, C.c_size_t, P], "fmi2GetReal": [P, P, C.c_size_t, P],
            "fmi2SetInteger": [P, P, C.c_size_t, P], "fmi2GetInteger": [P, P, C.c_size_t, P],
            "fmi2SetBoolean": [P, P, C.c_size_t, P], "fmi2GetBoolean": [P, P, C.c_size_t, P],
            "fmi2GetFMUstate": [P, P], "fmi2SetFMUstate": [P, P], "fmi2FreeFMUstate": [P, P],
            "fmi2SerializedFMUstateSize": [P, P, P], "fmi2SerializeFMUstate": [P, P, P, C.c_size_t],
            "fmi2DeSerializeFMUstate": [P, P, C.c_size_t, P],
        }
        for f, a in sig.items():
            getattr(lib, f).argtypes = a
            getattr(lib, f).restype = C.c_int if f != "fmi2FreeInstance" else None
    else:
        LOGGER = C.CFUNCTYPE(None, C.c_void_p, C.c_int, C.c_char_p, C.c_char_p)
        @LOGGER
        def logger(env, status, category, message):
            logged[0] += 1
            last_message[0] = (message or b"").decode(errors="replace")
        lib.fmi3InstantiateCoSimulation.restype = C.c_void_p
        lib.fmi3InstantiateCoSimulation.argtypes = [
            C.c_char_p, C.c_char_p, C.c_char_p, C.c_bool, C.c_bool, C.c_bool, C.c_bool,
            C.c_void_p, C.c_size_t, C.c_void_p, LOGGER, C.c_void_p]
        def instantiate():
            return lib.fmi3InstantiateCoSimulation(b"fuzz", token.encode(), (resources + "/").encode(),
                                                   False, True, False, False, None, 0, None, logger, None)
        P = C.c_void_p
        sig = {
            "fmi3FreeInstance": [P], "fmi3ExitInitializationMode": [P], "fmi3EnterStepMode": [P],
            "fmi3Terminate": [P], "fmi3Reset": [P],
            "fmi3EnterInitializationMode": [P, C.c_bool, C.c_double, C.c_double, C.c_bool, C.c_double],
            "fmi3DoStep": [P, C.c_double, C.c_double, C.c_bool, P, P, P, P],
            "fmi3SetFloat64": [P, P, C.c_size_t, P, C.c_size_t], "fmi3GetFloat64": [P, P, C.c_size_t, P, C.c_size_t],
            "fmi3SetInt64": [P, P, C.c_size_t, P, C.c_size_t], "fmi3GetInt64": [P, P, C.c_size_t, P, C.c_size_t],
            "fmi3SetBoolean": [P, P, C.c_size_t, P, C.c_size_t], "fmi3GetBoolean": [P, P, C.c_size_t, P, C.c_size_t],
            "fmi3GetFMUState": [P, P], "fmi3SetFMUState": [P, P], "fmi3FreeFMUState": [P, P],
            "fmi3SerializedFMUStateSize": [P, P, P], "fmi3SerializeFMUState": [P, P, P, C.c_size_t],
            "fmi3DeserializeFMUState": [P, P, C.c_size_t, P],
        }
        for f, a in sig.items():
            getattr(lib, f).argtypes = a
            getattr(lib, f).restype = C.c_int if f != "fmi3FreeInstance" else None

    def any_real():
        return rng.choice([0.0, 1.0, -1.0, 0.1, rng.uniform(-20, 20), rng.uniform(-1e3, 1e3),
                           1e308, -1e308, 1e-310, float("nan"), float("inf"), -float("inf"), 2.5, 60.0, 1e9])
    def any_step():
        return rng.choice([0.1, 0.1, 0.1, 0.05, 0.0, -0.1, 1e-12, 3.0, float("nan"), float("inf"), 1e300, 7e-3])
    def pick_vrs():
        n = rng.choice([0, 1, 1, 1, 2, 3])
        out = []
        for _ in range(n):
            if rng.random() < 0.1:
                out.append((rng.choice([99999999, 2**32 - 1, 123456]), "float", 1))
            else:
                out.append(tuple(variables[rng.randrange(len(variables))]))
        return out
    def counts(vs):
        return sum(c for _, _, c in vs) if fmi == 3 else len(vs)
    # FMI 2 arrays are scalar variables; FMI 3 arrays take `count` values per reference.
    if fmi == 2:
        variables = [[vr, t, 1] for vr, t, c in variables]

    statuses = {}
    unexplained = []
    reasons = {}
    def check(name, status):
        statuses.setdefault(name, {}).setdefault(str(status), 0)
        statuses[name][str(status)] += 1
        if status not in (0, 1, 2, 3):
            unexplained.append(f"{name} returned {status}")

    inst = instantiate()
    assert inst, "instantiate"
    pending_begin = True
    states = []
    time = [0.0]
    for n in range(calls):
        op = rng.choice(["enter", "exit", "step", "step", "step", "set", "set", "get", "get",
                         "terminate", "reset", "getstate", "setstate", "freestate", "serialize",
                         "deserialize", "garbled", "setup", "reinstantiate", "enterstep"])
        before = logged[0]
        name = op
        if op in ("reset", "reinstantiate") or rng.random() < 0.05:
            # Mostly, a fresh or reset instance is then initialised as it should be, so the
            # sequences reach step mode too.
            pending_begin = rng.random() < 0.8
        if op == "reinstantiate":
            for s in states:
                st = C.c_void_p(s)
                (lib.fmi2FreeFMUstate if fmi == 2 else lib.fmi3FreeFMUState)(inst, C.byref(st))
            states = []
            (lib.fmi2FreeInstance if fmi == 2 else lib.fmi3FreeInstance)(inst)
            inst = instantiate()
            assert inst, "instantiate again"
            time[0] = 0.0
            op = "begin"
        if op == "begin" or (pending_begin and op == "step"):
            pending_begin = False
            steps = ([lambda: lib.fmi2SetupExperiment(inst, 0, 0.0, 0.0, 0, 0.0),
                      lambda: lib.fmi2EnterInitializationMode(inst),
                      lambda: lib.fmi2ExitInitializationMode(inst)] if fmi == 2 else
                     [lambda: lib.fmi3EnterInitializationMode(inst, False, 0.0, 0.0, False, 0.0),
                      lambda: lib.fmi3ExitInitializationMode(inst)])
            for f in steps:
                before = logged[0]
                s = f()
                check("begin", s)
                if s in (2, 3) and logged[0] == before:
                    unexplained.append(f"begin returned {s} with no logged reason")
            time[0] = 0.0
            continue
        if fmi == 2:
            if op == "enter": s = lib.fmi2EnterInitializationMode(inst)
            elif op == "exit": s = lib.fmi2ExitInitializationMode(inst)
            elif op in ("setup", "enterstep"): s = lib.fmi2SetupExperiment(inst, 0, 0.0, rng.choice([0.0, time[0], float("nan")]), 0, 0.0)
            elif op == "step":
                h = any_step(); s = lib.fmi2DoStep(inst, time[0], h, 1)
                if s == 0: time[0] += h
            elif op == "terminate": s = lib.fmi2Terminate(inst)
            elif op == "reset": s = lib.fmi2Reset(inst); time[0] = 0.0
        else:
            if op == "enter": s = lib.fmi3EnterInitializationMode(inst, False, 0.0, rng.choice([0.0, time[0], float("nan")]), False, 0.0)
            elif op == "exit": s = lib.fmi3ExitInitializationMode(inst)
            elif op == "enterstep": s = lib.fmi3EnterStepMode(inst)
            elif op == "setup": s = lib.fmi3Reset(inst); time[0] = 0.0
            elif op == "step":
                h = any_step()
                a, b, c, d = C.c_bool(), C.c_bool(), C.c_bool(), C.c_double()
                s = lib.fmi3DoStep(inst, time[0], h, True, C.byref(a), C.byref(b), C.byref(c), C.byref(d))
                if s == 0: time[0] += h
            elif op == "terminate": s = lib.fmi3Terminate(inst)
            elif op == "reset": s = lib.fmi3Reset(inst); time[0] = 0.0
        if op in ("set", "get"):
            vs = pick_vrs()
            kind = vs[0][1] if vs else rng.choice(["float", "int", "bool"])
            vs = [v for v in vs if v[1] == kind] if rng.random() < 0.8 else vs
            nv = counts(vs)
            vrs = (C.c_uint * max(len(vs), 1))(*[v[0] for v in vs])
            if kind == "float":
                buf = (C.c_double * max(nv, 1))(*[any_real() for _ in range(nv)])
            elif kind == "int":
                t = C.c_int if fmi == 2 else C.c_int64
                buf = (t * max(nv, 1))(*[rng.choice([0, 1, 2, -1, 99, 2**31 - 1]) for _ in range(nv)])
            else:
                t = C.c_int if fmi == 2 else C.c_bool
                buf = (t * max(nv, 1))(*[rng.choice([0, 1]) for _ in range(nv)])
            if rng.random() < 0.03 and nv > 0:
                buf = None  # a NULL array with values promised
            fn = {("float", 2): "Real", ("int", 2): "Integer", ("bool", 2): "Boolean",
                  ("float", 3): "Float64", ("int", 3): "Int64", ("bool", 3): "Boolean"}[(kind, fmi)]
            f = getattr(lib, f"fmi{fmi}{op.capitalize()}{fn}")
            name = f.__name__
            s = f(inst, vrs, len(vs), buf) if fmi == 2 else f(inst, vrs, len(vs), buf, nv)
        elif op == "getstate":
            st = C.c_void_p()
            s = (lib.fmi2GetFMUstate if fmi == 2 else lib.fmi3GetFMUState)(inst, C.byref(st))
            if s == 0 and st.value:
                states.append(st.value)
        elif op == "setstate":
            st = rng.choice(states) if states and rng.random() < 0.9 else None
            s = (lib.fmi2SetFMUstate if fmi == 2 else lib.fmi3SetFMUState)(inst, st)
        elif op == "freestate":
            if states and rng.random() < 0.9:
                st = C.c_void_p(states.pop(rng.randrange(len(states))))
            else:
                st = C.c_void_p()
            s = (lib.fmi2FreeFMUstate if fmi == 2 else lib.fmi3FreeFMUState)(inst, C.byref(st))
        elif op in ("serialize", "deserialize", "garbled"):
            size_fn = lib.fmi2SerializedFMUstateSize if fmi == 2 else lib.fmi3SerializedFMUStateSize
            ser_fn = lib.fmi2SerializeFMUstate if fmi == 2 else lib.fmi3SerializeFMUState
            de_fn = lib.fmi2DeSerializeFMUstate if fmi == 2 else lib.fmi3DeserializeFMUState
            st = rng.choice(states) if states else None
            size = C.c_size_t()
            s = size_fn(inst, st, C.byref(size))
            name = "serializedSize"
            if s == 0 and op != "serialize":
                blob = (C.c_char * max(size.value, 1))()
                check(name, s)
                s = ser_fn(inst, st, blob, size.value)
                name = "serialize"
                if s == 0:
                    data = bytearray(blob.raw[: size.value])
                    if op == "garbled" and data:
                        cut = rng.random() < 0.3
                        if cut:
                            data = data[: rng.randrange(len(data))]
                        else:
                            i = rng.randrange(len(data)); data[i] ^= 1 << rng.randrange(8)
                    out = C.c_void_p()
                    check(name, s)
                    buf = (C.c_char * max(len(data), 1)).from_buffer_copy(bytes(data) or b"\0")
                    s = de_fn(inst, buf, len(data), C.byref(out))
                    name = "deserialize_" + op
                    if s == 0 and out.value:
                        states.append(out.value)
                    if op == "garbled" and s == 0:
                        unexplained.append("a garbled state was accepted")
        check(name, s)
        if s in (2, 3):
            if logged[0] == before:
                unexplained.append(f"{name} returned {s} with no logged reason")
            else:
                r = reasons.setdefault(name, {})
                r[last_message[0][:70]] = r.get(last_message[0][:70], 0) + 1
    print(json.dumps({"statuses": statuses, "unexplained": unexplained[:20],
                      "logged": logged[0], "reasons": reasons}))
''')


def variables_of(md, fmi):
    """[vr, kind, count] of every variable a caller may name (dimensions for FMI 3)."""
    kinds = {"Real": "float", "Float64": "float", "Integer": "int", "Int64": "int",
             "Boolean": "bool"}
    robots = next((int(v.start) for v in md.modelVariables if v.name == "robots"), 1)
    out = []
    for v in md.modelVariables:
        if v.type not in kinds:
            continue
        count = robots if (fmi == 3 and v.dimensions) else 1
        out.append([v.valueReference, kinds[v.type], count])
    return out


@pytest.mark.parametrize("seed", [1, 2])
@pytest.mark.parametrize("fmi", [2, 3])
@pytest.mark.parametrize("model", ["controller", "swarm"])
def test_random_fmi_call_sequences_never_crash_and_every_refusal_says_why(fmu_path, model, fmi,
                                                                          seed):
    path = fmu_path(model, fmi, 3)
    md = read_model_description(path)
    d = extract(path)
    so = f"{d}/binaries/x86_64-linux/{md.coSimulation.modelIdentifier}.so"
    if fmi == 2:
        so = f"{d}/binaries/linux64/{md.coSimulation.modelIdentifier}.so"
    token = md.guid
    args = [sys.executable, "-c", DRIVER, so, str(fmi), token, f"{d}/resources", str(CALLS),
            str(seed), json.dumps(variables_of(md, fmi))]
    p = subprocess.run(args, capture_output=True, text=True, timeout=3000 if LONG else 120)
    assert p.returncode == 0, p.stderr[-3000:]
    out = json.loads(p.stdout.splitlines()[-1])
    assert out["unexplained"] == [], out
    statuses = out["statuses"]
    # The sequences did reach both sides: accepted steps and refused calls.
    assert statuses.get("step", {}).get("0", 0) > 0, statuses
    assert sum(n for s in statuses.values() for k, n in s.items() if k in ("2", "3")) > 0
