"""A sweep of short runs with a busy Dask worker killed again and again while it runs (SIGKILL,
the nanny starts it again) writes the same results.parquet, byte for byte, as the undisturbed
sweep: a run lost with its worker is run again, also when its workers die under it as often as
Dask allows. The kills follow the sweep's progress (every few finished runs), not a clock, so
they happen however fast the machine is. ISOSWARM_LONG_FAULTS=1 sweeps 2,000 runs."""

import os
import signal

import dask
from distributed import Client, LocalCluster

from isoswarm.sweep import Sweep

LONG = os.environ.get("ISOSWARM_LONG_FAULTS") == "1"
SEEDS = 1000 if LONG else 60
# A kill point every this many finished runs (up to 6 kills over the 120 runs, 20 over the
# 2,000; a point where the last worker killed is not back yet passes).
KILL_EVERY_RUNS = 100 if LONG else 20

SWEEP = f"""\
description = "short runs"
scenario = "er1_split"
seeds = {{ from = 1, to = {SEEDS} }}

[fixed]
duration = 20.0
"schedule.1.at" = 10.0

[vary]
"controller.k" = [1.5, 2.5]
"""


def cluster():
    return LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)


def test_a_sweep_with_busy_workers_killed_again_and_again_writes_the_undisturbed_results(tmp_path):
    (tmp_path / "sweep.toml").write_text(SWEEP)
    sweep = Sweep.from_file(tmp_path / "sweep.toml")
    assert len(sweep) == 2 * SEEDS
    with cluster() as cl, Client(cl) as c:
        sweep.run(c, out=tmp_path / "undisturbed")

    kills = []
    # Kill points in finished runs: early, then spread over the sweep, all before its end so
    # that runs are still being worked on when each kill lands.
    kill_at = set(range(2, len(sweep) - 4, KILL_EVERY_RUNS))
    finished = 0
    # No second chance from Dask: a run on a killed worker is lost at once (KilledWorker), so
    # each kill tests the sweep's own recovery too, not only the scheduler's.
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}), cluster() as cl, \
            Client(cl) as c:
        def kill_a_busy_worker(run, record):
            nonlocal finished
            finished += 1
            if finished not in kill_at:
                return
            # Both workers up (the last one killed is back; both are at the first kill, since
            # the sweep starts with them), then one that holds a run.
            if len(c.scheduler_info()["workers"]) < 2:
                return
            busy = sorted(w for w, tasks in c.processing().items() if tasks)
            if not busy:
                return
            victim = busy[len(kills) % len(busy)]
            pid = c.run(os.getpid, workers=[victim], nanny=False)[victim]
            os.kill(pid, signal.SIGKILL)
            kills.append(victim)

        c.wait_for_workers(2)
        sweep.run(c, out=tmp_path / "killed", on_result=kill_a_busy_worker)
    print(f"{len(sweep)} runs, {len(kills)} workers killed")
    assert kills, "no worker was killed: the sweep ended first"
    same = (tmp_path / "undisturbed" / "results.parquet").read_bytes() == \
        (tmp_path / "killed" / "results.parquet").read_bytes()
    assert same, "the results differ from the undisturbed sweep's"
    runs = sorted(p.name for p in (tmp_path / "killed" / "runs").iterdir())
    assert runs == sorted(p.name for p in (tmp_path / "undisturbed" / "runs").iterdir())
