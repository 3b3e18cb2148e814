"""The controller and world components: variable table, get/set, stepping, rollback, errors."""

import numpy as np
import pytest

import isoswarm


@pytest.fixture
def ctrl() -> isoswarm.SwarmController:
    return isoswarm.SwarmController(6, ["er1_ellipse", "G"], max_neighbours=4, seed=1)


def test_variable_table(ctrl):
    names = [v.name for v in ctrl.variables]
    assert names[:2] == ["robots", "max_neighbours"]
    refs = [v.value_reference for v in ctrl.variables]
    assert refs == list(range(1, len(refs) + 1))
    x = ctrl.variable("x")
    assert (x.causality, x.variability, x.type, x.dtype, x.unit) == ("input", "continuous", "real", "float64", "m")
    assert x.shape == [6] and x.dim_names == ["robots"] and x.size == 6 and x.is_array
    assert ctrl.variable(x.value_reference).name == "x"
    assert "pose estimate" in x.description and x.start == 0.0 and "Variable(" in repr(x)
    assert {v.causality for v in ctrl.inputs} == {"input"}
    assert {v.causality for v in ctrl.outputs} == {"output"}
    assert {v.causality for v in ctrl.parameters} <= {"parameter", "structuralParameter"}
    assert ctrl.variable("neighbour_dx").shape == [6, 4]


def test_get_set_by_name_and_reference(ctrl):
    ctrl.set("x", np.arange(6.0))
    np.testing.assert_array_equal(ctrl.get("x"), np.arange(6.0))
    vr = ctrl.variable("y").value_reference
    ctrl.set(vr, np.full(6, 0.5))
    np.testing.assert_array_equal(ctrl.get(vr), np.full(6, 0.5))
    ctrl.set("x", 1.5)  # broadcast
    assert (ctrl.get("x") == 1.5).all()
    ctrl.set("x", np.array([9.0, 8.0]), start=2)
    np.testing.assert_array_equal(ctrl.get("x", start=2, count=2), [9.0, 8.0])
    ctrl.set("k", 2.5)
    assert ctrl.get("k") == 2.5 and ctrl.params["k"] == 2.5
    ctrl.set("active", np.array([True, False, True, True, True, True]))
    assert ctrl.get("active").dtype == np.bool_ and not ctrl.get("active")[1]
    ctrl.set("neighbour_count", np.zeros(6, dtype=np.int64))
    assert ctrl.get("neighbour_count").dtype == np.int64
    assert ctrl.get("robots") == 6 and ctrl.get("repulsion.enabled") in (True, False)
    ctrl.set("neighbour_dx", np.ones((6, 4)))
    assert ctrl.get("neighbour_dx").shape == (6, 4)
    ctrl.set_many({"vx": np.zeros(6), "vy": np.zeros(6)})
    out = np.empty(6)
    ctrl.get_into("x", out)
    np.testing.assert_array_equal(out, ctrl.get("x"))


@pytest.mark.parametrize(
    "key, value, exc, match",
    [
        ("x", np.zeros(5), ValueError, r"'x' expects shape \(6,\), got an array of shape \(5,\)"),
        ("x", np.zeros(6, dtype=np.float32), TypeError, "x must be a float64 array"),
        ("neighbour_dx", np.zeros((4, 6)), ValueError, r"expects shape \(6, 4\)"),
        ("active", np.zeros(6), TypeError, "active must be a bool array"),
        ("shape", 1.5, TypeError, "'shape' is an integer"),
        ("x", np.array([np.nan] * 6), isoswarm.ComponentError, r"invalid value for 'x\[0\]': NaN is not finite"),
        ("ax", np.zeros(6), isoswarm.ComponentError, "variable 'ax' \\(output\\) cannot be set"),
        ("nope", 1.0, isoswarm.ComponentError, "unknown variable 'nope'"),
        (9999, 1.0, isoswarm.ComponentError, "unknown value reference 9999"),
        (True, 1.0, TypeError, "not a bool"),
        ("k", -1.0, isoswarm.ComponentError, "invalid parameter 'k'"),
        ("shape", 7, isoswarm.ComponentError, "7 is not a shape index"),
    ],
)
def test_set_rejects_bad_input(ctrl, key, value, exc, match):
    with pytest.raises(exc, match=match):
        ctrl.set(key, value)


