"""Sweeps on Dask distributed: a grid of a scenario's values times seeds, each run the one
native run with values set by dotted key. The same table, bit for bit, from one worker, two
worker processes, and a scheduler with workers started as their own commands; nothing lost
when a worker is killed or the sweep is interrupted; a bad value is a row with its error;
sweep files refused with file, line, column and key."""

import io
import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pandas as pd
import pytest
from distributed import Client, LocalCluster

import isoswarm
from isoswarm.sweep import PHASE_FIELDS, Sweep, SweepError, read_results

# Tiny runs: six ER1s for 8 simulated seconds, the switch to two ellipses at 4 s.
SMALL = """\
description = "a small grid"
scenario = "er1_split"
seeds = [1, 2, 3]

[fixed]
duration = 8.0
"schedule.1.at" = 4.0

[vary]
"controller.k" = [1.5, 2.5]
"""
RUNS, PHASES = 6, 2


def write(folder: Path, text: str, name: str = "sweep.toml") -> Path:
    path = folder / name
    path.write_text(text)
    return path


def parquet_bytes(table: pd.DataFrame) -> bytes:
    buf = io.BytesIO()
    table.to_parquet(buf, index=False)
    return buf.getvalue()


def assert_same_bits(a: pd.DataFrame, b: pd.DataFrame) -> None:
    pd.testing.assert_frame_equal(a, b, check_exact=True)
    assert parquet_bytes(a) == parquet_bytes(b)


def local_cluster(n: int) -> LocalCluster:
    return LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None)


@pytest.fixture(scope="module")
def client():
    """A LocalCluster of two worker processes, shared by the tests of this file."""
    with local_cluster(2) as cluster, Client(cluster) as c:
        yield c


@pytest.fixture(scope="module")
def small(tmp_path_factory) -> Sweep:
    return Sweep.from_file(write(tmp_path_factory.mktemp("small"), SMALL))


@pytest.fixture(scope="module")
def reference(client, small) -> pd.DataFrame:
    """The small grid's table from the two-process cluster, undisturbed."""
    return small.run(client)


def in_process(sweep: Sweep, run) -> dict:
    """The same run called directly, in this process."""
    return isoswarm.run_row(sweep.scenario_text, sweep.scenario_origin,
                            [*sweep.fixed.items(), *run.values], seed=run.seed)


def test_a_small_grid_runs_on_a_local_cluster_of_two_worker_processes(client, small, reference):
    pids = set(client.run(os.getpid).values())
    assert len(pids) == 2 and os.getpid() not in pids
    assert len(reference) == RUNS * PHASES
    assert list(reference.columns) == ["run", "controller.k", "seed", "run_id", "robots", "phase",
                                       *PHASE_FIELDS, "error"]
    assert reference["error"].isna().all()
    assert list(reference["run"]) == [r for r in range(RUNS) for _ in range(PHASES)]
    assert list(reference["controller.k"][::PHASES]) == [1.5] * 3 + [2.5] * 3
    assert list(reference["seed"][::PHASES]) == [1, 2, 3] * 2
    assert list(reference["shape"][:PHASES]) == ["er1_ellipse", "er1_two_ellipses"]
    assert (reference["robots"] == 6).all()
    # Each row holds exactly what the same run gives when called here.
    for run in small.runs():
        rows = reference[reference["run"] == run.index]
        assert list(rows["run_id"]) == [run.run_id] * PHASES
        for (_, row), phase in zip(rows.iterrows(), in_process(small, run)["phases"]):
            for f in PHASE_FIELDS:
                want, got = phase[f], row[f]
                if f == "robots_per_contour":
                    assert list(got) == want
                elif want is None:
                    assert pd.isna(got), f
                else:
                    assert got == want, f
    # Different seeds make different runs.
    assert reference.groupby("seed")["mean_distance_m"].first().nunique() == 3


def test_the_table_is_identical_with_one_worker_and_with_two(small, reference):
    # No client: the sweep starts a LocalCluster of its own (here of one worker) and closes it.
    one = small.run(workers=1)
    assert_same_bits(one, reference)


