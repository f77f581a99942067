"""``ogrit-sim map`` and ``ogrit-sim goals`` (the goals JSON is a contract other tools use)."""

from __future__ import annotations

import json
import math

import pytest
import shapely

from ogrit_sim.cli import main
from recognizer.map.road_map import RoadMap
from recognizer.scenario import load_scenario
from recognizer.plotting import lane_polygons

HECK_SE_IN = (86.2, -56.4, 2.50)  # heckstrasse, south-east arm towards the junction


def test_goals_json(capsys):
    x, y, h = HECK_SE_IN
    assert main(["goals", "heckstrasse", "--x", str(x), "--y", str(y), "--heading-deg", str(math.degrees(h)),
                 "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert {r["scenario_goal"] for r in rows} >= {0, 2}
    for r in rows:
        assert set(r) >= {"x", "y", "type", "lane_path", "scenario_goal", "path_length"}
        assert r["lane_path"] and r["path_length"] > 0
    straight = next(r for r in rows if r["scenario_goal"] == 0)
    assert straight["type"] == "straight-on"
    assert math.hypot(straight["x"] - 35.34, straight["y"] + 17.6) < 3.5


def test_goals_table(capsys):
    x, y, h = HECK_SE_IN
    assert main(["goals", "heckstrasse", "--x", str(x), "--y", str(y), "--heading-deg", str(math.degrees(h))]) == 0
    out = capsys.readouterr().out
    assert "exit-right" in out and "straight-on" in out


def test_goals_off_network_exit_2(capsys):
    assert main(["goals", "heckstrasse", "--x", "500", "--y", "500", "--heading-deg", "0"]) == 2
    err = capsys.readouterr().err
    assert "off the network" in err and "m away" in err


def test_map_png(tmp_path):
    out = tmp_path / "heck.png"
    assert main(["map", "heckstrasse", "--out", str(out), "--dpi", "40"]) == 0
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000
    assert [p.name for p in tmp_path.iterdir()] == ["heck.png"]   # no temporary file left


def test_map_missing_folder_exit_2(tmp_path, capsys):
    assert main(["map", "heckstrasse", "--out", str(tmp_path / "no" / "x.png")]) == 2
    assert "does not exist" in capsys.readouterr().err


def test_lane_polygon_area_is_length_times_width():
    m = RoadMap.from_scenario(load_scenario("heckstrasse"))
    lid = m.locate(*HECK_SE_IN)
    lane = m.lane(lid)
    (poly,) = lane_polygons(m, [lid])
    assert shapely.Polygon(poly).area == pytest.approx(lane.length * lane.width, rel=0.02)
