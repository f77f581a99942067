"""Closed-loop cases in SUMO: the ego's fixed route, the scripted vehicle and its timing.

A case of the scenario file (:class:`recognizer.scenario.ClosedLoopCase`) names the ego's route
and two routes of a scripted vehicle that share their approach: one whose junction path
conflicts with the ego's (SUMO's foe matrix, :meth:`recognizer.map.RoadMap.conflicts`) and one
whose path does not. :class:`CasePlan` checks that against the network once and measures the
routes: each route is extended up- and downstream while the road does not branch (so a network
extended beyond the recorded area needs no new case), the *conflict point* is where the ego's
path and the conflicting one cross or merge (arc lengths along both paths), and the distances
from each route's start to it.

The ego enters ``EGO_LEAD`` before its stop line at its lane's speed limit, its approach cleared
of vehicles ahead of it. Each episode (:meth:`CasePlan.schedule`, seeded) draws the scripted
vehicle's route 50/50 and an offset ``delta`` uniform in ``[-MEET_WINDOW, MEET_WINDOW]`` [s], and
times its insertion (during the warm-up, at the start of its long approach) so that,
driving its lanes' speed limits, it reaches the conflict point ``delta`` after the ego would,
driving unimpeded (the policies' own go profile, :func:`ogrit_sim.env.policies.go_times`). The
non-conflicting route is timed with the conflicting route's conflict point, so the two are
indistinguishable until they part. The companion of a ``hidden_oncoming`` case reaches its stop
line ``lead`` seconds before the scripted vehicle reaches the conflict point (and waits for it).
The scripted vehicles drive at exactly the speed limit (speed factor 1, no dawdling) and, like the
ego, keep to the lanes that lead into their planned junction connection (no lane changes, so that
on multi-lane roads the conflict is the planned one).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from recognizer.errors import OgritSimError
from recognizer.map import Connection, RoadMap
from recognizer.scenario import ClosedLoopCase, Scenario

from ogrit_sim.env.scene import conflict_point

MEET_WINDOW = 1.0  # [s] the scripted vehicle meets the ego at the conflict point within +- this
EGO_LEAD = 70.0  # [m] the ego enters this far before its stop line (the road reaches farther back)
SCRIPTED_ID = "scripted"
COMPANION_ID = "companion"
SCRIPTED_TYPE = "ogrit_scripted"


class CaseError(OgritSimError, ValueError):
    """A closed-loop case does not fit its network (unknown edge, no junction, wrong conflicts, ...)."""


# --------------------------------------------------------------------------- routes on the map

def _normal_neighbours(road_map: RoadMap, edge: str, upstream: bool) -> set[str]:
    """Car edges right before (``upstream``) or after ``edge``, through junction-internal lanes."""
    step = road_map.predecessors if upstream else road_map.successors
    out: set[str] = set()
    todo = [n for lid in road_map.edge_lanes(edge) for n in step(lid)]
    seen: set[str] = set()
    while todo:
        lid = todo.pop()
        if lid in seen:
            continue
        seen.add(lid)
        ln = road_map.lane(lid)
        if ln.is_internal:
            todo.extend(step(lid))
        elif ln.allows_cars and ln.edge != edge:
            out.add(ln.edge)
    return out


def _edge_ends(road_map: RoadMap, edge: str) -> tuple[str | None, str | None]:
    ln = road_map.lane(road_map.edge_lanes(edge)[0])
    return ln.from_junction, ln.to_junction


def extend_route(road_map: RoadMap, edges: tuple[str, ...], *, limit: int = 20) -> tuple[str, ...]:
    """``edges`` with the road extended upstream and downstream as long as it does not branch
    (exactly one way on that is not a U-turn)."""
    from recognizer.map import MapError

    for e in edges:
        try:
            ok = bool(road_map.edge_lanes(e))
        except MapError:
            ok = False
        if not ok:
            raise CaseError(f"edge {e!r} is not on the network")
    route = list(edges)
    for _ in range(limit):
        first = route[0]
        frm, to = _edge_ends(road_map, first)
        preds = [p for p in _normal_neighbours(road_map, first, True) if _edge_ends(road_map, p)[0] != to]
        if len(preds) != 1 or preds[0] in route:
            break
        route.insert(0, preds[0])
    for _ in range(limit):
        last = route[-1]
        frm, to = _edge_ends(road_map, last)
        succ = [s for s in _normal_neighbours(road_map, last, False) if _edge_ends(road_map, s)[1] != frm]
        if len(succ) != 1 or succ[0] in route:
            break
        route.append(succ[0])
    return tuple(route)


def connection_between(road_map: RoadMap, a: str, b: str) -> Connection | None:
    """The junction connection from edge ``a`` into edge ``b`` (any lane of ``a``)."""
    for lid in road_map.edge_lanes(a):
        for c in road_map.connections(lid):
            if road_map.lane(c.to_lane).edge == b:
                return c
    return None


def route_connections(road_map: RoadMap, edges: tuple[str, ...]) -> list[Connection]:
    """The connections between consecutive edges (CaseError when two are not connected)."""
    out = []
    for a, b in zip(edges[:-1], edges[1:]):
        c = connection_between(road_map, a, b)
        if c is None:
            raise CaseError(f"edge {a!r} does not lead into edge {b!r}")
        out.append(c)
    return out


def lane_chain(road_map: RoadMap, edges: tuple[str, ...], last_lane: str) -> list[str]:
    """The lanes (one per edge, up to the edge of ``last_lane``) along ``edges`` that lead into
    ``last_lane`` without a lane change, latest first resolved; shorter when some edge has no such lane."""
    k = next((i for i, e in enumerate(edges) if road_map.lane(last_lane).edge == e), None)
    if k is None:
        return []
    chain = [last_lane]
    for e in reversed(edges[:k]):
        found = None
        for lid in road_map.edge_lanes(e):
            for c in road_map.connections(lid):
                if c.to_lane == chain[0]:
                    found = lid
                    break
            if found:
                break
        if found is None:
            break
        chain.insert(0, found)
    return chain


def route_offsets(road_map: RoadMap, edges: tuple[str, ...], junction: str | None
                  ) -> tuple[dict[str, float], float | None]:
    """({edge: distance [m] from the route's start to the edge's start}, distance [m] to the stop
    line at ``junction`` or None) of the route ``edges`` (lane 0 of each edge; junction lanes between)."""
    starts, acc, to_line = {}, 0.0, None
    for k, e in enumerate(edges):
        starts.setdefault(e, acc)
        lane = road_map.lane(road_map.edge_lanes(e)[0])
        acc += lane.length
        if k + 1 < len(edges):
            c = connection_between(road_map, e, edges[k + 1])
            if c is not None and c.junction == junction and to_line is None:
                to_line = acc
            acc += _via_length(road_map, c.via) if c is not None else 0.0
    return starts, to_line


def _via_length(road_map: RoadMap, via: tuple[str, ...]) -> float:
    return float(sum(road_map.lane(v).length for v in via))


@dataclass(frozen=True)
class RoutePlan:
    """A route of a case: edges (extended), its connection at the case's junction, the distance [m]
    from the route's start to its stop line there, its lanes' lowest speed limit [m/s] and
    ``segments``: (start [m], end [m], speed limit [m/s]) of the lanes along it, junction lanes
    included, up to the end of its path through the case's junction."""

    edges: tuple[str, ...]
    connection: Connection
    to_line: float
    speed: float
    segments: tuple[tuple[float, float, float], ...] = ()

    @property
    def via(self) -> tuple[str, ...]:
        return self.connection.via

    def travel_time(self, a: float, b: float) -> float:
        """[s] from position ``a`` to ``b`` [m] along the route at its speed limits."""
        t = 0.0
        for s0, s1, v in self.segments:
            lo, hi = max(a, s0), min(b, s1)
            if hi > lo:
                t += (hi - lo) / max(v, 1.0)
        return t

    def position_before(self, point: float, seconds: float) -> float:
        """The position [m] from which ``point`` [m] is ``seconds`` away at the speed limits (0 at most)."""
        lo, hi = 0.0, point
        if self.travel_time(0.0, point) <= seconds:
            return 0.0
        for _ in range(40):  # bisection: the travel time falls with the start position
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if self.travel_time(mid, point) > seconds else (lo, mid)
        return 0.5 * (lo + hi)


