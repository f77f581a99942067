"""Warm-up before the first query: the static map caches and the compiled occlusion kernels.

The map is static, so what is derived from it never goes stale: the goal search from every
driving lane, each found goal's lane path and crossings, the lane areas and centreline
distances. The compiled kernels (:mod:`recognizer.occlusion.kernels.occlusion_jit`, :mod:`recognizer.occlusion.kernels.region_jit`,
:mod:`recognizer.occlusion.kernels.clip_jit`)
are loaded from numba's cache, or compiled the first time on a machine. Without a warm-up the
first queries pay for all of it. :class:`~recognizer.features.queries.QueryBuilder` (and so the online
recognizer and the extractor) call :func:`warm_up` once.
"""

from __future__ import annotations

import numpy as np

from recognizer.goals import generate_goals
from recognizer.map import LaneGeometry, MapError, RoadMap
from recognizer.occlusion import warm_kernels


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


__all__ = ["warm_up"]
