"""Traffic demand of a scenario: routes, Poisson arrivals and driver variability.

Routes run from every *entry* (a car edge starting at a dead-end node on the rim of the
map) through every scenario goal it can reach on to the map's fringe. A goal's edge is
the nearest car edge (within 5 m of the goal point) that some entry reaches and that
leads on to an exit; sumolib shortest paths (vClass passenger) join the pieces. The
turning shares at an entry follow the scenario goals' ``prior`` (uniform when the file
gives none); U-turn routes are left out. Arrivals are Poisson per entry with the
scenario's ``insertion_rate`` [veh/h] split evenly over the entries.

Every vehicle gets its own ``vType`` sampled from realistic distributions: cars 4.0-5.0 m
x 1.7-2.0 m, trucks/buses 8-12 m x 2.5 m with lower acceleration; speed factor spread,
Krauss ``sigma``, ``impatience``, a lateral offset in the lane (sublane model,
``latAlignment`` [m]), ``lcSublane``/``maxSpeedLat``, and a share of drivers that change
lane late (low ``lcStrategic``, high ``lcAssertive``), so the goal is not readable from
the lane alone (``lcPushy``/``lcImpatience`` keep sublane changers from deadlocking).
Same seed -> byte-identical file. Parked vehicles (``DemandConfig.parked_vehicles``) are
not SUMO vehicles: :class:`ogrit_sim.sim.Simulation` adds them to every Frame.
:func:`ogrit_sim.flow.check_flow` is the gridlock check (teleports, backlog, throughput).

>>> from recognizer.scenario import load_scenario
>>> routes = scenario_routes(load_scenario("heckstrasse"))
>>> sorted({r.goal for rs in routes.values() for r in rs})
[0, 1, 2]
"""

from __future__ import annotations

import functools
import math
import warnings
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from recognizer.atomic import write_text
from recognizer.graph import shortest_path
from recognizer.netfile import read_net
from recognizer.scenario import DemandConfig, Scenario, load_scenario
from recognizer.errors import OgritSimError

BOUNDARY_TOLERANCE = 12.0  # [m] a dead-end node this close to the network's hull is an entry/exit
GOAL_EDGE_RADIUS = 5.0  # [m] search radius for the edge of a goal point


class DemandError(OgritSimError, ValueError):
    """The demand of a scenario cannot be built (no entries, no routes, bad parameters)."""


@dataclass(frozen=True)
class DemandRoute:
    """A route from an entry through scenario goal ``goal`` (index, or None) to the fringe."""

    entry: str
    edges: tuple[str, ...]
    goal: int | None
    share: float  # probability of this route among the entry's routes


@dataclass(frozen=True)
class VehicleSpec:
    """One vehicle of the demand: departure [s], route and its sampled vType attributes."""

    id: str
    depart: float
    route: int  # index into the flat route list
    cls: str  # "car" | "truck_bus"
    vtype: tuple[tuple[str, str], ...]
    depart_pos_lat: float  # [m] from the lane centre, + = left


# --------------------------------------------------------------------------- network analysis

def _read_net(path: str, mtime: float):
    return read_net(path, internal=False)


def load_net(scenario: Scenario):
    """The scenario's network as a ``sumolib.net.Net`` (cached per file and mtime)."""
    p = scenario.network_path
    if not p.exists():
        raise FileNotFoundError(f"{p}: network of scenario {scenario.name!r} does not exist")
    return _read_net(str(p), p.stat().st_mtime)


def _car_edges(net) -> list:
    return [e for e in net.getEdges() if e.allows("passenger") and e.getFunction() != "internal"]


def _dead_end(node) -> bool:
    nbrs = {e.getFromNode().getID() for e in node.getIncoming()} | {e.getToNode().getID() for e in node.getOutgoing()}
    return len(nbrs) <= 1


def _hull(net):
    import shapely

    pts = np.concatenate([np.asarray(l.getShape()) for e in net.getEdges() for l in e.getLanes()])
    return shapely.MultiPoint(pts).convex_hull.exterior


def boundary_edges(net) -> tuple[list[str], list[str]]:
    """(entry edge ids, exit edge ids): car edges starting / ending at a dead-end node on the map's rim."""
    import shapely

    hull = _hull(net)

    def on_rim(node) -> bool:
        return _dead_end(node) and hull.distance(shapely.Point(node.getCoord()[:2])) <= BOUNDARY_TOLERANCE

    cars = _car_edges(net)
    entries = sorted(e.getID() for e in cars if on_rim(e.getFromNode()))
    exits = sorted(e.getID() for e in cars if on_rim(e.getToNode()))
    return entries, exits


