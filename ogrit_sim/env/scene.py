"""The ego's junction and what a policy knows about it: :class:`JunctionGeometry` and :class:`Scene`.

The *junction* of an episode is the first junction on the ego's route. Two junction paths
**conflict** when SUMO's foe matrix of the junction says their links cross or merge
(:meth:`recognizer.map.RoadMap.conflicts`: the same matrix SUMO's drivers and its SSM device
use). Their **conflict area** is where each path's centreline comes within ``AREA_CLEARANCE`` of
the other's: vehicles there would touch (entry and exit along both paths, cached per pair; the
*conflict point* of a path is its entry). A vehicle's *path* is a lane sequence starting at its lane (a goal's
``lane_path``, or its true SUMO route); :meth:`JunctionGeometry.to_conflict` gives the
distance [m] along it to the conflict point with the ego's path (None when the path does not
cross the ego's junction, does not conflict, or has left the conflict area; negative inside it).

A :class:`Scene` is the ego's view at one decision: the ego's junction path, its distance to
the stop line or its progress along the path, and the targets (every moving vehicle within
``SCENE_RADIUS`` of the junction that may still cross the ego's path, i.e. not leaving the junction
and not on the ego's own approach, with its ``visible`` flag and, for privileged policies, its
true path). Policies
(:mod:`ogrit_sim.env.policies`) decide from a Scene only; unprivileged ones read only the
targets marked visible, their positions, speeds and posteriors.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from recognizer.goals import Goal
from recognizer.map import Connection, Lane, RoadMap
from recognizer.occlusion import OcclusionDetector

LEADER_RANGE = 60.0  # [m] how far ahead the ego's leader is looked for
AREA_CLEARANCE = 2.5  # [m] centrelines closer than this: vehicles on the two paths would touch
AREA_STEP = 0.25  # [m] sampling of the paths for the conflict area
UPSTREAM = 120.0  # [m] how far the approaches of conflicting paths are traced back (phantom vehicles)
SCENE_RADIUS = 150.0  # [m] a scene holds the vehicles this close to the ego's junction
PASSED = 20.0  # [m] a vehicle's front this far beyond a conflict area's exit has left it (longer than any vehicle)
LEVELS = ("none", "buildings", "full")


def level_detector(scenario, level: str) -> OcclusionDetector:
    """The occlusion model of a closed-loop level: ``full`` the paper's (buildings and vehicles
    occlude), ``buildings`` (only buildings do), ``none`` (nothing does; only the 100 m range
    limits the view)."""
    if level not in LEVELS:
        raise ValueError(f"unknown occlusion level {level!r} ({', '.join(LEVELS)})")
    return OcclusionDetector(scenario.buildings if level != "none" else (), vehicles_occlude=level == "full")


def entry_speed(api, lane: Lane, decel: float) -> float:
    """[m/s] from which a vehicle entering at the start of ``lane`` stops braking at ``decel``
    [m/s^2] at the lane's end and behind the last vehicle on it (6 m kept for its own length
    and a gap), capped at the speed limit. ``api``: the SUMO API (libsumo or TraCI)."""
    v0 = min(lane.speed, math.sqrt(2 * decel * max(lane.length - 6.0, 0.0)))
    last = api.lane.getLastStepVehicleIDs(lane.id)
    if last:
        gap = api.vehicle.getLanePosition(last[0]) - api.vehicle.getLength(last[0]) - 6.0
        v0 = min(v0, math.sqrt(api.vehicle.getSpeed(last[0]) ** 2 + 2 * decel * max(gap, 0.0)))
    return v0


def _polyline(road_map: RoadMap, lanes) -> np.ndarray:
    pts = np.vstack([road_map.lane(v).shape for v in lanes])
    keep = np.ones(len(pts), bool)
    keep[1:] = np.hypot(*np.diff(pts, axis=0).T) > 1e-9
    return pts[keep]


def conflict_area(road_map: RoadMap, via_a: tuple[str, ...], via_b: tuple[str, ...]
                  ) -> tuple[float, float, float, float]:
    """(entry, exit along ``via_a``, entry, exit along ``via_b``) [m] of the two junction paths'
    conflict area: where each path's centreline comes within ``AREA_CLEARANCE`` of the other's (two
    half car widths and a margin: vehicles there would touch). Merging paths share their end, so
    their area runs to the end of both. Without such a stretch (paths the foe matrix calls
    conflicting that stay apart) the nearest approach, on both."""
    import shapely

    pa, pb = _polyline(road_map, via_a), _polyline(road_map, via_b)
    la, lb = shapely.LineString(pa), shapely.LineString(pb)

    def stretch(line, other):
        s = np.linspace(0.0, line.length, max(2, int(line.length / AREA_STEP) + 1))
        d = shapely.distance(shapely.line_interpolate_point(line, s), other)
        close = np.flatnonzero(d <= AREA_CLEARANCE)
        if not len(close):
            k = int(np.argmin(d))
            return float(s[k]), float(s[k])
        return float(s[close[0]]), float(s[close[-1]])

    a_in, a_out = stretch(la, lb)
    b_in, b_out = stretch(lb, la)
    return a_in, a_out, b_in, b_out


def conflict_point(road_map: RoadMap, via_a: tuple[str, ...], via_b: tuple[str, ...]) -> tuple[float, float]:
    """Arc lengths [m] along the junction paths ``via_a`` and ``via_b`` where each enters their
    conflict area (:func:`conflict_area`)."""
    a_in, _, b_in, _ = conflict_area(road_map, via_a, via_b)
    return a_in, b_in


@dataclass(frozen=True)
class Approach:
    """A conflicting path's approach as a polyline ``line`` (k, 2) [m] ending at its stop line, the
    distance [m] from the line's end to the conflict point along the path and the speed limit [m/s]."""

    via: tuple[str, ...]
    line: np.ndarray
    beyond: float
    speed: float

    @property
    def length(self) -> float:
        """[m] of :attr:`line`."""
        return float(np.hypot(*np.diff(self.line, axis=0).T).sum())

    @property
    def shape(self):
        """:attr:`line` as a shapely LineString (cached)."""
        hit = self.__dict__.get("_shape")
        if hit is None:
            import shapely

            hit = shapely.LineString(self.line)
            object.__setattr__(self, "_shape", hit)
        return hit


