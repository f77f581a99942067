"""RoadMap on the shipped networks, with lanes found by point + heading (never by id)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from recognizer.scenario import load_scenario
from recognizer.map.road_map import MapError, RoadMap, angle_diff

# heckstrasse, west arm, driving towards the junction: a straight 50 m road.
HECK_WEST_IN = (11.0, -8.25, -0.64)
# heckstrasse, north-east arm (minor road) towards the junction, and south-east arm (major road).
HECK_NE_IN = (66.3, -13.2, -2.80)
HECK_SE_IN = (86.2, -56.4, 2.50)
HECK_WEST_OUT = (30.0, -13.7, 2.50)     # leaving the junction towards the west
# roundabout centres [m] and ring radii [m] (measured on the networks, same frame)
RINGS = {"neuweiler": ((80.8, -46.8), 21.0), "rdb1": ((4.2, -1.8), 14.0)}


@pytest.fixture(scope="module")
def heck() -> RoadMap:
    return RoadMap.from_scenario(load_scenario("heckstrasse"))


def test_cached_per_path(heck):
    assert RoadMap.from_scenario(load_scenario("heckstrasse")) is heck


def test_bad_files(tmp_path):
    with pytest.raises(MapError, match="does not exist"):
        RoadMap.from_net(tmp_path / "missing.net.xml")
    bad = tmp_path / "bad.net.xml"
    bad.write_text("<net><edge id='a'")
    with pytest.raises(MapError, match="bad.net.xml"):
        RoadMap.from_net(bad)


def test_unknown_lane(heck):
    with pytest.raises(MapError, match="unknown lane id 'no-such-lane'"):
        heck.lane("no-such-lane")
    with pytest.raises(MapError, match="unknown lane"):
        heck.successors("no-such-lane")


def test_off_network_point(heck):
    assert heck.nearest_lanes([(500.0, 500.0)]) == [[]]
    with pytest.raises(MapError, match=r"off the network: nearest driving lane is \d+\.\d+ m away"):
        heck.locate(500.0, 500.0, 0.0)


def test_projection_on_straight_lane(heck):
    x, y, h = HECK_WEST_IN
    lane_id = heck.locate(x, y, h)
    lane = heck.lane(lane_id)
    assert lane.allows_cars and not lane.is_internal and lane.length > 30
    s, lat, hd = heck.project(lane_id, (x, y))
    assert abs(angle_diff(h, hd)) < 0.05
    assert abs(lat) < 2.0 and 5.0 < s < lane.length - 5.0
    # 5 m further along the road: s grows by 5 m, the lateral offset is unchanged
    s2, lat2, _ = heck.project(lane_id, (x + 5 * math.cos(hd), y + 5 * math.sin(hd)))
    assert s2 - s == pytest.approx(5.0, abs=0.05) and lat2 == pytest.approx(lat, abs=0.05)
    # a point 1 m to the left of the centreline has lateral +1, to the right -1
    cx, cy = heck.point_at(lane_id, s)
    left = (cx - math.sin(hd), cy + math.cos(hd))
    right = (cx + math.sin(hd), cy - math.cos(hd))
    assert heck.project(lane_id, left)[1] == pytest.approx(1.0, abs=0.02)
    assert heck.project(lane_id, right)[1] == pytest.approx(-1.0, abs=0.02)
    assert heck.heading_at(lane_id, s) == pytest.approx(hd, abs=1e-9)


def test_projecting_many_points_each_on_its_own_lane_gives_project_many_s_numbers(heck):
    rng = np.random.default_rng(0)
    lanes = [heck.lane_ids[i] for i in rng.integers(0, len(heck.lane_ids), 500)]
    xy = np.array([heck.point_at(lid, rng.uniform(0.0, heck.lane(lid).length)) for lid in lanes])
    xy += rng.normal(0.0, 2.0, xy.shape)  # off the centrelines, some beyond a lane's ends (clamped)
    s, lat = heck.project_each(lanes, xy)
    one = [heck.project_many(lid, xy[i:i + 1]) for i, lid in enumerate(lanes)]
    np.testing.assert_array_equal(s, [o[0][0] for o in one])  # the same numbers, not merely close
    np.testing.assert_array_equal(lat, [o[1][0] for o in one])
    assert heck.project_each([], np.zeros((0, 2)))[0].shape == (0,)
    with pytest.raises(MapError, match="unknown lane 'nope'"):
        heck.project_each([lanes[0], "nope"], xy[:2])
    with pytest.raises(MapError, match="2 lanes for 3 points"):
        heck.project_each(lanes[:2], xy[:3])


def test_point_at_clamps_and_roundtrips(heck):
    lane_id = heck.locate(*HECK_WEST_IN)
    lane = heck.lane(lane_id)
    assert heck.point_at(lane_id, -10.0) == pytest.approx(tuple(lane.shape[0]))
    assert heck.point_at(lane_id, lane.length + 10.0) == pytest.approx(tuple(lane.shape[-1]))
    for s in (0.0, 3.3, lane.length / 2, lane.length):
        assert heck.project(lane_id, heck.point_at(lane_id, s))[0] == pytest.approx(s, abs=1e-6)


def test_heading_filter_picks_direction(heck):
    x, y, h = HECK_WEST_IN
    forward = heck.nearest_lanes([(x, y)], [h], max_dist=6.0)[0]
    backward = heck.nearest_lanes([(x, y)], [h + math.pi], max_dist=6.0)[0]
    assert forward and not set(forward) & set(backward)
    for lid in forward:
        assert abs(angle_diff(h, heck.project(lid, (x, y))[2])) <= math.pi / 4
    # without heading, every lane within range, nearest first
    both = heck.nearest_lanes([(x, y)], None, max_dist=6.0)[0]
    d = [abs(heck.project(lid, (x, y))[1]) for lid in both]
    assert set(forward) <= set(both) and d == sorted(d)


def test_nearest_lanes_vectorised_matches_single(heck):
    rng = np.random.default_rng(3)
    lo, hi = np.array(heck.bounds[:2]), np.array(heck.bounds[2:])
    xy = rng.uniform(lo, hi, (60, 2))
    hd = rng.uniform(-math.pi, math.pi, 60)
    batch = heck.nearest_lanes(xy, hd)
    assert batch == [heck.nearest_lanes(xy[i:i + 1], hd[i:i + 1])[0] for i in range(60)]
    assert any(batch)


def test_successors_predecessors_consistent(heck):
    for lid in heck.lane_ids:
        for s in heck.successors(lid):
            assert lid in heck.predecessors(s)
    entry = heck.locate(*HECK_WEST_IN)
    nxt = heck.successors(entry)
    assert nxt and all(heck.lane(n).is_internal for n in nxt)


def test_neighbours_lie_left_and_right():
    for name in ("heckstrasse", "neuweiler"):
        m = RoadMap.from_scenario(load_scenario(name))
        seen = 0
        for lid in m.lane_ids:
            left = m.left_neighbour(lid)
            if left is None:
                continue
            seen += 1
            assert m.right_neighbour(left) == lid
            mid = m.point_at(left, m.lane(left).length / 2)
            assert m.project(lid, mid)[1] > 0.5
            assert m.lane(left).section == m.lane(lid).section
        assert seen


def _connection(m: RoadMap, entry, exit_pose):
    entry_lane = m.locate(*entry)
    exit_lane = m.locate(*exit_pose)
    conns = [c for c in m.connections(entry_lane) if c.to_lane == exit_lane]
    assert len(conns) == 1, (entry, exit_pose)
    return entry_lane, conns[0]


def test_right_of_way_heckstrasse(heck):
    # from the SE (major road) straight on to the west vs. from the NE (minor road) turning right
    se_lane, major = _connection(heck, HECK_SE_IN, HECK_WEST_OUT)
    ne_lane, minor = _connection(heck, HECK_NE_IN, HECK_WEST_OUT)
    assert heck.link_state(se_lane, major.via[0]) == "M"
    assert heck.link_state(ne_lane, minor.via[0]) in ("m", "s", "w")
    assert heck.has_priority_over(major.via[0], minor.via[0])
    assert not heck.has_priority_over(minor.via[0], major.via[0])
    assert heck.is_minor(minor.via[0]) and not heck.is_minor(major.via[0])
    with pytest.raises(MapError, match="not connected"):
        heck.link_state(se_lane, ne_lane)


@pytest.mark.parametrize("name", sorted(RINGS))
def test_roundabout_membership(name):
    m = RoadMap.from_scenario(load_scenario(name))
    (cx, cy), r = RINGS[name]
    for a in np.linspace(0, 2 * math.pi, 8, endpoint=False):
        p = (cx + r * math.cos(a), cy + r * math.sin(a))
        lanes = m.nearest_lanes([p], [a + math.pi / 2])[0]     # counter-clockwise ring
        assert lanes and all(m.in_roundabout(lid) for lid in lanes), (name, p)
    exits = m.roundabout_exits()
    for c in exits:
        assert not m.in_roundabout(c.to_lane) and m.in_roundabout(c.via[0] if c.via else c.from_lane)
    # every scenario goal (all exits of the ring) lies at the start of an exit road: within 3.5 m of an
    # exit lane's start, or on the first metres of the road (rdb1: the ring's junction leaves 0.2 m of
    # its exit lane e32 before the next junction, and the goal lies on that junction's lane)
    starts = np.array([m.lane(c.to_lane).shape[0] for c in exits])
    for g in load_scenario(name).goals:
        near = np.hypot(*(starts - (g.x, g.y)).T).min() < 3.5
        on_road = False
        for c in exits:
            lane_id, before = c.to_lane, 0.0
            while not on_road and before < 8.0:
                s, lat, _ = m.project(lane_id, (g.x, g.y))
                on_road = abs(lat) < m.lane(lane_id).width / 2 and 0.0 < s < m.lane(lane_id).length \
                    and before + s < 8.0
                before += m.lane(lane_id).length
                nxt = m.successors(lane_id)
                if len(nxt) != 1:
                    break
                lane_id = nxt[0]
        assert near or on_road, (name, g)


def test_roads_far_from_rings_are_not_roundabout():
    m = RoadMap.from_scenario(load_scenario("neuweiler"))
    (cx, cy), r = RINGS["neuweiler"]
    far = [lid for lid in m.lane_ids
           if np.hypot(*(m.lane(lid).shape - (cx, cy)).T).min() > r + 15]
    assert far and not any(m.in_roundabout(lid) for lid in far)
    assert not any(RoadMap.from_scenario(load_scenario("heckstrasse")).in_roundabout(lid)
                   for lid in RoadMap.from_scenario(load_scenario("heckstrasse")).lane_ids)


@pytest.mark.parametrize("name", ["heckstrasse", "bendplatz", "neuweiler"])
def test_reachable_pairs_are_connected(name):
    sc = load_scenario(name)
    m = RoadMap.from_scenario(sc)
    for pair in sc.reachable_pairs:
        starts = m.nearest_lanes([pair.start], None, max_dist=3.5)[0]
        goals = set(m.nearest_lanes([pair.goal], None, max_dist=3.5)[0])
        assert starts and goals, pair
        connected = any(m.shortest_path(s, g) for s in starts for g in goals)
        edges = {m.lane(s).edge for s in starts}, {m.lane(g).edge for g in goals}
        if name == "heckstrasse" and any(a.rstrip("r") == b.rstrip("r") and a != b for a in edges[0] for b in edges[1]):
            assert not connected, pair  # the u-turn on the south-east arm: the reference has no u-turn lane
        else:
            assert connected, pair


def test_shortest_path_goes_through_junction(heck):
    entry = heck.locate(*HECK_SE_IN)
    goal = heck.locate(*HECK_WEST_OUT)
    path = heck.shortest_path(entry, goal)
    assert path[0] == entry and path[-1] == goal
    assert any(heck.lane(p).is_internal for p in path[1:-1])
    for a, b in zip(path, path[1:]):
        assert b in heck.successors(a) or b in (heck.left_neighbour(a), heck.right_neighbour(a))
