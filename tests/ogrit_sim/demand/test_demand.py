"""Traffic demand: routes through every goal, turning shares, sampling, files, flow."""

from __future__ import annotations

import dataclasses
import math
import re
import warnings

import numpy as np
import pytest

from ogrit_sim.demand.generation import DemandError, sample_vehicles, scenario_routes, write_routes
from ogrit_sim.traffic.flow import check_flow
from recognizer.scenario import PAPER_SCENARIOS, ScenarioError, load_scenario


def _net(scenario):
    import sumolib

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return sumolib.net.readNet(str(scenario.network_path), withInternal=True)


def _route_area(net, edge_ids):
    """The lanes a route drives on, junction-internal lanes of its turns included, + 0.5 m."""
    import shapely

    lanes = [l for e in edge_ids for l in net.getEdge(e).getLanes() if l.allows("passenger")]
    for a, b in zip(edge_ids, edge_ids[1:]):
        for conns in net.getEdge(a).getOutgoing()[net.getEdge(b)]:
            via = conns.getViaLaneID()
            while via:
                lane = net.getLane(via)
                lanes.append(lane)
                nxt = lane.getOutgoing()
                via = nxt[0].getViaLaneID() if nxt else ""
    return shapely.union_all([shapely.LineString(l.getShape()).buffer(l.getWidth() / 2 + 0.5) for l in lanes])


@pytest.mark.parametrize("name", PAPER_SCENARIOS)
def test_routes_are_connected_and_cover_every_goal(name):
    import shapely

    sc = load_scenario(name)
    net = _net(sc)
    routes = scenario_routes(sc)
    assert routes, f"{name}: no routes"
    covered = set()
    for entry, rs in routes.items():
        assert sum(r.share for r in rs) == pytest.approx(1.0)
        for r in rs:
            edges = [net.getEdge(e) for e in r.edges]
            assert edges[0].getID() == entry
            for a, b in zip(edges, edges[1:]):
                assert b in a.getOutgoing(), f"{name}: {a.getID()} does not lead to {b.getID()}"
            # starts and ends at a dead end of the map (fringe)
            assert not [i for i in edges[0].getIncoming() if i.getFromNode() != edges[0].getToNode()]
            assert not [o for o in edges[-1].getOutgoing() if o.getToNode() != edges[-1].getFromNode()]
            area = _route_area(net, r.edges)
            for gi, g in enumerate(sc.goals):
                if area.contains(shapely.Point(g.x, g.y)):
                    covered.add(gi)
    missing = sorted(set(range(len(sc.goals))) - covered)
    # rdb7's goal 2 lies 6.1 m from every lane of the published map (ours follows that map):
    # no route can pass it; every other goal of every scenario must be covered.
    off_map = [2] if name == "rdb7" else []
    assert missing == off_map, f"{name}: no route passes goal(s) {missing} and continues to the fringe"


def test_turning_shares_follow_the_goal_priors():
    sc = load_scenario("heckstrasse")
    priors = sc.priors
    for rs in scenario_routes(sc).values():
        assert len(rs) >= 2
        for a in rs:
            for b in rs:
                assert a.share / b.share == pytest.approx(priors[a.goal] / priors[b.goal], rel=1e-9)


def test_uniform_shares_without_priors():
    sc = load_scenario("rdb5")
    assert sc.priors is None
    for rs in scenario_routes(sc).values():
        assert [r.share for r in rs] == pytest.approx([1.0 / len(rs)] * len(rs))


def test_write_routes_deterministic_atomic_sorted(tmp_path):
    sc = load_scenario("bendplatz")
    a = write_routes(sc, tmp_path / "a", duration=300, seed=3).read_bytes()
    b = write_routes(sc, tmp_path / "b", duration=300, seed=3).read_bytes()
    c = write_routes("bendplatz", tmp_path / "c", duration=300, seed=4).read_bytes()
    assert a == b and a != c
    assert [p.name for p in (tmp_path / "a").iterdir()] == ["bendplatz_3.rou.xml"]  # no temp files left
    departs = [float(x) for x in re.findall(rb'depart="([0-9.]+)"', a)]
    assert departs and departs == sorted(departs) and departs[-1] < 300


def test_poisson_rate_and_override():
    sc = load_scenario("heckstrasse")
    rate = sc.demand.rate_veh_h
    n = len(sample_vehicles(sc, duration=36000.0, seed=1)[1])
    expected = rate * 10
    assert abs(n - expected) < 5 * math.sqrt(expected)
    assert len(sample_vehicles(sc, duration=3600.0, seed=1, rate=0.0)[1]) == 0
    n2 = len(sample_vehicles(sc, duration=3600.0, seed=1, rate=2 * rate)[1])
    assert abs(n2 - 2 * rate) < 5 * math.sqrt(2 * rate)


