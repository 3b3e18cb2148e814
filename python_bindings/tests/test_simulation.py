"""Simulation, the command line mirror, the examples, parallel threads and the panic guard."""

import json
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import isoswarm

HERE = Path(__file__).resolve().parent
ENV = dict(os.environ)


def test_from_scenario_run_and_metrics():
    assert "grasp_point_mass" in isoswarm.Simulation.scenario_names()
    sim = isoswarm.Simulation.from_scenario("grasp_point_mass", seed=3, robots=20, duration=4.0)
    assert (sim.name, sim.model, sim.seed, sim.duration) == ("grasp_point_mass", "point-mass", 3, 4.0)
    assert sim.metrics is None and sim.phase is None and sim.control_dt == pytest.approx(0.1)
    m = sim.step()
    assert m["robots"] == 20 and sim.steps == 1 and sim.phase == 0
    phases = sim.run()
    assert sim.time == pytest.approx(4.0) and phases[-1]["shape"] == "G"
    assert set(phases[0]) >= {"convergence_time_s", "fraction_within_delta", "coverage", "spacing_cv",
                             "spacing_cv_along_contour", "largest_gap_ratio"}
    assert sim.poses.shape == (20, 3) and sim.velocities.shape == (20, 2)
    assert sim.active.all() and sim.distances.shape == (20,) and sim.robots == sim.slots == 20
    assert sim.metrics["t"] == pytest.approx(4.0)
    assert sim.summary()["shape"] == "G" and sim.phases[0]["name"] == "G"
    assert sim.library == ["G"] and len(sim.function) > 0  # only phases before the end load
    assert isinstance(sim.controller_snapshot(), bytes) and "Simulation(" in repr(sim)


def test_same_seed_same_trace():
    a = isoswarm.Simulation.from_scenario("grasp_point_mass", seed=5, robots=15, duration=2.0)
    b = isoswarm.Simulation.from_scenario("grasp_point_mass", seed=5, robots=15, duration=2.0)
    a.run()
    b.run()
    np.testing.assert_array_equal(a.poses, b.poses)


def test_keyword_simulation_switch_and_robots():
    sim = isoswarm.Simulation(["er1_ellipse"], robots=12, seed=1, duration=20.0, region=5.0)
    sim.run(until=10.0)
    assert sim.metrics["fraction_within"] > 0.5
    sim.switch(isoswarm.Shape.circle(0, 0, 3.0), isoswarm.Similarity(tx=1.0))
    sim.switch("P")  # a new shape by name: the library grows
    sim.switch(0, (0.0, 0.0, 0.0, 1.2))
    assert sim.library[0] == "er1_ellipse" and "P" in sim.library
    slot = sim.add_robot(0.0, 0.0)
    assert slot == 12 and sim.slots == 13
    sim.remove_robot(3)
    assert sim.robots == 12 and not sim.active[3]
    sim.run(until=20.0)
    assert sim.metrics["robots"] == 12
    with pytest.raises(IndexError, match="slot 99"):
        sim.remove_robot(99)
    with pytest.raises(IndexError, match="shape index 9"):
        sim.switch(9)
    with pytest.raises(TypeError, match="shape must be"):
        sim.switch(1.5)
    with pytest.raises(ValueError, match="must be finite"):
        sim.add_robot(float("nan"), 0.0)
    with pytest.raises(isoswarm.ShapeError):
        sim.switch("nope")


def test_er1_simulation_adds_robots():
    sim = isoswarm.Simulation.from_scenario("grasp", robots=6, duration=1.0)
    assert sim.model == "er1"
    sim.step()
    slot = sim.add_robot(0.0, 0.0, 0.5)
    sim.run()
    assert slot == 6 and sim.poses.shape == (7, 3)


def test_scenario_errors():
    with pytest.raises(isoswarm.ScenarioError, match="shipped scenarios"):
        isoswarm.Simulation.from_scenario("nope")
    with pytest.raises(isoswarm.ScenarioError, match=r"<string>:1:\d+"):
        isoswarm.Simulation.from_toml("name = 3")
    with pytest.raises(ValueError, match="robots must be at least 1"):
        isoswarm.Simulation.from_scenario("grasp_point_mass", robots=0)
    with pytest.raises(ValueError, match="duration must be"):
        isoswarm.Simulation.from_scenario("grasp_point_mass", duration=-1.0)
    with pytest.raises(isoswarm.ScenarioError, match="whole multiple"):
        isoswarm.Simulation(physics_hz=55.0)
    with pytest.raises(isoswarm.ScenarioError):
        isoswarm.Simulation(["nope"])
    with pytest.raises(ValueError, match="shapes must name"):
        isoswarm.Simulation([])
    with pytest.raises(ValueError, match="until must be finite"):
        isoswarm.Simulation().run(float("inf"))
    text = (HERE.parents[1] / "models" / "scenarios" / "grasp_point_mass.toml").read_text()
    assert isoswarm.Simulation.from_toml(text, robots=5).robots == 5


