"""The live server from Python: `Simulation.serve`, `Recorder(..., live=...)` and
`python -m isoswarm run --live`, each seen by a Foxglove protocol client."""

from __future__ import annotations

import json
import subprocess
import sys
import threading
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate

import isoswarm
from foxglove_client import FoxgloveClient

REPO = Path(__file__).resolve().parents[2]


def call_while_stepping(sim, client: FoxgloveClient, service: str, request: dict):
    """Calls `service` from another thread while stepping `sim`: each step answers the
    requests waiting. Returns the answer."""
    answers = []
    t = threading.Thread(
        target=lambda: answers.append(client.reply(client.call(service, request), timeout=60)))
    t.start()
    for _ in range(300):
        sim.step()
        if answers:
            break
    t.join(timeout=60)
    return answers[0]


def test_a_simulation_serves_its_recording_and_takes_a_switch(tmp_path):
    sim = isoswarm.Simulation(["G"], robots=12, duration=30.0, seed=2)
    with pytest.raises(isoswarm.RecordError, match="record"):
        sim.serve("127.0.0.1:0")
    trace = tmp_path / "sim.mcap"
    sim.record(trace)
    url = sim.serve("127.0.0.1:0", speed="max")
    assert url.startswith("ws://127.0.0.1:")
    c = FoxgloveClient(url)
    sub = c.subscribe("/scene")
    ok, a = call_while_stepping(sim, c, "/switch_shape", {"shape": "R"})
    assert ok, a
    # The page is served too, and a drawing sent through the same server is formed.
    page = sim.page_address
    assert page and page.startswith("http://127.0.0.1:")
    with urllib.request.urlopen(page, timeout=10) as r:
        assert r.status == 200 and b"<canvas" in r.read()
    square = [[-4.0, -4.0], [4.0, -4.0], [4.0, 4.0], [-4.0, 4.0]]
    ok, a = call_while_stepping(sim, c, "/draw_shape", {"outlines": [square]})
    assert ok and "drawn_1" in a["message"], a
    sim.run(until=sim.time + 2.0)
    assert c.pump(lambda: len(c.received(sub)) >= 5, timeout=30)
    u = SceneUpdate()
    u.ParseFromString(c.received(sub)[-1][1])
    assert any(e.id == "robots" for e in u.entities)
    c.close()
    sim.stop_serving()
    assert sim.page_address is None
    sim.finish_recording()
    report = isoswarm.replay(str(trace))
    assert report.passed, report
    assert "R" in sim.library and "drawn_1" in sim.library


def test_a_recorder_streams_a_loop_stepped_from_python(tmp_path):
    ctrl = isoswarm.SwarmController(6, ["er1_ellipse"], model="er1")
    with isoswarm.Recorder(tmp_path / "mine.mcap", ctrl, live="127.0.0.1:0") as rec:
        c = FoxgloveClient(rec.live_address)
        sub = c.subscribe("/controller/outputs")
        refused = c.call("/switch_shape", {"shape": "G"})
        rng = np.random.default_rng(1)
        for k in range(40):
            ctrl.view("x")[:] = rng.uniform(-2, 2, 6)
            ctrl.view("y")[:] = rng.uniform(-2, 2, 6)
            ctrl.do_step(0.1 * k, 0.1)
            rec.log_controller(0.1 * k, ctrl)
        assert c.pump(lambda: len(c.received(sub)) >= 10, timeout=30)
        ok, why = c.reply(refused)
        assert not ok and "no steering" in why
        c.close()


def test_python_m_isoswarm_run_live_serves_the_same_channels(tmp_path):
    p = subprocess.Popen(
        [sys.executable, "-m", "isoswarm", "run", "er1_split", "--duration", "20", "--out",
         str(tmp_path / "out"), "--live", "127.0.0.1:0", "--speed", "max"],
        cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = p.stdout.readline()
    assert line.startswith("live: ws://127.0.0.1:"), line + p.stderr.read()
    url = line.split()[1]
    try:
        c = FoxgloveClient(url)
        assert c.pump(lambda: c.server_info is not None)
        c.channel("/scene")
        c.close()
    except OSError:
        pass  # a run at full speed may end before the client connects
    out, err = p.communicate(timeout=600)
    assert p.returncode == 0, err
    s = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert s["sim_seconds"] == pytest.approx(20.0)


def test_bad_live_arguments_are_refused_with_one_line(tmp_path):
    with pytest.raises(ValueError, match="reachable from other machines"):
        isoswarm.run_scenario("er1_split", out=tmp_path / "a", duration=1.0, live="0.0.0.0:0")
    with pytest.raises(ValueError, match="HOST:PORT"):
        isoswarm.run_scenario("er1_split", out=tmp_path / "b", duration=1.0, live="localhost")
    with pytest.raises(ValueError, match="speed"):
        isoswarm.run_scenario("er1_split", out=tmp_path / "c", duration=1.0, live=True, speed=-1)
    r = subprocess.run([sys.executable, "-m", "isoswarm", "run", "er1_split", "--speed", "2"],
                       cwd=REPO, capture_output=True, text=True)
    assert r.returncode == 2 and "--speed needs --live" in r.stderr
