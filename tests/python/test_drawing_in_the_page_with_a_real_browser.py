"""The page a live run serves, driven in a real browser (Playwright for Python driving Debian's
Chromium): the robots drawn and moving, outlines drawn with the mouse that the swarm then
forms, several outlines that split it, and bad drawings told in the page. After the run: each
broadcast function's zero contour follows the stroke, the drawings are in the run folder, and
the trace replays bit for bit.

One run serves every test of the module (55 ER1s on grasp, paced at 5x wall time, stopped with
SIGINT when the tests are done); the tests run in file order. The browser is `ISOSWARM_CHROMIUM` or /usr/bin/chromium (scripts/test-all.sh
installs Debian's package; nothing downloads a browser). Set `ISOSWARM_PAGE_SCREENSHOT` to a
path to keep the screenshot the last test takes."""

from __future__ import annotations

import math
import os
import shutil
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from playwright.sync_api import sync_playwright

from live_run import LiveRun, assert_formed_after_drawing, broadcasts, contour_of, distance_to_polygon

ARENA = (-12.0, -12.0, 12.0, 12.0)
# What was drawn, in world metres as the page recorded it, by shape name.
DRAWN: dict[str, list[np.ndarray]] = {}
# Script errors the page raised.
ERRORS: list[str] = []


def chromium() -> str:
    path = os.environ.get("ISOSWARM_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
    if not Path(path).exists():
        pytest.fail(f"no Chromium at {path}: install Debian's chromium package "
                    "(scripts/test-all.sh does), or set ISOSWARM_CHROMIUM")
    return path


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    r = LiveRun(tmp_path_factory.mktemp("page") / "out", duration=3000.0, speed="5")
    yield r
    r.kill()


@pytest.fixture(scope="module")
def page(run):
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium(), args=["--no-sandbox"])
        # The page's Content-Security-Policy forbids eval; Playwright's waits use it.
        context = browser.new_context(bypass_csp=True, viewport={"width": 1200, "height": 800})
        pg = context.new_page()
        pg.on("pageerror", lambda e: ERRORS.append(str(e)))
        pg.goto(run.page_url)
        yield pg
        browser.close()


def ellipse(cx: float, cy: float, a: float, b: float, n: int = 160) -> list[tuple[float, float]]:
    return [(cx + a * math.cos(k / n * math.tau), cy + b * math.sin(k / n * math.tau))
            for k in range(n + 1)]


def on_screen(page, world: list[tuple[float, float]]) -> list[list[float]]:
    """Where the world points (m) are on the page (CSS px)."""
    return page.evaluate("(ps) => ps.map(([x, y]) => window.isoswarm.worldToClient(x, y))",
                         [list(p) for p in world])


def draw(page, world: list[tuple[float, float]] | list[list[float]], screen: bool = False) -> None:
    """Presses, drags through `world` (m; or screen points already) and releases, as a person
    draws with the mouse."""
    pts = world if screen else on_screen(page, world)
    page.mouse.move(*pts[0])
    page.mouse.down()
    for q in pts[1:]:
        page.mouse.move(*q, steps=2)
    page.mouse.up()


def log_text(page) -> str:
    return page.inner_text("#log")


def wait_for_log(page, text: str, timeout: float = 30.0) -> None:
    try:
        page.wait_for_function("(t) => document.getElementById('log').innerText.includes(t)",
                               arg=text, timeout=timeout * 1000)
    except Exception as e:
        raise AssertionError(f"the page never said {text!r}; it said:\n{log_text(page)}") from e


def sim_time(page) -> float:
    return page.evaluate("window.isoswarm.metrics ? window.isoswarm.metrics.t : 0")


def wait_sim(page, seconds: float) -> None:
    t0 = sim_time(page)
    page.wait_for_function("(t) => window.isoswarm.metrics && window.isoswarm.metrics.t >= t",
                           arg=t0 + seconds, timeout=120_000)


def test_the_run_says_where_its_page_is_and_serves_it(run):
    assert run.page_url, run.line
    with urllib.request.urlopen(run.page_url, timeout=10) as r:
        assert r.status == 200 and b"<canvas" in r.read()


def test_the_page_draws_the_robots_and_they_move(page):
    page.wait_for_function("window.isoswarm.frames > 3 && window.isoswarm.entities.has('robots')",
                           timeout=60_000)
    robots = page.evaluate("window.isoswarm.entities.get('robots').triangles[0].points.length")
    assert robots == 55 * 3
    before = page.evaluate("document.getElementById('arena').toDataURL()")
    wait_sim(page, 2.0)
    after = page.evaluate("document.getElementById('arena').toDataURL()")
    assert before != after, "the canvas did not change between frames"
    # The shipped shapes and the gains are listed.
    page.wait_for_selector("#shapes button[data-shape='LUIZ']")
    page.wait_for_selector("#parameters input#p-k")
    assert not ERRORS, ERRORS


