"""``isoswarm fmu --shape FILE`` (repeatable) packages a user's shape files after the shipped
shapes, into the controller FMU and the swarm FMU alike: the FMU's robots then descend the
user's own function, selected by its index."""

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract

import isoswarm
from fmu_helpers import Controller, Swarm

ROOT = Path(__file__).resolve().parents[2]
N = 5
KITE = """name = "kite"
[[outline]]
points = [[0.0, -3.0], [2.0, 0.0], [0.0, 4.0], [-2.0, 0.0]]
[sampling]
on_curve = 48
"""
BAR = """name = "bar"
[[outline]]
points = [[-4.0, -0.6], [4.0, -0.6], [4.0, 0.6], [-4.0, 0.6]]
[sampling]
on_curve = 48
"""


def isoswarm_cli(*args):
    prebuilt = os.environ.get("ISOSWARM_RELEASE_DIR")
    cmd = [str(Path(prebuilt) / "isoswarm")] if prebuilt else ["cargo", "run", "--release", "-q", "--"]
    return subprocess.run(cmd + [str(a) for a in args], cwd=ROOT, capture_output=True, text=True)


@pytest.fixture(scope="module")
def shape_files(tmp_path_factory):
    d = tmp_path_factory.mktemp("shapes")
    (d / "kite.toml").write_text(KITE)
    (d / "bar.toml").write_text(BAR)
    return d / "kite.toml", d / "bar.toml"


@pytest.mark.parametrize("fmi", [2, 3])
def test_the_controller_fmu_descends_a_packaged_users_shape(tmp_path, shape_files, fmi):
    out = tmp_path / "c.fmu"
    r = isoswarm_cli("fmu", "--model", "controller", "--fmi", fmi, "--robots", N, "--out", out,
                     "--shape", shape_files[0], "--shape", shape_files[1])
    assert r.returncode == 0, r.stderr
    assert "8 kite, 9 bar" in r.stdout
    c = Controller(str(out), unzipdir=extract(str(out)))
    rng = np.random.default_rng(3)
    pts = rng.uniform(-4, 4, (N, 2))
    for index, file in ((8, shape_files[0]), (9, shape_files[1])):
        c.set_inputs({"x": pts[:, 0], "y": pts[:, 1], "theta": np.zeros(N), "vx": np.zeros(N),
                      "vy": np.zeros(N), "omega": np.zeros(N), "shape": index, "active": [True] * N,
                      "transform": [0.0, 0.0, 0.0, 1.0]})
        c.step(0.0, 0.1)
        expected = isoswarm.Shape.from_file(file).function.values(pts)
        np.testing.assert_allclose(c.get_real("f"), expected, rtol=0, atol=1e-9)
    c.fmu.terminate()
    c.fmu.freeInstance()


def test_the_swarm_fmu_forms_a_packaged_users_shape(tmp_path, shape_files):
    out = tmp_path / "s.fmu"
    r = isoswarm_cli("fmu", "--model", "swarm", "--fmi", 3, "--robots", N, "--out", out,
                     "--shape", shape_files[1])
    assert r.returncode == 0, r.stderr
    s = Swarm(str(out), unzipdir=extract(str(out)))
    s.set_shape(8)
    for k in range(300):
        s.step(0.1 * k, 0.1)
    o = s.outputs()
    bar = isoswarm.Shape.from_file(shape_files[1]).function
    f = bar.values(np.column_stack([o["x"], o["y"]]))
    assert np.abs(f).max() < 0.3, f  # every robot on the bar's outline
    s.fmu.terminate()
    s.fmu.freeInstance()


def test_a_users_shape_that_cannot_be_packaged_is_one_line_naming_the_file(tmp_path, shape_files):
    clash = tmp_path / "g.toml"
    clash.write_text(KITE.replace('name = "kite"', 'name = "G"'))
    for files, message in (
        ([clash], f'{clash}: shape name "G" is a shipped shape'),
        ([shape_files[0], shape_files[0]], 'shape name "kite" is also'),
        ([tmp_path / "none.toml"], str(tmp_path / "none.toml")),
    ):
        args = [a for f in files for a in ("--shape", f)]
        r = isoswarm_cli("fmu", "--robots", N, "--out", tmp_path / "x.fmu", *args)
        assert r.returncode == 1 and message in r.stderr, r.stderr
        assert len(r.stderr.strip().splitlines()) == 1, r.stderr
        assert not (tmp_path / "x.fmu").exists()


@pytest.mark.parametrize("robots", [3, 7])
def test_the_controller_fmus_value_references_are_pythons_as_the_readme_says(tmp_path, robots):
    """Python's table without the three neighbour inputs: equal references up to the inputs,
    the outputs 3 lower (FMI 3)."""
    import fmpy

    out = tmp_path / "c.fmu"
    r = isoswarm_cli("fmu", "--model", "controller", "--fmi", 3, "--robots", robots, "--out", out)
    assert r.returncode == 0, r.stderr
    fmu = {v.name: v.valueReference for v in fmpy.read_model_description(str(out)).modelVariables
           if v.name != "time"}
    py = {v.name: v.value_reference for v in isoswarm.SwarmController(robots, model="er1").variables}
    hidden = ["neighbour_count", "neighbour_dx", "neighbour_dy"]
    assert set(py) - set(fmu) == set(hidden) and set(fmu) <= set(py)
    first_hidden = min(py[h] for h in hidden)
    for name, vr in fmu.items():
        assert vr == (py[name] if py[name] < first_hidden else py[name] - 3), name
    assert (py["ax"], fmu["ax"]) == (50, 47)
