"""`isoswarm run --live` driven by a real Foxglove WebSocket protocol client (Python
`websockets`, the subprotocol the Foxglove SDK speaks): advertise and subscribe, the scene
decoded with `foxglove-schemas-protobuf`, parameters, services, playback, hostile clients, and
the steered run's trace replayed bit for bit.

One run serves every test of the module (55 ER1s on grasp, paced at 4x wall time): the tests
run in file order and read what the run did so far."""

from __future__ import annotations

import json
import os
import socket
import subprocess

import pytest
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from foxglove_schemas_protobuf.Grid_pb2 import Grid
from mcap.reader import make_reader

from foxglove_client import FoxgloveClient
from live_run import REPO, LiveRun, isoswarm_binary

DURATION = 80.0
SPEED = "4"


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    r = LiveRun(tmp_path_factory.mktemp("live") / "out", DURATION, SPEED)
    yield r
    if r.proc.poll() is None:
        r.proc.kill()
        r.proc.wait()


@pytest.fixture(scope="module")
def client(run):
    c = FoxgloveClient(run.url)
    yield c
    c.close()


def test_the_server_says_where_it_is_and_who_can_reach_it(run):
    assert "only programs on this machine can connect" in run.line


def test_the_server_advertises_the_trace_channels_services_and_capabilities(client):
    assert client.pump(lambda: client.server_info is not None)
    caps = set(client.server_info["capabilities"])
    assert {"parameters", "services", "time", "playbackControl"} <= caps
    topics = {client.channel(t)["topic"] for t in
              ["/scene", "/function/grid", "/metrics", "/controller/parameters",
               "/controller/function", "/truth/poses"]}
    assert len(topics) == 6
    scene = client.channel("/scene")
    assert scene["schemaName"] == "foxglove.SceneUpdate" and scene["encoding"] == "protobuf"
    assert client.pump(lambda: {"/switch_shape", "/set_transform", "/add_robot",
                                "/remove_robot", "/list_shapes"} <= set(client.services))