def test_no_panic_reaches_python():
    with pytest.raises(isoswarm.InternalError, match="internal error .*: boom"):
        isoswarm._isoswarm._panic_for_test("boom")
    assert issubclass(isoswarm.InternalError, isoswarm.Error)
    for e in (isoswarm.FitError, isoswarm.ShapeError, isoswarm.ComponentError,
              isoswarm.ScenarioError, isoswarm.RecordError):
        assert issubclass(e, isoswarm.Error) and e.__module__ == "isoswarm"


def test_a_running_simulation_lets_other_python_threads_run():
    # With the GIL held through run(), the main thread could not wake from a sleep until the
    # run had returned; here it wakes twenty times while the run (ten simulated minutes) is
    # still under way.
    ready = threading.Event()
    finished = []

    def work():
        s = isoswarm.Simulation.from_scenario("grasp", robots=60, duration=600.0)
        ready.set()
        s.run()
        finished.append(s.time)

    t = threading.Thread(target=work)
    t.start()
    ready.wait()
    woke_during_the_run = 0
    for _ in range(20):
        time.sleep(0.002)
        woke_during_the_run += not finished
    t.join()
    assert finished == [600.0]
    assert woke_during_the_run == 20


def test_python_m_isoswarm_run(tmp_path):
    r = subprocess.run([sys.executable, "-m", "isoswarm", "run", "grasp_point_mass", "--out", str(tmp_path),
                        "--seed", "2", "--robots", "10", "--duration", "2"],
                       capture_output=True, text=True, env=ENV, timeout=300)
    assert r.returncode == 0, r.stderr
    s = json.loads((tmp_path / "summary.json").read_text())
    assert (s["scenario"], s["robots"], s["seed"], s["sim_seconds"]) == ("grasp_point_mass", 10, 2, 2.0)
    assert s["phases"][0]["shape"] == "G" and "wrote" in r.stdout
    bad = subprocess.run([sys.executable, "-m", "isoswarm", "run", "nope"], capture_output=True, text=True,
                         env=ENV, timeout=60)
    assert bad.returncode == 1 and bad.stderr.startswith("isoswarm: error: nope")


def test_example_cosim_loop(tmp_path):
    r = subprocess.run([sys.executable, str(HERE.parent / "examples" / "cosim_loop.py"), "--out", str(tmp_path),
                        "--robots", "8", "--duration", "6"], capture_output=True, text=True, env=ENV, timeout=300)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "cosim.mcap").stat().st_size > 0 and (tmp_path / "convergence.png").stat().st_size > 0
    assert "'messages': 60" in r.stdout


def test_example_formation_plan():
    r = subprocess.run([sys.executable, str(HERE.parent / "examples" / "formation_plan.py"), "--robots", "12"],
                       capture_output=True, text=True, env=ENV, timeout=300)
    assert r.returncode == 0, r.stderr
    assert r.stdout.count("within δ") == 4


def test_help_is_useful():
    assert "stepping component" in isoswarm.SwarmController.__doc__
    assert "GIL" in isoswarm.ImplicitFunction.evaluate.__doc__
    assert isoswarm.__doc__ and isoswarm.World.__doc__ and isoswarm.Simulation.run.__doc__
    # help(Simulation) says that a user's own Shape goes in as it is.
    assert "Shape` objects" in isoswarm.Simulation.__doc__ and 'model` is `"point-mass"` or `"er1"`' in (
        isoswarm.Simulation.__doc__)


