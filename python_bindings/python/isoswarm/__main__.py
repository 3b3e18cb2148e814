"""``python -m isoswarm run [SCENARIO] [--out DIR] [--seed N] [--robots N] [--duration S]``.

Mirrors the ``isoswarm run`` command line: runs a shipped scenario or a scenario file through
the native run loop, prints one line per phase and writes ``summary.json`` (same fields as the
command line's) to the output folder. The command line's PNGs are not drawn here.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Sequence

from . import Error, Simulation

DEFAULT_SCENARIO = "grasp"


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m isoswarm",
        description="Swarm shape control with interpolated implicit functions",
    )
    sub = p.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run a scenario and report every phase")
    run.add_argument("scenario", nargs="?", default=DEFAULT_SCENARIO,
                     help="scenario name (shipped) or path to a scenario TOML file")
    run.add_argument("--out", type=Path, default=None, help="output folder (default out/<scenario>/)")
    run.add_argument("--seed", type=int, default=None, help="override the scenario's seed")
    run.add_argument("--robots", type=int, default=None, help="override the number of robots")
    run.add_argument("--duration", type=float, default=None, help="override the simulated duration (s)")
    return p


def run(args: argparse.Namespace) -> int:
    """Runs one scenario as ``isoswarm run`` does; returns the exit code."""
    sim = Simulation.from_scenario(args.scenario, seed=args.seed, robots=args.robots,
                                   duration=args.duration)
    out = args.out if args.out is not None else Path("out") / sim.name
    out.mkdir(parents=True, exist_ok=True)
    wall = time.perf_counter()
    phases = sim.run()
    wall_s = time.perf_counter() - wall
    rtf = sim.duration / max(wall_s, 1e-9)
    print(f"{sim.name}: {sim.robots} {'ER1' if sim.model == 'er1' else 'point-mass'} robots, "
          f"seed {sim.seed}, {sim.duration:.0f} s simulated in {wall_s:.1f} s "
          f"(real-time factor {rtf:.1f})")
    print(f"{'shape':<18} {'start s':>8} {'conv. s':>8} {'within δ':>9} {'mean d m':>9} "
          f"{'spacing':>9} {'coverage':>9}  per contour")
    for p in phases:
        conv = "-" if p["convergence_time_s"] is None else f"{p['convergence_time_s']:.1f}"
        cv = "-" if p["spacing_cv"] is None else f"{p['spacing_cv']:.2f}"
        print(f"{p['shape']:<18} {p['start_s']:>8.1f} {conv:>8} "
              f"{100 * p['fraction_within_delta']:>8.1f}% {p['mean_distance_m']:>9.3f} "
              f"{cv:>9} {100 * p['coverage']:>8.1f}%  {p['robots_per_contour']}")
    summary = {
        "scenario": sim.name,
        "robots": sim.robots,
        "model": sim.model,
        "seed": sim.seed,
        "sim_seconds": sim.duration,
        "wall_seconds": wall_s,
        "real_time_factor": rtf,
        "phases": phases,
    }
    path = out / "summary.json"
    path.write_text(json.dumps(summary, indent=2) + "\n")
    print(f"wrote {path}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``python -m isoswarm``; errors print one line and exit with 1."""
    args = _parser().parse_args(argv)
    try:
        return run(args)
    except (Error, ValueError, OSError) as e:
        print(f"isoswarm: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
