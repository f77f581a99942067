"""The realism statistics on tracks whose answer is known (no SUMO, no map: the zones are callables)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest

from ogrit_sim.traffic.realism import (BANDS, FOLLOW_MAX_HEADWAY, HARD_BRAKING, STAT_NAMES, Measured, band,
                                       car_following, checks, combine, following, heading_change, measure,
                                       path_lateral_acceleration, runs, stop_windows, stops, summary, track_gaps, turns,
                                       yaw_rate)

RATE = 25.0  # [Hz]
DESIGN_NAMES = ("lat_acc_junction", "turn_max_lat_acc", "turn_peak_speed", "jerk_abs", "braking", "speed",
                "speed_junction", "yaw_rate", "heading_change_1s", "headway_s", "gap_m", "lane_offset_abs")


@dataclass
class T:
    """A track with the arrays the statistics read."""

    frame: np.ndarray
    x: np.ndarray
    y: np.ndarray
    heading: np.ndarray
    lon_velocity: np.ndarray
    lon_acceleration: np.ndarray
    length: float = 4.5
    width: float = 1.8
    cls: str = "car"
    parked: bool = False


def circle_track(speed: float, radius: float, seconds: float = 20.0, start_frame: int = 0) -> T:
    """Counter-clockwise around a circle of ``radius`` [m] about the origin at ``speed`` [m/s]."""
    n = int(seconds * RATE)
    t = np.arange(n) / RATE
    phi = speed * t / radius
    return T(np.arange(start_frame, start_frame + n), radius * np.cos(phi), radius * np.sin(phi), phi + math.pi / 2,
             np.full(n, speed), np.zeros(n))


def line_track(x0: float, speed, acc=0.0, seconds: float = 10.0, y: float = 0.0, frames=None) -> T:
    n = int(seconds * RATE)
    t = np.arange(n) / RATE
    v = np.maximum(speed + acc * t, 0.0)
    x = x0 + np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 / RATE)])
    a = np.where(v > 0, acc, 0.0)
    return T(np.arange(n) if frames is None else frames, x, np.full(n, y), np.zeros(n), v, a)


def nowhere(x, y):
    return np.zeros(len(x), dtype=bool)


def everywhere(x, y):
    return np.ones(len(x), dtype=bool)


def no_offset(x, y, h):
    return np.zeros(len(x))


def test_every_statistic_has_a_band_and_the_design_names_are_there():
    assert set(DESIGN_NAMES) <= set(STAT_NAMES)
    assert len(set(b.stat for b in BANDS)) == len(BANDS)
    for b in BANDS:
        assert b.low < b.high and b.quantity in ("median", "p5", "p95", "p99", "share") and b.source


def test_summary_quantiles():
    s = summary(np.arange(101.0))
    assert (s["median"], s["p5"], s["p95"], s["p99"], s["n"]) == (50.0, 5.0, 95.0, 99.0, 101)
    assert summary(np.array([np.nan]))["n"] == 0 and summary(np.zeros(0))["median"] is None


@pytest.mark.parametrize("speed, radius", [(5.0, 10.0), (8.0, 25.0), (3.0, 6.0)])
def test_circle_gives_v_squared_over_r(speed, radius):
    tr = circle_track(speed, radius)
    m = measure([tr], RATE, everywhere, no_offset)
    want = speed ** 2 / radius
    for name in ("lat_acc", "lat_acc_junction", "lat_acc_curvature"):
        assert m.stats()[name]["median"] == pytest.approx(want, rel=1e-3), name
    assert m.stats()["yaw_rate"]["median"] == pytest.approx(speed / radius, rel=1e-3)
    assert m.stats()["heading_change_1s"]["median"] == pytest.approx(speed / radius, rel=1e-3)
    assert m.stats()["jerk_abs"]["p95"] == pytest.approx(0.0, abs=1e-9)
    assert m.stats()["speed_junction"]["median"] == pytest.approx(speed)
    assert m.track_gaps == 0 and m.vehicles == 1


def test_yaw_rate_across_the_wrap_and_path_curvature_sign():
    t = np.arange(100) / RATE
    h = (np.pi - 0.2) + 0.5 * t  # crosses +pi
    wrapped = (h + np.pi) % (2 * np.pi) - np.pi
    assert np.allclose(yaw_rate(t, wrapped), 0.5)
    tr = circle_track(5.0, 10.0)
    lat = path_lateral_acceleration(tr.frame / RATE, tr.x, -tr.y)  # mirrored: clockwise
    assert np.median(lat) == pytest.approx(-2.5, rel=1e-3)


def test_constant_braking_and_the_hard_braking_share():
    soft = line_track(0.0, 12.0, acc=-2.0, seconds=5.0)
    m = measure([soft], RATE, nowhere, no_offset)
    assert m.stats()["braking"]["p5"] == pytest.approx(-2.0) and m.shares["hard_braking"] == 0.0
    hard = line_track(100.0, 12.0, acc=-4.5, seconds=2.0, y=50.0)
    m = measure([soft, hard], RATE, nowhere, no_offset)
    n_soft, n_hard = int(np.sum(soft.lon_velocity >= 1.0)), int(np.sum(hard.lon_velocity >= 1.0))
    assert m.shares["hard_braking"] == pytest.approx(n_hard / (n_soft + n_hard), abs=1e-4)
    assert -4.5 <= HARD_BRAKING


def test_jerk_of_a_ramp_and_of_noise():
    n = 250
    t = np.arange(n) / RATE
    tr = line_track(0.0, 5.0, seconds=n / RATE)
    tr.lon_acceleration = 0.5 * t  # jerk 0.5 m/s^3
    m = measure([tr], RATE, nowhere, no_offset)
    assert m.stats()["jerk_abs"]["median"] == pytest.approx(0.5, rel=1e-6)
    noisy = line_track(0.0, 10.0, seconds=n / RATE)
    noisy.lon_acceleration = np.where(np.arange(n) % 2, 0.5, -0.5)  # the Krauss noise: sign flips every step
    assert measure([noisy], RATE, nowhere, no_offset).stats()["jerk_abs"]["p95"] > 5.0


def test_stops_inside_a_track():
    v = np.concatenate([np.full(50, 5.0), np.zeros(75), np.full(50, 5.0)])  # 3 s stopped between moves
    t = np.arange(len(v)) / RATE
    durations, share = stops(t, v)
    assert durations.tolist() == pytest.approx([3.0]) and share == pytest.approx(75 / 175)
    assert stops(t, np.zeros(len(v)))[0].size == 0  # a track that never moves has no completed stop


def test_following_gap_and_headway():
    lead = line_track(30.0, 10.0)
    follow = line_track(0.0, 10.0)
    frame = np.concatenate([lead.frame, follow.frame])
    ids = np.concatenate([np.zeros(len(lead.frame)), np.ones(len(follow.frame))])
    x = np.concatenate([lead.x, follow.x])
    zeros = np.zeros(len(frame))
    gaps, headways = following(frame, ids, x, zeros, zeros, np.full(len(frame), 10.0), np.full(len(frame), 4.5))
    assert np.allclose(gaps, 25.5) and np.allclose(headways, 2.55)  # 30 m centre to centre - 4.5 m
    side = line_track(30.0, 10.0, y=3.5)  # in the next lane: not a leader
    g2, _ = following(frame, ids, x, np.concatenate([side.y, follow.y]), zeros, np.full(len(frame), 10.0),
                      np.full(len(frame), 4.5))
    assert g2.size == 0
    far = np.concatenate([lead.x + 100.0, follow.x])
    g3, h3 = following(frame, ids, far, zeros, zeros, np.full(len(frame), 10.0), np.full(len(frame), 4.5))
    assert g3.size == 0 or h3.max() <= FOLLOW_MAX_HEADWAY


def test_following_through_measure_counts_every_period():
    m = measure([line_track(30.0, 10.0), line_track(0.0, 10.0)], RATE, nowhere, no_offset)
    assert m.stats()["gap_m"]["median"] == pytest.approx(25.5) and m.stats()["headway_s"]["n"] == 50


def test_turn_through_a_junction():
    """A quarter circle of 10 m radius at 5 m/s inside the junction: one turn, its maximum lateral
    acceleration v^2/R and its apex speed v; a straight passage is no turn."""
    tr = circle_track(5.0, 10.0, seconds=(math.pi / 2) * 10.0 / 5.0)
    h = np.unwrap(tr.heading)
    junction = np.ones(len(h), dtype=bool)
    lat = tr.lon_velocity * yaw_rate(tr.frame / RATE, h)
    max_lat, peak = turns(tr.heading, tr.lon_velocity, lat, junction, tr.lon_velocity >= 1.0)
    assert max_lat.tolist() == pytest.approx([2.5], rel=1e-3) and peak.tolist() == pytest.approx([5.0])
    straight = line_track(0.0, 10.0)
    assert turns(straight.heading, straight.lon_velocity, np.zeros(len(straight.x)),
                 np.ones(len(straight.x), dtype=bool), straight.lon_velocity >= 1.0)[0].size == 0


def test_runs_and_heading_change_with_missing_frames():
    assert runs(np.array([0, 1, 1, 0, 1], dtype=bool)) == [(1, 3), (4, 5)]
    frame = np.concatenate([np.arange(10), np.arange(40, 80)])
    dh = heading_change(frame, np.linspace(0, 1, len(frame)), RATE)
    assert np.isnan(dh[:10]).all() and np.isfinite(dh[10:25]).all()


def test_track_gaps_count_missing_frames_and_jumps():
    tr = line_track(0.0, 10.0)
    assert track_gaps(tr.frame, tr.x, tr.y, tr.lon_velocity, RATE) == 0
    frames = np.concatenate([np.arange(100), np.arange(150, 250)])  # a teleport: 2 s missing
    tr2 = line_track(0.0, 10.0, seconds=len(frames) / RATE, frames=frames)
    assert track_gaps(tr2.frame, tr2.x, tr2.y, tr2.lon_velocity, RATE) == 1
    jumpy = line_track(0.0, 10.0)
    jumpy.y = np.where(np.arange(len(jumpy.y)) >= 120, 3.0, 0.0)  # 3 m sideways in one frame
    assert track_gaps(jumpy.frame, jumpy.x, jumpy.y, jumpy.lon_velocity, RATE) == 1
    assert measure([tr2, jumpy], RATE, nowhere, no_offset).track_gaps == 2


def test_lane_offset_and_which_tracks_count():
    tr = line_track(0.0, 10.0)
    m = measure([tr], RATE, nowhere, lambda x, y, h: np.full(len(x), 0.3))
    assert m.stats()["lane_offset_abs"]["median"] == pytest.approx(0.3)
    assert m.stats()["lane_offset_abs"]["n"] == len(tr.frame) // 5  # every 0.2 s
    parked = line_track(0.0, 0.0)
    parked.parked = True
    walker = line_track(0.0, 1.5)
    walker.cls = "pedestrian"
    assert measure([parked, walker], RATE, nowhere, no_offset).vehicles == 0


def test_checks_and_combine():
    a = measure([circle_track(5.0, 10.0)], RATE, everywhere, no_offset)
    b = measure([line_track(0.0, 10.0, acc=-3.0, seconds=3.0)], RATE, nowhere, no_offset)
    both = combine([a, b])
    assert isinstance(both, Measured) and both.vehicles == 2
    assert len(both.values["speed"]) == len(a.values["speed"]) + len(b.values["speed"])
    result = {bd.stat: ok for bd, _, ok in checks(both.stats(), both.shares)}
    assert result["lat_acc_junction"] is True and result["braking"] is True
    assert band("braking").holds(-4.5) is False and band("braking").holds(None) is None


def test_a_statistic_without_a_band_is_a_typed_one_line_error():
    """``band('nosuch')`` was a bare KeyError, ``bands_json(['nosuch'])`` an empty dict (issue 24)."""
    from ogrit_sim.traffic import UnknownStatisticError, band, bands_json
    from recognizer.errors import OgritSimError

    for call in (lambda: band("nosuch"), lambda: bands_json(["speed", "nosuch"])):
        with pytest.raises(UnknownStatisticError, match="no human reference band for 'nosuch' \\(bands: ") as e:
            call()
        assert isinstance(e.value, OgritSimError) and isinstance(e.value, KeyError) and "\n" not in str(e.value)
    assert set(bands_json(["speed"])) == {"speed"}


def test_steady_following_headway_and_the_standstill_gap_of_a_queue():
    """Steady following at 10 m/s, 15 m bumper to bumper: headway 1.5 s; the same pair stopped 2.5 m
    apart is a queue. A follower closing in fast, or crawling, is not steady following."""
    gap = np.array([15.0, 15.0, 2.5, 2.5, 15.0, 15.0, 30.0])
    v_f = np.array([10.0, 10.0, 0.0, 0.1, 10.0, 3.0, 10.0])
    v_l = np.array([10.0, 9.5, 0.0, 0.0, 7.0, 3.0, 10.0])
    steady, standstill = car_following(gap, v_f, v_l)
    assert steady.tolist() == pytest.approx([1.5, 1.5, 3.0])  # not: closing at 3 m/s, crawling at 3 m/s
    assert car_following(np.array([45.0]), np.array([10.0]), np.array([10.0]))[0].size == 0  # 4.5 s: free, not following
    assert standstill.tolist() == pytest.approx([2.5, 2.5])


def test_car_following_through_measure_from_a_queue_that_moves_off():
    """Two cars stand 2.5 m apart (bumper to bumper) for 4 s and drive off together at 1.5 m/s^2 up to
    10 m/s: the queue gives standstill gaps of 2.5 m; at a constant 10 m/s (the leader 19.5 m ahead
    centre to centre) the headway is 1.5 s."""
    n_stop, n_acc, n_cruise = int(4 * RATE), int(10 / 1.5 * RATE), int(6 * RATE)
    v = np.concatenate([np.zeros(n_stop), 1.5 * np.arange(1, n_acc + 1) / RATE, np.full(n_cruise, 10.0)])
    v = np.minimum(v, 10.0)
    x = np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2 / RATE)])
    a = np.concatenate([[0.0], np.diff(v) * RATE])
    n = len(v)
    lead = T(np.arange(n), x + 7.0 + 12.5 * (v / 10.0), np.zeros(n), np.zeros(n), v, a)  # gap 2.5 m at rest, 15 m at 10 m/s
    follow = T(np.arange(n), x, np.zeros(n), np.zeros(n), v, a)
    m = measure([lead, follow], RATE, nowhere, no_offset)
    st = m.stats()
    queued = int(np.sum((v < 0.3) & (np.arange(n) % 5 == 0)))  # the 0.2 s samples of the two standing (and creeping)
    assert st["standstill_gap_m"]["median"] == pytest.approx(2.5) and st["standstill_gap_m"]["n"] == queued >= n_stop // 5
    assert st["following_headway_s"]["median"] == pytest.approx(1.5)


def test_braking_before_a_stop_and_the_launch_after_it():
    """6 s at 10 m/s, braking at -2.5 m/s^2 to a stop (4 s), 3 s stopped, then 1.8 m/s^2 for 5 s (to 9 m/s):
    the approach window sees -2.5, the launch window 1.8; a stop at the start of a track has no approach,
    and a creep at 1 m/s between stops in a queue neither."""
    acc = np.concatenate([np.zeros(int(6 * RATE)), np.full(int(4 * RATE), -2.5), np.zeros(int(3 * RATE)),
                          np.full(int(5 * RATE), 1.8), np.zeros(int(2 * RATE))])
    v = np.maximum(10.0 + np.concatenate([[0.0], np.cumsum(acc[:-1]) / RATE]), 0.0)
    v[int(10 * RATE):int(13 * RATE)] = 0.0
    t = np.arange(len(v)) / RATE
    approach, launch = stop_windows(t, v, acc)
    assert approach.tolist() == pytest.approx([-2.5]) and launch.tolist() == pytest.approx([1.8])
    late = int(8 * RATE)  # the track starts 2 s before its stop: its approach window is cut, so no value
    approach, launch = stop_windows(t[late:], v[late:], acc[late:])
    assert approach.size == 0 and launch.tolist() == pytest.approx([1.8])
    assert stop_windows(t[:int(11 * RATE)], v[:int(11 * RATE)], acc[:int(11 * RATE)])[0].size == 0  # ends stopped
    gap = np.r_[0:int(2 * RATE), int(10 * RATE):len(t)]  # the frames jump from 2 s to the stop at 10 s: an empty window
    approach, launch = stop_windows(t[gap], v[gap], acc[gap])
    assert approach.size == 0 and launch.tolist() == pytest.approx([1.8])
    creep = np.concatenate([np.full(int(6 * RATE), 1.0), np.zeros(int(3 * RATE)), np.full(int(6 * RATE), 1.0)])
    assert all(w.size == 0 for w in stop_windows(np.arange(len(creep)) / RATE, creep, np.zeros(len(creep))))  # a queue's creep


def test_a_free_speed_is_read_only_where_nothing_holds_the_driver_back():
    """Per track, its top speed outside junctions while moving with nobody within 5 s ahead: a follower 2 s
    behind its leader gives none; a track's junction samples (here faster) and stops do not count."""
    from ogrit_sim.traffic.realism import FREE_MIN_SAMPLES, free_speeds

    n = 10
    track = np.repeat([0, 1, 2], n)
    speed = np.concatenate([np.full(n, 10.0), np.full(n, 10.0), np.r_[np.linspace(8.0, 12.0, n - 3), [0.0, 15.0, 15.0]]])
    outside = np.ones(3 * n, bool)
    outside[-2:] = False  # track 2's last two samples lie in the junction
    follower = np.arange(n, 2 * n)  # track 1's rows follow track 0 at 20 m: 2 s at 10 m/s
    gap = np.full(n, 20.0)
    got = free_speeds(track, speed, outside, follower, gap)
    assert got == pytest.approx([10.0, 12.0])  # track 0; track 1 none; track 2 its outside top, not 15
    far = free_speeds(track, speed, outside, follower, np.full(n, 60.0))  # 6 s behind: free
    assert far == pytest.approx([10.0, 10.0, 12.0])
    few = free_speeds(track[:FREE_MIN_SAMPLES - 1], speed[:FREE_MIN_SAMPLES - 1], outside[:FREE_MIN_SAMPLES - 1],
                      np.zeros(0, int), np.zeros(0))
    assert few.size == 0


def test_measure_takes_the_free_speeds_beside_the_banded_statistics():
    """A leader accelerating from 8 m/s and a follower 2 s behind it at 11 m/s, on one line: the leader's free
    speed is its top speed, the follower has none; in a junction everywhere, neither has one."""
    from ogrit_sim.traffic.realism import CALIBRATION_SAMPLES

    assert "free_speed" in CALIBRATION_SAMPLES and "free_speed" not in STAT_NAMES
    leader, follower = line_track(30.0, 8.0, acc=0.3), line_track(0.0, 11.0)
    follower.x = leader.x - 22.0 - 4.5  # 22 m bumper to bumper, 2 s at 11 m/s
    m = measure([leader, follower], RATE, nowhere, no_offset)
    assert m.values["free_speed"] == pytest.approx([float(leader.lon_velocity.max())], abs=0.1)
    assert measure([leader, follower], RATE, everywhere, no_offset).values["free_speed"].size == 0
