"""The recorder's MCAP trace read by the independent Python `mcap` reader.

Runs `cargo run --release -p isoswarm-trace --example record_sample` (honouring
CARGO_TARGET_DIR), then checks the summary and index, decodes the protobuf channels with the
descriptors stored in the file, decodes the scene and the field grid with Foxglove's own
published schemas (`foxglove-schemas-protobuf`), and validates the JSON broadcast against its
channel's schema.

    ./scripts/test-all.sh            (everything; it builds the venv .venv)
    .venv/bin/python -m pytest tests/python
"""

import json
import math
import os
import pathlib
import struct
import subprocess

import jsonschema
import pytest
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory
from foxglove_schemas_protobuf.Grid_pb2 import Grid
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate

REPO = pathlib.Path(__file__).resolve().parents[2]
ROBOTS = 12
SECONDS = 8.0


@pytest.fixture(scope="module")
def trace(tmp_path_factory):
    path = tmp_path_factory.mktemp("trace") / "t.mcap"
    args = [str(path), str(SECONDS), str(ROBOTS)]
    prebuilt = os.environ.get("ISOSWARM_RELEASE_DIR")  # set by scripts/test-all.sh
    if prebuilt:
        cmd = [os.path.join(prebuilt, "examples", "record_sample")] + args
    else:
        cmd = ["cargo", "run", "--release", "-q", "-p", "isoswarm-trace",
               "--example", "record_sample", "--"] + args
    subprocess.run(cmd, cwd=REPO, check=True, env=os.environ.copy(), timeout=1800)
    return path


def test_summary_and_index_are_complete(trace):
    with open(trace, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert summary is not None
        assert summary.chunk_indexes, "chunked and indexed"
        topics = {c.topic for c in summary.channels.values()}
        assert topics == {
            "/controller/inputs", "/controller/outputs", "/controller/parameters",
            "/controller/function", "/truth/poses", "/scene", "/function/grid", "/metrics",
        }
        stats = summary.statistics
        steps = round(SECONDS * 10)
        by_topic = {summary.channels[cid].topic: n for cid, n in stats.channel_message_counts.items()}
        assert by_topic["/controller/inputs"] == steps
        assert by_topic["/controller/outputs"] == steps
        assert by_topic["/metrics"] == steps
        assert stats.message_start_time == 0
        assert stats.message_end_time == int(SECONDS * 1e9)  # simulated time, ns
        names = {s.name: s.encoding for s in summary.schemas.values()}
        assert names["foxglove.SceneUpdate"] == "protobuf"
        assert names["foxglove.Grid"] == "protobuf"
        assert names["isoswarm.StepMetrics"] == "protobuf"
        assert names["isoswarm.ControllerInputs"] == "protobuf"
        meta = {m.name: m for m in reader.iter_metadata()}
        assert meta["isoswarm"].metadata["format_version"] == "2"
        assert "grasp_point_mass" in meta["scenario"].metadata["toml"]
        attachments = {a.name for a in reader.iter_attachments()}
        assert "scenario.toml" in attachments and "shapes/G.toml" in attachments


def test_protobuf_channels_decode_to_expected_values(trace):
    with open(trace, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        ts, first_f, last_f = [], None, None
        params = 0
        for _, channel, message, proto in reader.iter_decoded_messages(
            topics=["/controller/inputs", "/controller/outputs", "/controller/parameters", "/truth/poses"]
        ):
            assert message.log_time == message.publish_time
            if channel.topic == "/controller/inputs":
                assert len(proto.x) == ROBOTS and len(proto.active) == ROBOTS
                assert len(proto.neighbour_dx) == ROBOTS * 8
                assert all(math.isfinite(v) for v in list(proto.x) + list(proto.y) + list(proto.vx))
                assert abs(message.log_time - round(proto.t * 1e9)) <= 1
                ts.append(proto.t)
            elif channel.topic == "/controller/outputs":
                assert len(proto.f) == ROBOTS and len(proto.trapped) == ROBOTS
                assert all(math.isfinite(v) for v in list(proto.ax) + list(proto.ay) + list(proto.f))
                first_f = first_f if first_f is not None else list(proto.f)
                last_f = list(proto.f)
            elif channel.topic == "/controller/parameters":
                params += 1
                assert proto.robots == ROBOTS and proto.k == 3.0
                assert proto.repulsion_enabled in (True, False)
            else:
                assert len(proto.x) == ROBOTS and all(proto.active)
        assert params == 1
        assert len(ts) == round(SECONDS * 10)
        assert all(b > a for a, b in zip(ts, ts[1:])), "t increasing"
        mean = lambda v: sum(abs(x) for x in v) / len(v)
        assert mean(last_f) < 0.5 * mean(first_f), (mean(first_f), mean(last_f))
        assert min(abs(x) for x in last_f) < 0.1, "some robot is on the curve late in the run"


def test_the_scene_and_grid_decode_with_foxglove_published_schemas(trace):
    with open(trace, "rb") as f:
        reader = make_reader(f)
        counts = {}
        for schema, channel, message in reader.iter_messages(
            topics=["/scene", "/function/grid", "/metrics"]
        ):
            assert channel.message_encoding == "protobuf" and schema.encoding == "protobuf"
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            if channel.topic == "/scene":
                assert schema.name == "foxglove.SceneUpdate"
                u = SceneUpdate()
                u.ParseFromString(message.data)
                (entity,) = u.entities
                assert entity.frame_id == "world"
                assert entity.timestamp.seconds * 10**9 + entity.timestamp.nanos == message.log_time
                if entity.id == "robots":
                    (tri,) = entity.triangles
                    assert len(tri.points) == 3 * ROBOTS, "a triangle per robot"
                else:
                    assert entity.id == "contour" and entity.lines
                    assert all(len(line.points) > 10 for line in entity.lines)
            elif channel.topic == "/function/grid":
                assert schema.name == "foxglove.Grid"
                g = Grid()
                g.ParseFromString(message.data)
                cols = g.column_count
                assert g.cell_stride == 4 and g.row_stride == 4 * cols
                assert [(x.name, x.offset, x.type) for x in g.fields] == [("f", 0, 7)]
                values = struct.unpack(f"<{len(g.data) // 4}f", g.data)
                assert len(values) % cols == 0
                assert min(values) < 0 < max(values), "the grid spans the zero contour"
        assert counts["/metrics"] == round(SECONDS * 10)
        assert counts["/function/grid"] == 1
        assert counts["/scene"] == round(SECONDS * 10) + 2


def test_metrics_decode_with_their_own_descriptor(trace):
    with open(trace, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        n = 0
        for _, channel, message, m in reader.iter_decoded_messages(topics=["/metrics"]):
            assert 0.0 <= m.fraction_within <= 1.0 and m.robots == ROBOTS
            assert abs(message.log_time - round(m.t * 1e9)) <= 1
            n += 1
        assert n == round(SECONDS * 10)


def test_the_function_broadcast_matches_its_json_schema(trace):
    with open(trace, "rb") as f:
        reader = make_reader(f)
        n = 0
        for schema, channel, message in reader.iter_messages(topics=["/controller/function"]):
            assert channel.message_encoding == "json" and schema.encoding == "jsonschema"
            s = json.loads(schema.data)
            jsonschema.Draft202012Validator.check_schema(s)
            jsonschema.Draft202012Validator(s).validate(json.loads(message.data))
            n += 1
        assert n == 1
