"""FMU states: rolling a step back reproduces it; a serialised state restored in a fresh
process continues exactly as the original; a serialised state with any byte changed is refused;
several instances in one process are independent.
The controller is coupled with a Python unicycle plant through FMPy's step API."""

import json
import math
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from conftest import DT, inputs_at, reference
from fmu_helpers import OUTPUTS, Controller, Swarm

N = 5


def unicycle_step(row, out, dt):
    """Integrates each robot's commanded forward speed and yaw rate (a perfect unicycle)."""
    new = {k: (list(v) if isinstance(v, list) else v) for k, v in row.items()}
    for i in range(N):
        v, w = out["v_cmd"][i], out["omega_cmd"][i]
        th = row["theta"][i]
        new["x"][i] = row["x"][i] + v * math.cos(th) * dt
        new["y"][i] = row["y"][i] + v * math.sin(th) * dt
        new["theta"][i] = th + w * dt
        new["vx"][i] = v * math.cos(new["theta"][i])
        new["vy"][i] = v * math.sin(new["theta"][i])
        new["omega"][i] = w
    return new


@pytest.mark.parametrize("fmi", [2, 3])
def test_closed_loop_rollback_reproduces_the_step(fmu_path, fmi):
    c = Controller(fmu_path("controller", fmi, N))
    row = inputs_at(0.0, N)
    fed, got = [], []
    state = None
    for k in range(40):
        if k == 20:
            state = c.get_state()
            saved_row = {kk: (list(v) if isinstance(v, list) else v) for kk, v in row.items()}
        c.set_inputs(row)
        c.step(k * DT, DT)
        out = c.outputs()
        fed.append(row)
        got.append(out)
        row = unicycle_step(row, out, DT)
    # Roll back to step 20 and run the same 20 steps again: identical outputs.
    c.set_state(state)
    c.free_state(state)
    row = saved_row
    for k in range(20, 40):
        c.set_inputs(row)
        c.step(k * DT, DT)
        out = c.outputs()
        for name in OUTPUTS:
            assert np.array_equal(out[name], got[k][name]), (k, name)
        row = unicycle_step(row, out, DT)
    c.free()
    # The closed loop moved the robots and matches the native component on the same inputs.
    ref = reference("controller", N, fed)
    for k in range(40):
        for name in OUTPUTS:
            np.testing.assert_allclose(got[k][name], ref[k][name], rtol=0, atol=1e-9)


RESUME = textwrap.dedent('''
    import json, sys
    sys.path.insert(0, sys.argv[1])
    from conftest import DT, inputs_at
    from fmu_helpers import Controller
    c = Controller(sys.argv[2], name="fresh")
    c.set_state(c.deserialize(open(sys.argv[3], "rb").read()))
    outs = []
    for k in range(10, 20):
        c.set_inputs(inputs_at(k * DT, c.n))
        c.step(k * DT, DT)
        outs.append({n: list(v) for n, v in c.outputs().items()})
    print(json.dumps(outs))
''')


@pytest.mark.parametrize("fmi", [2, 3])
def test_serialized_state_continues_in_a_fresh_process(fmu_path, fmi, tmp_path):
    path = fmu_path("controller", fmi, N)
    c = Controller(path)
    outs = []
    for k in range(20):
        if k == 10:
            (tmp_path / "state.bin").write_bytes(c.serialize(c.get_state()))
        c.set_inputs(inputs_at(k * DT, N))
        c.step(k * DT, DT)
        outs.append(c.outputs())
    c.free()
    here = str(__import__("pathlib").Path(__file__).parent)
    p = subprocess.run([sys.executable, "-c", RESUME, here, path, str(tmp_path / "state.bin")],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    fresh = json.loads(p.stdout)
    for j, k in enumerate(range(10, 20)):
        for name in OUTPUTS:
            assert fresh[j][name] == list(outs[k][name]), (k, name)


def test_two_instances_in_one_process_are_independent(fmu_path):
    path = fmu_path("controller", 2, N)
    a = Controller(path, name="a")
    b = Controller(path, name="b", unzipdir=a.unzipdir)
    rows_a = [inputs_at(k * DT, N) for k in range(15)]
    rows_b = [dict(inputs_at(k * DT + 5.0, N), shape=1) for k in range(15)]
    for k in range(15):
        a.set_inputs(rows_a[k])
        b.set_inputs(rows_b[k])
        a.step(k * DT, DT)
        b.step(k * DT, DT)
        oa, ob = a.outputs(), b.outputs()
        ra = reference("controller", N, rows_a[: k + 1])[-1] if k in (0, 14) else None
        if ra is not None:
            rb = reference("controller", N, rows_b[: k + 1])[-1]
            for name in OUTPUTS:
                np.testing.assert_allclose(oa[name], ra[name], rtol=0, atol=1e-9)
                np.testing.assert_allclose(ob[name], rb[name], rtol=0, atol=1e-9)
    a.free()
    b.free()


@pytest.mark.parametrize("model,fmi", [("controller", 2), ("controller", 3), ("swarm", 2)])
def test_a_serialised_state_with_any_byte_flipped_is_refused(fmu_path, model, fmi):
    c = (Controller if model == "controller" else Swarm)(fmu_path(model, fmi, N))
    if model == "controller":
        c.set_inputs(inputs_at(0.0, N))
    c.step(0.0, DT)
    blob = c.serialize(c.get_state())
    # Every byte of a controller state; a spread of a few hundred of the larger swarm state.
    where = range(len(blob)) if model == "controller" else range(0, len(blob), len(blob) // 300)
    refused = 0
    for i in where:
        bad = bytearray(blob)
        bad[i] ^= 0x10
        try:
            c.deserialize(bytes(bad))
        except Exception as e:  # FMPy raises its own exception type for an fmiError status
            assert "Error" in type(e).__name__ or "error" in str(e).lower(), e
            refused += 1
    assert refused == len(where), f"{len(where) - refused} of {len(where)} flipped states accepted"
    # The intact state still deserialises, and the instance still steps.
    c.set_state(c.deserialize(blob))
    c.step(DT, DT)
    c.free()
