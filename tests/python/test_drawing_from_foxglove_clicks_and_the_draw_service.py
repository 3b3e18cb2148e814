"""Shapes drawn into a live run through the Foxglove protocol: points clicked in the 3D panel
(published as JSON `geometry_msgs/msg/PointStamped` on /clicked_point, as the panel's publish
tool does), whole outlines through /draw_shape, and bad drawings that change nothing. After the
run: the drawings are shape files in its folder, each broadcast function's zero contour follows
what was drawn, the swarm forms it, and the trace replays bit for bit.

One run serves every test of the module (55 ER1s on grasp, paced at 5x wall time, stopped with
SIGINT when the tests are done); the tests run in file order."""

from __future__ import annotations

import json
import math
import subprocess

import numpy as np
import pytest
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from mcap.reader import make_reader

from foxglove_client import FoxgloveClient
from live_run import (REPO, LiveRun, assert_formed_after_drawing, broadcasts, contour_of,
                      distance_to_polygon, isoswarm_binary)

# A rectangle of 16 m by 10 m (52 m of outline, room for 55 robots), clicked corner by corner.
RECTANGLE = [(-8.0, -5.0), (8.0, -5.0), (8.0, 5.0), (-8.0, 5.0)]
# Two circles, 4.2 m in radius, beside each other: one shape of two contours.
TWO_CIRCLES = [[[c + 4.2 * math.cos(k / 40 * math.tau), 4.2 * math.sin(k / 40 * math.tau)]
                for k in range(40)] for c in (-6.0, 6.0)]
ARENA = (-12.0, -12.0, 12.0, 12.0)
# The simulated time (s) a viewer saw when a drawing was answered.
DRAWN_AT: dict[str, float] = {}


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    r = LiveRun(tmp_path_factory.mktemp("draw") / "out", duration=3000.0, speed="5")
    yield r
    r.kill()


@pytest.fixture(scope="module")
def client(run):
    c = FoxgloveClient(run.url)
    c.pump(lambda: c.server_info is not None)
    yield c
    c.close()


def point(x: float, y: float) -> dict:
    return {"header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": "world"},
            "point": {"x": x, "y": y, "z": 0.0}}


def statuses_since(client: FoxgloveClient, n: int) -> list[str]:
    return [s["message"] for s in client.statuses[n:]]


def test_the_server_takes_clicked_points_and_offers_the_drawing_services(client):
    assert "clientPublish" in client.server_info["capabilities"]
    assert client.pump(lambda: {"/draw_shape", "/new_drawing"} <= set(client.services))


def test_clicked_corners_closed_near_the_first_are_fitted_and_broadcast(client):
    drawing = client.subscribe("/drawing")
    client.advertise(1, "/clicked_point", "geometry_msgs/msg/PointStamped")
    n = len(client.statuses)
    for x, y in RECTANGLE:
        client.publish(1, point(x, y))
    assert client.pump(lambda: any("outline started" in m for m in statuses_since(client, n)))
    # The open outline is shown as it grows.
    assert client.pump(lambda: any(
        len(SceneUpdate.FromString(p).entities[0].lines) == 1
        and len(SceneUpdate.FromString(p).entities[0].lines[0].points) == 4
        for _, p in client.received(drawing)))
    client.publish(1, point(-7.8, -5.1))  # within 0.4 m of the first corner: closes it
    assert client.pump(lambda: any("switching to drawn_1" in m
                                   for m in statuses_since(client, n)), timeout=20), \
        statuses_since(client, n)


def test_a_clicked_outline_that_crosses_itself_is_refused_and_the_drawing_kept(client):
    n = len(client.statuses)
    ok, _ = client.reply(client.call("/new_drawing", {}))
    assert ok
    for x, y in [(-3.0, -3.0), (3.0, 3.0), (3.0, -3.0), (-3.0, 3.0), (-3.1, -2.9)]:
        client.publish(1, point(x, y))
    assert client.pump(lambda: any(s["level"] == 2 and "crosses itself" in s["message"]
                                   for s in client.statuses[n:]), timeout=20), \
        statuses_since(client, n)
    # Points that are not points get a status naming what is wrong.
    client.publish(1, b"not json")
    client.publish(1, {"point": {"x": "left", "y": 0}})
    assert client.pump(lambda: sum(s["level"] == 2 for s in client.statuses[n:]) >= 3)
    assert any("not JSON" in m for m in statuses_since(client, n))
    assert any("'x' must be a number" in m for m in statuses_since(client, n))


def test_a_whole_outline_through_the_service_makes_one_shape_of_two_contours(client, run):
    # Let the rectangle form first.
    client.pump(timeout=8)
    ok, answer = client.reply(client.call("/draw_shape", {"outlines": TWO_CIRCLES,
                                                          "freehand": True}), timeout=20)
    assert ok, answer
    assert "drawn_2" in answer["message"] and "2 contour pieces" in answer["message"]
    DRAWN_AT["drawn_2"] = client.times[-1] / 1e9