def _route_plan(road_map: RoadMap, edges: tuple[str, ...], junction: str | None, what: str) -> RoutePlan:
    full = extend_route(road_map, edges)
    conns = route_connections(road_map, full)
    k = next((i for i, c in enumerate(conns) if junction is None or c.junction == junction), None)
    if k is None:
        raise CaseError(f"{what}: route {list(full)} does not cross junction {junction!r}")
    if not conns[k].via:
        raise CaseError(f"{what}: the connection {full[k]} -> {full[k + 1]} has no junction lanes")
    segs, acc = [], 0.0
    for i, e in enumerate(full[:k + 1]):
        ln = road_map.lane(road_map.edge_lanes(e)[0])
        segs.append((acc, acc + ln.length, ln.speed))
        acc += ln.length
        for v in conns[i].via:
            vl = road_map.lane(v)
            segs.append((acc, acc + vl.length, vl.speed))
            if i < k:
                acc += vl.length
    to_line = sum(road_map.lane(road_map.edge_lanes(e)[0]).length for e in full[:k + 1])
    to_line += sum(_via_length(road_map, c.via) for c in conns[:k])
    speed = min(road_map.lane(road_map.edge_lanes(e)[0]).speed for e in full[:k + 1])
    return RoutePlan(full, conns[k], float(to_line), float(speed), tuple(segs))


