"""Ego policies: the one yield rule on hand-made scenes at Bendplatz (no SUMO), the phantom tracker,
the go profile and the policy names."""

import math

import numpy as np
import pytest

from recognizer.map.road_map import RoadMap
from recognizer.scenario import load_scenario


@pytest.fixture(scope="module")
def bend():
    from ogrit_sim.env.scene import JunctionGeometry

    sc = load_scenario("bendplatz")
    return sc, JunctionGeometry(RoadMap.from_scenario(sc))


def _via(geo, from_lane, to_edge):
    return geo.connection_to(from_lane, to_edge).via


def _target(geo, vid, lane, s, speed, route, visible=True):
    from ogrit_sim.env.scene import Target

    m = geo.map
    x, y = m.point_at(lane, s)
    t = Target(vid, x, y, m.heading_at(lane, s), speed, lane, visible, 4.5, s + 2.25)
    t.true_path = geo.route_path(lane, route, "j0")
    return t


def _scene(sc, geo, targets, *, speed=8.0, stop=20.0, via=None):
    from ogrit_sim.env.scene import Scene

    via = via or _via(geo, "e1_0", "e3r")  # default: the minor road straight across (case a)
    return Scene(time=0.0, ego_speed=speed, ego_via=via, stop_distance=stop, cleared=False, speed_limit=13.89,
                 junction_speed=min(geo.map.lane(v).speed for v in via), targets=targets, geometry=geo,
                 road_map=geo.map, scenario=sc, junction="j0", privileged=True)


def test_conflicts_come_from_sumos_foe_matrix(bend):
    sc, geo = bend
    straight = _via(geo, "e1_0", "e3r")
    assert geo.conflicts(straight, _via(geo, "e0_0", "e2r"))  # crosses the major road's straight
    assert geo.conflicts(straight, _via(geo, "e2_0", "e0r"))  # both directions
    assert not geo.conflicts(straight, _via(geo, "e0_0", "e1r"))  # the major road turning into the ego's road
    assert not geo.conflicts(straight, _via(geo, "e1_0", "e2r"))  # same road: following, not conflicting
    assert geo.conflicts(_via(geo, "e1_0", "e2r"), _via(geo, "e0_0", "e2r"))  # a right turn merges
    assert not geo.conflicts((), straight)
    s_e, s_t = geo.conflict_point(straight, _via(geo, "e0_0", "e2r"))
    assert 0 < s_e < sum(geo.map.lane(v).length for v in straight) and s_t > 0


def test_the_yield_rule_uses_both_arrival_windows(bend):
    from ogrit_sim.env.policies import parse_policy

    sc, geo = bend
    oracle, blind, naive = parse_policy("oracle"), parse_policy("blind"), parse_policy("naive")
    lane_len = geo.map.lane("e0_0").length
    near = _target(geo, "7", "e0_0", lane_len - 25.0, 13.0, ("e0", "e2r"))  # ~2 s from the conflict point
    scene = _scene(sc, geo, [near])
    assert oracle.stop_point(scene) == pytest.approx(20.0)  # stops at the line
    assert naive.yields(scene)  # visible and going straight: naive sees it too
    assert not blind.yields(scene)
    far = _target(geo, "8", "e0_0", lane_len - 140.0, 13.0, ("e0", "e2r"))  # > 10 s away: go
    assert not oracle.yields(_scene(sc, geo, [far]))
    turning = _target(geo, "9", "e0_0", lane_len - 25.0, 13.0, ("e0", "e1r"))  # turns into the ego's road
    assert not oracle.yields(_scene(sc, geo, [turning]))
    assert naive.yields(_scene(sc, geo, [turning]))  # naive assumes it goes straight: a false yield
    hidden = _target(geo, "7", "e0_0", lane_len - 25.0, 13.0, ("e0", "e2r"), visible=False)
    assert oracle.yields(_scene(sc, geo, [hidden])) and not parse_policy("oracle_visible").yields(
        _scene(sc, geo, [hidden])) and not naive.yields(_scene(sc, geo, [hidden]))
    # stopping: above the braking curve, the constant deceleration that stops 1 m before the line; below
    # it, up to the curve (at 8 m/s, 19 m before: the curve is at sqrt(2 * 3 * 19) = 10.7 m/s)
    fast = _scene(sc, geo, [near], speed=12.0)
    assert oracle.acceleration(fast, oracle.stop_point(fast)) == pytest.approx(-12.0 ** 2 / (2 * 19.0), rel=1e-6)
    assert oracle.acceleration(scene, oracle.stop_point(scene)) == pytest.approx(2.0)
    assert oracle.acceleration(scene, None) > 0  # going: speeds up towards the limit


