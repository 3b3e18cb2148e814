"""Rapier's solver iterations per physics step are one setting on every Python face: the
ER1 `World`, `Simulation` keywords, scenario text (`[rates] solver_iterations`) and sweep keys.
A value outside 1..64 is refused in one line naming it; a valid one reaches the physics (a
crowd of ER1s steps differently with one iteration than with rapier's four)."""

import numpy as np
import pytest

import isoswarm
from isoswarm.sweep import Sweep

POSES = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


@pytest.mark.parametrize("bad", [0, 65, -1])
def test_the_world_and_simulation_keywords_refuse_counts_outside_one_to_sixty_four(bad):
    msg = rf"solver_iterations must be 1 to 64 solver iterations per physics step, got {bad}"
    with pytest.raises(ValueError, match=msg):
        isoswarm.World(POSES, solver_iterations=bad)
    with pytest.raises(ValueError, match=msg):
        isoswarm.Simulation(["G"], model="er1", robots=5, solver_iterations=bad)


def test_a_scenario_refuses_a_bad_count_naming_its_section():
    text, _ = isoswarm.scenario_source("er1_split")
    bad = text.replace("[rates]", "[rates]\nsolver_iterations = 0", 1)
    assert bad != text, "er1_split has a [rates] section"
    with pytest.raises(isoswarm.ScenarioError, match=r"\[rates\] solver_iterations must be 1 to 64"):
        isoswarm.Simulation.from_toml(bad, "bad.toml")
    good = text.replace("[rates]", "[rates]\nsolver_iterations = 2", 1)
    isoswarm.Simulation.from_toml(good, "good.toml").run(until=0.5)


def test_a_sweep_takes_the_count_as_a_key():
    s = Sweep("er1_split", vary={"rates.solver_iterations": [1, 4]})
    assert s.keys == ["rates.solver_iterations"] and len(s) == 2


def test_one_iteration_reaches_the_physics_of_a_crowd():
    def poses(n):
        sim = isoswarm.Simulation(["G"], model="er1", robots=40, region=3.0, seed=4,
                                  physics_hz=60.0, solver_iterations=n)
        sim.run(until=6.0)
        return sim.poses

    four, again, one = poses(4), poses(4), poses(1)
    assert np.isfinite(one).all()
    assert np.array_equal(four, again), "a run is not deterministic"
    assert not np.array_equal(four, one), "one solver iteration stepped a crowd like four"
