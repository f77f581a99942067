"""Goal generation on the shipped networks: goal sets and goal types from every entry.

Vehicles are placed by points and headings found from the network (entry lanes = driving
lanes nothing leads into, except a map-edge turnaround); no lane ids are hard-coded.
"""

from __future__ import annotations

import dataclasses
import math

import pytest

from recognizer.scenario import ScenarioGoal, load_scenario
from recognizer.goals.generation import (MATCH_ALONG, direction, generate_goals, match_scenario_goal,
                              roundabout_exit_number, search_lane)
from recognizer.map.road_map import MapError, RoadMap

# heckstrasse poses (x, y, heading [rad]): the west and south-east arms are the major road.
HECK_WEST_IN = (11.0, -8.25, -0.64)
HECK_NE_IN = (66.3, -13.2, -2.80)
HECK_SE_IN = (86.2, -56.4, 2.50)
HECK_WEST_OUT = (20.0, -6.2, 2.50)


def entry_poses(m: RoadMap) -> list[tuple[float, float, float]]:
    """A pose 1 m into every driving lane with no predecessor other than a map-edge turnaround."""
    poses = []
    for lid in m.lane_ids:
        lane = m.lane(lid)
        if lane.is_internal or not lane.allows_cars or lane.length < 2.0:
            continue
        if all(m.is_dead_end_turn(p) for p in m.predecessors(lid)):
            x, y = m.point_at(lid, 1.0)
            poses.append((x, y, m.heading_at(lid, 1.0)))
    return poses


def _goals(name: str, pose):
    sc = load_scenario(name)
    return generate_goals(RoadMap.from_scenario(sc), *pose, scenario=sc)


def _by_scenario_goal(goals) -> dict[int, str]:
    out = {}
    for g in goals:
        if g.scenario_goal is not None:
            assert g.scenario_goal not in out, "a scenario goal matched by two generated goals"
            out[g.scenario_goal] = g.type
    return out


def test_direction_thresholds():
    assert direction(0.0) == direction(math.pi / 8) == direction(-math.pi / 8) == "straight"
    assert direction(math.pi / 2) == "left" and direction(-math.pi / 2) == "right"
    assert direction(math.pi) == direction(-0.95 * math.pi) == "u-turn"


@pytest.mark.parametrize("pose, expected", [
    (HECK_SE_IN, {0: "straight-on", 2: "exit-right"}),      # major road: on, or off to the minor road
    (HECK_WEST_IN, {1: "straight-on", 2: "exit-left"}),
    (HECK_NE_IN, {0: "enter-right", 1: "enter-left"}),      # minor road: entering the major road
])
def test_heckstrasse_goal_types(pose, expected):
    goals = _goals("heckstrasse", pose)
    assert _by_scenario_goal(goals) == expected
    assert "u-turn" not in {g.type for g in goals}  # the reference junction has no u-turn lane


def test_heckstrasse_no_uturn_goal_from_any_entry():
    sc = load_scenario("heckstrasse")
    m = RoadMap.from_scenario(sc)
    for pose in entry_poses(m):
        assert all(g.type != "u-turn" for g in generate_goals(m, *pose, scenario=sc)), pose


# frankenburg: its goals 0 and 2 lie 2.4 m from every lane of the reference map itself
@pytest.mark.parametrize("name", ["heckstrasse", "bendplatz", "neuweiler", "rdb1", "rdb2", "rdb3", "rdb4",
                                  "rdb5", "rdb6", "rdb7"])
def test_goal_points_within_threshold_of_scenario_goals(name):
    """The goal point (what the features and ``goals --json`` use) lies within the scenario's
    goal_threshold of the scenario goal it matches, on the last lane of the goal's lane path."""
    sc = load_scenario(name)
    m = RoadMap.from_scenario(sc)
    for pose in entry_poses(m):
        for g in generate_goals(m, *pose, scenario=sc):
            if g.scenario_goal is None:
                continue
            sg = sc.goals[g.scenario_goal]
            assert math.hypot(g.x - sg.x, g.y - sg.y) <= sc.goal_threshold, (name, pose, g.scenario_goal, g.point)
            _, lat, _ = m.project(g.lane_path[-1], g.point)
            assert abs(lat) < 0.05


def test_rdb5_from_the_south_four_goals_at_the_scenario_goals():
    sc = load_scenario("rdb5")
    m = RoadMap.from_scenario(sc)
    south = min(entry_poses(m), key=lambda p: p[1] if abs(p[0]) < 60 else math.inf)  # (42.6, -94.1)
    goals = [g for g in generate_goals(m, *south, scenario=sc) if g.type == "exit-roundabout"]
    assert sorted(g.scenario_goal for g in goals) == [0, 1, 2, 3]
    for g in goals:
        sg = sc.goals[g.scenario_goal]
        assert math.hypot(g.x - sg.x, g.y - sg.y) <= sc.goal_threshold
        # the exit lane is part of the path: the path ends at the goal point
        assert g.lane_path[-1] == g.exit_lane
        assert g.path_length == pytest.approx(sum(m.lane(lid).length for lid in g.lane_path[:-1]
                                                  if lid not in _changed_from(m, g.lane_path))
                                              - m.project(g.lane_path[0], south[:2])[0]
                                              + m.project(g.exit_lane, g.point)[0], abs=0.5)


