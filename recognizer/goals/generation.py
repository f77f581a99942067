"""Goal generation: the places a vehicle may be heading for, with their goal types.

From the vehicle's current lane(s) (driving lanes within ``max_angle`` of its heading
and ``max_dist`` of its position) a breadth-first search over the lane graph (lane
successors and lane changes within a road section) runs to

- the exit of the next junction where a route choice is made (the incoming road leads
  to >= 2 roads, not all straight on): a goal where the exit road starts. Splits and
  merges of a road (a slip road branching off or joining) are passed through;
- in a roundabout, each exit leaving the ring (type ``exit-roundabout``);
- a dead end (a lane with no successor, or only the turnaround of a map-edge junction):
  a ``straight-on`` goal at the end of the lane.

Goal types follow the heading change Delta over the junction path (left if
pi/8 < Delta < 7pi/8, right if -7pi/8 < Delta < -pi/8, straight if |Delta| <= pi/8,
else u-turn) and right of way: the move *enters* a road when another connection into
the same exit road has priority over it (SUMO's response matrix / link states) and one
of the two goes straight (``enter-left``, ``enter-right``, ``cross-road``); otherwise it
*exits* (``exit-left``, ``exit-right``, ``straight-on``).

Goals closer than ``MERGE_RADIUS`` (or on the same exit road) are merged, keeping the
one whose start lane is nearest the vehicle. A generated goal is matched to scenario
goal i (``Goal.scenario_goal``) when goal i lies within ``goal_threshold +
MATCH_SLACK`` of the goal point, or on the goal's exit lane (last lane for a dead end)
within ``MATCH_ALONG`` of the goal point and within half a lane width (+0.5 m) of its
centreline; the nearest such scenario goal wins (:mod:`recognizer.goals.matching`).

The goal point is the end of the goal lane's midline, as in the reference generator: where
the exit road starts (the end of the junction lane) or where a dead-end lane ends. The
reference maps end a roundabout's junction several metres out on each arm, where the
scenario goals lie; our rebuilt rings end it at the ring. So when a matched scenario goal
lies farther than ``goal_threshold`` from the lane end but on the exit road, the goal point
is the point of the exit road nearest the scenario goal and ``lane_path`` runs up to it
(:func:`recognizer.goals.matching.place_on_scenario_goal`); without a scenario the lane end is
kept. ``Goal.x, Goal.y`` is what the features use and what ``ogrit-sim goals --json`` prints.

The search from a lane depends only on the lane (the map is static), so it is cached
per lane; per vehicle only the projection on the start lanes is computed.

>>> from recognizer.scenario import load_scenario
>>> sc = load_scenario("heckstrasse")
>>> goals = generate_goals(RoadMap.from_scenario(sc), 86.2, -56.4, 2.5, scenario=sc)
>>> sorted((g.scenario_goal, g.type) for g in goals)
[(0, 'straight-on'), (2, 'exit-right')]
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from recognizer.angles import angle_diff
from recognizer.goals.matching import MATCH_ALONG, MATCH_SLACK, match_scenario_goal, place_on_scenario_goal
from recognizer.map import Connection, MapError, RoadMap

MERGE_RADIUS = 3.5  # [m]
STRAIGHT = math.pi / 8  # [rad]
UTURN = 7 * math.pi / 8  # [rad]
DEFAULT_MAX_DEPTH = 40  # lanes (rdb rings are made of many short edges)


@dataclass(frozen=True)
class Goal:
    """A generated goal.

    Attributes:
        x, y: goal point [m].  type: one of ``GOAL_TYPES``.
        lane_path: current lane first, goal lane last (junction-internal lanes included;
            a lane reached by a lane change follows the lane it was changed from).
        scenario_goal: index of the matched scenario goal, or None.
        path_length: distance [m] along ``lane_path`` from the vehicle to the goal point
            (lane changes add nothing).
        junction_lanes: the internal lanes of the junction path ending at the goal ((), at a dead end).
        exit_lane: the normal lane just after the junction (None at a dead end).
        heading_change: Delta [rad] over the junction path (0 at a dead end).
        exit_number: for ``exit-roundabout`` goals reached through a roundabout entrance,
            the 1-based number of the exit counted from that entrance; else 0.
    """

    x: float
    y: float
    type: str
    lane_path: tuple[str, ...]
    scenario_goal: int | None = None
    path_length: float = 0.0
    junction_lanes: tuple[str, ...] = ()
    exit_lane: str | None = None
    heading_change: float = 0.0
    exit_number: int = 0

    @property
    def point(self) -> tuple[float, float]:
        return (self.x, self.y)


@dataclass(frozen=True)
class _Found:
    """A goal found by the search from one start lane (independent of the vehicle)."""

    point: tuple[float, float]
    type: str
    lane_path: tuple[str, ...]
    lengths: float  # [m] sum of the path's lane lengths, except the goal lane and lane-change lanes
    goal_s: float  # [m] goal position along the goal lane
    junction_lanes: tuple[str, ...]
    exit_lane: str | None
    heading_change: float
    enters_roundabout: bool
    merge_key: str
    exit_number: int = field(default=0)


# ---------------------------------------------------------------------- goal types
def direction(delta: float) -> str:
    """'straight', 'left', 'right' or 'u-turn' for a heading change ``delta`` [rad]."""
    if abs(delta) <= STRAIGHT:
        return "straight"
    if STRAIGHT < delta < UTURN:
        return "left"
    if -UTURN < delta < -STRAIGHT:
        return "right"
    return "u-turn"


def connection_heading_change(road_map: RoadMap, conn: Connection) -> float:
    """Delta [rad]: lane heading at the start of the exit lane minus at the end of the
    incoming lane (the turn made through the junction, in (-pi, pi])."""
    start = road_map.heading_at(conn.from_lane, road_map.lane(conn.from_lane).length)
    end = road_map.heading_at(conn.to_lane, 0.0)
    return float(angle_diff(start, end))


def _conn_priority(road_map: RoadMap, a: Connection, b: Connection) -> bool:
    """Connection ``a`` has right of way over ``b``."""
    if a.via and b.via:
        return road_map.has_priority_over(a.via[0], b.via[0])
    return a.state == "M" and b.state in "msw"


def is_entry(road_map: RoadMap, conn: Connection) -> bool:
    """The move enters a road: another connection into the same exit road, from another
    road, has priority over it and one of the two goes straight."""
    exit_edge = road_map.lane(conn.to_lane).edge
    from_edge = road_map.lane(conn.from_lane).edge
    straight = direction(connection_heading_change(road_map, conn)) == "straight"
    for other in road_map.connections_at(conn.junction):
        if other.from_lane == conn.from_lane or road_map.lane(other.from_lane).edge == from_edge:
            continue
        if road_map.lane(other.to_lane).edge != exit_edge:
            continue
        other_straight = direction(connection_heading_change(road_map, other)) == "straight"
        if (straight or other_straight) and _conn_priority(road_map, other, conn):
            return True
    return False


def goal_type(road_map: RoadMap, conn: Connection) -> str:
    """Goal type of the junction move ``conn`` (not for roundabout exits)."""
    d = direction(connection_heading_change(road_map, conn))
    if d == "u-turn":
        return "u-turn"
    entry = is_entry(road_map, conn)
    return {"straight": ("straight-on", "cross-road"), "left": ("exit-left", "enter-left"),
            "right": ("exit-right", "enter-right")}[d][int(entry)]


# ---------------------------------------------------------------------- search
def _is_decision(road_map: RoadMap, conn: Connection) -> bool:
    """A route choice is made at ``conn``'s junction: its incoming road leads to >= 2
    roads there (map-edge turnarounds aside), and not all of them straight on (a mere
    split of the road, e.g. a slip road branching off, where the search continues)."""
    cache = road_map.memo("decision")
    from_edge = road_map.lane(conn.from_lane).edge
    key = (conn.junction, from_edge)
    if key not in cache:
        moves = [c for c in road_map.connections_at(conn.junction)
                 if road_map.lane(c.from_lane).edge == from_edge
                 and not (c.via and road_map.is_dead_end_turn(c.via[0]))]
        targets = {road_map.lane(c.to_lane).edge for c in moves}
        cache[key] = len(targets) > 1 and any(c.direction != "s" for c in moves)
    return cache[key]


def _next_steps(road_map: RoadMap, lane_id: str) -> list[tuple[str, bool]]:
    """(next lane, is a lane change) from ``lane_id`` over driving lanes; dead-end turnarounds excluded."""
    steps = [(s, False) for s in road_map.successors(lane_id)
             if road_map.lane(s).allows_cars and not road_map.is_dead_end_turn(s)]
    for n in (road_map.left_neighbour(lane_id), road_map.right_neighbour(lane_id)):
        if n is not None and road_map.lane(n).allows_cars:
            steps.append((n, True))
    return steps


def _junction_goal(road_map: RoadMap, path: list[str], changes: list[bool], exit_lane: str) -> _Found | None:
    """The goal for a path whose last lane leads through a junction into ``exit_lane``
    (the last lane is internal, or a normal lane connected without internal lanes);
    None when the junction does not branch or the move stays on a roundabout."""
    last = path[-1]
    conn = road_map.connection_of(last) if road_map.lane(last).is_internal else \
        next((c for c in road_map.connections(last) if c.to_lane == exit_lane and not c.via), None)
    if conn is None:
        return None
    rb_exit = conn.junction in road_map.roundabout_junctions and conn in road_map.roundabout_exits(conn.from_lane)
    if conn.junction in road_map.roundabout_junctions and not rb_exit:
        return None  # entering or going round the ring: keep searching
    if not rb_exit and not _is_decision(road_map, conn):
        return None  # a road split or merge, not a junction exit: keep searching
    junction = tuple(p for p in path if road_map.lane(p).junction == conn.junction)
    gtype = "exit-roundabout" if rb_exit else goal_type(road_map, conn)
    end = road_map.lane(exit_lane).shape[0]  # where the exit road starts
    return _Found((float(end[0]), float(end[1])), gtype, tuple(path), _lengths(road_map, path, changes),
                  road_map.lane(last).length, junction, exit_lane, connection_heading_change(road_map, conn),
                  _enters_roundabout(road_map, path), road_map.lane(exit_lane).section)


def _lengths(road_map: RoadMap, path: list[str], changes: list[bool]) -> float:
    """Sum of lane lengths before the goal lane; a lane left by a lane change counts nothing."""
    total = 0.0
    for i, lid in enumerate(path[:-1]):
        if not changes[i + 1]:
            total += road_map.lane(lid).length
    return total


def _enters_roundabout(road_map: RoadMap, path: list[str]) -> bool:
    return any(not road_map.in_roundabout(a) and road_map.in_roundabout(b) for a, b in zip(path, path[1:]))


def search_lane(road_map: RoadMap, start: str, max_depth: int = DEFAULT_MAX_DEPTH) -> tuple[_Found, ...]:
    """All goals reachable from lane ``start`` (cached per lane): breadth-first, at most
    ``max_depth`` lanes deep, stopping each branch at its first goal."""
    cache = road_map.memo("goal_search")
    key = (start, max_depth)
    if key not in cache:
        cache[key] = _number_exits(_search(road_map, start, max_depth))
    return cache[key]


def _search(road_map: RoadMap, start: str, max_depth: int) -> list[_Found]:
    found: list[_Found] = []
    queue = deque([([start], [False])])
    visited = {start}
    while queue:
        path, changes = queue.popleft()
        cur = path[-1]
        steps = _next_steps(road_map, cur)
        forward = [s for s, ch in steps if not ch]
        lane = road_map.lane(cur)
        if not forward and not lane.is_internal and not _section_continues(road_map, cur):
            end = lane.shape[-1]
            found.append(_Found((float(end[0]), float(end[1])), "straight-on", tuple(path),
                                _lengths(road_map, path, changes), lane.length, (), None, 0.0,
                                _enters_roundabout(road_map, path), lane.section))
        for nxt, change in steps:
            if not change and not road_map.lane(nxt).is_internal:
                goal = _junction_goal(road_map, path, changes, nxt)
                if goal is not None:
                    found.append(goal)
                    continue
            if nxt in visited or len(path) >= max_depth:
                continue
            visited.add(nxt)
            queue.append((path + [nxt], changes + [change]))
    return found


def _section_continues(road_map: RoadMap, lane_id: str) -> bool:
    """Another driving lane of the same road continues past its end (``lane_id`` merely ends)."""
    return any(road_map.lane(o).allows_cars and o != lane_id and
               any(not road_map.is_dead_end_turn(s) for s in road_map.successors(o))
               for o in road_map.edge_lanes(road_map.lane(lane_id).edge))


def _number_exits(found: list[_Found]) -> tuple[_Found, ...]:
    """Number the roundabout exits reached through an entrance, by distance along the path."""
    exits = sorted((f for f in found if f.type == "exit-roundabout" and f.enters_roundabout),
                   key=lambda f: f.lengths + f.goal_s)
    numbers: dict[str, int] = {}
    for f in exits:
        numbers.setdefault(f.merge_key, len(numbers) + 1)
    return tuple(_replace_exit(f, numbers.get(f.merge_key, 0) if f.enters_roundabout else 0) for f in found)


def _replace_exit(f: _Found, n: int) -> _Found:
    import dataclasses

    return dataclasses.replace(f, exit_number=n) if n else f


# ---------------------------------------------------------------------- per vehicle
def start_lanes(road_map: RoadMap, x: float, y: float, heading: float, *, max_dist: float = 3.0,
                max_angle: float = math.pi / 4) -> list[str]:
    """Driving lanes within ``max_dist`` [m] of (x, y) and ``max_angle`` [rad] of ``heading``, nearest first."""
    return start_lanes_many(road_map, np.array([[x, y]]), np.array([heading]), max_dist=max_dist,
                            max_angle=max_angle)[0]


def start_lanes_many(road_map: RoadMap, xy: np.ndarray, heading: np.ndarray, *, max_dist: float = 3.0,
                     max_angle: float = math.pi / 4) -> list[list[str]]:
    """:func:`start_lanes` of many vehicles at once: ``xy`` (n, 2) [m], ``heading`` (n,) [rad]."""
    return road_map.nearest_lanes(xy, heading, max_dist, max_angle)


def generate_goals(road_map: RoadMap, x: float, y: float, heading: float, *, scenario=None,
                   max_depth: int = DEFAULT_MAX_DEPTH, max_dist: float = 3.0,
                   max_angle: float = math.pi / 4, lanes: Sequence[str] | None = None) -> list[Goal]:
    """Goals of a vehicle at (x, y) [m] with ``heading`` [rad].

    Returns goals ordered by path length. With ``scenario`` each goal gets
    ``scenario_goal`` (see the module docstring). Raises :class:`MapError` when the
    vehicle is on no driving lane (the message gives the distance to the network).
    ``lanes``: the vehicle's :func:`start_lanes` if already known (e.g. found for every vehicle
    of a frame at once with :meth:`RoadMap.nearest_lanes`).
    """
    if lanes is None:
        lanes = start_lanes(road_map, x, y, heading, max_dist=max_dist, max_angle=max_angle)
    if not lanes:
        road_map.locate(x, y, heading, max_dist, max_angle)  # raises MapError with the distance
    kept = _merged(road_map, tuple(lanes), max_depth)
    s_on = {lid: road_map.project(lid, (x, y))[0] for lid in {lid for _, lid in kept}}
    goals = [_to_goal(road_map, f, s_on[lid], scenario) for f, lid in kept]
    return sorted(goals, key=lambda g: g.path_length)


def _merged(road_map: RoadMap, lanes: tuple[str, ...], max_depth: int) -> tuple[tuple[_Found, str], ...]:
    """The goals found from each start lane, merged (nearest lane first: it wins merges), with the
    lane each was found from; static, so cached per tuple of start lanes."""
    cache = road_map.memo("goal_merge")
    key = (lanes, max_depth)
    hit = cache.get(key)
    if hit is None:
        kept: list[tuple[_Found, str]] = []
        for lane_id in lanes:
            for f in search_lane(road_map, lane_id, max_depth):
                if not any(_same_goal(f, k) for k, _ in kept):
                    kept.append((f, lane_id))
        hit = cache[key] = tuple(kept)
    return hit


def _same_goal(a: _Found, b: _Found) -> bool:
    if a.merge_key == b.merge_key:
        return True
    return math.hypot(a.point[0] - b.point[0], a.point[1] - b.point[1]) < MERGE_RADIUS


def _to_goal(road_map: RoadMap, f: _Found, s: float, scenario) -> Goal:
    match, f = _cached_match(road_map, f, scenario)
    length = f.lengths + f.goal_s - s if len(f.lane_path) > 1 else max(f.goal_s - s, 0.0)
    return Goal(f.point[0], f.point[1], f.type, f.lane_path, match,
                float(length), f.junction_lanes, f.exit_lane, f.heading_change, f.exit_number)


def _cached_match(road_map: RoadMap, f: _Found, scenario) -> tuple[int | None, _Found]:
    """(matched scenario goal, the search result with its goal point placed for that scenario goal)."""
    if scenario is None:
        return None, f
    cache = road_map.memo("goal_match")
    key = (id(f), scenario.name, scenario.source, scenario.goals, scenario.goal_threshold)
    hit = cache.get(key)
    if hit is None or hit[0] is not f:
        i = match_scenario_goal(road_map, f, scenario)
        hit = cache[key] = (f, i, f if i is None else place_on_scenario_goal(road_map, f, scenario, i))
    return hit[1], hit[2]


def roundabout_exit_number(road_map: RoadMap, first_x: float, first_y: float, first_heading: float,
                           goal: Goal, *, max_depth: int = DEFAULT_MAX_DEPTH) -> int:
    """The 1-based number of the roundabout exit ``goal`` is, counted from where the
    vehicle, seen at its first state (first_x, first_y [m], first_heading [rad]),
    enters the ring; 0 when ``goal`` is not a roundabout exit, the first state is
    already inside the roundabout, or the goal is not reached through an entrance."""
    if goal.type != "exit-roundabout":
        return 0
    try:
        first = generate_goals(road_map, first_x, first_y, first_heading, max_depth=max_depth)
    except MapError:
        return 0
    key = road_map.lane(goal.exit_lane).section if goal.exit_lane else None
    for g in first:
        if g.type != "exit-roundabout" or not g.exit_number:
            continue
        same = (g.exit_lane is not None and road_map.lane(g.exit_lane).section == key) or \
            math.hypot(g.x - goal.x, g.y - goal.y) < MERGE_RADIUS
        if same:
            return g.exit_number
    return 0


__all__ = ["Goal", "generate_goals", "roundabout_exit_number", "match_scenario_goal", "place_on_scenario_goal",
           "search_lane",
           "goal_type", "direction", "is_entry", "start_lanes", "MERGE_RADIUS", "MATCH_SLACK", "MATCH_ALONG"]
