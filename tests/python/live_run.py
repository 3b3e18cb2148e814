"""A live run of the isoswarm binary for the tests that watch and steer it, and readers of what
its trace then holds (the function broadcasts, the metrics), shared by the live-server tests."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
from mcap.reader import make_reader

REPO = Path(__file__).resolve().parents[2]


def isoswarm_binary() -> list[str]:
    prebuilt = os.environ.get("ISOSWARM_RELEASE_DIR")  # set by scripts/test-all.sh
    if prebuilt:
        return [str(Path(prebuilt) / "isoswarm")]
    return ["cargo", "run", "--release", "-q", "-p", "isoswarm", "--"]


class LiveRun:
    """`isoswarm run SCENARIO --live 127.0.0.1:0` into `out`, paced at `speed`."""

    def __init__(self, out: Path, duration: float, speed: str, scenario: str = "grasp") -> None:
        self.out = out
        self.proc = subprocess.Popen(
            isoswarm_binary() + ["run", scenario, "--duration", str(duration), "--out", str(out),
                                 "--live", "127.0.0.1:0", "--speed", speed],
            cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = ""
        deadline = time.monotonic() + 600
        while time.monotonic() < deadline:
            line = self.proc.stdout.readline()
            if line.startswith("live: "):
                break
            if not line and self.proc.poll() is not None:
                raise RuntimeError(f"isoswarm run --live ended: {self.proc.stderr.read()}")
        m = re.search(r"ws://([0-9.]+):(\d+)", line)
        assert m, line
        self.url = f"ws://{m.group(1)}:{m.group(2)}"
        self.port = int(m.group(2))
        page = re.search(r"(http://[0-9.]+:\d+/)", line)
        self.page_url = page.group(1) if page else None
        self.line = line

    def finish(self, timeout: float = 600) -> tuple[int, str, str]:
        out, err = self.proc.communicate(timeout=timeout)
        return self.proc.returncode, out, err

    def interrupt(self, timeout: float = 600) -> tuple[int, str, str]:
        """Stops the run as Ctrl-C does (its trace and summary cover it so far)."""
        self.proc.send_signal(signal.SIGINT)
        return self.finish(timeout)

    def kill(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()


def broadcasts(trace: Path) -> list[dict]:
    """Every function broadcast of `trace`, in order."""
    out = []
    with open(trace, "rb") as f:
        for _schema, channel, message in make_reader(f).iter_messages(
                topics=["/controller/function"]):
            out.append(json.loads(message.data))
    return out


def metrics(trace: Path) -> tuple[np.ndarray, np.ndarray]:
    """(t, fraction within δ) of every step of `trace`, from its /metrics channel."""
    from mcap_protobuf.decoder import DecoderFactory

    ts, within = [], []
    with open(trace, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for _s, _c, _m, m in reader.iter_decoded_messages(topics=["/metrics"]):
            ts.append(m.t)
            within.append(m.fraction_within)
    return np.array(ts), np.array(within)


def distance_to_polygon(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Distance (m) from each of `points` (N, 2) to the closed `polygon` (M, 2)."""
    a = polygon
    b = np.roll(polygon, -1, axis=0)
    e = b - a
    l2 = np.maximum((e ** 2).sum(axis=1), 1e-300)
    d = points[:, None, :] - a[None, :, :]
    t = np.clip((d * e[None]).sum(axis=2) / l2[None], 0.0, 1.0)
    nearest = a[None] + t[..., None] * e[None]
    return np.sqrt(((points[:, None, :] - nearest) ** 2).sum(axis=2)).min(axis=1)


def contour_of(broadcast: dict, bounds: tuple[float, float, float, float]) -> list[np.ndarray]:
    """The zero contour of a broadcast's function over `bounds`."""
    import isoswarm

    f = broadcast["function"]
    fn = isoswarm.ImplicitFunction.from_parts(
        np.column_stack([f["centres_x"], f["centres_y"]]), np.array(f["weights"]),
        tuple(f["affine"]))
    return fn.zero_contour(bounds, 0.02)


def assert_formed_after_drawing(out: Path, broadcast: dict[str, dict], names: list[str],
                                last: str, floor: float) -> None:
    """After each drawing in `names` (its broadcast), more robots come within δ of it (by 0.2,
    to over `floor`, 10 to 40 s after); the run's last phase, `last`, holds at least 15 robots
    on each of its two contours; and the trace replays bit for bit."""
    trace = out / "trace.mcap"
    t, within = metrics(trace)
    for name in names:
        t0 = broadcast[name]["t"]
        # Just after the switch, measured against the new function.
        start = within[(t > t0) & (t <= t0 + 2)].min()
        later = within[(t > t0 + 10) & (t < t0 + 40)]
        assert later.max() > start + 0.2 and later.max() > floor, (name, start, later.max())
    phase = json.loads((out / "summary.json").read_text())["phases"][-1]
    assert phase["shape"] == last and len(phase["robots_per_contour"]) == 2
    assert min(phase["robots_per_contour"]) >= 15, phase["robots_per_contour"]
    replay = subprocess.run(isoswarm_binary() + ["replay", str(trace)], cwd=REPO,
                            capture_output=True, text=True)
    assert replay.returncode == 0 and "OK: every output matches" in replay.stdout, \
        replay.stdout + replay.stderr
