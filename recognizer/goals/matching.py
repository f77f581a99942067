"""Matching generated goals to a scenario's goals, and placing their goal points there.

See :mod:`recognizer.goals.generation` (the matching rule is in its docstring). Works on a
:class:`recognizer.goals.generation.Goal` or a search result (``point``, ``lane_path``, ``exit_lane``,
and for placing ``goal_s`` / ``lengths``).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from recognizer.map import RoadMap

MATCH_SLACK = 2.0  # [m] added to the scenario's goal_threshold when matching scenario goals
MATCH_ALONG = 15.0  # [m] how far past the goal point a scenario goal may lie on the exit lane


def place_on_scenario_goal(road_map: RoadMap, f, scenario, i: int):
    """The search result ``f`` with its goal point at scenario goal ``i`` where the lanes are split
    differently from the reference map.

    The goal point is the end of the goal lane's midline (the reference generator's rule). The
    reference maps end a roundabout's junction where the exit road starts, several metres out on
    the arm, and the scenario goals lie there; our rebuilt rings end the junction at the ring, so
    that point lies along our exit lane. When scenario goal ``i`` is farther than
    ``goal_threshold`` from the lane end but lies downstream on the exit lane (or a lane the exit
    lane alone leads to, at most ``MATCH_ALONG`` on; a junction goal) or upstream on the last lane
    (a dead end), the goal point becomes the point of that lane nearest the scenario goal, and a
    junction goal's ``lane_path`` is extended up to that lane so that the goal point lies on the
    path's last lane (``path_length`` follows).
    """
    g = scenario.goals[i]
    if math.hypot(g.x - f.point[0], g.y - f.point[1]) <= scenario.goal_threshold:
        return f
    if f.exit_lane is None:
        lane = road_map.lane(f.lane_path[-1])
        s, lat, _ = road_map.project(f.lane_path[-1], (g.x, g.y))
        if abs(lat) > lane.width / 2 + 0.5 or lane.length - s > MATCH_ALONG:
            return f  # matched by distance only: the scenario goal is not on this lane
        return dataclasses.replace(f, point=road_map.point_at(f.lane_path[-1], s), goal_s=float(s))
    chain, before = [f.exit_lane], 0.0  # the exit lane and the lanes it alone leads to
    while True:
        lane_id = chain[-1]
        lane = road_map.lane(lane_id)
        s, lat, _ = road_map.project(lane_id, (g.x, g.y))
        if abs(lat) <= lane.width / 2 + 0.5 and (s < lane.length - 1e-6 or len(chain) > 3):
            break
        nxt = road_map.successors(lane_id)
        before += lane.length
        if len(nxt) != 1 or before > MATCH_ALONG or len(chain) > 3:
            return f  # matched by distance only: the scenario goal is not on the exit road
        chain.append(nxt[0])
    if before + s > MATCH_ALONG:
        return f
    extra = road_map.lane(f.lane_path[-1]).length + sum(road_map.lane(x).length for x in chain[:-1])
    return dataclasses.replace(f, point=road_map.point_at(lane_id, s), goal_s=float(s),
                               lane_path=f.lane_path + tuple(chain), lengths=f.lengths + extra)


def match_scenario_goal(road_map: RoadMap, goal, scenario) -> int | None:
    """Index of the scenario goal matched by ``goal`` (a :class:`Goal` or a search result), or None.

    Scenario goal i matches when it lies within ``scenario.goal_threshold + MATCH_SLACK``
    [m] of the goal point, or on the goal's exit lane (its last lane for a dead end) at
    most ``MATCH_ALONG`` [m] past the goal point and within half a lane width + 0.5 m of
    the centreline (a junction goal's exit lane together with the lanes it alone leads to: at rdb1
    the ring's junction leaves 0.2 m of exit lane before the next junction, where the goal lies).
    The nearest matching scenario goal wins.
    """
    px, py = goal.point
    pts = scenario.goal_points
    dist = np.hypot(pts[:, 0] - px, pts[:, 1] - py)
    ok = dist <= scenario.goal_threshold + MATCH_SLACK
    lane_id = goal.exit_lane if goal.exit_lane is not None else goal.lane_path[-1]
    lane = road_map.lane(lane_id)
    s, lat, _ = road_map.project_many(lane_id, pts)
    goal_s = 0.0 if goal.exit_lane is not None else lane.length
    along = s - goal_s if goal.exit_lane is not None else goal_s - s
    ok |= (np.abs(lat) <= lane.width / 2 + 0.5) & (along >= -0.5) & (along <= MATCH_ALONG)
    if goal.exit_lane is not None:  # the lanes the exit lane alone leads to, as place_on_scenario_goal walks them
        before, lane_id = lane.length, goal.exit_lane
        for _ in range(3):
            nxt = road_map.successors(lane_id)
            if len(nxt) != 1 or before > MATCH_ALONG:
                break
            lane_id = nxt[0]
            lane = road_map.lane(lane_id)
            s, lat, _ = road_map.project_many(lane_id, pts)
            ok |= (np.abs(lat) <= lane.width / 2 + 0.5) & (s > 1e-6) & (s < lane.length - 1e-6) \
                & (before + s <= MATCH_ALONG)
            before += lane.length
    if not ok.any():
        return None
    return int(np.flatnonzero(ok)[np.argmin(dist[ok])])


__all__ = ["MATCH_ALONG", "MATCH_SLACK", "match_scenario_goal", "place_on_scenario_goal"]
