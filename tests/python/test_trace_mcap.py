"""The recorder's MCAP trace read by the independent Python `mcap` reader.

Runs `cargo run --release -p isoswarm-trace --example record_sample` (honouring
CARGO_TARGET_DIR), then checks the summary and index, decodes the protobuf channels with the
descriptors stored in the file, and validates every JSON message against its channel's schema.

    ./scripts/test-all.sh            (everything; it builds the venv .venv)
    .venv/bin/python -m pytest tests/python
"""

import base64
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
        assert names["foxglove.SceneUpdate"] == "jsonschema"
        assert names["foxglove.Grid"] == "jsonschema"
        assert names["isoswarm.ControllerInputs"] == "protobuf"
        meta = {m.name: m for m in reader.iter_metadata()}
        assert meta["isoswarm"].metadata["format_version"] == "1"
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


def test_json_messages_match_their_schemas(trace):
    with open(trace, "rb") as f:
        reader = make_reader(f)
        counts = {}
        validators = {}
        for schema, channel, message in reader.iter_messages(
            topics=["/scene", "/function/grid", "/metrics", "/controller/function"]
        ):
            assert channel.message_encoding == "json" and schema.encoding == "jsonschema"
            if channel.id not in validators:
                s = json.loads(schema.data)
                jsonschema.Draft202012Validator.check_schema(s)
                validators[channel.id] = jsonschema.Draft202012Validator(s)
            doc = json.loads(message.data)
            validators[channel.id].validate(doc)
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
            if channel.topic == "/scene":
                assert schema.name == "foxglove.SceneUpdate"
                (entity,) = doc["entities"]
                assert entity["frame_id"] == "world"
                t = entity["timestamp"]
                assert t["sec"] * 10**9 + t["nsec"] == message.log_time
                if entity["id"] == "robots":
                    assert len(entity["spheres"]) == ROBOTS
                else:
                    assert entity["id"] == "contour" and entity["lines"]
                    assert all(len(line["points"]) > 10 for line in entity["lines"])
            elif channel.topic == "/function/grid":
                assert schema.name == "foxglove.Grid"
                data = base64.b64decode(doc["data"])
                cols = doc["column_count"]
                assert doc["cell_stride"] == 4 and doc["row_stride"] == 4 * cols
                assert doc["fields"] == [{"name": "f", "offset": 0, "type": 7}]
                values = struct.unpack(f"<{len(data) // 4}f", data)
                assert len(values) % cols == 0
                assert min(values) < 0 < max(values), "the grid spans the zero contour"
            elif channel.topic == "/metrics":
                assert 0.0 <= doc["fraction_within"] <= 1.0 and doc["robots"] == ROBOTS
        assert counts["/metrics"] == round(SECONDS * 10)
        assert counts["/function/grid"] == 1
        assert counts["/controller/function"] == 1
        assert counts["/scene"] == round(SECONDS * 10) + 2