@pytest.mark.parametrize("outlines, why", [
    ([[[1.0, 1.0]]], "1 distinct point"),
    ([[[0.0, 0.0], [0.1, 0.0], [0.1, 0.1], [0.0, 0.1]]], "wider than a robot"),
    ([[[0.0, 0.0], [3.0, 3.0], [3.0, 0.0], [0.0, 3.0]]], "crosses itself"),
    ([[[0.0, 0.0], [30.0, 0.0], [0.0, 5.0]]], "leaves the arena"),
    ([[[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]],
      [[2.0, 2.0], [6.0, 2.0], [6.0, 6.0], [2.0, 6.0]]], "crosses outline 1"),
    ([], "no outline"),
])
def test_bad_drawings_get_a_message_and_change_nothing(client, run, outlines, why):
    before = sorted(p.name for p in run.out.glob("drawn_*.toml"))
    ok, message = client.reply(client.call("/draw_shape", {"outlines": outlines}))
    assert not ok and why in message, message
    assert sorted(p.name for p in run.out.glob("drawn_*.toml")) == before


def test_a_million_points_are_refused_in_one_line(client):
    # Small integers keep the request under the WebSocket's 16 MiB frame.
    huge = [[[k % 7, k % 5] for k in range(1_000_000)]]
    request = json.dumps({"outlines": huge}, separators=(",", ":")).encode()
    ok, message = client.reply(client.call("/draw_shape", request), timeout=30)
    assert not ok and "bytes: at most" in message and "\n" not in message


def test_the_drawings_are_kept_formed_and_the_trace_replays_bit_for_bit(client, run):
    # Time for the swarm to form the last drawing.
    assert client.pump(lambda: client.times[-1] / 1e9 > DRAWN_AT["drawn_2"] + 45, timeout=120)
    client.close()
    # The run would go on far longer than the tests: stopped as Ctrl-C stops it (exit 130).
    code, out, err = run.interrupt()
    assert code == 130, err
    files = sorted(p.name for p in run.out.glob("drawn_*.toml"))
    assert files == ["drawn_1.toml", "drawn_2.toml"]
    # The shape command reads a drawing back.
    shape = subprocess.run(isoswarm_binary() + ["shape", str(run.out / "drawn_2.toml")],
                           cwd=REPO, capture_output=True, text=True)
    assert shape.returncode == 0, shape.stderr
    assert "2 piece(s)" in shape.stdout
    # And a scenario takes it as any shape file.
    scenario = run.out / "again.toml"
    scenario.write_text(
        'name = "again"\nseed = 1\nduration = 1.0\n[robots]\ncount = 20\nmodel = "point-mass"\n'
        'initial = { kind = "uniform", region = { min_x = -9.0, min_y = -9.0, max_x = 9.0, '
        'max_y = 9.0 }, min_separation = 0.8 }\n[arena]\nmin_x = -12.0\nmin_y = -12.0\n'
        'max_x = 12.0\nmax_y = 12.0\n[[schedule]]\nat = 0.0\nshape = "drawn_2.toml"\n')
    again = subprocess.run(isoswarm_binary() + ["run", str(scenario), "--out",
                                                str(run.out / "again")],
                           cwd=REPO, capture_output=True, text=True)
    assert again.returncode == 0, again.stderr
    assert "drawn_2" in again.stdout

    trace = run.out / "trace.mcap"
    drawn = {b["name"]: b for b in broadcasts(trace) if b["name"].startswith("drawn_")}
    assert set(drawn) == {"drawn_1", "drawn_2"}
    # The trace keeps each drawing's shape file too.
    with open(trace, "rb") as f:
        attached = {a.name: a.data.decode() for a in make_reader(f).iter_attachments()}
    for name in files:
        assert attached[f"shapes/{name}"] == (run.out / name).read_text()
    # The rectangle's contour keeps to its corners' outline within δ (it rounds the corners).
    rect = np.array(RECTANGLE)
    pieces = contour_of(drawn["drawn_1"], ARENA)
    assert len(pieces) == 1
    assert distance_to_polygon(pieces[0], rect).max() < 0.25
    # The circles, drawn as many points, are followed within 5 cm, each by its own contour.
    pieces = contour_of(drawn["drawn_2"], ARENA)
    assert len(pieces) == 2
    for piece in pieces:
        d = min(distance_to_polygon(piece, np.array(c)).max() for c in TWO_CIRCLES)
        assert d < 0.05, d

    # After each drawing, more robots come within δ of it; the trace replays bit for bit.
    assert_formed_after_drawing(run.out, drawn, ["drawn_1", "drawn_2"], "drawn_2", 0.75)
