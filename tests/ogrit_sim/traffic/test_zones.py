"""Where samples lie on a shipped network: junction areas and offsets from the lane centre."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ogrit_sim.traffic.zones import RING_MARGIN, NetworkZones
from recognizer.scenario import load_scenario

sumolib = pytest.importorskip("sumolib")


def _lane(name: str, lane_id: str):
    net = sumolib.net.readNet(str(load_scenario(name).network_path), withInternal=True)
    return net, np.asarray(net.getLane(lane_id).getShape())[:, :2]


def test_junction_area_of_a_t_junction():
    zones = NetworkZones.from_net(load_scenario("heckstrasse").network_path)
    net, _ = _lane("heckstrasse", "e1_0")
    centre = np.array([net.getNode("j3").getCoord()])
    _, arm = _lane("heckstrasse", "e1_0")
    far = arm[:1]  # the arm's start, at the map's edge
    assert zones.in_junction(centre[:, 0], centre[:, 1]).tolist() == [True]
    assert zones.in_junction(far[:, 0], far[:, 1]).tolist() == [False]


def test_roundabout_area_is_the_ring_and_a_margin():
    sc = load_scenario("rdb1")
    zones = NetworkZones.from_net(sc.network_path)
    net = sumolib.net.readNet(str(sc.network_path))
    ring = np.vstack([np.asarray(net.getEdge(e).getLane(0).getShape())[:, :2] for e in net.getRoundabouts()[0].getEdges()])
    c = ring.mean(0)
    r = np.hypot(*(ring - c).T).max()
    pts = c + np.array([[0.0, 0.0], [r + RING_MARGIN - 1.0, 0.0], [r + RING_MARGIN + 4.0, 0.0]])
    assert zones.in_junction(pts[:, 0], pts[:, 1]).tolist()[:2] == [True, True]


def test_lane_offset_is_the_distance_from_the_centre_line_in_the_lane_direction():
    zones = NetworkZones.from_net(load_scenario("heckstrasse").network_path)
    _, shape = _lane("heckstrasse", "e1_0")
    a, q = shape[0], shape[1]
    p = (a + q) / 2
    h = math.atan2(q[1] - a[1], q[0] - a[0])
    normal = np.array([-math.sin(h), math.cos(h)])
    # e1 has two lanes: toward the road's edge (right of lane 0) nothing else is near
    pts = np.array([p, p - 0.4 * normal, p - 2.0 * normal, p - 6.0 * normal])
    off = zones.lane_offset(pts[:, 0], pts[:, 1], np.full(4, h))
    assert off[0] == pytest.approx(0.0, abs=1e-6) and off[1] == pytest.approx(0.4, abs=1e-6)
    assert off[2] == pytest.approx(2.0, abs=1e-6) and np.isnan(off[3])
    backwards = zones.lane_offset(pts[:1, 0], pts[:1, 1], np.array([h + math.pi]))
    assert not backwards[0] == pytest.approx(0.0, abs=1e-3)  # the lane of the other direction is metres away