@dataclass(frozen=True)
class Schedule:
    """One episode's draw: the scripted vehicle's route, whether its path conflicts with the ego's,
    the offset [s], and for each scripted vehicle (id -> ...) its departure time [s] (simulation
    time), position [m] on its first edge and route."""

    conflict: bool
    offset: float
    departures: dict[str, tuple[float, float, tuple[str, ...]]]
    meet_time: float  # [s] when the scripted vehicle is due at the conflict point (simulation time)


class CasePlan:
    """A case checked against its network (see the module docstring)."""

    def __init__(self, scenario: Scenario, case: ClosedLoopCase | str, road_map: RoadMap | None = None):
        self.scenario = scenario
        self.case = scenario.case(case) if isinstance(case, str) else case
        self.road_map = road_map if road_map is not None else RoadMap.from_scenario(scenario)
        where = f"{scenario.name} case {self.case.name!r}"
        try:
            self.ego = _route_plan(self.road_map, self.case.ego, None, f"{where}: ego")
            self.junction = self.ego.connection.junction
            self.conflicting = _route_plan(self.road_map, self.case.scripted.conflicting, self.junction,
                                           f"{where}: scripted.conflicting")
            self.other = _route_plan(self.road_map, self.case.scripted.other, self.junction,
                                     f"{where}: scripted.other")
            self.companion = (None if self.case.companion is None else
                              _route_plan(self.road_map, self.case.companion.route, self.junction,
                                          f"{where}: companion"))
        except CaseError as e:
            raise CaseError(f"{where}: {e}" if not str(e).startswith(where) else str(e)) from None
        m = self.road_map
        if not m.conflicts(self.ego.via, self.conflicting.via):
            raise CaseError(f"{where}: scripted.conflicting {list(self.case.scripted.conflicting)} does not "
                            f"conflict with the ego's path (SUMO's foe matrix of {self.junction})")
        if m.conflicts(self.ego.via, self.other.via):
            raise CaseError(f"{where}: scripted.other {list(self.case.scripted.other)} conflicts with the "
                            f"ego's path (SUMO's foe matrix of {self.junction})")
        if self.conflicting.connection.from_lane.rsplit("_", 1)[0] != self.other.connection.from_lane.rsplit("_", 1)[0]:
            raise CaseError(f"{where}: the scripted routes must approach the junction on the same road")
        self.s_ego, self.s_scripted = conflict_point(m, self.ego.via, self.conflicting.via)

    @property
    def ego_to_conflict(self) -> float:
        """[m] from the ego's route start to the conflict point (along the ego's path)."""
        return self.ego.to_line + self.s_ego

    def scripted_point(self, plan: RoutePlan) -> float:
        """[m] along ``plan`` of the conflict point (the conflicting path's, see the module docstring)."""
        return plan.to_line + self.s_scripted

    def scripted_time(self, plan: RoutePlan, from_pos: float = 0.0) -> float:
        """[s] for a scripted vehicle at ``from_pos`` [m] on ``plan`` to reach the conflict point at the
        speed limits of the conflicting path (the two routes are timed alike)."""
        c = self.conflicting
        return c.travel_time(from_pos + (c.to_line - plan.to_line), self.scripted_point(c))

    @property
    def ego_start(self) -> float:
        """[m] along the ego's route where it enters: ``EGO_LEAD`` before its stop line (or the route's start)."""
        return max(0.0, self.ego.to_line - EGO_LEAD)

    def schedule(self, rng: np.random.Generator, enters: float, ego_time: float, now: float | None = None) -> Schedule:
        """The scripted vehicles of an episode whose ego, entering at ``enters`` [s], would reach the
        conflict point ``ego_time`` [s] later driving unimpeded; no departure before ``now`` [s]
        (default ``enters``)."""
        conflict = bool(rng.random() < 0.5)
        offset = float(rng.uniform(-MEET_WINDOW, MEET_WINDOW))
        meet = enters + ego_time + offset
        now = enters if now is None else now
        plan = self.conflicting if conflict else self.other
        c = self.conflicting
        deps = {SCRIPTED_ID: _departure(plan, meet, now, lambda: self.scripted_time(plan),
                                        lambda left: c.position_before(self.scripted_point(c), left)
                                        - (c.to_line - plan.to_line))}
        if self.companion is not None:
            due = meet - self.case.companion.lead  # it reaches its stop line then
            w = self.companion
            deps[COMPANION_ID] = _departure(w, due, now, lambda: w.travel_time(0.0, w.to_line),
                                            lambda left: w.position_before(w.to_line, left))
        return Schedule(conflict, offset, deps, meet)


