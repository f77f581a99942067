"""The map a view is drawn on: lanes, junction areas, buildings and goals, quantised like the vehicles.

Lanes are the outlines of :func:`recognizer.plotting.lane_polygons` (centreline buffered by half
the lane width, as ``ogrit-sim map`` draws them), grouped as the map drawing groups them (normal
lanes, junction-internal lanes, lanes that do not allow cars); junction areas are SUMO's junction
shapes (read with :func:`recognizer.map.read_net`); buildings and goals are the scenario's. Every
ring is simplified to ``SIMPLIFY`` [m] and stored in whole :data:`~ogrit_sim.viewer.trace.QUANTUM`
relative to the map's centre (:func:`map_origin`).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ogrit_sim.viewer.trace import QUANTUM
from recognizer.map import RoadMap, read_net

SIMPLIFY = 0.05  # [m] tolerance of the ring simplification (Douglas-Peucker)
RING_KINDS = ("lane", "internal", "non_driving", "junction", "building", "centre")
"""Codes of ``map_kind``: the kind of each ring (``centre``: an open dashed centre line)."""


def map_origin(road_map: RoadMap) -> tuple[float, float]:
    """The map's centre [m], rounded to whole metres: what stored positions are relative to."""
    x0, y0, x1, y1 = road_map.bounds
    return float(round((x0 + x1) / 2)), float(round((y0 + y1) / 2))


def _simplified(ring: np.ndarray, closed: bool) -> np.ndarray:
    import shapely

    geom = shapely.LinearRing(ring) if closed and len(ring) >= 3 else shapely.LineString(ring)
    out = np.asarray(shapely.simplify(geom, SIMPLIFY, preserve_topology=False).coords)
    return out[:-1] if closed and len(out) > 1 and np.allclose(out[0], out[-1]) else out


def _junction_shapes(road_map: RoadMap) -> list[np.ndarray]:
    try:
        net = read_net(road_map.path, internal=True)
    except Exception:  # a map not read from a file (tests): no junction areas
        return []
    out = []
    for n in net.getNodes():
        shape = np.asarray(n.getShape() or [], float)
        if shape.ndim == 2 and len(shape) >= 3:
            out.append(shape[:, :2])
    return out


def map_arrays(road_map: RoadMap, scenario, origin) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """The map's arrays (``map_xy`` ring points, ``map_start`` ring offsets, ``map_kind`` ring kinds;
    ``building_xy`` / ``building_start``: the buildings exactly, in scenario order, as the shadows
    index them) and its description (bounds, goals with their types)."""
    from recognizer.plotting import lane_polygons

    lanes = {k: [] for k in ("lane", "internal", "non_driving")}
    for i in road_map.lane_ids:
        ln = road_map.lane(i)
        lanes["non_driving" if not ln.allows_cars else "internal" if ln.is_internal else "lane"].append(i)
    rings: list[tuple[str, np.ndarray]] = []
    for kind in ("non_driving", "lane", "internal"):
        if lanes[kind]:
            rings += [(kind, _simplified(p, True)) for p in lane_polygons(road_map, lanes[kind])]
    rings += [("junction", _simplified(s, True)) for s in _junction_shapes(road_map)]
    rings += [("centre", _simplified(np.asarray(road_map.lane(i).shape, float), False)) for i in lanes["lane"]]
    o = np.asarray(origin, float)
    xy = np.concatenate([r for _, r in rings]) if rings else np.zeros((0, 2))
    start = np.concatenate([[0], np.cumsum([len(r) for _, r in rings])])
    blds = [np.asarray(b, float) for b in scenario.buildings]
    bxy = np.concatenate(blds) if blds else np.zeros((0, 2))
    arrays = {
        "map_xy": np.round((xy - o) / QUANTUM).astype(np.int32).ravel(),
        "map_start": start.astype(np.uint32),
        "map_kind": np.array([RING_KINDS.index(k) for k, _ in rings], np.uint8),
        "building_xy": np.round((bxy - o) / QUANTUM).astype(np.int32).ravel(),
        "building_start": np.concatenate([[0], np.cumsum([len(b) for b in blds])]).astype(np.uint32),
    }
    x0, y0, x1, y1 = road_map.bounds
    meta = {"bounds": [x0, y0, x1, y1], "ring_kinds": list(RING_KINDS),
            "goals": [{"x": g.x, "y": g.y, "types": list(g.types)} for g in scenario.goals]}
    return arrays, meta


__all__ = ["map_arrays", "map_origin", "RING_KINDS", "SIMPLIFY"]