def test_sizes_speeds_and_driver_variability():
    sc = load_scenario("frankenburg")
    cfg = dataclasses.replace(sc.demand, truck_share=0.3)
    sc = dataclasses.replace(sc, demand=cfg)
    drv = sc.drivers
    _, vehicles = sample_vehicles(sc, duration=7200.0, seed=2)
    attrs = [dict(v.vtype) for v in vehicles]
    cars = [a for v, a in zip(vehicles, attrs) if v.cls == "car"]
    trucks = [a for v, a in zip(vehicles, attrs) if v.cls == "truck_bus"]
    share = len(trucks) / len(vehicles)
    assert abs(share - 0.3) < 5 * math.sqrt(0.3 * 0.7 / len(vehicles))
    assert all(4.0 <= a["length"] <= 5.0 and 1.7 <= a["width"] <= 2.0 for a in cars)
    assert all(8.0 <= a["length"] <= 12.0 and a["width"] == 2.5 for a in trucks)  # Frankenburg's lanes are wide
    assert {a["carFollowModel"] for a in attrs} == {"EIDM"} and not any("sigma" in a for a in attrs)
    assert np.mean([a["accel"] for a in trucks]) < np.mean([a["accel"] for a in cars]) - 0.5
    for key, mean, dev in (("speedFactor", drv.speed_factor_mean, drv.speed_factor_dev), ("accel", drv.accel, drv.accel_dev),
                           ("decel", drv.decel, drv.decel_dev), ("tau", drv.tau, drv.tau_dev),
                           ("minGap", drv.min_gap, drv.min_gap_dev), ("treaction", drv.reaction_time, drv.reaction_time_dev),
                           ("jmTimegapMinor", drv.gap_acceptance, drv.gap_acceptance_dev)):
        x = np.array([a[key] for a in cars])  # each driver drawn: normal(mean, dev) clipped at 2.5 deviations
        assert abs(x.mean() - mean) < 0.03 * max(mean, 1.0) and 0.85 * dev < x.std() < 1.02 * dev, key
        assert x.min() >= mean - 2.5 * dev - 1e-9 and x.max() <= mean + 2.5 * dev + 1e-9, key
    assert np.mean([a["tau"] for a in trucks]) > np.mean([a["tau"] for a in cars]) + 0.1
    late = np.mean([a["lcStrategic"] < 0.5 for a in attrs])
    assert abs(late - drv.late_lane_change_share) < 0.05
    lat = np.array([a["latAlignment"] for a in attrs])
    assert 0.15 < lat.std() < drv.lat_variation + 0.02 and len(set(lat.round(3))) > 100


def test_driver_parameters_come_from_the_scenario():
    """The [drivers] table drives the vTypes: doubling a mean doubles what the drivers get."""
    sc = load_scenario("heckstrasse")
    slow = dataclasses.replace(sc, drivers=dataclasses.replace(sc.drivers, tau=2.0, tau_dev=0.0, accel=1.0,
                                                               accel_dev=0.0, speed_factor_mean=0.8))
    attrs = [dict(v.vtype) for v in sample_vehicles(slow, duration=1800.0, seed=3)[1] if v.cls == "car"]
    assert {a["tau"] for a in attrs} == {2.0} and {a["accel"] for a in attrs} == {1.0}
    assert abs(np.mean([a["speedFactor"] for a in attrs]) - 0.8) < 0.03


def test_trucks_no_wider_than_the_narrowest_lane_of_their_route():
    """rdb6's two-lane ring has 2.24 m lanes: a 2.5 m truck straddled two lanes and jammed the ring."""
    from ogrit_sim.demand.generation import WIDTH_CLEARANCE, load_net, route_min_width

    sc = load_scenario("rdb6")
    sc = dataclasses.replace(sc, demand=dataclasses.replace(sc.demand, truck_share=0.5))
    flat, vehicles = sample_vehicles(sc, duration=3600.0, seed=1)
    net = load_net(sc)
    narrow = [route_min_width(net, r.edges) for r in flat]
    assert min(narrow) < 2.5  # the ring
    trucks = [(v, dict(v.vtype)) for v in vehicles if v.cls == "truck_bus"]
    assert trucks and all(a["width"] <= narrow[v.route] - WIDTH_CLEARANCE + 1e-9 for v, a in trucks)
    assert any(a["width"] < 2.5 for _, a in trucks)