def _departure(plan: RoutePlan, due: float, now: float, travel, position) -> tuple[float, float, tuple[str, ...]]:
    """(depart time [s], depart position [m], edges) to be at the point due at ``due`` [s] (``travel()``
    [s] from the route start): later than ``now`` from the start, else now from ``position(due - now)``
    along the route (at most to 10 m before the stop line)."""
    t = due - travel()
    if t >= now:
        return float(t), 0.0, plan.edges
    pos = min(position(max(due - now, 0.0)), max(plan.to_line - 10.0, 0.0))
    return float(now), float(max(pos, 0.0)), plan.edges


def depart_on_route(road_map: RoadMap, edges: tuple[str, ...], pos: float) -> tuple[tuple[str, ...], float]:
    """``edges`` cut so that position ``pos`` [m] along the route lies on the first edge: (edges, pos on it)."""
    k = 0
    while k < len(edges) - 1:
        length = road_map.lane(road_map.edge_lanes(edges[k])[0]).length
        if pos <= length - 0.5:
            break
        c = connection_between(road_map, edges[k], edges[k + 1])
        pos -= length + (_via_length(road_map, c.via) if c is not None else 0.0)
        k += 1
    return edges[k:], max(0.0, pos)


def add_scripted_type(api) -> None:
    """The scripted vehicles' vType: a 4.5 m car at exactly the speed limit, no dawdling (magenta)."""
    vt = api.vehicletype
    if SCRIPTED_TYPE in vt.getIDList():
        return
    vt.copy("DEFAULT_VEHTYPE", SCRIPTED_TYPE)
    vt.setLength(SCRIPTED_TYPE, 4.5)
    vt.setWidth(SCRIPTED_TYPE, 1.8)
    vt.setSpeedFactor(SCRIPTED_TYPE, 1.0)
    vt.setSpeedDeviation(SCRIPTED_TYPE, 0.0)
    vt.setImperfection(SCRIPTED_TYPE, 0.0)
    vt.setColor(SCRIPTED_TYPE, (200, 0, 200, 255))