class JunctionGeometry:
    """Junction connections of a road map, which pairs conflict and where (cached)."""

    def __init__(self, road_map: RoadMap) -> None:
        self.map = road_map
        self._areas: dict[tuple[tuple[str, ...], tuple[str, ...]], tuple[float, float, float, float]] = {}
        self._offsets: dict[tuple[tuple[str, ...], str], tuple[float, tuple[str, ...]] | None] = {}
        self._routes: dict[tuple[str, tuple[str, ...]], tuple[str, ...]] = {}
        self._approaches: dict[tuple[str, ...], list[Approach]] = {}

    def connection_to(self, lane: str, next_edge: str | None) -> Connection | None:
        """The connection from normal ``lane`` (or, after a lane change, another lane of its
        road) into ``next_edge``; for an internal lane, the connection it belongs to."""
        ln = self.map.lane(lane)
        if ln.is_internal:
            return self.map.connection_of(lane)
        if next_edge is None:
            return None
        for lid in [lane] + [x for x in self.map.edge_lanes(ln.edge) if x != lane]:
            for c in self.map.connections(lid):
                if self.map.lane(c.to_lane).edge == next_edge:
                    return c
        return None

    def conflicts(self, a: tuple[str, ...], b: tuple[str, ...]) -> bool:
        """True when the junction paths ``a`` and ``b`` (internal lanes, in order) cross or merge
        (SUMO's foe matrix, :meth:`recognizer.map.RoadMap.conflicts`)."""
        return self.map.conflicts(a, b)

    def conflict_area(self, a: tuple[str, ...], b: tuple[str, ...]) -> tuple[float, float, float, float]:
        """(entry, exit along ``a``, entry, exit along ``b``) [m] of their conflict area (:func:`conflict_area`)."""
        hit = self._areas.get((a, b))
        if hit is None:
            hit = self._areas[(a, b)] = conflict_area(self.map, a, b)
        return hit

    def conflict_point(self, a: tuple[str, ...], b: tuple[str, ...]) -> tuple[float, float]:
        """(entry along ``a``, entry along ``b``) [m] of their conflict area."""
        a_in, _, b_in, _ = self.conflict_area(a, b)
        return a_in, b_in

    def junction_run(self, lane_path: tuple[str, ...], junction: str) -> tuple[float, tuple[str, ...]] | None:
        """(offset [m] from the start of ``lane_path``'s first lane to where it enters ``junction``,
        the internal lanes it crosses there), or None when it does not cross the junction. A lane
        reached by a lane change adds no length (as in :class:`recognizer.goals.Goal`)."""
        key = (lane_path, junction)
        if key in self._offsets:
            return self._offsets[key]
        m, off, out = self.map, 0.0, None
        for k, lid in enumerate(lane_path):
            ln = m.lane(lid)
            if ln.is_internal and ln.junction == junction:
                run = []
                for v in lane_path[k:]:
                    if not (m.lane(v).is_internal and m.lane(v).junction == junction):
                        break
                    run.append(v)
                conn = m.connection_of(run[0])
                via = conn.via if conn is not None else tuple(run)
                start = via.index(run[0]) if run[0] in via else 0
                out = (off - sum(m.lane(v).length for v in via[:start]), via)
                break
            nxt = lane_path[k + 1] if k + 1 < len(lane_path) else None
            if nxt is not None and nxt in m.successors(lid):
                off += ln.length
        self._offsets[key] = out
        return out

    def to_conflict(self, lane_path: tuple[str, ...], s: float, ego_via: tuple[str, ...],
                    junction: str) -> tuple[float, tuple[str, ...]] | None:
        """(distance [m] from the front at position ``s`` [m] on ``lane_path``'s first lane to the
        conflict point with ``ego_via``, the path's internal lanes at the junction), or None (see the
        module docstring). The distance is negative for a vehicle inside the conflict area; it stays a
        claim until its front is ``PASSED`` beyond the area's exit, so that the yield rule, which knows
        its length, decides when its rear has left (a vehicle merging slowly into the ego's exit lane
        fills the area for several seconds after it entered)."""
        run = self.junction_run(lane_path, junction) if lane_path else None
        if run is None or not self.conflicts(ego_via, run[1]):
            return None
        _, _, t_in, t_out = self.conflict_area(ego_via, run[1])
        d = run[0] + t_in - s
        return (d, run[1]) if d + (t_out - t_in) > -PASSED else None

    def route_path(self, lane: str, edges: tuple[str, ...], junction: str) -> tuple[str, ...]:
        """The lane sequence from ``lane`` along the route ``edges`` (from ``lane``'s road on) through
        ``junction`` (the true path of a SUMO vehicle; () when the route does not lead there)."""
        key = (lane, edges)
        hit = self._routes.get(key)
        if hit is not None:
            return hit
        m = self.map
        path, cur = [lane], lane
        ln = m.lane(lane)
        if ln.is_internal:
            conn = m.connection_of(lane)
            if conn is not None:
                path += [v for v in conn.via[conn.via.index(lane) + 1:]] + [conn.to_lane]
                cur = conn.to_lane
        k = edges.index(m.lane(cur).edge) if m.lane(cur).edge in edges else -1
        while 0 <= k < len(edges) - 1 and m.lane(cur).to_junction is not None:
            conn = self.connection_to(cur, edges[k + 1])
            if conn is None:
                break
            if conn.from_lane != cur:
                path.append(conn.from_lane)  # a lane change first
            path += list(conn.via) + [conn.to_lane]
            if conn.junction == junction:
                break
            cur, k = conn.to_lane, k + 1
        hit = self._routes[key] = tuple(path)
        return hit

    def approaches(self, ego_via: tuple[str, ...]) -> list[Approach]:
        """The approaches (traced ``UPSTREAM`` m back) of every junction path conflicting with ``ego_via``."""
        hit = self._approaches.get(ego_via)
        if hit is not None:
            return hit
        m = self.map
        conn = m.connection_of(ego_via[0])
        mine = m.lane(conn.from_lane).edge if conn is not None else None
        out = []
        for c in (m.connections_at(conn.junction) if conn is not None else []):
            if not c.via or m.lane(c.from_lane).edge == mine or not m.lane(c.from_lane).allows_cars \
                    or not self.conflicts(ego_via, c.via):
                continue
            beyond = self.conflict_point(ego_via, c.via)[1]  # the area's entry along the other path
            for lanes in _upstream(m, c.from_lane, UPSTREAM):
                out.append(Approach(c.via, _polyline(m, lanes), beyond, m.lane(c.from_lane).speed))
        self._approaches[ego_via] = out
        return out


