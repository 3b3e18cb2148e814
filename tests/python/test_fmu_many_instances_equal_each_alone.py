"""100 instances of each FMU (swarm and controller, FMI 2 and 3) in one FMPy process, each
fed its own inputs, stepped in turn and then from 4 threads at once (distinct instances per
thread): every instance's outputs equal, bit for bit, those of the same instance stepped
alone. A state shared between instances, or a call that is not safe beside another
instance's call on another thread, would show as a difference."""

import threading

import numpy as np
import pytest
from fmpy import extract

from conftest import inputs_at
from fmu_helpers import Controller, Swarm

INSTANCES = 100
THREADS = 4
N = 3
DT = 0.1
STEPS = 6


def make(kind, path, unzipdir, i):
    cls = Swarm if kind == "swarm" else Controller
    return cls(path, name=f"i{i}", unzipdir=unzipdir)


def feed(kind, inst, i, k):
    """Instance i's own inputs at step k."""
    t = k * DT
    if kind == "swarm":
        inst.set_shape(i % 3, (0.01 * i, -0.02 * (i % 7), 0.003 * i, 1.0 + 0.001 * i))
    else:
        row = inputs_at(t + 0.37 * i, N)
        row["transform"] = [0.01 * i, 0.0, 0.0, 1.0]
        inst.set_inputs(row)


def run(kind, inst, i, ks):
    outs = []
    for k in ks:
        feed(kind, inst, i, k)
        inst.step(k * DT, DT)
        outs.append(inst.outputs())
    return outs


def same(a, b):
    assert a.keys() == b.keys()
    for key in a:
        np.testing.assert_array_equal(np.asarray(a[key]), np.asarray(b[key]), err_msg=key)


@pytest.mark.parametrize("fmi", [2, 3])
@pytest.mark.parametrize("kind", ["swarm", "controller"])
def test_a_hundred_instances_in_turn_and_from_four_threads_equal_each_alone(fmu_path, kind, fmi):
    path = fmu_path(kind, fmi, N)
    unzipdir = extract(path)
    # Alone: one instance at a time, freed before the next is made.
    alone = []
    for i in range(INSTANCES):
        inst = make(kind, path, unzipdir, i)
        alone.append(run(kind, inst, i, range(STEPS)))
        inst.free()

    # In turn: all alive at once, step k of every instance before step k + 1 of any.
    insts = [make(kind, path, unzipdir, i) for i in range(INSTANCES)]
    in_turn = [[] for _ in range(INSTANCES)]
    for k in range(STEPS):
        for i, inst in enumerate(insts):
            in_turn[i] += run(kind, inst, i, [k])
    for inst in insts:
        inst.free()

    # From four threads: thread j owns instances j, j + 4, …; ctypes releases the GIL for
    # every FMI call, so the calls of different threads overlap.
    insts = [make(kind, path, unzipdir, i) for i in range(INSTANCES)]
    threaded = [None] * INSTANCES
    errors = []
    start = threading.Barrier(THREADS)

    def body(j):
        try:
            start.wait()
            mine = list(range(j, INSTANCES, THREADS))
            outs = {i: [] for i in mine}
            for k in range(STEPS):
                for i in mine:
                    outs[i] += run(kind, insts[i], i, [k])
            for i in mine:
                threaded[i] = outs[i]
        except BaseException as e:  # noqa: BLE001 - reported below
            errors.append(repr(e))

    threads = [threading.Thread(target=body, args=(j,)) for j in range(THREADS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for inst in insts:
        inst.free()
    assert errors == []

    for i in range(INSTANCES):
        for k in range(STEPS):
            same(in_turn[i][k], alone[i][k])
            same(threaded[i][k], alone[i][k])
    # The instances did differ from each other: the comparison could see a mix-up.
    key = "x" if kind == "swarm" else "wheel_left"
    assert not np.array_equal(alone[0][-1][key], alone[1][-1][key])
