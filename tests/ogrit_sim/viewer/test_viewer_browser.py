"""The page in a real browser: the system Chromium driven by Playwright, the file opened from disk.

A page of the hand-made Heckstrasse recording (no SUMO) with one model: it opens with no console
error, moving the slider moves the vehicles (the map's pixels differ), clicking a vehicle fills the
posterior panel, the URL fragment keeps the time and selection (a second page opened at that
address shows the same), and the screenshot of the docs (``docs/img/viewer.png``) is saved.
Skips, saying why, where Chromium or Playwright is absent.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

import viewer_data

CHROMIUM = "/usr/bin/chromium"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
DOCS_SHOT = Path(__file__).resolve().parents[3] / "docs" / "img" / "viewer.png"


def _chromium() -> str:
    path = CHROMIUM if Path(CHROMIUM).exists() else shutil.which("chromium")
    if not path:
        pytest.skip("Chromium is not installed (Debian: apt-get install -y chromium)")
    return path


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    exe = _chromium()
    sync = pytest.importorskip("playwright.sync_api", reason="Playwright for Python is not installed "
                                                              "(pip install -e '.[test]')")
    profile = tmp_path_factory.mktemp("chromium-profile")
    with sync.sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(str(profile), executable_path=exe, args=FLAGS, headless=True,
                                                   viewport={"width": 1400, "height": 860})
        try:
            yield ctx
        finally:
            ctx.close()


N_FRAMES: dict[str, int] = {}  # frames of the hand-made recording (the page has every one)


@pytest.fixture(scope="module")
def page_file(tmp_path_factory):
    from ogrit_sim.viewer import recognize, write_view
    from recognizer.map import RoadMap
    from recognizer.scenario import load_scenario

    tmp = tmp_path_factory.mktemp("view")
    _, frames = viewer_data.write_heck_recording(tmp / "rec")
    N_FRAMES["page"] = len(frames)
    sc = load_scenario("heckstrasse")
    m = RoadMap.from_scenario(sc)
    from recognizer.models import load_model

    model = load_model(viewer_data.write_model(tmp / "ogrit.json"))
    trace = recognize(frames, sc, m, {"ogrit": model}, egos=["2", "4"], period=5)  # two egos: the menu switches
    return write_view(tmp / "view.html", trace, m, title="heckstrasse: hand-made recording",
                      source={"source": "recording", "recording": "hand-made 01"})


def _open(browser, url: str):
    page = browser.new_page()
    errors: list[str] = []
    page.on("console", lambda msg: errors.append(msg.text) if msg.type == "error" else None)
    page.on("pageerror", lambda exc: errors.append(str(exc)))
    page.goto(url)
    page.wait_for_function("document.body.dataset.ready === '1'", timeout=15_000)
    page.wait_for_timeout(100)
    return page, errors


def _map_pixels(page) -> bytes:
    return page.locator("#map").screenshot()


def test_page_scrub_select_and_share(browser, page_file):
    page, errors = _open(browser, page_file.as_uri())
    assert page.evaluate("ogritViewer.nFrames") == N_FRAMES["page"]
    before = _map_pixels(page)
    page.locator("#slider").fill("200")  # the slider, as a user drags it
    page.wait_for_timeout(150)
    assert page.evaluate("ogritViewer.frame") == 200
    after = _map_pixels(page)
    assert before != after, "moving the slider did not move the vehicles"
    page.locator("#slider").fill("70")  # 2.8 s: car "3" approaches the junction, seen by the ego
    page.wait_for_timeout(150)
    # click car "3" where the page draws it
    pos = page.evaluate("ogritViewer.screenPosition('3')")
    assert pos is not None
    box = page.locator("#map").bounding_box()
    page.mouse.click(box["x"] + pos[0], box["y"] + pos[1])
    page.wait_for_timeout(150)
    assert page.evaluate("ogritViewer.vehicles[ogritViewer.selected]") == "3"
    info = page.locator("#info").inner_text()
    assert "3" in info and ("visible to the ego" in info or "hidden from the ego" in info or "the ego" in info)
    page.locator("#ego").select_option(label="2")  # the ego whose view is shown (the car on the map longest)
    page.wait_for_timeout(150)
    assert page.evaluate("ogritViewer.vehicles[ogritViewer.ego]") == "2"
    charts = page.locator("#charts canvas.posterior")
    assert charts.count() == 1, page.locator("#charts").inner_text()
    legend = page.locator("#charts .chart-legend").inner_text()
    probs = [float(w) for w in re.findall(r"\b[01]\.\d\d\b", legend)]
    assert probs and abs(sum(probs) - 1.0) < 0.02, legend  # the posterior at the marker, over the car's goals
    page.wait_for_timeout(700)  # the address is written a moment after the last change
    url = page.url
    assert "t=" in url and "sel=3" in url
    DOCS_SHOT.parent.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(DOCS_SHOT))
    # the address reproduces the view
    other, errors2 = _open(browser, url)
    assert other.evaluate("ogritViewer.frame") == 70
    assert other.evaluate("ogritViewer.vehicles[ogritViewer.selected]") == "3"
    assert other.evaluate("ogritViewer.vehicles[ogritViewer.ego]") == page.evaluate(
        "ogritViewer.vehicles[ogritViewer.ego]")
    # keys step frames; play advances time
    other.locator("#map").focus()
    other.keyboard.press("ArrowRight")
    assert other.evaluate("ogritViewer.frame") == 71
    other.keyboard.press("Space")
    other.wait_for_timeout(400)
    other.keyboard.press("Space")
    assert other.evaluate("ogritViewer.frame") > 71
    assert not errors and not errors2, errors + errors2
    page.close()
    other.close()