def test_recording_writes_a_trace_the_mcap_reader_decodes(tmp_path):
    """Simulation.record logs like `isoswarm run`: every step's controller inputs and outputs,
    the function switch, truth poses and metrics, read back by the independent `mcap` reader."""
    from mcap.reader import make_reader

    sim = isoswarm.Simulation(["G", "R"], robots=8, seed=2, duration=2.0, switch_every=1.0)
    assert sim.recording is None
    with pytest.raises(isoswarm.RecordError, match="not recording"):
        sim.finish_recording()
    path = tmp_path / "sim.mcap"
    sim.record(path, truth_hz=0.0)
    assert sim.recording == str(path)
    with pytest.raises(isoswarm.RecordError, match="already recording"):
        sim.record(tmp_path / "other.mcap")
    sim.step()
    sim.run(until=2.0)
    summary = sim.finish_recording()
    assert sim.recording is None
    steps = sim.steps
    assert steps == 20
    msgs = summary["messages"]
    assert msgs["/controller/inputs"] == steps and msgs["/controller/outputs"] == steps
    assert msgs["/controller/function"] == 2  # G at 0 s, R at 1 s
    assert msgs["/truth/poses"] == steps + 1  # the start, then every step (truth_hz = 0)
    assert summary["bytes"] == path.stat().st_size
    with open(path, "rb") as f:
        reader = make_reader(f)
        topics = {}
        last_t = -1
        for _schema, channel, message in reader.iter_messages(log_time_order=False):
            topics[channel.topic] = topics.get(channel.topic, 0) + 1
            if channel.topic == "/controller/inputs":
                assert message.log_time > last_t  # simulated time, increasing
                last_t = message.log_time
        names = [m.name for m in reader.iter_metadata()]
    assert topics["/controller/outputs"] == steps and "scenario" in names
    assert last_t == round((steps - 1) * 0.1 * 1e9)
    # Bad input: an unwritable path and a negative rate are errors, not crashes.
    with pytest.raises(isoswarm.RecordError, match="no_such_dir"):
        sim.record(tmp_path / "no_such_dir" / "x.mcap")
    with pytest.raises(ValueError, match="scene_hz"):
        sim.record(tmp_path / "x.mcap", scene_hz=-1.0)


def test_recorder_logs_a_hand_stepped_controller(tmp_path):
    """isoswarm.Recorder writes the same channels as `isoswarm run` for a loop the user steps."""
    from mcap.reader import make_reader
    from mcap_protobuf.decoder import DecoderFactory

    shape = isoswarm.Shape.builtin("er1_ellipse")
    ctrl = isoswarm.SwarmController(4, [shape], max_neighbours=3, seed=1)
    rng = np.random.default_rng(4)
    pos = rng.uniform(-3, 3, (4, 2))
    path = tmp_path / "hand.mcap"
    with pytest.raises(ValueError, match="arena"):
        isoswarm.Recorder(path, ctrl, arena=(1.0, 0.0, 0.0, 1.0))
    with pytest.raises(ValueError, match='model must be "point-mass" or "er1"'):
        isoswarm.Recorder(path, ctrl, model="drone")
    with pytest.raises(ValueError, match="control_dt"):
        isoswarm.Recorder(path, ctrl, control_dt=0.0)
    with isoswarm.Recorder(path, ctrl, name="hand", truth_hz=0.0, model="point-mass", control_dt=0.1) as rec:
        for k in range(5):
            t = 0.1 * k
            ctrl.set("x", pos[:, 0])
            ctrl.set("y", pos[:, 1])
            last_x = pos[:, 0].copy()
            ctrl.do_step(t, 0.1)
            rec.log_controller(t, ctrl)
            if k == 2:
                ctrl.set("shape", 0)
                ctrl.set("transform.x", 1.0)  # a new broadcast: logged at the next step
            pos += 0.1 * np.column_stack([ctrl.get("ax"), ctrl.get("ay")]) * 0.1
            assert rec.log_truth(t + 0.1, np.column_stack([pos, np.zeros(4)]))
        with pytest.raises(ValueError, match=r"poses must have shape \(N, 3\)"):
            rec.log_truth(1.0, pos)
        with pytest.raises(ValueError, match="velocities"):
            rec.log_truth(1.0, np.zeros((4, 3)), velocities=np.zeros((3, 2)))
    assert rec.finished
    with pytest.raises(isoswarm.RecordError, match="finished"):
        rec.finish()
    with pytest.raises(isoswarm.RecordError, match="finished"):
        rec.log_controller(1.0, ctrl)
    counts, xs = {}, []
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for _s, channel, _m in reader.iter_messages(
                topics=["/controller/inputs", "/controller/outputs", "/controller/function", "/truth/poses"]):
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
        f.seek(0)
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for _s, _c, _m, msg in reader.iter_decoded_messages(topics=["/controller/inputs"]):
            xs.append(list(msg.x))
    assert counts == {"/controller/inputs": 5, "/controller/outputs": 5,
                      "/controller/function": 2, "/truth/poses": 5}
    assert len(xs) == 5 and len(xs[-1]) == 4
    assert xs[-1] == pytest.approx(list(last_x), abs=0)  # the inputs of the last step, bit for bit
    # The hand-stepped trace replays bit for bit against a fresh controller (dt from the trace).
    report = isoswarm.replay(path)
    assert report and report.to_dict()["mismatches"] == 0, report.summary()