def goal_edges(net, scenario: Scenario) -> list[tuple[str, ...]]:
    """Per scenario goal, the car edges within 5 m of its point, nearest first (true distance [m])."""
    import shapely

    lanes = [l for e in _car_edges(net) for l in e.getLanes() if l.allows("passenger")]
    lines = np.array([shapely.LineString(np.asarray(l.getShape())[:, :2]) for l in lanes], dtype=object)
    out = []
    for g in scenario.goals:
        d = shapely.distance(lines, shapely.Point(g.x, g.y))
        out.append(tuple(dict.fromkeys(lanes[i].getEdge().getID() for i in np.argsort(d, kind="stable")
                                       if d[i] <= GOAL_EDGE_RADIUS)))
    return out


def _is_u_turn(net, edges: list) -> bool:
    seen = set()
    for e in edges:
        key = (e.getFromNode().getID(), e.getToNode().getID())
        if key[::-1] in seen:
            return True
        seen.add(key)
    return False


def _path(net, a, b) -> list | None:
    if a is b:
        return [a]
    p, _ = net.getShortestPath(a, b, vClass="passenger")
    return list(p) if p else None


def _route_through(net, entry, goal_edge, exits) -> list | None:
    head = _path(net, entry, goal_edge)
    if head is None:
        return None
    if goal_edge in exits:
        return head
    tails = [t for t in (_path(net, goal_edge, x) for x in exits) if t]
    if not tails:
        return None
    tail = min(tails, key=lambda t: sum(e.getLength() for e in t))
    return head + tail[1:]


@functools.lru_cache(maxsize=32)
def _routes_cached(scenario: Scenario, mtime: float) -> dict[str, tuple[DemandRoute, ...]]:
    return _demand_cached(scenario, mtime)[0]


@functools.lru_cache(maxsize=32)
def _demand_cached(scenario: Scenario, mtime: float) -> tuple[dict[str, tuple[DemandRoute, ...]], dict[str, float]]:
    net = load_net(scenario)
    entries, exits = boundary_edges(net)
    if not entries or not exits:
        raise DemandError(f"{scenario.network_path}: no entry or exit edges found on the map's rim "
                          f"(entries {entries}, exits {exits})")
    exit_objs = [net.getEdge(x) for x in exits]  # sorted: ties between exits break the same way every run
    priors = scenario.priors or tuple(1.0 for _ in scenario.goals)
    found: dict[str, dict[tuple[str, ...], list]] = {e: {} for e in entries}
    for gi, cands in enumerate(goal_edges(net, scenario)):
        hits: dict[str, tuple[str, ...]] = {}
        for ge in cands:  # the nearest edge some entry reaches (and leaves to the fringe) is the goal's
            for eid in entries:
                r = _route_through(net, net.getEdge(eid), net.getEdge(ge), exit_objs)
                if r and not _is_u_turn(net, r):
                    hits[eid] = tuple(e.getID() for e in r)
            if hits:
                break
        for eid, key in hits.items():
            slot = found[eid].setdefault(key, [gi, 0.0])  # a route shared by two goals keeps the first
            slot[1] += max(float(priors[gi]), 1e-3)
    weights = {eid: 1.0 for eid, rs in found.items() if rs}  # relative arrival rate of each entry
    if scenario.slip_road_goals:
        _add_slip_roads(net, scenario, found, exit_objs)
        weights.update(_add_slip_entries(net, scenario, found))
    routes: dict[str, tuple[DemandRoute, ...]] = {}
    for eid, rs in found.items():
        if rs:
            total = sum(w for _, w in rs.values())
            routes[eid] = tuple(DemandRoute(eid, k, gi, w / total) for k, (gi, w) in rs.items())
    if not routes:
        raise DemandError(f"scenario {scenario.name!r}: no entry of {scenario.network_path.name} reaches a goal")
    return routes, weights


def _ring_edges(net) -> set[str]:
    return {e for r in net.getRoundabouts() for e in r.getEdges()}