def test_a_closed_stroke_is_fitted_broadcast_and_formed(page, run):
    draw(page, ellipse(0.0, 0.0, 9.5, 6.5))
    wait_for_log(page, "switching to drawn_1")
    # The status line can come before the answer that adds the outline to the sketch.
    page.wait_for_function("window.isoswarm.sketch.length === 1")
    DRAWN["drawn_1"] = [np.array(o) for o in page.evaluate("window.isoswarm.sketch")]
    assert (run.out / "drawn_1.toml").exists()
    page.wait_for_function("document.getElementById('m-shape').innerText === 'drawn_1'")
    wait_sim(page, 30.0)


def test_bad_drawings_are_told_in_the_page_and_change_nothing(page, run):
    before = sorted(p.name for p in run.out.glob("drawn_*.toml"))
    page.click("#new-shape")
    # A stroke released far from where it began.
    draw(page, [(-6.0 + 0.1 * k, -6.0 + 0.05 * k) for k in range(60)])
    wait_for_log(page, "not closed")
    # A stroke smaller than a robot.
    draw(page, ellipse(3.0, 3.0, 0.1, 0.1, 24))
    wait_for_log(page, "wider than a robot")
    # A figure eight crosses itself (begun at a lobe's tip, so it crosses mid-stroke).
    eight = [(4.0 * math.cos(k / 80 * math.tau), 3.0 * math.sin(2 * k / 80 * math.tau))
             for k in range(81)]
    draw(page, eight)
    wait_for_log(page, "crosses itself")
    # A million points, and points outside the arena, as a script would send them.
    page.evaluate("window.isoswarm.submit(Array.from({length: 1000000}, (_, k) => "
                  "[Math.cos(k), Math.sin(k)]))")
    wait_for_log(page, "at most 20000")
    page.evaluate("window.isoswarm.submit([[0, 0], [30, 0], [30, 5], [0, 5]])")
    wait_for_log(page, "leaves the arena")
    assert sorted(p.name for p in run.out.glob("drawn_*.toml")) == before
    assert page.evaluate("window.isoswarm.sketch.length") == 0


def test_two_outlines_drawn_in_turn_make_one_shape_and_the_swarm_splits(page, run, tmp_path):
    page.click("#new-shape")
    # The second outline is begun at once after the first (well within the page's 2 s): both
    # go as one drawing.
    left, right = on_screen(page, ellipse(-6.0, 0.0, 4.2, 4.2)), on_screen(page, ellipse(6.0, 0.0, 4.2, 4.2))
    draw(page, left, screen=True)
    draw(page, right, screen=True)
    wait_for_log(page, "switching to drawn_2")
    page.wait_for_function("window.isoswarm.sketch.length === 2")
    assert "2 outlines" in log_text(page) and "2 contour pieces" in log_text(page)
    DRAWN["drawn_2"] = [np.array(o) for o in page.evaluate("window.isoswarm.sketch")]
    assert len(DRAWN["drawn_2"]) == 2
    wait_sim(page, 40.0)
    shot = tmp_path / "page.png"
    page.screenshot(path=str(shot))
    assert shot.stat().st_size > 20_000
    keep = os.environ.get("ISOSWARM_PAGE_SCREENSHOT")
    if keep:
        shutil.copy(shot, keep)
    assert not ERRORS, ERRORS


def test_after_the_run_the_drawings_are_kept_and_the_trace_replays(page, run):
    page.context.close()
    # The run would go on far longer than the tests: stopped as Ctrl-C stops it (exit 130).
    code, out, err = run.interrupt()
    assert code == 130, err
    assert sorted(p.name for p in run.out.glob("drawn_*.toml")) == [
        "drawn_1.toml", "drawn_2.toml"]
    trace = run.out / "trace.mcap"
    drawn = {b["name"]: b for b in broadcasts(trace) if b["name"].startswith("drawn_")}
    # Each contour follows its stroke within 5 cm, one contour per outline drawn.
    for name, strokes in DRAWN.items():
        pieces = contour_of(drawn[name], ARENA)
        assert len(pieces) == len(strokes), name
        for piece in pieces:
            d = min(distance_to_polygon(piece, s).max() for s in strokes)
            assert d < 0.05, (name, d)
    # The swarm forms what was drawn, and the trace replays bit for bit.
    assert_formed_after_drawing(run.out, drawn, ["drawn_1", "drawn_2"], "drawn_2", 0.8)
