"""Shared fixtures of the FMU tests: packaged FMUs and the native reference, both built with
cargo (release) on first use."""

import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
DT = 0.1


def cargo_run_example(name, *args, stdin=None):
    # scripts/test-all.sh builds the examples once and says where (ISOSWARM_RELEASE_DIR);
    # run on their own, the tests build them with cargo.
    prebuilt = os.environ.get("ISOSWARM_RELEASE_DIR")
    if prebuilt:
        cmd = [str(Path(prebuilt) / "examples" / name)]
    else:
        cmd = ["cargo", "run", "--release", "-q", "-p", "isoswarm-fmu", "--example", name, "--"]
    return subprocess.run(
        cmd + [str(a) for a in args],
        cwd=ROOT,
        check=True,
        input=stdin,
        capture_output=True,
        text=True,
    ).stdout


@pytest.fixture(scope="session")
def fmu_path(tmp_path_factory):
    """fmu_path(model, fmi, robots) -> path of a packaged FMU (built once per test run)."""
    cache = {}
    out_dir = tmp_path_factory.mktemp("fmus")

    def make(model, fmi, robots):
        key = (model, fmi, robots)
        if key not in cache:
            out = out_dir / f"{model}_fmi{fmi}_{robots}.fmu"
            cargo_run_example("build_fmu", model, fmi, robots, out)
            cache[key] = str(out)
        return cache[key]

    return make


def reference(model, robots, rows, dt=DT):
    """Runs the native component (no FMI layer) on input rows; returns output rows."""
    text = "\n".join(json.dumps(r) for r in rows) + "\n"
    out = cargo_run_example("reference_run", model, robots, dt, stdin=text)
    return [json.loads(line) for line in out.splitlines()]


def poses(t, n):
    """Smooth, deterministic pose estimates of n robots on ellipses around the origin."""
    out = {k: [] for k in ["x", "y", "theta", "vx", "vy", "omega"]}
    for i in range(n):
        a = 2 * math.pi * i / n + 0.3 * t
        r = 1.5 + 0.4 * i / n
        out["x"].append(r * math.cos(a))
        out["y"].append(0.8 * r * math.sin(a))
        out["vx"].append(-0.3 * r * math.sin(a))
        out["vy"].append(0.24 * r * math.cos(a))
        out["theta"].append(math.atan2(out["vy"][-1], out["vx"][-1]))
        out["omega"].append(0.3)
    return out


def inputs_at(t, n):
    """Inputs at time t: poses, the shape switching at 1.05 s, the transform at 2.05 s, one
    robot leaving at 1.55 s."""
    row = poses(t, n)
    row["shape"] = 0 if t < 1.05 else 2
    row["transform"] = [0.0, 0.0, 0.0, 1.0] if t < 2.05 else [0.3, -0.2, 0.5, 1.2]
    row["active"] = [not (i == n - 1 and t >= 1.55) for i in range(n)]
    return row


@pytest.fixture
def ramp_inputs():
    return inputs_at


def swarm_reference(robots, dt, steps, schedule, seed=None):
    """The native run of the swarm FMU's scenario (er1_runner, no FMI layer) with `schedule`
    (entries {"at", "shape", "transform"}); returns one output row per step of `dt`."""
    text = "\n".join(json.dumps(e) for e in schedule) + "\n"
    args = [robots, dt, steps] + ([seed] if seed is not None else [])
    out = cargo_run_example("swarm_reference", *args, stdin=text)
    return [json.loads(line) for line in out.splitlines()]
