"""A hand-written co-simulation orchestrator.

The controller component steps at 10 Hz, the ER1 world component at 60 Hz (six physics steps
per controller period, each world step a separate `do_step` call), with a Python wind-gust model
in between that pushes every robot. Every controller step is logged to an MCAP file by
`isoswarm.Recorder` (the same channels as `isoswarm run`: the controller's inputs and outputs in
protobuf, the function switch, truth poses and the Foxglove scene); the file is then read back
with the `mcap` package and the convergence (fraction of robots within delta of the curve)
plotted to a PNG with matplotlib.

    python examples/cosim_loop.py [--out DIR] [--robots N] [--duration S]
"""

from __future__ import annotations

import argparse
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
    out.mkdir(parents=True, exist_ok=True)
    world = isoswarm.World.from_scenario("grasp", robots=robots, seed=3)
    shape = isoswarm.Shape.builtin("er1_ellipse")
    ctrl = isoswarm.SwarmController(robots, [shape], model="er1",
                                    max_neighbours=world.max_neighbours, seed=3,
                                    params={"limits": {"track": 0.38, "wheel_speed": 0.5, "speed": 0.5}})
    control_dt, physics_dt = 0.1, world.physics_dt
    substeps = round(control_dt / physics_dt)
    rng = np.random.default_rng(0)
    path = out / "cosim.mcap"
    t = 0.0
    # truth_hz=0: a truth message at every log_truth call, i.e. every controller step.
    with isoswarm.Recorder(path, ctrl, name="cosim_loop", truth_hz=0.0, scene_hz=10.0) as rec:
        while t < duration - 1e-9:
            # Controller at 10 Hz: what the robots sensed goes in, wheel commands come out.
            ctrl.set_many({name: world.get(name) for name in SHARED})
            ctrl.do_step(t, control_dt)
            rec.log_controller(t, ctrl)
            world.set("wheel_left", ctrl.get("wheel_left"))
            world.set("wheel_right", ctrl.get("wheel_right"))
            # World at 60 Hz, with the gust model between world steps.
            for k in range(substeps):
                fx, fy = gust(t + k * physics_dt, robots, rng)
                world.set("force_x", fx)
                world.set("force_y", fy)
                world.do_step(t + k * physics_dt, physics_dt)
            t = round(t + control_dt, 9)
            poses = np.column_stack([world.get("true_x"), world.get("true_y"), world.get("true_theta")])
            rec.log_truth(t, poses)
    return plot(path, shape, out / "convergence.png")


def plot(mcap_path: Path, shape: isoswarm.Shape, png: Path, delta: float = 0.2) -> dict:
    """Reads the truth poses back with the `mcap` package (decoding their protobuf with the
    schema stored in the file) and plots the fraction within delta against time."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mcap.reader import make_reader
    from mcap_protobuf.decoder import DecoderFactory

    ts, frac = [], []
    with open(mcap_path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        for _schema, _channel, message, truth in reader.iter_decoded_messages(topics=["/truth/poses"]):
            pts = np.column_stack([np.asarray(truth.x), np.asarray(truth.y)])
            fv, g = shape.evaluate(pts)
            dist = np.abs(fv) / np.maximum(np.linalg.norm(g, axis=1), 1e-12)
            ts.append(message.log_time / 1e9)
            frac.append(float(np.mean(dist <= delta)))
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(ts, frac)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"fraction within δ = {delta} m")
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