def test_get_errors(ctrl):
    with pytest.raises(ValueError, match="start 7 is past the end"):
        ctrl.get("x", start=7)
    with pytest.raises(ValueError, match=r"count 6 from start 3 runs past the end of 'x' \(6 elements\)"):
        ctrl.get("x", start=3, count=6)
    # Counts no array could hold, and an output array that cannot be written: errors, not panics.
    with pytest.raises(ValueError, match="runs past the end"):
        ctrl.get("x", count=10**12)
    with pytest.raises((ValueError, OverflowError)):
        ctrl.get("x", count=2**70)
    frozen = np.empty(6)
    frozen.flags.writeable = False
    with pytest.raises(ValueError, match="read-only|readonly|not writeable|writ"):
        ctrl.get_into("x", frozen)
    with pytest.raises(TypeError, match="name \\(str\\) or value reference"):
        ctrl.get(1.5)
    with pytest.raises(TypeError, match="out must be a float64 array"):
        ctrl.get_into("x", np.empty(6, dtype=np.int64))


def test_step_select_snapshot_restore(ctrl):
    rng = np.random.default_rng(0)
    ctrl.set("x", rng.uniform(-3, 3, 6))
    ctrl.set("y", rng.uniform(-3, 3, 6))
    state = ctrl.snapshot()
    assert isinstance(state, bytes)
    ctrl.do_step(0.0, 0.1)
    ax = ctrl.get("ax")
    assert ctrl.time == pytest.approx(0.1) and np.abs(ax).sum() > 0
    ctrl.restore(state)
    assert ctrl.time == 0.0
    ctrl.do_step(0.0, 0.1)
    np.testing.assert_array_equal(ctrl.get("ax"), ax)  # a retried step is bit-identical
    ctrl.select("G", isoswarm.Similarity(tx=1.0))
    assert ctrl.shape_index == 1 and ctrl.transform.tx == 1.0 and ctrl.library == ["er1_ellipse", "G"]
    ctrl.select(0)
    ctrl.set_function(isoswarm.Shape.circle(0, 0, 2.0).function)
    assert ctrl.shape_index == -1 and len(ctrl.function) > 0
    with pytest.raises(isoswarm.ComponentError, match="no shape 'Q' in the library"):
        ctrl.select("Q")
    with pytest.raises(isoswarm.ComponentError, match="invalid step"):
        ctrl.do_step(0.0, -1.0)
    with pytest.raises(isoswarm.ComponentError, match="snapshot does not fit"):
        ctrl.restore(b"garbage")
    other = isoswarm.SwarmController(3, ["er1_ellipse"])
    with pytest.raises(isoswarm.ComponentError, match="snapshot has 6 robots"):
        other.restore(state)
    ctrl.reset()
    assert ctrl.time == 0.0 and (ctrl.get("x") == 0).all() and ctrl.shape_index == 0


def test_controller_construction_and_params():
    c = isoswarm.SwarmController(4, [isoswarm.Shape.builtin("P"), ("circle", isoswarm.Shape.circle(0, 0, 1).function)],
                                 model="er1", params={"k": 1.0, "repulsion": {"range": 1.5}})
    assert c.library == ["P", "circle"] and c.params["k"] == 1.0 and c.params["repulsion"]["range"] == 1.5
    assert c.robots == 4 and c.max_neighbours == 8 and c.wheel_speeds.shape == (4, 2)
    c.set_params({"k": 4.0})
    assert c.params["k"] == 4.0 and c.params["robot"] == "unicycle"
    assert "SwarmController(" in repr(c)
    with pytest.raises(ValueError, match="params: unknown field `kk`"):
        isoswarm.SwarmController(4, params={"kk": 1.0})
    with pytest.raises(isoswarm.ComponentError, match="invalid parameter 'c'"):
        isoswarm.SwarmController(4, params={"c": -1.0})
    with pytest.raises(ValueError, match="model must be"):
        isoswarm.SwarmController(4, model="tank")
    with pytest.raises(TypeError, match=r"shapes\[0\] must be"):
        isoswarm.SwarmController(4, [3])
    with pytest.raises(isoswarm.ComponentError, match="at least one function"):
        isoswarm.SwarmController(4, [])
    with pytest.raises(isoswarm.ShapeError):
        isoswarm.SwarmController(4, ["nope"])


