"""Several threads calling methods on one controller, world or simulation take turns: a call
that releases the GIL (`do_step`, `step`, `run`) keeps the object until it returns, and the
others wait for it instead of failing with "Already borrowed". The result is the same as the
same calls made one after another."""

import threading

import numpy as np

import isoswarm

THREADS = 4


def hammer(calls_per_thread, work):
    """Runs `work(thread, k)` from THREADS threads at once; returns what they raised."""
    errors = []
    start = threading.Barrier(THREADS)

    def body(i):
        try:
            start.wait()
            for k in range(calls_per_thread):
                work(i, k)
        except BaseException as e:  # noqa: BLE001 - reported by the test
            errors.append(repr(e))

    threads = [threading.Thread(target=body, args=(i,)) for i in range(THREADS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return errors


def controller():
    c = isoswarm.SwarmController(40, ["er1_ellipse"], max_neighbours=4, seed=3)
    rng = np.random.default_rng(5)
    c.set("x", rng.uniform(-3, 3, 40))
    c.set("y", rng.uniform(-3, 3, 40))
    return c


def test_threads_stepping_one_controller_take_turns():
    c = controller()
    dt = 0.1

    def work(i, k):
        c.do_step(k * dt, dt)
        c.get("wheel_left")
        c.set("theta", 0.1 * i)
        _ = c.params, c.library, repr(c)

    assert hammer(50, work) == []
    assert np.isfinite(c.get("wheel_left")).all()


def test_threads_stepping_one_world_take_turns():
    poses = np.array([[x, y, 0.0] for x in range(-3, 4, 2) for y in range(-3, 4, 2)], float)
    w = isoswarm.World(poses, physics_hz=60.0)

    def work(i, k):
        w.set("wheel_left", np.full(w.robots, 0.1 * (i + 1)))
        w.do_step(k / 60.0, 1.0 / 60.0)
        w.get("x")
        _ = repr(w), w.snapshot()

    assert hammer(20, work) == []
    assert np.isfinite(w.get("x")).all()


def test_threads_stepping_one_simulation_take_turns_and_end_as_one_thread_would():
    def sim():
        return isoswarm.Simulation(["G"], robots=12, seed=4, duration=10.0)

    shared = sim()

    def work(i, k):
        shared.step()
        _ = shared.poses, shared.metrics, shared.time, repr(shared)

    assert hammer(10, work) == []
    alone = sim()
    for _ in range(THREADS * 10):
        alone.step()
    assert shared.steps == alone.steps == THREADS * 10
    np.testing.assert_array_equal(shared.poses, alone.poses)


def test_a_run_in_one_thread_and_reads_in_others_take_turns():
    s = isoswarm.Simulation(["G"], robots=12, seed=4, duration=10.0)
    s.step()
    errors = []

    def reader():
        try:
            for _ in range(200):
                _ = s.time, s.poses, s.summary()
        except BaseException as e:  # noqa: BLE001
            errors.append(repr(e))

    readers = [threading.Thread(target=reader) for _ in range(3)]
    for t in readers:
        t.start()
    s.run(until=5.0)
    for t in readers:
        t.join()
    assert errors == []
    assert abs(s.time - 5.0) < 1e-9
