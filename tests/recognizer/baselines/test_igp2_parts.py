"""IGP2 parts: the exact velocity smoother, the cost terms, maneuvers and A* on known geometry."""

from __future__ import annotations

import numpy as np
import pytest

from recognizer.paths import networks_dir
from recognizer.baselines.igp2.cost import cost_terms, resampled_difference
from recognizer.baselines.igp2.maneuvers import MAX_SPEED, MIN_SPEED, curvature_speed, hermite
from recognizer.baselines.igp2.planner import NoPlan, Planner, Target
from recognizer.baselines.igp2.smoothing import smooth_velocity
from recognizer.baselines.igp2.trajectory import Trajectory
from recognizer.map.road_map import RoadMap


def _loop(ds, v_ref, v0, a=5.0):
    """Sequential reference: backward braking pass, then forward pass from v0."""
    sq = np.maximum(v_ref, 0.0) ** 2
    for k in range(len(sq) - 2, -1, -1):
        sq[k] = min(sq[k], sq[k + 1] + 2 * a * ds[k])
    out, cur = [v0], v0 * v0
    for k in range(1, len(sq)):
        cur = min(sq[k], cur + 2 * a * ds[k - 1])
        out.append(np.sqrt(cur))
    return np.array(out), sq


def test_smoother_is_the_pointwise_largest_feasible_profile():
    rng = np.random.default_rng(3)
    for _ in range(300):
        n = int(rng.integers(2, 150))
        ds, v_ref = rng.uniform(0.05, 0.5, n - 1), rng.uniform(0, 12, n)
        v0 = float(rng.uniform(0, 12))
        ref, sq = _loop(ds, v_ref.copy(), v0)
        v = smooth_velocity(ds, v_ref, v0)
        assert v[0] == v0
        assert np.all(np.abs(np.diff(v ** 2)) <= 2 * 5.0 * ds + 1e-9)  # |dv/dt| <= a_max
        if v0 * v0 <= sq[0]:  # a feasible start: exactly the sequential optimum, below v_ref
            np.testing.assert_allclose(v, ref, atol=1e-9)
            assert np.all(v[1:] <= v_ref[1:] + 1e-9)


def test_smoother_known_profile():
    ds = np.full(400, 0.25)  # 100 m
    v = smooth_velocity(ds, np.full(401, 10.0), 0.0)
    s = np.arange(401) * 0.25
    np.testing.assert_allclose(v, np.minimum(np.sqrt(2 * 5.0 * s), 10.0), atol=1e-9)  # v^2 = 2 a s up to 10
    v = smooth_velocity(ds, np.r_[np.full(300, 10.0), np.full(101, 3.0)], 10.0)
    assert v[300] == pytest.approx(3.0) and v[300 - 36] == pytest.approx(np.sqrt(9 + 2 * 5 * 9.0))
    v = smooth_velocity(ds[:8], np.full(9, 3.0), 10.0)  # too fast: brakes at a_max, bound relaxed
    np.testing.assert_allclose(v, np.sqrt(np.maximum(100 - 10 * s[:9], 9.0)), atol=1e-9)


def test_curvature_speed_on_a_circle():
    th = np.linspace(0, np.pi / 2, 200)
    r = 10.0
    xy = np.stack([r * np.cos(th), r * np.sin(th)], axis=1)
    v = curvature_speed(xy)
    np.testing.assert_allclose(v[20:-20], MAX_SPEED * (1 - 3 / r), rtol=1e-3)
    assert np.all(curvature_speed(np.stack([np.arange(50.0), np.zeros(50)], axis=1)) == MAX_SPEED)
    tight = np.stack([2 * np.cos(th), 2 * np.sin(th)], axis=1)
    assert np.all(curvature_speed(tight)[10:-10] == MIN_SPEED)


def test_hermite_lane_change_geometry():
    p = hermite(np.array([0.0, 0.0]), np.array([1.0, 0.0]), np.array([20.0, 3.2]), np.array([1.0, 0.0]))
    assert len(p) == int(np.hypot(20, 3.2) / 0.25) + 1
    np.testing.assert_allclose(p[0], [0, 0]) and np.testing.assert_allclose(p[-1], [20, 3.2])
    assert np.all(np.diff(p[:, 0]) > 0) and np.all(np.diff(p[:, 1]) >= -1e-12)


def test_cost_terms_of_a_straight_constant_speed_run():
    n = 101
    xy = np.stack([np.arange(n) * 0.25, np.zeros(n)], axis=1)  # 25 m east at 5 m/s
    traj = Trajectory.from_path(xy, np.full(n, 5.0))
    t = cost_terms(traj, n - 1, velocity_limit=10.0)
    assert t["time"] == pytest.approx(5.0)
    assert t["velocity"] == pytest.approx(5.0 * 0.5)
    assert t["heading"] == pytest.approx(0.0)
    for k in ("acceleration", "jerk", "angular_velocity", "angular_acceleration", "curvature"):
        assert t[k] == pytest.approx(0.0, abs=1e-12)
    west = Trajectory.from_path(xy[::-1].copy(), np.full(n, 5.0))  # heading pi: (pi mod 2pi) / 2pi = 0.5 per s
    assert cost_terms(west, n - 1, 10.0)["heading"] == pytest.approx(2.5)
    d = resampled_difference(traj, n - 1, Trajectory.from_path(xy, np.full(n, 2.5)), n - 1, 10.0)
    assert d["time"] == pytest.approx(5.0, rel=0.02) and d["velocity"] == pytest.approx(0.25)