def test_world_component():
    poses = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 3.0, 1.0]])
    w = isoswarm.World(poses, arena=10.0, physics_hz=60.0, max_neighbours=4)
    assert w.robots == 3 and w.max_neighbours == 4 and w.physics_dt == pytest.approx(1 / 60)
    assert {v.name for v in w.inputs} == {"wheel_left", "wheel_right", "force_x", "force_y"}
    assert "true_x" in {v.name for v in w.outputs} and w.variable("physics_dt").causality == "parameter"
    assert [v.name for v in w.parameters] == ["robots", "max_neighbours", "physics_dt"]
    assert w.get("neighbour_count")[0] == 1
    w.set("wheel_left", 0.2)
    w.set_many({"wheel_right": np.full(3, 0.2)})
    w.do_step(0.0, 1.0)
    assert w.time == pytest.approx(1.0)
    x = w.get("true_x")
    assert 0.1 < x[0] < 0.25
    out = np.empty(3)
    w.get_into("x", out)
    np.testing.assert_allclose(out, x, atol=1e-3)  # odometry estimate vs truth
    with pytest.raises(isoswarm.ComponentError, match="not a whole multiple"):
        w.do_step(1.0, 0.01)
    # A call that would step for hours is refused, and the world is still there.
    with pytest.raises(isoswarm.ComponentError, match="above the limit of 1e6"):
        w.do_step(1.0, 1e6)
    assert w.time == pytest.approx(1.0)
    with pytest.raises(isoswarm.ComponentError, match="'true_x' \\(output\\) cannot be set"):
        w.set("true_x", np.zeros(3))
    with pytest.raises(isoswarm.ComponentError, match="not a world component snapshot"):
        w.restore(b"garbage")
    with pytest.raises(ValueError, match=r"poses must have shape \(N, 3\)"):
        isoswarm.World(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="arena must be"):
        isoswarm.World(poses, arena="big")
    with pytest.raises(isoswarm.ComponentError, match="robot 0"):
        isoswarm.World(np.array([[50.0, 0.0, 0.0]]))
    w.reset()
    assert w.time == 0.0 and w.get("true_x")[0] == 0.0 and "World(" in repr(w)
    ws = isoswarm.World.from_scenario("grasp", robots=5, seed=2)
    assert ws.robots == 5


def test_gusts_push_robots():
    poses = np.array([[0.0, 0.0, 0.0]])
    calm, windy = isoswarm.World(poses), isoswarm.World(poses)
    windy.set("force_x", 200.0)
    for t in range(10):
        calm.do_step(t * 0.1, 0.1)
        windy.do_step(t * 0.1, 0.1)
    assert windy.get("true_x")[0] > calm.get("true_x")[0] + 0.01


def test_controller_and_world_couple_by_name():
    w = isoswarm.World.from_scenario("grasp", robots=8, seed=1)
    c = isoswarm.SwarmController(8, ["er1_ellipse"], model="er1", max_neighbours=w.max_neighbours)
    shared = [v.name for v in c.inputs if v.name in {o.name for o in w.outputs}]
    assert set(shared) >= {"x", "y", "theta", "active", "neighbour_dx"}
    for k in range(20):
        c.set_many({n: w.get(n) for n in shared})
        c.do_step(k * 0.1, 0.1)
        w.set("wheel_left", c.get("wheel_left"))
        w.set("wheel_right", c.get("wheel_right"))
        w.do_step(k * 0.1, 0.1)
    assert np.abs(w.get("true_vx")).sum() > 0