def test_the_scene_decodes_with_foxglove_schemas_and_the_robots_move(client):
    sub = client.subscribe("/scene")
    grid_sub = client.subscribe("/function/grid")
    assert client.pump(lambda: len(client.received(sub)) >= 6, timeout=30)
    robots = []
    contour = None
    for _, payload in client.received(sub):
        u = SceneUpdate()
        u.ParseFromString(payload)
        for e in u.entities:
            if e.id == "robots":
                robots.append([(p.x, p.y) for p in e.triangles[0].points])
            elif e.id == "contour":
                contour = e
    assert robots and len(robots[-1]) == 55 * 3, "55 robots, three vertices each"
    assert robots[0] != robots[-1], "the robots moved between two scenes"
    # The zero contour reaches a client that subscribed after the switch that drew it.
    assert contour is not None and len(contour.lines) >= 1
    assert client.pump(lambda: len(client.received(grid_sub)) >= 1)
    g = Grid()
    g.ParseFromString(client.received(grid_sub)[0][1])
    assert g.fields[0].name == "f" and g.column_count > 0
    assert len(g.data) == g.row_stride * (len(g.data) // g.row_stride)


def test_parameters_are_listed_and_set_at_the_next_period(client):
    client.get_parameters("all")
    assert client.pump(lambda: "all" in client.parameter_replies)
    names = {p["name"] for p in client.parameter_replies["all"]}
    assert {"k", "c", "metrics.delta"} <= names, names
    client.set_parameters({"k": 2.75}, "set-k")
    assert client.pump(lambda: "set-k" in client.parameter_replies)
    assert client.parameters["k"] == 2.75


def test_bad_parameters_are_refused_and_change_nothing(client):
    before = dict(client.parameters)
    n = len(client.statuses)
    for i, values in enumerate([{"seed": 3.0}, {"k": "fast"}, {"no_such_gain": 1.0},
                                {"metrics.delta": -1.0}, {"c": -5.0}]):
        client.set_parameters(values, f"bad-{i}")
    def errors():
        return {s["message"] for s in client.statuses[n:] if s["level"] == 2}
    assert client.pump(lambda: len(errors()) >= 5), client.statuses[n:]
    errors = errors()
    assert any("not tunable" in e or "fixed" in e for e in errors), errors
    assert any("unknown parameter 'no_such_gain'" in e for e in errors), errors
    client.get_parameters("after")
    assert client.pump(lambda: "after" in client.parameter_replies)
    after = {p["name"]: p["value"] for p in client.parameter_replies["after"]}
    for k in ("k", "c", "metrics.delta"):
        assert after[k] == before[k], k


def test_a_switch_to_a_shape_outside_the_schedule_is_broadcast(client):
    fn = client.subscribe("/controller/function")
    metrics = client.subscribe("/metrics")
    ok, answer = client.reply(client.call("/switch_shape", {"shape": "er1_ellipse"}))
    assert ok and answer["ok"], answer

    def switched():
        return any(json.loads(p)["name"] == "er1_ellipse" for _, p in client.received(fn))
    assert client.pump(switched, timeout=30)


def test_bad_service_calls_get_a_failure_naming_what_is_wrong(client):
    cases = [
        ("/switch_shape", {"shape": "no_such_shape"}, "unknown shape 'no_such_shape'"),
        ("/switch_shape", b"\x00\xff not json", "malformed request"),
        ("/switch_shape", {"shape": "../../etc/passwd"}, "unknown shape"),
        ("/set_transform", {"scale": -2.0}, "scale"),
        ("/remove_robot", {"slot": 10**6}, "slot"),
        ("/add_robot", {"x": 0.0, "y": 0.0}, "no free slot"),
    ]
    for service, req, words in cases:
        ok, message = client.reply(client.call(service, req))
        assert not ok and words in message, (service, req, message)


def test_robots_leave_and_join_through_free_slots(client):
    ok, a = client.reply(client.call("/remove_robot", {"slot": 3}))
    assert ok, a
    ok, a = client.reply(client.call("/add_robot", {"x": 1.0, "y": -9.0, "theta": 0.5}))
    assert ok and "slot 3" in a["message"], a


def test_the_transform_moves_the_formation(client):
    ok, a = client.reply(client.call("/set_transform", {"x": 1.5, "rotation": 0.3}))
    assert ok, a


def test_garbage_floods_and_a_huge_frame_leave_the_run_going(run, client):
    # Random bytes and unknown operations on the steering client's own connection.
    client.ws.send(os.urandom(64))
    client.ws.send(json.dumps({"op": "launchMissiles"}))
    # A burst above the rate is refused, request by request.
    for i in range(100):
        client.set_parameters({"k": 2.75}, f"burst-{i}")
    assert client.pump(lambda: any("too many" in s["message"].lower() for s in client.statuses))
    # A flood from a client that never reads its answers: answered or dropped (the server
    # drops a client whose answers pile up), never queued without bound.
    flood = FoxgloveClient(run.url)
    try:
        for i in range(10_000):
            flood.set_parameters({"k": 2.75}, f"flood-{i}")
    except Exception:
        pass
    # A 100 MB frame on another connection: the server drops that connection.
    big = FoxgloveClient(run.url)
    try:
        big.ws.send(b"\x01" + b"\x00" * (100 * 2**20))
        big.pump(timeout=3)
    except Exception:
        pass
    # A half-open connection: an upgrade request that never ends.
    half = socket.create_connection(("127.0.0.1", run.port))
    half.sendall(b"GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\n")
    # A client that never reads.
    lazy = FoxgloveClient(run.url)
    lazy.subscribe("/scene")
    lazy.subscribe("/controller/inputs")
    # Meanwhile the run goes on and the steering client is still served.
    t0 = client.times[-1] if client.times else 0
    assert client.pump(lambda: client.times and client.times[-1] > t0 + 2e9, timeout=60)
    half.close()


def test_a_second_client_sees_the_same_run_and_may_leave(run):
    other = FoxgloveClient(run.url)
    sub = other.subscribe("/metrics")
    assert other.pump(lambda: len(other.received(sub)) >= 3, timeout=30)
    other.close()


def test_pause_stops_simulated_time_and_resume_restarts_it(client):
    client.playback_control(True, 4.0, "pause")
    assert client.pump(lambda: client.playback and client.playback[-1][0] == 1)
    client.pump(timeout=1.0)
    t_paused = client.times[-1]
    client.pump(timeout=1.5)
    assert client.times[-1] == t_paused, "no step while paused"
    client.playback_control(False, 8.0, "resume")
    assert client.pump(lambda: client.times[-1] > t_paused, timeout=10)


def test_the_run_ends_cleanly_and_its_steered_trace_replays_bit_for_bit(run, client):
    client.close()
    code, out, err = run.finish()
    assert code == 0, err
    trace = run.out / "trace.mcap"
    with open(trace, "rb") as f:
        reader = make_reader(f)
        params, functions = [], []
        for _schema, channel, message in reader.iter_messages(
                topics=["/controller/parameters", "/controller/function"]):
            (params if channel.topic == "/controller/parameters" else functions).append(message)
    assert len(params) >= 2, "the parameter change is recorded"
    names = [json.loads(m.data)["name"] for m in functions]
    assert "er1_ellipse" in names, names
    replay = subprocess.run(isoswarm_binary() + ["replay", str(trace)], cwd=REPO,
                            capture_output=True, text=True, timeout=600)
    assert replay.returncode == 0, replay.stdout + replay.stderr
    summary = json.loads((run.out / "summary.json").read_text())
    assert [p["shape"] for p in summary["phases"]][-1] == "er1_ellipse"
