"""The swarm FMU (controller and ER1 world inside), FMI 2 and 3, through FMPy: it validates;
simulate_fmu with a structured input array that switches shapes mid-run equals the native run
of the same scenario and seed (er1_runner, no FMI layer) to 1e-9; FMU states roll back and,
serialised, continue exactly in a fresh process; two instances in one process are
independent."""

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from conftest import swarm_reference
from fmu_helpers import SWARM_METRICS, SWARM_POSES, TRANSFORM, Swarm

N = 6
DT = 0.1
STEPS = 30
# Shape 0 until 1 s, then shape 2; the formation shifts at 1.5 s.
SCHEDULE = [
    {"at": 0.0, "shape": 0, "transform": [0.0, 0.0, 0.0, 1.0]},
    {"at": 1.0, "shape": 2, "transform": [0.0, 0.0, 0.0, 1.0]},
    {"at": 1.5, "shape": 2, "transform": [0.5, -0.3, 0.2, 1.1]},
]


def shape_at(t):
    """The (shape, transform) the schedule gives at time t."""
    e = [e for e in SCHEDULE if e["at"] <= t + 1e-9][-1]
    return e["shape"], e["transform"]


@pytest.fixture(scope="module")
def reference():
    return swarm_reference(N, DT, STEPS, SCHEDULE)


@pytest.mark.parametrize("fmi", [2, 3])
def test_swarm_fmu_passes_fmpy_validation(fmu_path, fmi):
    path = fmu_path("swarm", fmi, N)
    assert validate_fmu(path) == []
    md = fmpy.read_model_description(path)
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    names = {v.name for v in md.modelVariables}
    metrics = set(SWARM_METRICS) | {"shape", "seed", "k", *TRANSFORM}
    if fmi == 2:
        assert {"x[1]", f"theta[{N}]"} | metrics <= names
    else:
        assert {"x", "theta", "robots"} | metrics <= names
        robots = next(v for v in md.modelVariables if v.name == "robots")
        assert robots.causality == "structuralParameter"
        x = next(v for v in md.modelVariables if v.name == "x")
        assert x.dimensions[0].valueReference == robots.valueReference


@pytest.mark.parametrize("fmi", [2, 3])
def test_simulate_fmu_with_a_shape_switch_matches_the_native_run(fmu_path, fmi, reference):
    path = fmu_path("swarm", fmi, N)
    dtype = [("time", np.float64), ("shape", np.int32)] + [(n, np.float64) for n in TRANSFORM]
    rows = []
    for k in range(STEPS + 1):
        shape, tr = shape_at(k * DT)
        rows.append((k * DT, shape, *tr))
    signals = np.array(rows, dtype=dtype)
    if fmi == 2:
        outputs = [f"{k}[{i + 1}]" for k in SWARM_POSES for i in range(N)] + SWARM_METRICS
    else:
        outputs = SWARM_POSES + SWARM_METRICS
    res = fmpy.simulate_fmu(path, start_time=0.0, stop_time=STEPS * DT, step_size=DT,
                            output_interval=DT, input=signals, output=outputs)
    assert len(res["time"]) == STEPS + 1
    worst = 0.0
    for k in range(STEPS):
        for name in SWARM_POSES:
            if fmi == 2:
                got = np.array([res[f"{name}[{i + 1}]"][k + 1] for i in range(N)])
            else:
                got = res[name][k + 1]
            worst = max(worst, float(np.max(np.abs(got - np.array(reference[k][name])))))
        for name in SWARM_METRICS:
            worst = max(worst, abs(res[name][k + 1] - reference[k][name]))
    assert worst <= 1e-9, worst
    # Not a comparison of constants: the robots drove, and the switch to shape 2 changed E
    # by more than the steps around it.
    x1 = [reference[k]["x"][0] for k in range(STEPS)]
    assert max(x1) - min(x1) > 0.05
    e = [r["energy"] for r in reference]
    assert abs(e[10] - e[9]) > 2 * abs(e[9] - e[8])


RESUME = textwrap.dedent('''
    import json, sys
    sys.path.insert(0, sys.argv[1])
    from fmu_helpers import Swarm
    from test_fmu_swarm import DT, shape_at
    c = Swarm(sys.argv[2], name="fresh")
    c.set_state(c.deserialize(open(sys.argv[3], "rb").read()))
    outs = []
    for k in range(12, 22):
        c.set_shape(*shape_at(k * DT))
        c.step(k * DT, DT)
        outs.append({n: (list(v) if hasattr(v, "__len__") else v) for n, v in c.outputs().items()})
    print(json.dumps(outs))
''')


@pytest.mark.parametrize("fmi", [2, 3])
def test_swarm_state_rolls_back_and_continues_in_a_fresh_process(fmu_path, fmi, tmp_path):
    path = fmu_path("swarm", fmi, N)
    c = Swarm(path)
    outs = []
    for k in range(22):
        if k == 12:
            state = c.get_state()
            (tmp_path / "state.bin").write_bytes(c.serialize(state))
        c.set_shape(*shape_at(k * DT))
        c.step(k * DT, DT)
        outs.append(c.outputs())
    # In-process rollback: the same steps again, bit for bit.
    c.set_state(state)
    c.free_state(state)
    for k in range(12, 22):
        c.set_shape(*shape_at(k * DT))
        c.step(k * DT, DT)
        again = c.outputs()
        for name in SWARM_POSES + SWARM_METRICS:
            assert np.array_equal(again[name], outs[k][name]), (k, name)
    c.free()
    here = str(Path(__file__).parent)
    p = subprocess.run([sys.executable, "-c", RESUME, here, path, str(tmp_path / "state.bin")],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    fresh = json.loads(p.stdout)
    for j, k in enumerate(range(12, 22)):
        for name in SWARM_POSES:
            assert fresh[j][name] == list(outs[k][name]), (k, name)
        for name in SWARM_METRICS:
            assert fresh[j][name] == outs[k][name], (k, name)


def test_two_swarm_instances_are_independent(fmu_path, reference):
    path = fmu_path("swarm", 3, N)
    a = Swarm(path, name="a")
    b = Swarm(path, name="b", unzipdir=a.unzipdir)
    for k in range(STEPS):
        a.set_shape(*shape_at(k * DT))
        b.set_shape(1)  # another shape all along
        a.step(k * DT, DT)
        b.step(k * DT, DT)
        oa = a.outputs()
        for name in SWARM_POSES:
            np.testing.assert_allclose(oa[name], reference[k][name], rtol=0, atol=1e-9)
    ob = b.outputs()
    assert not np.allclose(ob["x"], oa["x"])
    ref_b = swarm_reference(N, DT, STEPS, [{"at": 0.0, "shape": 1}])
    for name in SWARM_POSES:
        np.testing.assert_allclose(ob[name], ref_b[-1][name], rtol=0, atol=1e-9)
    a.free()
    b.free()


def test_swarm_refuses_bad_steps_shapes_and_transforms(fmu_path):
    c = Swarm(fmu_path("swarm", 3, N))
    with pytest.raises(Exception):
        c.step(0.0, 0.05)  # half a controller period
    with pytest.raises(Exception):
        c.fmu.setInt64([c.vars["shape"].valueReference], [99])
    with pytest.raises(Exception):
        c.set_real("transform.scale", [0.0])
    with pytest.raises(Exception):
        c.set_real("transform.x", [float("nan")])
    with pytest.raises(Exception):
        c.step(0.0, 1e9)  # 10^10 controller periods in one call: refused, not run for days
    c.step(0.0, 0.2)  # two controller periods: fine
    assert c.get_scalar("energy") > 0
    c.free()