def test_views_share_the_controllers_buffers(ctrl):
    """view(): zero-copy NumPy arrays over the controller's own buffers."""
    x = ctrl.view("x")
    assert x.shape == (6,) and x.dtype == np.float64 and x.flags.writeable
    x[:] = np.linspace(-2.0, 2.0, 6)  # writing the view sets the input
    assert np.array_equal(ctrl.get("x"), np.linspace(-2.0, 2.0, 6))
    ctrl.set("y", np.full(6, 0.5))
    y = ctrl.view("y")
    assert np.array_equal(y, np.full(6, 0.5))  # and set() shows in the view
    nb = ctrl.view("neighbour_dx")
    assert nb.shape == (6, 4) and nb.flags.writeable
    ax = ctrl.view("ax")
    assert not ax.flags.writeable
    with pytest.raises(ValueError):
        ax[0] = 1.0
    ctrl.do_step(0.0, 0.1)
    assert np.array_equal(ax, ctrl.get("ax")) and np.any(ax != 0.0)  # the latest step's values
    addr = ax.__array_interface__["data"][0]
    state = ctrl.snapshot()
    ctrl.do_step(0.1, 0.1)
    ctrl.restore(state)  # restore copies in place: the view shows the restored outputs
    assert ax.__array_interface__["data"][0] == addr
    ctrl.reset()
    assert np.all(ax == 0.0) and np.all(x == 0.0)
    with pytest.raises(isoswarm.ComponentError, match="scalar"):
        ctrl.view("k")
    with pytest.raises(isoswarm.ComponentError, match="unknown variable"):
        ctrl.view("nope")


def test_a_view_keeps_its_controller_alive():
    c = isoswarm.SwarmController(3, ["er1_ellipse"])
    v = c.view("x")
    del c
    import gc
    gc.collect()
    v[:] = 1.0  # the base object still owns the memory
    assert v.base is not None and np.all(v == 1.0)


def _world(n=4, seed=3):
    poses = np.array([[0.5 * i - 0.8, 0.1 * i, 0.3 * i] for i in range(n)])
    return isoswarm.World(poses, arena=5.0, physics_hz=60.0, sensing_range=1.5,
                          max_neighbours=3, seed=seed)


def _steps(w, k0, count):
    """Drives the robots (pushing them every 4th step); returns every output's bytes per step."""
    rows = []
    for k in range(k0, k0 + count):
        n = w.robots
        w.set("wheel_left", np.linspace(0.1, 0.3, n) + 0.05 * np.sin(k))
        w.set("wheel_right", np.full(n, 0.25))
        w.set("force_x", np.full(n, 3.0 if k % 4 == 0 else 0.0))
        w.do_step(k / 10, 0.1)
        rows.append(b"".join(np.ascontiguousarray(w.get(v.name)).tobytes() for v in w.outputs))
    return rows


def test_world_snapshot_restore_continues_bit_for_bit():
    w = _world()
    _steps(w, 0, 8)
    state = w.snapshot()
    assert isinstance(state, bytes) and len(state) > 100
    reference = _steps(w, 8, 12)
    assert w.time == pytest.approx(2.0)
    w.restore(state)
    assert w.time == pytest.approx(0.8)
    assert _steps(w, 8, 12) == reference
    fresh = _world()
    fresh.restore(state)
    assert _steps(fresh, 8, 12) == reference
    # The outputs did change over the continuation (the comparison is not of constants).
    assert reference[0] != reference[-1]


