"""The ego's junction and what a policy knows about it: :class:`JunctionGeometry` and :class:`Scene`.

The *junction* of an episode is the first junction on the ego's route. Two junction
connections **conflict** when their paths through the junction cross or merge: they
come from different roads and their internal-lane centrelines come closer than
``CONFLICT_CLEARANCE`` [m] (two car widths side by side), or they end on the same road.
Connections from the same road never conflict (vehicles behind one another are the
car-following model's business). Conflicts are computed once per pair and cached.

A :class:`Scene` is the ego's view at one decision: the ego's junction connection, its
distance to the stop line, and the targets (the vehicles it sees, or with
``privileged=True`` every moving vehicle with its true next connection from its SUMO
route). Policies (:mod:`ogrit_sim.env.policies`) decide from a Scene only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from recognizer.goals import Goal
from recognizer.map import Connection, Lane, RoadMap
from recognizer.occlusion import OcclusionDetector

CONFLICT_CLEARANCE = 2.0  # [m] centrelines closer than this: the two paths conflict
LEADER_RANGE = 60.0  # [m] how far ahead the ego's leader is looked for


class LevelDetector(OcclusionDetector):
    """The paper's occlusion model, with vehicle shadows switched off when ``vehicles_occlude`` is False."""

    def __init__(self, buildings, vehicles_occlude: bool) -> None:
        super().__init__(buildings)
        self.vehicles_occlude = vehicles_occlude

    def occluded(self, ego_xy, obstacles_corners, *, skip=True, casts_shadow=None):
        if not self.vehicles_occlude:
            casts_shadow = np.zeros(len(obstacles_corners), bool)
        return super().occluded(ego_xy, obstacles_corners, skip=skip, casts_shadow=casts_shadow)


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


class JunctionGeometry:
    """Junction connections of a road map and which pairs conflict (cached)."""

    def __init__(self, road_map: RoadMap) -> None:
        self.map = road_map
        self._pairs: dict[tuple[tuple[str, ...], tuple[str, ...]], bool] = {}
        self._lines: dict[tuple[str, ...], object] = {}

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

    def _line(self, via: tuple[str, ...]):
        hit = self._lines.get(via)
        if hit is None:
            import shapely

            pts = np.vstack([self.map.lane(v).shape for v in via])
            hit = self._lines[via] = shapely.LineString(pts)
        return hit

    def conflicts(self, a: tuple[str, ...], b: tuple[str, ...]) -> bool:
        """True when the junction paths ``a`` and ``b`` (internal lanes, in order) cross or merge."""
        if not a or not b:
            return False
        key = (a, b) if a <= b else (b, a)
        hit = self._pairs.get(key)
        if hit is None:
            ca, cb = self.map.connection_of(a[0]), self.map.connection_of(b[0])
            if ca is None or cb is None or ca.junction != cb.junction:
                hit = False
            elif self.map.lane(ca.from_lane).edge == self.map.lane(cb.from_lane).edge:
                hit = False
            elif self.map.lane(ca.to_lane).edge == self.map.lane(cb.to_lane).edge:
                hit = True
            else:
                hit = bool(self._line(a).distance(self._line(b)) < CONFLICT_CLEARANCE)
            self._pairs[key] = hit
        return hit


@dataclass
class Target:
    """A vehicle in a :class:`Scene`.

    ``time_to_junction`` [s]: 0 inside the ego's junction, distance to its stop line over
    its speed when approaching it, ``inf`` otherwise (past it, elsewhere, or standing).
    ``goals``: the recognizer's posterior [(Goal, p)] (None without a model);
    ``true_via``: privileged scenes only, the internal lanes of its true next connection.
    """

    id: str
    x: float
    y: float
    heading: float
    speed: float
    lane: str
    visible: bool
    time_to_junction: float
    goals: list[tuple[Goal, float]] | None = None
    true_via: tuple[str, ...] | None = None


