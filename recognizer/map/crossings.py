"""Junction paths that cross a target's: where they overlap, and the lanes leading there.

Used by :meth:`recognizer.map.lane_geometry.LaneGeometry.crossings` (which caches them per
connection); ``geo`` below is that :class:`~recognizer.map.lane_geometry.LaneGeometry`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
import shapely.ops

from recognizer.angles import angle_diff

UPSTREAM_RANGE = 100.0  # [m] how far oncoming lanes are traced back from the crossing point
MIN_CROSSING_AREA = 1.0  # [m^2] overlap that makes two junction paths cross
PASS_BY_ANGLE = 3 * np.pi / 4  # [rad] paths this far apart in direction pass each other, never cross


@dataclass(frozen=True, eq=False)
class Crossing:
    """A junction path that crosses or merges into the target's and does not yield to it.

    ``point``: centroid of the overlap [m]; ``offsets``: lane -> distance [m] from the lane's
    start to ``point`` along the lanes leading there (traced back ``UPSTREAM_RANGE``), so a
    vehicle at ``s`` on such a lane is ``offsets[lane] - s`` from the crossing point;
    ``polygon``/``midline``: area and centrelines of those lanes up to the crossing point.
    """

    via: tuple[str, ...]
    point: tuple[float, float]
    offsets: dict
    polygon: shapely.Geometry
    midline: shapely.Geometry


def build_crossings(geo, conn) -> tuple[Crossing, ...]:
    """The crossings of connection ``conn`` (see :meth:`recognizer.map.lane_geometry.LaneGeometry.crossings`);
    ``geo``: the map's :class:`~recognizer.map.lane_geometry.LaneGeometry` (lane polygons, road map)."""
    rm = geo.road_map
    mine = shapely.union_all([geo.lane_polygon(v) for v in conn.via])
    in_edge = rm.lane(conn.from_lane).edge
    out = []
    for other in rm.connections_at(conn.junction):
        if not other.via or other.via == conn.via or rm.lane(other.from_lane).edge == in_edge:
            continue
        if not rm.lane(other.from_lane).allows_cars:
            continue
        # the target's road or its connection has right of way: the other one yields
        if rm.edge_priority(conn.from_lane) > rm.edge_priority(other.from_lane) or \
                rm.has_priority_over(conn.via[0], other.via[0]):
            continue
        theirs = shapely.union_all([geo.lane_polygon(v) for v in other.via])
        overlap = shapely.intersection(mine, theirs)
        if overlap.area <= MIN_CROSSING_AREA:
            continue
        point = overlap.centroid
        point = (float(point.x), float(point.y))
        if passes_by(rm, conn.via, other.via, point) and not rm.must_yield(conn.via[0], other.via[0]):
            continue
        out.append(trace_upstream(geo, other, point))
    return tuple(out)


def passes_by(road_map, via_a: tuple[str, ...], via_b: tuple[str, ...], point: tuple[float, float]) -> bool:
    """The two junction paths run in opposite directions (more than ``PASS_BY_ANGLE`` apart)
    where they overlap: lane areas of opposite lanes that overlap at a junction's edge
    (heckstrasse enter-right ``:j3_0_0`` and exit-left ``:j3_8_0`` near the east arm), not a
    crossing."""
    def heading(via):
        line = shapely.LineString(np.concatenate([road_map.lane(v).shape for v in via]))
        s = float(shapely.line_locate_point(line, shapely.Point(point)))
        p, q = shapely.line_interpolate_point(line, [max(s - 1.0, 0.0), min(s + 1.0, line.length)])
        return float(np.arctan2(q.y - p.y, q.x - p.x))
    return abs(float(angle_diff(heading(via_a), heading(via_b)))) > PASS_BY_ANGLE


def trace_upstream(geo, conn, point: tuple[float, float]) -> Crossing:
    """The :class:`Crossing` of connection ``conn`` at ``point`` [m]: its lanes traced back
    ``UPSTREAM_RANGE`` from the point through the cars' predecessor lanes."""
    rm = geo.road_map
    via_line = shapely.LineString(np.concatenate([rm.lane(v).shape for v in conn.via]))
    s_p = float(shapely.line_locate_point(via_line, shapely.Point(point)))
    offsets: dict[str, float] = {}
    acc = 0.0
    for v in conn.via:
        offsets[v] = s_p - acc
        acc += rm.lane(v).length
    lines = [shapely.ops.substring(via_line, 0.0, s_p)] if s_p > 1e-6 else []
    polys = [geo.lane_polygon(v) for v in conn.via if offsets[v] > 0]
    frontier = [(conn.from_lane, rm.lane(conn.from_lane).length + s_p)]
    while frontier:
        lid, off = frontier.pop()
        if off >= offsets.get(lid, np.inf) or off - rm.lane(lid).length >= UPSTREAM_RANGE:
            continue
        if lid not in offsets:
            lines.append(shapely.LineString(rm.lane(lid).shape))
            polys.append(geo.lane_polygon(lid))
        offsets[lid] = off
        for p in rm.predecessors(lid):
            if rm.lane(p).allows_cars:
                frontier.append((p, off + rm.lane(p).length))
    return Crossing(conn.via, point, offsets, shapely.union_all(polys), shapely.multilinestrings(lines))
