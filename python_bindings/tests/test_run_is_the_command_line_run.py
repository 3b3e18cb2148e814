"""``python -m isoswarm run`` and ``isoswarm run`` are one run: with the same scenario and
overrides they write the same ``summary.json`` (apart from wall times) and traces whose
messages are identical; both stop on a signal with an honest summary."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from mcap.reader import make_reader

import isoswarm

ROOT = Path(__file__).resolve().parents[2]
WALL_KEYS = {"wall_seconds", "real_time_factor", "time"}


def command_line(*args: str) -> list[str]:
    # scripts/test-all.sh builds the binary once and says where; on their own, the tests build it.
    prebuilt = os.environ.get("ISOSWARM_RELEASE_DIR")
    if prebuilt:
        return [str(Path(prebuilt) / "isoswarm"), *args]
    return ["cargo", "run", "--release", "-q", "--", *args]


def python_m(*args: str) -> list[str]:
    return [sys.executable, "-m", "isoswarm", *args]


def messages(path: Path) -> list[tuple[str, int, int, bytes]]:
    with open(path, "rb") as f:
        return [(ch.topic, m.log_time, m.publish_time, bytes(m.data))
                for _, ch, m in make_reader(f).iter_messages(log_time_order=False)]


def printed(stdout: str, out: Path) -> list[str]:
    """The lines a run printed, with its folder as OUT and every wall time as W."""
    import re

    lines = []
    for line in stdout.replace(str(out), "OUT").splitlines():
        if line.startswith("time: ") or " simulated in " in line:
            line = re.sub(r"\d+\.\d+", "W", line)
        lines.append(line)
    return lines


def without_wall_times(summary: dict) -> dict:
    return {k: v for k, v in summary.items() if k not in WALL_KEYS}


@pytest.mark.parametrize("args", [
    ["er1_split", "--seed", "3", "--duration", "6"],
    # --robots grows the start region and arena with the count, on both faces.
    ["grasp_point_mass", "--robots", "150", "--duration", "2", "--seed", "2"],
])
def test_both_faces_write_the_same_run(tmp_path, args):
    native, python = tmp_path / "native", tmp_path / "python"
    cli = subprocess.run(command_line("run", *args, "--out", str(native)), cwd=ROOT, check=True,
                         capture_output=True, text=True)
    done = subprocess.run(python_m("run", *args, "--out", str(python)), cwd=ROOT, check=True,
                          capture_output=True, text=True)
    a = json.loads((native / "summary.json").read_text())
    b = json.loads((python / "summary.json").read_text())
    assert set(a) == set(b)
    assert set(a["time"]) == set(b["time"])
    assert without_wall_times(a) == without_wall_times(b)
    assert a["interrupted"] is False and a["sim_seconds"] == float(args[args.index("--duration") + 1])
    ta = (native / "summary.json").read_text().splitlines()
    tb = (python / "summary.json").read_text().splitlines()
    # Byte for byte, line by line, apart from the lines of wall times.
    walls = ('"wall_seconds"', '"real_time_factor"', '"setup_s"', '"switch_s"', '"sense_s"',
             '"control_s"', '"physics_s"', '"metrics_s"', '"logging_s"', '"pictures_s"')
    keep = lambda lines: [x for x in lines if not x.strip().startswith(walls)]  # noqa: E731
    assert keep(ta) == keep(tb)
    ma, mb = messages(native / "trace.mcap"), messages(python / "trace.mcap")
    assert len(ma) == len(mb) > 0
    for k, (x, y) in enumerate(zip(ma, mb)):
        assert x == y, f"message {k} on {x[0]} at {x[1]} ns differs"
    # The table printed is the summary's own.
    table = isoswarm.summary_table(b).splitlines()
    assert table[1:] == [x for x in done.stdout.splitlines() if x in table[1:]] and len(table) > 2
    # Both print the same lines, apart from the folder and the wall times.
    assert printed(cli.stdout, native) == printed(done.stdout, python)
    # The same phase figures, byte for byte: one drawing code for both faces.
    figures = sorted(p.name for p in native.iterdir() if p.suffix in (".png", ".svg"))
    assert figures and figures == sorted(p.name for p in python.iterdir() if p.suffix in (".png", ".svg"))
    for name in figures:
        assert (native / name).read_bytes() == (python / name).read_bytes(), name


def test_run_scenario_returns_what_it_wrote(tmp_path):
    r = isoswarm.run_scenario("er1_split", out=tmp_path, seed=1, duration=1.0)
    assert r["summary"] == json.loads(Path(r["summary_path"]).read_text())
    assert r["figures"] and all(Path(p).is_file() and Path(p).with_suffix(".svg").is_file()
                                for p in r["figures"])
    assert Path(r["trace"]) == tmp_path / "trace.mcap"
    assert r["summary"]["robots"] == 6 and r["summary"]["model"] == "er1"
    assert r["table"] == isoswarm.summary_table(r["summary"])
    assert r["table"] == isoswarm.summary_table(Path(r["summary_path"]).read_text())


def test_bad_overrides_are_value_errors(tmp_path):
    with pytest.raises(ValueError, match="robots must be at least 1"):
        isoswarm.run_scenario("er1_split", out=tmp_path, robots=0)
    with pytest.raises(ValueError, match="duration"):
        isoswarm.run_scenario("er1_split", out=tmp_path, duration=float("nan"))
    with pytest.raises(ValueError, match="not a run summary"):
        isoswarm.summary_table("{}")


@pytest.mark.parametrize("sig, status", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_stops_python_m_isoswarm_with_an_honest_summary(tmp_path, sig, status):
    out = tmp_path / "run"
    child = subprocess.Popen(
        python_m("run", "grasp_point_mass", "--robots", "2000", "--duration", "3000",
                 "--out", str(out)),
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    trace = out / "trace.mcap"
    # The trace grows once set-up is done and the run loop is under way.
    while not trace.exists() or trace.stat().st_size < 100_000:
        assert child.poll() is None, child.communicate()
        time.sleep(0.05)
    child.send_signal(sig)
    stdout, stderr = child.communicate(timeout=600)
    assert child.returncode == status, stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["interrupted"] is True
    assert 0 < summary["sim_seconds"] < 3000
    steps = sum(1 for m in messages(trace) if m[0] == "/controller/inputs")
    assert abs(summary["sim_seconds"] - 0.1 * steps) < 1e-6
    assert "interrupted at t =" in stdout