def test_overhead_benchmark_runs():
    """The overhead benchmark stays runnable (its figures are read by people, not asserted)."""
    r = subprocess.run([sys.executable, str(HERE.parent / "bench" / "overhead.py"), "--robots", "12",
                        "--steps", "3"], capture_output=True, text=True, env=ENV, timeout=300)
    assert r.returncode == 0, r.stderr
    assert "overhead" in r.stdout and "%" in r.stdout


def test_simulation_recording_replays_bit_for_bit(tmp_path):
    sim = isoswarm.Simulation(["G", "R"], robots=6, seed=4, duration=1.0, switch_every=0.5)
    sim.record(tmp_path / "s.mcap")
    sim.run()
    sim.finish_recording()
    report = isoswarm.replay(tmp_path / "s.mcap")
    assert report, report.summary()


def test_a_simulation_saves_the_phase_figure_of_its_state(tmp_path):
    import struct

    sim = isoswarm.Simulation.from_scenario("er1_split", duration=2.0)
    sim.run(1.0)
    path = tmp_path / "now.png"
    sim.save_figure(path, width=480)
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, _height = struct.unpack(">II", data[16:24])
    assert width == 480
    svg = path.with_suffix(".svg").read_text()
    assert "x (m)" in svg and "f (0 on the curve)" in svg and "6 robots" in svg
    with pytest.raises(ValueError, match="frame must be 'swarm' or 'arena'"):
        sim.save_figure(path, frame="everything")
    with pytest.raises(ValueError, match="figure width"):
        sim.save_figure(path, width=10)


SQUARE = [np.array([[-3, -3], [3, -3], [3, 3], [-3, 3]])]  # integers: converted exactly


def test_a_simulation_takes_shape_objects_and_shape_files(tmp_path):
    square = isoswarm.Shape.from_polygons("square", SQUARE)
    (tmp_path / "tri.toml").write_text(
        'name = "tri"\n[[outline]]\npoints = [[-3.0, -2.0], [3.0, -2.0], [0.0, 3.0]]\n'
        "[sampling]\non_curve = 40\n")
    sim = isoswarm.Simulation([square, tmp_path / "tri.toml", "R"], model="er1", robots=8, seed=2,
                              duration=1.5, switch_every=0.5)
    phases = sim.run()
    assert [p["shape"] for p in phases] == ["square", str(tmp_path / "tri.toml"), "R"]
    assert sim.library[0] == "square"
    # The robots descended the given shape's own function.
    sim0 = isoswarm.Simulation(square, robots=4, duration=0.2)
    sim0.step()
    pts = np.array([[3.0, 0.0], [0.0, 0.0], [5.0, 5.0]])
    np.testing.assert_allclose(sim0.function.values(pts), square.function.values(pts))
    assert isoswarm.Simulation(tmp_path / "tri.toml", robots=4).phases[0]["name"] == str(tmp_path / "tri.toml")
    other = isoswarm.Shape.from_polygons("square", [np.array([[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]])])
    with pytest.raises(ValueError, match=r'shapes\[1\]: another Shape in shapes is also named "square"'):
        isoswarm.Simulation([square, other])
    with pytest.raises(TypeError, match=r"shapes\[0\] must be a shipped shape name, a shape file path or a Shape"):
        isoswarm.Simulation([square.function])


def test_a_recorded_simulation_of_a_shape_object_replays(tmp_path):
    square = isoswarm.Shape.from_polygons("square", SQUARE)
    sim = isoswarm.Simulation([square, "G"], robots=6, seed=4, duration=1.0, switch_every=0.5)
    sim.record(tmp_path / "s.mcap")
    sim.run()
    sim.finish_recording()
    report = isoswarm.replay(tmp_path / "s.mcap")
    assert report, report.summary()


def test_times_and_counts_print_as_people_write_them(tmp_path):
    sim = isoswarm.Simulation(["G"], robots=6, seed=1, duration=2.9)
    sim.record(tmp_path / "s.mcap")
    phases = sim.run()
    sim.finish_recording()
    # 29 periods of 0.1 s: 2.9, where 29 * 0.1 is 2.9000000000000004.
    assert sim.time == 2.9 and sim.metrics["t"] == 2.9 and phases[0]["end_s"] == 2.9
    text = isoswarm.replay(tmp_path / "s.mcap").summary()
    assert "29 steps (t = 0 .. 2.8 s, dt 0.1 s)" in text and "; 1 function switch, 1 parameter message" in text