def _first_exit(rs: dict[tuple[str, ...], list], ring: set[str], goals) -> tuple[str, ...] | None:
    """The route through the ring with the fewest ring edges to a goal listed in ``goals``."""
    via_ring = [(sum(e in ring for e in key), key) for key, (gi, _) in rs.items()
                if gi in goals and ring.intersection(key)]
    return min(via_ring)[1] if via_ring else None


def _add_slip_entries(net, scenario: Scenario, found: dict[str, dict[tuple[str, ...], list]]) -> dict[str, float]:
    """Where the slip road to an entry's first exit is a road of its own that starts at the
    map's edge (an entry that reaches no goal through the ring), ``slip_road_share`` of that
    entry's first-exit drivers arrive on the slip road instead. Returns the changed entry
    weights (relative arrival rates: the entry keeps ``1 - f``, the slip road gets ``f``)."""
    ring = _ring_edges(net)
    share = float(scenario.demand.slip_road_share)
    weights: dict[str, float] = {}
    idle = [e for e, rs in found.items() if not rs]
    for eid, rs in list(found.items()):
        first = _first_exit(rs, ring, scenario.slip_road_goals) if rs else None
        if first is None or any(not ring.intersection(k) for k in rs):  # none, or it has its own slip road
            continue
        for other in idle:
            alt = _path_avoiding(net, net.getEdge(other), net.getEdge(first[-1]), ring)
            if alt is None or found[other]:
                continue
            gi, w = rs[first]
            total = sum(v for _, v in rs.values())
            moved = w * share / total  # fraction of the entry's drivers
            rs[first][1] = w * (1.0 - share)
            found[other][tuple(e.getID() for e in alt)] = [gi, 1.0]
            weights[eid], weights[other] = 1.0 - moved, moved
            break
    return weights


def entry_weights(scenario: Scenario) -> dict[str, float]:
    """Relative arrival rate of each entry of :func:`scenario_routes` (1 for plain entries)."""
    p = scenario.network_path
    if not p.exists():
        raise FileNotFoundError(f"{p}: network of scenario {scenario.name!r} does not exist")
    return dict(_demand_cached(scenario, p.stat().st_mtime)[1])


def _path_avoiding(net, a, b, avoid: set[str]) -> list | None:
    """Shortest edge path from edge ``a`` to edge ``b`` that uses none of the edges in ``avoid``."""
    def steps(e):
        return [(n, e.getLength()) for n in e.getOutgoing()
                if n.getID() not in avoid and n.allows("passenger")]

    return shortest_path(a, b, steps)


def _add_slip_roads(net, scenario: Scenario, found: dict[str, dict[tuple[str, ...], list]],
                    exits: list) -> None:
    """Right-turners at a roundabout with slip roads rarely take the first exit through the
    ring: where an entry's route to its first exit (the route through the ring with the
    fewest ring edges, to a goal listed in ``slip_road_goals``) has a ring-free alternative
    to the map's edge (the slip road), ``demand.slip_road_share`` of its drivers take that.
    A slip-road route keeps the goal only if it passes the goal's edge (else goal None: such
    vehicles are traffic and occluders, not targets)."""
    ring = {e for r in net.getRoundabouts() for e in r.getEdges()}
    if not ring:
        return
    share = float(scenario.demand.slip_road_share)
    for eid, rs in found.items():
        via_ring = [(sum(e in ring for e in key), key) for key, (gi, _) in rs.items()
                    if gi in scenario.slip_road_goals and ring.intersection(key)]
        if not via_ring:
            continue
        _, first_exit = min(via_ring)
        alts = [p for p in (_path_avoiding(net, net.getEdge(eid), x, ring) for x in exits) if p]
        if not alts:
            continue
        alt = min(alts, key=lambda p: sum(e.getLength() for e in p))
        alt_key = tuple(e.getID() for e in alt)
        if alt_key in rs:
            continue
        gi, w = rs[first_exit]
        rs[first_exit][1] = w * (1.0 - share)
        rs[alt_key] = [gi if first_exit[-1] in alt_key else None, w * share]


def scenario_routes(scenario: Scenario) -> dict[str, tuple[DemandRoute, ...]]:
    """Routes per entry edge id (cached per scenario and network file)."""
    p = scenario.network_path
    if not p.exists():
        raise FileNotFoundError(f"{p}: network of scenario {scenario.name!r} does not exist")
    return _routes_cached(scenario, p.stat().st_mtime)


# --------------------------------------------------------------------------- vehicle sampling

