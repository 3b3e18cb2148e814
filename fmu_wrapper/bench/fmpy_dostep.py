"""Cost of one doStep through FMPy (FMI 2, ctypes) against the native component step, for 100
and 1,000 robots, of the controller FMU and of the swarm FMU (controller and ER1 world inside:
one doStep of 0.1 s is one controller period and 6 physics steps). Prints figures; it is not a
test.

    python fmu_wrapper/bench/fmpy_dostep.py [--model controller|swarm|both]

"FMPy set+step+get" adds the per-step traffic of a master: the controller's poses in and wheel
commands out; the swarm's shape in and every robot's x, y, theta and the metrics out.
"""

import argparse
import math
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[2]


def run_example(name, *args):
    cmd = ["cargo", "run", "--release", "-q", "-p", "isoswarm-fmu", "--example", name, "--"]
    return subprocess.run(cmd + [str(a) for a in args], cwd=ROOT, check=True,
                          capture_output=True, text=True).stdout.strip()


def fmpy_step_seconds(model, n, steps, tmp):
    path = Path(tmp) / f"{model}_{n}.fmu"
    run_example("build_fmu", model, 2, n, path)
    md = read_model_description(str(path))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    byname = {v.name: v.valueReference for v in md.modelVariables}
    if model == "controller":
        side = math.ceil(math.sqrt(n))
        xs = [(i % side) * 0.6 - 6.0 for i in range(n)]
        ys = [(i // side) * 0.6 - 6.0 for i in range(n)]
        vx = [byname[f"x[{i + 1}]"] for i in range(n)]
        vy = [byname[f"y[{i + 1}]"] for i in range(n)]
        outs = [byname[f"wheel_left[{i + 1}]"] for i in range(n)]

        def io():
            fmu.setReal(vx, xs)
            fmu.setReal(vy, ys)

        io()
    else:
        outs = [byname[f"{k}[{i + 1}]"] for k in ("x", "y", "theta") for i in range(n)]
        outs += [byname[k] for k in ("fraction_converged", "mean_distance", "energy")]
        shape = [byname["shape"]]

        def io():
            fmu.setInteger(shape, [0])

    fmu.doStep(0.0, 0.1)  # warm-up (the swarm extracts its shape's zero contour here)
    t0 = time.perf_counter()
    for k in range(steps):
        fmu.doStep((k + 1) * 0.1, 0.1)
    step = (time.perf_counter() - t0) / steps
    t0 = time.perf_counter()
    for k in range(steps):
        io()
        fmu.doStep((steps + k + 1) * 0.1, 0.1)
        fmu.getReal(outs)
    cycle = (time.perf_counter() - t0) / steps
    fmu.terminate()
    fmu.freeInstance()
    return step, cycle


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--model", choices=["controller", "swarm", "both"], default="both")
    models = ["controller", "swarm"] if ap.parse_args().model == "both" else [ap.parse_args().model]
    with tempfile.TemporaryDirectory() as tmp:
        print(f"{'model':>10} {'robots':>7} {'native step':>12} {'FMPy doStep':>12} {'ratio':>6} "
              f"{'FMPy set+step+get':>18} {'ratio':>6}")
        for model in models:
            for n in (100, 1000):
                if model == "controller":
                    steps = 200 if n == 100 else 50
                else:
                    steps = 40 if n == 100 else 10
                native = float(run_example("native_step_bench", n, steps * 2, model))
                step, cycle = fmpy_step_seconds(model, n, steps, tmp)
                print(f"{model:>10} {n:>7} {native * 1e6:>10.1f}us {step * 1e6:>10.1f}us "
                      f"{step / native:>6.2f} {cycle * 1e6:>16.1f}us {cycle / native:>6.2f}")


if __name__ == "__main__":
    sys.exit(main())
