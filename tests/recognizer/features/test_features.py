"""Feature extraction on the shipped maps with hand-made frames (no SUMO, no recordings).

Vehicles are placed on lanes found by point and heading, never by lane id.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from recognizer.scenario import load_scenario
from recognizer.features.extractor import FeatureError, FeatureExtractor
from recognizer.frame import Frame
from recognizer.goals.generation import generate_goals
from recognizer.occlusion.history import History
from recognizer.map.road_map import RoadMap
from recognizer.occlusion.detector import OcclusionDetector
from recognizer.schema import BASE_FEATURES, INDICATOR_FEATURES, NO_VEHICLE_DIST, NO_VEHICLE_SPEED

F = {f: i for i, f in enumerate(BASE_FEATURES)}
I = {f: i for i, f in enumerate(INDICATOR_FEATURES)}


def frame(t: float, rows) -> Frame:
    """rows: (id, x, y, heading, speed[, cls])."""
    rows = [r if len(r) == 6 else (*r, "car") for r in rows]
    ids, x, y, h, v, cls = zip(*rows)
    n = len(ids)
    return Frame(t, np.array(ids, object), np.array(x, float), np.array(y, float), np.array(h, float),
                 np.array(v, float), np.zeros(n), np.full(n, 4.5), np.full(n, 1.8), np.array(cls, object),
                 np.array([""] * n, object))


class Place:
    """Positions along the driving lane found at a point with a heading."""

    def __init__(self, road_map: RoadMap, x: float, y: float, heading: float | None = None):
        self.m = road_map
        self.lane = road_map.nearest_lanes([(x, y)], None if heading is None else [heading], 4.0)[0][0]
        self.s0 = road_map.project(self.lane, (x, y))[0]

    def at(self, ds: float = 0.0) -> tuple[float, float, float]:
        s = self.s0 + ds
        x, y = self.m.point_at(self.lane, s)
        return x, y, self.m.heading_at(self.lane, s)


@pytest.fixture(scope="module")
def heck():
    sc = load_scenario("heckstrasse")
    return sc, RoadMap.from_scenario(sc)


def static_history(rows, n: int = 30, rate: float = 25.0) -> History:
    h = History()
    for k in range(n):
        h.add(frame(k / rate, rows))
    return h


def goal_by_type(goals, gtype):
    return next(i for i, g in enumerate(goals) if g.type == gtype)


def test_path_length_vehicle_in_front_lane_change_and_junction_heading(heck):
    sc, m = heck
    west = Place(m, 9.5, -6.2)               # the western arm, driving towards the junction
    tx, ty, th = west.at(0.0)
    fx, fy, fh = west.at(20.0)
    bx, by, bh = west.at(-8.0)               # behind: never "in front"
    hist = static_history([("T", tx, ty, th, 8.0), ("F", fx, fy, fh, 5.0), ("B", bx, by, bh, 3.0)])
    t = hist.latest_time
    goals = generate_goals(m, tx, ty, th, scenario=sc)
    X = FeatureExtractor(m, sc).base(hist, "T", t, goals)
    assert X.shape == (len(goals), len(BASE_FEATURES))
    st = goal_by_type(goals, "straight-on")
    left = goal_by_type(goals, "exit-left")
    np.testing.assert_allclose(X[:, F["vehicle_in_front_dist"]], 20.0, atol=0.05)
    assert X[st, F["vehicle_in_front_dist"]] == pytest.approx(20.0, abs=1e-6)  # same straight lane
    np.testing.assert_allclose(X[:, F["vehicle_in_front_speed"]], 5.0)
    # generation sums lane lengths; the feature measures along the joined polylines, and netconvert starts
    # :j3_5_0 0.12 m from the end of e1_1 (the narrowed lanes of the regenerated net): within 0.15 m
    np.testing.assert_allclose(X[:, F["path_to_goal_length"]], [g.path_length for g in goals], atol=0.15)
    assert X[st, F["in_correct_lane"]] == 1.0 and X[left, F["in_correct_lane"]] == 0.0
    assert X[left, F["junction_heading_change"]] > 0.5          # a left turn: + = left
    assert abs(X[st, F["junction_heading_change"]]) < math.pi / 8
    np.testing.assert_allclose(X[:, F["angle_in_lane"]], 0.0, atol=1e-9)
    np.testing.assert_allclose(X[:, F["speed"]], 8.0)

    # 10 m further along a straight lane: 10 m less to every goal, 10 m less to the car in front
    tx2, ty2, th2 = west.at(10.0)
    hist2 = static_history([("T", tx2, ty2, th2, 8.0), ("F", fx, fy, fh, 5.0)])
    goals2 = generate_goals(m, tx2, ty2, th2, scenario=sc)
    X2 = FeatureExtractor(m, sc).base(hist2, "T", hist2.latest_time, goals2)
    st2 = goal_by_type(goals2, "straight-on")
    assert X2[st2, F["path_to_goal_length"]] == pytest.approx(X[st, F["path_to_goal_length"]] - 10.0, abs=1e-6)
    assert X2[st2, F["vehicle_in_front_dist"]] == pytest.approx(10.0, abs=1e-6)


def test_no_vehicle_in_front_gives_the_defaults_and_pedestrians_do_not_count(heck):
    sc, m = heck
    west = Place(m, 9.5, -6.2)
    tx, ty, th = west.at(0.0)
    px, py, ph = west.at(10.0)
    hist = static_history([("T", tx, ty, th, 8.0), ("P", px, py, ph, 1.0, "pedestrian")])
    goals = generate_goals(m, tx, ty, th, scenario=sc)
    X = FeatureExtractor(m, sc).base(hist, "T", hist.latest_time, goals)
    np.testing.assert_array_equal(X[:, F["vehicle_in_front_dist"]], NO_VEHICLE_DIST)
    np.testing.assert_array_equal(X[:, F["vehicle_in_front_speed"]], NO_VEHICLE_SPEED)


def test_angle_signs(heck):
    sc, m = heck
    tx, ty, th = Place(m, 9.5, -6.2).at(0.0)
    hist = static_history([("T", tx, ty, th + 0.1, 8.0)])
    goals = generate_goals(m, tx, ty, th, scenario=sc)
    X = FeatureExtractor(m, sc).base(hist, "T", hist.latest_time, goals)
    np.testing.assert_allclose(X[:, F["angle_in_lane"]], 0.1, atol=1e-9)   # rotated left: +
    for g, row in zip(goals, X):
        bearing = math.atan2(g.y - ty, g.x - tx)
        expect = (bearing - (th + 0.1) + math.pi) % (2 * math.pi) - math.pi
        assert row[F["angle_to_goal"]] == pytest.approx(expect, abs=1e-9)
    left = goal_by_type(goals, "exit-left")
    assert X[left, F["angle_to_goal"]] > 0  # the left exit lies to the left of the heading


@pytest.mark.parametrize("rate", [25.0, 29.97, 30.0])
def test_heading_change_over_one_second_uses_time_not_frames(heck, rate):
    sc, m = heck
    tx, ty, th = Place(m, 9.5, -6.2).at(0.0)
    omega = 0.3  # [rad/s]
    hist = History()
    n = int(round(2.0 * rate)) + 1
    for k in range(n):
        t = k / rate
        hist.add(frame(t, [("T", tx, ty, th + omega * (t - (n - 1) / rate), 8.0)]))
    t = hist.latest_time
    goals = generate_goals(m, tx, ty, th, scenario=sc)
    fx = FeatureExtractor(m, sc)
    assert fx.heading_change_1s(hist, "T", t) == pytest.approx(omega * 1.0, abs=1e-9)
    X = fx.base(hist, "T", t, goals)
    np.testing.assert_allclose(X[:, F["heading_change_1s"]], omega, atol=1e-9)
    # less than one second of history: 0
    assert fx.heading_change_1s(hist, "T", 12 / rate) == 0.0


def test_oncoming_vehicle_at_a_known_distance(heck):
    sc, m = heck
    tx, ty, th = Place(m, 9.5, -6.2).at(0.0)
    south = Place(m, 82.04, -54.101)        # the south-eastern main arm, driving towards the junction
    fx = FeatureExtractor(m, sc)
    goals = generate_goals(m, tx, ty, th, scenario=sc)
    left = goal_by_type(goals, "exit-left")
    crossings = fx.geometry.crossings(goals[left].lane_path)
    assert crossings, "the left turn crosses the oncoming straight-on traffic"
    dists = []
    for ds in (0.0, -10.0):
        ox, oy, oh = south.at(ds)
        hist = static_history([("T", tx, ty, th, 8.0), ("O", ox, oy, oh, 10.0)])
        X = fx.base(hist, "T", hist.latest_time, goals)
        d = X[left, F["oncoming_vehicle_dist"]]
        assert X[left, F["oncoming_vehicle_speed"]] == pytest.approx(10.0)
        euclid = min(math.hypot(c.point[0] - ox, c.point[1] - oy) for c in crossings if south.lane in c.offsets)
        # along the lanes, never shorter than the straight line, and not much longer here
        assert 0 < d < 100 and euclid - 1e-6 <= d <= 1.15 * euclid
        dists.append(d)
        # going straight on, the target crosses nobody's path; the side road yields to the main road
        assert all(south.lane in c.offsets for c in crossings)
        assert X[goal_by_type(goals, "straight-on"), F["oncoming_vehicle_dist"]] == NO_VEHICLE_DIST
    assert dists[1] - dists[0] == pytest.approx(10.0, abs=1e-6)


def test_exit_numbers_from_a_known_roundabout_entry():
    sc = load_scenario("neuweiler")
    m = RoadMap.from_scenario(sc)
    entry = Place(m, 119.3, -57.1)
    ex, ey, eh = entry.at(0.0)
    goals = generate_goals(m, ex, ey, eh, scenario=sc)
    hist = static_history([("T", ex, ey, eh, 6.0)])
    fx = FeatureExtractor(m, sc)
    X = fx.base(hist, "T", hist.latest_time, goals)
    order = np.argsort([g.path_length for g in goals])
    numbers = X[order, F["exit_number"]]
    np.testing.assert_array_equal(numbers, np.arange(1, len(goals) + 1))
    assert len(goals) == 4
    np.testing.assert_array_equal(X[order, F["roundabout_uturn"]], [0, 0, 0, 1])
    # neuweiler lists every goal in slip_road_goals: only the first exit has the slip-road alternative
    np.testing.assert_array_equal(X[order, F["roundabout_slip_road"]], [1, 0, 0, 0])

    # the target is seen entering, later on the ring: the exit numbers stay those from the entry
    g1 = goals[order[0]]
    ring = next(lid for lid in g1.lane_path if m.in_roundabout(lid) and not m.lane(lid).is_internal) \
        if any(m.in_roundabout(lid) and not m.lane(lid).is_internal for lid in g1.lane_path) else \
        next(lid for lid in g1.lane_path if m.in_roundabout(lid))
    rx, ry = m.point_at(ring, m.lane(ring).length / 2)
    rh = m.heading_at(ring, m.lane(ring).length / 2)
    hist.add(frame(hist.latest_time + 1.0, [("T", rx, ry, rh, 6.0)]))
    later = generate_goals(m, rx, ry, rh, scenario=sc)
    Xl = fx.base(hist, "T", hist.latest_time, later)
    by_goal = {g.scenario_goal: row[F["exit_number"]] for g, row in zip(later, Xl)}
    first = {g.scenario_goal: row[F["exit_number"]] for g, row in zip(goals, X)}
    for k, v in by_goal.items():
        assert v == first[k]

    # exit_number_missing: entry seen -> known; only seen on the ring -> missing
    occ = OcclusionDetector([]).occluded((rx, ry), np.zeros((0, 4, 2)))
    ind = fx.indicators(hist, "T", hist.latest_time, later, occ, True, True, hist.first_state("T"))
    np.testing.assert_array_equal(ind[:, I["exit_number_missing"]], 0)
    ind = fx.indicators(hist, "T", hist.latest_time, later, occ, True, True, hist.state("T", hist.latest_time))
    np.testing.assert_array_equal(ind[:, I["exit_number_missing"]], 1)
    ind = fx.indicators(hist, "T", hist.latest_time, later, occ, True, True, None)
    np.testing.assert_array_equal(ind[:, I["exit_number_missing"]], 1)


def test_indicators_flip_when_a_vehicle_hides_the_area_ahead(heck):
    sc, m = heck
    west = Place(m, 9.5, -6.2)
    tx, ty, th = west.at(0.0)
    ax, ay, _ = west.at(12.0)
    # the ego stands 15 m to the left of the target's path, 12 m ahead of the target
    nx, ny = -math.sin(th), math.cos(th)
    ego = (ax + 15 * nx, ay + 15 * ny)
    hist = static_history([("T", tx, ty, th, 8.0)])
    t = hist.latest_time
    goals = generate_goals(m, tx, ty, th, scenario=sc)
    fx = FeatureExtractor(m, sc)
    det = OcclusionDetector([])
    clear = det.occluded(ego, np.zeros((0, 4, 2)))
    ind = fx.indicators(hist, "T", t, goals, clear, True, True, hist.first_state("T"))
    np.testing.assert_array_equal(ind[:, I["vehicle_in_front_missing"]], 0)
    # a van broadside between the ego and the path ahead
    vx, vy = ego[0] - 5 * nx, ego[1] - 5 * ny
    c, s = math.cos(th), math.sin(th)
    van = np.array([[vx + c * u - s * w, vy + s * u + c * w] for u, w in
                    [(-2, -1), (2, -1), (2, 1), (-2, 1)]])
    blocked = det.occluded(ego, van[None])
    ind = fx.indicators(hist, "T", t, goals, blocked, True, True, hist.first_state("T"))
    np.testing.assert_array_equal(ind[:, I["vehicle_in_front_missing"]], 1)
    # a visible car in front of the occlusion: the vehicle in front is known again
    fx2, fy2, fh2 = west.at(4.0)
    hist2 = static_history([("T", tx, ty, th, 8.0), ("F", fx2, fy2, fh2, 5.0)])
    ind = FeatureExtractor(m, sc).indicators(hist2, "T", t, goals, blocked, True, True, hist2.first_state("T"))
    np.testing.assert_array_equal(ind[:, I["vehicle_in_front_missing"]], 0)


def test_oncoming_missing_flips_with_a_building_over_the_oncoming_lanes(heck):
    sc, m = heck
    tx, ty, th = Place(m, 9.5, -6.2).at(0.0)
    hist = static_history([("T", tx, ty, th, 8.0)])
    t = hist.latest_time
    goals = generate_goals(m, tx, ty, th, scenario=sc)
    left = goal_by_type(goals, "exit-left")
    fx = FeatureExtractor(m, sc)
    point = np.array(fx.geometry.crossings(goals[left].lane_path)[0].point)
    ego = (tx, ty)
    clear = OcclusionDetector([]).occluded(ego, np.zeros((0, 4, 2)))
    assert fx.indicators(hist, "T", t, goals, clear, True, True, None)[left, I["oncoming_vehicle_missing"]] == 0
    # a square building just in front of the crossing point, seen from the target
    u = (point - ego) / np.linalg.norm(point - ego)
    c = point - 6 * u
    wall = [tuple(c + a * u + b * np.array([-u[1], u[0]])) for a, b in [(-1, -4), (1, -4), (1, 4), (-1, 4)]]
    walled = OcclusionDetector([wall]).occluded(ego, np.zeros((0, 4, 2)))
    ind = FeatureExtractor(m, sc).indicators(hist, "T", t, goals, walled, True, True, None)
    assert ind[left, I["oncoming_vehicle_missing"]] == 1
    assert ind[goal_by_type(goals, "straight-on"), I["oncoming_vehicle_missing"]] == 0  # no junction crossing


def test_target_1s_occluded(heck):
    sc, m = heck
    tx, ty, th = Place(m, 9.5, -6.2).at(0.0)
    hist = static_history([("T", tx, ty, th, 8.0)], n=40)
    goals = generate_goals(m, tx, ty, th, scenario=sc)
    fx = FeatureExtractor(m, sc)
    occ = OcclusionDetector([]).occluded((tx, ty), np.zeros((0, 4, 2)))
    col = I["target_1s_occluded"]
    t = hist.latest_time
    assert (fx.indicators(hist, "T", t, goals, occ, True, True, None)[:, col] == 0).all()
    assert (fx.indicators(hist, "T", t, goals, occ, True, False, None)[:, col] == 1).all()
    assert (fx.indicators(hist, "T", t, goals, occ, False, True, None)[:, col] == 1).all()
    assert (fx.indicators(hist, "T", 0.48, goals, occ, True, True, None)[:, col] == 1).all()  # < 1 s seen


def test_bad_input_raises_feature_error(heck):
    sc, m = heck
    tx, ty, th = Place(m, 9.5, -6.2).at(0.0)
    hist = static_history([("T", tx, ty, th, 8.0)])
    goals = generate_goals(m, tx, ty, th, scenario=sc)
    fx = FeatureExtractor(m, sc)
    with pytest.raises(FeatureError, match="'nobody'"):
        fx.base(hist, "nobody", hist.latest_time, goals)
    with pytest.raises(FeatureError, match="t=99"):
        fx.base(hist, "T", 99.0, goals)
    off = History()
    off.add(frame(0.0, [("T", tx + 40.0, ty + 40.0, th, 8.0)]))
    with pytest.raises(FeatureError, match="off the network"):
        fx.base(off, "T", 0.0, goals)
    assert fx.base(hist, "T", hist.latest_time, []).shape == (0, len(BASE_FEATURES))


def _reference_front_distance(fx, occ, st, goal, s0):
    """The reference's rule with polygon operations: occluded pieces of the union of the path
    lanes (> 12 m^2) covering > 1 m of the midline ahead; distance to the target if <= 30 m."""
    import shapely

    info = fx.geometry.path(goal.lane_path)
    ahead = info.midline_between(s0, s0 + 60.0)
    pieces = shapely.get_parts(occ.occluded_part(info.polygon))
    pieces = pieces[shapely.area(pieces) > 12.0]
    if ahead is None or not len(pieces):
        return None
    pieces = pieces[shapely.length(shapely.intersection(pieces, ahead)) > 1.0]
    if not len(pieces):
        return None
    d = float(shapely.distance(pieces, shapely.Point(st.x, st.y)).min())
    return d if d <= 30.0 else None


def test_fast_front_indicator_agrees_with_the_polygon_rule(heck):
    """The per-lane pieces + analytic stretches give the reference's answer (random scene, seeded).
    They differ only where two lane areas meet with a float-sized gap, which the polygon union
    splits into two pieces and the fast rule (rightly) joins."""
    sc, m = heck
    rng = np.random.default_rng(3)
    lanes = [lid for lid in m.lane_ids if m.lane(lid).allows_cars and not m.lane(lid).is_internal]
    rows = []
    for k in range(30):
        lid = lanes[int(rng.integers(len(lanes)))]
        s = float(rng.uniform(0, m.lane(lid).length))
        x, y = m.point_at(lid, s)
        rows.append((f"v{k}", x, y, m.heading_at(lid, s), 6.0))
    hist = static_history(rows, n=1)
    f0 = hist.latest_frame
    fx = FeatureExtractor(m, sc)
    det = OcclusionDetector.from_scenario(sc)
    agree = total = 0
    for ego in ("v0", "v1", "v2"):
        occ = det.for_frame(f0, ego)
        for vid in f0.ids:
            if vid == ego or occ.hidden[f0.index(vid)]:
                continue
            st = hist.state(vid, 0.0)
            goals = generate_goals(m, st.x, st.y, st.heading, scenario=sc)
            if not goals:
                continue
            base = fx.base(hist, vid, 0.0, goals)
            ind = fx.indicators(hist, vid, 0.0, goals, occ, True, True, None, base=base)
            for g, b, i in zip(goals, base, ind):
                d = _reference_front_distance(fx, occ, st, g, fx._start_s(st, g))
                ref = d is not None and not b[F["vehicle_in_front_dist"]] < d + 2.5
                agree += ref == bool(i[I["vehicle_in_front_missing"]])
                total += 1
    assert total > 50
    assert agree / total >= 0.95


# ---------------------------------------------------------------- faithful to the reference (issue 9)
def test_acceleration_is_the_norm_with_the_lateral_part_from_the_yaw_rate(heck):
    """A car turning at omega = 0.3 rad/s with 8 m/s and braking at 2 m/s^2: the lateral part is
    v * omega = 2.4 m/s^2, the feature hypot(2, 2.4), not |a_lon| = 2."""
    sc, m = heck
    tx, ty, th = Place(m, 9.5, -6.2).at(0.0)
    hist = History()
    for k in range(30):
        t = k / 25.0
        f = frame(t, [("T", tx, ty, th + 0.3 * (t - 29 / 25.0), 8.0)])
        hist.add(Frame(f.time, f.ids, f.x, f.y, f.heading, f.speed, np.array([-2.0]), f.length, f.width,
                       f.cls, f.lane))
    t = hist.latest_time
    goals = generate_goals(m, tx, ty, th, scenario=sc)
    fx = FeatureExtractor(m, sc)
    assert fx.acceleration(hist, "T", t) == pytest.approx(math.hypot(2.0, 8.0 * 0.3), rel=1e-6)
    np.testing.assert_allclose(fx.base(hist, "T", t, goals)[:, F["acceleration"]], math.hypot(2.0, 2.4), rtol=1e-6)
    # one state only: no yaw rate, the longitudinal part alone
    one = History()
    one.add(hist.latest_frame)
    assert fx.acceleration(one, "T", t) == pytest.approx(2.0)


def test_acceleration_uses_the_frames_lateral_acceleration_when_given(heck):
    sc, m = heck
    tx, ty, th = Place(m, 9.5, -6.2).at(0.0)
    hist = History()
    for k in range(3):
        f = frame(k / 25.0, [("T", tx, ty, th + 0.1 * k, 8.0)])   # the headings would say 20 m/s^2
        object.__setattr__(f, "lat_acceleration", np.array([1.5]))  # what the recording measured
        hist.add(f)
    assert hist.state("T", hist.latest_time).lat_acceleration == 1.5
    assert FeatureExtractor(m, sc).acceleration(hist, "T", hist.latest_time) == pytest.approx(1.5)


def test_angle_in_lane_of_a_car_straddling_a_kink_of_a_coarse_junction_lane(heck):
    """The junction lane of Heckstrasse whose polyline turns most at one vertex (the shipped turns are
    smoothed, so ~0.1 rad; a coarse user network may turn 0.8). A car centred on that vertex points
    half-way between the two segments (SUMO: back to front bumper); it is aligned with its lane, so
    angle_in_lane is ~0, not half the kink."""
    sc, m = heck
    best = (0.0, None, 0)
    for lid in m.lane_ids:
        if not lid.startswith(":"):
            continue
        seg = np.diff(m.lane(lid).shape, axis=0)
        if len(seg) < 2 or np.hypot(*seg[0]) < 0.2:
            continue
        hs = np.arctan2(seg[:, 1], seg[:, 0])
        turns = np.abs(np.angle(np.exp(1j * np.diff(hs))))
        k = int(np.argmax(turns))
        if turns[k] > best[0] and min(np.hypot(*seg[k]), np.hypot(*seg[k + 1])) > 0.2:
            best = (float(turns[k]), lid, k)
    kink, lane, k = best
    assert kink > 0.05, kink
    shape = m.lane(lane).shape
    seg = np.diff(shape, axis=0)
    h1, h2 = (math.atan2(d[1], d[0]) for d in seg[k:k + 2])
    x, y = shape[k + 1]
    heading = h1 + math.remainder(h2 - h1, 2 * math.pi) / 2
    hist = static_history([("T", x, y, heading, 5.0)])
    goals = [g for g in generate_goals(m, x, y, heading, scenario=sc) if g.lane_path[0] == lane]
    assert goals
    X = FeatureExtractor(m, sc).base(hist, "T", hist.latest_time, goals)
    np.testing.assert_allclose(X[:, F["angle_in_lane"]], 0.0, atol=kink / 4)


@pytest.mark.parametrize("lane, gtype, turn", [
    ("e0_0", "enter-right", -0.983),   # the arms e0 -> e1r: -2.8 -> 2.5 rad
    ("e0_0", "enter-left", 2.157),     # e0 -> e2r
    ("e2_0", "exit-right", -2.157),    # e2 -> e0r: the reference map's geometry gives -2.157 too
    ("e1_1", "exit-left", 0.983),      # two internal lanes (:j3_5_0 + :j3_6_0)
])
def test_junction_heading_change_is_the_turn_between_the_roads(heck, lane, gtype, turn):
    sc, m = heck
    x, y = m.point_at(lane, 30.0 if m.lane(lane).length > 30 else 5.0)
    h = m.heading_at(lane, 5.0)
    goals = generate_goals(m, x, y, h, scenario=sc)
    hist = static_history([("T", x, y, h, 8.0)])
    X = FeatureExtractor(m, sc).base(hist, "T", hist.latest_time, goals)
    assert X[goal_by_type(goals, gtype), F["junction_heading_change"]] == pytest.approx(turn, abs=2e-3)


def test_path_to_goal_length_decreases_steadily_into_the_junction(heck):
    """Pinned against the reference's quirk (a length 15.09 m short on the east arm that jumps up
    when the target moves on): ours falls by exactly the distance driven, across e0 -> :j3_0_0."""
    sc, m = heck
    fx = FeatureExtractor(m, sc)
    points = [("e0_0", s) for s in (5.0, 10.0, 14.0, 14.9)] + [(":j3_0_0", s) for s in (0.1, 1.0, 5.0, 10.0)]
    driven, lengths = [], []
    for lane, s in points:
        x, y = m.point_at(lane, s)
        h = m.heading_at(lane, s)
        goals = generate_goals(m, x, y, h, scenario=sc)
        hist = static_history([("T", x, y, h, 8.0)], n=2)
        X = fx.base(hist, "T", hist.latest_time, goals)
        lengths.append(X[goal_by_type(goals, "enter-right"), F["path_to_goal_length"]])
        driven.append(s if lane == "e0_0" else m.lane("e0_0").length + s)
    # 10 m of e0 + the whole of :j3_0_0 (up to the goal at its end)
    assert lengths[0] == pytest.approx(m.lane("e0_0").length - 5.0 + m.lane(":j3_0_0").length, abs=0.01)
    np.testing.assert_allclose(np.array(lengths) + np.array(driven), lengths[0] + driven[0], atol=0.02)


def test_oncoming_missing_measures_the_united_pieces_from_any_crossing_point(heck):
    """A shadow on the right lane of the west arm, 8 m before the junction: the lane leads to the
    crossing with :j3_5_0 ~40 m away, but lies ~27 m from the crossing with :j3_3_0. The
    reference unites the pieces of all crossings and measures from any crossing point:
    enter-left from the east arm has its oncoming vehicle missing."""
    sc, m = heck
    tx, ty, th = Place(m, 65.0, -13.5).at(0.0)   # east arm
    hist = static_history([("T", tx, ty, th, 8.0)])
    goals = generate_goals(m, tx, ty, th, scenario=sc)
    left = goal_by_type(goals, "enter-left")
    fx = FeatureExtractor(m, sc)
    s = m.lane("e1_0").length - 8.0
    c = np.array(m.point_at("e1_0", s))
    u = np.array([math.cos(m.heading_at("e1_0", s)), math.sin(m.heading_at("e1_0", s))])
    n = np.array([-u[1], u[0]])                          # to the left: towards e1_1
    b = c + (m.lane("e1_0").width / 2) * n                # the building on the lane boundary
    wall = [tuple(b + a * u + w * n) for a, w in [(-2, -0.3), (2, -0.3), (2, 0.3), (-2, 0.3)]]
    ego = tuple(b + 9.0 * n)                              # beyond e1_1: e1_1 stays visible
    occ = OcclusionDetector([wall]).occluded(ego, np.zeros((0, 4, 2)))
    crossings = fx.geometry.crossings(goals[left].lane_path)
    own = next(k for k in crossings if "e1_0" in k.offsets)
    assert math.dist(own.point, b) > 35 and min(math.dist(k.point, b) for k in crossings) < 30
    assert not any("e1_0" in k.offsets for k in crossings if k is not own)
    ind = fx.indicators(hist, "T", hist.latest_time, goals, occ, True, True, None)
    assert ind[left, I["oncoming_vehicle_missing"]] == 1
    d = fx.oncoming_occlusion_distance(occ, goals[left])
    assert d is not None and d < 30


def test_a_lane_passing_the_other_way_is_not_oncoming(heck):
    """Enter-right from the east arm (:j3_0_0) and exit-left into the east arm (:j3_6_0) overlap
    where they leave / reach the arm, running in opposite directions: a car on :j3_6_0 passes the
    target, it does not cross its path (the reference map: enter-right crosses only the straight
    road from the south-east). The straight-on traffic from the south-east still counts."""
    sc, m = heck
    tx, ty, th = Place(m, 65.0, -13.5).at(0.0)
    goals = generate_goals(m, tx, ty, th, scenario=sc)
    right = goal_by_type(goals, "enter-right")
    fx = FeatureExtractor(m, sc)
    assert [c.via for c in fx.geometry.crossings(goals[right].lane_path)] == [(":j3_3_0",)]
    ox, oy = m.point_at(":j3_6_0", 10.0)
    sx, sy = m.point_at(":j3_3_0", 20.0)
    rows = [("T", tx, ty, th, 8.0, ""), ("O", ox, oy, m.heading_at(":j3_6_0", 10.0), 6.0, ":j3_6_0"),
            ("S", sx, sy, m.heading_at(":j3_3_0", 20.0), 9.0, ":j3_3_0")]
    hist = History()
    for k in range(2):
        ids, x, y, h, v, lane = zip(*rows)
        hist.add(Frame(k / 25.0, np.array(ids, object), np.array(x), np.array(y), np.array(h), np.array(v),
                       np.zeros(3), np.full(3, 4.5), np.full(3, 1.8), np.full(3, "car", object), np.array(lane, object)))
    X = fx.base(hist, "T", hist.latest_time, goals)
    crossing = fx.geometry.crossings(goals[right].lane_path)[0]
    assert X[right, F["oncoming_vehicle_speed"]] == 9.0
    assert X[right, F["oncoming_vehicle_dist"]] == pytest.approx(crossing.offsets[":j3_3_0"] - 20.0, abs=0.05)
