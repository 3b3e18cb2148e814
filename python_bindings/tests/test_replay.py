"""isoswarm.replay on the golden traces of tests/traces/ and on broken files."""

import shutil
from pathlib import Path

import pytest

import isoswarm

TRACES = Path(__file__).resolve().parents[2] / "tests" / "traces"


@pytest.mark.parametrize("name", ["er1_split_short", "grasp_point_mass_short"])
def test_a_golden_trace_replays_bit_for_bit(name):
    r = isoswarm.replay(TRACES / f"{name}.mcap")
    assert isinstance(r, isoswarm.ReplayReport)
    assert r.passed and bool(r)
    assert r.mismatches == 0 and r.first_divergence is None and r.truncated is None
    assert r.tolerance == 0.0 and r.dt == pytest.approx(0.1)
    assert r.steps_compared > 0
    assert r.values_compared == r.steps_compared * r.robots * 9
    d = r.to_dict()
    assert d["steps_compared"] == r.steps_compared
    assert [v["variable"] for v in d["variables"]][:2] == ["ax", "ay"]
    assert "OK: every output matches" in r.summary()


def test_a_truncated_golden_trace_replays_what_it_can_or_names_the_offset(tmp_path):
    data = (TRACES / "er1_split_short.mcap").read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: len(data) // 2])
    try:
        r = isoswarm.replay(cut)
    except isoswarm.TraceError as e:
        assert f"byte {len(data) // 2}" in str(e) and "truncated" in str(e)
    else:
        assert r.truncated == {"offset": len(data) // 2, "after_t": r.truncated["after_t"]}


def test_bad_files_raise_trace_error_naming_the_problem(tmp_path):
    p = tmp_path / "x.mcap"
    p.write_bytes(b"not an mcap file at all")
    with pytest.raises(isoswarm.TraceError, match="not an MCAP file"):
        isoswarm.replay(p)
    with pytest.raises(isoswarm.TraceError, match="No such file"):
        isoswarm.replay(tmp_path / "missing.mcap")
    assert issubclass(isoswarm.TraceError, isoswarm.Error)
    with pytest.raises(ValueError, match="tolerance"):
        isoswarm.replay(TRACES / "grasp_point_mass_short.mcap", tolerance=-1.0)


def test_a_different_control_period_diverges_and_the_report_says_where(tmp_path):
    shutil.copy(TRACES / "grasp_point_mass_short.mcap", tmp_path / "t.mcap")
    r = isoswarm.replay(tmp_path / "t.mcap", dt=0.05, max_listed=3)
    assert not r.passed and r.mismatches > 0
    m = r.first_divergence
    assert set(m) == {"step", "t", "robot", "variable", "recorded", "replayed"}
    assert m["recorded"] != m["replayed"]
    assert len(r.to_dict()["listed"]) == 3
    # With a tolerance above every difference it passes.
    worst = max(v["max_abs_error"] for v in r.to_dict()["variables"])
    assert isoswarm.replay(tmp_path / "t.mcap", dt=0.05, tolerance=worst + 1.0).passed
