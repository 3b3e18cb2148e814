"""Writes MCAP files of robot poses the way other tools do: the Python `mcap` writer, the
Foxglove schemas `foxglove.PosesInFrame` and `foxglove.FrameTransforms`, JSON encoding, and
wall-clock log times. `isoswarm import` must read them (tests/python/test_replay_import.py;
the checked-in sample tests/traces/foreign_poses.mcap was written by this script).

    python tests/python/write_foreign_poses.py OUT.mcap [--transforms] [--robots N] [--seconds S]
"""

import argparse
import json
import math

from mcap.writer import Writer

# 2023-11-14 22:13:20 UTC: a wall-clock start, as a logger on a real robot would stamp it.
START_NS = 1_700_000_000 * 1_000_000_000
RATE_HZ = 10.0

POSES_SCHEMA = {
    "title": "foxglove.PosesInFrame",
    "description": "An array of timestamped poses for an object or reference frame in 3D space",
    "type": "object",
    "properties": {
        "timestamp": {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}},
        "frame_id": {"type": "string"},
        "poses": {"type": "array", "items": {"type": "object"}},
    },
}
TRANSFORMS_SCHEMA = {
    "title": "foxglove.FrameTransforms",
    "description": "An array of FrameTransform messages",
    "type": "object",
    "properties": {"transforms": {"type": "array", "items": {"type": "object"}}},
}


def pose(t, i, n):
    """Robot i of n at time t (s): on a slowly turning ellipse, heading along its path, with
    a 0.6 m pair at i = 0, 1 so that neighbour sensing has something to find."""
    a = 2 * math.pi * i / n + 0.2 * t
    r = 3.0 + 0.5 * math.sin(1.7 * i)
    x, y = r * math.cos(a), 0.8 * r * math.sin(a)
    if i == 1:
        x0, y0, _ = pose(t, 0, n)
        x, y = x0 + 0.6 * math.cos(0.3 * t), y0 + 0.6 * math.sin(0.3 * t)
    return x, y, a + math.pi / 2


def quaternion(yaw):
    return {"x": 0.0, "y": 0.0, "z": math.sin(0.5 * yaw), "w": math.cos(0.5 * yaw)}


def stamp(ns):
    return {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}


def write(path, transforms=False, robots=8, seconds=3.0):
    steps = int(round(seconds * RATE_HZ))
    with open(path, "wb") as f:
        w = Writer(f)
        w.start(profile="", library="write_foreign_poses.py")
        if transforms:
            sid = w.register_schema(
                name="foxglove.FrameTransforms", encoding="jsonschema",
                data=json.dumps(TRANSFORMS_SCHEMA).encode())
            cid = w.register_channel(topic="/tf", message_encoding="json", schema_id=sid)
        else:
            sid = w.register_schema(
                name="foxglove.PosesInFrame", encoding="jsonschema",
                data=json.dumps(POSES_SCHEMA).encode())
            cid = w.register_channel(topic="/robots/poses", message_encoding="json", schema_id=sid)
        # A channel of another kind, which the import must leave alone.
        lid = w.register_channel(topic="/log", message_encoding="json", schema_id=0)
        for k in range(steps):
            ns = START_NS + round(k * 1e9 / RATE_HZ)
            t = k / RATE_HZ
            ps = [pose(t, i, robots) for i in range(robots)]
            if transforms:
                msg = {"transforms": [
                    {"timestamp": stamp(ns), "parent_frame_id": "world",
                     "child_frame_id": f"robot_{i}",
                     "translation": {"x": x, "y": y, "z": 0.0}, "rotation": quaternion(th)}
                    for i, (x, y, th) in enumerate(ps)]}
            else:
                msg = {"timestamp": stamp(ns), "frame_id": "world", "poses": [
                    {"position": {"x": x, "y": y, "z": 0.0}, "orientation": quaternion(th)}
                    for (x, y, th) in ps]}
            w.add_message(channel_id=cid, log_time=ns, publish_time=ns, sequence=k,
                          data=json.dumps(msg).encode())
            if k % 10 == 0:
                w.add_message(channel_id=lid, log_time=ns, publish_time=ns, sequence=k,
                              data=json.dumps({"text": f"step {k}"}).encode())
        w.finish()
    return steps


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out")
    p.add_argument("--transforms", action="store_true", help="foxglove.FrameTransforms on /tf")
    p.add_argument("--robots", type=int, default=8)
    p.add_argument("--seconds", type=float, default=3.0)
    a = p.parse_args()
    n = write(a.out, a.transforms, a.robots, a.seconds)
    print(f"wrote {a.out}: {n} messages of {a.robots} robots")