def _upstream(m: RoadMap, lane: str, length: float) -> list[list[str]]:
    """Lane sequences (far end first) ending with ``lane`` and reaching ``length`` [m] back (or to a dead end)."""
    out, todo = [], [([lane], m.lane(lane).length)]
    while todo:
        seq, acc = todo.pop()
        preds = [p for p in m.predecessors(seq[0]) if m.lane(p).allows_cars and p not in seq]
        if acc >= length or not preds or len(out) + len(todo) > 16:
            out.append(seq)
            continue
        todo.extend(([p] + seq, acc + m.lane(p).length) for p in preds)
    return out


@dataclass(frozen=True)
class Claim:
    """A vehicle (``phantom``: an assumed one) the ego accounts for: its path's internal lanes
    ``via`` at the ego's junction, distance [m] of its front to the conflict point, speed [m/s],
    length [m], whether it has right of way over the ego, and its lane's speed limit [m/s]."""

    vehicle: str
    via: tuple[str, ...]
    distance: float
    speed: float
    length: float
    priority: bool
    phantom: bool = False
    v_max: float = 13.89
    v_path: float = 13.89  # [m/s] the lowest speed limit of its junction path


@dataclass
class Target:
    """A vehicle in a :class:`Scene`: pose [m, rad], speed [m/s], length [m], lane and position ``s``
    [m] on it, whether the ego sees it, the recognizer's posterior ``goals`` [(Goal, p)] (None
    without one) and, in privileged scenes, ``true_path`` (its lane sequence from its SUMO route)."""

    id: str
    x: float
    y: float
    heading: float
    speed: float
    lane: str
    visible: bool
    length: float = 4.5
    s: float = 0.0
    goals: list[tuple[Goal, float]] | None = None
    true_path: tuple[str, ...] | None = None


