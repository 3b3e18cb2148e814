"""A hand-written co-simulation orchestrator.

The controller component steps at 10 Hz, the ER1 world component at 60 Hz (six physics steps
per controller period, each world step a separate `do_step` call), with a Python wind-gust model
in between that pushes every robot. Every controller step is logged to an MCAP file (JSON
messages, written with the `mcap` package: the native recorder is not merged yet); the file is
then read back and the convergence (fraction of robots within delta of the curve) plotted to a
PNG with matplotlib.

    python examples/cosim_loop.py [--out DIR] [--robots N] [--duration S]
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np

import isoswarm

SHARED = ("active", "x", "y", "theta", "vx", "vy", "omega",
          "neighbour_count", "neighbour_dx", "neighbour_dy")


def gust(t: float, n: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """A gusty easterly: a slow swell plus per-robot turbulence (N per robot)."""
    base = 6.0 * max(0.0, math.sin(0.4 * t))
    return base + rng.normal(0.0, 1.0, n), rng.normal(0.0, 1.0, n)


def run(out: Path, robots: int, duration: float) -> dict:
    from mcap.writer import Writer

    out.mkdir(parents=True, exist_ok=True)
    world = isoswarm.World.from_scenario("grasp", robots=robots, seed=3)
    shape = isoswarm.Shape.builtin("er1_ellipse")
    ctrl = isoswarm.SwarmController(robots, [shape], robot="unicycle",
                                    max_neighbours=world.max_neighbours, seed=3,
                                    params={"limits": {"track": 0.38, "wheel_speed": 0.5, "speed": 0.5}})
    control_dt, physics_dt = 0.1, world.physics_dt
    substeps = round(control_dt / physics_dt)
    rng = np.random.default_rng(0)
    delta = 0.2
    path = out / "cosim.mcap"
    t = 0.0
    with open(path, "wb") as f:
        w = Writer(f)
        w.start(profile="", library="isoswarm cosim_loop.py")
        schema = w.register_schema(name="isoswarm.CosimStep", encoding="jsonschema",
                                   data=json.dumps({"type": "object"}).encode())
        channel = w.register_channel(topic="/cosim/step", message_encoding="json", schema_id=schema)
        while t < duration - 1e-9:
            # Controller at 10 Hz: what the robots sensed goes in, wheel commands come out.
            ctrl.set_many({name: world.get(name) for name in SHARED})
            ctrl.do_step(t, control_dt)
            world.set("wheel_left", ctrl.get("wheel_left"))
            world.set("wheel_right", ctrl.get("wheel_right"))
            # World at 60 Hz, with the gust model between world steps.
            for k in range(substeps):
                fx, fy = gust(t + k * physics_dt, robots, rng)
                world.set("force_x", fx)
                world.set("force_y", fy)
                world.do_step(t + k * physics_dt, physics_dt)
            t = round(t + control_dt, 9)
            pts = np.column_stack([world.get("true_x"), world.get("true_y")])
            f, g = shape.evaluate(pts)
            dist = np.abs(f) / np.maximum(np.linalg.norm(g, axis=1), 1e-12)
            msg = {"t": t, "fraction_within": float(np.mean(dist <= delta)),
                   "mean_distance": float(dist.mean()), "x": pts[:, 0].tolist(), "y": pts[:, 1].tolist()}
            w.add_message(channel_id=channel, log_time=int(t * 1e9), publish_time=int(t * 1e9),
                          data=json.dumps(msg).encode())
        w.finish()
    return plot(path, out / "convergence.png")


def plot(mcap_path: Path, png: Path) -> dict:
    """Reads the recording back and plots the fraction within delta against time."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mcap.reader import make_reader

    ts, frac = [], []
    with open(mcap_path, "rb") as f:
        for _schema, _channel, message in make_reader(f).iter_messages(topics=["/cosim/step"]):
            m = json.loads(message.data)
            ts.append(message.log_time / 1e9)
            frac.append(m["fraction_within"])
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(ts, frac)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("fraction within δ = 0.2 m")
    ax.set_ylim(0, 1.05)
    ax.set_title("ER1s on an ellipse under gusts (Python orchestrator)")
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    plt.close(fig)
    return {"messages": len(ts), "final_fraction_within": frac[-1] if frac else None,
            "mcap": str(mcap_path), "png": str(png)}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", type=Path, default=Path("out/cosim_loop"))
    p.add_argument("--robots", type=int, default=12)
    p.add_argument("--duration", type=float, default=40.0)
    a = p.parse_args()
    print(run(a.out, a.robots, a.duration))


if __name__ == "__main__":
    main()