def test_standing_vehicles_that_must_yield_are_assumed_to_wait(bend):
    from ogrit_sim.env.policies import parse_policy

    sc, geo = bend
    oracle = parse_policy("oracle")
    # the opposite minor road's left turn conflicts with the ego's crossing and must yield to it
    lane = geo.map.lane("e3_0")
    waiting = _target(geo, "3", "e3_0", lane.length - 3.0, 0.0, ("e3", "e2r"))
    assert not oracle.yields(_scene(sc, geo, [waiting]))
    rolling = _target(geo, "3", "e3_0", lane.length - 12.0, 6.0, ("e3", "e2r"))
    assert oracle.yields(_scene(sc, geo, [rolling]))  # moving: it may not stop


def test_past_the_line_the_ego_stops_before_the_conflict_point_if_it_can(bend):
    from ogrit_sim.env.policies import CONFLICT_STOP_MARGIN, parse_policy

    sc, geo = bend
    oracle = parse_policy("oracle")
    lane_len = geo.map.lane("e0_0").length
    near = _target(geo, "7", "e0_0", lane_len - 12.0, 13.0, ("e0", "e2r"))
    scene = _scene(sc, geo, [near], speed=6.0, stop=1.0)  # cannot stop before the line at 8 m/s^2
    s_e = geo.conflict_point(scene.ego_via, near.true_path and geo.junction_run(near.true_path, "j0")[1])[0]
    assert oracle.stop_point(scene) == pytest.approx(1.0 + s_e - CONFLICT_STOP_MARGIN)
    fast = _scene(sc, geo, [near], speed=13.0, stop=0.5)  # too fast to stop before it: goes
    assert s_e + 0.5 - CONFLICT_STOP_MARGIN < 13.0 ** 2 / 16 and oracle.stop_point(fast) is None


def test_a_standing_ego_near_a_conflict_area_stays_until_the_vehicle_has_passed(bend):
    """Found in the closed loop: an ego waiting inside the junction less than ``CONFLICT_STOP_MARGIN``
    before a conflicting path's area drove into it (the margin made the room negative, read as "cannot
    stop"), in front of a vehicle 15 m away; oracle_visible collided at full occlusion that way."""
    from ogrit_sim.env.policies import CONFLICT_STOP_MARGIN, parse_policy

    sc, geo = bend
    oracle = parse_policy("oracle")
    lane_len = geo.map.lane("e0_0").length
    near = _target(geo, "7", "e0_0", lane_len - 12.0, 13.0, ("e0", "e2r"))
    via = geo.junction_run(near.true_path, "j0")[1]
    s_e = geo.conflict_point(_scene(sc, geo, [near]).ego_via, via)[0]
    # its front this far before the area, standing or creeping (1.2 m/s: 0.09 m to stop at 8 m/s^2)
    for gap, v in ((0.4, 0.0), (0.4, 1.2), (0.05, 0.0), (CONFLICT_STOP_MARGIN, 0.0), (CONFLICT_STOP_MARGIN, 1.2)):
        scene = _scene(sc, geo, [near], speed=v, stop=0.0)
        scene.ego_progress = s_e - gap
        assert scene.ego_to(s_e) == pytest.approx(gap)
        at = oracle.stop_point(scene)
        assert at is not None and at <= gap, (gap, v, at)
        assert oracle.acceleration(scene, at) <= 0.0  # it stands, or brakes to stand
    late = _scene(sc, geo, [near], speed=1.2, stop=0.0)  # 0.05 m before it, 0.09 m to stop: it goes on
    late.ego_progress = s_e - 0.05
    assert oracle.stop_point(late) is None
    inside = _scene(sc, geo, [near], speed=1.2, stop=0.0)  # its front already in the area: it clears it
    inside.ego_progress = s_e + 0.3
    assert oracle.stop_point(inside) is None