@dataclass
class Scene:
    """What the ego knows at one decision (see the module docstring).

    ``ego_via``: internal lanes of the ego's connection through the junction (() once past it);
    ``stop_distance`` [m]: from the ego's front to its stop line (0 inside the junction, ``inf``
    once past it); ``ego_progress`` [m]: how far along ``ego_via`` its front is (0 before the
    line); ``speed_limit`` [m/s] of the ego's lane; ``junction_speed`` [m/s] the lowest limit on its
    junction path; ``leader_gap`` [m] (bumper to bumper, ``inf`` without one within
    ``LEADER_RANGE``) and ``leader_speed`` [m/s] of the vehicle ahead on the ego's lanes (SUMO's leader
    when it drives on the ego's road, junction path or exit road: nothing stands between the two, so
    it is in view; a foe SUMO counts as a leader at a merge ahead is the yield rule's business);
    ``occlusion``: the ego's
    :class:`recognizer.occlusion.OcclusionResult` (for the cautious policy's phantom vehicles).
    """

    time: float
    ego_speed: float
    ego_via: tuple[str, ...]
    stop_distance: float
    cleared: bool
    speed_limit: float
    junction_speed: float
    ego_length: float = 4.5
    ego_progress: float = 0.0
    leader_gap: float = math.inf
    leader_speed: float = 0.0
    targets: list[Target] = field(default_factory=list)
    geometry: JunctionGeometry | None = None
    road_map: RoadMap | None = None
    scenario: object = None
    junction: str | None = None
    occlusion: object = None
    privileged: bool = False

    def ego_to(self, s_on_via: float) -> float:
        """Distance [m] from the ego's front to arc length ``s_on_via`` of its junction path."""
        return (self.stop_distance if math.isfinite(self.stop_distance) else 0.0) + s_on_via - self.ego_progress