def _changed_from(m: RoadMap, path) -> set[str]:
    """Lanes of ``path`` left by a lane change (they add no length)."""
    return {a for a, b in zip(path, path[1:]) if b in (m.left_neighbour(a), m.right_neighbour(a))}


def test_bendplatz_minor_road_entries_cross_and_enter():
    sc = load_scenario("bendplatz")
    m = RoadMap.from_scenario(sc)
    seen = {}
    for pose in entry_poses(m):
        got = _by_scenario_goal(generate_goals(m, *pose, scenario=sc))
        if len(got) == 3:
            seen[tuple(sorted(got.values()))] = got
    # from each of the minor roads: enter-left, enter-right and cross-road
    assert ("cross-road", "enter-left", "enter-right") in seen
    # from each of the major roads: exit-left, exit-right, straight-on
    assert ("exit-left", "exit-right", "straight-on") in seen


# rdb7: its goal 2 lies 6.1 m from every lane (of the reference map too), so it is never generated
@pytest.mark.parametrize("name", ["heckstrasse", "bendplatz", "frankenburg", "neuweiler",
                                  "rdb1", "rdb2", "rdb3", "rdb4", "rdb5", "rdb6"])
def test_types_from_every_entry_are_scenario_types(name):
    sc = load_scenario(name)
    m = RoadMap.from_scenario(sc)
    if name == "frankenburg" and "right_before_left" not in {m.junction_type(c.junction) for c in m.connections()}:
        pytest.xfail("frankenburg's goal types are right-before-left; this network has a priority junction")
    matched = set()
    poses = entry_poses(m)
    assert poses
    for pose in poses:
        for g in generate_goals(m, *pose, scenario=sc):
            if g.scenario_goal is not None:
                matched.add(g.scenario_goal)
                assert g.type in sc.goals[g.scenario_goal].types, (name, pose, g)
    assert matched == set(range(len(sc.goals))), f"{name}: scenario goals never generated"


@pytest.mark.parametrize("name", ["neuweiler", "rdb1", "rdb2", "rdb3", "rdb4", "rdb5", "rdb6"])
def test_roundabout_entries_reach_every_exit_in_order(name):
    sc = load_scenario(name)
    m = RoadMap.from_scenario(sc)
    n_entries = 0
    for pose in entry_poses(m):
        exits = [g for g in generate_goals(m, *pose, scenario=sc) if g.type == "exit-roundabout"]
        if not exits:
            continue
        n_entries += 1
        assert sorted(g.scenario_goal for g in exits) == list(range(len(sc.goals)))
        by_length = sorted(exits, key=lambda g: g.path_length)
        assert [g.exit_number for g in by_length] == list(range(1, len(exits) + 1))
        for g in exits:
            assert roundabout_exit_number(m, *pose, g) == g.exit_number
    assert n_entries >= 2


def test_exit_number_is_zero_when_first_seen_in_the_ring():
    m = RoadMap.from_scenario(load_scenario("neuweiler"))
    (cx, cy), r = (80.8, -46.8), 21.0
    pose = (cx + r, cy, math.pi / 2)                      # on the ring, driving counter-clockwise
    goals = generate_goals(m, *pose)
    exits = [g for g in goals if g.type == "exit-roundabout"]
    assert exits and all(g.exit_number == 0 for g in exits)
    assert all(roundabout_exit_number(m, *pose, g) == 0 for g in exits)


def test_off_network_raises():
    m = RoadMap.from_scenario(load_scenario("heckstrasse"))
    with pytest.raises(MapError, match="off the network"):
        generate_goals(m, 500.0, 500.0, 0.0)
    with pytest.raises(MapError, match="off the network"):      # on a road, but driving sideways
        generate_goals(m, HECK_WEST_IN[0], HECK_WEST_IN[1], HECK_WEST_IN[2] + math.pi / 2)