def test_a_vehicle_inside_a_merge_area_is_yielded_to_until_its_rear_has_left(bend):
    """Found in the closed loop (Frankenburg, case a): a slow right-turner merging into the ego's exit lane
    was dropped from the claims 2 m after it entered the merge area, which runs to the paths' end, and
    the oracle drove into it at 12.5 m/s. A claim now lasts until the yield rule finds its rear gone."""
    from ogrit_sim.env.policies import CLEAR_MARGIN, claim_on, conflicting_in_time, parse_policy

    sc, geo = bend
    oracle, naive = parse_policy("oracle"), parse_policy("naive")
    right = _via(geo, "e1_0", "e2r")  # the ego turns right from the minor road ...
    major = _via(geo, "e0_0", "e2r")  # ... into the lane the major road's straight runs on
    a_in, a_out, b_in, b_out = geo.conflict_area(right, major)
    assert b_out - b_in > 6.0  # a merge: the area runs to the end of both paths
    for inside in (0.5, 3.0, 6.0):  # the merging vehicle's front this far into the area, at 2 m/s
        t = _target(geo, "5", major[0], b_in + inside - 2.25, 2.0, ("e0", "e2r"))
        scene = _scene(sc, geo, [t], via=right)
        c = claim_on(scene, t, t.true_path)
        assert c is not None and c.distance == pytest.approx(-inside, abs=0.05), inside
        assert conflicting_in_time(scene, c)
        assert oracle.stop_point(scene) == pytest.approx(20.0) and naive.yields(scene)
    # a claim whose rear is CLEAR_MARGIN past the area's exit no longer holds the ego
    t = _target(geo, "5", major[0], b_in - 2.25, 2.0, ("e0", "e2r"))
    c = claim_on(_scene(sc, geo, [t], via=right), t, t.true_path)
    gone = type(c)(c.vehicle, c.via, -(b_out - b_in) - 4.5 - CLEAR_MARGIN - 0.1, 2.0, 4.5, c.priority)
    assert not conflicting_in_time(_scene(sc, geo, [t], via=right), gone)


def test_recognizer_policy_sums_the_conflicting_goals(bend):
    from recognizer.goals import generate_goals

    from ogrit_sim.env.policies import parse_policy

    sc, geo = bend
    lane_len = geo.map.lane("e0_0").length
    t = _target(geo, "7", "e0_0", lane_len - 25.0, 13.0, ("e0", "e2r"))
    goals = generate_goals(geo.map, t.x, t.y, t.heading, scenario=sc)
    conflicting = [g for g in goals if geo.conflicts(_via(geo, "e1_0", "e3r"),
                                                      (geo.junction_run(g.lane_path, "j0") or (0, ()))[1])]
    assert conflicting and len(conflicting) < len(goals)
    p_conf = 0.3
    t.goals = [(g, (p_conf / len(conflicting)) if g in conflicting else (1 - p_conf) / (len(goals) - len(conflicting)))
               for g in goals]
    scene = _scene(sc, geo, [t])
    assert parse_policy("recognizer:m@0.2").yields(scene)  # 0.3 > 0.2
    assert not parse_policy("recognizer:m@0.4").yields(scene)
    t.goals = None  # no posterior: counted as cautious counts it
    assert parse_policy("recognizer:m@0.9").yields(_scene(sc, geo, [t]))


class _Occlusion:
    """A stand-in occluded region: the given stretches on every approach line."""

    def __init__(self, stretches):
        self.stretches = stretches

    def occluded_stretches_many(self, lines):
        return [np.asarray(self.stretches, float).reshape(-1, 2) for _ in lines]


