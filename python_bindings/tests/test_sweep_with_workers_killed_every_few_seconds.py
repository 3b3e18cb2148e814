"""A sweep of short runs with a Dask worker killed every few seconds (SIGKILL, the nanny starts
it again) writes the same results.parquet, byte for byte, as the undisturbed sweep: a run lost
with its worker is run again, also when its workers die under it as often as Dask allows.
ISOSWARM_LONG_FAULTS=1 sweeps 2,000 runs."""

import os
import signal
import threading

import dask
from distributed import Client, LocalCluster

from isoswarm.sweep import Sweep

LONG = os.environ.get("ISOSWARM_LONG_FAULTS") == "1"
SEEDS = 1000 if LONG else 60
KILL_EVERY_S = 1.5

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


def test_a_sweep_with_a_worker_killed_every_few_seconds_writes_the_undisturbed_results(tmp_path):
    (tmp_path / "sweep.toml").write_text(SWEEP)
    sweep = Sweep.from_file(tmp_path / "sweep.toml")
    assert len(sweep) == 2 * SEEDS
    with cluster() as cl, Client(cl) as c:
        sweep.run(c, out=tmp_path / "undisturbed")

    kills = []
    done = threading.Event()
    # No second chance from Dask: a run on a killed worker is lost at once (KilledWorker), so
    # each kill tests the sweep's own recovery too, not only the scheduler's.
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}), cluster() as cl, \
            Client(cl) as c:
        def killer():
            while not done.wait(KILL_EVERY_S):
                try:
                    # Both workers up (the last one killed is back): kill one that is busy.
                    if len(c.scheduler_info()["workers"]) < 2:
                        continue
                    processing = c.processing()
                    busy = [w for w, tasks in processing.items() if tasks]
                    if not busy:
                        continue
                    victim = sorted(busy)[len(kills) % len(busy)]
                    pid = c.run(os.getpid, workers=[victim], nanny=False)[victim]
                    os.kill(pid, signal.SIGKILL)
                    kills.append(victim)
                except Exception:  # noqa: BLE001 - a worker already gone: try again later
                    pass

        t = threading.Thread(target=killer, daemon=True)
        t.start()
        try:
            sweep.run(c, out=tmp_path / "killed")
        finally:
            done.set()
            t.join()
    print(f"{len(sweep)} runs, {len(kills)} workers killed")
    assert kills, "no worker was killed: the sweep ended first"
    same = (tmp_path / "undisturbed" / "results.parquet").read_bytes() == \
        (tmp_path / "killed" / "results.parquet").read_bytes()
    assert same, "the results differ from the undisturbed sweep's"
    runs = sorted(p.name for p in (tmp_path / "killed" / "runs").iterdir())
    assert runs == sorted(p.name for p in (tmp_path / "undisturbed" / "runs").iterdir())