def test_lane_path_and_path_length():
    sc = load_scenario("heckstrasse")
    m = RoadMap.from_scenario(sc)
    x, y, h = HECK_SE_IN
    goals = generate_goals(m, x, y, h, scenario=sc)
    start = m.locate(x, y, h)
    for g in goals:
        assert g.lane_path[0] == start
        for a, b in zip(g.lane_path, g.lane_path[1:]):
            assert b in m.successors(a) or b in (m.left_neighbour(a), m.right_neighbour(a))
        assert g.exit_lane in m.successors(g.lane_path[-1])  # heckstrasse: the lane end is the goal
        assert (g.x, g.y) == pytest.approx(tuple(m.lane(g.exit_lane).shape[0]))
        assert all(m.lane(j).is_internal for j in g.junction_lanes) and g.junction_lanes
    # 10 m closer along the lane, every path is 10 m shorter
    ahead = generate_goals(m, x + 10 * math.cos(h), y + 10 * math.sin(h), h, scenario=sc)
    before = {g.scenario_goal: g.path_length for g in goals}
    for g in ahead:
        assert before[g.scenario_goal] - g.path_length == pytest.approx(10.0, abs=0.3)


def test_inside_junction_only_the_current_move():
    sc = load_scenario("heckstrasse")
    m = RoadMap.from_scenario(sc)
    straight = next(g for g in generate_goals(m, *HECK_SE_IN, scenario=sc) if g.scenario_goal == 0)
    internal = straight.junction_lanes[0]
    s = m.lane(internal).length / 2
    x, y = m.point_at(internal, s)
    goals = generate_goals(m, x, y, m.heading_at(internal, s), scenario=sc)
    assert 0 in {g.scenario_goal for g in goals}
    g0 = next(g for g in goals if g.scenario_goal == 0)
    assert g0.type == "straight-on" and g0.path_length < straight.path_length


def test_past_the_junction_dead_end_goal():
    m = RoadMap.from_scenario(load_scenario("heckstrasse"))
    goals = generate_goals(m, *HECK_WEST_OUT)
    assert [g.type for g in goals] == ["straight-on"]
    lane = m.lane(goals[0].lane_path[-1])
    assert (goals[0].x, goals[0].y) == pytest.approx(tuple(lane.shape[-1]))
    assert goals[0].exit_lane is None and goals[0].junction_lanes == ()


def test_goals_of_parallel_lanes_are_merged():
    m = RoadMap.from_scenario(load_scenario("bendplatz"))
    sc = load_scenario("bendplatz")
    for pose in entry_poses(m):
        goals = generate_goals(m, *pose, scenario=sc)
        for i, a in enumerate(goals):
            for b in goals[i + 1:]:
                assert math.hypot(a.x - b.x, a.y - b.y) >= 3.5


def test_search_is_cached_per_lane():
    m = RoadMap.from_scenario(load_scenario("heckstrasse"))
    lane = m.locate(*HECK_SE_IN)
    assert search_lane(m, lane) is search_lane(m, lane)


def test_scenario_goal_matching_rule():
    sc = load_scenario("heckstrasse")
    m = RoadMap.from_scenario(sc)
    g = next(g for g in generate_goals(m, *HECK_SE_IN, scenario=sc) if g.scenario_goal == 0)
    exit_lane = g.exit_lane
    hd = m.heading_at(exit_lane, 0.0)

    def with_goal(x, y):
        return dataclasses.replace(sc, goals=(ScenarioGoal(x, y, ("straight-on",)),))

    for s, lat, expect in [(0.0, 0.0, 0), (MATCH_ALONG - 1, 0.0, 0), (MATCH_ALONG + 5, 0.0, None),
                           (5.0, 1.0, 0), (5.0, 6.0, None)]:
        px, py = m.point_at(exit_lane, s)
        px, py = px - lat * math.sin(hd), py + lat * math.cos(hd)
        assert match_scenario_goal(m, g, with_goal(px, py)) == expect, (s, lat)
    # near the goal point but off the exit lane: within goal_threshold + slack
    assert match_scenario_goal(m, g, with_goal(g.x - 2.0 * math.cos(hd), g.y - 2.0 * math.sin(hd))) == 0


def test_goals_json_prints_the_goal_point(capsys):
    """``ogrit-sim goals rdb5 --json`` from the south entry: four goals at the scenario goals."""
    import argparse
    import json

    from ogrit_sim.commands.maps import _goals as goals_cmd

    sc = load_scenario("rdb5")
    m = RoadMap.from_scenario(sc)
    x, y, h = min(entry_poses(m), key=lambda p: p[1] if abs(p[0]) < 60 else math.inf)
    args = argparse.Namespace(scenario="rdb5", x=x, y=y, heading_deg=math.degrees(h), max_depth=None, json=True)
    assert goals_cmd(args) == 0
    rows = json.loads(capsys.readouterr().out)
    assert sorted(r["scenario_goal"] for r in rows) == [0, 1, 2, 3]
    feats = {g.scenario_goal: g.point for g in generate_goals(m, x, y, h, scenario=sc)}
    for r in rows:
        sg = sc.goals[r["scenario_goal"]]
        assert math.hypot(r["x"] - sg.x, r["y"] - sg.y) <= sc.goal_threshold
        assert (r["x"], r["y"]) == pytest.approx(feats[r["scenario_goal"]], abs=1e-3)
