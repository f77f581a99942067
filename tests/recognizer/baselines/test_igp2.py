"""IGP2 inverse planning on the real Heckstrasse network: known cases with known outcomes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from recognizer.paths import networks_dir
from recognizer.baselines.igp2 import IGP2Error, InversePlanner, ObservedTrajectory, explain
from recognizer.baselines.igp2.planner import Planner
from recognizer.goals.generation import Goal, generate_goals
from recognizer.map.road_map import RoadMap

# e2_0: the south-east arm towards junction j3 (50 m, 13.89 m/s); goals exit-right, straight-on (no u-turn:
# the real junction offers none from that approach).
# e1_0 / e1_1: a two-lane arm; only the left lane e1_1 leads to the exit-left goal.


@pytest.fixture(scope="module")
def heck():
    return RoadMap.from_net(networks_dir() / "heckstrasse.net.xml")


def along(m, lane, s0, s1, v0, accel=0.0, v_min=2.0, dt=0.04):
    """A track along ``lane`` from ``s0`` to ``s1`` [m] starting at ``v0`` [m/s] with constant ``accel``."""
    t, s, v = [0.0], [s0], [v0]
    while s[-1] < s1:
        nv = max(v_min, v[-1] + accel * dt)
        s.append(s[-1] + 0.5 * (v[-1] + nv) * dt)
        v.append(nv)
        t.append(t[-1] + dt)
    xy = np.array([m.point_at(lane, x) for x in s])
    h = np.array([m.heading_at(lane, x) for x in s])
    return np.array(t), xy, h, np.array(v)


def track(m, lane, s0, s1, v0, accel=0.0, visible=None):
    t, xy, h, v = along(m, lane, s0, s1, v0, accel)
    return ObservedTrajectory(t, xy[:, 0], xy[:, 1], h, v, visible)


def lane_change_track(m, lane, nb, s0, s1, v, change):
    n = int((s1 - s0) / v / 0.04) + 1
    t = np.arange(n) * 0.04
    s = s0 + v * t
    a = np.array([m.point_at(lane, x) for x in s])
    b = np.array([m.point_at(nb, x) for x in s])
    w = np.clip((s - change[0]) / (change[1] - change[0]), 0, 1)
    xy = a + (b - a) * (w * w * (3 - 2 * w))[:, None]
    d = np.gradient(xy, axis=0)
    return ObservedTrajectory(t, xy[:, 0], xy[:, 1], np.arctan2(d[:, 1], d[:, 0]), np.full(n, v))


def goals_at(m, tr, i=0):
    return generate_goals(m, float(tr.x[i]), float(tr.y[i]), float(tr.heading[i]))


def prob(res, gtype):
    return float(res.probability[[g.type for g in res.goals].index(gtype)])


# ------------------------------------------------------------------ inference behaviour

@pytest.mark.parametrize("dataset", ["default", "round"])
def test_straight_goal_wins_for_constant_speed_through_the_give_way_zone(heck, dataset):
    tr = track(heck, "e2_0", 5, 49, 10.0)  # never slows down for a turn
    res = InversePlanner(heck, dataset=dataset).infer(tr, goals_at(heck, tr))
    assert not res.reasons and not res.uniform_fallback
    assert abs(sum(res.probability) - 1) < 1e-12
    straight = prob(res, "straight-on")
    assert {g.type for g in res.goals} == {"straight-on", "exit-right"}
    assert straight > prob(res, "exit-right")
    assert res.log_likelihood[[g.type for g in res.goals].index("straight-on")] == pytest.approx(0.0, abs=1e-6)


@pytest.mark.parametrize("reward", ["resampled", "difference"])
def test_slowing_before_the_junction_raises_the_turn(heck, reward):
    ip = InversePlanner(heck, dataset="default", reward=reward)
    const = track(heck, "e2_0", 5, 49, 10.0)
    slow = track(heck, "e2_0", 5, 49, 10.0, accel=-1.2)
    goals = goals_at(heck, const)
    r_const, r_slow = ip.infer(const, goals), ip.infer(slow, goals)
    ratio = [prob(r, "exit-right") / prob(r, "straight-on") for r in (r_const, r_slow)]
    assert ratio[1] > 2 * ratio[0]


@pytest.mark.parametrize("dataset", ["ind", "round", "default"])
def test_lane_change_towards_a_goal_lane_raises_that_goal(heck, dataset):
    ip = InversePlanner(heck, dataset=dataset)
    keep = lane_change_track(heck, "e1_0", "e1_1", 3, 25, 8.0, (1e3, 2e3))
    change = lane_change_track(heck, "e1_0", "e1_1", 3, 25, 8.0, (10.0, 30.0))
    goals = goals_at(heck, keep)
    assert sorted(g.type for g in goals) == ["exit-left", "straight-on"]
    r_keep, r_change = ip.infer(keep, goals), ip.infer(change, goals)
    assert prob(r_change, "exit-left") > prob(r_keep, "exit-left")
    i = [g.type for g in goals].index("exit-left")
    assert r_keep.actions[i][0] == "ChangeLaneLeft"  # still in e1_0: the plan changes lanes first
    assert r_change.actions[i][0].startswith("Exit")  # already in e1_1


def test_hidden_middle_is_filled_by_a_plan(heck):
    ip = InversePlanner(heck, dataset="default")
    full = track(heck, "e2_0", 2, 46, 9.0, accel=-0.8)
    vis = np.ones(len(full), dtype=bool)
    vis[len(full) // 4: len(full) // 2] = False
    hidden = ObservedTrajectory(full.times, full.x, full.y, full.heading, full.speed, vis)
    goals = goals_at(heck, full)
    r_full, r_hidden = ip.infer(full, goals), ip.infer(hidden, goals)
    assert r_hidden.gap_fallbacks == 0 and not r_hidden.reasons
    assert np.all(np.isfinite(r_hidden.probability))
    assert np.max(np.abs(r_hidden.probability - r_full.probability)) < 0.1
    # hidden values are never used: corrupting them changes nothing
    x = full.x.copy()
    x[~vis] += 50.0
    corrupt = ObservedTrajectory(full.times, x, full.y, full.heading, full.speed, vis)
    np.testing.assert_array_equal(ip.infer(corrupt, goals).probability, r_hidden.probability)


def test_deterministic(heck):
    tr = track(heck, "e2_0", 5, 45, 10.0, accel=-1.0)
    goals = goals_at(heck, tr)
    a = InversePlanner(heck, dataset="round").infer(tr, goals)
    ip = InversePlanner(heck, dataset="round")
    b = ip.infer(tr, goals, cache_key="t")
    c = ip.infer(tr, goals, cache_key="t")  # from the cache
    for r in (b, c):
        np.testing.assert_array_equal(a.probability, r.probability)
        np.testing.assert_array_equal(a.log_likelihood, r.log_likelihood)
        assert a.actions == r.actions


def test_first_state_plans_are_cached_per_target(heck, monkeypatch):
    calls = []
    orig = Planner.plan
    monkeypatch.setattr(Planner, "plan", lambda self, *a, **k: calls.append(1) or orig(self, *a, **k))
    ip = InversePlanner(heck, dataset="round")
    t, xy, h, v = along(heck, "e2_0", 5, 45, 10.0)
    goals = goals_at(heck, ObservedTrajectory(t, xy[:, 0], xy[:, 1], h, v))
    counts = []
    for k in (20, 40, 60):  # growing prefixes: the same first state
        before = len(calls)
        ip.infer(ObservedTrajectory(t[:k], xy[:k, 0], xy[:k, 1], h[:k], v[:k]), goals, cache_key="car7")
        counts.append(len(calls) - before)
    assert counts == [2 * len(goals), len(goals), len(goals)]
    ip.clear_cache("car7")
    before = len(calls)
    ip.infer(ObservedTrajectory(t[:20], xy[:20, 0], xy[:20, 1], h[:20], v[:20]), goals, cache_key="car7")
    assert len(calls) - before == 2 * len(goals)


def behind(m, s_values):
    """Goals on e2_0 behind a vehicle driving on it from s = 5 m (e2_0 starts at the map's edge)."""
    return [Goal(*m.point_at("e2_0", s), "straight-on", ("e2_0",)) for s in s_values]


def test_no_reachable_goal_is_uniform_not_nan(heck):
    tr = track(heck, "e2_0", 5, 30, 10.0)
    goals = behind(heck, (0.5, 1.5))
    res = InversePlanner(heck).infer(tr, goals)
    assert res.uniform_fallback
    np.testing.assert_allclose(res.probability, 1 / len(goals))
    assert set(res.reasons) == {0, 1} and all("no plan" in r for r in res.reasons.values())
    assert np.all(res.likelihood == 0) and np.all(np.isinf(res.optimal_cost))
    assert "likelihood 0" in explain(res, 0)


def test_some_goals_unreachable_get_zero(heck):
    tr = track(heck, "e2_0", 5, 30, 10.0)
    ahead = goals_at(heck, tr)
    goals = ahead + behind(heck, (0.5,))
    res = InversePlanner(heck, dataset="round").infer(tr, goals)
    k = len(ahead)
    assert not res.uniform_fallback
    assert set(res.reasons) == {k}
    assert res.probability[k] == 0 and res.probability[:k].sum() == pytest.approx(1.0)


def test_goal_reached_at_the_first_state_is_rejected(heck):
    tr = track(heck, "e2_0", 5, 30, 10.0)
    goals = goals_at(heck, tr)
    near = ObservedTrajectory([0.0, 0.04], [goals[0].x, goals[0].x + 0.1], [goals[0].y, goals[0].y], [0.0, 0.0],
                              [5.0, 5.0])
    res = InversePlanner(heck).infer(near, goals[:1])
    assert res.reasons[0] == "goal already reached at the first observed position"


def test_priors_shift_the_posterior(heck):
    tr = track(heck, "e2_0", 5, 30, 10.0)
    goals = goals_at(heck, tr)
    ip = InversePlanner(heck, dataset="round")
    base = ip.infer(tr, goals)
    pri = np.ones(len(goals))
    pri[0] = 3.0
    skew = ip.infer(tr, goals, priors=pri)
    def odds(r):
        return r.probability[0] / r.probability[1]

    assert odds(skew) == pytest.approx(3 * odds(base), rel=1e-9)
    with pytest.raises(IGP2Error, match="priors"):
        ip.infer(tr, goals, priors=[1.0])


def test_explanation_names_goal_costs_and_terms(heck):
    tr = track(heck, "e2_0", 5, 49, 10.0, accel=-1.0)
    res = InversePlanner(heck, dataset="default", reward="difference").infer(tr, goals_at(heck, tr))
    text = explain(res, 1)
    assert res.goals[1].type in text and f"{res.optimal_cost[1]:.4g}" in text and f"{res.observed_cost[1]:.4g}" in text
    assert "time to goal" in text or "acceleration" in text
    assert set(res.timing_ms) == {"goals", "planning", "smoothing", "likelihood", "total"}


# ------------------------------------------------------------------ input validation

def test_observed_trajectory_validation():
    ok = dict(times=[0, 0.1], x=[0, 1], y=[0, 0], heading=[0, 0], speed=[10, 10])
    ObservedTrajectory(**ok)
    with pytest.raises(IGP2Error, match="speed has 1 entries"):
        ObservedTrajectory(**{**ok, "speed": [1.0]})
    with pytest.raises(IGP2Error, match=r"x\[1\] is not finite"):
        ObservedTrajectory(**{**ok, "x": [0, math.nan]})
    with pytest.raises(IGP2Error, match="must increase"):
        ObservedTrajectory(**{**ok, "times": [0.1, 0.1]})
    with pytest.raises(IGP2Error, match="no sample is visible"):
        ObservedTrajectory(**ok, visible=[False, False])
    with pytest.raises(IGP2Error, match="empty"):
        ObservedTrajectory([], [], [], [], [])


def test_bad_parameters(heck):
    with pytest.raises(IGP2Error, match="dataset"):
        InversePlanner(heck, dataset="highd")
    with pytest.raises(IGP2Error, match="cost term"):
        InversePlanner(heck, weights={"comfort": 1.0})
    with pytest.raises(IGP2Error, match="reward"):
        InversePlanner(heck, reward="max")


def test_from_track_duck_typing():
    class Track:
        times, x, y = np.array([0.0, 0.1]), np.array([0.0, 1.0]), np.zeros(2)
        heading, speed, visible = np.zeros(2), np.full(2, 10.0), np.array([True, False])
    tr = ObservedTrajectory.from_track(Track())
    assert tr.last_visible == 0 and tr.first_visible == 0 and len(tr) == 2
    with pytest.raises(IGP2Error, match="not a track"):
        ObservedTrajectory.from_track(object())


def test_gap_without_a_plan_is_interpolated(heck):
    # the vehicle is seen on e2_0, then (after a hidden second) on e1_0: no plan joins them
    a = track(heck, "e2_0", 5, 15, 10.0)
    b = track(heck, "e1_0", 5, 15, 10.0)
    n = len(a.times)
    t = np.r_[a.times, a.times[-1] + 0.04 * np.arange(1, 26), a.times[-1] + 1.04 + b.times]
    def cat(u, w):
        return np.r_[u, np.full(25, u[-1]), w]

    vis = np.r_[np.ones(n, bool), np.zeros(25, bool), np.ones(len(b.times), bool)]
    tr = ObservedTrajectory(t, cat(a.x, b.x), cat(a.y, b.y), cat(a.heading, b.heading), cat(a.speed, b.speed), vis)
    res = InversePlanner(heck, dataset="round").infer(tr, goals_at(heck, tr, -1))
    assert res.gap_fallbacks == 1 and np.all(np.isfinite(res.probability))


def test_inner_ring_lane_plans_every_exit():
    m = RoadMap.from_net(networks_dir() / "neuweiler.net.xml")
    lane = "e17r_1"  # inner ring lane: exits leave from the outer lane only
    s = 2.0
    x, y = m.point_at(lane, s)
    h = m.heading_at(lane, s)
    goals = generate_goals(m, x, y, h)
    assert goals and all(g.type == "exit-roundabout" for g in goals)
    tr = ObservedTrajectory([0.0, 0.04], [x, x + 0.3 * math.cos(h)], [y, y + 0.3 * math.sin(h)], [h, h], [7.0, 7.0])
    res = InversePlanner(m, dataset="round").infer(tr, goals)
    assert not res.reasons, res.reasons
    assert all(any(a.startswith("ChangeLaneRight") for a in acts) for acts in res.actions)


# ------------------------------------------------------------------ the start lane at a roundabout exit split

@pytest.fixture(scope="module")
def neu():
    return RoadMap.from_net(networks_dir() / "neuweiler.net.xml")


def split_track(m, ip, exit_lane, connector, s_end, offset):
    """A vehicle on the Neuweiler ring (e17r_0) that drives IGP2's own optimal plan to ``exit_lane``
    (positions and speeds at 25 Hz), seen up to ``s_end`` [m] along ``connector``; over the connector
    its centre drifts ``offset`` [m] to the left of the path (heading kept), as a vehicle's centre
    may, so that the other connector of the split is the nearest lane."""
    x0, y0 = m.point_at("e17r_0", 2.0)
    h0 = m.heading_at("e17r_0", 2.0)
    goal = next(g for g in generate_goals(m, x0, y0, h0) if g.exit_lane == exit_lane)
    traj, _, _ = ip.plan((x0, y0, h0, 8.0), goal)
    t_plan = np.cumsum(traj.dt)
    t = np.arange(0.0, t_plan[-1], 0.04)
    x, y, v = (np.interp(t, t_plan, a) for a in (traj.xy[:, 0], traj.xy[:, 1], traj.velocity))
    s = np.array([m.project(connector, p)[0] for p in zip(x, y)])
    k0, k1 = int(np.flatnonzero(s > 0.01)[0]), int(np.flatnonzero(s >= s_end)[0])
    x, y, v, t = x[:k1 + 1], y[:k1 + 1], v[:k1 + 1], t[:k1 + 1]
    d = np.gradient(np.stack([x, y], axis=1), axis=0)
    d /= np.hypot(d[:, 0], d[:, 1])[:, None]
    w = offset * np.clip((np.arange(len(x)) - k0) / (k1 - k0), 0.0, 1.0)
    return ObservedTrajectory(t, x - w * d[:, 1], y + w * d[:, 0], np.arctan2(d[:, 1], d[:, 0]), v)


@pytest.mark.parametrize("s_end", [2.0, 3.0, 5.0, 6.0])
def test_at_an_exit_split_the_exit_taken_is_the_most_probable(neu, s_end):
    # :j4_2_0 leaves the ring towards exit e6r; :j4_3_0 stays on the ring (towards exit e8r next); they
    # overlap for ~7 m. The vehicle drifts over half the way to the ring connector, until that one is the nearest.
    ip = InversePlanner(neu, dataset="round")
    gap = abs(neu.project(":j4_3_0", neu.point_at(":j4_2_0", s_end))[1])
    for frac in (0.55, 0.65, 0.75, 0.85):  # the least drift at which the ring connector is the nearest lane
        tr = split_track(neu, ip, "e6r_0", ":j4_2_0", s_end, frac * gap)
        cur = tr.state(len(tr) - 1)
        if neu.nearest_lanes([cur[:2]], [cur[2]])[0][0] == ":j4_3_0":
            break
    assert neu.nearest_lanes([cur[:2]], [cur[2]])[0][0] == ":j4_3_0"  # the ring connector is the nearest lane
    goals = goals_at(neu, tr, -1)
    res = ip.infer(tr, goals)
    k = [g.exit_lane for g in goals].index("e6r_0")
    assert int(np.argmax(res.probability)) == k, res.pairs()
    assert res.log_likelihood[k] > -0.5  # the plan goes straight out (from the ring connector: once round, ~ -4.5)
    assert res.actions[k] == ("Exit",)


def test_at_an_exit_split_a_vehicle_staying_on_the_ring_gets_the_next_exit(neu):
    ip = InversePlanner(neu, dataset="round")
    tr = split_track(neu, ip, "e8r_0", ":j4_3_0", 5.0, -0.6)  # drifts towards the exit connector
    cur = tr.state(len(tr) - 1)
    assert {":j4_2_0", ":j4_3_0"} <= set(neu.nearest_lanes([cur[:2]], [cur[2]])[0])
    goals = goals_at(neu, tr, -1)
    res = ip.infer(tr, goals)
    assert goals[int(np.argmax(res.probability))].exit_lane == "e8r_0", res.pairs()