def nearest_stop(value: float) -> float:
    """``value`` rounded to SUMO's 1 ms clock [s]."""
    return math.floor(value * 1000.0 + 0.5) / 1000.0


@dataclass(frozen=True)
class NaiveExposure:
    """A junction configuration where ``naive``'s "everyone goes straight" is unsafe: a vehicle
    approaching on ``road``, whose straight path does not conflict with the ego's ``ego`` path,
    takes ``turn`` (SUMO direction) into ``to``, which does conflict, with right of way over the ego
    (``priority``: SUMO's response matrix, :meth:`recognizer.map.RoadMap.has_priority_over`)."""

    ego: tuple[str, str]  # (from edge, to edge)
    road: str
    turn: str
    to: str
    priority: bool


def naive_exposures(road_map: RoadMap, junction: str, *, require_priority: bool = True) -> list[NaiveExposure]:
    """Every :class:`NaiveExposure` at ``junction`` for an ego on any path that may have to yield
    (link state minor, stop, all-way stop or equal); with ``require_priority`` only those whose
    turning vehicle has right of way over the ego (the ones where a reactive driver, which does not
    give way to an ego that takes its right of way, makes naive's mistake a collision).

    An empty list means the "straight on" assumption is conservative at this junction wherever the
    ego must yield: whenever naive is wrong about a vehicle with right of way, the truth conflicts
    less, so naive yields needlessly (slower), never goes wrongly (unsafe); there naive can be unsafe
    only through what it cannot see, as ``oracle_visible`` can (the closed-loop guide's "naive").
    """
    road_map.junction_type(junction)  # MapError naming an unknown junction (connections_at gives [] for it)

    def edge(lane: str) -> str:
        return road_map.lane(lane).edge

    conns = [c for c in road_map.connections_at(junction) if c.via]
    by_road: dict[str, list[Connection]] = {}
    for c in conns:
        by_road.setdefault(edge(c.from_lane), []).append(c)
    found: dict[tuple, NaiveExposure] = {}
    for ego in conns:
        if ego.state not in "msw=":
            continue
        for road, cs in by_road.items():
            straight = [c for c in cs if c.direction == "s"]
            if road == edge(ego.from_lane) or not straight \
                    or any(road_map.conflicts(ego.via, c.via) for c in straight):
                continue
            for c in cs:
                if c.direction == "s" or not road_map.conflicts(ego.via, c.via):
                    continue
                prio = road_map.has_priority_over(c.via[0], ego.via[0])
                if prio or not require_priority:
                    x = NaiveExposure((edge(ego.from_lane), edge(ego.to_lane)), road, c.direction, edge(c.to_lane), prio)
                    found.setdefault((x.ego, x.road, x.turn, x.to), x)
    return list(found.values())


__all__ = ["NaiveExposure", "naive_exposures", "CaseError", "CasePlan", "RoutePlan", "Schedule", "MEET_WINDOW", "SCRIPTED_ID", "COMPANION_ID",
           "SCRIPTED_TYPE", "EGO_LEAD", "extend_route", "connection_between", "route_connections", "route_offsets", "lane_chain",
           "depart_on_route", "add_scripted_type", "nearest_stop"]
