"""SUMO routes (edge lists) for replayed tracks and extra SUMO-driven vehicles, from the road map."""

from __future__ import annotations

import numpy as np

SAMPLE_EVERY = 5  # frames between the points used to find a track's lanes


def _edges_of(road_map, lanes: list[str]) -> list[str]:
    out: list[str] = []
    for lid in lanes:
        lane = road_map.lane(lid)
        if not lane.is_internal and (not out or out[-1] != lane.edge):
            out.append(lane.edge)
    return out


def _normal_before(road_map, lid: str) -> str:
    """The first normal lane reached backwards from ``lid`` (itself when normal)."""
    seen = set()
    while road_map.lane(lid).is_internal and lid not in seen:
        seen.add(lid)
        preds = road_map.predecessors(lid)
        if not preds:
            break
        lid = preds[0]
    return lid


def lane_sequence(road_map, x: np.ndarray, y: np.ndarray, heading: np.ndarray) -> list[str]:
    """The nearest *normal* (not junction-internal) lane of each point by point and heading,
    consecutive repeats removed. Internal lanes are left out: inside a junction the lanes of
    different connections overlap, and SUMO picks the connection between two edges itself."""
    near = road_map.nearest_lanes(np.column_stack([x, y]), heading)
    seq: list[str] = []
    for cand in near:
        normal = [lid for lid in cand if not road_map.lane(lid).is_internal]
        if normal and (not seq or seq[-1] != normal[0]):
            seq.append(normal[0])
    return seq


def join_lanes(road_map, seq: list[str]) -> list[str]:
    """Normal edges through the lanes of ``seq``, joined by shortest lane paths; a lane that
    cannot be reached from the previous one (noise, a wrong-way snap) is skipped."""
    if not seq:
        return []
    path = [seq[0]]
    for lid in seq[1:]:
        if road_map.lane(lid).section == road_map.lane(path[-1]).section:
            continue
        sub = road_map.shortest_path(path[-1], lid)
        if sub:
            path.extend(sub[1:])
    return _edges_of(road_map, path)


def track_route(road_map, track) -> list[str]:
    """Edges along which ``track`` drives (empty when it never comes near a driving lane)."""
    idx = np.unique(np.r_[np.arange(0, len(track), SAMPLE_EVERY), len(track) - 1])
    return join_lanes(road_map, lane_sequence(road_map, track.x[idx], track.y[idx], track.heading[idx]))


def route_between(road_map, start: tuple[float, float], goal: tuple[float, float],
                  max_dist: float = 5.0) -> list[str]:
    """Edges of the shortest route from the lane nearest ``start`` to the lane nearest ``goal`` [m]."""
    a = road_map.nearest_lanes([start], None, max_dist=max_dist)[0]
    b = road_map.nearest_lanes([goal], None, max_dist=max_dist)[0]
    for la in a:
        for lb in b:
            sub = road_map.shortest_path(_normal_before(road_map, la), lb)
            if sub:
                return join_lanes(road_map, sub)
    return []
