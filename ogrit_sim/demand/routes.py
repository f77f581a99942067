"""The routes of a scenario's demand: entries and exits on the map's rim, goal edges,
shortest routes from every entry through every goal it reaches, and slip roads.

Routes run from every *entry* (a car edge starting at a dead-end node on the rim of the
map) through every scenario goal it can reach on to the map's fringe. A goal's edge is
the nearest car edge (within ``GOAL_EDGE_RADIUS`` of the goal point) that some entry
reaches and that leads on to an exit; sumolib shortest paths (vClass passenger) join the
pieces; U-turn routes are left out. Re-exported by :mod:`ogrit_sim.demand.generation`.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from recognizer.errors import OgritSimError
from recognizer.map import shortest_path
from recognizer.map import read_net
from recognizer.scenario import Scenario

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


def _read_net(path: str, mtime: float):
    return read_net(path, internal=False)


def network_mtime(scenario: Scenario) -> float:
    """The modification time of the scenario's network file (the route caches' key);
    FileNotFoundError naming the file when it is missing."""
    p = scenario.network_path
    if not p.exists():
        raise FileNotFoundError(f"{p}: network of scenario {scenario.name!r} does not exist")
    return p.stat().st_mtime


def load_net(scenario: Scenario):
    """The scenario's network as a ``sumolib.net.Net`` (cached per file and mtime)."""
    mtime = network_mtime(scenario)
    return _read_net(str(scenario.network_path), mtime)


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
    _apply_turning(scenario, found)
    routes: dict[str, tuple[DemandRoute, ...]] = {}
    for eid, rs in found.items():
        if rs:
            total = sum(w for _, w in rs.values())
            routes[eid] = tuple(DemandRoute(eid, k, gi, w / total) for k, (gi, w) in rs.items())
    if not routes:
        raise DemandError(f"scenario {scenario.name!r}: no entry of {scenario.network_path.name} reaches a goal")
    return routes, weights


def _apply_turning(scenario: Scenario, found: dict[str, dict[tuple[str, ...], list]]) -> None:
    """The scenario's ``turning`` shares (per entry, per goal) replace the priors' at those entries: the
    routes to goal g get share ``s[g]`` (renormalised over the goals the entry reaches), split between
    them as before; routes to no goal (a slip road past no goal) keep their share of the entry."""
    for eid, shares in scenario.turning:
        rs = found.get(eid)
        if not rs:
            known = ", ".join(e for e, r in found.items() if r)
            raise DemandError(f"scenario {scenario.name!r}: turning shares for {eid!r}, which is not an entry "
                              f"of {scenario.network_path.name} (entries: {known})")
        total = sum(w for _, w in rs.values())
        free = sum(w for gi, w in rs.values() if gi is None) / total
        per_goal: dict[int, float] = {}
        for gi, w in rs.values():
            if gi is not None:
                per_goal[gi] = per_goal.get(gi, 0.0) + w
        wanted = sum(shares[g] for g in per_goal)
        if not wanted > 0:
            raise DemandError(f"scenario {scenario.name!r}: turning shares of {eid!r} give 0 to every goal it "
                              f"reaches ({sorted(per_goal)})")
        for slot in rs.values():
            gi, w = slot
            if gi is not None:
                slot[1] = (1.0 - free) * shares[gi] / wanted * w / per_goal[gi]
            else:
                slot[1] = w / total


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
    return dict(_demand_cached(scenario, network_mtime(scenario))[1])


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
    ring = _ring_edges(net)
    if not ring:
        return
    share = float(scenario.demand.slip_road_share)
    for eid, rs in found.items():
        first_exit = _first_exit(rs, ring, scenario.slip_road_goals)
        if first_exit is None:
            continue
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
    return _routes_cached(scenario, network_mtime(scenario))
