"""Overhead of orchestrating from Python vs the native loop, ER1 robots, macro step 0.1 s.

For N robots (100 and 1,000 by default) on the letter G it times:

- native: ``Simulation.run`` -- the Rust run loop (sense, control at 10 Hz, 6 physics steps,
  plus the run's per-step metrics);
- python: a Python loop over the two components -- the world writes its sensed outputs straight
  into the controller's input buffers (``world.get_into(name, ctrl.view(name))`` for every
  shared input: real, boolean and integer alike), ``do_step`` it, hand the wheel
  commands to the world from the controller's output views, ``do_step`` it for 0.1 s --
  timing separately what is spent inside the two ``do_step`` calls (the native work);

and prints the overhead: Python-side time outside ``do_step`` over the time inside. Goal: under
5% at 1,000 robots. Prints figures; not a timed test.

    python bench/overhead.py [--robots 100 1000] [--steps 50]
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

import isoswarm

SHARED = ("active", "x", "y", "theta", "vx", "vy", "omega",
          "neighbour_count", "neighbour_dx", "neighbour_dy")

SCENARIO = """
name = "overhead"
seed = 1
duration = 1000.0
[robots]
count = 100
model = "er1"
initial = {{ kind = "uniform", region = {{ min_x = -{h}, min_y = -{h}, max_x = {h}, max_y = {h} }}, min_separation = 0.8 }}
[arena]
min_x = -{a}
min_y = -{a}
max_x = {a}
max_y = {a}
[rates]
physics_hz = 60.0
controller_hz = 10.0
[[schedule]]
at = 0.0
shape = "G"
transform = {{ scale = {s} }}
"""


def half_width(n: int) -> float:
    """Half-width (m) of a start square with room for n robots 0.8 m apart."""
    return max(9.0, 0.8 * n ** 0.5)


def scenario(n: int) -> str:
    h = half_width(n)
    return SCENARIO.format(h=h, a=h + 3.0, s=h / 6.0)


def native(n: int, steps: int) -> float:
    """The Rust run loop (with its per-step metrics), seconds per macro step."""
    sim = isoswarm.Simulation.from_toml(scenario(n), robots=n)
    sim.run(until=0.5)  # warm up
    t0 = time.perf_counter()
    sim.run(until=0.5 + steps * 0.1)
    return (time.perf_counter() - t0) / steps


def python_loop(n: int, steps: int) -> tuple[float, float]:
    """A Python loop over the two components: (seconds per macro step, of which in do_step)."""
    with tempfile.NamedTemporaryFile("w", suffix=".toml", delete=False) as f:
        f.write(scenario(n))
    try:
        world = isoswarm.World.from_scenario(f.name, robots=n)
    finally:
        os.unlink(f.name)
    g = isoswarm.Shape.builtin("G").transformed(scale=half_width(n) / 6.0)
    ctrl = isoswarm.SwarmController(n, [("G", g)], model="er1", max_neighbours=world.max_neighbours,
                                    params={"limits": {"track": 0.38, "wheel_speed": 0.5, "speed": 0.5}})
    dt = 0.1
    inside = 0.0
    # The world writes into the controller's own input buffers (zero-copy views of every
    # array: float64, the bool flags and the uint32 neighbour counts).
    views = {name: ctrl.view(name) for name in SHARED}
    wheels = {name: ctrl.view(name) for name in ("wheel_left", "wheel_right")}

    def macro(t: float) -> None:
        nonlocal inside
        for name, view in views.items():
            world.get_into(name, view)
        t0 = time.perf_counter()
        ctrl.do_step(t, dt)
        inside += time.perf_counter() - t0
        for name, view in wheels.items():
            world.set(name, view)
        t0 = time.perf_counter()
        world.do_step(t, dt)
        inside += time.perf_counter() - t0

    for k in range(5):
        macro(k * dt)
    inside = 0.0
    t0 = time.perf_counter()
    for k in range(steps):
        macro((5 + k) * dt)
    return (time.perf_counter() - t0) / steps, inside / steps


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--robots", type=int, nargs="+", default=[100, 1000])
    p.add_argument("--steps", type=int, default=50)
    a = p.parse_args()
    print(f"{'robots':>7} {'native loop':>12} {'python loop':>12} {'in do_step':>11} "
          f"{'boundary':>9} {'overhead':>9}   (ms per 0.1 s macro step)")
    for n in a.robots:
        nat = native(n, a.steps)
        py, inside = python_loop(n, a.steps)
        print(f"{n:>7} {1e3 * nat:>12.3f} {1e3 * py:>12.3f} {1e3 * inside:>11.3f} "
              f"{1e3 * (py - inside):>9.3f} {100 * (py - inside) / inside:>8.1f}%")
    print("overhead = time outside the two do_step calls / time inside them; the native loop also")
    print("computes the run's metrics every step, which the Python loop does not")


if __name__ == "__main__":
    main()
