"""``python -m isoswarm run [SCENARIO] [--out DIR] [--seed N] [--robots N] [--duration S]
[--frame swarm|arena] [--width PX]``
and ``python -m isoswarm sweep FILE --out DIR [--scheduler ADDRESS] [--workers N]``.

``run`` is the ``isoswarm run`` command line from Python: the same native run into a folder
(:func:`isoswarm.run_scenario`), so the same scenario and overrides write the same
``trace.mcap`` and ``summary.json``, draw the same phase figures (PNG and SVG, from the same
drawing code) and print the same table. Ctrl-C or SIGTERM stops the run and still leaves a valid trace and summary of the
part it ran (exit status 130 or 143).

``sweep`` runs a sweep file (:class:`isoswarm.Sweep`) on Dask distributed: a local cluster of
one worker process per core, or ``--scheduler``'s workers. It writes ``DIR/runs/`` (each run
as it finishes), ``DIR/sweep.json`` (the resolved grid and the versions),
``DIR/results.parquet`` and ``DIR/plots/`` (each metric against each varied key). Run again
after Ctrl-C or SIGTERM, the same command runs only what is not finished.
"""

from __future__ import annotations

import argparse
import signal
import sys
from pathlib import Path
from typing import Sequence

from . import Error, run_scenario

DEFAULT_SCENARIO = "grasp"


class _Terminated(BaseException):
    """Raised by the SIGTERM handler, so the run stops as for Ctrl-C."""


def _on_sigterm(signum, frame):  # noqa: ARG001 (the signal module's signature)
    raise _Terminated()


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
    run.add_argument("--robots", type=int, default=None,
                     help="override the number of robots (more robots grow the start region "
                          "and arena to keep the scenario's density)")
    run.add_argument("--duration", type=float, default=None,
                     help="override the simulated duration (s); with --live and none, run until Ctrl-C")
    run.add_argument("--live", nargs="?", const="127.0.0.1:8765", default=None, metavar="ADDR",
                     help="serve the run live to Foxglove at ADDR (default 127.0.0.1:8765) and take its steering")
    run.add_argument("--live-public", action="store_true",
                     help="let --live bind an address other than loopback (anyone who reaches it can steer)")
    run.add_argument("--speed", default=None, metavar="X",
                     help="with --live: simulated seconds per wall second (default 1), or max")
    run.add_argument("--frame", choices=("swarm", "arena"), default="swarm",
                     help="what the phase figures show: the shape and the robots, or the arena")
    run.add_argument("--width", type=int, default=1200, help="width of the phase figures in pixels")
    sw = sub.add_parser("sweep", help="run a sweep file on Dask distributed (needs isoswarm[sweep])")
    sw.add_argument("file", type=Path, help="sweep file (TOML)")
    sw.add_argument("--out", type=Path, required=True,
                    help="output folder: runs/, sweep.json, results.parquet, plots/")
    sw.add_argument("--scheduler", default=None, metavar="ADDRESS",
                    help="a Dask scheduler's address (tcp://HOST:PORT); default: a local cluster")
    sw.add_argument("--workers", type=int, default=None, metavar="N",
                    help="local cluster: N worker processes (default one per core); "
                         "with --scheduler: wait until N workers have joined")
    return p


def _report(r: dict) -> None:
    # The lines ``isoswarm run`` prints, made by the same native call.
    for line in r["report"]:
        print(line)


def run(args: argparse.Namespace) -> int:
    """Runs one scenario as ``isoswarm run`` does; returns the exit code."""
    previous = signal.signal(signal.SIGTERM, _on_sigterm)
    try:
        if args.speed is not None and args.live is None:
            print("isoswarm: error: --speed needs --live", file=sys.stderr)
            return 2
        speed = None if args.speed is None else (args.speed if args.speed == "max" else float(args.speed))
        r = run_scenario(args.scenario, out=args.out, seed=args.seed, robots=args.robots,
                         duration=args.duration, frame=args.frame, width=args.width,
                         live=args.live, speed=speed,
                         public=args.live_public)
    except ValueError as e:
        print(f"isoswarm: error: {e}", file=sys.stderr)
        return 2
    except (KeyboardInterrupt, _Terminated) as e:
        stopped = getattr(e, "run", None)
        if stopped is None:
            raise
        _report(stopped)
        return 128 + (signal.SIGINT if isinstance(e, KeyboardInterrupt) else signal.SIGTERM)
    finally:
        signal.signal(signal.SIGTERM, previous)
    _report(r)
    return 0


def sweep(args: argparse.Namespace) -> int:
    """Runs a sweep file; returns the exit code."""
    from .sweep import Sweep, plot

    if args.workers is not None and args.workers < 1:
        raise ValueError(f"--workers must be at least 1, got {args.workers}")
    s = Sweep.from_file(args.file)
    out: Path = args.out
    runs = s.runs()
    finished = sum((out / "runs" / f"{r.run_id}.json").is_file() for r in runs)
    where = args.scheduler or "a local cluster"
    print(f"{args.file}: {len(runs)} runs of {s.scenario}"
          + (f", {finished} already finished in {out}" if finished else "") + f", on {where}")
    previous = signal.signal(signal.SIGTERM, _on_sigterm)
    try:
        table = s.run(args.scheduler, out=out, workers=args.workers, progress=True)
    except (KeyboardInterrupt, _Terminated) as e:
        done = sum((out / "runs" / f"{r.run_id}.json").is_file() for r in runs)
        print(f"interrupted: {done} of {len(runs)} runs are finished in {out / 'runs'}; "
              "the same command runs the rest", file=sys.stderr)
        return 128 + (signal.SIGINT if isinstance(e, KeyboardInterrupt) else signal.SIGTERM)
    finally:
        signal.signal(signal.SIGTERM, previous)
    failed = table.loc[table["error"].notna(), "run"].nunique()
    print(f"wrote {out / 'results.parquet'}: {len(table)} rows (runs x phases)"
          + (f", {failed} failed runs (see the error column)" if failed else ""))
    print(f"wrote {out / 'sweep.json'}")
    plots = plot(table, s, out / "plots")
    if plots:
        print(f"wrote {len(plots)} plots in {out / 'plots'}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``python -m isoswarm``; errors print one line and exit with 1."""
    args = _parser().parse_args(argv)
    try:
        if args.command == "sweep":
            return sweep(args)
        return run(args)
    except (Error, ValueError, OSError, OverflowError, ImportError) as e:
        print(f"isoswarm: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
