"""Warm-up before the first query: the static map caches and the compiled occlusion kernels.

The map is static, so what is derived from it never goes stale: the goal search from every
driving lane, each found goal's lane path and crossings, the lane areas and centreline
distances. The compiled kernels (:mod:`recognizer.occlusion_jit`, :mod:`recognizer.region_jit`,
:mod:`recognizer.clip_jit`)
are loaded from numba's cache, or compiled the first time on a machine. Without a warm-up the
first queries pay for all of it. :class:`~recognizer.queries.QueryBuilder` (and so the online
recognizer and the extractor) call :func:`warm_up` once.
"""

from __future__ import annotations

import numpy as np
import shapely

from recognizer import occlusion_jit
from recognizer.frame import Frame
from recognizer.goals import generate_goals
from recognizer.lanegeom import LaneGeometry
from recognizer.map import MapError, RoadMap
from recognizer.occlusion import OcclusionDetector
from recognizer.piece_ops import pieces_outside


def warm_kernels() -> None:
    """Load (or compile, the first time on a machine) the compiled occlusion kernels on a tiny
    scene, so that no query pays for it (:mod:`recognizer.occlusion_jit`)."""
    det = OcclusionDetector([[(10.0, -2.0), (14.0, -2.0), (14.0, 2.0), (10.0, 2.0)]])
    box = np.array([[[20.0, -1.0], [24.0, -1.0], [24.0, 1.0], [20.0, 1.0]]])
    res = det.occluded((0.0, 0.0), box)
    frame = Frame(0.0, np.array(["a", "b"], dtype=object), np.array([0.0, 22.0]), np.zeros(2), np.zeros(2),
                  np.zeros(2), np.zeros(2), np.full(2, 4.0), np.full(2, 2.0), np.array(["car", "car"], dtype=object),
                  np.array(["", ""], dtype=object))
    det.for_frame(frame, "a")  # (a frame's corners are read only: another signature of the compiled pass)
    res.occluded_stretches_many([np.array([[0.0, 5.0], [30.0, 5.0]])])
    _ = res.region
    if occlusion_jit.AVAILABLE:  # the kernels of the occluded lane pieces, with the argument types they get
        line = np.array([0.0, 10.0])
        occlusion_jit.midpoints(np.array([[1.0, 2.0]]), 0.0, 5.0, True, line, line.copy(), line.copy())
        ii, jj = occlusion_jit.close_boxes(np.array([[0.0, 0.0, 1.0, 1.0], [1.2, 0.0, 2.0, 1.0]]), 0.5)
        occlusion_jit.join_labels(2, ii[np.array([True])], jj[np.array([True])])
        lane = np.empty(1, dtype=object)  # a lane across the box's shadow: the compiled clipper
        lane[0] = shapely.Polygon([(15.0, -3.3), (40.0, -3.1), (40.0, 3.2), (15.0, 3.1)])
        ring = np.ascontiguousarray(shapely.get_coordinates(lane[0].exterior)[:-1])
        if res.visible_ring is not None:
            pieces_outside(lane, [ring], res.visible_ring)


def warm_up(road_map: RoadMap, scenario=None) -> int:
    """Fill the static caches of ``road_map`` (shared per map, as the features use them) and load
    the kernels; returns the number of goal paths prepared."""
    geo = LaneGeometry.of(road_map)
    warm_kernels()
    paths = {}
    for lid in geo.driving_lanes:
        shape = road_map.lane(lid).shape
        if len(shape) < 2:
            continue
        cum = geo.lane_cum(lid)
        s = 0.5 * float(cum[-1])
        x, y = float(np.interp(s, cum, shape[:, 0])), float(np.interp(s, cum, shape[:, 1]))
        try:
            goals = generate_goals(road_map, x, y, geo.lane_heading(lid, s), scenario=scenario)
        except MapError:
            continue
        paths.update((g.lane_path, g) for g in goals)
    for lane_path in paths:
        geo.path(lane_path)
        for lid in list(lane_path) + [c_lid for c in geo.crossings(lane_path) for c_lid in c.offsets]:
            geo.lane_polygon(lid)
            geo.lane_cum(lid)
    return len(paths)


__all__ = ["warm_kernels", "warm_up"]
