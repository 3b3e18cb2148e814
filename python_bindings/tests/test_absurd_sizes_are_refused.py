"""Counts no run could hold raise the isoswarm error of their kind, naming the value and the
limit, before anything is allocated: the Python process lives on."""

import pytest

import isoswarm


def test_a_controller_for_a_billion_robots_is_refused():
    with pytest.raises(isoswarm.Error, match="1000000000 is above the limit"):
        isoswarm.SwarmController(10**9, ["er1_ellipse"])
    with pytest.raises(isoswarm.Error, match="max_neighbours"):
        isoswarm.SwarmController(55, ["er1_ellipse"], max_neighbours=10**7)


def test_a_scenario_with_an_overflowing_neighbour_count_is_a_scenario_error():
    base = 'name = "big"\nduration = 1.0\n[robots]\ncount = 6\nmodel = "point-mass"\n' \
           'initial = { kind = "grid", x = 0.0, y = 0.0, spacing = 1.0 }\n' \
           '[arena]\nmin_x = -6.0\nmin_y = -6.0\nmax_x = 6.0\nmax_y = 6.0\n' \
           '[[schedule]]\nat = 0.0\nshape = "er1_ellipse"\n'
    isoswarm.Simulation.from_toml(base)  # the base scenario itself runs
    with pytest.raises(isoswarm.ScenarioError):
        isoswarm.Simulation.from_toml(base + "[sensing]\nmax_neighbours = 18446744073709551615\n")
    with pytest.raises(isoswarm.ScenarioError, match="above the limit"):
        isoswarm.Simulation.from_toml(base.replace("count = 6", "count = 1000000000"))