def _clip_normal(rng, mean: float, std: float, lo: float, hi: float) -> float:
    return float(np.clip(rng.normal(mean, std), lo, hi))


def _vtype(rng: np.random.Generator, cfg: DemandConfig, truck: bool) -> tuple[str, dict[str, float | str]]:
    """Sample one vehicle's vType attributes (SI units)."""
    sf = _clip_normal(rng, cfg.speed_factor_mean - (0.1 if truck else 0.0), cfg.speed_factor_std, 0.6, 1.5)
    if truck:
        vclass = "bus" if rng.random() < 0.4 else "truck"
        a = {"vClass": vclass, "length": float(rng.uniform(8.0, 12.0)), "width": 2.5,
             "accel": _clip_normal(rng, 1.1, 0.2, 0.7, 1.6), "decel": 4.0, "emergencyDecel": 7.0,
             "minGap": _clip_normal(rng, 2.5, 0.3, 2.0, 3.5), "tau": _clip_normal(rng, 1.2, 0.2, 0.8, 1.8),
             "color": "0.2,0.4,0.8"}
    else:
        a = {"vClass": "passenger", "length": _clip_normal(rng, 4.5, 0.3, 4.0, 5.0),
             "width": _clip_normal(rng, 1.85, 0.08, 1.7, 2.0), "accel": _clip_normal(rng, 2.6, 0.4, 1.8, 3.5),
             "decel": 4.5, "emergencyDecel": 9.0, "minGap": _clip_normal(rng, 2.0, 0.4, 1.2, 3.0),
             "tau": _clip_normal(rng, 1.0, 0.2, 0.6, 1.6), "color": "0.9,0.8,0.1"}
    late = rng.random() < cfg.late_lane_change_share
    a.update({
        "speedFactor": sf, "speedDev": 0.0, "maxSpeed": max(5.0, cfg.speed_limit * sf * 1.05),
        "sigma": _clip_normal(rng, cfg.sigma, 0.15, 0.0, 1.0),
        "impatience": _clip_normal(rng, cfg.impatience, 0.2, 0.0, 1.0),
        "lcStrategic": float(rng.uniform(0.05, 0.3)) if late else _clip_normal(rng, 1.0, 0.3, 0.5, 2.0),
        "lcAssertive": float(rng.uniform(1.5, 3.0)) if late else _clip_normal(rng, 1.0, 0.15, 0.7, 1.5),
        "lcSpeedGain": float(rng.uniform(0.5, 1.5)), "lcCooperative": float(rng.uniform(0.5, 1.0)),
        "lcSublane": float(rng.uniform(0.2, 0.6)), "maxSpeedLat": _clip_normal(rng, 1.0, 0.25, 0.4, 1.6),
        "minGapLat": 0.4,
        # sublane model: without pushiness/impatience lane changers on multi-lane rings deadlock
        "lcPushy": float(rng.uniform(0.4, 0.8)), "lcImpatience": float(rng.uniform(0.3, 0.7)),
        "lcTimeToImpatience": 5.0,
    })
    lat = float(rng.normal(0.0, cfg.lat_variation)) if cfg.lat_variation > 0 else 0.0
    return ("truck_bus" if truck else "car"), {**a, "latAlignment": lat}


def _entry_min_width(scenario: Scenario, entry: str) -> float:
    lanes = [l for l in load_net(scenario).getEdge(entry).getLanes() if l.allows("passenger")]
    return min(l.getWidth() for l in lanes) if lanes else 3.0


