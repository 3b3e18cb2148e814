"""``python -m isoswarm run [SCENARIO] [--out DIR] [--seed N] [--robots N] [--duration S]``.

The ``isoswarm run`` command line from Python: the same native run into a folder
(:func:`isoswarm.run_scenario`), so the same scenario and overrides write the same
``trace.mcap`` and ``summary.json`` and print the same table. The command line's PNGs are not
drawn here. Ctrl-C or SIGTERM stops the run and still leaves a valid trace and summary of the
part it ran (exit status 130 or 143).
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
    run.add_argument("--duration", type=float, default=None, help="override the simulated duration (s)")
    return p


def _report(r: dict) -> None:
    print(f"wrote {r['trace']}")
    print(r["table"], end="")
    print(f"wrote {r['summary_path']}")


def run(args: argparse.Namespace) -> int:
    """Runs one scenario as ``isoswarm run`` does; returns the exit code."""
    previous = signal.signal(signal.SIGTERM, _on_sigterm)
    try:
        r = run_scenario(args.scenario, out=args.out, seed=args.seed, robots=args.robots,
                         duration=args.duration)
    except (KeyboardInterrupt, _Terminated) as e:
        stopped = getattr(e, "run", None)
        if stopped is None:
            raise
        _report(stopped)
        t = stopped["summary"]["sim_seconds"]
        print(f"interrupted at t = {t:.1f} s: the trace and summary cover the run so far")
        return 128 + (signal.SIGINT if isinstance(e, KeyboardInterrupt) else signal.SIGTERM)
    finally:
        signal.signal(signal.SIGTERM, previous)
    _report(r)
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``python -m isoswarm``; errors print one line and exit with 1."""
    args = _parser().parse_args(argv)
    try:
        return run(args)
    except (Error, ValueError, OSError, OverflowError) as e:
        print(f"isoswarm: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
