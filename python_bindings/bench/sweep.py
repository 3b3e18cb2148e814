"""Throughput of a sweep on Dask distributed, and its cost over running the same runs directly.

A sweep of ``--runs`` runs (er1_split, one seed each, ``--duration`` simulated s) is timed three
ways in one invocation, in turn, ``--rounds`` times (A B C A B C ...), so that a machine whose
speed drifts drifts for all three alike:

- direct: the runs one after another in this process (``isoswarm.run_row``, the call a sweep's
  worker makes, on one thread), with no Dask at all;
- 1 worker: ``Sweep.run`` on a LocalCluster of one worker process;
- 2 workers: the same on a LocalCluster of two.

The clusters are started once, before timing: their start-up is a fixed cost of a sweep, not a
per-run one, and is printed apart. It prints, per round, the speed-up of 2 workers over 1 and
the per-run overhead of 1 worker over direct, then their medians. Goals: a speed-up of at
least 1.8 on two cores, and an overhead of at most 5% for runs of a second or more. Prints
figures; not a timed test.

    python bench/sweep.py [--runs 40] [--duration 60] [--rounds 3]
"""

from __future__ import annotations

import argparse
import logging
import statistics
import time

import isoswarm
from isoswarm import _isoswarm


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="er1_split")
    ap.add_argument("--runs", type=int, default=40)
    ap.add_argument("--duration", type=float, default=60.0, help="simulated seconds per run")
    ap.add_argument("--rounds", type=int, default=3)
    a = ap.parse_args()

    import warnings

    from distributed import Client, LocalCluster

    warnings.filterwarnings("ignore", message="Port .* is already in use")

    sweep = isoswarm.Sweep(a.scenario, vary={"duration": [a.duration]},
                           seeds=list(range(1, a.runs + 1)))
    runs = sweep.runs()

    def direct() -> None:
        for r in runs:
            _isoswarm.run_row(sweep.scenario_text, sweep.scenario_origin, list(r.values),
                              seed=r.seed, threads=1)

    t0 = time.perf_counter()
    clusters = {n: LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                dashboard_address=None, silence_logs=logging.ERROR)
                for n in (1, 2)}
    clients = {n: Client(c) for n, c in clusters.items()}
    startup = time.perf_counter() - t0
    # A first run on every worker, untimed: what a worker process does once (importing isoswarm).
    warm = isoswarm.Sweep(a.scenario, vary={"duration": [0.1]}, seeds=[1, 2])
    for c in clients.values():
        warm.run(c)

    def timed(f) -> float:
        t = time.perf_counter()
        f()
        return time.perf_counter() - t

    print(f"{a.scenario}: {len(runs)} runs of {a.duration:g} simulated s; clusters of 1 and 2 "
          f"workers started in {startup:.2f} s (not counted below)")
    print(f"{'round':>5}  {'direct':>9}  {'1 worker':>9}  {'2 workers':>9}  {'2 vs 1':>7}  "
          f"{'per-run overhead':>16}")
    speedups, overheads, per_run = [], [], []
    for k in range(a.rounds):
        td = timed(direct)
        t1 = timed(lambda: sweep.run(clients[1]))
        t2 = timed(lambda: sweep.run(clients[2]))
        speedups.append(t1 / t2)
        overheads.append((t1 - td) / td)
        per_run.append(td / len(runs))
        print(f"{k + 1:>5}  {td:>8.2f}s  {t1:>8.2f}s  {t2:>8.2f}s  {t1 / t2:>6.2f}x  "
              f"{100 * (t1 - td) / td:>15.1f}%")
    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8); "
          f"1 worker {100 * statistics.median(overheads):+.1f}% per run over direct "
          f"(goal <= 5%); a run takes {statistics.median(per_run):.2f} s direct")
    logging.getLogger("distributed").setLevel(logging.ERROR)
    for c in [*clients.values(), *clusters.values()]:
        c.close()


if __name__ == "__main__":
    main()