def sample_vehicles(scenario: Scenario, *, duration: float, seed: int, rate: float | None = None,
                    ) -> tuple[list[DemandRoute], list[VehicleSpec]]:
    """The flat route list and the vehicles departing in [0, duration) [s], in depart order."""
    cfg = scenario.demand
    rate = cfg.insertion_rate if rate is None else float(rate)
    if not (rate >= 0 and math.isfinite(rate)):
        raise DemandError(f"scenario {scenario.name!r}: insertion rate must be >= 0 veh/h, got {rate!r}")
    if not (duration >= 0 and math.isfinite(duration)):
        raise DemandError(f"scenario {scenario.name!r}: duration must be >= 0 s, got {duration!r}")
    routes = scenario_routes(scenario)
    weights = entry_weights(scenario)
    flat = [r for e in sorted(routes) for r in routes[e]]
    per_entry = rate / 3600.0 / sum(weights.values())  # [veh/s] for an entry of weight 1
    rng = np.random.default_rng(seed)
    events: list[tuple[float, int, int]] = []
    for ei, entry in enumerate(sorted(routes)):
        idx = [i for i, r in enumerate(flat) if r.entry == entry]
        p = np.array([flat[i].share for i in idx])
        t = 0.0
        entry_rate = per_entry * weights[entry]
        while entry_rate > 0:
            t += float(rng.exponential(1.0 / entry_rate))
            if t >= duration:
                break
            events.append((round(t, 2), ei, int(idx[rng.choice(len(idx), p=p / p.sum())])))
    events.sort()
    net = load_net(scenario)
    allowed = {(ri, vc): all(net.getEdge(e).allows(vc) for e in flat[ri].edges)
               for ri in {ri for _, _, ri in events} for vc in ("truck", "bus")}
    widths = {r.entry: _entry_min_width(scenario, r.entry) for r in flat}
    vehicles = []
    for n, (t, _, ri) in enumerate(events):
        cls, attrs = _vtype(rng, cfg, rng.random() < cfg.truck_share)
        if cls == "truck_bus" and not allowed[(ri, attrs["vClass"])]:
            cls, attrs = _vtype(rng, cfg, False)  # the route is closed to trucks/buses
        half_free = max(0.0, (widths[flat[ri].entry] - float(attrs["width"])) / 2 - 0.2)
        lat = float(np.clip(attrs["latAlignment"], -half_free, half_free))
        attrs["latAlignment"] = lat
        vehicles.append(VehicleSpec(str(n), t, ri, cls, tuple(attrs.items()), lat))
    return flat, vehicles


# --------------------------------------------------------------------------- writing

def _fmt(v) -> str:
    return f"{v:.4g}" if isinstance(v, float) else str(v)


def routes_xml(scenario: Scenario, *, duration: float, seed: int, rate: float | None = None) -> str:
    """The ``.rou.xml`` text of the demand (see :func:`write_routes`)."""
    flat, vehicles = sample_vehicles(scenario, duration=duration, seed=seed, rate=rate)
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f"<!-- ogrit-sim demand: scenario={scenario.name} seed={seed} duration={duration} "
             f"rate={scenario.demand.insertion_rate if rate is None else rate} veh/h -->",
             '<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
             'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">']
    for v in vehicles:
        attrs = " ".join(f"{k}={quoteattr(_fmt(x))}" for k, x in v.vtype)
        lines.append(f'    <vType id="t{v.id}" {attrs}/>')
    for i, r in enumerate(flat):
        lines.append(f'    <route id="r{i}" edges={quoteattr(" ".join(r.edges))}/>'
                     f'  <!-- goal {r.goal} share {r.share:.3f} -->')
    for v in vehicles:
        lines.append(f'    <vehicle id="{v.id}" type="t{v.id}" route="r{v.route}" depart="{v.depart:.2f}" '
                     f'departLane="best" departSpeed="max" departPosLat="{v.depart_pos_lat:.3f}"/>')
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


def uncovered_goals(scenario: Scenario) -> list[int]:
    """Indices of the scenario goals that no demand route passes (a network problem)."""
    covered = {r.goal for rs in scenario_routes(scenario).values() for r in rs}
    return [i for i in range(len(scenario.goals)) if i not in covered]


def write_routes(scenario: Scenario | str, out_dir: str | Path, *, duration: float, seed: int,
                 rate: float | None = None) -> Path:
    """Write ``<scenario>_<seed>.rou.xml`` into ``out_dir`` (atomically) and return its path.

    Args:
        scenario: a :class:`Scenario` or a scenario name.
        duration: [s] vehicles depart in [0, duration).
        seed: seed of all sampling (numpy ``default_rng``).
        rate: total insertion rate [veh/h]; default the scenario's ``demand.insertion_rate``.

    Warns (``UserWarning``) when some scenario goal is not reachable on the network.
    """
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    missing = uncovered_goals(scenario)
    if missing:
        warnings.warn(f"scenario {scenario.name!r}: no route passes goal(s) {missing} on "
                      f"{scenario.network_path.name}", stacklevel=2)
    text = routes_xml(scenario, duration=duration, seed=seed, rate=rate)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"{scenario.name}_{seed}.rou.xml"
    return write_text(path, text)
