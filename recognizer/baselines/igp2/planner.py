"""A* over IGP2's macro actions on a :class:`~recognizer.map.road_map.RoadMap` (open loop, no other vehicles).

Macro actions (the OGRIT paper's set: IGP2's without Stop):

- **Continue**: FollowLane along the current lane and on through every junction the
  lane passes without a choice (exactly one driving successor over a non-yielding
  link, e.g. SUMO's geometry nodes), up to the start of the next lane with a
  neighbour (where a lane change becomes possible, as at the start of an OpenDRIVE
  road); on a roundabout ring, the move that stays on the ring. Ends at the goal when
  the goal lies on that stretch.
- **Exit**: at a lane whose end offers a choice of connections (or a single yielding
  one), one action per connection: FollowLane to GIVE_WAY_DISTANCE (15 m) before the
  junction, GiveWay (no traffic to wait for: curvature speed on a straight connection,
  else a ramp to 3 m/s), Turn through the junction lanes to the exit road. From inside a
  junction, the Turn through its remaining lanes.
- **ChangeLaneLeft / ChangeLaneRight**: to a car lane of the same road, when more than
  MIN_SWITCH_LENGTH (10 m) of the lane remains; switch length min(target, remaining)
  with target 20 m (inD) or 10 m (rounD, openDD), as the reference's ``target_switch_length``.
  On a roundabout ring only RING_MIN_SWITCH_LENGTH (2 m) must remain: SUMO splits the
  ring into edges of 6-16 m between its junctions, and the exits leave from the outer
  lane only, so the 10 m rule would strand every vehicle on an inner lane.

Search (as the reference): best-first on f = duration of the unsmoothed target-velocity
trajectory so far + distance to the goal / MAX_SPEED, at most ``max_expansions`` (100)
pops; the goal test is on pop (the path passed within the goal radius); the path is
cut at its first point inside the goal; when the goal lies ahead on the current lane
only Continue (to the goal) is offered. Differences, all documented:

- the distance in the heuristic is the larger of the straight-line distance (the
  reference's) and the distance along the lane graph; both are lower bounds of the
  remaining path, so the optimum is the same, found in far fewer pops;
- ties are broken by insertion order (the reference adds U(0, 1e-6) noise);
- children whose lane cannot reach the goal's lane (reverse lane-graph search, cached)
  are pruned (and children off a ``corridor`` of lanes when the caller gives one), a
  lane change straight back is not offered, and a (lane, position) already reached
  faster is not expanded again (the reference prunes loops geometrically);
- the vehicle-length margin of the lane-change rule is dropped (SUMO splits roads
  into short edges);
- the paper's give-way lane-angle threshold (pi/6) and turn-target threshold (1 m)
  choose OpenDRIVE lanes and connectors by geometry; the SUMO lane graph names every
  connection, so Exit enumerates them directly.
"""

from __future__ import annotations

import heapq
import math
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from recognizer.baselines.igp2.maneuvers import (GIVE_WAY_DISTANCE, MAX_SPEED, MIN_SWITCH_LENGTH, Segment,
                                                 follow_lane_segment, give_way_segment, lane_change_segment,
                                                 turn_segment)
from recognizer.map import MINOR_STATES, MapError, RoadMap

MAX_EXPANSIONS = 100
MAX_CHAIN = 40  # lanes in one Continue
RING_MIN_SWITCH_LENGTH = 2.0  # [m] on a roundabout ring (SUMO ring edges are 6-16 m long in Neuweiler)


@dataclass(frozen=True)
class Target:
    """Where a plan must go: within ``radius`` [m] of ``point``, ending on ``lane`` (the
    lane the point is on: its reverse-reachable lanes bound the search)."""

    point: tuple[float, float]
    lane: str
    radius: float = 2.0


@dataclass(frozen=True, eq=False)
class Plan:
    """A found plan: its macro actions' segments (the last cut at the goal), the concatenated
    path ``xy`` (n, 2) [m], target velocity ``v_ref`` (n,) (capped by the speed limit) [m/s],
    the number of A* pops and the lane the plan starts on (``start_lane``)."""

    segments: tuple[Segment, ...]
    actions: tuple[str, ...]
    xy: np.ndarray
    v_ref: np.ndarray
    expansions: int
    start_lane: str = ""


@dataclass(order=True)
class _Node:
    f: float
    order: int
    g: float = field(compare=False)
    lane: str = field(compare=False)
    s: float = field(compare=False)
    speed: float = field(compare=False)
    segments: tuple = field(compare=False)
    actions: tuple = field(compare=False)
    done: bool = field(compare=False, default=False)
    lateral: float = field(compare=False, default=0.0)
    start_xy: tuple | None = field(compare=False, default=None)
    root: str = field(compare=False, default="")  # the start lane of this node's plan