def test_bad_input_errors(tmp_path):
    sc = load_scenario("heckstrasse")
    with pytest.raises(DemandError, match="duration"):
        sample_vehicles(sc, duration=-1.0, seed=0)
    with pytest.raises(DemandError, match="insertion rate"):
        sample_vehicles(sc, duration=10.0, seed=0, rate=float("nan"))
    with pytest.raises(ScenarioError, match="unknown scenario"):
        write_routes("atlantis", tmp_path, duration=10, seed=0)
    gone = dataclasses.replace(sc, network=str(tmp_path / "missing.net.xml"))
    with pytest.raises(FileNotFoundError, match="heckstrasse"):
        scenario_routes(gone)


@pytest.mark.parametrize("name", ("heckstrasse", "bendplatz", "frankenburg", "neuweiler"))
def test_parked_vehicles_are_kerbside_and_off_the_lanes(name):
    import shapely

    from recognizer.frame import Frame

    sc = load_scenario(name)
    pv = sc.demand.parked_vehicles
    assert len(pv) >= 3
    n = len(pv)
    f = Frame(0.0, np.array([f"p{i}" for i in range(n)], dtype=object), np.array([p.x for p in pv]),
              np.array([p.y for p in pv]), np.array([p.heading for p in pv]), np.zeros(n), np.zeros(n),
              np.array([p.length for p in pv]), np.array([p.width for p in pv]),
              np.array(["parked"] * n, dtype=object), np.array([""] * n, dtype=object))
    boxes = shapely.polygons(f.corners())
    net = _net(sc)
    lanes = shapely.union_all([shapely.LineString(l.getShape()).buffer(l.getWidth() / 2, cap_style="flat")
                               for e in net.getEdges(withInternal=True) for l in e.getLanes()
                               if len(l.getShape()) > 1])
    buildings = shapely.union_all([shapely.Polygon(b) for b in sc.buildings])
    for i, box in enumerate(boxes):
        assert not box.intersects(lanes), f"{name}: parked vehicle {i} blocks a lane"
        assert not box.intersects(buildings), f"{name}: parked vehicle {i} stands in a building"
        assert box.distance(lanes) < 1.5, f"{name}: parked vehicle {i} is not at the kerb"


@pytest.mark.sumo
def test_demand_flows_without_gridlock():
    r = check_flow("heckstrasse", duration=600.0, seed=0)
    assert r.ok and r.teleports == 0 and r.backlog == 0
    assert r.departed == r.loaded > 50
    # the rest are still driving at the end: no more than ever drove at once (the approaches reach
    # 120 m beyond the recorded area, so a route takes ~20 s longer than the map's roads alone)
    assert r.departed - r.arrived <= r.max_running


def test_neuweiler_right_turners_mostly_take_the_slip_roads():
    """Two kinds of slip road at Neuweiler: a branch off the entry road (e.g. west), and a road
    of its own from the map's edge (e.g. east). Either way only 1 - slip_road_share of the
    drivers bound for the first exit go through the ring."""
    import sumolib

    from ogrit_sim.demand.generation import entry_weights

    sc = load_scenario("neuweiler")
    net = sumolib.net.readNet(str(sc.network_path))
    ring = {e for r in net.getRoundabouts() for e in r.getEdges()}
    routes, weights = scenario_routes(sc), entry_weights(sc)
    share = sc.demand.slip_road_share
    branch, own = 0, 0
    for entry, rs in routes.items():
        slip = [r for r in rs if not ring.intersection(r.edges)]
        through = [r for r in rs if ring.intersection(r.edges)]
        if slip and through:  # a branch: its drivers leave the map without passing a goal
            branch += 1
            first_exit = min(through, key=lambda r: len(ring.intersection(r.edges)))
            assert slip[0].share == pytest.approx(share / (1 - share) * first_exit.share)
            assert slip[0].goal is None and weights[entry] == 1.0
        elif slip:  # a slip road of its own: a share of another entry's drivers arrive here
            own += 1
            assert len(rs) == 1 and 0.0 < weights[entry] < 1.0
    assert branch == 2 and own == 2
    assert sum(weights.values()) == pytest.approx(4.0)  # the four arms' traffic, redistributed


@pytest.mark.sumo
@pytest.mark.slow
def test_rdb6_ring_does_not_gridlock():
    """With seed 1, rdb6's ring used to lock up for good after ~5 min (over 110 vehicles
    standing); the bridge's default junction-blocker and teleport settings clear it."""
    from ogrit_sim.bridge.simulation import Simulation

    with Simulation("rdb6", seed=1, demand=600.0) as sim:
        stopped = []
        for f in sim.frames(600.0):
            if f.frame % 250 == 0:
                moving = f.cls != "parked"
                stopped.append(int((f.speed[moving] < 0.1).sum()))
    assert max(stopped[-5:]) < 15, stopped