@dataclass
class Scene:
    """What the ego knows at one decision (see the module docstring).

    ``ego_via``: internal lanes of the ego's connection through the junction (() when none is
    ahead); ``stop_distance`` [m]: from the ego's front to the end of its approach lane
    (0 inside the junction, ``inf`` once past it); ``speed_limit`` [m/s] of the ego's lane;
    ``junction_speed`` [m/s] the lowest speed limit on its junction path; ``leader_gap`` [m]
    (bumper to bumper, ``inf`` without one within ``LEADER_RANGE``) and ``leader_speed`` [m/s]
    of the vehicle ahead on the ego's route (SUMO's leader: nothing stands between the two,
    so it is in view).
    """

    time: float
    ego_speed: float
    ego_via: tuple[str, ...]
    stop_distance: float
    cleared: bool
    speed_limit: float
    junction_speed: float
    leader_gap: float = math.inf
    leader_speed: float = 0.0
    targets: list[Target] = field(default_factory=list)
    geometry: JunctionGeometry | None = None
    road_map: RoadMap | None = None
    scenario: object = None


def distance_to_junction(road_map: RoadMap, lane: str, x: float, y: float, half_length: float,
                         junction: str) -> float:
    """Distance [m] from a vehicle's front to the end of its lane if the lane leads into
    ``junction``; 0 on an internal lane of it; ``inf`` otherwise."""
    if not lane or lane not in road_map:
        return math.inf
    ln = road_map.lane(lane)
    if ln.is_internal:
        return 0.0 if ln.junction == junction else math.inf
    if ln.to_junction != junction:
        return math.inf
    s = road_map.project(lane, (x, y))[0]
    return max(0.0, ln.length - s - half_length)


def time_to(distance: float, speed: float) -> float:
    """[s] to cover ``distance`` [m] at ``speed`` [m/s] (0 when inside, inf when standing)."""
    if distance == 0.0:
        return 0.0
    if not math.isfinite(distance) or speed < 0.5:
        return math.inf
    return float(distance / speed)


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
    via = conn.via if conn is not None else ()
    stop = math.inf if cleared else distance_to_junction(m, lane, f.x[i], f.y[i], f.length[i] / 2, env.junction)
    limit = on.speed if on is not None else env.scenario.demand.speed_limit
    junction_speed = min([limit] + [m.lane(v).speed for v in via])
    rows = (np.flatnonzero((f.ids != "ego") & (f.cls != "parked") & (f.cls != "pedestrian"))
            if privileged else env.visible_rows())
    hidden = env._occlusion.hidden
    api = env._sim.traci.vehicle if privileged else None
    targets = [_target(env, k, api, not bool(hidden[k])) for k in rows if f.cls[k] in TARGET_CLASSES]
    gap, lead_v = math.inf, 0.0
    leader = env._sim.traci.vehicle.getLeader("ego", LEADER_RANGE)
    if leader and leader[0]:
        gap = max(0.0, float(leader[1]))
        lead_v = float(env._sim.traci.vehicle.getSpeed(leader[0]))
    return Scene(time=float(f.time), ego_speed=float(f.speed[i]), ego_via=via, stop_distance=float(stop),
                 cleared=cleared, speed_limit=float(limit), junction_speed=float(junction_speed), leader_gap=gap,
                 leader_speed=lead_v, targets=targets, geometry=geo, road_map=m, scenario=env.scenario)


def _target(env, k: int, api, visible: bool) -> Target:
    """Target of frame row ``k``; with the SUMO vehicle API ``api`` (privileged) also its true next connection."""
    f, m = env._frame, env.road_map
    vid, lane = str(f.ids[k]), str(f.lane[k])
    d = distance_to_junction(m, lane, f.x[k], f.y[k], f.length[k] / 2, env.junction)
    t = Target(vid, float(f.x[k]), float(f.y[k]), float(f.heading[k]), float(f.speed[k]), lane, visible,
               time_to(d, float(f.speed[k])), goals=env._posteriors.get(vid) if visible else None)
    if api is not None and lane in m:
        route, idx = api.getRoute(vid), api.getRouteIndex(vid)
        nxt = route[idx + 1] if 0 <= idx < len(route) - 1 else None
        conn = env.geometry.connection_to(lane, nxt)
        t.true_via = conn.via if conn is not None else ()
    return t