class NoPlan(Exception):
    """No plan reaches the target; the message says why."""


def reaching_lanes(road_map: RoadMap, lane_id: str) -> frozenset[str]:
    """Car lanes from which ``lane_id`` can be reached (successors and lane changes), itself included."""
    cache = road_map.memo("igp2_reach")
    hit = cache.get(lane_id)
    if hit is None:
        seen, queue = {lane_id}, deque([lane_id])
        while queue:
            cur = queue.popleft()
            prev = list(road_map.predecessors(cur))
            prev += [n for n in (road_map.left_neighbour(cur), road_map.right_neighbour(cur)) if n]
            for p in prev:
                if p not in seen and road_map.lane(p).allows_cars:
                    seen.add(p)
                    queue.append(p)
        hit = cache[lane_id] = frozenset(seen)
    return hit


def distances_to_goal(road_map: RoadMap, target: Target) -> dict[str, float]:
    """For every lane that reaches ``target.lane``: the distance [m] along the lane graph
    from the lane's start to the goal point (a lane change counts 0). Cached per target."""
    cache = road_map.memo("igp2_togo")
    key = (target.lane, target.point)
    hit = cache.get(key)
    if hit is None:
        s_goal = float(road_map.project(target.lane, target.point)[0])
        hit = {target.lane: s_goal}
        heap = [(s_goal, target.lane)]
        while heap:
            d, cur = heapq.heappop(heap)
            if d > hit.get(cur, math.inf):
                continue
            steps = [(p, d + road_map.lane(p).length) for p in road_map.predecessors(cur)]
            steps += [(n, d) for n in (road_map.left_neighbour(cur), road_map.right_neighbour(cur)) if n]
            for p, dp in steps:
                if road_map.lane(p).allows_cars and dp < hit.get(p, math.inf):
                    hit[p] = dp
                    heapq.heappush(heap, (dp, p))
        cache[key] = hit
    return hit


def _heuristic(togo: dict[str, float], lane: str, s: float, goal: np.ndarray, xy) -> float:
    """Lower bound of the remaining duration [s]: the larger of the straight-line distance
    (the reference's) and the lane-graph distance to the goal, at MAX_SPEED."""
    straight = float(np.hypot(goal[0] - xy[0], goal[1] - xy[1]))
    along = togo.get(lane, 0.0) - s
    return max(straight, along) / MAX_SPEED


def _successors(road_map: RoadMap, lane_id: str) -> list[str]:
    return [s for s in road_map.successors(lane_id)
            if road_map.lane(s).allows_cars and not road_map.is_dead_end_turn(s)]


def _passable(road_map: RoadMap, lane_id: str) -> str | None:
    """The only successor of ``lane_id`` when it is entered without a choice or a yield, else None."""
    succ = _successors(road_map, lane_id)
    if len(succ) != 1:
        return None
    if road_map.lane(lane_id).is_internal:
        return succ[0]
    return succ[0] if road_map.link_state(lane_id, succ[0]) not in MINOR_STATES else None


def _has_car_neighbour(road_map: RoadMap, lane_id: str) -> bool:
    return any(n is not None and road_map.lane(n).allows_cars
               for n in (road_map.left_neighbour(lane_id), road_map.right_neighbour(lane_id)))


def continue_chain(road_map: RoadMap, lane_id: str) -> tuple[tuple[str, ...], str | None]:
    """``lane_id`` and the lanes a Continue passes into without a choice, and the normal
    lane with a neighbour (where a lane change becomes possible) at whose start the
    Continue stops instead, or None (cached)."""
    cache = road_map.memo("igp2_chain")
    hit = cache.get(lane_id)
    if hit is None:
        chain, stop_at = [lane_id], None
        nxt = _passable(road_map, lane_id)
        while nxt is not None and nxt not in chain and len(chain) < MAX_CHAIN:
            if not road_map.lane(nxt).is_internal and _has_car_neighbour(road_map, nxt):
                stop_at = nxt
                break
            chain.append(nxt)
            nxt = _passable(road_map, nxt)
        while len(chain) > 1 and road_map.lane(chain[-1]).is_internal and _passable(road_map, chain[-1]) is None \
                and not _successors(road_map, chain[-1]):
            chain.pop()  # never end a Continue inside a junction with nowhere to go
        hit = cache[lane_id] = (tuple(chain), stop_at)
    return hit


