"""A formation planner in Python: it moves, turns, grows and switches shapes over time.

The plan is a list of waypoints (time, shape, transform). The simulation runs the native loop
between waypoints (GIL released), and at each waypoint the planner broadcasts the new function
parameters with `Simulation.switch`. It prints how well the swarm followed each leg.

    python examples/formation_plan.py [--robots N]
"""

from __future__ import annotations

import argparse
import math

import isoswarm


def plan() -> list[tuple[float, str | isoswarm.Shape, isoswarm.Similarity]]:
    """Waypoints: an ellipse drifting east and turning, then a circle, then the letter P."""
    circle = isoswarm.Shape.circle(0.0, 0.0, 3.0, 24)
    return [
        (0.0, "er1_ellipse", isoswarm.Similarity()),
        (20.0, "er1_ellipse", isoswarm.Similarity(tx=2.0, rotation=math.pi / 4)),
        (35.0, circle, isoswarm.Similarity(tx=2.0, ty=1.0)),
        (50.0, "P", isoswarm.Similarity(scale=0.8)),
    ]


def run(robots: int = 30, end: float = 70.0) -> list[dict]:
    sim = isoswarm.Simulation(["er1_ellipse"], robots=robots, duration=end, seed=2, region=6.0)
    legs = []
    waypoints = plan()
    for i, (t, shape, transform) in enumerate(waypoints):
        sim.run(until=t)
        if i > 0:
            legs.append(sim.summary())
        sim.switch(shape, transform)
    legs.extend(sim.run(until=end)[-1:])
    for leg in legs:
        print(f"{leg['shape']:<14} {leg['start_s']:5.1f}-{leg['end_s']:5.1f} s  "
              f"within δ {100 * leg['fraction_within_delta']:5.1f}%  "
              f"mean distance {leg['mean_distance_m']:.3f} m")
    return legs


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--robots", type=int, default=30)
    a = p.parse_args()
    run(a.robots)


if __name__ == "__main__":
    main()
