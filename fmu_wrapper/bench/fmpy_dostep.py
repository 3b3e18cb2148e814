"""Cost of one controller doStep through FMPy (FMI 2, ctypes) against the native component step,
for 100 and 1,000 robots. Prints figures; it is not a test.

    /work/venv-fmu/bin/python fmu_wrapper/bench/fmpy_dostep.py
"""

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


def fmpy_step_seconds(n, steps, tmp):
    path = Path(tmp) / f"controller_{n}.fmu"
    run_example("build_fmu", "controller", 2, n, path)
    md = read_model_description(str(path))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    byname = {v.name: v.valueReference for v in md.modelVariables}
    side = math.ceil(math.sqrt(n))
    xs = [(i % side) * 0.6 - 6.0 for i in range(n)]
    ys = [(i // side) * 0.6 - 6.0 for i in range(n)]
    vx = [byname[f"x[{i + 1}]"] for i in range(n)]
    vy = [byname[f"y[{i + 1}]"] for i in range(n)]
    wl = [byname[f"wheel_left[{i + 1}]"] for i in range(n)]
    fmu.setReal(vx, xs)
    fmu.setReal(vy, ys)
    fmu.doStep(0.0, 0.1)
    t0 = time.perf_counter()
    for k in range(steps):
        fmu.doStep(k * 0.1, 0.1)
    step = (time.perf_counter() - t0) / steps
    t0 = time.perf_counter()
    for k in range(steps):
        fmu.setReal(vx, xs)
        fmu.setReal(vy, ys)
        fmu.doStep(k * 0.1, 0.1)
        fmu.getReal(wl)
    cycle = (time.perf_counter() - t0) / steps
    fmu.terminate()
    fmu.freeInstance()
    return step, cycle


def main():
    with tempfile.TemporaryDirectory() as tmp:
        print(f"{'robots':>7} {'native step':>12} {'FMPy doStep':>12} {'ratio':>6} "
              f"{'FMPy set+step+get':>18} {'ratio':>6}")
        for n in (100, 1000):
            steps = 200 if n == 100 else 50
            native = float(run_example("native_step_bench", n, steps * 5))
            step, cycle = fmpy_step_seconds(n, steps, tmp)
            print(f"{n:>7} {native * 1e6:>10.1f}us {step * 1e6:>10.1f}us {step / native:>6.2f} "
                  f"{cycle * 1e6:>16.1f}us {cycle / native:>6.2f}")


if __name__ == "__main__":
    sys.exit(main())
