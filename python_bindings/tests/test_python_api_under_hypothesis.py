"""The Python API under a property-based fuzzer (hypothesis, derandomized so every run tries
the same cases): constructors and calls with arbitrary numbers, arrays, names and orders raise
only the documented exceptions (`isoswarm.Error` and its subclasses, `ValueError` for a bad
value or shape, `TypeError` for a wrong type, `IndexError` for a slot out of range,
`OverflowError` for an integer too large for its argument), never crash the interpreter and
never leave an object unusable. ISOSWARM_LONG_FAULTS=1 tries 20 times as many cases."""

import math
import os

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import isoswarm

DOCUMENTED = (isoswarm.Error, ValueError, TypeError, IndexError, OverflowError)
LONG = os.environ.get("ISOSWARM_LONG_FAULTS") == "1"
CASES = settings(
    max_examples=(1000 if LONG else 50),
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)

floats = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 1e-300, 1e300, -1.0, 0.1, 2.0]),
)
small_floats = st.floats(-30, 30, allow_nan=False)
counts = st.one_of(
    st.integers(-3, 40),
    st.sampled_from([0, 1, 1025, 10**7, 2**31, 2**63, 2**64 + 1, -(2**63)]),
)
names = st.one_of(
    st.sampled_from(["er1_ellipse", "G", "P", "circle", "", "nope", "../x", "\x00", "G\x1b[2J"]),
    st.text(max_size=12),
)
arrays = st.one_of(
    st.lists(floats, max_size=12).map(np.array),
    st.lists(st.lists(small_floats, min_size=2, max_size=3), max_size=12).map(
        lambda rows: np.array(rows, dtype=object) if len({len(r) for r in rows}) > 1 else np.array(rows)
    ),
    st.sampled_from([np.zeros((0, 2)), np.zeros((3, 2), dtype=np.int32), np.ones((2, 2, 2)), "x", None, 3]),
)


def documented(call, *args, **kwargs):
    """Calls; a documented exception is an answer, anything else fails the test."""
    try:
        return call(*args, **kwargs)
    except DOCUMENTED:
        return None


@CASES
@given(robots=counts, shapes=st.lists(names, max_size=3), k=counts,
       robot=st.sampled_from(["point-mass", "unicycle", "er1", "tank", ""]),
       params=st.one_of(st.none(), st.dictionaries(st.sampled_from(["k", "c", "law", "kk", "repulsion"]),
                                                   st.one_of(floats, names, st.integers()), max_size=3)),
       seed=st.one_of(st.integers(0, 2**64 - 1), st.integers(-5, -1)))
def test_a_controller_built_from_any_arguments_is_refused_or_works(robots, shapes, k, robot, params, seed):
    c = documented(isoswarm.SwarmController, robots, shapes or None, max_neighbours=k,
                   robot=robot, params=params, seed=seed)
    if c is not None:
        documented(c.do_step, 0.0, 0.1)
        assert c.robots == robots


@CASES
@given(calls=st.lists(st.tuples(
    st.sampled_from(["set", "get", "do_step", "select", "view", "restore", "set_params", "get_into"]),
    st.one_of(st.sampled_from(["x", "y", "theta", "active", "shape", "k", "wheel_left",
                               "neighbour_dx", "neighbour_count", "transform.scale"]),
              st.integers(-2, 400), names),
    st.one_of(floats, arrays, st.integers(-3, 3), st.booleans(), names),
    st.integers(-2, 8)), max_size=12))
def test_any_sequence_of_controller_calls_raises_only_documented_errors(calls):
    c = isoswarm.SwarmController(5, ["er1_ellipse", "G"], max_neighbours=3, seed=1)
    t = 0.0
    for op, key, value, start in calls:
        if op == "set":
            documented(c.set, key, value, start)
        elif op == "get":
            documented(c.get, key, start)
        elif op == "get_into":
            documented(c.get_into, key, np.zeros(5), start)
        elif op == "view":
            documented(c.view, key)
        elif op == "select":
            documented(c.select, key, None if start < 0 else (value if isinstance(value, tuple) else None))
        elif op == "restore":
            documented(c.restore, value if isinstance(value, bytes) else str(value).encode())
        elif op == "set_params":
            documented(c.set_params, {str(key): value if not isinstance(value, np.ndarray) else 1.0})
        else:
            dt = value if isinstance(value, float) else 0.1
            if documented(c.do_step, t, dt) is not None or True:
                t += 0.1
    # Still usable: a snapshot restores, a valid step answers.
    c.restore(c.snapshot())
    documented(c.do_step, t, 0.1)


@CASES
@given(poses=st.one_of(st.lists(st.tuples(small_floats, small_floats, small_floats), min_size=1, max_size=6)
                       .map(np.array), arrays),
       arena=st.one_of(st.none(), floats, st.tuples(floats, floats, floats, floats)),
       hz=st.one_of(st.just(60.0), floats, st.sampled_from([1e6, 1e9])),
       rng_=st.one_of(st.just(2.0), floats), k=st.one_of(st.just(4), counts),
       steps=st.lists(st.tuples(floats, st.sampled_from(["wheel_left", "force_x", "x", "nope"]), floats), max_size=4))
