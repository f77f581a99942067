"""Turn geometry on known shapes, and the shipped networks' junction speeds against their own radii."""

from __future__ import annotations

import math

import numpy as np
import pytest

from recognizer.map.turns import (CHORD, MIN_TURN_SPEED, TURN_LAT_ACC, arc_length, connection_path, despike,
                                  max_vertex_turn, min_radius, radii, resample, smooth_path, turn_speed, turn_speeds)
from recognizer.scenario import PAPER_SCENARIOS, load_scenario


def arc(radius: float, sweep: float, n: int = 400, start: float = 0.0) -> np.ndarray:
    t = np.linspace(start, start + sweep, n)
    return radius * np.column_stack([np.cos(t), np.sin(t)])


def corner(leg: float = 10.0) -> np.ndarray:
    """An L: east ``leg`` metres, then north ``leg`` metres (a 90-degree kink at (leg, 0))."""
    return np.array([[0.0, 0.0], [leg, 0.0], [leg, leg]])


@pytest.mark.parametrize("radius", [5.0, 12.0, 40.0])
def test_radius_of_a_circular_arc(radius):
    s, r = radii(arc(radius, math.pi / 2))
    assert np.allclose(r[3:-3], radius, rtol=2e-3)
    assert min_radius(arc(radius, math.pi / 2)) == pytest.approx(radius, rel=2e-3)


def test_straight_line_has_no_radius_and_keeps_its_limit():
    line = np.array([[0.0, 0.0], [50.0, 0.0]])
    assert min_radius(line) == math.inf
    assert turn_speed(line, lat_acc=3.0, limit=13.89) == 13.89


def test_turn_speed_follows_the_radius():
    for radius in (4.0, 8.0, 20.0):
        v = turn_speed(arc(radius, math.pi / 2), lat_acc=3.0, limit=13.89)
        assert v == pytest.approx(math.sqrt(3.0 * radius), rel=2e-3)
    assert turn_speed(arc(100.0, 0.5), lat_acc=3.0, limit=13.89) == 13.89  # a gentle bend: the lane's limit
    assert turn_speed(corner(), lat_acc=3.0, limit=13.89) == pytest.approx(math.sqrt(3.0 * CHORD / 2 / math.sqrt(2)),
                                                                          rel=1e-3)  # the kink over the chord
    assert turn_speed(np.array([[0, 0], [1, 0], [1, 1.0]]), lat_acc=0.1, limit=13.89) == MIN_TURN_SPEED


def test_a_kinked_shape_gets_smoothed():
    """The L's 90-degree kink (radius 1.4 m over a 4 m chord) becomes a bend (2.6 m over a 6 m window),
    its ends stay where they were and it leaves and joins its lanes without a kink."""
    raw = corner()
    smooth = smooth_path(raw, before=np.array([1.0, 0.0]), after=np.array([0.0, 1.0]))
    assert min_radius(raw) < 1.5
    assert min_radius(smooth) > 2.4
    assert np.allclose(smooth[0], raw[0]) and np.allclose(smooth[-1], raw[-1])
    assert max_vertex_turn(smooth) < math.radians(10)
    d0, d1 = smooth[1] - smooth[0], smooth[-1] - smooth[-2]
    assert abs(math.atan2(d0[1], d0[0])) < math.radians(3)  # east, as the lane before
    assert abs(math.atan2(d1[1], d1[0]) - math.pi / 2) < math.radians(3)  # north, as the lane after
    assert np.max(np.hypot(*(resample(smooth) - resample(raw)[:len(resample(smooth))]).T)) < 3.0


def test_smoothing_leaves_a_circle_a_circle():
    a = arc(15.0, math.pi / 2)
    s = smooth_path(a)
    assert min_radius(s) == pytest.approx(15.0, rel=0.05)
    assert np.abs(np.hypot(*s.T) - 15.0).max() < 0.35


def test_despike_removes_a_stub_and_keeps_the_ends():
    """An OpenDRIVE import's stub: the shape steps 2 m aside for a few points, then runs on."""
    body = np.column_stack([np.linspace(0, 20, 41), np.zeros(41)])
    spiky = np.vstack([body[:5], [[2.4, -2.0], [2.9, -2.0]], body[6:]])
    clean = despike(spiky)
    assert max_vertex_turn(spiky) > math.radians(60)
    assert max_vertex_turn(clean) <= math.radians(45)
    assert np.abs(clean[:, 1]).max() < 1e-9
    assert np.allclose(clean[0], spiky[0]) and np.allclose(clean[-1], spiky[-1])


def test_arc_length():
    assert arc_length(np.array([[0, 0], [3, 4], [3, 10.0]]))[-1] == pytest.approx(11.0)


def _connections(name: str):
    import sumolib

    net = sumolib.net.readNet(str(load_scenario(name).network_path), withInternal=True)
    for e in net.getEdges(withInternal=False):
        for ln in e.getLanes():
            for c in ln.getOutgoing():
                if c.getViaLaneID():
                    yield net, ln, c


@pytest.mark.parametrize("name", PAPER_SCENARIOS)
def test_internal_lane_speeds_follow_their_radius(name):
    """Every junction connection of the shipped networks is driven at sqrt(TURN_LAT_ACC * R_min)
    (R_min over its internal lanes and the chord into the lanes around them) or at its lane's speed."""
    n = capped = 0
    for net, ln, c in _connections(name):
        path, within, speed = connection_path(net, c)
        want = min(ln.getSpeed(), max(MIN_TURN_SPEED, math.sqrt(TURN_LAT_ACC * min_radius(path, within=within))))
        where = f"{name} {ln.getID()} -> {c.getToLane().getID()}"
        assert speed <= want + 0.011, f"{where}: {speed} > {want}"
        if want < min(ln.getSpeed(), c.getToLane().getSpeed()) - 0.01:  # the turn, not a lane, limits it
            assert speed == pytest.approx(want, abs=0.011), where
            capped += 1
        n += 1
    assert n and capped, f"{name}: no junction connection is limited by its turn"


def test_turn_speeds_at_another_lateral_acceleration():
    """What Simulation sets when a scenario's drivers turn at another lateral acceleration."""
    net_path = load_scenario("heckstrasse").network_path
    at3, at15 = turn_speeds(net_path, 3.0), turn_speeds(net_path, 1.5)
    assert at3.keys() == at15.keys() and at3
    turned = [lid for lid in at3 if at3[lid] < 13.0]
    assert turned
    for lid in turned:
        assert at15[lid] == pytest.approx(max(MIN_TURN_SPEED, at3[lid] / math.sqrt(2)), rel=1e-6)