def junction_paths(road_map: RoadMap, first: str) -> list[tuple[tuple[str, ...], str]]:
    """From lane ``first`` (internal or normal): (internal lanes crossed, normal lane reached) pairs."""
    if not road_map.lane(first).is_internal:
        return [((), first)]
    out, stack = [], [((first,), first)]
    while stack:
        via, cur = stack.pop()
        for s in _successors(road_map, cur):
            if s in via or len(via) > MAX_CHAIN:
                continue
            if road_map.lane(s).is_internal:
                stack.append((via + (s,), s))
            else:
                out.append((via, s))
    return sorted(out)


class Planner:
    """A* over macro actions on one map. ``switch_length``: target lane-change length [m]."""

    def __init__(self, road_map: RoadMap, *, switch_length: float = 20.0, max_expansions: int = MAX_EXPANSIONS):
        self.road_map = road_map
        self.switch_length = float(switch_length)
        self.max_expansions = int(max_expansions)

    # ------------------------------------------------------------------ search
    def plan(self, start_lane: str | Sequence[str], start_xy, speed: float, target: Target,
             corridor: frozenset[str] | None = None) -> Plan:
        """The cheapest plan from ``start_xy`` [m] at ``speed`` [m/s] on ``start_lane``, or on the best of
        several candidate start lanes (a sequence, best first on ties); NoPlan if none.

        With several start lanes (e.g. the ring lane and the exit connector a vehicle at a
        roundabout exit split fits) the search starts from all of them at once (one root per
        lane that reaches the goal), so the plan returned is the one of least duration over
        every start lane, found in one search. With ``corridor`` (a set of lanes, e.g. the
        goal's lane path) the search stays on those lanes."""
        rm = self.road_map
        reach = reaching_lanes(rm, target.lane)
        if corridor is not None:
            reach = reach & corridor
        starts = (start_lane,) if isinstance(start_lane, str) else tuple(dict.fromkeys(start_lane))
        roots = [ln for ln in starts if ln in reach]
        if not roots:
            raise NoPlan(f"lane {' / '.join(starts) or '(none)'} does not lead to lane {target.lane}")
        goal = np.asarray(target.point, dtype=float)
        xy0 = np.asarray(start_xy, dtype=float)
        togo = distances_to_goal(rm, target)
        heap = []
        for order, lane in enumerate(roots):
            s0, lat, _ = rm.project(lane, xy0)
            h0 = _heuristic(togo, lane, float(s0), goal, xy0)
            heap.append(_Node(h0, order, 0.0, lane, float(s0), float(speed), (), (), False, float(lat),
                              (float(xy0[0]), float(xy0[1])), lane))
        heapq.heapify(heap)
        order = len(roots) - 1
        best: dict[tuple[str, float], float] = {}
        pops = 0
        while heap and pops < self.max_expansions:
            node = heapq.heappop(heap)
            pops += 1
            if node.done:
                return self._finish(node, pops)
            key = (node.lane, round(node.s, 1))
            if best.get(key, math.inf) <= node.g:
                continue
            best[key] = node.g
            for name, segs, lane, s in self._children(node, reach, target):
                order += 1
                child = self._child(node, name, segs, lane, s, goal, target.radius, order, togo)
                if child.done or lane in reach:  # else it passed the goal's lane without reaching the goal
                    heapq.heappush(heap, child)
        raise NoPlan(f"A* found no plan to ({goal[0]:.1f}, {goal[1]:.1f}) within {pops} expansions")

    def _child(self, node: _Node, name: str, segs: list[Segment], lane: str, s: float, goal: np.ndarray,
               radius: float, order: int, togo: dict[str, float]) -> _Node:
        done = False
        for i, seg in enumerate(segs):
            d = np.hypot(seg.xy[:, 0] - goal[0], seg.xy[:, 1] - goal[1])
            inside = np.flatnonzero(d <= radius)
            if len(inside):
                k = int(inside[0])
                cut = Segment(seg.name, seg.xy[:k + 1], seg.v_ref[:k + 1], seg.v_max[:k + 1], seg.lanes)
                segs, done = segs[:i] + [cut], True
                break
        g = node.g + sum(sg.duration() for sg in segs)
        end = segs[-1].xy[-1]
        h = 0.0 if done else _heuristic(togo, lane, s, goal, end)
        return _Node(g + h, order, g, lane, s, segs[-1].end_speed, node.segments + tuple(segs),
                     node.actions + (name,), done, root=node.root)

    @staticmethod
    def _finish(node: _Node, pops: int) -> Plan:
        xy = [node.segments[0].xy] + [sg.xy[1:] for sg in node.segments[1:]]
        v = [np.minimum(node.segments[0].v_ref, node.segments[0].v_max)] + \
            [np.minimum(sg.v_ref, sg.v_max)[1:] for sg in node.segments[1:]]
        return Plan(node.segments, node.actions, np.concatenate(xy), np.concatenate(v), pops, node.root)

    # ------------------------------------------------------------------ macro actions
    def _children(self, node: _Node, reach: frozenset[str],
                  target: Target) -> list[tuple[str, list[Segment], str, float]]:
        rm = self.road_map
        lane = rm.lane(node.lane)
        if node.lane == target.lane:  # the goal is on this lane: Continue to its projection (forced)
            s_goal = float(rm.project(node.lane, target.point)[0])
            if s_goal > node.s + 1e-3:
                seg = follow_lane_segment(rm, (node.lane,), node.s, s_goal, node.lateral, "FollowLane")
                return [("Continue", [seg], node.lane, s_goal)]
        if lane.is_internal:
            return [("Exit", [turn_segment(rm, via, node.speed, node.s, node.lateral)], nxt, 0.0)
                    for via, nxt in junction_paths(rm, node.lane) if nxt in reach or reach.intersection(via)]
        out = []
        chain, stop_at = continue_chain(rm, node.lane)
        succ = _successors(rm, node.lane)
        if len(chain) > 1 or not succ or stop_at is not None:
            if len(chain) > 1 or lane.length - node.s > 0.5:
                seg = follow_lane_segment(rm, chain, node.s, None, node.lateral, "FollowLane")
                end, end_s = (stop_at, 0.0) if stop_at is not None else (chain[-1], rm.lane(chain[-1]).length)
                if len(seg.xy) > 1 and (reach.intersection(chain) or end in reach):
                    out.append(("Continue", [seg], end, end_s))
        else:
            for first in succ:
                for via, nxt in junction_paths(rm, first):
                    if nxt in reach or reach.intersection(via):
                        out.append(self._exit(node, via, nxt))
        out += self._lane_changes(node, reach)
        return out

    def _exit(self, node: _Node, via: tuple[str, ...], nxt: str) -> tuple[str, list[Segment], str, float]:
        rm = self.road_map
        length = rm.lane(node.lane).length
        if rm.in_roundabout(node.lane) and rm.in_roundabout(nxt):  # staying on the ring: no give way
            seg = follow_lane_segment(rm, (node.lane,) + via, node.s, None, node.lateral, "FollowLane")
            return "Continue", [seg], nxt, 0.0
        segs: list[Segment] = []
        s_gw, lat, v = node.s, node.lateral, node.speed
        if length - node.s > GIVE_WAY_DISTANCE + 0.5:
            s_gw = length - GIVE_WAY_DISTANCE
            segs.append(follow_lane_segment(rm, (node.lane,), node.s, s_gw, lat))
            lat, v = 0.0, segs[-1].end_speed
        conn = rm.connection_of(via[0]) if via else None
        straight = conn is None or conn.direction == "s"
        if length - s_gw > 0.3:
            segs.append(give_way_segment(rm, node.lane, s_gw, v, straight, lat))
            lat, v = 0.0, segs[-1].end_speed
        if via:
            segs.append(turn_segment(rm, via, v, 0.0, lat))
        if not segs:  # at the very end of a lane with a direct connection
            segs.append(follow_lane_segment(rm, (node.lane,), max(node.s - 0.3, 0.0), None))
        return f"Exit({nxt})", segs, nxt, 0.0

    def _lane_changes(self, node: _Node, reach: frozenset[str]) -> list[tuple[str, list[Segment], str, float]]:
        rm = self.road_map
        remaining = rm.lane(node.lane).length - node.s
        ring = rm.in_roundabout(node.lane)
        if remaining <= (RING_MIN_SWITCH_LENGTH if ring else MIN_SWITCH_LENGTH):
            return []
        out = []
        for name, nb in (("ChangeLaneLeft", rm.left_neighbour(node.lane)),
                         ("ChangeLaneRight", rm.right_neighbour(node.lane))):
            if nb is None or nb not in reach or not rm.lane(nb).allows_cars:
                continue
            if node.actions and node.actions[-1].startswith("ChangeLane") and node.actions[-1] != name:
                continue  # never straight back
            length = min(self.switch_length, remaining)
            start = None if node.start_xy is None else np.asarray(node.start_xy)
            try:
                seg, s_end = lane_change_segment(rm, node.lane, node.s, nb, length, start, name)
            except MapError:
                continue
            out.append((name, [seg], nb, s_end))
        return out


__all__ = ["Planner", "Plan", "Target", "NoPlan", "reaching_lanes", "continue_chain", "junction_paths",
           "MAX_EXPANSIONS"]
