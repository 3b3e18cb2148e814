"""The controller FMU, driven by FMPy, gives the native component's outputs for the same
inputs: through simulate_fmu with a structured input array, and through the step API."""

import numpy as np
import fmpy
import pytest

from conftest import DT, inputs_at, reference
from fmu_helpers import OUTPUTS, TRANSFORM, Controller

N = 6
STEPS = 30


def test_simulate_fmu_fmi2_matches_native(fmu_path):
    path = fmu_path("controller", 2, N)
    grid = [k * DT for k in range(STEPS + 1)]
    times = sorted(set(grid + [1.05, 1.55, 2.05]))
    names = [f"{k}[{i + 1}]" for k in ["x", "y", "theta", "vx", "vy", "omega"] for i in range(N)]
    dtype = [("time", np.float64)] + [(n, np.float64) for n in names]
    dtype += [("shape", np.int32)] + [(n, np.float64) for n in TRANSFORM]
    dtype += [(f"active[{i + 1}]", np.bool_) for i in range(N)]
    rows = []
    for t in times:
        r = inputs_at(t, N)
        vals = [t] + [r[k][i] for k in ["x", "y", "theta", "vx", "vy", "omega"] for i in range(N)]
        vals += [r["shape"]] + list(r["transform"]) + list(r["active"])
        rows.append(tuple(vals))
    signals = np.array(rows, dtype=dtype)
    out_names = [f"{k}[{i + 1}]" for k in OUTPUTS for i in range(N)]
    res = fmpy.simulate_fmu(path, start_time=0.0, stop_time=STEPS * DT, step_size=DT,
                            output_interval=DT, input=signals, output=out_names)
    # FMPy also stops at the input changes (1.05, 1.55, 2.05 s): the step ending at row j
    # starts at row j-1, with the inputs of that time.
    t = res["time"]
    assert len(t) == STEPS + 1 + 3 and abs(t[-1] - STEPS * DT) < 1e-9
    rows = [dict(inputs_at(t[j - 1], N), t=t[j - 1], dt=t[j] - t[j - 1]) for j in range(1, len(t))]
    ref = reference("controller", N, rows)
    worst = 0.0
    for k in range(len(rows)):
        for name in OUTPUTS:
            got = np.array([res[f"{name}[{i + 1}]"][k + 1] for i in range(N)])
            worst = max(worst, float(np.max(np.abs(got - np.array(ref[k][name])))))
    assert worst <= 1e-9, worst
    # The run is not trivial: wheels are commanded, and the departed robot gets zeros.
    assert np.max(np.abs(res["wheel_left[1]"])) > 0.01
    assert res[f"wheel_left[{N}]"][-1] == 0.0


@pytest.mark.parametrize("fmi", [2, 3])
def test_step_api_matches_native(fmu_path, fmi):
    c = Controller(fmu_path("controller", fmi, N))
    rows = [inputs_at(k * DT, N) for k in range(STEPS)]
    ref = reference("controller", N, rows)
    for k, row in enumerate(rows):
        c.set_inputs(row)
        c.step(k * DT, DT)
        out = c.outputs()
        for name in OUTPUTS:
            np.testing.assert_allclose(out[name], ref[k][name], rtol=0, atol=1e-9)
    c.free()
