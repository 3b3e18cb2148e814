"""The limits of the one table (isoswarm_core::limits) hold on the Python faces too: the ER1
`World`, `Simulation.run(until=...)`, sweep sizes, the outputs of `Simulation.record` and the
poses `Recorder.log_truth` takes. Each is refused with the isoswarm error of its kind, naming
the value and the limit, before anything is allocated; the interpreter lives on."""

from pathlib import Path

import numpy as np
import pytest

import isoswarm
from isoswarm.sweep import Sweep, SweepError

POSES = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


def test_a_world_refuses_neighbour_and_robot_counts_beyond_the_limits():
    with pytest.raises(isoswarm.Error, match="max_neighbours 1000000000000 is above the limit of 1024"):
        isoswarm.World(POSES, max_neighbours=10**12)
    with pytest.raises(isoswarm.Error, match="max_neighbours 1025 is above the limit of 1024"):
        isoswarm.World(POSES, max_neighbours=1025)
    many = np.zeros((1_000_001, 3))
    with pytest.raises(isoswarm.Error, match="robots 1000001 is above the limit of 1000000"):
        isoswarm.World(many)
    with pytest.raises(ValueError, match=r"physics_hz 1000000000 Hz is above the limit"):
        isoswarm.World(POSES, physics_hz=1e9)
    assert isoswarm.World(POSES, max_neighbours=1024).max_neighbours == 1024


def test_run_until_refuses_more_controller_steps_than_one_run_may_take():
    sim = isoswarm.Simulation.from_scenario("grasp_point_mass", robots=5)
    with pytest.raises(ValueError, match=r"until 1000000000000.* above the limit of 1e9"):
        sim.run(until=1e12)
    sim.run(until=0.2)  # the simulation is unharmed


def test_sweeps_refuse_sizes_they_could_not_hold_in_one_line():
    with pytest.raises(SweepError, match="1000000000000 seeds, above the limit of 100000"):
        Sweep("grasp_point_mass", seeds={"from": 1, "to": 10**12})
    with pytest.raises(SweepError, match="above the limit of 100000 seeds"):
        Sweep("grasp_point_mass", seeds=range(1, 10**12))
    with pytest.raises(SweepError, match="makes 1000000001 values, above the limit of 100000"):
        Sweep("grasp_point_mass", vary={"controller.k": {"from": 1.0, "to": 2.0, "step": 1e-9}})
    with pytest.raises(SweepError, match="`steps` = 1000000000 is above the limit"):
        Sweep("grasp_point_mass", vary={"controller.k": {"from": 1.0, "to": 2.0, "steps": 10**9}})
    grid = {"from": 1.0, "to": 2.0, "steps": 31_623}
    with pytest.raises(SweepError, match=r"the grid \(31623 x 31623\) .* above the limit of 1000000 runs"):
        Sweep("grasp_point_mass", vary={"controller.k": grid, "controller.c": grid})


def test_the_sweep_command_reports_a_size_in_one_line_without_a_traceback(tmp_path, capsys):
    from isoswarm.__main__ import main

    f = tmp_path / "s.toml"
    f.write_text('scenario = "grasp_point_mass"\nseeds = { from = 1, to = 1000000000000 }\n'
                 '[vary]\n"controller.k" = [1.0, 2.0]\n')
    assert main(["sweep", str(f), "--out", str(tmp_path / "o")]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "above the limit" in err and "Traceback" not in err, err


def test_a_sweep_file_that_is_a_device_or_too_large_is_refused(tmp_path):
    with pytest.raises(SweepError, match="not a regular file"):
        Sweep.from_file("/dev/zero")
    big = tmp_path / "big.toml"
    with open(big, "wb") as f:
        f.truncate(int(isoswarm.limits()["max_input_bytes"]) + 1)
    with pytest.raises(SweepError, match="above the limit"):
        Sweep.from_file(big)


def test_a_simulation_never_records_over_one_of_its_inputs(tmp_path):
    scenario = tmp_path / "s.toml"
    text = (Path(__file__).resolve().parents[2] / "models/scenarios/grasp_point_mass.toml").read_text()
    scenario.write_text(text)
    sim = isoswarm.Simulation.from_scenario(scenario, robots=5)
    with pytest.raises(ValueError, match="is an input of this simulation"):
        sim.record(scenario)
    assert scenario.read_text() == text
    with pytest.raises(ValueError, match="not a regular file"):
        sim.record("/dev/full")


def test_log_truth_checks_its_poses_as_the_other_log_calls_do(tmp_path):
    c = isoswarm.SwarmController(8, ["er1_ellipse"])
    with isoswarm.Recorder(tmp_path / "t.mcap", c) as rec:
        with pytest.raises(ValueError, match="poses has 3 rows, but the recorder's controller has 8 robots"):
            rec.log_truth(0.0, np.zeros((3, 3)))
        bad = np.zeros((8, 3))
        bad[2, 1] = np.nan
        with pytest.raises(ValueError, match="robot 2's y is NaN"):
            rec.log_truth(0.0, bad)
        assert rec.log_truth(0.0, np.zeros((8, 3))) in (True, False)