def test_a_world_from_any_arguments_is_refused_or_steps(poses, arena, hz, rng_, k, steps):
    w = documented(isoswarm.World, poses, arena=arena, physics_hz=hz, sensing_range=rng_, max_neighbours=k)
    if w is None:
        return
    for dt, key, v in steps:
        documented(w.set, key, v)
        if isinstance(dt, float) and math.isfinite(dt) and 0 < dt < 1:
            documented(w.do_step, w.time, dt)
        else:
            documented(w.do_step, w.time, dt)
    w.restore(w.snapshot())


@CASES
@given(on_curve=arrays, inside=st.one_of(st.none(), arrays), points=arrays)
def test_a_fit_of_any_points_is_refused_or_evaluates(on_curve, inside, points):
    f = documented(isoswarm.ImplicitFunction.fit, on_curve, inside)
    if f is not None:
        documented(f.evaluate, points)
        documented(f.zero_contour, (-3.0, -3.0, 3.0, 3.0), 0.5)


@CASES
@given(name=names, outlines=st.lists(st.lists(st.tuples(small_floats, small_floats), max_size=8), max_size=3),
       on_curve=counts)
def test_a_shape_from_any_polygons_is_refused_or_fits(name, outlines, on_curve):
    s = documented(isoswarm.Shape.from_polygons, name, [np.array(o, dtype=float).reshape(-1, 2) for o in outlines],
                   on_curve=on_curve)
    if s is not None:
        documented(s.evaluate, np.zeros((3, 2)))


@CASES
@given(shapes=st.lists(st.one_of(st.just("G"), names), max_size=2),
       robots=st.one_of(st.integers(1, 12), counts), model=st.sampled_from(["point-mass", "er1", "x"]),
       duration=st.one_of(st.just(5.0), floats), switch=st.one_of(st.just(2.0), floats),
       region=st.one_of(st.just(4.0), floats), arena=st.one_of(st.just(8.0), floats),
       controller_hz=st.one_of(st.just(10.0), floats, st.sampled_from([1e6])),
       physics_hz=st.sampled_from([100.0, 60.0, 0.0, -1.0, math.nan, 1e9]),
       delta=st.one_of(st.just(0.2), floats), until=st.one_of(st.just(1.0), floats))
def test_a_simulation_from_any_keywords_is_refused_or_steps(shapes, robots, model, duration, switch, region,
                                                            arena, controller_hz, physics_hz, delta, until):
    if isinstance(robots, int) and 50 < robots < 10**6:
        robots = 50  # within the limit but slow: the limit itself is tested elsewhere
    s = documented(isoswarm.Simulation, shapes or None, robots=robots, model=model, duration=duration,
                   switch_every=switch, region=region, arena=arena, controller_hz=controller_hz,
                   physics_hz=physics_hz, delta=delta)
    if s is None:
        return
    documented(s.step)
    documented(s.run, until=min(until, s.time + 0.5) if math.isfinite(until) else until)
    documented(s.switch, shapes[0] if shapes else "G")
    documented(s.summary)


@CASES
@given(text=st.one_of(
    st.text(max_size=200),
    st.sampled_from(["[robots]\ncount = -1", "name = 'x'\nseed = 18446744073709551616",
                     "[[schedule]]\nat = nan\nshape = 'G'", "duration = 1e308", "[rates]\nphysics_hz = 1e9"]),
))
def test_a_simulation_from_any_toml_text_is_refused_or_steps(text):
    s = documented(isoswarm.Simulation.from_toml, text, "fuzz.toml")
    if s is not None:
        documented(s.step)


def test_a_read_of_no_element_of_a_scalar_is_a_component_error_on_every_component():
    # Found by the fuzzer: `get("k", 1)` (start past a scalar, nothing left to read) panicked
    # in the component, on the controller and the world alike.
    c = isoswarm.SwarmController(3, ["er1_ellipse"])
    w = isoswarm.World(np.zeros((2, 3)) + [[0, 0, 0], [1, 1, 0]])
    for comp, name in [(c, "k"), (c, "shape"), (c, "transform.scale"), (w, "physics_dt"), (w, "robots")]:
        for call in [lambda: comp.get(name, 1), lambda: comp.get(name, 0, 0)]:
            try:
                call()
            except isoswarm.ComponentError:
                pass
            else:
                raise AssertionError(f"{name}: an empty read of a scalar was accepted")


def test_a_simulation_in_an_arena_of_thousands_of_km_steps_in_bounded_memory():
    # Found by the fuzzer: the coverage metric sampled the zero contour across the whole arena
    # every 5 cm, 6 GB and more for an arena of 3.5e16 m.
    s = isoswarm.Simulation(None, robots=1, model="er1", duration=5.0, region=0.1, arena=3.5e16,
                            physics_hz=60.0)
    assert s.step()["robots"] == 1