@pytest.mark.parametrize(
    "kwargs, exc, message",
    [
        (dict(model="ER1"), ValueError, 'model must be "point-mass" or "er1", got "ER1"'),
        (dict(robots=0), isoswarm.ScenarioError, "Simulation(robots=...): [robots] count must be at least 1, got 0"),
        (dict(controller={"repulsion": {"rang": 1.0}}), isoswarm.ScenarioError,
         'Simulation(controller={"repulsion": {"rang": ...}}): unknown field `rang`'),
        (dict(controller={"k": "x"}), isoswarm.ScenarioError, 'Simulation(controller={"k": ...}): invalid type'),
        (dict(shapes=["G", "nope"]), isoswarm.ScenarioError, "Simulation(shapes[1]=...): unknown shape 'nope'"),
        (dict(physics_hz=float("nan")), ValueError, "physics_hz must be finite and > 0, got NaN"),
        (dict(delta=0.0), ValueError, "delta must be finite and > 0, got 0"),
    ],
)
def test_keyword_errors_name_the_argument_not_a_generated_line(kwargs, exc, message):
    with pytest.raises(exc) as e:
        isoswarm.Simulation(**kwargs)
    assert str(e.value).startswith(message), str(e.value)
    assert ":22:" not in str(e.value) and "Simulation(...)" not in str(e.value)


def test_signatures_show_their_real_defaults():
    import inspect

    callables = []
    for name in dir(isoswarm):
        obj = getattr(isoswarm, name)
        if callable(obj) and not name.startswith("_"):
            callables.append(obj)
            if isinstance(obj, type):
                callables += [getattr(obj, m) for m in vars(obj) if not m.startswith("_")
                              and callable(getattr(obj, m))]
    assert len(callables) > 50
    for f in callables:
        try:
            text = str(inspect.signature(f))
        except (ValueError, TypeError):
            continue
        assert "Ellipsis" not in text and "..." not in text, (f, text)
    assert "width=1200" in str(inspect.signature(isoswarm.run_scenario))
    assert "arena=(-12.0, -12.0, 12.0, 12.0)" in str(inspect.signature(isoswarm.Recorder))
    assert "model='point-mass'" in str(inspect.signature(isoswarm.SwarmController))


def test_recorder_draws_the_controllers_model_and_takes_robot_with_a_warning(tmp_path):
    from mcap.reader import make_reader
    from mcap_protobuf.decoder import DecoderFactory

    def drawn_as(path):  # the length of the triangle drawn for a robot: its model's footprint
        with open(path, "rb") as f:
            reader = make_reader(f, decoder_factories=[DecoderFactory()])
            for _s, _c, _m, msg in reader.iter_decoded_messages(topics=["/scene"]):
                robots = next(e for e in msg.entities if e.id == "robots")
                return round(robots.triangles[0].points[0].x, 3)

    def record(path, ctrl, **kw):
        with isoswarm.Recorder(path, ctrl, truth_hz=0.0, scene_hz=0.0, **kw) as rec:
            rec.log_truth(0.0, np.zeros((3, 3)))

    er1 = isoswarm.SwarmController(3, model="er1")
    record(tmp_path / "a.mcap", er1)
    with pytest.warns(DeprecationWarning, match="robot= is deprecated"):
        record(tmp_path / "b.mcap", er1, robot="sphere")
    record(tmp_path / "c.mcap", isoswarm.SwarmController(3))
    record(tmp_path / "d.mcap", isoswarm.SwarmController(3), model="er1")
    a, b, c, d = (drawn_as(tmp_path / f"{n}.mcap") for n in "abcd")
    assert a == d != b == c, (a, b, c, d)


def test_the_largest_gap_sees_half_a_contour_left_empty_where_the_spacing_cv_cannot():
    circle = isoswarm.Shape.circle(0.0, 0.0, 3.0)
    sim = isoswarm.Simulation([circle], robots=1, duration=1.0, region=5.0, arena=8.0)
    sim.remove_robot(0)
    # Eight robots 22.5° apart on one half: seven short arcs and one of 202.5°, against a
    # mean of 45° (the circle over eight).
    for k in range(8):
        a = np.radians(22.5 * k)
        sim.add_robot(3.0 * np.cos(a), 3.0 * np.sin(a))
    sim.step()
    s = sim.summary()
    assert s["robots_per_contour"] == [8]
    assert s["largest_gap_ratio"] == pytest.approx(202.5 / 45.0, rel=0.02)
    assert s["spacing_cv_along_contour"] < 0.05  # every robot's nearest neighbour is 22.5° away