def test_a_scheduler_and_two_workers_started_as_commands_on_loopback(tmp_path, small, reference):
    dask = [sys.executable, "-m", "dask"]
    info = tmp_path / "scheduler.json"
    procs = [subprocess.Popen([*dask, "scheduler", "--host", "127.0.0.1", "--port", "0",
                               "--no-dashboard", "--scheduler-file", str(info)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        for _ in range(600):
            if info.is_file() and info.read_text().strip():
                break
            assert procs[0].poll() is None, "the scheduler exited"
            time.sleep(0.1)
        address = json.loads(info.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        for name in ("w1", "w2"):
            procs.append(subprocess.Popen(
                [*dask, "worker", address, "--host", "127.0.0.1", "--nworkers", "1",
                 "--nthreads", "1", "--no-dashboard", "--name", name],
                cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        file = write(tmp_path, SMALL)
        out = tmp_path / "out"
        cmd = [sys.executable, "-m", "isoswarm", "sweep", str(file), "--out", str(out),
               "--scheduler", address, "--workers", "2"]
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr
        assert f"{RUNS} runs of er1_split" in done.stdout
        assert "wrote" in done.stdout and "results.parquet" in done.stdout
        assert "run/s" in done.stderr or "s/run" in done.stderr, "a progress bar"
        table = read_results(out / "results.parquet")
        pd.testing.assert_frame_equal(table, reference, check_exact=True)
        assert (out / "results.parquet").read_bytes() == parquet_bytes(reference)

        resolved = json.loads((out / "sweep.json").read_text())
        assert resolved["vary"] == {"controller.k": [1.5, 2.5]}
        assert resolved["seeds"] == [1, 2, 3]
        assert resolved["fixed"] == {"duration": 8.0, "schedule.1.at": 4.0}
        assert [r["run_id"] for r in resolved["runs"]] == [r.run_id for r in small.runs()]
        assert resolved["versions"]["isoswarm"] == isoswarm.__version__
        assert {"dask", "distributed", "pandas", "pyarrow"} <= set(resolved["versions"])
        assert sorted(p.stem for p in (out / "runs").iterdir()) == sorted(r.run_id for r in small.runs())
        plots = sorted(p.name for p in (out / "plots").iterdir())
        assert "fraction_within_delta-vs-controller.k.png" in plots
        assert "robots_per_contour-vs-controller.k.png" in plots
        assert "largest_gap_ratio-vs-controller.k.png" in plots
        assert len(plots) == 10  # each of the nine metrics and robots per contour
        assert all((out / "plots" / p).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in plots)

        # The same command again: every run is finished, none runs twice.
        again = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
        assert again.returncode == 0, again.stderr
        assert f"{RUNS} already finished" in again.stdout
        assert (out / "results.parquet").read_bytes() == parquet_bytes(reference)
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in reversed(procs):
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def test_a_worker_killed_mid_sweep_loses_nothing(tmp_path, client):
    # Longer runs (40 simulated seconds), so that runs are in flight when a worker dies.
    text = SMALL.replace("duration = 8.0", "duration = 40.0").replace("seeds = [1, 2, 3]",
                                                                     "seeds = [1, 2, 3, 4, 5]")
    sweep = Sweep.from_file(write(tmp_path, text))
    undisturbed = sweep.run(client)
    killed = []
    with local_cluster(2) as cluster, Client(cluster) as c:
        def kill_one(run, record):
            if killed:
                return
            processing = c.processing()
            victim = max(processing, key=lambda w: len(processing[w]))
            assert processing[victim], "the killed worker had runs to do"
            pid = c.run(os.getpid, workers=[victim])[victim]
            os.kill(pid, signal.SIGKILL)
            killed.append((victim, len(processing[victim])))

        table = sweep.run(c, out=tmp_path / "out", on_result=kill_one)
    assert killed and killed[0][1] >= 1
    assert_same_bits(table, undisturbed)
    assert len(list((tmp_path / "out" / "runs").iterdir())) == len(sweep.runs())
    assert_same_bits(read_results(tmp_path / "out" / "results.parquet"), undisturbed)


class Stop(Exception):
    """Stands for Ctrl-C in the middle of a sweep."""


def test_a_sweep_run_again_after_an_interruption_runs_only_the_rest(tmp_path, client, small, reference):
    out = tmp_path / "out"
    seen = []

    def interrupt_after_two(run, record):
        seen.append(run.run_id)
        if len(seen) == 2:
            raise Stop()

    with pytest.raises(Stop):
        small.run(client, out=out, on_result=interrupt_after_two)
    assert sorted(p.stem for p in (out / "runs").iterdir()) == sorted(seen)
    assert not (out / "results.parquet").exists()
    assert not list(out.rglob("*.tmp"))

    ran = []
    table = small.run(client, out=out, on_result=lambda run, record: ran.append(run.run_id))
    assert len(ran) == RUNS - 2 and not set(ran) & set(seen)
    assert_same_bits(table, reference)
    assert_same_bits(read_results(out / "results.parquet"), reference)

    # Finished: nothing to run, no cluster needed.
    ran.clear()
    assert_same_bits(small.run("tcp://127.0.0.1:1", out=out, on_result=lambda *a: ran.append(a)), reference)
    assert ran == []


def test_a_sweep_stopped_by_a_file_size_cap_says_so_in_one_line_and_a_rerun_resumes(
        tmp_path, small, reference):
    """A per-file cap (as a full disk stops a write) below the results table's size: the
    finished runs stay, the command fails in one line naming the file, no temporary file is
    left, and the same command run again writes the table without running anything again."""
    import resource

    path = write(tmp_path, SMALL)
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "isoswarm", "sweep", str(path), "--out", str(out),
           "--workers", "1"]

    def cap():
        resource.setrlimit(resource.RLIMIT_FSIZE, (8192, 8192))

    done = subprocess.run(cmd, capture_output=True, text=True, preexec_fn=cap)
    assert done.returncode == 1, done.stderr
    errors = [l for l in done.stderr.splitlines() if l.startswith("isoswarm: error")]
    assert len(errors) == 1 and "results.parquet" in errors[0] and "File too large" in errors[0], \
        done.stderr
    runs = {p.name: p.stat().st_mtime_ns for p in (out / "runs").iterdir()}
    assert len(runs) == RUNS
    assert not (out / "results.parquet").exists() and not list(out.rglob("*.tmp"))

    again = subprocess.run(cmd, capture_output=True, text=True)
    assert again.returncode == 0, again.stderr
    assert {p.name: p.stat().st_mtime_ns for p in (out / "runs").iterdir()} == runs
    assert_same_bits(read_results(out / "results.parquet"), reference)


def test_a_bad_value_in_the_grid_is_a_row_with_its_error(tmp_path, client, small, reference):
    text = SMALL.replace('"controller.k" = [1.5, 2.5]', '"controller.k" = [1.5, -1.0, 2.5]')
    sweep = Sweep.from_file(write(tmp_path, text))
    table = sweep.run(client, out=tmp_path / "out")
    bad = table[table["controller.k"] == -1.0]
    assert list(bad["seed"]) == [1, 2, 3], "one row per failed run"
    assert bad["phase"].isna().all() and bad["shape"].isna().all()
    for e in bad["error"]:
        assert e.startswith("ScenarioError: models/scenarios/er1_split.toml: controller.k = -1.0: "), e
        assert "must be finite and >= 0" in e
    good = table[table["controller.k"] != -1.0].drop(columns=["run"]).reset_index(drop=True)
    assert_same_bits(good, reference.drop(columns=["run"]))
    record = json.loads((tmp_path / "out" / "runs" / f"{bad['run_id'].iloc[0]}.json").read_text())
    assert record["error"] == bad["error"].iloc[0] and record["summary"] is None


def test_kept_traces_are_written_and_recording_changes_no_result(tmp_path, client):
    sweep = Sweep("er1_split", vary={"controller.k": [2.0]}, seeds=[4, 5],
                  fixed={"duration": 6.0, "schedule.1.at": 3.0}, keep_trace=True)
    out = tmp_path / "out"
    table = sweep.run(client, out=out)
    untraced = Sweep("er1_split", vary={"controller.k": [2.0]}, seeds=[4, 5],
                     fixed={"duration": 6.0, "schedule.1.at": 3.0}).run(client)
    assert_same_bits(table, untraced)
    for run in sweep.runs():
        trace = out / "traces" / f"{run.run_id}.mcap"
        assert trace.read_bytes()[:8] == b"\x89MCAP0\r\n"
        assert json.loads((out / "runs" / f"{run.run_id}.json").read_text())["trace"] == \
            f"traces/{run.run_id}.mcap"
    with pytest.raises(ValueError, match="output folder"):
        sweep.run(client)


def test_a_row_run_in_process_releases_the_gil():
    text, origin = isoswarm.scenario_source("er1_split")
    done = []
    t = threading.Thread(target=lambda: done.append(isoswarm.run_row(text, origin, seed=3)))
    t.start()
    spins = 0
    while t.is_alive():
        spins += 1
    t.join()
    assert done and done[0]["sim_seconds"] == 120.0
    # With the GIL held for the whole run, this thread could not have spun meanwhile.
    assert spins > 10_000


def test_a_row_gives_the_same_figures_on_one_thread_as_on_all():
    text, origin = isoswarm.scenario_source("luiz")
    values = [("duration", 3.0), ("robots.count", 200)]
    one = isoswarm.run_row(text, origin, values, seed=2, threads=1)
    every = isoswarm.run_row(text, origin, values, seed=2)
    assert one["phases"] == every["phases"]
    with pytest.raises(ValueError, match="threads must be at least 1"):
        isoswarm.run_row(text, origin, values, threads=0)


def test_a_row_returns_every_field_of_the_phase_summary():
    text, origin = isoswarm.scenario_source("er1_split")
    s = isoswarm.run_row(text, origin, [("duration", 2.0)], seed=1)
    assert [set(p) for p in s["phases"]] == [set(PHASE_FIELDS)]
    assert (s["seed"], s["sim_seconds"], s["robots"]) == (1, 2.0, 6)
    more = isoswarm.run_row(text, origin, [("duration", 2.0), ("robots.count", 12)], seed=1)
    assert more["robots"] == 12


def test_the_grid_spans_the_axes_with_zipped_keys_moving_together():
    s = Sweep("er1_split",
              vary={"controller.k": {"from": 1.0, "to": 2.0, "steps": 3},
                    "odometry.encoder_noise_std": [0.0, 0.01],
                    "odometry.scale_error_std": [0.0, 0.02],
                    "robots.count": {"from": 4, "to": 8, "step": 2}},
              zip=[["odometry.encoder_noise_std", "odometry.scale_error_std"]], seeds={"from": 7, "to": 8})
    assert s.axes == [("controller.k",), ("odometry.encoder_noise_std", "odometry.scale_error_std"),
                      ("robots.count",)]
    runs = s.runs()
    assert len(runs) == len(s) == 3 * 2 * 3 * 2
    assert [dict(r.values)["controller.k"] for r in runs[::12]] == [1.0, 1.5, 2.0]
    assert {(dict(r.values)["odometry.encoder_noise_std"], dict(r.values)["odometry.scale_error_std"])
            for r in runs} == {(0.0, 0.0), (0.01, 0.02)}
    assert [dict(r.values)["robots.count"] for r in runs[:6:2]] == [4, 6, 8]
    assert [r.seed for r in runs[:4]] == [7, 8, 7, 8]
    assert len({r.run_id for r in runs}) == len(runs)
    assert [r.run_id for r in runs] == [r.run_id for r in s.runs()], "ids are stable"
    assert Sweep("er1_split", vary={"controller.k": [1.0]}).runs()[0].seed == 2, "the scenario's seed"


def test_importing_isoswarm_loads_no_sweep_dependency():
    code = ("import sys, isoswarm; s = isoswarm.Sweep('er1_split', vary={'controller.k': [1.0]}); "
            "s.runs(); print(sorted(m for m in ('dask', 'distributed', 'pandas', 'pyarrow', "
            "'matplotlib', 'tqdm') if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "[]"


BASE = 'scenario = "er1_split"\n'


@pytest.mark.parametrize("text, line, column, key, says", [
    (BASE + "scenarios = 1\n", 2, 1, "scenarios", "unknown key (a sweep file has description, scenario"),
    (BASE + '[vary]\n"controller.kk" = [1.0]\n', 3, 1, "controller.kk",
     "not a key of scenario 'er1_split': unknown key `controller.kk`: `controller` has "),
    (BASE + "[vary.controller]\nk = [1.0]\nkk = [2.0]\n", 4, 1, "controller.kk", "unknown key"),
    (BASE + "[vary]\nodometry = { noise = [1.0] }\n", 3, 14, "odometry.noise", "unknown key"),
    (BASE + '[vary]\n"controller.k" = 1.0\n', 3, 1, "controller.k", "give a list of values or a range"),
    (BASE + '[vary]\n"controller.k" = []\n', 3, 1, "controller.k", "the list of values is empty"),
    (BASE + '[vary]\n"controller.k" = [1.0, 2.0, 1.0]\n', 3, 29, "controller.k", "value 1.0 is listed twice"),
    (BASE + '[vary]\n"controller.k" = { from = 1.0, to = 2.0 }\n', 3, 1, "controller.k",
     "exactly one of `steps`"),
    (BASE + '[vary]\n"controller.k" = { from = 1.0, to = 2.0, steps = 0 }\n', 3, 42, "controller.k",
     "whole number >= 1"),
    (BASE + '[vary]\n"controller.k" = { from = 1.0, upto = 2.0, steps = 2 }\n', 3, 32, "controller.k",
     "not upto"),
    (BASE + '[vary]\nseed = [1, 2]\n', 3, 1, "seed", "comes from `seeds`"),
    (BASE + 'zip = [["controller.k", "controller.c"]]\n[vary]\n"controller.k" = [1.0, 2.0]\n'
     '"controller.c" = [1.0]\n', 2, 8, "zip", "as many values each (controller.k has 2, controller.c has 1)"),
    (BASE + 'zip = [["controller.k", "controller.x"]]\n[vary]\n"controller.k" = [1.0]\n', 2, 8, "zip",
     "'controller.x' is not a key of [vary]"),
    (BASE + "seeds = [1, -2]\n", 2, 13, "seeds", "seed -2 is not a whole number"),
    (BASE + "[keep]\nmetrics = false\n", 3, 1, "keep.metrics", "per-phase figures are always kept"),
    (BASE + '[fixed]\n"controller.kk" = 1.0\n', 3, 1, "controller.kk", "unknown key"),
    ('scenario = "nope.toml"\n', 1, 1, "scenario", "the scenario is refused: "),
    (BASE + "[vary\n", 2, 6, None, "TOML syntax: "),
])
def test_a_sweep_file_is_refused_with_file_line_column_and_key(tmp_path, text, line, column, key, says):
    path = write(tmp_path, text)
    with pytest.raises(SweepError) as e:
        Sweep.from_file(path)
    err = e.value
    assert isinstance(err, isoswarm.ScenarioError)
    assert (err.origin, err.line, err.column, err.key) == (str(path), line, column, key), str(err)
    assert str(err).startswith(f"{path}:{line}:{column}: " + (f"{key}: " if key else "")), str(err)
    assert says in str(err)


def test_the_command_line_reports_a_refused_sweep_file_in_one_line(tmp_path):
    path = write(tmp_path, BASE + '[vary]\n"controller.kk" = [1.0]\n')
    done = subprocess.run([sys.executable, "-m", "isoswarm", "sweep", str(path), "--out", str(tmp_path / "o")],
                          capture_output=True, text=True)
    assert done.returncode == 1
    assert done.stderr.startswith(f"isoswarm: error: {path}:3:1: controller.kk: not a key")
    assert len(done.stderr.strip().splitlines()) == 1