@pytest.fixture(scope="module")
def heck():
    return RoadMap.from_net(networks_dir() / "heckstrasse.net.xml")


def test_astar_plans_each_heckstrasse_exit(heck):
    pl = Planner(heck)
    start = heck.point_at("e2_0", 5.0)
    for via, exit_lane, first in [(":j3_3_0", "e1r_0", "Exit"), (":j3_2_0", "e0r_0", "Exit")]:
        goal = heck.lane(exit_lane).shape[0]
        plan = pl.plan("e2_0", start, 10.0, Target((goal[0], goal[1]), via, 2.0))
        assert plan.actions == (f"Exit({exit_lane})",)
        assert [s.name for s in plan.segments] == ["FollowLane", "GiveWay", "Turn"]
        assert np.hypot(*(plan.xy[-1] - goal)) <= 2.0 and np.hypot(*(plan.xy[0] - start)) < 1e-6
        assert np.all(np.hypot(*np.diff(plan.xy, axis=0).T) <= 0.25 + 1e-6)
        assert plan.expansions <= 3
    with pytest.raises(NoPlan):
        pl.plan("e2_0", start, 10.0, Target(tuple(heck.lane("e1_0").shape[-1]), "e1_0", 2.0))


def test_several_start_lanes_are_searched_at_once_and_the_fastest_plan_wins():
    nw = RoadMap.from_net(networks_dir() / "neuweiler.net.xml")
    pl = Planner(nw, switch_length=10.0)
    exit_, ring = ":j4_2_0", ":j4_3_0"  # the connector to exit e6r and the ring's continuation, overlapping
    start = nw.point_at(exit_, 3.0)
    goal = nw.lane("e6r_0").shape[-1]
    target = Target((goal[0], goal[1]), "e6r_0", 2.0)
    alone = {lane: pl.plan(lane, start, 8.0, target) for lane in (ring, exit_)}
    assert len(alone[ring].actions) > 3  # from the ring connector: once round the ring
    assert alone[exit_].actions == ("Exit", "Continue")  # through the connector, on along e6r
    both = pl.plan([ring, exit_], start, 8.0, target)  # the nearest first, as a pose may give them
    assert both.start_lane == exit_ and both.actions == alone[exit_].actions
    np.testing.assert_array_equal(both.xy, alone[exit_].xy)
    assert pl.plan([ring], start, 8.0, target).start_lane == ring
    with pytest.raises(NoPlan, match="does not lead"):
        pl.plan(["e1r_0"], start, 8.0, target)


def test_start_lanes_are_the_lanes_the_pose_lies_in(heck):
    from recognizer.baselines.igp2.observed import start_lanes

    x, y = heck.point_at("e2_0", heck.lane("e2_0").length - 0.5)  # 0.5 m before the stop line
    h = heck.heading_at("e2_0", heck.lane("e2_0").length - 0.5)
    near = heck.nearest_lanes([(x, y)], [h])[0]
    assert len(near) > 1 and all(heck.lane(n).is_internal for n in near if n != "e2_0")  # the connectors ahead
    assert start_lanes(heck, x, y, h) == ["e2_0"]  # it is not on them yet
    nw = RoadMap.from_net(networks_dir() / "neuweiler.net.xml")
    x, y = nw.point_at(":j4_2_0", 3.0)
    assert set(start_lanes(nw, x, y, nw.heading_at(":j4_2_0", 3.0))) == {":j4_2_0", ":j4_3_0"}  # the split


def test_resampled_heading_difference_is_the_angle_between_headings_across_pi():
    n = 101
    west = np.stack([-np.arange(n) * 0.25, np.zeros(n)], axis=1)  # 25 m west at 5 m/s
    base = Trajectory.from_path(west, np.full(n, 5.0))
    above = Trajectory(west, np.full(n, 5.0), np.full(n, np.pi - 0.01), base.dt)
    below = Trajectory(west, np.full(n, 5.0), np.full(n, -np.pi + 0.01), base.dt)
    d = resampled_difference(above, n - 1, below, n - 1, 10.0)
    assert d["heading"] * 2 * np.pi == pytest.approx(0.02)  # not 2 pi - 0.02
    wiggle = np.pi + 0.2 * np.sin(np.arange(n) / 10)  # crosses +-pi back and forth
    raw = Trajectory(west, np.full(n, 5.0), np.mod(wiggle + np.pi, 2 * np.pi) - np.pi, base.dt)
    assert resampled_difference(raw, n - 1, Trajectory(west, np.full(n, 5.0), wiggle, base.dt), n - 1,
                                10.0)["heading"] == pytest.approx(0.0, abs=1e-9)
    turns = Trajectory(west, np.full(n, 5.0), np.pi + np.linspace(0, 2 * np.pi, n), base.dt)  # a full circle more
    assert resampled_difference(turns, n - 1, above, n - 1, 10.0)["heading"] == pytest.approx(0.5, abs=0.02)