def test_world_restore_refuses_other_worlds_and_changes_nothing():
    w = _world()
    _steps(w, 0, 3)
    before = w.snapshot()
    with pytest.raises(isoswarm.ComponentError, match="3 robots.*this world 4"):
        w.restore(_world(n=3).snapshot())
    with pytest.raises(isoswarm.ComponentError, match="seed 9, this world 3"):
        w.restore(_world(seed=9).snapshot())
    with pytest.raises(isoswarm.ComponentError, match="checksum"):
        w.restore(before[: len(before) // 3])
    assert w.snapshot() == before


def test_snapshots_with_any_byte_flipped_are_refused_and_change_nothing(ctrl):
    ctrl.do_step(0.0, 0.1)
    w = _world()
    w.do_step(0.0, 0.1)
    for component in (ctrl, w):
        state = component.snapshot()
        for i in range(len(state)) if len(state) < 20_000 else range(0, len(state), 97):
            bad = bytearray(state)
            bad[i] ^= 0x01
            with pytest.raises(isoswarm.ComponentError):
                component.restore(bytes(bad))
        assert component.snapshot() == state


def test_every_array_has_a_view_and_takes_the_worlds_values_through_get_into():
    """The flags and counts have views too (bool, uint32), so the loop the README shows,
    ``world.get_into(name, ctrl.view(name))``, works for every input the world senses."""
    w = isoswarm.World(np.array([[0.0, 0.0, 0.0], [0.8, 0.0, 0.0], [0.0, 0.8, 0.0], [0.8, 0.8, 0.0]]))
    c = isoswarm.SwarmController(4, ["er1_ellipse"], model="er1", max_neighbours=w.max_neighbours)
    shared = [v.name for v in c.inputs if v.name in {o.name for o in w.outputs}]
    assert {"active", "neighbour_count", "x", "neighbour_dx"} <= set(shared)
    c.view("active")[:] = False  # writing the view sets the input
    assert not c.get("active").any()
    w.do_step(0.0, 0.1)
    for name in shared:
        w.get_into(name, c.view(name))
        np.testing.assert_array_equal(c.get(name), w.get(name), err_msg=name)
    assert c.view("active").dtype == np.bool_ and c.get("active").all()
    assert c.view("neighbour_count").dtype == np.uint32 and c.get("neighbour_count").sum() > 0
    trapped = c.view("trapped")
    assert trapped.dtype == np.bool_ and not trapped.flags.writeable


def test_exact_integer_arrays_are_taken_where_floats_are_expected(ctrl):
    ctrl.set("x", np.arange(6))
    assert ctrl.get("x").dtype == np.float64 and list(ctrl.get("x")) == [0, 1, 2, 3, 4, 5]
    ctrl.set("y", np.arange(6, dtype=np.int16))
    assert list(ctrl.get("y")) == [0, 1, 2, 3, 4, 5]
    ctrl.set("neighbour_count", np.zeros(6, dtype=np.uint8))
    with pytest.raises(TypeError, match=r"x must be a float64 array of shape \(6,\), got dtype int64 with "
                                         "values float64 cannot hold exactly"):
        ctrl.set("x", np.array([2**53 + 1, 0, 0, 0, 0, 0]))
    with pytest.raises(TypeError, match="got dtype uint64 with values int64 cannot hold"):
        ctrl.set("neighbour_count", np.full(6, 2**63, dtype=np.uint64))
    with pytest.raises(TypeError, match="x must be a float64 array"):
        ctrl.set("x", np.zeros(6, dtype=bool))


def test_the_robot_model_is_model_everywhere_and_robot_still_works_with_a_warning():
    c = isoswarm.SwarmController(4, model="er1")
    assert c.model == "er1" and c.params["robot"] == "unicycle"
    assert isoswarm.SwarmController(4).model == "point-mass"
    with pytest.warns(DeprecationWarning, match="robot= is deprecated: use model="):
        old = isoswarm.SwarmController(4, robot="unicycle")
    assert old.model == "er1"
    with pytest.raises(TypeError, match="give model= only"):
        isoswarm.SwarmController(4, model="er1", robot="unicycle")
    with pytest.raises(ValueError, match='model must be "point-mass" or "er1", got "ER1"'):
        isoswarm.SwarmController(4, model="ER1")