def test_phantoms_follow_what_the_ego_has_seen(bend):
    from ogrit_sim.env.policies import PhantomTracker

    sc, geo = bend
    scene = _scene(sc, geo, [])
    approaches = geo.approaches(scene.ego_via)
    assert approaches and all(a.line.shape[1] == 2 for a in approaches)
    L = approaches[0].length
    tr = PhantomTracker()
    scene.occlusion = _Occlusion([[L - 40.0, L - 30.0]])  # an isolated shadow 30 m before the line
    first = tr.update(scene)
    zero = {c.vehicle: c for c in first}["phantom_0"]
    assert zero.distance == pytest.approx(30.0 + approaches[0].beyond, abs=1e-6) and zero.speed == approaches[0].speed
    for k in range(1, 16):  # 3 s later it is still shadowed, but a phantom (>= 4.2 m/s) has driven out of its 10 m
        scene.time = 0.2 * k
        left = tr.update(scene)
    assert left == []
    scene.time = 3.2
    scene.occlusion = _Occlusion([[0.0, L - 60.0]])  # a shadow from the far end: vehicles may come unseen
    assert tr.update(scene)
    tr.reset()
    assert tr.possible == {}


def test_profiles_and_arrivals():
    from ogrit_sim.env.policies import arrival, go_profile, go_times, late_arrival

    t, s = go_profile(0.0, 50.0, 13.89, 10.0, 40.0)
    assert s[-1] >= 40.0 and np.all(np.diff(s) >= 0)
    t40 = go_times((t, s), [40.0])[0]
    assert 6.0 < t40 < 7.5  # 2 m/s^2 from standstill: sqrt(2 * 40 / 2) = 6.3 s, a little more with the lag
    assert np.isinf(go_times((t, s), [1e4])[0])
    assert arrival(20.0, 10.0, 2.0, 10.0) == 2.0 and arrival(9.0, 0.0, 2.0, 10.0) == pytest.approx(3.0)
    assert late_arrival(20.0, 10.0, 10.0, 10.0) == 3.0 and late_arrival(30.0, 10.0, 12.0, 6.0) > 40.0 / 12


@pytest.mark.parametrize("spec, words", [
    ("reckless", "unknown policy"), ("", "empty"), ("   ", "empty"), ("recognizer:", "name the model"),
    ("recognizer:@0.4", "name the model"), ("recognizer:ogrit@x", "not a number"),
    ("recognizer:ogrit@high", "not a number"), ("recognizer:ogrit@nan", "[0, 1)"),
    ("recognizer:ogrit@2", "[0, 1)"), ("recognizer:ogrit@-0.1", "[0, 1)"), ("recognizer:ogrit@1", "[0, 1)"),
    ("recognizer:ogrit@", "threshold"), ("recognizer:" + "m" * 290 + "@0.4", "longer than"),
    ("recognizer:a b@0.4", "may hold only"),
])
def test_bad_policy_names(spec, words):
    from ogrit_sim.env.policies import PolicyError, parse_policy
    from recognizer.errors import OgritSimError

    with pytest.raises(PolicyError, match=words.replace("[", r"\[").replace("(", r"\(").replace(")", r"\)")) as e:
        parse_policy(spec)
    assert isinstance(e.value, OgritSimError) and "\n" not in str(e.value)


def test_policy_names():
    from ogrit_sim.env.policies import Oracle, OracleVisible, RecognizerPolicy, parse_policy

    assert isinstance(parse_policy("oracle"), Oracle) and parse_policy("oracle").privileged
    assert isinstance(parse_policy("oracle_visible"), OracleVisible) and parse_policy("oracle_visible").privileged
    p = parse_policy("recognizer:ogrit@0.6")
    assert isinstance(p, RecognizerPolicy) and p.threshold == 0.6 and p.model == "ogrit" and not p.privileged
    assert parse_policy("recognizer:models/m.json@0.25").name == "recognizer:models/m.json@0.25"
    assert math.isclose(parse_policy("recognizer:grit").threshold, 0.4)