def build_scene(env, privileged: bool = False) -> Scene:
    """The :class:`Scene` of a :class:`ogrit_sim.env.environment.GoalRecognitionEnv` at its current frame."""
    from recognizer.frame import TARGET_CLASSES

    f, m, geo = env._frame, env.road_map, env.geometry
    i = f.index("ego")
    lane = str(f.lane[i])
    edges = env.route.edges
    on = m.lane(lane) if lane in m else None
    cleared = env.cleared_after is not None
    conn = None
    if on is not None and not cleared:
        nxt = edges[edges.index(on.edge) + 1] if on.edge in edges[:-1] else None
        conn = geo.connection_to(lane, nxt)
        if conn is not None and conn.junction != env.junction and not on.is_internal:
            conn = None  # an earlier continuation node of an extended road: not the case's junction yet
    via = conn.via if conn is not None else ()
    stop, progress = math.inf, 0.0
    if on is not None and not cleared:
        s = m.project(lane, (f.x[i], f.y[i]))[0] + f.length[i] / 2
        if on.is_internal and on.junction == env.junction and lane in via:
            stop, progress = 0.0, sum(m.lane(v).length for v in via[:via.index(lane)]) + s
        elif not on.is_internal:
            stop = max(0.0, _to_junction(m, lane, env.junction) - s)
    limit = on.speed if on is not None else env.scenario.demand.speed_limit
    junction_speed = min([limit] + [m.lane(v).speed for v in via])
    jx, jy = m.junction_xy(env.junction)
    rows = np.flatnonzero((f.ids != "ego") & (f.cls != "parked") & (f.cls != "pedestrian")
                          & (np.hypot(f.x - jx, f.y - jy) < SCENE_RADIUS))
    hidden = env._occlusion.hidden
    leaving = env._not_approaching()
    targets = []
    for k in rows:
        lane = str(f.lane[k])
        if f.cls[k] not in TARGET_CLASSES or lane not in m or lane in leaving:
            continue
        t = _target(env, int(k), not bool(hidden[k]))
        if privileged:
            route = env.route_of(t.id)
            t.true_path = geo.route_path(t.lane, route, env.junction) if route else ()
        targets.append(t)
    gap, lead_v = math.inf, 0.0
    leader = env._sim.traci.vehicle.getLeader("ego", LEADER_RANGE)
    if leader and leader[0] and _on_route(env, leader[0]):
        gap = max(0.0, float(leader[1]))
        lead_v = float(env._sim.traci.vehicle.getSpeed(leader[0]))
    return Scene(time=float(f.time), ego_speed=float(f.speed[i]), ego_via=via, stop_distance=float(stop),
                 cleared=cleared, speed_limit=float(limit), junction_speed=float(junction_speed),
                 ego_length=float(f.length[i]), ego_progress=float(progress), leader_gap=gap, leader_speed=lead_v,
                 targets=targets, geometry=geo, road_map=m, scenario=env.scenario, junction=env.junction,
                 occlusion=env._occlusion, privileged=privileged)


def _on_route(env, vid: str) -> bool:
    """SUMO's leader ``vid`` of the ego drives on the ego's own lanes (its road, its junction path or its
    exit road), not on a foe's lane that merges with them ahead (SUMO counts those as leaders too)."""
    try:
        lane = env._sim.traci.vehicle.getLaneID(vid)
    except Exception:  # noqa: BLE001 - gone
        return False
    m = env.road_map
    if lane not in m:
        return False
    ln = m.lane(lane)
    return (ln.is_internal and lane in env.ego_via) or (not ln.is_internal and ln.edge in env.route.edges)


def _to_junction(m: RoadMap, lane: str, junction: str) -> float:
    """[m] from the start of normal ``lane`` to ``junction`` along a road that does not branch
    (``inf`` when it does not lead there within a few lanes)."""
    acc, cur = 0.0, lane
    for _ in range(8):
        ln = m.lane(cur)
        acc += ln.length
        if ln.to_junction == junction:
            return acc
        nxt = [s for s in m.successors(cur) if m.lane(s).allows_cars]
        if len(nxt) != 1:
            return math.inf
        cur = nxt[0]
        while m.lane(cur).is_internal:
            acc += m.lane(cur).length
            nx = m.successors(cur)
            if len(nx) != 1:
                return math.inf
            cur = nx[0]
    return math.inf


def _target(env, k: int, visible: bool) -> Target:
    f, m = env._frame, env.road_map
    vid, lane = str(f.ids[k]), str(f.lane[k])
    s = m.project(lane, (f.x[k], f.y[k]))[0] + f.length[k] / 2  # its front
    return Target(vid, float(f.x[k]), float(f.y[k]), float(f.heading[k]), float(f.speed[k]), lane, visible,
                  float(f.length[k]), float(s), goals=env._posteriors.get(vid) if visible else None)


__all__ = ["JunctionGeometry", "Scene", "Target", "Claim", "Approach", "build_scene", "conflict_point", "entry_speed",
           "level_detector", "LEVELS", "LEADER_RANGE", "AREA_CLEARANCE", "UPSTREAM", "SCENE_RADIUS", "conflict_area"]
