"""Balancing across contour pieces from Python: the controller dict and the shipped scenario
file switch it on, the robots per piece follow the pieces' lengths more closely than without,
and a value it cannot take is refused by name on every face."""

from pathlib import Path

import numpy as np
import pytest

import isoswarm

ROOT = Path(__file__).resolve().parents[2]


def two_circles():
    # A circle of radius 1 and one of radius 2: 6 and 12 of 18 robots at the even spacing.
    small = [(-3.0 + np.cos(a), np.sin(a)) for a in np.linspace(0, 2 * np.pi, 40, endpoint=False)]
    large = [(4.0 + 2 * np.cos(a), 2 * np.sin(a)) for a in np.linspace(0, 2 * np.pi, 80, endpoint=False)]
    return isoswarm.Shape.from_polygons("two_circles", [small, large])


def counts(balance):
    controller = {"repulsion": {"range": 1.5}, "balance": {"enabled": balance}}
    sim = isoswarm.Simulation([two_circles()], robots=1, seed=3, duration=200.0, region=5.0,
                              arena=9.0, controller=controller)
    sim.remove_robot(0)
    # Every robot starts by the small circle, 0.3 m apart at least.
    rng = np.random.default_rng(5)
    placed = []
    while len(placed) < 18:
        q = rng.uniform((-4.2, -1.2), (-1.8, 1.2))
        if all(np.hypot(*(q - p)) >= 0.3 for p in placed):
            placed.append(q)
            sim.add_robot(*q)
    sim.run()
    return sim.summary()


def test_robots_leave_a_crowded_circle_for_the_longer_one():
    off, on = counts(False), counts(True)
    # Without: the large circle holds none (the small one all it can, a crowd around it).
    assert min(off["robots_per_contour"]) == 0, off["robots_per_contour"]
    assert sorted(on["robots_per_contour"]) in ([5, 13], [6, 12], [7, 11]), on["robots_per_contour"]
    assert on["fraction_within_delta"] == 1.0


def test_the_balanced_luiz_scenario_holds_each_letter_in_proportion_to_its_length():
    lengths = np.array([15.0, 11.7, 20.7, 21.8])  # L, I, Z, U: the contour's pieces (m)
    want = 80 * lengths / lengths.sum()

    def worst(path_or_name):
        sim = isoswarm.Simulation.from_scenario(path_or_name, seed=2, duration=150.0)
        phases = sim.run()
        got = np.array(phases[-1]["robots_per_contour"], dtype=float)
        return np.max(np.abs(got - want) / want), phases[-1]

    plain, _ = worst("luiz")
    balanced, phase = worst(ROOT / "models" / "scenarios" / "luiz_balanced.toml")
    assert balanced < 0.25 < plain, (balanced, plain)
    assert phase["fraction_within_delta"] >= 0.95


def test_a_controller_switches_balancing_by_name_and_refuses_what_it_cannot_take(tmp_path):
    ctrl = isoswarm.SwarmController(4)
    assert ctrl.get("balance.enabled") is False or ctrl.get("balance.enabled") == [False]
    ctrl.set("balance.enabled", True)
    ctrl.set("balance.margin", 0.3)
    assert ctrl.get("balance.margin") in (0.3, [0.3])
    with pytest.raises(isoswarm.ComponentError, match="balance.margin"):
        ctrl.set("balance.margin", 1.5)
    with pytest.raises(isoswarm.ScenarioError, match="balance"):
        isoswarm.Simulation(["G"], controller={"balance": {"period": 0.0}})
    bad = (ROOT / "models" / "scenarios" / "luiz_balanced.toml").read_text().replace(
        "enabled = true", "enabled = true\nmargin = -0.1")
    (tmp_path / "bad.toml").write_text(bad)
    with pytest.raises(isoswarm.ScenarioError, match="balance.margin"):
        isoswarm.Simulation.from_scenario(tmp_path / "bad.toml")
