"""`isoswarm import` on poses written by another writer (the Python `mcap` writer, Foxglove
schemas, JSON), read back by the independent Python `mcap` reader, and `isoswarm replay` on the
result.

Builds the release `isoswarm` (honouring CARGO_TARGET_DIR) on first use.
"""

import math
import os
import pathlib
import subprocess
import sys

import pytest
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory

REPO = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(pathlib.Path(__file__).parent))
import write_foreign_poses as fixture  # noqa: E402

ROBOTS = 8
SECONDS = 3.0


@pytest.fixture(scope="module")
def isoswarm_bin():
    prebuilt = os.environ.get("ISOSWARM_RELEASE_DIR")  # set by scripts/test-all.sh
    if prebuilt:
        return str(pathlib.Path(prebuilt) / "isoswarm")
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "isoswarm"], cwd=REPO,
                   check=True, env=os.environ.copy(), timeout=1800)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    return str(target / "release" / "isoswarm")


def run(*args):
    return subprocess.run([str(a) for a in args], capture_output=True, text=True, timeout=600)


def decoded(path, topic):
    with open(path, "rb") as f:
        r = make_reader(f, decoder_factories=[DecoderFactory()])
        return [(m.log_time, d) for _, _, m, d in r.iter_decoded_messages(topics=[topic])]


@pytest.mark.parametrize("transforms", [False, True])
def test_imported_poses_drive_the_controller_and_replay(tmp_path, isoswarm_bin, transforms):
    src = tmp_path / "foreign.mcap"
    fixture.write(src, transforms=transforms, robots=ROBOTS, seconds=SECONDS)
    out = tmp_path / "imported.mcap"
    p = run(isoswarm_bin, "import", src, "--out", out, "--scenario", "grasp_point_mass")
    assert p.returncode == 0, p.stderr
    assert "imported 30 steps of 8 robots" in p.stdout

    inputs = decoded(out, "/controller/inputs")
    outputs = decoded(out, "/controller/outputs")
    assert len(inputs) == len(outputs) == round(SECONDS * fixture.RATE_HZ)
    # Simulated time from the first pose message, not the foreign wall clock.
    assert [t for t, _ in inputs] == [round(k * 1e8) for k in range(len(inputs))]
    k = 17
    msg = inputs[k][1]
    t = k / fixture.RATE_HZ
    for i in range(ROBOTS):
        x, y, th = fixture.pose(t, i, ROBOTS)
        assert msg.x[i] == pytest.approx(x, abs=1e-12)
        assert msg.y[i] == pytest.approx(y, abs=1e-12)
        assert math.remainder(msg.theta[i] - th, 2 * math.pi) == pytest.approx(0, abs=1e-9)
        # Velocity: the finite difference over the previous message.
        xp, yp, _ = fixture.pose(t - 0.1, i, ROBOTS)
        assert msg.vx[i] == pytest.approx((x - xp) / 0.1, rel=1e-9)
        assert msg.vy[i] == pytest.approx((y - yp) / 0.1, rel=1e-9)
    # Neighbours, brute force: within the sensing range, nearest first, in the robot's frame.
    kmax = len(msg.neighbour_dx) // ROBOTS
    rng = 0.8  # grasp_point_mass: the controller's default repulsion range
    ps = [fixture.pose(t, i, ROBOTS) for i in range(ROBOTS)]
    for i, (x, y, th) in enumerate(ps):
        near = sorted((math.hypot(q[0] - x, q[1] - y), j) for j, q in enumerate(ps)
                      if j != i and math.hypot(q[0] - x, q[1] - y) <= rng)[:kmax]
        assert msg.neighbour_count[i] == len(near), i
        for s, (d, j) in enumerate(near):
            dx, dy = ps[j][0] - x, ps[j][1] - y
            rx = math.cos(th) * dx + math.sin(th) * dy
            ry = -math.sin(th) * dx + math.cos(th) * dy
            assert msg.neighbour_dx[i * kmax + s] == pytest.approx(rx, abs=1e-9)
            assert msg.neighbour_dy[i * kmax + s] == pytest.approx(ry, abs=1e-9)
    assert msg.neighbour_count[0] >= 1 and msg.neighbour_count[1] >= 1  # the 0.6 m pair
    # The imported trace is an ordinary trace: it replays bit for bit.
    p = run(isoswarm_bin, "replay", out)
    assert p.returncode == 0, p.stdout + p.stderr


def test_import_errors_are_one_line(tmp_path, isoswarm_bin):
    src = tmp_path / "foreign.mcap"
    fixture.write(src)
    p = run(isoswarm_bin, "import", src, "--out", tmp_path / "o.mcap", "--topic", "/log")
    assert p.returncode == 1
    assert p.stderr.count("\n") == 1 and "channel /log has schema ''" in p.stderr
    # The foreign file is not a controller trace: replay says which channel is missing.
    p = run(isoswarm_bin, "replay", src)
    assert p.returncode == 1 and "no /controller/inputs channel" in p.stderr
