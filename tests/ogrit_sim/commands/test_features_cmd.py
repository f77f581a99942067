"""``ogrit-sim features``: the features of a vehicle at a pose, per generated goal, as JSON."""

from __future__ import annotations

import json
import math

import pytest

from ogrit_sim.cli import main
from recognizer.map.road_map import RoadMap
from recognizer.scenario import load_scenario
from recognizer.schema import BASE_FEATURES, INDICATOR_FEATURES


@pytest.fixture(scope="module")
def heck_map():
    return RoadMap.from_scenario(load_scenario("heckstrasse"))


def pose(m, lane, s, speed):
    x, y = m.point_at(lane, s)
    return f"{x},{y},{math.degrees(m.heading_at(lane, s))},{speed}"


def run_json(capsys, *args) -> list[dict]:
    assert main(["features", "heckstrasse", *args, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_one_entry_per_generated_goal_with_every_feature(capsys, heck_map):
    target = pose(heck_map, "e2_0", 20.0, 8.0)
    front = pose(heck_map, "e2_0", 35.0, 5.0)   # 15 m ahead on the same lane
    rows = run_json(capsys, "--vehicle", target, "--vehicle", front)
    x, y, h, _ = (float(v) for v in target.split(","))
    assert main(["goals", "heckstrasse", "--x", str(x), "--y", str(y), "--heading-deg", str(h), "--json"]) == 0
    goals = json.loads(capsys.readouterr().out)
    assert [(r["goal"]["type"], r["goal"]["x"], r["goal"]["y"]) for r in rows] == \
        [(g["type"], g["x"], g["y"]) for g in goals]
    for r in rows:
        assert set(r) == {"goal", "features", "indicators"} and set(r["goal"]) == {"x", "y", "type"}
        assert list(r["features"]) == list(BASE_FEATURES) and list(r["indicators"]) == list(INDICATOR_FEATURES)
        f = r["features"]
        assert f["speed"] == 8.0 and f["acceleration"] == 0.0 and f["heading_change_1s"] == 0.0
        assert f["vehicle_in_front_dist"] == pytest.approx(15.0, abs=1e-6) and f["vehicle_in_front_speed"] == 5.0
        assert not any(r["indicators"].values())   # no --ego: a view that misses nothing
    by_type = {r["goal"]["type"]: r["features"] for r in rows}
    assert by_type["exit-right"]["junction_heading_change"] == pytest.approx(-2.157, abs=2e-3)
    rest = heck_map.lane("e2_0").length - 20.0  # of the approach lane (the network may extend it)
    assert by_type["exit-right"]["path_to_goal_length"] == pytest.approx(rest + heck_map.lane(":j3_2_0").length,
                                                                         abs=0.05)


def test_indicators_from_the_egos_view(capsys, heck_map):
    target = pose(heck_map, "e2_0", 20.0, 8.0)
    behind = pose(heck_map, "e2_0", 12.0, 8.0)   # the ego follows 8 m behind: the target hides the road ahead
    rows = run_json(capsys, "--vehicle", target, "--vehicle", behind, "--ego", "1")
    assert all(r["indicators"]["vehicle_in_front_missing"] for r in rows)
    assert not any(r["indicators"]["target_1s_occluded"] for r in rows)   # seen for 1 s
    rows_clear = run_json(capsys, "--vehicle", target, "--vehicle", behind)
    assert not any(r["indicators"]["vehicle_in_front_missing"] for r in rows_clear)
    # the base features do not depend on the view
    assert [r["features"] for r in rows] == [r["features"] for r in rows_clear]


def test_bad_input_gives_one_line_errors(capsys, heck_map):
    assert main(["features", "heckstrasse", "--vehicle", "500,500,0,1"]) == 2
    assert "off the network" in capsys.readouterr().err
    target = pose(heck_map, "e2_0", 20.0, 8.0)
    assert main(["features", "heckstrasse", "--vehicle", target, "--ego", "3"]) == 2
    assert "--ego 3" in capsys.readouterr().err
    assert main(["features", "nowhere", "--vehicle", target]) == 2
    assert "unknown scenario" in capsys.readouterr().err
    assert main(["features", "heckstrasse", "--vehicle", "1,2,3"]) == 2  # a usage error: one line, exit 2
    err = capsys.readouterr().err
    assert "X,Y,HEADING_DEG,SPEED" in err and len(err.strip().splitlines()) == 1


def test_a_vehicle_whose_first_number_is_negative_works_as_typed(capsys):
    """``--vehicle -7.9,5.6,-45,5`` (argparse used to take the value for an option): the same rows as
    ``--vehicle=-7.9,5.6,-45,5``."""
    m = RoadMap.from_scenario(load_scenario("heckstrasse"))
    lane = next(i for i in m.lane_ids if m.lane(i).allows_cars and not m.lane(i).is_internal
                and min(m.lane(i).shape[:, 0]) < 0)
    x, y = m.point_at(lane, 0.5)
    text = f"{x - 0.0:.2f},{y:.2f},{math.degrees(m.heading_at(lane, 0.5)):.1f},5"
    assert text.startswith("-")
    spaced = run_json(capsys, "--vehicle", text)
    joined = run_json(capsys, f"--vehicle={text}")
    assert spaced == joined and spaced
