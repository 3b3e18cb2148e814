"""Throughput of a sweep on Dask distributed, and its cost over running the same runs directly.

A sweep of ``--runs`` runs (one seed each, ``--duration`` simulated s) is timed four ways in one
invocation, in turn, ``--rounds`` times (A B C D D C B A ...), so that a machine whose
speed drifts drifts for all four alike:

- direct: the runs one after another in this process (``isoswarm.run_row``, the call a sweep's
  worker makes, on one thread), with no Dask at all;
- 1 worker: ``Sweep.run`` on a LocalCluster of one worker process;
- 2 plain processes: the runs split in two halves run directly by two processes of a
  ``concurrent.futures`` pool, no Dask: what two processes gain on this machine at best;
- 2 workers: ``Sweep.run`` on a LocalCluster of two.

The clusters and the pool are started once, before timing: their start-up is a fixed cost of a
sweep, not a per-run one, and is printed apart. It prints, per round, the speed-up of 2 workers
over 1, the same for the plain processes, and the per-run overhead of 1 worker over direct, then
their medians. Goals: a speed-up of at least 1.8 on two cores, and an overhead of at most 5%
for runs of a second or more. Prints figures; not a timed test.

    python bench/sweep.py [--scenario luiz] [--runs 40] [--duration 15] [--rounds 3]
"""

from __future__ import annotations

import argparse
import logging
import statistics
import time
from concurrent.futures import ProcessPoolExecutor

import isoswarm
from isoswarm import _isoswarm


def _direct(scenario: str, duration: float, seeds: list[int]) -> None:
    """The runs of these seeds one after another, as a sweep's worker makes them."""
    sweep = isoswarm.Sweep(scenario, vary={"duration": [duration]}, seeds=seeds)
    for r in sweep.runs():
        _isoswarm.run_row(sweep.scenario_text, sweep.scenario_origin, list(r.values),
                          seed=r.seed, threads=1)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="luiz")
    ap.add_argument("--runs", type=int, default=40)
    ap.add_argument("--duration", type=float, default=15.0, help="simulated seconds per run")
    ap.add_argument("--rounds", type=int, default=3)
    a = ap.parse_args()

    import warnings

    from distributed import Client, LocalCluster

    warnings.filterwarnings("ignore", message="Port .* is already in use")

    seeds = list(range(1, a.runs + 1))
    sweep = isoswarm.Sweep(a.scenario, vary={"duration": [a.duration]}, seeds=seeds)

    t0 = time.perf_counter()
    clusters = {n: LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                dashboard_address=None, silence_logs=logging.ERROR)
                for n in (1, 2)}
    clients = {n: Client(c) for n, c in clusters.items()}
    pool = ProcessPoolExecutor(2)
    startup = time.perf_counter() - t0
    # A first run on every worker and pool process, untimed: what a process does once
    # (importing isoswarm).
    warm = isoswarm.Sweep(a.scenario, vary={"duration": [0.1]}, seeds=[1, 2])
    for c in clients.values():
        warm.run(c)
    list(pool.map(_direct, [a.scenario] * 2, [0.1] * 2, [[1], [2]]))

    def timed(f) -> float:
        t = time.perf_counter()
        f()
        return time.perf_counter() - t

    def plain_pair() -> None:
        list(pool.map(_direct, [a.scenario] * 2, [a.duration] * 2, [seeds[0::2], seeds[1::2]]))

    print(f"{a.scenario}: {len(seeds)} runs of {a.duration:g} simulated s; clusters of 1 and 2 "
          f"workers and a pool of 2 processes started in {startup:.2f} s (not counted below)")
    print(f"{'round':>5}  {'direct':>8}  {'1 worker':>8}  {'2 plain':>8}  {'2 workers':>9}  "
          f"{'2 vs 1':>6}  {'plain 2 vs 1':>12}  {'per-run overhead':>16}")
    speedups, plain, overheads, per_run = [], [], [], []
    for k in range(a.rounds):
        ways = {
            "direct": lambda: _direct(a.scenario, a.duration, seeds),
            "1 worker": lambda: sweep.run(clients[1]),
            "2 plain": plain_pair,
            "2 workers": lambda: sweep.run(clients[2]),
        }
        # Every other round in reverse order, so that a drift over a round favours no way.
        order = list(ways) if k % 2 == 0 else list(reversed(ways))
        took = {name: timed(ways[name]) for name in order}
        td, t1, tp, t2 = (took[n] for n in ways)
        speedups.append(t1 / t2)
        plain.append(td / tp)
        overheads.append((t1 - td) / td)
        per_run.append(td / len(seeds))
        print(f"{k + 1:>5}  {td:>7.2f}s  {t1:>7.2f}s  {tp:>7.2f}s  {t2:>8.2f}s  {t1 / t2:>5.2f}x  "
              f"{td / tp:>11.2f}x  {100 * (t1 - td) / td:>15.1f}%")
    print(f"median: 2 workers {statistics.median(speedups):.2f}x 1 worker (goal >= 1.8), two "
          f"plain processes {statistics.median(plain):.2f}x one; 1 worker "
          f"{100 * statistics.median(overheads):+.1f}% per run over direct (goal <= 5%); a run "
          f"takes {statistics.median(per_run):.2f} s direct")
    pool.shutdown()
    logging.getLogger("distributed").setLevel(logging.ERROR)
    for c in [*clients.values(), *clusters.values()]:
        c.close()


if __name__ == "__main__":
    main()
